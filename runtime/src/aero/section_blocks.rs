//! The derivatives of the section blocks — the lifting-line group
//! (`lifting_line` of the generator's `integrands`) and the dynamic-inflow
//! group (`dynamic_inflow`) — with respect to a section input (ρ, b, a,
//! C_Lα) of some segments: the generator differentiates each block's weights
//! exactly (`Block::derivative`); a segment's inputs enter its own
//! contribution alone, so the derivative with respect to one segment's input
//! is that function over that segment.

use crate::case::Case;
use crate::model::basis::{Basis, Integrator};
use crate::model::parameter::{Parameter, Property};
use faer::Mat;
use kernels::{dynamic_inflow, lifting_line, Input, Layout, SegmentMoments, Sink};
use std::ops::Range;

/// How a parameter enters the aerodynamic loads: through the speeds, or
/// through a section input of some segments.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Moves {
    /// dΩ (rad/s) and dU∞ (m/s) per unit of the parameter: a local speed
    /// moves by dU(r) = r dΩ + dU∞ (eq. 4-30; a wing's airspeed is its U∞).
    Speeds {
        rotor_speed: f64,
        forward_speed: f64,
    },
    /// The section input `input` of the segments `segments`, by `factor`
    /// per unit of the parameter (none for a structural property).
    Section {
        segments: Range<usize>,
        input: Input,
        factor: f64,
    },
}

/// How `parameter` of `case` enters the loads: ρ every segment's, the chord
/// its segment's b = c/2 (½ per unit chord), the elastic axis its segment's
/// a, the aspect ratio every segment's C_Lα (by dC_Lα/dAR of eq. 2-15); a
/// structural property no segment's.
pub(crate) fn moves(parameter: Parameter, case: &Case) -> Moves {
    let all = 0..case.span.segments.len();
    let section = |segments, input, factor| Moves::Section {
        segments,
        input,
        factor,
    };
    match parameter {
        Parameter::ForwardSpeed => Moves::Speeds {
            rotor_speed: 0.0,
            forward_speed: 1.0,
        },
        Parameter::RotorSpeed => Moves::Speeds {
            rotor_speed: 1.0,
            forward_speed: 0.0,
        },
        Parameter::AirDensity => section(all, Input::Rho, 1.0),
        Parameter::AspectRatio => {
            let a = case.analysis.aspect_ratio.unwrap_or(f64::NAN);
            section(all, Input::Cla, super::wagner::lift_slope_derivative(a))
        }
        Parameter::Section { segment, property } => match property.structural() {
            Some(_) => section(0..0, Input::Rho, 1.0),
            None if property == Property::Chord => section(segment..segment + 1, Input::B, 0.5),
            None => section(segment..segment + 1, Input::A, 1.0),
        },
    }
}

/// The derivative of the lifting-line blocks with respect to the input `wrt`
/// of the segments `segments` (one segment for b and a, all of them for ρ
/// and C_Lα), in the form `finite_state::state_space_with` and
/// `quasi_steady` add blocks.
pub(crate) fn derivative<'i>(
    integrator: &'i Integrator<'i>,
    basis: &'i Basis,
    segments: Range<usize>,
    wrt: Input,
) -> impl Fn(lifting_line::Block, usize, &[lifting_line::Inputs], &mut Mat<f64>, (usize, usize)) + 'i
{
    move |block, lag_terms, inputs, out, at| {
        let d = |set,
                 layout: &Layout,
                 moments: &[SegmentMoments],
                 inputs: &[_],
                 sink: &mut dyn Sink| {
            block.derivative(wrt, set, layout, moments, inputs, sink);
        };
        integrator.block_on(basis, lag_terms, segments.clone(), d, inputs, out, at);
    }
}

