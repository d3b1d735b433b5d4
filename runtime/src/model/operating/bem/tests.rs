//! The BEM flow against the closed forms of momentum theory (Leishman,
//! *Principles of Helicopter Aerodynamics*, eqs. 3.59, 3.83 and 3.126;
//! Betz's limit; Buhl's high-induction thrust), and the uniqueness of each
//! bracketed root.

use super::*;
use crate::case::section::Section;
use proptest::prelude::*;

/// A blade of constant chord c from r = root to R.
fn span(root: f64, radius: f64, chord: f64) -> Span {
    Span::uniform(root, radius, Section::unit(chord))
}

fn helicopter(collective_deg: f64, twist_deg: f64, climb_speed: f64) -> RotorOperating {
    RotorOperating {
        state: RotorState::Helicopter {
            collective_pitch: collective_deg.to_radians(),
            twist: twist_deg.to_radians(),
            climb_speed,
        },
        inflow: InflowSource::Bem,
        tip_loss: false,
        rated_rotor_speed: None,
    }
}

fn turbine(wind_speed: f64, pitch_deg: f64, twist_deg: f64) -> RotorOperating {
    RotorOperating {
        state: RotorState::WindTurbine {
            wind_speed,
            pitch: pitch_deg.to_radians(),
            twist: twist_deg.to_radians(),
        },
        inflow: InflowSource::Bem,
        tip_loss: true,
        rated_rotor_speed: None,
    }
}

/// The closed form of BEM in hover without tip loss, r̄ and λ over R:
/// λ(r) = (σa/16)[√(1 + 32θr̄/(σa)) − 1] (Leishman eq. 3.83 at λ_c = 0),
/// at every station of the span integrals, to 1e-13.
#[test]
fn hover_inflow_is_the_closed_form_at_every_station() {
    let s = span(0.5, 8.0, 0.45);
    let blade = Blade {
        span: &s,
        blades: 4,
        lift_slope: 5.7,
    };
    let sa = 4.0 * 0.45 * 5.7 / (PI * 8.0);
    let op = helicopter(9.0, -8.0, 0.0);
    let flow = op.flow(&blade, 27.0, 1.225).unwrap();
    assert!(flow.stations.len() >= 24);
    for st in &flow.stations {
        let x = st.r / 8.0;
        let theta = op.pitch_at(x);
        let want = sa / 16.0 * ((1.0 + 32.0 * theta * x / sa).sqrt() - 1.0);
        assert!(
            (st.inflow_ratio - want).abs() < 1e-13,
            "r = {}: {} vs {want}",
            st.r,
            st.inflow_ratio
        );
        assert_eq!(st.tip_loss, 1.0);
    }
}

/// The ideal twist θ(r̄) r̄ = θ_t gives a uniform inflow (Leishman eq. 3.59:
/// λ = √(C_T/2) everywhere, with λ the same closed form at θr̄ = θ_t).
#[test]
fn the_ideal_twist_gives_a_uniform_inflow() {
    let (sa, theta_tip) = (0.45f64, 0.12f64);
    let want = sa / 16.0 * ((1.0 + 32.0 * theta_tip / sa).sqrt() - 1.0);
    for i in 1..=40 {
        let x = f64::from(i) / 40.0;
        let l = hover_inflow(0.0, x, sa, theta_tip / x, None);
        assert!((l - want).abs() < 1e-14, "r̄ = {x}: {l} vs {want}");
    }
}

/// In axial climb λ = √((σa/16 − λ_c/2)² + σaθr̄/8) − (σa/16 − λ_c/2)
/// (Leishman eq. 3.85), and climb raises the total inflow.
#[test]
fn climb_inflow_is_the_closed_form() {
    let sa = 0.5;
    for &climb in &[0.0, 0.01, 0.03] {
        for &(x, theta) in &[(0.3, 0.2), (0.75, 0.12), (0.98, 0.05)] {
            let l = hover_inflow(climb, x, sa, theta, None);
            let p = sa / 16.0 - climb / 2.0;
            let want = (p * p + sa * theta * x / 8.0).sqrt() - p;
            assert!((l - want).abs() < 1e-14, "{climb} {x}: {l} vs {want}");
        }
    }
    assert_eq!(hover_inflow(0.1, 0.5, sa, 0.1, None), 0.1);
}

