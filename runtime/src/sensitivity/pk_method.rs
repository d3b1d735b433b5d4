//! The sensitivities of the p-k method on a wing (Theodorsen's strip theory).
//!
//! At a p-k flutter point p = iω, so the p-k equation is the harmonic one,
//!   T(ω, U, θ) x = (−ω²M + K − F(ω, U)) x = 0,
//! with F the strip loads of eqs. 3-15..3-20 at k = bω/U. With μ the
//! eigenvalue of T nearest zero (right vector x, left y), the point is
//! μ(ω, U) = 0, refined by Newton's method on its real and imaginary parts;
//! along the boundary ∂μ/∂ω dω + ∂μ/∂U dU + ∂μ/∂θ dθ = 0, two real equations
//! for dω/dθ and dU/dθ, with ∂μ/∂ζ = yᴴ ∂T/∂ζ x / (yᴴx) and
//!   ∂T/∂ω = −2ωM − ∂F/∂ω,  ∂T/∂U = −∂F/∂U,  ∂T/∂θ = ∂K − ω²∂M − ∂F/∂θ.
//! ∂F is the same generated assembly with the derivatives of the section
//! coefficients (forward-mode, `aero::strip::section_coefficients_dual`),
//! and the dependence of C(k) on k through dC/dk in closed form
//! (`aero::theodorsen::theodorsen_derivative`).
//!
//! At ω = 0 the same matrix is the static one, T(0, U) = K − F(0, U) with
//! C(0) = 1: static divergence is the airspeed U_D where its real
//! eigenvalue μ nearest zero vanishes, and along det T(0, U_D(θ), θ) = 0
//!   dU_D/dθ = −(yᴴ ∂T(0)/∂θ x)/(yᴴ ∂T(0)/∂U x).

use super::eigenvalue::{dot, nearest_index};
use super::{Parameter, Property};
use crate::aero::strip::{force_of_coefficients, section_coefficients_dual, Dual};
use crate::aero::theodorsen::{theodorsen, theodorsen_derivative};
use crate::error::AnalysisError;
use crate::linalg;
use crate::problem::FlutterProblem;
use crate::solver::{FlutterPoint, Plant};
use crate::structure::Structure;
use faer::{c64, Mat};

/// What a derivative of the strip loads is taken along.
#[derive(Clone, Copy, PartialEq)]
enum Seed {
    Density,
    HalfChord(usize),
    ElasticAxis(usize),
    Speed,
    Frequency,
}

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
    pub problem: &'p FlutterProblem<'a>,
}

impl PkDifferentiator<'_, '_> {
    fn structure(&self, speed: f64) -> Structure {
        self.problem
            .structure(&self.problem.operating(speed))
            .into_owned()
    }

    /// ∂F/∂(seed) at (ω, U).
    fn force_derivative(&self, omega: f64, speed: f64, seed: Seed) -> Mat<c64> {
        let model = self.problem.model;
        let rho = model.case.air_density;
        let coefficients: Vec<[c64; 4]> = model
            .case
            .span
            .segments
            .iter()
            .enumerate()
            .map(|(s, g)| {
                let b = g.section.half_chord();
                let a = g.section.elastic_axis;
                let one = |hit: bool| if hit { 1.0 } else { 0.0 };
                let d_b = one(seed == Seed::HalfChord(s));
                let d_u = one(seed == Seed::Speed);
                let d_w = one(seed == Seed::Frequency);
                let k = b * omega / speed;
                let dk = d_b * omega / speed + b * d_w / speed - b * omega * d_u / (speed * speed);
                let c = Dual {
                    v: theodorsen(k),
                    d: if dk == 0.0 {
                        c64::new(0.0, 0.0)
                    } else {
                        theodorsen_derivative(k) * dk
                    },
                };
                let d = section_coefficients_dual(
                    Dual::real(rho, one(seed == Seed::Density)),
                    Dual::real(b, d_b),
                    Dual::real(a, one(seed == Seed::ElasticAxis(s))),
                    Dual::real(speed, d_u),
                    Dual::real(omega, d_w),
                    c,
                );
                [d[0].d, d[1].d, d[2].d, d[3].d]
            })
            .collect();
        force_of_coefficients(&model.integrator, &model.basis, &coefficients)
    }

