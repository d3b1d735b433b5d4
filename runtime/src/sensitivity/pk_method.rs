//! The sensitivities of the p-k and k methods (and of the modified k method
//! of a blade) on a harmonic theory, on wings and blades.
//!
//! At a p-k flutter point p = iω, so the p-k equation is the harmonic one,
//!   T(ω, U, θ) x = (−ω²M + K − F(ω, U)) x = 0,
//! with F the theory's force (the strip loads of eqs. 3-15..3-20 at
//! k = bω/U; on a blade eqs. 4-19..4-22 at k(r) = bω/U(r), U = Ωr + U∞ of
//! eq. 4-30, and K(Ω) with its centrifugal terms; U is then the sweep
//! variable Ω or U∞). With μ the
//! eigenvalue of T nearest zero (right vector x, left y), the point is
//! μ(ω, U) = 0, refined by Newton's method on its real and imaginary parts;
//! along the boundary ∂μ/∂ω dω + ∂μ/∂U dU + ∂μ/∂θ dθ = 0, two real equations
//! for dω/dθ and dU/dθ, with ∂μ/∂ζ = yᴴ ∂T/∂ζ x / (yᴴx) and
//!   ∂T/∂ω = −2ωM − ∂F/∂ω,  ∂T/∂U = −∂F/∂U,  ∂T/∂θ = ∂K − ω²∂M − ∂F/∂θ.
//! ∂F is the problem's theory's own (`aero::HarmonicDerivatives`: the
//! section coefficients differentiated forward in the same assembly, with
//! dC of the circulation function); along Ω, ∂T/∂Ω adds the structure's centrifugal
//! ∂K/∂Ω ([`structure_derivative`](super::structure_derivative)).
//!
//! At ω = 0 the same matrix is the static one, T(0, U) = K − F(0, U) (the
//! theory's static limit, e.g. C(0) = 1, or eq. W-1's far wake):
//! static divergence is the airspeed U_D where its real eigenvalue μ
//! nearest zero vanishes, and along det T(0, U_D(θ), θ) = 0
//!   dU_D/dθ = −(yᴴ ∂T(0)/∂θ x)/(yᴴ ∂T(0)/∂U x).

use super::eigenvalue::{dot, nearest_index};
use super::{structure_derivative, sweep_parameter, Parameter, StructureDerivative};
use crate::aero::{Along, HarmonicDerivatives};
use crate::error::AnalysisError;
use crate::flutter::problem::FlutterProblem;
use crate::linalg;
use crate::model::structure::Structure;
use crate::solver::{FlutterPoint, Plant};
use faer::{c64, Mat};

/// The refined p-k flutter point and its eigenvectors.
pub(super) struct PkPoint {
    pub speed: f64,
    pub frequency: f64,
    right: Vec<c64>,
    left: Vec<c64>,
    /// (∂μ/∂ω, ∂μ/∂U) × yᴴx.
    along: (c64, c64),
}

pub(super) struct PkDifferentiator<'p, 'a> {
    problem: &'p FlutterProblem<'a>,
    /// The derivatives of the problem's theory.
    aero: &'p dyn HarmonicDerivatives,
}

impl<'p, 'a> PkDifferentiator<'p, 'a> {
    pub fn new(problem: &'p FlutterProblem<'a>, aero: &'p dyn HarmonicDerivatives) -> Self {
        PkDifferentiator { problem, aero }
    }
}

impl PkDifferentiator<'_, '_> {
    fn structure(&self, speed: f64) -> Structure {
        self.problem
            .structure(&self.problem.operating(speed))
            .into_owned()
    }

    /// ∂F/∂(along) at (ω, U), by the theory.
    fn force_derivative(&self, omega: f64, speed: f64, along: Along) -> Mat<c64> {
        let at = self.problem.operating(speed);
        self.aero.force_derivative(omega, &at, along)
    }

    /// T(ω, U).
    fn t(&self, omega: f64, speed: f64, s: &Structure) -> Result<Mat<c64>, AnalysisError> {
        let crate::aero::Theory::Harmonic(aero) = &self.problem.theory else {
            return Err(AnalysisError::PkNeedsHarmonic);
        };
        let f = aero.force(omega, &self.problem.operating(speed));
        let n = s.mass.nrows();
        Ok(Mat::from_fn(n, n, |i, j| {
            c64::new(-omega * omega * s.mass[(i, j)] + s.stiffness[(i, j)], 0.0) - f[(i, j)]
        }))
    }

