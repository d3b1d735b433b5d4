//! Closed forms and one-sided limits: the divergence speed in closed form,
//! the slope of a `sweep`, a mode switch, a hump.

use super::*;

/// Goland's divergence (the sweep taken to 400 m/s) is pure torsion in
/// strip theory: the static lift depends on θ alone and K has no
/// bending-torsion coupling, so GJ θ'' + q c e C_Lα θ = 0 with e = b(a + ½)
/// and C_Lα = 2π gives q_D = π² GJ / (4 L² c e C_Lα). Hence U_D = √(2q_D/ρ)
/// (276.6 m/s), θ/U_D·dU_D/dθ = +½ for GJ, −½ for ρ, −1 for the chord
/// (c e ∝ c²), −½·a/(a + ½) for the elastic axis, and 0 for EI and the
/// mass properties. The p method (Wagner's states at rest give C = 1) and
/// the k method (T(0, U)) agree with this and with central differences.
#[test]
fn goland_divergence_matches_closed_form_and_central_differences() {
    let (gj, length, chord, a, rho) = (9.88e5, 6.096, 1.8288, -0.34, 1.02);
    let e = 0.5 * chord * (a + 0.5);
    let q = std::f64::consts::PI.powi(2) * gj
        / (4.0 * length * length * chord * e * 2.0 * std::f64::consts::PI);
    let closed = (2.0 * q / rho).sqrt();
    for method in ["wagner-p", "theodorsen-k"] {
        let c = shipped(
            "goland.toml",
            &[
                &format!("analysis.method=\"{method}\""),
                "sweep.to=400.0",
                "sweep.points=81",
            ],
        );
        let s = sensitivity::analyse(&c).expect("the sensitivities");
        let speed = s.divergence.expect("a divergence point below 400 m/s");
        assert!(
            (speed / closed - 1.0).abs() < 1e-8,
            "{method}: U_D {speed}, closed form {closed}"
        );
        for e in &s.flutter {
            let expected = match e.parameter {
                Parameter::AirDensity => -0.5,
                Parameter::Section { property, .. } => match property {
                    Property::Gj => 0.5,
                    Property::Chord => -1.0,
                    // |a|/U_D·dU_D/da with dU_D/da = −½ U_D/(a + ½).
                    Property::ElasticAxis => -0.5 * a.abs() / (a + 0.5),
                    _ => 0.0,
                },
                other => panic!("{} is not a key of this wing", other.name()),
            };
            let got = e.divergence.expect("a divergence slope").normalised;
            assert!(
                (got - expected).abs() < 1e-9,
                "{method} {}: |θ|/U_D·dU_D/dθ {got}, closed form {expected}",
                e.parameter.name()
            );
        }
        check_divergence(&c, &s);
    }
}

/// The Goland cg-offset and elastic-axis sensitivities are the slope of
/// `aeroflutter sweep` over the same key (three values, ±0.1 %); the
/// sweep's flutter points are refined to 1e-7 relative, so the slope holds
/// to about 1e-3.
#[test]
fn goland_slopes_match_a_sweep_of_the_same_key() {
    let c = shipped("goland.toml", &["analysis.method=\"wagner-p\""]);
    let s = sensitivity::analyse(&c).unwrap();
    for (key, property) in [
        ("cg_offset", Property::CgOffset),
        ("elastic_axis", Property::ElasticAxis),
    ] {
        let e = s
            .flutter
            .iter()
            .find(|e| {
                e.parameter
                    == Parameter::Section {
                        segment: 0,
                        property,
                    }
            })
            .unwrap();
        let h = 1e-3 * e.value.abs();
        let values = format!("{},{},{}", e.value - h, e.value, e.value + h);
        let set = format!("structure.section.{key}={values}");
        let goland = common::case("goland.toml");
        let out = common::run(&[
            "sweep",
            common::s(&goland),
            "--method",
            "wagner-p",
            "--set",
            &set,
            "--json",
        ]);
        assert!(out.status.success(), "{}", common::stderr(&out));
        let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        let speed = |i: usize| doc["sweep"][i]["flutter"][0]["speed_m_s"].as_f64().unwrap();
        let slope = (speed(2) - speed(0)) / (2.0 * h);
        let exact = e.speed.central();
        assert!(
            (slope - exact).abs() <= 1e-3 * exact.abs(),
            "{key}: sweep slope {slope}, sensitivity {exact}"
        );
    }
}

/// A two-segment blade (from a random search) whose flutter boundary
/// switches between two modes of different frequency (mode 4 near 269
/// rad/s, mode 6 near 455 rad/s) as the outboard GJ passes about 24 400 N m²:
/// more GJ raises mode 4's crossing and lowers mode 6's.
const TWO_MODE_BLADE: &str = "title = \"two-mode blade\"
[structure]
kind = \"rotor\"
length = 6.0
root = 0.3
flap = \"clamped\"
blades = 4
rotor_speed_rpm = 200.0
[[structure.segment]]
from = 0.3
to = 3.15
mass_per_length = 6.756
chord = 0.3037
cg_offset = 0.00182
polar_inertia = 0.13425
ei = 294240.0
gj = 4896.0
elastic_axis = -0.3021
[[structure.segment]]
from = 3.15
to = 6.0
mass_per_length = 9.827
chord = 0.4795
cg_offset = 0.05824
polar_inertia = 0.3036
ei = 266386.0
gj = 24278.0
elastic_axis = -0.3662
[expansion]
basis = \"legendre\"
bending_terms = 6
torsion_terms = 6
[analysis]
method = \"wagner-p\"
[sweep]
variable = \"rotor_speed\"
from = 400.0
to = 700.0
points = 31
";

