//! The p-k method, as NASTRAN's PK: at each speed, each mode's frequency is
//! iterated until the aerodynamics are evaluated at the mode's own frequency.
//!
//! The harmonic force F(iω) = F_R + i F_I is continued to p = σ + iω as
//! F(p) ≈ F_R + (p/ω) F_I, which is exact on the imaginary axis and gives
//! aerodynamic damping below the flutter speed:
//!   M q̈ − (F_I/ω) q̇ + (K − F_R) q = 0.

use super::iteration::{iterate, iterate_one, FrequencyDependent, Iteration};
use super::k_method::HarmonicAero;
use super::{Root, RootSolver};
use crate::error::AnalysisError;
use crate::tracking::Candidate;
use faer::{c64, Mat};

pub struct PkMethod<'a> {
    pub mass: &'a Mat<f64>,
    pub stiffness: &'a Mat<f64>,
    pub aero: &'a dyn HarmonicAero,
    pub reference_half_chord: f64,
    /// Natural modes to start from (frequencies in rad/s and shapes).
    pub start: &'a super::StartModes,
}

/// Convergence of each mode's frequency: relative change 1e-9, 60 solves.
const SETTINGS: Iteration = Iteration {
    tolerance: 1e-9,
    max_iterations: 60,
};

impl PkMethod<'_> {
    /// All roots of the state matrix with the aerodynamics frozen at ω.
    fn roots_at(&self, speed: f64, omega: f64) -> Result<Vec<Root>, AnalysisError> {
        let n = self.mass.nrows();
        let f = self.aero.force(omega, speed);
        let stiff = Mat::<f64>::from_fn(n, n, |i, j| self.stiffness[(i, j)] - f[(i, j)].re);
        let damp = Mat::<f64>::from_fn(n, n, |i, j| -f[(i, j)].im / omega);
        super::p_method::second_order_roots(
            self.mass,
            &damp,
            &stiff,
            speed,
            self.reference_half_chord,
        )
    }
}

impl FrequencyDependent for PkMethod<'_> {
    fn roots_at(&self, speed: f64, omega: f64) -> Result<Vec<Root>, AnalysisError> {
        PkMethod::roots_at(self, speed, omega)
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
    fn roots(&self, speed: f64, hint: Option<&[Option<Root>]>) -> Result<Vec<Root>, AnalysisError> {
        iterate(self, speed, self.start, hint, SETTINGS)
    }

    fn root_of(&self, speed: f64, target: &Candidate) -> Result<Option<Root>, AnalysisError> {
        iterate_one(self, speed, target, SETTINGS)
    }
}

impl super::Root {
    pub(crate) fn from_p(p: c64, shape: Vec<c64>, speed: f64, half_chord: f64) -> Root {
        let omega = p.im.abs();
        Root {
            speed,
            frequency: omega,
            damping: if omega > 0.0 {
                2.0 * p.re / omega
            } else {
                f64::INFINITY.copysign(p.re)
            },
            sigma: Some(p.re),
            reduced_frequency: (speed > 0.0).then(|| half_chord * omega / speed),
            shape,
        }
    }
}