    /// T(ω, U).
    fn t(&self, omega: f64, speed: f64, s: &Structure) -> Result<Mat<c64>, AnalysisError> {
        let crate::aero::Theory::Harmonic(aero) = &self.problem.theory else {
            return Err(AnalysisError(
                "the p-k sensitivities need a harmonic theory".into(),
            ));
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
        let fw = self.force_derivative(omega, speed, Seed::Frequency);
        let fu = self.force_derivative(omega, speed, Seed::Speed);
        let tw = Mat::from_fn(n, n, |i, j| {
            c64::new(-2.0 * omega * s.mass[(i, j)], 0.0) - fw[(i, j)]
        });
        let tu = Mat::from_fn(n, n, |i, j| -fu[(i, j)]);
        (form(y, &tw, x), form(y, &tu, x))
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
                return Err(AnalysisError(
                    "the p-k flutter point is singular in (ω, U): its sensitivities are undefined"
                        .into(),
                ));
            }
            // [Re aw, Re au; Im aw, Im au] [dω; dU] = −[Re μ; Im μ].
            let dw = (-mu.re * au.im + mu.im * au.re) / det;
            let du = (-aw.re * mu.im + aw.im * mu.re) / det;
            let small = du.abs() <= 1e-13 * speed && dw.abs() <= 1e-13 * omega;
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

    /// ∂T/∂θ = ∂K − ω²∂M − ∂F/∂θ at (ω, U).
    fn t_derivative(&self, parameter: Parameter, omega: f64, speed: f64) -> Mat<c64> {
        let model = self.problem.model;
        let n = model.basis.size();
        match parameter {
            Parameter::AirDensity => negate(&self.force_derivative(omega, speed, Seed::Density)),
            // Keys of a rotor or of wagner-p: Theodorsen's loads on a wing do not depend on them.
            Parameter::ForwardSpeed | Parameter::RotorSpeed | Parameter::AspectRatio => {
                Mat::zeros(n, n)
            }
            Parameter::Section { segment, property } => match property.structural() {
                Some(sp) => {
                    let d = Structure::derivative(&model.integrator, model.basis, 0.0, segment, sp);
                    Mat::from_fn(n, n, |i, j| {
                        c64::new(d.stiffness[(i, j)] - omega * omega * d.mass[(i, j)], 0.0)
                    })
                }
                None if property == Property::Chord => {
                    let f = self.force_derivative(omega, speed, Seed::HalfChord(segment));
                    Mat::from_fn(n, n, |i, j| -0.5 * f[(i, j)])
                }
                None => negate(&self.force_derivative(omega, speed, Seed::ElasticAxis(segment))),
            },
        }
    }

    /// Newton's method on μ(U) = 0, μ the real eigenvalue nearest zero of
    /// the static matrix T(0, U) = K − F(0, U) (the divergence condition
    /// det T(0, U) = 0; C(0) = 1), from the executor's divergence point,
    /// with ∂μ/∂U = yᴴ ∂T/∂U x / (yᴴx), ∂T/∂U = −∂F(0, U)/∂U.
    pub fn refine_static(&self, speed: f64) -> Result<StaticPoint, AnalysisError> {
        let mut speed = speed;
        let s = self.structure(speed);
        for iteration in 0..8 {
            let t = self.t(0.0, speed, &s)?;
            let (mu, x, y) = null_pair(&t)?;
            let fu = self.force_derivative(0.0, speed, Seed::Speed);
            let along = -form(&y, &fu, &x);
            let scale = dot(&y, &x);
            if (along / scale).re == 0.0 {
                return Err(AnalysisError(
                    "the static stiffness's eigenvalue does not change with the airspeed at the divergence point: its sensitivities are undefined".into(),
                ));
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
    let failed = |e: linalg::LinalgError| {
        AnalysisError(format!(
            "the p-k flutter determinant could not be solved ({e})"
        ))
    };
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
