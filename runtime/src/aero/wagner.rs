//! Wagner's function in Jones's two-lag approximation (eqs. 2-16..2-24) as
//! section states, with the optional 3-D lift-slope correction of eq. 2-15.

use super::finite_state::SectionStates;
use super::theodorsen::{JONES_C1, JONES_C2, JONES_EPS1, JONES_EPS2};
use std::f64::consts::PI;

/// C_Lα of eq. 2-15 for an aspect ratio AR: 2π AR / (AR √(1 + (2/AR)²) + 2).
pub fn lift_slope(aspect_ratio: f64) -> f64 {
    2.0 * PI * aspect_ratio / (aspect_ratio * (1.0 + (2.0 / aspect_ratio).powi(2)).sqrt() + 2.0)
}

/// The lag states B₁, B₂ of eqs. 2-23, 2-24 (4-28, 4-29 on a blade): Ḃᵢ + εᵢ(U/b)Bᵢ = ẇ, with the
/// circulatory lift C_Lα ρUb (w − C₁B₁ − C₂B₂) of eq. 2-22.
pub fn jones_states(aspect_ratio: Option<f64>) -> SectionStates {
    SectionStates {
        e: vec![vec![1.0, 0.0], vec![0.0, 1.0]],
        f: vec![vec![JONES_EPS1, 0.0], vec![0.0, JONES_EPS2]],
        c: vec![1.0, 1.0],
        kappa: vec![JONES_C1, JONES_C2],
        lift_slope: aspect_ratio.map_or(2.0 * PI, lift_slope),
    }
}

/// dC_Lα/dAR of eq. 2-15, C_Lα = 2πA/(√(A² + 4) + 2) (A√(1 + (2/A)²) = √(A² + 4)).
pub fn lift_slope_derivative(aspect_ratio: f64) -> f64 {
    let a = aspect_ratio;
    let r = (a * a + 4.0).sqrt();
    2.0 * PI * ((r + 2.0) - a * a / r) / (r + 2.0).powi(2)
}

#[cfg(test)]
mod tests {
    use super::{lift_slope, lift_slope_derivative};

    /// The closed form against the slope of eq. 2-15 itself.
    #[test]
    fn lift_slope_derivative_is_the_slope_of_eq_2_15() {
        for a in [1.0, 3.0, 6.667, 20.0] {
            let h = 1e-5 * a;
            let fd = (lift_slope(a + h) - lift_slope(a - h)) / (2.0 * h);
            assert!((lift_slope_derivative(a) / fd - 1.0).abs() < 1e-8, "AR {a}");
        }
    }
}
