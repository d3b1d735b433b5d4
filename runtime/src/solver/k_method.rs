//! The k method (eqs. 3-33..3-35): harmonic motion with artificial
//! structural damping g, one complex eigenproblem per reduced frequency.
//!
//! With the aerodynamic force F(ω, U) = ω² Ã(k) of harmonic motion,
//! −ω²Mq + (1 + ig)Kq = Fq becomes (M + Ã(k)) q = λ K q with
//! λ = (1 + ig)/ω², so ω = 1/√Re λ, g = Im λ/Re λ and U = b_ref ω/k.
//! The damping is meaningful only where g = 0: the flutter point.
//!
//! The sweep parameter is the reduced velocity 1/k, which grows with U.
//! It applies where the aerodynamics depend on ω and U through k alone: a
//! structure at rest in a uniform stream (a wing); a rotating blade, whose
//! k varies along the span, runs the modified k method.

use super::{Plant, Root, RootSolver};
use crate::aero::HarmonicAero;
use crate::error::AnalysisError;
use crate::linalg;
use faer::{c64, Mat};

pub struct KMethod<'a> {
    pub plant: &'a dyn Plant,
    pub aero: &'a dyn HarmonicAero,
    /// b_ref, m: the half chord that defines k.
    pub reference_half_chord: f64,
}

impl RootSolver for KMethod<'_> {
    fn roots(
        &self,
        reduced_velocity: f64,
        _hint: Option<&[Option<Root>]>,
    ) -> Result<Vec<Root>, AnalysisError> {
        let b = self.reference_half_chord;
        let at = self.plant.operating(b * reduced_velocity);
        let structure = self.plant.structure(&at);
        let (mass, stiffness) = (&structure.mass, &structure.stiffness);
        let n = mass.nrows();
        // At fixed k, F(ω, bω/k) / ω² does not depend on ω: evaluate at ω = 1.
        let a = self.aero.force(1.0, &at);
        let rhs = Mat::<c64>::from_fn(n, n, |i, j| c64::new(mass[(i, j)], 0.0) + a[(i, j)]);
        let k = Mat::<c64>::from_fn(n, n, |i, j| c64::new(stiffness[(i, j)], 0.0));
        let pencil = linalg::solve_complex(k.as_ref(), rhs.as_ref()).map_err(|e| {
            AnalysisError(format!(
                "the k-method pencil at 1/k = {reduced_velocity:.4} is singular ({e})"
            ))
        })?;
        let eig = linalg::eig_complex(pencil.as_ref()).map_err(|e| {
            AnalysisError(format!(
                "the k-method eigenproblem at 1/k = {reduced_velocity:.4} failed ({e})"
            ))
        })?;
        let mut roots = Vec::with_capacity(n);
        for (i, lambda) in eig.values.iter().enumerate() {
            if lambda.re.is_nan() || lambda.re <= 0.0 {
                continue;
            }
            let omega = 1.0 / lambda.re.sqrt();
            roots.push(Root {
                speed: b * omega * reduced_velocity,
                frequency: omega,
                damping: lambda.im / lambda.re,
                sigma: None,
                reduced_frequency: Some(1.0 / reduced_velocity),
                shape: (0..n).map(|r| eig.vectors[(r, i)]).collect(),
            });
        }
        Ok(roots)
    }
}
