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
use super::k_method::{pencil_roots, pencil_values};
use super::{Plant, Root};
use crate::aero::HarmonicAero;
use crate::error::AnalysisError;
use crate::linalg;
use faer::{c64, Mat};

/// Convergence of each mode's frequency: relative change 1e-8, 40 solves.
pub(super) const SETTINGS: Iteration = Iteration {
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

/// A = F(ω)/ω² of eq. 4-24 at a point.
fn aerodynamic_matrix(p: &HarmonicPoint, omega: f64) -> Mat<c64> {
    let w2 = omega * omega;
    let f = p.aero.force(omega, &p.at);
    Mat::from_fn(f.nrows(), f.ncols(), |i, j| f[(i, j)] / w2)
}

fn failed(parameter: f64, source: crate::linalg::LinalgError) -> AnalysisError {
    AnalysisError::ModifiedKEigenproblem { parameter, source }
}

/// The (ω, g) of every root of eq. 4-24 with the aerodynamics evaluated at
/// ω, without the shapes: those of [`roots_at`] bit for bit, in its order.
pub(super) fn values_at(
    p: &HarmonicPoint,
    parameter: f64,
    omega: f64,
) -> Result<Vec<(f64, f64)>, AnalysisError> {
    let (mass, stiffness) = (&p.structure.mass, &p.structure.stiffness);
    let a = aerodynamic_matrix(p, omega);
    pencil_values(mass, stiffness, &p.hysteretic_damping, &a).map_err(|e| failed(parameter, e))
}

/// Eq. 4-24 at one sweep point in the structure's natural modes Φ
/// (Φᵀ M Φ = I, Φᵀ K Φ = diag ω_j²): with q = Φ y it reads
/// (I + Φᵀ A Φ) y = λ Φᵀ (K + iD) Φ y, and where Φᵀ (K + iD) Φ = diag d_j
/// (D = 0, g K or the per-mode form, [`crate::model::structure::Structure::hysteretic_damping`])
/// λ are the eigenvalues of diag(1/d_j) (I + Φᵀ A Φ): a standard
/// eigenproblem, about a third of the QZ work of [`values_at`], with the
/// modes solved once per point and only Φᵀ A(ω) Φ formed per ω.
pub(super) struct ModalPencil {
    phi: Mat<c64>,
    inverse_stiffness: Vec<c64>,
}

/// An off-diagonal entry of Φᵀ D Φ above this share of its largest diagonal
/// entry is not the modal form: the point is solved by QZ.
const MODAL_DAMPING: f64 = 1e-10;

impl ModalPencil {
    /// The modes of the point, `None` where they do not diagonalise K + iD
    /// or a mode has ω_j² ≤ 0 (a rigid or unstable structure).
    pub(super) fn new(p: &HarmonicPoint) -> Option<Self> {
        let (mass, stiffness) = (&p.structure.mass, &p.structure.stiffness);
        let (omega2, phi) = linalg::sym_generalized_eig(stiffness.as_ref(), mass.as_ref()).ok()?;
        if !omega2.iter().all(|&w| w > 0.0 && w.is_finite()) {
            return None;
        }
        let d = phi.transpose() * &p.hysteretic_damping * &phi;
        let n = omega2.len();
        let largest = (0..n).map(|j| d[(j, j)].abs()).fold(0.0, f64::max);
        let diagonal =
            (0..n).all(|i| (0..n).all(|j| i == j || d[(i, j)].abs() <= MODAL_DAMPING * largest));
        if !diagonal {
            return None;
        }
        Some(ModalPencil {
            phi: Mat::from_fn(n, n, |i, j| c64::new(phi[(i, j)], 0.0)),
            inverse_stiffness: (0..n)
                .map(|j| c64::new(1.0, 0.0) / c64::new(omega2[j], d[(j, j)]))
                .collect(),
        })
    }

    /// The (ω, g) of every root of eq. 4-24 with the aerodynamics at ω:
    /// those of [`values_at`] to rounding, in another order.
    pub(super) fn values_at(
        &self,
        p: &HarmonicPoint,
        parameter: f64,
        omega: f64,
    ) -> Result<Vec<(f64, f64)>, AnalysisError> {
        let a = aerodynamic_matrix(p, omega);
        let modal = self.phi.transpose() * &a * &self.phi;
        let n = modal.nrows();
        let b = Mat::<c64>::from_fn(n, n, |i, j| {
            let identity = if i == j { 1.0 } else { 0.0 };
            self.inverse_stiffness[i] * (modal[(i, j)] + c64::new(identity, 0.0))
        });
        let values = linalg::eigenvalues_complex(b.as_ref()).map_err(|e| failed(parameter, e))?;
        Ok(values
            .iter()
            .filter(|l| l.re > 0.0 && l.re.is_finite() && l.im.is_finite())
            .map(|l| (1.0 / l.re.sqrt(), l.im / l.re))
            .collect())
    }
}

/// All roots of eq. 4-24 with the aerodynamics evaluated at ω.
pub(super) fn roots_at(
    p: &HarmonicPoint,
    parameter: f64,
    omega: f64,
) -> Result<Vec<Root>, AnalysisError> {
    let (mass, stiffness) = (&p.structure.mass, &p.structure.stiffness);
    let a = aerodynamic_matrix(p, omega);
    let roots = pencil_roots(mass, stiffness, &p.hysteretic_damping, &a)
        .map_err(|e| failed(parameter, e))?;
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
