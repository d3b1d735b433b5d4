//! Flutter sensitivities (`aeroflutter sensitivity`) against independent
//! figures: central differences of two full analyses on the shipped cases
//! and on random wings and blades, the slope of a `sweep` of the same key,
//! and the scaling laws of the equations of motion.

mod common;

use aeroflutter::case::{self, Case, Override};
use aeroflutter::sensitivity::{
    self, central_difference, Boundary, Parameter, Property, SensitivityAnalysis, Slope,
};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use std::path::Path;

fn shipped(file: &str, sets: &[&str]) -> Case {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../cases")
        .join(file);
    let sets: Vec<Override> = sets.iter().map(|s| Override::parse(s).unwrap()).collect();
    case::load(&path, &sets).expect("the shipped case loads")
}

/// Relative step of the central differences: small enough that their
/// truncation error (h² terms) stays near 1e-8, large enough that the
/// flutter points (refined to Re λ = 0 within 1e-13) do not drown it.
const STEP: f64 = 1e-4;
/// The agreement asked of every sensitivity, θ/U·dU/dθ, relative to
/// max(|θ/U·dU/dθ|, FLOOR).
const TOLERANCE: f64 = 1e-4;
const FLOOR: f64 = 1e-3;

/// Every sensitivity of a case against a central difference, of the
/// flutter point and, where the sweep has one, of the divergence point;
/// θ = 0 is compared as (1/U)·dU/dθ.
fn check_all(c: &Case) -> SensitivityAnalysis {
    let s = sensitivity::analyse(c).expect("the sensitivities");
    for e in &s.flutter {
        let fd = central_difference(c, e.parameter, STEP, Boundary::Flutter).expect("two analyses");
        agree(e.parameter, e.value, s.speed, e.speed.central(), fd);
    }
    check_divergence(c, &s);
    s
}

/// θ/U·dU/dθ (or (1/U)·dU/dθ where θ = 0) of `exact` and `fd` agree.
fn agree(parameter: Parameter, value: f64, speed: f64, exact: f64, fd: f64) {
    let scale = if value == 0.0 { 1.0 } else { value.abs() } / speed;
    let (a, b) = (exact * scale, fd * scale);
    assert!(
        (a - b).abs() <= TOLERANCE * a.abs().max(FLOOR),
        "{}: exact {a:e}, central difference {b:e}",
        parameter.name()
    );
}

/// Every divergence sensitivity against a central difference of two
/// divergence analyses, where the sweep has a divergence point.
fn check_divergence(c: &Case, s: &SensitivityAnalysis) {
    let Some(speed) = s.divergence else {
        return;
    };
    for e in &s.flutter {
        let d = e
            .divergence
            .expect("a divergence slope beside each flutter one");
        let fd =
            central_difference(c, e.parameter, STEP, Boundary::Divergence).expect("two analyses");
        agree(e.parameter, e.value, speed, d.derivative, fd);
    }
}

/// Which sums of normalised sensitivities a scaling law is about.
#[derive(Clone, Copy, PartialEq)]
enum Group {
    Stiffness,
    Mass,
    /// The speed key that is not the sweep variable (a rotor's U∞ or Ω0).
    Speed,
}

fn group(p: Parameter) -> Option<Group> {
    match p {
        Parameter::Section { property, .. } => match property {
            Property::Ei | Property::Gj => Some(Group::Stiffness),
            Property::MassPerLength | Property::PolarInertia => Some(Group::Mass),
            _ => None,
        },
        Parameter::AirDensity => Some(Group::Mass),
        Parameter::ForwardSpeed | Parameter::RotorSpeed => Some(Group::Speed),
        Parameter::AspectRatio => None,
    }
}