/// The uniform momentum option: for a constant chord from the axis and a
/// linear twist, C_T = (σa/2)(θ_0.75/3 − λ/2) (Leishman eq. 3.59) and
/// λ = √(C_T/2) (hover momentum); the flow reports that C_T, T = C_T ρπR²(ΩR)²
/// and the induced power C_Pi = λ C_T.
#[test]
fn uniform_momentum_is_the_textbook_hover() {
    let s = span(0.0, 6.0, 0.3);
    let blade = Blade {
        span: &s,
        blades: 3,
        lift_slope: 2.0 * PI,
    };
    let sigma = 3.0 * 0.3 / (PI * 6.0);
    let mut op = helicopter(8.0, -10.0, 0.0);
    op.inflow = InflowSource::Momentum;
    let flow = op.flow(&blade, 40.0, 1.2).unwrap();
    let lambda = flow.inflow_ratio_75;
    let theta = 8f64.to_radians();
    let ct = sigma * 2.0 * PI / 2.0 * (theta / 3.0 - lambda / 2.0);
    assert!((ct - 2.0 * lambda * lambda).abs() < 1e-15, "{ct}");
    assert!((flow.thrust_coefficient - ct).abs() < 1e-14);
    let q = 1.2 * PI * 36.0 * 240.0 * 240.0;
    assert!((flow.thrust - ct * q).abs() < 1e-9 * flow.thrust);
    assert!((flow.power_coefficient - lambda * ct).abs() < 1e-15);
    assert!(flow.stations.iter().all(|s| s.inflow_ratio == lambda));
}

/// Prandtl's factor rises to 1 as the blade count grows (f grows like Q),
/// and the tip-loss BEM inflow at fixed solidity tends to the one without.
#[test]
fn tip_loss_vanishes_with_many_blades() {
    let mut last = 0.0;
    assert!(prandtl_tip_loss(4, 0.95, 0.08) > prandtl_tip_loss(2, 0.95, 0.08));
    for q in [2, 4, 8, 16, 64, 256, 1024] {
        let f = prandtl_tip_loss(q, 0.95, 0.08);
        assert!(f >= last && f <= 1.0, "Q = {q}: {f}");
        last = f;
    }
    assert!(1.0 - last < 1e-12);
    assert_eq!(prandtl_tip_loss(3, 1.0, 0.1), 0.0);
    let (sa, x, theta) = (0.4, 0.9, 0.1);
    let free = hover_inflow(0.0, x, sa, theta, None);
    let mut gap = f64::INFINITY;
    for q in [2, 8, 32, 128, 512] {
        let g = (hover_inflow(0.0, x, sa, theta, Some(q)) - free).abs();
        assert!(g < gap || g == 0.0, "Q = {q}: {g}");
        gap = g;
    }
    assert!(gap < 1e-12, "{gap}");
}

/// A blade resembling the NREL 5 MW one at its rated point (R = 61.5 m,
/// three blades, 12.1 rpm, 11.4 m/s).
fn rated_turbine(pitch_deg: f64, wind_speed: f64, rpm: f64) -> (RotorFlow, Span) {
    let s = span(1.5, 61.5, 3.5);
    let blade = Blade {
        span: &s,
        blades: 3,
        lift_slope: 2.0 * PI,
    };
    let flow = turbine(wind_speed, pitch_deg, -12.0)
        .flow(&blade, rpm * PI / 30.0, 1.225)
        .unwrap();
    (flow, s)
}