    /// yᴴ (∂T/∂ω, ∂T/∂U) x.
    fn along(&self, omega: f64, speed: f64, s: &Structure, x: &[c64], y: &[c64]) -> (c64, c64) {
        let n = x.len();
        let fw = self.force_derivative(omega, speed, Along::Frequency);
        let tw = Mat::from_fn(n, n, |i, j| {
            c64::new(-2.0 * omega * s.mass[(i, j)], 0.0) - fw[(i, j)]
        });
        (
            form(y, &tw, x),
            form(y, &self.sweep_derivative(omega, speed), x),
        )
    }

    /// ∂T/∂U along the sweep: along the parameter the sweep variable is (a
    /// wing's airspeed its U∞, a rotor's Ω or U∞).
    fn sweep_derivative(&self, omega: f64, speed: f64) -> Mat<c64> {
        match sweep_parameter(self.problem.settings.sweep.variable) {
            Some(parameter) => self.t_derivative(parameter, omega, speed),
            None => {
                let n = self.problem.model.basis.size();
                Mat::zeros(n, n)
            }
        }
    }

    /// Newton's method on μ(ω, U) = 0 from the executor's flutter point.
    pub fn refine(&self, point: &FlutterPoint) -> Result<PkPoint, AnalysisError> {
        let (mut omega, mut speed) = (point.frequency, point.speed);
        for iteration in 0..8 {
            let s = self.structure(speed);
            let t = self.t(omega, speed, &s)?;
            let (mu, x, y) = null_pair(&t)?;
            let scale = dot(&y, &x);
            let (aw, au) = self.along(omega, speed, &s, &x, &y);
            let (aw, au) = (aw / scale, au / scale);
            let det = aw.re * au.im - au.re * aw.im;
            if det == 0.0 {
                return Err(AnalysisError::PkSingular);
            }
            // [Re aw, Re au; Im aw, Im au] [dω; dU] = −[Re μ; Im μ].
            let dw = (-mu.re * au.im + mu.im * au.re) / det;
            let du = (-aw.re * mu.im + aw.im * mu.re) / det;
            let small = du.abs() <= 1e-13 * speed && dw.abs() <= 1e-13 * omega;
            let near = du.abs() <= 1e-9 * speed && dw.abs() <= 1e-9 * omega;
            if iteration == 7 && !near {
                return Err(AnalysisError::PkNewton {
                    at: self.problem.schedule.describe(point.speed),
                    step: du,
                    frequency_step: dw,
                });
            }
            if small || iteration == 7 {
                return Ok(PkPoint {
                    speed,
                    frequency: omega,
                    right: x,
                    left: y,
                    along: (aw * scale, au * scale),
                });
            }
            omega += dw;
            speed += du;
        }
        unreachable!("the loop returns on its last iteration")
    }

    /// (dU_F/dθ, dω_F/dθ) of every parameter.
    pub fn slopes(&self, p: &PkPoint, parameters: &[Parameter]) -> Vec<(f64, f64)> {
        let (aw, au) = p.along;
        let det = aw.re * au.im - au.re * aw.im;
        parameters
            .iter()
            .map(|parameter| {
                let dt = self.t_derivative(*parameter, p.frequency, p.speed);
                let c = form(&p.left, &dt, &p.right);
                let dw = (-c.re * au.im + c.im * au.re) / det;
                let du = (-aw.re * c.im + aw.im * c.re) / det;
                (du, dw)
            })
            .collect()
    }

    /// ∂T/∂θ = ∂K − ω²∂M − ∂F/∂θ at (ω, U): the structure's (a structural
    /// property's M and K, the centrifugal ∂K/∂Ω) and the theory's ∂F.
    fn t_derivative(&self, parameter: Parameter, omega: f64, speed: f64) -> Mat<c64> {
        let rotor_speed = self.problem.operating(speed).rotor_speed;
        let along = Along::Parameter(parameter);
        match structure_derivative(self.problem.model, rotor_speed, parameter) {
            // A structural property moves no load.
            Some(StructureDerivative {
                mass: Some(m),
                stiffness: k,
            }) => Mat::from_fn(k.nrows(), k.ncols(), |i, j| {
                c64::new(k[(i, j)] - omega * omega * m[(i, j)], 0.0)
            }),
            // The centrifugal stiffness.
            Some(StructureDerivative {
                mass: None,
                stiffness: k,
            }) => {
                let f = self.force_derivative(omega, speed, along);
                Mat::from_fn(f.nrows(), f.ncols(), |i, j| {
                    c64::new(k[(i, j)], 0.0) - f[(i, j)]
                })
            }
            None => negate(&self.force_derivative(omega, speed, along)),
        }
    }