/// Σ θ/U·dU/dθ over a group, of the flutter point or the divergence point.
fn total(s: &SensitivityAnalysis, g: Group, divergence: bool) -> f64 {
    s.flutter
        .iter()
        .filter(|e| group(e.parameter) == Some(g))
        .map(|e| {
            if divergence {
                e.divergence.expect("a divergence slope").normalised
            } else {
                e.normalised
            }
        })
        .sum()
}

/// Scaling every stiffness by α scales time by 1/√α: the same motion
/// happens with every speed (the sweep variable and the other speed key, a
/// rotor's U∞ or Ω0) times √α. Scaling every mass, inertia and the air
/// density by α scales them by 1/√α (the aerodynamic and centrifugal loads
/// keep their ratio). So Σ stiffness + ½ Σ speed = +½ and
/// Σ mass − ½ Σ speed = −½ (the speed key is 0 in hover and on a wing), for
/// the flutter point and the divergence point alike.
fn scaling_laws(s: &SensitivityAnalysis) {
    let points = if s.divergence.is_some() {
        vec![false, true]
    } else {
        vec![false]
    };
    for divergence in points {
        let speed = total(s, Group::Speed, divergence);
        let stiffness = total(s, Group::Stiffness, divergence) + 0.5 * speed;
        let mass = total(s, Group::Mass, divergence) - 0.5 * speed;
        assert!(
            (stiffness - 0.5).abs() < 1e-9,
            "{divergence}: Σ stiffness {stiffness}"
        );
        assert!((mass + 0.5).abs() < 1e-9, "{divergence}: Σ mass {mass}");
    }
}

/// The sensitivities of `parameters` (and the largest `top` others)
/// against central differences, of the flutter and the divergence point.
fn check_some(c: &Case, s: &SensitivityAnalysis, parameters: &[Parameter], top: usize) {
    let chosen = s
        .flutter
        .iter()
        .enumerate()
        .filter(|(i, e)| *i < top || parameters.contains(&e.parameter));
    for (_, e) in chosen {
        let fd = central_difference(c, e.parameter, STEP, Boundary::Flutter).unwrap();
        agree(e.parameter, e.value, s.speed, e.speed.central(), fd);
        if let (Some(u), Some(d)) = (s.divergence, e.divergence) {
            let fd = central_difference(c, e.parameter, STEP, Boundary::Divergence).unwrap();
            agree(e.parameter, e.value, u, d.derivative, fd);
        }
    }
}

/// A rotor in forward flight swept over U∞ at its nominal Ω0 (the Couch
/// blade of Table 5.10): Ω0 is a parameter. Its blocks are not homogeneous
/// in one speed, so their derivatives along (u₀, u₁) are the polar forms;
/// checked against central differences and the scaling laws with Ω0.
#[test]
fn couch_forward_flight_rotor_speed_matches_central_differences_and_scaling() {
    let c = shipped("couch-forward-flight.toml", &[]);
    let s = sensitivity::analyse(&c).expect("the sensitivities");
    assert!(s
        .flutter
        .iter()
        .any(|e| e.parameter == Parameter::RotorSpeed));
    scaling_laws(&s);
    check_some(&c, &s, &[Parameter::RotorSpeed, Parameter::AirDensity], 2);
}

/// A rotor-speed sweep with a forward speed U∞ = 5 m/s (the NREL blade):
/// U∞ is a parameter, and Ω is differentiated along the speed field
/// (r_root, L) with the centrifugal ∂K/∂Ω.
#[test]
fn nrel_with_forward_speed_matches_central_differences_and_scaling() {
    let c = shipped("nrel-5mw.toml", &["analysis.forward_speed=5.0"]);
    let s = sensitivity::analyse(&c).expect("the sensitivities");
    scaling_laws(&s);
    check_some(&c, &s, &[Parameter::ForwardSpeed, Parameter::AirDensity], 2);
}