/// Bisects θ in [lo, hi] (where `at(lo)` is false and `at(hi)` true) to
/// `steps` halvings; returns the bracket.
fn bisect(mut lo: f64, mut hi: f64, steps: usize, at: impl Fn(f64) -> bool) -> (f64, f64) {
    assert!(!at(lo) && at(hi), "the bracket does not hold the switch");
    for _ in 0..steps {
        let mid = 0.5 * (lo + hi);
        if at(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    (lo, hi)
}

/// Where two modes' crossings coincide, U_F(θ) = min of two smooth branches
/// has a kink: the slope is reported one-sided, and each side is the
/// one-sided (second-order) finite difference of full analyses on that
/// side. θ* is found by bisection on which mode is the boundary (to 1e-9
/// relative: the crossings then agree to ~1e-8, inside `COINCIDENT`).
#[test]
fn a_mode_switch_is_one_sided_and_each_side_matches_a_one_sided_difference() {
    let gj = Parameter::Section {
        segment: 1,
        property: Property::Gj,
    };
    let base = case::parse(Path::new("two-mode.toml"), TWO_MODE_BLADE, &[]).unwrap();
    let mode = |theta: f64| {
        let a = aeroflutter::flutter::analyse(&gj.set(&base, theta)).expect("an analysis");
        a.flutter.first().expect("a flutter point").mode
    };
    let (low, high) = (mode(24_000.0), mode(25_000.0));
    assert_ne!(low, high, "the boundary switches mode");
    let (lo, hi) = bisect(24_000.0, 25_000.0, 30, |t| mode(t) == high);
    let theta = 0.5 * (lo + hi);
    let c = gj.set(&base, theta);
    let s = sensitivity::analyse(&c).expect("the sensitivities");
    let point = |t: f64| sensitivity::boundary_point(&gj.set(&base, t), Boundary::Flutter).unwrap();
    let density = Parameter::AirDensity;
    let point_rho =
        |r: f64| sensitivity::boundary_point(&density.set(&c, r), Boundary::Flutter).unwrap();
    for (parameter, f) in [
        (gj, &point as &dyn Fn(f64) -> f64),
        (density, &point_rho as &dyn Fn(f64) -> f64),
    ] {
        let e = s.flutter.iter().find(|e| e.parameter == parameter).unwrap();
        let Slope::OneSided { increase, decrease } = e.speed else {
            panic!("{}: a smooth slope at the switch", parameter.name());
        };
        let t = parameter.value(&c);
        let h = 1e-3 * t;
        let u0 = s.speed;
        let forward = (-3.0 * u0 + 4.0 * f(t + h) - f(t + 2.0 * h)) / (2.0 * h);
        let backward = (3.0 * u0 - 4.0 * f(t - h) + f(t - 2.0 * h)) / (2.0 * h);
        for (side, exact, fd) in [
            ("increase", increase, forward),
            ("decrease", decrease, backward),
        ] {
            assert!(
                (exact - fd).abs() <= 1e-3 * exact.abs(),
                "{} {side}: exact {exact:e}, one-sided difference {fd:e}",
                parameter.name()
            );
        }
        assert!(
            (increase - decrease).abs() > 0.1 * increase.abs().max(decrease.abs()),
            "{}: the two sides differ",
            parameter.name()
        );
    }
}

/// With the cg just ahead of the Goland elastic axis the torsion mode's
/// flutter is a hump: it restabilises, and a small forward move of the cg
/// closes it (the crossing disappears). The sensitivity analysis flags it
/// and estimates the change that closes it, Δθ = −W/(2 dW/dθ); the true
/// closing cg, bisected on whether the analysis finds flutter at all (sweep
/// step 0.5 m/s), is 1 mm ahead, and the estimate matches it to 5 %. The
/// table shows the flag and the column.
#[test]
fn a_hump_is_flagged_with_the_change_that_closes_it() {
    let cg = Parameter::Section {
        segment: 0,
        property: Property::CgOffset,
    };
    let base = shipped(
        "goland.toml",
        &[
            "analysis.method=\"wagner-p\"",
            "sweep.from=300.0",
            "sweep.to=450.0",
            "sweep.points=301",
        ],
    );
    let theta = -0.0038;
    let flutters = |t: f64| {
        let a = aeroflutter::flutter::analyse(&cg.set(&base, t)).expect("an analysis");
        !a.flutter.is_empty()
    };
    let (lo, hi) = bisect(-0.006, theta, 14, flutters);
    let closing = 0.5 * (lo + hi) - theta;
    let c = cg.set(&base, theta);
    let s = sensitivity::analyse(&c).expect("the sensitivities");
    let restabilises = s.restabilises.expect("the hump is flagged");
    assert!(restabilises > s.speed, "{restabilises} after {}", s.speed);
    let e = s.flutter.iter().find(|e| e.parameter == cg).unwrap();
    let estimate = e.hump_closure.expect("a closure estimate");
    assert!(
        (estimate / closing - 1.0).abs() < 0.05,
        "closure estimate {estimate:e}, bisected {closing:e}"
    );
    let table = aeroflutter::report::sensitivity::table(&c, &s, &[]);
    assert!(
        table.contains("restabilises") && table.contains("hump closes at"),
        "{table}"
    );
}
