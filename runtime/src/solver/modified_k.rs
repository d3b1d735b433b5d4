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

use super::iteration::{HarmonicPoint, Iterated, Iteration};
use super::k_method::pencil_roots;
use super::{Plant, Root};
use crate::aero::HarmonicAero;
use crate::error::AnalysisError;
use faer::Mat;

/// Convergence of each mode's frequency: relative change 1e-8, 40 solves.
const SETTINGS: Iteration = Iteration {
    tolerance: 1e-8,
    max_iterations: 40,
};

/// The modified k method over a plant and a harmonic theory F(ω) with
/// −ω²Mq + Kq = Fq.
pub fn modified_k<'a>(plant: &'a dyn Plant, aero: &'a dyn HarmonicAero) -> Iterated<'a> {
    Iterated::new(
        plant, aero, roots_at,
        // A full solve at every iterate. Newton steps on each eigenpair (as
        // the p-k method takes) agree to 1e-9 on Couch's blade and make it
        // 2.4× faster, but where the iteration has two solutions per mode
        // they settle on other solutions than the validated full solves:
        // NREL 5 MW loewy-k (Loewy's wake near resonance) gains two flutter
        // points, 28.49 and 35.97 rpm, and the IEA 15 MW blade's third
        // theodorsen-k point moves from 22.26 to 22.63 rpm.
        None, SETTINGS,
    )
}

/// All roots of eq. 4-24 with the aerodynamics evaluated at ω.
fn roots_at(p: &HarmonicPoint, parameter: f64, omega: f64) -> Result<Vec<Root>, AnalysisError> {
    let (mass, stiffness) = (&p.structure.mass, &p.structure.stiffness);
    let w2 = omega * omega;
    let f = p.aero.force(omega, &p.at);
    let a = Mat::from_fn(f.nrows(), f.ncols(), |i, j| f[(i, j)] / w2);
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

#[cfg(test)]
mod tests {
    use crate::case::{self, FlutterSettings};
    use crate::model::Model;
    use crate::problem::FlutterProblem;
    use std::path::Path;

    /// Couch's blade (loewy-k, the modified k method): a point solved again
    /// with the same hint costs no eigen solve and gives the first solve's
    /// roots bit for bit, which a fresh solver also gives; once four other
    /// points have been solved the point's solves are dropped and it is
    /// solved afresh, to the same roots.
    #[test]
    fn a_point_solved_again_repeats_no_solve() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../cases/couch.toml");
        let case = case::load(&path, &[]).expect("the shipped case loads");
        let model = Model::new(&case).expect("well conditioned");
        let settings = FlutterSettings::of(&case).expect("valid");
        let problem = FlutterProblem::new(&model, settings).expect("a problem");
        let parameters = problem.parameters();
        let solver = problem.root_solver().expect("loewy-k has a solver");
        let solves = || solver.work().expect("an iterated solver").full_solves;
        let p = parameters[parameters.len() / 2];
        let first = solver.roots(p, None).expect("roots");
        let spent = solves();
        assert!(spent > 0);
        assert_eq!(solver.roots(p, None).expect("roots"), first);
        assert_eq!(solves(), spent, "the repeated point solved again");
        let fresh = problem.root_solver().expect("a solver");
        assert_eq!(fresh.roots(p, None).expect("roots"), first);
        for &q in &parameters[..4] {
            solver.roots(q, None).expect("roots");
        }
        let before = solves();
        assert_eq!(solver.roots(p, None).expect("roots"), first);
        assert!(solves() > before, "an evicted point was not solved afresh");
    }
}