/// wagner-p with the 3-D lift slope of eq. 2-15 (AR = 6.667): the aspect
/// ratio is a parameter (dC_Lα/dAR in closed form, the blocks affine in C_Lα).
#[test]
fn goland_aspect_ratio_matches_central_differences() {
    let c = shipped(
        "goland.toml",
        &[
            "analysis.method=\"wagner-p\"",
            "analysis.aspect_ratio=6.667",
        ],
    );
    let s = check_all(&c);
    assert!(s
        .flutter
        .iter()
        .any(|e| e.parameter == Parameter::AspectRatio));
    scaling_laws(&s);
}

#[test]
fn goland_wagner_p_matches_central_differences_and_scaling() {
    let s = check_all(&shipped("goland.toml", &["analysis.method=\"wagner-p\""]));
    scaling_laws(&s);
}

#[test]
fn goland_peters_2d_p_matches_central_differences() {
    let s = check_all(&shipped(
        "goland.toml",
        &["analysis.method=\"peters-2d-p\""],
    ));
    scaling_laws(&s);
}

#[test]
fn goland_theodorsen_pk_matches_central_differences_and_scaling() {
    let s = check_all(&shipped(
        "goland.toml",
        // 41 sweep points: the flutter point is refined to 1e-13 whatever the
        // sweep's step, and each of the 16 central differences is a p-k run.
        &["analysis.method=\"theodorsen-pk\"", "sweep.points=41"],
    ));
    scaling_laws(&s);
}

/// theodorsen-pk on the Couch blade in hover, swept over Ω: the loads are
/// the span quadrature at k(r) = bω/(Ωr), so a segment's property moves its
/// own nodes, and Ω moves U(r) = Ωr and the centrifugal stiffness. Every
/// property of the tip segment and the air density against central
/// differences of the flutter and the divergence point; the scaling laws
/// over every parameter.
#[test]
fn couch_theodorsen_pk_matches_central_differences_and_scaling() {
    let c = shipped("couch.toml", &["analysis.method=\"theodorsen-pk\""]);
    let s = sensitivity::analyse(&c).expect("the sensitivities");
    scaling_laws(&s);
    let tip = c.span.segments.len() - 1;
    let mut chosen: Vec<Parameter> = Property::ALL
        .iter()
        .map(|&property| Parameter::Section {
            segment: tip,
            property,
        })
        .collect();
    chosen.push(Parameter::AirDensity);
    check_some(&c, &s, &chosen, 0);
}

/// theodorsen-k on the Couch blade in forward flight, swept over U∞: the
/// k method's g = 0 point on a rotor is the zero of the same determinant;
/// Ω0 (through U(r) = Ωr + U∞ and the centrifugal stiffness) and the air
/// density against central differences of two full k-method analyses each.
#[test]
fn couch_forward_flight_theodorsen_k_matches_central_differences_and_scaling() {
    let c = shipped(
        "couch-forward-flight.toml",
        &["analysis.method=\"theodorsen-k\""],
    );
    let s = sensitivity::analyse(&c).expect("the sensitivities");
    scaling_laws(&s);
    check_some(&c, &s, &[Parameter::RotorSpeed, Parameter::AirDensity], 0);
}

/// On a wing the k method's flutter point is the p-k method's (both the zero
/// of the harmonic flutter determinant at g = 0), so its sensitivities are
/// the same linearisation; checked against central differences of two full
/// k-method analyses each.
#[test]
fn goland_theodorsen_k_matches_central_differences_and_scaling() {
    let s = check_all(&shipped(
        "goland.toml",
        &["analysis.method=\"theodorsen-k\""],
    ));
    scaling_laws(&s);
}

