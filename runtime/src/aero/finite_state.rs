//! Two-dimensional finite-state unsteady aerodynamics on a lifting line:
//! the common form of Wagner's function with Jones's lag states (eqs.
//! 2-16..2-24, 3-36..3-70) and of Peters' 2-D inflow (Peters, Karunamoorthy
//! & Cao 1995), as a state-space augmentation for the p method.
//!
//! Per unit span, in the structural frame (h down, θ nose up), with the ¾-chord
//! downwash w = ḣ + Uθ + b ĉ θ̇ and ĉ = ½(C_Lα/π − 1) − a (eq. 2-15; ĉ = ½ − a
//! for C_Lα = 2π):
//!   L = πρb²(ḧ + Uθ̇ − baθ̈) + C_Lα ρUb (w − κᵀy)
//!   M = πρb²[ba ḧ − Ub(½ − a)θ̇ − b²(⅛ + a²)θ̈] + b(a + ½) C_Lα ρUb (w − κᵀy)
//! and the section states y obey E ẏ + (U/b) F y = c ẇ.
//! Wagner/Jones: y = (B₁, B₂), E = I, F = diag(ε₁, ε₂), c = (1, 1), κ = (C₁, C₂).
//! Peters 2-D: y = λ₁…λ_N, E = A, F = I, c = c, κ = b/2 (λ₀ = ½ Σ bₙλₙ).
//! The non-circulatory pitch damping keeps (½ − a): eq. 2-15 applies the 3-D
//! lift-slope correction to the circulatory terms only (eq. 3-55 also puts the
//! corrected factor into πρUb³(·); we do not — errata).
//!
//! The states are expanded along the span in the lag family γ (eqs. 3-42,
//! 3-43) and every equation is projected on the shape functions (Galerkin).
//! The airspeed may vary along the span as U = u₀ + u₁x (a rotor at ψ = 90°,
//! eq. 4-30), so all weights are polynomials in x and every block comes from
//! the generated kernels.

use crate::basis::{poly_mul, poly_scale, Basis, Integrator};
use crate::section::Segment;
use super::{StateSpace, StateSpaceAero};
use crate::error::AnalysisError;
use crate::model::Model;
use crate::operating::Operating;
use crate::structure::Structure;
use faer::Mat;
use std::f64::consts::PI;

/// The section state equations E ẏ + (U/b) F y = c ẇ and the lag κᵀy.
#[derive(Clone, Debug, PartialEq)]
pub struct SectionStates {
    pub e: Vec<Vec<f64>>,
    pub f: Vec<Vec<f64>>,
    pub c: Vec<f64>,
    pub kappa: Vec<f64>,
    /// C_Lα, 1/rad (2π without a 3-D correction).
    pub lift_slope: f64,
}

impl SectionStates {
    pub fn len(&self) -> usize {
        self.c.len()
    }

    pub fn is_empty(&self) -> bool {
        self.c.is_empty()
    }
}

/// Which loads a lifting line carries besides the circulatory lift.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LoadModel {
    /// Theodorsen's complete loads: non-circulatory lift and moment.
    Complete,
    /// The inflow models' load model of the thesis (eqs. 3-78, 3-79, 3-18):
    /// circulatory lift only, with the non-circulatory quarter-chord moment
    /// −πρb³[½ḧ + Uθ̇ + b(⅛ − a/2)θ̈] kept. Dropping the non-circulatory lift
    /// while keeping that moment is what makes M unsymmetric (the ½ in M21 and
    /// the ⅛ − a/2 in M22 of eqs. 3-86, 3-87) — the thesis's model, kept as is.
    CirculatoryLift,
}

