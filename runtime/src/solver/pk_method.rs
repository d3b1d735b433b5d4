//! The p-k method, as NASTRAN's PK: at each sweep point, each mode's
//! frequency is iterated until the aerodynamics are evaluated at the mode's
//! own frequency.
//!
//! The harmonic force F(iω) = F_R + i F_I is continued to p = σ + iω as
//! F(p) ≈ F_R + (p/ω) F_I, which is exact on the imaginary axis and gives
//! aerodynamic damping below the flutter speed:
//!   M q̈ − (F_I/ω) q̇ + (K − F_R) q = 0.

use super::iteration::{iterate, iterate_one, FrequencyDependent, Iteration};
use super::{Plant, Root, RootSolver};
use crate::aero::HarmonicAero;
use crate::error::AnalysisError;
use crate::operating::Operating;
use crate::structure::Structure;
use crate::tracking::Candidate;
use faer::Mat;

pub struct PkMethod<'a> {
    pub plant: &'a dyn Plant,
    pub aero: &'a dyn HarmonicAero,
}

/// Convergence of each mode's frequency: relative change 1e-9, 60 solves.
const SETTINGS: Iteration = Iteration {
    tolerance: 1e-9,
    max_iterations: 60,
};

/// The p-k problem at one sweep point.
struct Point<'a> {
    structure: &'a Structure,
    aero: &'a dyn HarmonicAero,
    at: Operating,
}

impl FrequencyDependent for Point<'_> {
    /// All roots of the state matrix with the aerodynamics frozen at ω.
    fn roots_at(&self, parameter: f64, omega: f64) -> Result<Vec<Root>, AnalysisError> {
        let (mass, stiffness) = (&self.structure.mass, &self.structure.stiffness);
        let n = mass.nrows();
        let f = self.aero.force(omega, &self.at);
        let stiff = Mat::<f64>::from_fn(n, n, |i, j| stiffness[(i, j)] - f[(i, j)].re);
        let damp = Mat::<f64>::from_fn(n, n, |i, j| -f[(i, j)].im / omega);
        super::p_method::second_order_roots(mass, &damp, &stiff, parameter)
    }
}

impl PkMethod<'_> {
    /// `f` applied to the p-k problem at a sweep point; the roots it returns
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

impl RootSolver for PkMethod<'_> {
    fn needs_hint(&self) -> bool {
        true
    }

    /// Each mode's root with the aerodynamics at its own frequency
    /// ([`super::iteration`]); a mode whose root is lost (an overdamped pair
    /// has no frequency to iterate on) or does not settle is left out, and
    /// tracking reports the gap.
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