/// loewy-k on the Couch blade in hover (Table 5.6: m = 0.25 held fixed,
/// λ = 0 so h = 0), swept over Ω: the modified k method's g = 0 point is the
/// zero of the harmonic determinant with Loewy's C(k, h, m) in the strip
/// loads, so every sensitivity (C moving with k(r) = bω/(Ωr)) is checked
/// against central differences of two full modified-k analyses, with the
/// scaling laws (k, h and m are invariant under them). The sweep is narrowed
/// about the flutter point (212.6 rpm; refined to 1e-13 whatever the step)
/// for the 2 × 156 flutter analyses, and widened past the divergence point
/// (276.4 rpm) for the divergence slopes.
#[test]
fn couch_loewy_k_matches_central_differences_and_scaling() {
    let c = shipped(
        "couch.toml",
        &["sweep.from=205.0", "sweep.to=225.0", "sweep.points=3"],
    );
    let s = check_all(&c);
    assert_eq!(s.method.name(), "loewy-k");
    assert!(s.divergence.is_none());
    // A hover theory: the forward speed is not a parameter.
    assert!(s
        .flutter
        .iter()
        .all(|e| e.parameter != Parameter::ForwardSpeed));
    scaling_laws(&s);
    let c = shipped(
        "couch.toml",
        &["sweep.from=200.0", "sweep.to=280.0", "sweep.points=5"],
    );
    let s = sensitivity::analyse(&c).expect("the sensitivities");
    assert!(s.divergence.is_some());
    check_divergence(&c, &s);
    scaling_laws(&s);
}

/// loewy-k on the NREL 5 MW blade in hover (λ = 0, m = ω/(QΩ) free, so C
/// moves with m along ω and Ω): the ten largest sensitivities and the air
/// density against central differences, and the scaling laws. The sweep is
/// narrowed about the flutter point (14.9 rpm; a full analysis costs 5 s).
#[test]
fn nrel_loewy_k_matches_central_differences_and_scaling() {
    let c = shipped(
        "nrel-5mw.toml",
        &[
            "analysis.method=\"loewy-k\"",
            "sweep.from=12.0",
            "sweep.to=18.0",
            "sweep.points=7",
        ],
    );
    let s = sensitivity::analyse(&c).expect("the sensitivities");
    scaling_laws(&s);
    check_some(&c, &s, &[Parameter::AirDensity], 10);
}

/// loewy-k on the NREL 5 MW blade with a steady inflow λ = 0.05: the wake
/// spacing h = 2πλR/(bQ) is finite and moves with each segment's chord
/// (dh = −h db/b), and m = ω/(QΩ) with ω and Ω; the flutter point (25.7 rpm)
/// is a hump. The four largest sensitivities (chords among them) and the air
/// density against central differences of the flutter and the divergence
/// point (33.9 rpm), and every segment's chord of the divergence point,
/// where ω = 0 gives m = 0 and C(0, h, 0) = h/(h + π) moves with h alone;
/// the scaling laws.
#[test]
fn nrel_loewy_k_with_inflow_matches_central_differences_and_scaling() {
    let c = shipped(
        "nrel-5mw.toml",
        &[
            "analysis.method=\"loewy-k\"",
            "analysis.inflow_ratio=0.05",
            "sweep.from=24.0",
            "sweep.to=35.0",
            "sweep.points=12",
        ],
    );
    let s = sensitivity::analyse(&c).expect("the sensitivities");
    let divergence = s.divergence.expect("a divergence point");
    let chord = |e: &&sensitivity::Sensitivity| {
        matches!(
            e.parameter,
            Parameter::Section {
                property: Property::Chord,
                ..
            }
        )
    };
    assert!(s.flutter[..4].iter().any(|e| chord(&e)));
    scaling_laws(&s);
    check_some(&c, &s, &[Parameter::AirDensity], 4);
    for e in s.flutter.iter().filter(chord) {
        let fd =
            central_difference(&c, e.parameter, STEP, Boundary::Divergence).expect("two analyses");
        let d = e.divergence.expect("a divergence slope");
        agree(e.parameter, e.value, divergence, d.derivative, fd);
    }
}

