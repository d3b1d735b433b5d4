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

use super::iteration::{iterate, iterate_one, FrequencyDependent, Iteration};
use super::k_method::HarmonicAero;
use super::{Root, RootSolver, StartModes};
use crate::error::AnalysisError;
use crate::linalg;
use crate::tracking::Candidate;
use faer::{c64, Mat};

/// Convergence of each mode's frequency: relative change 1e-8, 40 solves.
const SETTINGS: Iteration = Iteration {
    tolerance: 1e-8,
    max_iterations: 40,
};

pub struct ModifiedK<'a> {
    pub mass: &'a Mat<f64>,
    pub stiffness: &'a Mat<f64>,
    /// F(ω, parameter) with −ω²Mq + Kq = Fq.
    pub aero: &'a dyn HarmonicAero,
    pub start: &'a StartModes,
}

impl ModifiedK<'_> {
    /// All roots of eq. 4-24 with the aerodynamics evaluated at ω.
    pub fn roots_at(&self, parameter: f64, omega: f64) -> Result<Vec<Root>, AnalysisError> {
        let n = self.mass.nrows();
        let f = self.aero.force(omega, parameter);
        let w2 = omega * omega;
        let rhs = Mat::<c64>::from_fn(n, n, |i, j| {
            c64::new(self.mass[(i, j)], 0.0) + f[(i, j)] / w2
        });
        let k = Mat::<c64>::from_fn(n, n, |i, j| c64::new(self.stiffness[(i, j)], 0.0));
        let pencil = linalg::solve_complex(k.as_ref(), rhs.as_ref()).map_err(|e| {
            AnalysisError(format!(
                "the stiffness matrix at {parameter:.4} is singular ({e})"
            ))
        })?;
        let eig = linalg::eig_complex(pencil.as_ref()).map_err(|e| {
            AnalysisError(format!(
                "the modified-k eigenproblem at {parameter:.4} failed ({e})"
            ))
        })?;
        let mut roots = Vec::with_capacity(n);
        for (i, lambda) in eig.values.iter().enumerate() {
            if lambda.re.is_nan() || lambda.re <= 0.0 {
                continue;
            }
            roots.push(Root {
                speed: parameter,
                frequency: 1.0 / lambda.re.sqrt(),
                damping: lambda.im / lambda.re,
                sigma: None,
                reduced_frequency: None,
                shape: (0..n).map(|r| eig.vectors[(r, i)]).collect(),
            });
        }
        Ok(roots)
    }
}

impl FrequencyDependent for ModifiedK<'_> {
    fn roots_at(&self, parameter: f64, omega: f64) -> Result<Vec<Root>, AnalysisError> {
        ModifiedK::roots_at(self, parameter, omega)
    }
}

impl RootSolver for ModifiedK<'_> {
    fn needs_hint(&self) -> bool {
        true
    }

    fn roots(
        &self,
        parameter: f64,
        hint: Option<&[Option<Root>]>,
    ) -> Result<Vec<Root>, AnalysisError> {
        iterate(self, parameter, self.start, hint, SETTINGS)
    }

    fn root_of(&self, parameter: f64, target: &Candidate) -> Result<Option<Root>, AnalysisError> {
        iterate_one(self, parameter, target, SETTINGS)
    }
}
