//! The p-k method, as NASTRAN's PK: at each sweep point, each mode's
//! frequency is iterated until the aerodynamics are evaluated at the mode's
//! own frequency.
//!
//! The harmonic force F(iω) = F_R + i F_I is continued to p = σ + iω as
//! F(p) ≈ F_R + (p/ω) F_I, which is exact on the imaginary axis and gives
//! aerodynamic damping below the flutter speed:
//!   M q̈ − (F_I/ω) q̇ + (K − F_R) q = 0.

use super::iteration::{HarmonicPoint, Iterated, Iteration, LocalForm};
use super::newton::Polynomial;
use super::{Plant, Root};
use crate::aero::HarmonicAero;
use crate::error::AnalysisError;
use faer::{c64, Mat};

/// Convergence of each mode's frequency: relative change 1e-9, 20 solves.
/// The secant steps converge in at most 7 on every shipped and test case;
/// an iteration still going at 20 cycles among roots (the NREL 5 MW blade's
/// mode 3, turning overdamped at 39.25 rpm, ran to the former 60: a quarter
/// of that sweep's full solves, in one thread), and the ranks then decide.
const SETTINGS: Iteration = Iteration {
    tolerance: 1e-9,
    max_iterations: 20,
};

/// The p-k method over a plant and a harmonic theory.
pub fn pk_method<'a>(plant: &'a dyn Plant, aero: &'a dyn HarmonicAero) -> Iterated<'a> {
    Iterated::new(
        plant,
        aero,
        roots_at,
        Some(LocalForm {
            polynomial,
            value: |frequency, damping| c64::new(0.5 * damping * frequency, frequency),
            root: Root::from_p,
        }),
        SETTINGS,
    )
}

/// The damping and stiffness of M q̈ + C q̇ + K q = 0 with the aerodynamics
/// frozen at ω: C = (D − F_I)/ω, K − F_R.
fn frozen(p: &HarmonicPoint, omega: f64) -> (Mat<f64>, Mat<f64>) {
    let stiffness = &p.structure.stiffness;
    let n = stiffness.nrows();
    let f = p.aero.force(omega, &p.at);
    let stiff = Mat::<f64>::from_fn(n, n, |i, j| stiffness[(i, j)] - f[(i, j)].re);
    // Hysteretic damping iD at ω is the viscous D/ω.
    let d = &p.hysteretic_damping;
    let damp = Mat::<f64>::from_fn(n, n, |i, j| (d[(i, j)] - f[(i, j)].im) / omega);
    (damp, stiff)
}

/// All roots of the state matrix with the aerodynamics frozen at ω.
fn roots_at(p: &HarmonicPoint, parameter: f64, omega: f64) -> Result<Vec<Root>, AnalysisError> {
    let (damp, stiff) = frozen(p, omega);
    super::p_method::second_order_roots(&p.structure.mass, &damp, &stiff, parameter)
}

/// T(p) = p² M + p C + K at frozen ω, for Newton steps on one root.
fn polynomial(p: &HarmonicPoint, omega: f64) -> Polynomial {
    let (damp, stiff) = frozen(p, omega);
    let complex =
        |a: &Mat<f64>| Mat::from_fn(a.nrows(), a.ncols(), |i, j| c64::new(a[(i, j)], 0.0));
    Polynomial {
        a0: complex(&stiff),
        a1: complex(&damp),
        a2: Some(complex(&p.structure.mass)),
    }
}
