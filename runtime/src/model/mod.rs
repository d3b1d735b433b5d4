//! A case made ready for analysis: its span integrator and shape functions,
//! checked to be well enough conditioned for f64.

pub mod basis;
pub mod fan;
pub mod modes;
pub mod operating;
pub mod parameter;
pub mod structure;

use crate::case::{BasisKind, Case, ExpansionMethod, Kind};
use crate::error::{AnalysisError, InputError};
use crate::linalg;
use crate::model::basis::{Basis, Integrator};
use crate::model::modes::{natural_modes, Mode};
use crate::model::structure::Structure;

/// The smallest reciprocal condition number 1/κ₂ of the mass and stiffness
/// matrices (as [`linalg::symmetric_rcond`] measures it: Jacobi-scaled, as the
/// solvers factor them) that a case may have. Below it the case is refused as
/// bad input before anything is solved: the eigensolvers and the K⁻¹ and M⁻¹
/// of the k, modified k and p methods then lose all but a few digits, and the
/// monomial basis gave false flutter points (Goland, 11 + 11, wagner-p: 39 of
/// them) or "no flutter" after hundreds of singular solves (12 + 12).
///
/// Measured with n + n terms, rcond(M) (K is at the nominal rotor speed):
///
/// | n                      | 4      | 6       | 7       | 8       | 9       | 10      | 11      | 12      |
/// |------------------------|--------|---------|---------|---------|---------|---------|---------|---------|
/// | Goland, monomial       | 1.4e-6 | 6.4e-10 | 1.5e-11 | 3.9e-13 | 1.0e-14 | 2.7e-16 | 7.3e-18 | 0       |
/// | Goland hinged, 30 rad/s| 4.5e-6 | 4.6e-9  | 1.3e-10 | 3.5e-12 | 9.8e-14 | 2.8e-15 | 7.8e-17 | 1.5e-18 |
/// | Couch, 203 rpm         | 9.6e-7 | 9.3e-10 | 3.2e-11 | 9.4e-13 | 2.4e-14 | 6.1e-16 | 1.2e-17 | 6.8e-18 |
/// | NREL 5 MW, 12.1 rpm    | 7.0e-6 | 3.7e-9  | 9.6e-11 | 3.4e-12 | 1.3e-13 | 4.3e-15 | 1.3e-16 | 6.7e-18 |
///
/// and from 13 terms on 0 (not positive definite in f64), except NREL 13 + 13
/// at 4.9e-18. The largest relative error of the six lowest natural
/// frequencies (the modes the flutter analyses track) against the Legendre
/// basis at the same term counts is at most 4e-8 in every configuration at or
/// above 9.8e-14, and reaches 5e-7 at 2.4e-14 (Couch 9 + 9) and 5e-6 at
/// 6.1e-16 (Couch 10 + 10); over all bending and torsion counts 1..16 that
/// this threshold accepts it is at most 1.4e-7 (Goland 8 + 1), and the test
/// `every_accepted_basis_gives_the_legendre_frequencies` holds it below 1e-6.
/// Goland's wagner-p flutter point is 146.9716 m/s at 6, 8 and 9 terms in
/// both bases and moves by 1.6e-5 at 10 monomial terms.
///
/// For the monomial basis rcond(K) is at least 30 times rcond(M) (K's
/// functions are the derivatives, of lower degree), and for Legendre at least
/// twice, so M is the binding check; K is checked too because the k and
/// modified k methods solve K⁻¹(M + A). rcond(K(Ω)) changes by less than 3×
/// from 1 to 600 rpm (Couch, hinged Goland) and 1 to 40 rpm (NREL). The
/// Wagner lag-state matrix E_z that the p method also inverts (the lag
/// functions of eq. 3-43 are the torsion family) measured at least as well
/// conditioned as M in every accepted configuration (NREL 9 + 9: 2.5e-13
/// against 1.3e-13). The Legendre basis stays at or above 5.7e-8 (Goland
/// 16 + 16) for M and 1.3e-7 for K at every term count to 16; Galerkin 2 + 2
/// at 0.3.
///
/// 5e-14 sits a factor 2 from the nearest measurements on either side
/// (Couch 9 + 9 refused, the hinged Goland 9 + 9 accepted) and 8 times below
/// Table 5.2's Goland 8 + 8 monomial run, which it must accept.
pub const MIN_RCOND: f64 = 5e-14;