    /// Newton's method on μ(U) = 0, μ the real eigenvalue nearest zero of
    /// the static matrix T(0, U) = K − F(0, U) (the divergence condition
    /// det T(0, U) = 0, at the theory's static limit), from the
    /// executor's divergence point, with ∂μ/∂U = yᴴ ∂T/∂U x / (yᴴx), ∂T/∂U = −∂F(0, U)/∂U (+ ∂K/∂Ω
    /// of a rotor-speed sweep).
    pub fn refine_static(&self, speed: f64) -> Result<StaticPoint, AnalysisError> {
        let mut speed = speed;
        for iteration in 0..8 {
            let s = self.structure(speed);
            let t = self.t(0.0, speed, &s)?;
            let (mu, x, y) = null_pair(&t)?;
            let along = form(&y, &self.sweep_derivative(0.0, speed), &x);
            let scale = dot(&y, &x);
            if (along / scale).re == 0.0 {
                return Err(AnalysisError::PkDivergenceNotCrossing);
            }
            let du = -mu.re / (along / scale).re;
            if du.abs() <= 1e-13 * speed || iteration == 7 {
                return Ok(StaticPoint {
                    speed,
                    right: x,
                    left: y,
                    along,
                });
            }
            speed += du;
        }
        unreachable!("the loop returns on its last iteration")
    }

    /// dU_D/dθ = −(yᴴ ∂T(0)/∂θ x)/(yᴴ ∂T(0)/∂U x) of every parameter.
    pub fn static_slopes(&self, p: &StaticPoint, parameters: &[Parameter]) -> Vec<f64> {
        parameters
            .iter()
            .map(|parameter| {
                let dt = self.t_derivative(*parameter, 0.0, p.speed);
                -(form(&p.left, &dt, &p.right) / p.along).re
            })
            .collect()
    }
}

/// The refined divergence point of the harmonic method and its eigenvectors.
pub(super) struct StaticPoint {
    pub speed: f64,
    right: Vec<c64>,
    left: Vec<c64>,
    /// yᴴ ∂T(0)/∂U x.
    along: c64,
}

fn negate(m: &Mat<c64>) -> Mat<c64> {
    Mat::from_fn(m.nrows(), m.ncols(), |i, j| -m[(i, j)])
}

/// The eigenvalue of T nearest zero with its right and left vectors.
fn null_pair(t: &Mat<c64>) -> Result<(c64, Vec<c64>, Vec<c64>), AnalysisError> {
    let failed = |source| AnalysisError::PkDeterminant { source };
    let n = t.nrows();
    let eig = linalg::eig_complex(t.as_ref()).map_err(failed)?;
    let i = nearest_index(&eig.values, c64::new(0.0, 0.0));
    let mu = eig.values[i];
    let x: Vec<c64> = (0..n).map(|r| eig.vectors[(r, i)]).collect();
    let th = Mat::from_fn(n, n, |r, c| t[(c, r)].conj());
    let eig_h = linalg::eig_complex(th.as_ref()).map_err(failed)?;
    let j = nearest_index(&eig_h.values, mu.conj());
    let y: Vec<c64> = (0..n).map(|r| eig_h.vectors[(r, j)]).collect();
    Ok((mu, x, y))
}

/// yᴴ m x.
fn form(y: &[c64], m: &Mat<c64>, x: &[c64]) -> c64 {
    let mut s = c64::new(0.0, 0.0);
    for (i, yi) in y.iter().enumerate() {
        let mut r = c64::new(0.0, 0.0);
        for (j, xj) in x.iter().enumerate() {
            r += m[(i, j)] * xj;
        }
        s += yi.conj() * r;
    }
    s
}