/// Structure plus the quasi-steady loads (w − κᵀy with y = 0) of a lifting
/// line with lift slope C_Lα: returns (M, C, K).
pub fn quasi_steady(
    structure: &Structure,
    integrator: &Integrator,
    rho: f64,
    speed: [f64; 2],
    cla: f64,
    loads: LoadModel,
) -> (Mat<f64>, Mat<f64>, Mat<f64>) {
    let basis: &Basis = &structure.basis;
    let (nw, nt) = (basis.nw, basis.nt);
    let n = nw + nt;
    let w = basis.flap_factor(0);
    let th = basis.torsion_factor(0);
    let u = speed.to_vec();
    let u2 = poly_mul(&u, &u);
    let b = |s: &Segment| s.section.half_chord();
    let a = |s: &Segment| s.section.elastic_axis;
    let chat = move |s: &Segment| 0.5 * (cla / PI - 1.0) - a(s);
    let nc = move |s: &Segment| PI * rho * b(s) * b(s);
    let arm = |s: &Segment| b(s) * (a(s) + 0.5);
    let mut m = structure.mass.clone();
    let mut c = Mat::<f64>::zeros(n, n);
    let mut k = structure.stiffness.clone();
    match loads {
        LoadModel::Complete => {
            // Bending +∫ L_nc W, torsion −∫ M_nc Θ with M_nc about the elastic axis.
            integrator.add(&mut m, 0, 0, w, w, |s| vec![nc(s)]);
            integrator.add(&mut m, 0, nw, w, th, |s| vec![-nc(s) * b(s) * a(s)]);
            integrator.add(&mut c, 0, nw, w, th, |s| poly_scale(&u, nc(s)));
            integrator.add(&mut m, nw, 0, th, w, |s| vec![-nc(s) * b(s) * a(s)]);
            integrator.add(&mut m, nw, nw, th, th, |s| {
                vec![nc(s) * b(s) * b(s) * (0.125 + a(s) * a(s))]
            });
            integrator.add(&mut c, nw, nw, th, th, |s| {
                poly_scale(&u, nc(s) * b(s) * (0.5 - a(s)))
            });
        }
        LoadModel::CirculatoryLift => {
            // Torsion −∫ M_¼ Θ only.
            integrator.add(&mut m, nw, 0, th, w, |s| vec![0.5 * nc(s) * b(s)]);
            integrator.add(&mut c, nw, nw, th, th, |s| poly_scale(&u, nc(s) * b(s)));
            integrator.add(&mut m, nw, nw, th, th, |s| {
                vec![nc(s) * b(s) * b(s) * (0.125 - 0.5 * a(s))]
            });
        }
    }
    // Circulatory C_Lα ρUb w: bending +∫ L W, torsion −∫ b(a + ½) L Θ.
    integrator.add(&mut c, 0, 0, w, w, |s| poly_scale(&u, cla * rho * b(s)));
    integrator.add(&mut c, 0, nw, w, th, |s| {
        poly_scale(&u, cla * rho * b(s) * b(s) * chat(s))
    });
    integrator.add(&mut k, 0, nw, w, th, |s| poly_scale(&u2, cla * rho * b(s)));
    integrator.add(&mut c, nw, 0, th, w, |s| {
        poly_scale(&u, -arm(s) * cla * rho * b(s))
    });
    integrator.add(&mut c, nw, nw, th, th, |s| {
        poly_scale(&u, -arm(s) * cla * rho * b(s) * b(s) * chat(s))
    });
    integrator.add(&mut k, nw, nw, th, th, |s| {
        poly_scale(&u2, -arm(s) * cla * rho * b(s))
    });
    (m, c, k)
}