pub struct Model<'a> {
    pub case: &'a Case,
    pub integrator: Integrator<'a>,
    pub basis: Basis,
}

impl<'a> Model<'a> {
    /// The model of a case, refused (bad input) when its matrices are too
    /// ill-conditioned for f64 — see [`MIN_RCOND`]. Every command that builds
    /// the structure comes through here, so the check runs before any solve.
    pub fn new(case: &'a Case) -> Result<Self, InputError> {
        let model = Model {
            case,
            integrator: Integrator::new(&case.span),
            basis: Basis::for_case(case),
        };
        model.check_conditioning()?;
        Ok(model)
    }

    /// Refuses a basis and term count whose M or K has 1/κ₂ below
    /// [`MIN_RCOND`].
    ///
    /// M does not depend on the rotor speed (eqs. 3-22..3-25, and 4-11..4-14
    /// for the rotor), so one check covers every sweep point. K(Ω)
    /// does, through the centrifugal terms of eqs. 4-15..4-18; it is checked
    /// at the nominal speed Ω0 (0 for a wing). At Ω = 0 a hinged blade's K is
    /// singular for a physical reason, its rigid flap mode, not the basis's;
    /// and the basis enters K(Ω) through the same functions at every Ω, which
    /// is why rcond(K) changes by less than 3× over the speeds measured.
    fn check_conditioning(&self) -> Result<(), InputError> {
        let s = self.structure(self.nominal_rotor_speed());
        let e = &self.case.expansion;
        for (what, matrix) in [("mass", &s.mass), ("stiffness", &s.stiffness)] {
            let rcond = linalg::symmetric_rcond(matrix.as_ref()).map_err(|err| {
                InputError::new(
                    &self.case.file,
                    None,
                    None,
                    format!("the {what} matrix of this structure cannot be used ({err})"),
                )
            })?;
            if rcond >= MIN_RCOND {
                continue;
            }
            let terms = format!(
                "{} + {} terms (expansion.bending_terms, expansion.torsion_terms)",
                e.bending_terms, e.torsion_terms
            );
            let found = if rcond > 0.0 {
                format!("the {what} matrix has reciprocal condition number {rcond:.1e}, below {MIN_RCOND:.0e}")
            } else {
                format!("the {what} matrix is not even positive definite in f64")
            };
            return Err(match (e.method, e.basis) {
                (ExpansionMethod::RayleighRitz, BasisKind::Monomial) => InputError::new(
                    &self.case.file,
                    Some("expansion.basis"),
                    None,
                    format!(
                        "the monomial basis with {terms} is too ill-conditioned for f64: {found}, so the results would be round-off; set basis = \"legendre\", which spans the same space and stays well conditioned, or use fewer terms"
                    ),
                ),
                _ => InputError::new(
                    &self.case.file,
                    None,
                    None,
                    format!(
                        "with {terms}, {found}: the section data, not the basis, are at fault (the polar inertia about the elastic axis must exceed mass_per_length × cg_offset², and ei and gj must be positive)"
                    ),
                ),
            });
        }
        Ok(())
    }

    /// The nominal rotor speed Ω0 (rad/s), 0 for a wing.
    pub fn nominal_rotor_speed(&self) -> f64 {
        match self.case.kind {
            Kind::Wing => 0.0,
            Kind::Rotor { rotor_speed, .. } => rotor_speed,
        }
    }

    /// M and K at rotor speed Ω (rad/s).
    pub fn structure(&self, rotor_speed: f64) -> Structure {
        Structure::assemble(&self.integrator, self.basis, rotor_speed)
    }

    /// Natural modes at rotor speed Ω (rad/s).
    pub fn modes(&self, rotor_speed: f64) -> Result<Vec<Mode>, AnalysisError> {
        natural_modes(&self.structure(rotor_speed))
    }
}