/// Loewy's resonance (Couch, λ = 0 so h = 0, m held near 1): C(k, h, m) is
/// smooth in k for k > 0 however close the wake is to resonance (the
/// derivatives grow like 1/k but stay finite), so at m = 0.999
/// (|e^{i2πm} − 1| = 0.006 at the flutter point, 268.4 rpm) the sensitivities
/// hold and match central differences (the four largest and the air density,
/// flutter and divergence).
///
/// At m = 0.98 the modified k iteration has two fixed points of rank 1 from
/// about 243 rpm (at 260 rpm: ω = 48.68 rad/s, g = −1.12 and ω = 44.98 rad/s,
/// g = +0.0034). The old warm-started iteration on this 10 rpm sweep stayed on
/// the damped one and reported a jump of mode 4 at 325.5 rpm as the first
/// flutter point; that answer depended on the sweep path — the same iteration
/// on a 1 rpm sweep from 240 rpm follows the other fixed point and crosses
/// g = 0 smoothly at 259.33 rpm. Every fixed point of every rank is now found
/// at each point, so the first flutter point is that smooth crossing on either
/// sweep (asserted equal to 1e-6), no jump, and its sensitivities are defined
/// and match central differences.
#[test]
fn near_resonance_the_slopes_hold_on_every_fixed_point() {
    let c = shipped(
        "couch.toml",
        &[
            "analysis.frequency_ratio=0.999",
            "sweep.from=255.0",
            "sweep.to=280.0",
            "sweep.points=6",
        ],
    );
    let s = sensitivity::analyse(&c).expect("the sensitivities");
    assert!(s.divergence.is_some());
    scaling_laws(&s);
    check_some(&c, &s, &[Parameter::AirDensity], 4);
    let first = |from: &str, to: &str, points: &str| {
        let c = shipped(
            "couch.toml",
            &["analysis.frequency_ratio=0.98", from, to, points],
        );
        let a = aeroflutter::flutter::analyse(&c).expect("an analysis");
        let f = a.flutter.first().expect("a flutter point").clone();
        assert!(
            !a.trace.jumps.iter().any(|j| j.parameter == f.speed),
            "a jump at the first flutter point"
        );
        (c, f)
    };
    let (c, coarse) = first("sweep.from=50.0", "sweep.to=400.0", "sweep.points=36");
    let (_, dense) = first("sweep.from=240.0", "sweep.to=280.0", "sweep.points=41");
    assert_eq!(coarse.mode, 1);
    assert!((coarse.speed - dense.speed).abs() < 1e-6 * dense.speed);
    let rpm = coarse.speed * 60.0 / std::f64::consts::TAU;
    assert!(rpm > 250.0 && rpm < 270.0, "{rpm} rpm");
    let s = sensitivity::analyse(&c).expect("the sensitivities at a smooth crossing");
    check_some(&c, &s, &[Parameter::AirDensity], 2);
}

/// pitt-peters-p on the Goland wing (V_ref = U, the fixed wing's flow):
/// every sensitivity against central differences, and the scaling laws.
#[test]
fn goland_pitt_peters_p_matches_central_differences_and_scaling() {
    let s = check_all(&shipped(
        "goland.toml",
        &["analysis.method=\"pitt-peters-p\""],
    ));
    scaling_laws(&s);
}

/// Every property of one segment (the one of the largest sensitivity), the
/// air density and the forward speed, against central differences.
fn check_segment(c: &Case, s: &SensitivityAnalysis) {
    let segment = s
        .flutter
        .iter()
        .find_map(|e| match e.parameter {
            Parameter::Section { segment, .. } => Some(segment),
            _ => None,
        })
        .expect("a section property");
    let mut chosen: Vec<Parameter> = Property::ALL
        .iter()
        .map(|&property| Parameter::Section { segment, property })
        .collect();
    chosen.extend([Parameter::AirDensity, Parameter::ForwardSpeed]);
    assert!(chosen
        .iter()
        .all(|p| s.flutter.iter().any(|e| e.parameter == *p)));
    check_some(c, s, &chosen, 0);
}