/// The converged annuli balance momentum: the blade element's dC_T (from
/// the local speed W² = V²(1 − a)² + (Ωr)²(1 + a′)², not from the residual's
/// form) equals 4a(1 − a)F below a = 0.4 and Buhl's
/// 8/9 + (4F − 40/9)a + (50/9 − 4F)a² above, to 1e-10; C_P stays below
/// Betz's 16/27.
#[test]
fn wind_turbine_annuli_balance_momentum() {
    let mut buhl = 0;
    for (pitch, wind, rpm) in [(0.0, 11.4, 12.1), (2.0, 8.0, 12.1), (0.0, 5.0, 14.0)] {
        let (flow, _) = rated_turbine(pitch, wind, rpm);
        for st in &flow.stations {
            let (a, f) = (st.axial_induction, st.tip_loss);
            let want = if a <= 0.4 {
                4.0 * a * (1.0 - a) * f
            } else {
                buhl += 1;
                8.0 / 9.0 + (4.0 * f - 40.0 / 9.0) * a + (50.0 / 9.0 - 4.0 * f) * a * a
            };
            assert!(
                (st.thrust_coefficient - want).abs() < 1e-10,
                "r = {}: {} vs {want} (a = {a})",
                st.r,
                st.thrust_coefficient
            );
        }
        assert!(
            flow.power_coefficient > 0.0 && flow.power_coefficient < 16.0 / 27.0,
            "{}",
            flow.power_coefficient
        );
        assert_eq!(flow.tip_speed_ratio, Some(rpm * PI / 30.0 * 61.5 / wind));
    }
    assert!(buhl > 0, "the high-induction range was reached");
}

/// The number of sign changes of `f` on a fine grid of (lo, hi).
fn sign_changes(f: impl Fn(f64) -> f64, lo: f64, hi: f64) -> usize {
    let n = 4000;
    let values: Vec<f64> = (0..=n)
        .map(|i| f(lo + (hi - lo) * f64::from(i) / f64::from(n)))
        .collect();
    values
        .windows(2)
        .filter(|w| (w[0] < 0.0) != (w[1] < 0.0))
        .count()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    /// On random pitches, twists, wind and rotor speeds and stations: R(φ)
    /// of eq. B-8 is zero at the root to 1e-10 (relative to 1/λ_r, its
    /// scale), changes sign exactly once in (0, π/2), and the annulus
    /// balances momentum.
    #[test]
    fn the_turbine_residual_has_one_root(
        pitch_deg in 0.0..15.0f64,
        extra_deg in 0.0..20.0f64,
        wind in 3.0..25.0f64,
        rpm in 4.0..20.0f64,
        x in 0.05..0.995f64,
        chord in 1.0..5.0f64,
    ) {
        let radius = 61.5;
        let r = x * radius;
        let station = TurbineStation {
            speed_ratio: rpm * PI / 30.0 * r / wind,
            solidity: 3.0 * chord / (2.0 * PI * r),
            pitch: (pitch_deg + extra_deg * (1.0 - x)).to_radians(),
            lift_slope: 2.0 * PI,
            tip_loss: Some((3, x)),
        };
        let phi = station.inflow_angle().expect("bracketed");
        let scale = 1.0 + 1.0 / station.speed_ratio;
        prop_assert!(station.residual(phi).abs() < 1e-10 * scale);
        prop_assert_eq!(sign_changes(|p| station.residual(p), 1e-9, 0.5 * PI), 1);
    }

    /// The hover residual g(λ) of eq. B-3 is zero at the root and changes
    /// sign once on [λ_c, θr̄], with and without tip loss.
    #[test]
    fn the_hover_residual_has_one_root(
        theta in 0.01..0.3f64,
        sa in 0.05..1.0f64,
        climb in 0.0..0.05f64,
        x in 0.05..0.999f64,
        blades in 2u32..6,
        tip in proptest::bool::ANY,
    ) {
        prop_assume!(theta * x > climb);
        let tip = tip.then_some(blades);
        let l = hover_inflow(climb, x, sa, theta, tip);
        let g = |l| hover_residual(l, climb, x, sa, theta, tip);
        prop_assert!(g(l).abs() < 1e-10 * sa * theta);
        prop_assert!(l > climb && l <= theta * x);
        prop_assert_eq!(sign_changes(g, climb + 1e-12, theta * x), 1);
    }
}
