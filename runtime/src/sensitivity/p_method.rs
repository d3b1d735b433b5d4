//! The sensitivities of the p method: the state-space model of the
//! problem's theory differentiated exactly along the sweep variable and
//! every parameter — the theory's blocks by the theory itself
//! (`aero::StateSpaceDerivatives`), the structure's by the structure
//! ([`structure_derivative`](super::structure_derivative)) — and the flutter
//! root refined on Re λ(U) = 0 with its eigenvalue derivative
//! ([`eigenvalue`](super::eigenvalue)).

use super::eigenvalue::PencilRoot;
use super::{structure_derivative, sweep_parameter, Parameter};
use crate::aero::{StateSpace, StateSpaceDerivatives, Theory};
use crate::error::AnalysisError;
use crate::flutter::problem::FlutterProblem;
use crate::model::operating::Operating;
use crate::solver::Plant;
use faer::{c64, Mat};

/// A refined flutter root: Re λ = 0 at the sweep parameter `speed`.
pub(super) struct Point {
    pub(super) speed: f64,
    pub(super) root: PencilRoot,
    /// ∂λ/∂U at the point.
    pub(super) along: c64,
}

/// Differentiates the p method's model of one problem.
pub(super) struct Differentiator<'p, 'a> {
    pub(super) problem: &'p FlutterProblem<'a>,
    /// The derivatives of the problem's theory.
    pub(super) aero: &'p dyn StateSpaceDerivatives,
}

impl Differentiator<'_, '_> {
    pub(super) fn at(&self, speed: f64) -> Operating {
        self.problem.operating(speed)
    }

    /// The state-space model at a sweep parameter.
    pub(super) fn model(&self, speed: f64) -> Result<StateSpace, AnalysisError> {
        let at = self.at(speed);
        let structure = self.problem.structure(&at);
        match &self.problem.theory {
            Theory::StateSpace(aero) => aero.model(&structure, &at),
            Theory::Harmonic(_) => Err(AnalysisError::PNeedsStateSpace),
        }
    }

    /// Newton's method on Re λ(U) = 0 from the executor's flutter point
    /// (refined there to 1e-7 relative, its root near `near` = iω), with the
    /// exact ∂λ/∂U.
    pub(super) fn refine(&self, speed: f64, near: c64) -> Result<Point, AnalysisError> {
        let mut speed = speed;
        let mut near = near;
        for _ in 0..6 {
            let model = self.model(speed)?;
            let root = PencilRoot::nearest(&model, near)?;
            let along = root.derivative(&self.along_sweep(speed)?);
            if along.re == 0.0 {
                return Err(AnalysisError::RootNotCrossing);
            }
            let step = -root.value.re / along.re;
            near = root.value;
            let done = step.abs() <= 1e-13 * speed.abs();
            if done {
                return Ok(Point { speed, root, along });
            }
            speed += step;
        }
        let model = self.model(speed)?;
        let root = PencilRoot::nearest(&model, near)?;
        let along = root.derivative(&self.along_sweep(speed)?);
        Ok(Point { speed, root, along })
    }

    /// (dU_F/dθ, dω_F/dθ) of every parameter at a refined point.
    pub(super) fn slopes(
        &self,
        point: &Point,
        parameters: &[Parameter],
    ) -> Result<Vec<(f64, f64)>, AnalysisError> {
        parameters
            .iter()
            .map(|p| {
                let d = point
                    .root
                    .derivative(&self.model_derivative(point.speed, *p)?);
                let du = -d.re / point.along.re;
                Ok((du, d.im + point.along.im * du))
            })
            .collect()
    }

    /// ∂(model)/∂U along the sweep: the derivative along the parameter the
    /// sweep variable is (a wing's airspeed its U∞, a rotor's Ω or U∞).
    pub(super) fn along_sweep(&self, speed: f64) -> Result<StateSpace, AnalysisError> {
        match sweep_parameter(self.problem.settings.sweep.variable) {
            Some(parameter) => self.model_derivative(speed, parameter),
            None => Ok(zero(&self.model(speed)?)),
        }
    }

    /// ∂(model)/∂θ at a sweep parameter: the theory's blocks and the
    /// structure's M and K (a structural property's, the centrifugal ∂K/∂Ω).
    pub(super) fn model_derivative(
        &self,
        speed: f64,
        parameter: Parameter,
    ) -> Result<StateSpace, AnalysisError> {
        let at = self.at(speed);
        let mut d = self.aero.derivative(&at, parameter)?;
        if let Some(s) = structure_derivative(self.problem.model, at.rotor_speed, parameter) {
            if let Some(m) = s.mass {
                d.m = &d.m + &m;
            }
            d.k = &d.k + &s.stiffness;
        }
        Ok(d)
    }
}

/// A model's blocks, zero.
fn zero(model: &StateSpace) -> StateSpace {
    let z = |m: &Mat<f64>| Mat::zeros(m.nrows(), m.ncols());
    StateSpace {
        m: z(&model.m),
        c: z(&model.c),
        k: z(&model.k),
        d: z(&model.d),
        mz: z(&model.mz),
        cz: z(&model.cz),
        kz: z(&model.kz),
        ez: z(&model.ez),
        gz: z(&model.gz),
    }
}
