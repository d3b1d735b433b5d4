//! The derivative of a state-space model along the speed field U(x) = u₀ +
//! u₁x (eq. 4-30: u₀ = Ω r_root + U∞, u₁ = ΩL), through which the airspeed,
//! the rotor speed and the forward speed enter the aerodynamic blocks.
//!
//! Every aerodynamic block is an integral of a polynomial in U(x) of a fixed
//! degree p ≤ 2 (the generator's, `finite_state::degrees`,
//! `dynamic_inflow::blocks_degrees`), so it is a homogeneous polynomial B of
//! degree p in (u₀, u₁), and its derivative along a direction δ is exact
//! algebra:
//!   p = 0: 0,  p = 1: B(δ),  p = 2: B(u + δ) − B(u) − B(δ)
//! (the polar form of a quadratic: B(u + δ) = B(u) + 2B(u, δ) + B(δ)). No
//! step is taken; δ is scaled to |u| to keep the cancellation harmless. With
//! U∞ ≠ 0 a rotor's blocks are not homogeneous in Ω alone, which is why the
//! hover-only ∂/∂Ω = (p/Ω)·B does not serve there.

use super::state_space::Homogeneity;
use super::StateSpace;
use crate::model::operating::SpeedField;

/// ∂B/∂u along `delta` (per unit of it) of blocks B that are homogeneous
/// polynomials of the given degrees (≤ 2) in the speed field, with `at` the
/// blocks on a field, by the polar forms of the module docs.
pub(crate) fn polar<E>(
    field: SpeedField,
    delta: SpeedField,
    degrees: &Homogeneity,
    at: impl Fn(SpeedField) -> Result<StateSpace, E>,
) -> Result<StateSpace, E> {
    let size = field.u0.abs().max(field.u1.abs());
    let length = delta.u0.abs().max(delta.u1.abs());
    let s = if size > 0.0 && length > 0.0 {
        size / length
    } else {
        1.0
    };
    let d = SpeedField {
        u0: s * delta.u0,
        u1: s * delta.u1,
    };
    let sum = SpeedField {
        u0: field.u0 + d.u0,
        u1: field.u1 + d.u1,
    };
    let (b_sum, b_u, b_d) = (at(sum)?, at(field)?, at(d)?);
    // Per degree: the coefficient of B(u + δ), B(u), B(δ), over s.
    Ok(combine(
        degrees,
        &[
            (&b_sum, |p| if p == 2 { 1.0 } else { 0.0 }),
            (&b_u, |p| if p == 2 { -1.0 } else { 0.0 }),
            (&b_d, |p| match p {
                1 => 1.0,
                2 => -1.0,
                _ => 0.0,
            }),
        ],
        1.0 / s,
    ))
}

/// The weight of a block of degree p in a combination of models.
type Weight = fn(i32) -> f64;

/// Σ c_i(p) · model_i over every block (p its degree), times `scale`.
fn combine(degrees: &Homogeneity, terms: &[(&StateSpace, Weight)], scale: f64) -> StateSpace {
    let mut out = terms[0].0.scaled(degrees, |p| scale * terms[0].1(p));
    for (model, c) in &terms[1..] {
        out = sum(&out, &model.scaled(degrees, |p| scale * c(p)));
    }
    out
}

/// a + b, block by block.
pub(crate) fn sum(a: &StateSpace, b: &StateSpace) -> StateSpace {
    StateSpace {
        m: &a.m + &b.m,
        c: &a.c + &b.c,
        k: &a.k + &b.k,
        d: &a.d + &b.d,
        mz: &a.mz + &b.mz,
        cz: &a.cz + &b.cz,
        kz: &a.kz + &b.kz,
        ez: &a.ez + &b.ez,
        gz: &a.gz + &b.gz,
    }
}
