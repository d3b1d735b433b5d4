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
use super::k_method::pencil_roots;
use super::{Plant, Root, RootSolver};
use crate::aero::HarmonicAero;
use crate::error::AnalysisError;
use crate::operating::Operating;
use crate::structure::Structure;
use crate::tracking::Candidate;
use faer::Mat;

/// Convergence of each mode's frequency: relative change 1e-8, 40 solves.
const SETTINGS: Iteration = Iteration {
    tolerance: 1e-8,
    max_iterations: 40,
};

pub struct ModifiedK<'a> {
    pub plant: &'a dyn Plant,
    /// F(ω) with −ω²Mq + Kq = Fq.
    pub aero: &'a dyn HarmonicAero,
}

/// The modified-k problem at one sweep point.
struct Point<'a> {
    structure: &'a Structure,
    aero: &'a dyn HarmonicAero,
    at: Operating,
}

impl FrequencyDependent for Point<'_> {
    /// All roots of eq. 4-24 with the aerodynamics evaluated at ω.
    fn roots_at(&self, parameter: f64, omega: f64) -> Result<Vec<Root>, AnalysisError> {
        let (mass, stiffness) = (&self.structure.mass, &self.structure.stiffness);
        let w2 = omega * omega;
        let f = self.aero.force(omega, &self.at);
        let a = Mat::from_fn(f.nrows(), f.ncols(), |i, j| f[(i, j)] / w2);
        let roots = pencil_roots(mass, stiffness, &a).map_err(|e| {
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
}

impl ModifiedK<'_> {
    /// `f` applied to the problem at a sweep point; the roots it returns
    /// placed on the sweep.
    fn at<T>(
        &self,
        parameter: f64,
        f: impl FnOnce(&Point) -> Result<T, AnalysisError>,
        roots: impl FnOnce(&mut T) -> &mut [Root],
    ) -> Result<T, AnalysisError> {
        let at = self.plant.operating(parameter);
        let structure = self.plant.structure(&at);
        let mut out = f(&Point {
            structure: &structure,
            aero: self.aero,
            at,
        })?;
        self.plant.place(&at, roots(&mut out));
        Ok(out)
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
        self.at(
            parameter,
            |p| iterate(p, parameter, self.plant.start(), hint, SETTINGS),
            |r| r.as_mut_slice(),
        )
    }

    fn root_of(&self, parameter: f64, target: &Candidate) -> Result<Option<Root>, AnalysisError> {
        self.at(
            parameter,
            |p| iterate_one(p, parameter, target, SETTINGS),
            |r| r.as_mut_slice(),
        )
    }
}