/// pitt-peters-p on the Couch blade in hover (V_ref = ΩR, swept over Ω)
/// with a steady through-flow λ = 0.02: the scaling laws over every
/// parameter, and central differences of every property of the segment that
/// matters most, the air density and the forward speed U∞ (whose derivative
/// moves the blade flow's edgewise ratio 1 + μ, and with λ ≠ 0 the wake
/// skew), of the flutter and the divergence point.
#[test]
fn couch_pitt_peters_p_matches_central_differences_and_scaling() {
    let c = shipped(
        "couch.toml",
        &[
            "analysis.method=\"pitt-peters-p\"",
            "analysis.inflow_ratio=0.02",
        ],
    );
    let s = sensitivity::analyse(&c).expect("the sensitivities");
    assert!(s.divergence.is_some());
    scaling_laws(&s);
    check_segment(&c, &s);
}

/// peters-he-p (3 states) on the NREL 5 MW blade in hover: as the Couch
/// blade's pitt-peters-p.
#[test]
fn nrel_peters_he_p_matches_central_differences_and_scaling() {
    let c = shipped(
        "nrel-5mw.toml",
        &["analysis.method=\"peters-he-p\"", "analysis.states=3"],
    );
    let s = sensitivity::analyse(&c).expect("the sensitivities");
    scaling_laws(&s);
    check_segment(&c, &s);
}

/// peters-he-p (3 states) on the Couch blade in forward flight, swept over
/// U∞ at Ω0 (Table 5.10), with a steady through-flow λ = 0.02: Ω0 is a
/// parameter, moving U(x), V_ref = ΩR and the blade flow's edgewise ratio
/// 1 + U∞/(ΩR) (and with it the wake skew); checked against central
/// differences and the scaling laws with Ω0.
#[test]
fn couch_forward_flight_peters_he_p_matches_central_differences_and_scaling() {
    let c = shipped(
        "couch-forward-flight.toml",
        &[
            "analysis.method=\"peters-he-p\"",
            "analysis.states=3",
            "analysis.inflow_ratio=0.02",
        ],
    );
    let s = sensitivity::analyse(&c).expect("the sensitivities");
    scaling_laws(&s);
    check_some(&c, &s, &[Parameter::RotorSpeed, Parameter::AirDensity], 2);
}

