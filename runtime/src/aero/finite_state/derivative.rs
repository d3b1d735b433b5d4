//! The exact derivatives of a finite-state theory's model (Wagner/Jones,
//! Peters 2-D) for the p method's sensitivities: along the speeds by the
//! polar forms of the blocks in the speed field (`aero::polar`), along a
//! section input (ρ, b, a, C_Lα) by the generated block derivatives
//! (`aero::section_blocks`; the aspect ratio through the 3-D lift slope
//! C_Lα(AR) of eq. 2-15, which enters ĉ, so the blocks are not affine in
//! it).

use super::{degrees, state_space_with, AddBlock, FiniteStateTheory};
use crate::aero::polar::polar;
use crate::aero::section_blocks::{self, Moves};
use crate::aero::{StateSpace, StateSpaceDerivatives};
use crate::error::AnalysisError;
use crate::model::operating::{Operating, SpeedField};
use crate::model::parameter::Parameter;
use crate::model::structure::Structure;
use faer::Mat;
use kernels::Input;

impl FiniteStateTheory<'_> {
    /// The aerodynamic blocks alone (an empty structure) on a speed field,
    /// each block added by `add`.
    fn blocks_on(&self, field: SpeedField, add: AddBlock) -> StateSpace {
        let model = self.model;
        let empty = Structure::zero(model.basis);
        state_space_with(
            add,
            &empty,
            &model.integrator,
            model.case.air_density,
            &field.into(),
            &self.states,
            model.basis.nt,
        )
    }

    /// ∂(aerodynamic blocks)/∂u along `delta` (per unit of it) on the speed
    /// field `field`, by the polar forms (`aero::polar`).
    fn along_field(&self, field: SpeedField, delta: SpeedField) -> StateSpace {
        let model = self.model;
        let add = |block: kernels::lifting_line::Block,
                   lag: usize,
                   inputs: &[_],
                   out: &mut Mat<f64>,
                   at| {
            model
                .integrator
                .block(&model.basis, lag, block.kernel(), inputs, out, at);
        };
        let at = |f| Ok::<_, std::convert::Infallible>(self.blocks_on(f, &add));
        match polar(field, delta, &degrees(), at) {
            Ok(d) => d,
            Err(never) => match never {},
        }
    }

    /// The blocks' derivative with respect to the section input `wrt` of
    /// the segments `range`, times `factor`.
    fn section_derivative(
        &self,
        field: SpeedField,
        range: std::ops::Range<usize>,
        wrt: Input,
        factor: f64,
    ) -> StateSpace {
        let model = self.model;
        let add = section_blocks::derivative(&model.integrator, &model.basis, range, wrt);
        let d = self.blocks_on(field, &add);
        if factor != 1.0 {
            d.scaled(&degrees(), |_| factor)
        } else {
            d
        }
    }
}

impl StateSpaceDerivatives for FiniteStateTheory<'_> {
    /// A wing's U∞ moves u₀; Ω moves u₀ by r_root and u₁ by L; a rotor's U∞
    /// moves u₀.
    fn derivative(
        &self,
        at: &Operating,
        parameter: Parameter,
    ) -> Result<StateSpace, AnalysisError> {
        let span = &self.model.case.span;
        let field = at.speed_field(span);
        Ok(match section_blocks::moves(parameter, self.model.case) {
            Moves::Speeds {
                rotor_speed,
                forward_speed,
            } => self.along_field(
                field,
                SpeedField {
                    u0: rotor_speed * span.root + forward_speed,
                    u1: rotor_speed * span.length(),
                },
            ),
            Moves::Section {
                segments,
                input,
                factor,
            } => self.section_derivative(field, segments, input, factor),
        })
    }
}
