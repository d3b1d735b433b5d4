//! The modified k method of a rotating blade (section 4.2, Figure 1.2):
//! at each rotor (or forward) speed, each tracked mode's frequency is
//! iterated until the aerodynamic matrix is evaluated at the mode's own
//! frequency.
//!
//! With the harmonic force F(ω) of the blade (k(r) = bω/(Ωr + U∞) varies along
//! the span, so F comes from run-time quadrature), eq. 4-10 divided by −ω²
//! is eq. 4-23: (M + F(ω)/ω²) q = λ K q, λ = (1 + ig)/ω². For a mode with
//! current estimate ω_j the eigenproblem is solved, the root matched to the
//! mode gives ω = 1/√Re λ and g = Im λ/Re λ (eq. 4-25), and ω_j is updated
//! until |Δω| ≤ tol·ω ([`super::iteration`]: per mode, or by frequency rank
//! where modes meet). g is the structural damping needed for neutral motion:
//! flutter where it crosses zero upward.
//!
//! A mode whose iteration does not settle is left out of that point, and
//! tracking reports the gap.

use super::iteration::{HarmonicPoint, Iterated, Iteration, LocalForm};
use super::k_method::pencil_roots;
use super::newton::Polynomial;
use super::{Plant, Root};
use crate::aero::HarmonicAero;
use crate::error::AnalysisError;
use faer::{c64, Mat};

/// Convergence of each mode's frequency: relative change 1e-8, 40 solves.
const SETTINGS: Iteration = Iteration {
    tolerance: 1e-8,
    max_iterations: 40,
};

/// The modified k method over a plant and a harmonic theory F(ω) with
/// −ω²Mq + Kq = Fq.
pub fn modified_k<'a>(plant: &'a dyn Plant, aero: &'a dyn HarmonicAero) -> Iterated<'a> {
    Iterated::new(
        plant,
        aero,
        roots_at,
        Some(LocalForm {
            polynomial,
            // λ = (1 + ig)/ω² (eq. 4-25).
            value: |frequency, damping| c64::new(1.0, damping) / (frequency * frequency),
            root,
        }),
        SETTINGS,
    )
}

/// F(ω)/ω², the aerodynamic part of eq. 4-24's left-hand matrix.
fn aero_mass(p: &HarmonicPoint, omega: f64) -> Mat<c64> {
    let w2 = omega * omega;
    let f = p.aero.force(omega, &p.at);
    Mat::from_fn(f.nrows(), f.ncols(), |i, j| f[(i, j)] / w2)
}

/// T(λ) = (M + F(ω)/ω²) − λ(K + iD) at frozen ω (eq. 4-24), for Newton
/// steps on one root.
fn polynomial(p: &HarmonicPoint, omega: f64) -> Polynomial {
    let (mass, stiffness) = (&p.structure.mass, &p.structure.stiffness);
    let (a, d) = (aero_mass(p, omega), &p.hysteretic_damping);
    let n = mass.nrows();
    Polynomial {
        a0: Mat::from_fn(n, n, |i, j| c64::new(mass[(i, j)], 0.0) + a[(i, j)]),
        a1: Mat::from_fn(n, n, |i, j| -c64::new(stiffness[(i, j)], d[(i, j)])),
        a2: None,
    }
}

/// The root of eigenvalue λ: ω = 1/√Re λ, g = Im λ/Re λ (eq. 4-25); not an
/// oscillation (ω not finite) where Re λ ≤ 0.
fn root(lambda: c64, shape: Vec<c64>, parameter: f64) -> Root {
    Root {
        speed: parameter,
        frequency: 1.0 / lambda.re.sqrt(),
        damping: lambda.im / lambda.re,
        sigma: None,
        reduced_frequency: None,
        shape,
    }
}

/// All roots of eq. 4-24 with the aerodynamics evaluated at ω.
fn roots_at(p: &HarmonicPoint, parameter: f64, omega: f64) -> Result<Vec<Root>, AnalysisError> {
    let (mass, stiffness) = (&p.structure.mass, &p.structure.stiffness);
    let a = aero_mass(p, omega);
    let roots = pencil_roots(mass, stiffness, &p.hysteretic_damping, &a).map_err(|e| {
        AnalysisError(format!(
            "the modified-k eigenproblem at {parameter:.4} failed ({e})"
        ))
    })?;
    Ok(roots
        .into_iter()
        .map(|(frequency, damping, shape)| Root {
            speed: parameter,
            frequency,
            damping,
            sigma: None,
            reduced_frequency: None,
            shape,
        })
        .collect())
}