/// Every parameter of the NREL 5 MW blade under Wagner, on a sweep narrowed
/// about its flutter (27.24 rpm) and divergence (27.42 rpm) points, which
/// must be those of the shipped sweep (10–40 rpm) to 1e-9: each of the four
/// analyses per parameter solves 6 points instead of 31.
#[test]
fn nrel_wagner_p_matches_central_differences_and_scaling() {
    let whole = sensitivity::analyse(&shipped("nrel-5mw.toml", &[])).expect("the sensitivities");
    let c = shipped(
        "nrel-5mw.toml",
        &["sweep.from=26.0", "sweep.to=28.5", "sweep.points=6"],
    );
    let s = check_all(&c);
    let same = |a: f64, b: f64| (a - b).abs() <= 1e-9 * b;
    assert!(
        same(s.speed, whole.speed),
        "{} against {}",
        s.speed,
        whole.speed
    );
    let (Some(d), Some(dw)) = (s.divergence, whole.divergence) else {
        panic!("both sweeps have the divergence point");
    };
    assert!(same(d, dw), "{d} against {dw}");
    scaling_laws(&s);
}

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
                    Property::ElasticAxis => -0.5 * a / (a + 0.5),
                    _ => 0.0,
                },
                other => panic!("{} is not a key of this wing", other.name()),
            };
            let got = e.divergence.expect("a divergence slope").normalised;
            assert!(
                (got - expected).abs() < 1e-9,
                "{method} {}: θ/U_D·dU_D/dθ {got}, closed form {expected}",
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

/// A wing or blade of `segments` segments from random section data.
fn random_case(rotor: bool, method: &str, sections: &[[f64; 7]]) -> Option<Case> {
    let n = sections.len() as f64;
    let length = if rotor { 6.0 } else { 6.096 };
    let root = if rotor { 0.3 } else { 0.0 };
    let mut text = if rotor {
        "title = \"random blade\"\n[structure]\nkind = \"rotor\"\nlength = 6.0\nroot = 0.3\nflap = \"clamped\"\nblades = 4\nrotor_speed_rpm = 200.0\n".to_string()
    } else {
        "title = \"random wing\"\n[structure]\nkind = \"wing\"\nlength = 6.096\n".to_string()
    };
    for (i, p) in sections.iter().enumerate() {
        let from = root + (length - root) * i as f64 / n;
        let to = root + (length - root) * (i + 1) as f64 / n;
        let [m, chord, cg, r2, ei, gj, a] = *p;
        text += &format!(
            "[[structure.segment]]\nfrom = {from}\nto = {to}\nmass_per_length = {m}\nchord = {chord}\ncg_offset = {cg}\npolar_inertia = {}\nei = {ei}\ngj = {gj}\nelastic_axis = {a}\n",
            m * (cg * cg + r2)
        );
    }
    text += &format!("[expansion]\nbasis = \"legendre\"\nbending_terms = 6\ntorsion_terms = 6\n[analysis]\nmethod = \"{method}\"\n");
    if method == "loewy-k" {
        // A steady inflow: Loewy's wake spacing h is finite and moves with the chord.
        text += "inflow_ratio = 0.02\n";
    }
    text += if rotor {
        "[sweep]\nvariable = \"rotor_speed\"\nfrom = 100.0\nto = 1500.0\npoints = 57\n"
    } else {
        "[air]\ndensity = 1.02\n[sweep]\nvariable = \"airspeed\"\nfrom = 20.0\nto = 400.0\npoints = 41\n"
    };
    let c = case::parse(Path::new("random.toml"), &text, &[]).ok()?;
    sensitivity::analyse(&c).ok().map(|_| c)
}

/// Section data near the Goland wing's (wing) or a small blade's (rotor):
/// m, chord, cg offset, k_cg² (I_θ = m(x_cg² + k_cg²)), EI, GJ, a.
fn sections(rotor: bool) -> impl Strategy<Value = Vec<[f64; 7]>> {
    let one = if rotor {
        (
            6.0..14.0f64,
            0.3..0.5f64,
            0.0..0.04f64,
            0.01..0.03f64,
            6e4..2e5f64,
            6e3..2e4f64,
            -0.45..-0.2f64,
        )
            .prop_map(|(m, c, x, r, ei, gj, a)| [m, c, x, r, ei, gj, a])
            .boxed()
    } else {
        (
            28.0..42.0f64,
            1.5..2.1f64,
            0.12..0.25f64,
            0.15..0.3f64,
            7e6..1.2e7f64,
            7e5..1.2e6f64,
            -0.45..-0.25f64,
        )
            .prop_map(|(m, c, x, r, ei, gj, a)| [m, c, x, r, ei, gj, a])
            .boxed()
    };
    proptest::collection::vec(one, 1..=3)
}

/// Random wings and blades that flutter in their sweep with `method`: every sensitivity
/// is a central difference of two full analyses (a fixed seed, so that a
/// run is reproducible).
fn random_structures(rotor: bool, method: &str, cases: u32) {
    let config = Config {
        cases,
        failure_persistence: None,
        ..Config::default()
    };
    let rng = TestRng::deterministic_rng(RngAlgorithm::ChaCha);
    let mut runner = TestRunner::new_with_rng(config, rng);
    let checked = std::sync::atomic::AtomicUsize::new(0);
    runner
        .run(&sections(rotor), |p| {
            let Some(c) = random_case(rotor, method, &p) else {
                return Ok(());
            };
            checked.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            let s = check_all(&c);
            scaling_laws(&s);
            Ok(())
        })
        .unwrap();
    let checked = checked.into_inner();
    assert!(
        checked * 2 >= cases as usize,
        "only {checked} of {cases} random cases fluttered"
    );
}

#[test]
fn random_wings_match_central_differences() {
    random_structures(false, "wagner-p", 6);
}

#[test]
fn random_wings_theodorsen_k_match_central_differences() {
    random_structures(false, "theodorsen-k", 4);
}

#[test]
fn random_wings_theodorsen_pk_match_central_differences() {
    random_structures(false, "theodorsen-pk", 3);
}

#[test]
fn random_blades_pitt_peters_p_match_central_differences() {
    random_structures(true, "pitt-peters-p", 2);
}

#[test]
fn random_blades_theodorsen_pk_match_central_differences() {
    random_structures(true, "theodorsen-pk", 2);
}

/// loewy-k (with λ = 0.02 and m = ω/(QΩ) free: see `random_case`).
#[test]
fn random_blades_loewy_k_match_central_differences() {
    random_structures(true, "loewy-k", 2);
}

#[test]
fn random_blades_match_central_differences() {
    random_structures(true, "wagner-p", 6);
}

/// The command prints the table, and with --json every parameter, sorted
/// by |θ/U·dU/dθ|; --plot writes the span plot; what it does not support
/// (structural damping) is bad input (exit 2) naming the key.
#[test]
fn the_command_reports_and_refuses() {
    let dir = std::env::temp_dir().join(format!("aeroflutter-sens-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let svg = dir.join("goland.svg");
    let goland = common::case("goland.toml");
    let out = common::run(&[
        "sensitivity",
        common::s(&goland),
        "--method",
        "wagner-p",
        "--json",
        "--plot",
        svg.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", common::stderr(&out));
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let rows = doc["sensitivities"].as_array().unwrap();
    assert_eq!(rows.len(), 8);
    let sizes: Vec<f64> = rows
        .iter()
        .map(|r| r["normalised"].as_f64().unwrap().abs())
        .collect();
    assert!(sizes.windows(2).all(|w| w[0] >= w[1]));
    assert_eq!(rows[0]["parameter"], "segment 1 gj");
    assert!(std::fs::read_to_string(&svg).unwrap().contains("<svg"));
    std::fs::remove_dir_all(&dir).unwrap();
    // A sweep that ends 0.008 m/s past the flutter point (146.9716 m/s):
    // 1 % more GJ moves it by 0.74 %, so the analysis at GJ(1 + 1e-4) finds
    // no flutter point; that row is unchecked with a warning, the next one
    // (polar inertia, 0.0070 m/s) is checked, and the table stands.
    let out = common::run(&[
        "sensitivity",
        common::s(&goland),
        "--method",
        "wagner-p",
        "--set",
        "sweep.to=146.98",
        "--check",
        "2",
        "--json",
    ]);
    assert!(out.status.success(), "{}", common::stderr(&out));
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let rows = doc["sensitivities"].as_array().unwrap();
    assert_eq!(rows[0]["parameter"], "segment 1 gj");
    assert!(rows[0]["central_difference"].is_null());
    let why = rows[0]["check_failed"].as_str().unwrap();
    assert!(why.contains("no flutter point"), "{why}");
    assert!(rows[1]["central_difference"].as_f64().is_some());
    assert!(rows[1]["check_failed"].is_null());
    assert!(common::stderr(&out).contains("segment 1 gj is unchecked"));
    let couch = common::case("couch.toml");
    let e = common::exits(
        2,
        &[
            "sensitivity",
            common::s(&couch),
            "--set",
            "structure.damping=0.02",
        ],
    );
    assert!(e.contains("structure.damping"), "{e}");
}
