//! A lifting line coupled to a dynamic-inflow model (Pitt–Peters or
//! Peters–He, [`super::inflow`]) for the p method: sections 3.4, 3.5 (fixed
//! wing, V_ref = U) and 4.4, 4.5 (rotor, V_ref = ΩR, U = Ωr + U∞), one blade
//! frozen at azimuth ψ.
//!
//! Loads (structural frame, h down): the thesis's load model
//! ([`LoadModel::CirculatoryLift`]) with circulatory lift
//!   L = 2πρUb [ḣ + Uθ + b(½ − a)θ̇ − V_ref λ(r̄, ψ)],   λ = Σₙ zₙ φₙ(r̄) tₙ,
//! tₙ = cos(mψ) or sin(mψ), and M = M_¼ + b(½ + a)L (eqs. 3-78..3-81, 4-71..4-75).
//! Inflow (normalised time τ = V_ref t/R, [`InflowModel`]):
//!   (R/V_ref) M_in ż + D_in z = diag(fₙ tₙ) ∫₀¹ L/(ρV_ref²R) φₙ dr̄.
//! One normalisation throughout, 1/(ρV_ref²R) per unit span (eqs. 3-103 and
//! 3-106 disagree — errata). Every weight is a polynomial in x (φ of
//! r̄ = (r_root + Lx)/R, U linear in x), so every block is a generated
//! function (group `dynamic_inflow` of the generator's `integrands`, where
//! the weights and signs are defined).

use super::finite_state::{quasi_steady, LoadModel};
use super::inflow::InflowModel;
use crate::basis::Integrator;
use crate::solver::p_method::StateSpace;
use crate::structure::Structure;
use faer::Mat;
use kernels::dynamic_inflow::{self as blocks, Inputs};
use std::f64::consts::PI;

/// Where the blade is and how fast the air is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frozen {
    /// U(x) = u₀ + u₁x, the local airspeed, m/s.
    pub speed: [f64; 2],
    /// V_ref, m/s: U for a wing, ΩR for a rotor.
    pub reference_speed: f64,
    /// R, m: the radius that normalises r̄ (a wing's semi-span).
    pub radius: f64,
    /// ψ, rad.
    pub azimuth: f64,
}

/// The coupled state-space model.
pub fn state_space(
    structure: &Structure,
    integrator: &Integrator,
    rho: f64,
    at: &Frozen,
    inflow: &InflowModel,
) -> StateSpace {
    let basis = &structure.basis;
    let n = basis.size();
    let nz = inflow.len();
    let (m, c, k) = quasi_steady(
        structure,
        integrator,
        rho,
        at.speed,
        2.0 * PI,
        LoadModel::CirculatoryLift,
    );
    let span = integrator.span;
    let vref = at.reference_speed;
    // r̄ = a₀ + a₁x.
    let rbar = [span.root / at.radius, span.length() / at.radius];
    let shapes: Vec<Vec<f64>> = inflow
        .states
        .iter()
        .map(|s| kernels::support::compose(&s.shape, rbar))
        .collect();
    let trig: Vec<f64> = inflow
        .states
        .iter()
        .map(|s| s.trig.eval(at.azimuth))
        .collect();
    let inputs = |phi, phi_col, f, t| segment_inputs(integrator, rho, at, phi, phi_col, f, t);

    // Structure ← inflow: L carries −2πρUb V_ref λ.
    let mut d = Mat::<f64>::zeros(n, nz);
    for (j, phi) in shapes.iter().enumerate() {
        let t = trig[j];
        if t == 0.0 {
            continue;
        }
        let inputs = inputs(phi, &[], 0.0, t);
        integrator.block(basis, 0, blocks::state_lift_w, &inputs, &mut d, (0, j));
        integrator.block(basis, 0, blocks::state_lift_t, &inputs, &mut d, (0, j));
    }

    // Inflow ← lift: p_n = tₙ/(ρV_ref²R²) ∫ L φₙ dr.
    let scale =
        |j: usize| inflow.forcing[j] * trig[j] / (rho * vref * vref * at.radius * at.radius);
    let mut gz = inflow.damping.clone();
    let mut cz = Mat::<f64>::zeros(nz, n);
    let mut kz = Mat::<f64>::zeros(nz, n);
    for (i, phi) in shapes.iter().enumerate() {
        let f = scale(i);
        if f == 0.0 {
            continue;
        }
        let row = inputs(phi, &[], f, 0.0);
        integrator.block(basis, 0, blocks::forcing_velocity_w, &row, &mut cz, (i, 0));
        integrator.block(basis, 0, blocks::forcing_velocity_t, &row, &mut cz, (i, 0));
        integrator.block(
            basis,
            0,
            blocks::forcing_displacement_t,
            &row,
            &mut kz,
            (i, 0),
        );
        for (j, phj) in shapes.iter().enumerate() {
            if trig[j] == 0.0 {
                continue;
            }
            let cell = inputs(phi, phj, f, trig[j]);
            integrator.block(basis, 0, blocks::forcing_inflow, &cell, &mut gz, (i, j));
        }
    }
    let ez = Mat::<f64>::from_fn(nz, nz, |i, j| at.radius / vref * inflow.mass[(i, j)]);
    StateSpace {
        m,
        c,
        k,
        d,
        mz: Mat::zeros(nz, n),
        cz,
        kz,
        ez,
        gz,
    }
}

/// The inputs of every segment for one (row, column) state pair.
fn segment_inputs<'a>(
    integrator: &Integrator,
    rho: f64,
    at: &Frozen,
    phi: &'a [f64],
    phi_col: &'a [f64],
    f: f64,
    t: f64,
) -> Vec<Inputs<'a>> {
    integrator
        .span
        .segments
        .iter()
        .map(|s| Inputs {
            rho,
            b: s.section.half_chord(),
            a: s.section.elastic_axis,
            u0: at.speed[0],
            u1: at.speed[1],
            vref: at.reference_speed,
            t,
            f,
            phi,
            phi_col,
        })
        .collect()
}