/// The coupled state-space model of a structure with these section states.
///
/// `speed` gives U(x) = u₀ + u₁x along the span; `lag_terms` is the number of
/// span functions per section state.
pub fn state_space(
    structure: &Structure,
    integrator: &Integrator,
    rho: f64,
    speed: [f64; 2],
    states: &SectionStates,
    lag_terms: usize,
) -> StateSpace {
    let basis: &Basis = &structure.basis;
    let (nw, nt) = (basis.nw, basis.nt);
    let n = nw + nt;
    let ns = states.len();
    let ng = lag_terms;
    let nz = ns * ng;
    let w = basis.flap_factor(0);
    let th = basis.torsion_factor(0);
    let g = basis.lag_factor(ng);
    let u = speed.to_vec();
    let cla = states.lift_slope;
    let b = |s: &Segment| s.section.half_chord();
    let a = |s: &Segment| s.section.elastic_axis;
    let (m, c, k) = quasi_steady(structure, integrator, rho, speed, cla, LoadModel::Complete);
    let chat = move |s: &Segment| 0.5 * (cla / PI - 1.0) - a(s);
    let arm = |s: &Segment| b(s) * (a(s) + 0.5);

    // Coupling to the states: L carries −C_Lα ρUb κᵀy.
    let mut d = Mat::<f64>::zeros(n, nz);
    for (j, kap) in states.kappa.iter().enumerate() {
        integrator.add(&mut d, 0, j * ng, w, g, |s| {
            poly_scale(&u, -cla * rho * b(s) * kap)
        });
        integrator.add(&mut d, nw, j * ng, th, g, |s| {
            poly_scale(&u, arm(s) * cla * rho * b(s) * kap)
        });
    }

    // State equations projected on γ: E ⊗ ∫γγᵀ ẏ + F ⊗ ∫(U/b)γγᵀ y − c ⊗ ∫γ ẇ = 0,
    // ẇ = ḧ + Uθ̇ + b ĉ θ̈.
    let mut gamma = Mat::<f64>::zeros(ng, ng);
    integrator.add(&mut gamma, 0, 0, g, g, |_| vec![1.0]);
    let mut gamma_u = Mat::<f64>::zeros(ng, ng);
    integrator.add(&mut gamma_u, 0, 0, g, g, |s| poly_scale(&u, 1.0 / b(s)));
    let mut gw = Mat::<f64>::zeros(ng, nw);
    integrator.add(&mut gw, 0, 0, g, w, |_| vec![1.0]);
    let mut gt_acc = Mat::<f64>::zeros(ng, nt);
    integrator.add(&mut gt_acc, 0, 0, g, th, |s| vec![b(s) * chat(s)]);
    let mut gt_vel = Mat::<f64>::zeros(ng, nt);
    integrator.add(&mut gt_vel, 0, 0, g, th, |_| u.clone());

    let mut ez = Mat::<f64>::zeros(nz, nz);
    let mut gz = Mat::<f64>::zeros(nz, nz);
    let mut mz = Mat::<f64>::zeros(nz, n);
    let mut cz = Mat::<f64>::zeros(nz, n);
    for i in 0..ns {
        for j in 0..ns {
            for p in 0..ng {
                for q in 0..ng {
                    ez[(i * ng + p, j * ng + q)] = states.e[i][j] * gamma[(p, q)];
                    gz[(i * ng + p, j * ng + q)] = states.f[i][j] * gamma_u[(p, q)];
                }
            }
        }
        for p in 0..ng {
            for q in 0..nw {
                mz[(i * ng + p, q)] = -states.c[i] * gw[(p, q)];
            }
            for q in 0..nt {
                mz[(i * ng + p, nw + q)] = -states.c[i] * gt_acc[(p, q)];
                cz[(i * ng + p, nw + q)] = -states.c[i] * gt_vel[(p, q)];
            }
        }
    }
    StateSpace {
        m,
        c,
        k,
        d,
        mz,
        cz,
        kz: Mat::zeros(nz, n),
        ez,
        gz,
    }
}

/// A 2-D finite-state theory (Wagner/Jones, Peters 2-D) on any structure:
/// its section states along the span, at the operating point's U(x).
pub struct FiniteStateTheory<'a> {
    pub model: &'a Model<'a>,
    pub states: SectionStates,
}

impl StateSpaceAero for FiniteStateTheory<'_> {
    fn model(&self, structure: &Structure, at: &Operating) -> Result<StateSpace, AnalysisError> {
        let m = self.model;
        Ok(state_space(
            structure,
            &m.integrator,
            m.case.air_density,
            at.speed_field(&m.case.span).coefficients(),
            &self.states,
            m.basis.nt,
        ))
    }
}