/// The derivative of the dynamic-inflow blocks with respect to the input
/// `wrt` of the segments `segments`, as [`derivative`] does it for the
/// lifting line. For the assembly of `dynamic_inflow::state_space_with`.
pub(crate) fn inflow_derivative<'i>(
    integrator: &'i Integrator<'i>,
    basis: &'i Basis,
    segments: Range<usize>,
    wrt: Input,
) -> impl Fn(dynamic_inflow::Block, &[dynamic_inflow::Inputs], &mut Mat<f64>, (usize, usize)) + 'i {
    move |block, inputs, out, at| {
        let d = |set,
                 layout: &Layout,
                 moments: &[SegmentMoments],
                 inputs: &[_],
                 sink: &mut dyn Sink| {
            block.derivative(wrt, set, layout, moments, inputs, sink);
        };
        integrator.block_on(basis, 0, segments.clone(), d, inputs, out, at);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::case;
    use std::path::Path;

    /// The largest entry's magnitude.
    fn big(m: &Mat<f64>) -> f64 {
        (0..m.ncols())
            .flat_map(|j| (0..m.nrows()).map(move |i| m[(i, j)].abs()))
            .fold(0.0, f64::max)
    }

    /// `exact` is the central difference (B(x + h) − B(x − h))/2h of the
    /// block B that `add` assembles at `p`, to `tol` of the larger of
    /// |∂B/∂x| and |B|/|x| (the size a slope of B has).
    fn assert_slope<I: Clone>(
        exact: &Mat<f64>,
        add: impl Fn(&[I], &mut Mat<f64>),
        p: &I,
        (x, set): (f64, impl Fn(&mut I, f64)),
        tol: f64,
        what: &str,
    ) {
        let n = exact.nrows();
        let h = 1e-5 * x.abs();
        let at = |v: f64| {
            let mut q = p.clone();
            set(&mut q, v);
            let mut m = Mat::<f64>::zeros(n, n);
            add(&[q], &mut m);
            m
        };
        let (plus, minus, here) = (at(x + h), at(x - h), at(x));
        let slope = Mat::from_fn(n, n, |i, j| (plus[(i, j)] - minus[(i, j)]) / (2.0 * h));
        let scale = big(exact).max(big(&here) / x.abs());
        let diff = big(&(exact - &slope));
        assert!(diff <= tol * scale, "{what}: {:.2e}", diff / scale);
    }

    fn goland() -> case::Case {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../cases/goland.toml");
        case::load(&path, &[]).unwrap()
    }

    /// Every lifting-line block's generated derivative with respect to ρ, b,
    /// a and C_Lα is the central difference of the generated block itself
    /// (the blocks are rational in these inputs: the difference is exact to
    /// O(h²) ≈ 1e-10).
    #[test]
    fn lifting_line_derivatives_are_the_slopes_of_the_blocks() {
        let c = goland();
        let integrator = Integrator::new(&c.span);
        let basis = Basis::for_case(&c);
        let ng = basis.nt;
        let n = basis.size().max(ng);
        let p = lifting_line::Inputs {
            rho: 1.02,
            b: 0.9144,
            a: -0.34,
            cla: 5.1,
            u0: 37.0,
            u1: 11.0,
            kappa: 0.165,
        };
        type Set = fn(&mut lifting_line::Inputs, f64);
        let inputs: [(Input, f64, Set); 4] = [
            (Input::Rho, p.rho, |q, v| q.rho = v),
            (Input::B, p.b, |q, v| q.b = v),
            (Input::A, p.a, |q, v| q.a = v),
            (Input::Cla, p.cla, |q, v| q.cla = v),
        ];
        for block in lifting_line::Block::ALL {
            let add = |i: &[_], m: &mut Mat<f64>| {
                integrator.block(&basis, ng, block.kernel(), i, m, (0, 0));
            };
            for (wrt, x, set) in inputs {
                let mut exact = Mat::<f64>::zeros(n, n);
                derivative(&integrator, &basis, 0..1, wrt)(block, ng, &[p], &mut exact, (0, 0));
                let what = format!("{block:?} ∂/∂{wrt:?}");
                assert_slope(&exact, add, &p, (x, set), 1e-8, &what);
            }
        }
    }

    /// The same for the dynamic-inflow blocks; ρ through the forcing weight
    /// f ∝ 1/ρ too, so the inflow rows do not move with ρ.
    #[test]
    fn inflow_derivatives_are_the_slopes_of_the_blocks() {
        let c = goland();
        let integrator = Integrator::new(&c.span);
        let basis = Basis::for_case(&c);
        let n = basis.size();
        let (phi, phi_col) = ([0.2, 0.7, -0.3], [1.0, 0.5]);
        let forcing = 3.1e-7 * 1.02;
        let p = dynamic_inflow::Inputs {
            rho: 1.02,
            b: 0.9144,
            a: -0.34,
            u0: 37.0,
            u1: 11.0,
            vref: 150.0,
            t: 1.0,
            f: forcing / 1.02,
            phi: &phi,
            phi_col: &phi_col,
        };
        type Set = fn(&mut dynamic_inflow::Inputs, f64);
        let inputs: [(Input, f64, Set); 3] = [
            (Input::Rho, p.rho, |q, v| {
                q.rho = v;
                q.f = 3.1e-7 * 1.02 / v;
            }),
            (Input::B, p.b, |q, v| q.b = v),
            (Input::A, p.a, |q, v| q.a = v),
        ];
        for block in dynamic_inflow::Block::ALL {
            let add = |i: &[_], m: &mut Mat<f64>| {
                integrator.block(&basis, 0, block.kernel(), i, m, (0, 0));
            };
            for (wrt, x, set) in inputs {
                let mut exact = Mat::<f64>::zeros(n, n);
                inflow_derivative(&integrator, &basis, 0..1, wrt)(block, &[p], &mut exact, (0, 0));
                let what = format!("{block:?} ∂/∂{wrt:?}");
                assert_slope(&exact, add, &p, (x, set), 1e-8, &what);
            }
        }
    }
}
