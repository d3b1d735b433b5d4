//! The exact derivatives of a finite-state theory's model (Wagner/Jones,
//! Peters 2-D) for the p method's sensitivities: along the speeds by the
//! polar forms of the blocks in the speed field (`aero::polar`), along a
//! section input (ρ, b, a, C_Lα) by the generated block derivatives
//! (`aero::section_blocks`), and along the aspect ratio through the 3-D lift
//! slope C_Lα(AR) of eq. 2-15 (C_Lα enters ĉ, so the blocks are not affine
//! in it).

use super::{degrees, state_space_with, AddBlock, FiniteStateTheory};
use crate::aero::polar::polar;
use crate::aero::wagner::lift_slope_derivative;
use crate::aero::{section_blocks, StateSpace, StateSpaceDerivatives};
use crate::error::AnalysisError;
use crate::model::operating::{Operating, SpeedField};
use crate::model::parameter::{Parameter, Property};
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
        let segments = span.segments.len();
        let field = at.speed_field(span);
        let section = |range, wrt, factor| self.section_derivative(field, range, wrt, factor);
        Ok(match parameter {
            Parameter::AirDensity => section(0..segments, Input::Rho, 1.0),
            Parameter::ForwardSpeed => self.along_field(field, SpeedField { u0: 1.0, u1: 0.0 }),
            Parameter::RotorSpeed => self.along_field(
                field,
                SpeedField {
                    u0: span.root,
                    u1: span.length(),
                },
            ),
            // dC_Lα/dAR × ∂/∂C_Lα.
            Parameter::AspectRatio => {
                let a = self.model.case.analysis.aspect_ratio.unwrap_or(f64::NAN);
                section(0..segments, Input::Cla, lift_slope_derivative(a))
            }
            Parameter::Section { segment, property } => match property.structural() {
                // A structural property moves no aerodynamic block.
                Some(_) => section(0..0, Input::Rho, 1.0),
                // b = c/2.
                None if property == Property::Chord => section(segment..segment + 1, Input::B, 0.5),
                None => section(segment..segment + 1, Input::A, 1.0),
            },
        })
    }
}
