//! The blade-frame flow at each station, written once and read by every
//! theory (docs/theory.md, section "One flow for every theory").
//!
//! A blade section frozen at ψ = 90° sees the tangential speed Ωr + U∞ (eq.
//! 4-30) and, where the case computes its steady flow (`operating.inflow =
//! "bem"` or `"momentum"`), the through-flow v = λΩR normal to the rotor
//! plane: the local speed is W = √((Ωr + U∞)² + v²) and the inflow angle
//! φ = atan(v/(Ωr + U∞)). With `analysis.inflow_ratio` given the thesis's
//! convention stays: W = Ωr + U∞ (the theories do not read this module).

use super::bem::InflowAtRadii;
use super::{Operating, SpeedField};
use crate::case::section::Span;

/// The steady flow one blade section sees, in the blade's frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BladeFrameFlow {
    /// Ωr + U∞, m/s: in the rotor plane, along the chord.
    pub tangential: f64,
    /// v = λΩR, m/s: through the rotor plane (down for a helicopter, along
    /// the wind for a turbine).
    pub normal: f64,
}

impl BladeFrameFlow {
    /// The flow at radius r (m) of a rotor of radius R (m) with the local
    /// through-flow ratio λ = v/(ΩR).
    pub fn at(at: &Operating, r: f64, radius: f64, inflow_ratio: f64) -> BladeFrameFlow {
        BladeFrameFlow {
            tangential: at.speed_at(r),
            normal: inflow_ratio * at.rotor_speed * radius,
        }
    }

    /// W = √((Ωr + U∞)² + v²), m/s.
    pub fn speed(&self) -> f64 {
        self.tangential.hypot(self.normal)
    }

    /// φ, rad: the angle of the local flow to the rotor plane.
    pub fn inflow_angle(&self) -> f64 {
        self.normal.atan2(self.tangential)
    }
}

impl InflowAtRadii<'_> {
    /// The blade-frame flow at each of the radii at an operating point
    /// (the BEM λ at its rotor speed).
    pub fn blade_frame(&self, at: &Operating) -> Vec<BladeFrameFlow> {
        let radius = self.radius();
        self.at(at)
            .iter()
            .zip(self.radii())
            .map(|(&lambda, &r)| BladeFrameFlow::at(at, r, radius, lambda))
            .collect()
    }
}

/// What the finite-state kernels take of the flow on one segment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SegmentFlow {
    /// The local speed as u₀ + u₁x on the segment, m/s.
    pub speed: SpeedField,
    /// The factor on the lift slope (1/√(1 − M²) with Prandtl–Glauert's
    /// correction, 1 without).
    pub lift_factor: f64,
}

/// The flow along the span as the finite-state theories read it.
#[derive(Clone, Debug, PartialEq)]
pub enum SpanFlow {
    /// One line U = u₀ + u₁x along the whole span (eq. 4-30), lift slope as given.
    Linear(SpeedField),
    /// A line and a lift-slope factor per segment of the span.
    Segments(Vec<SegmentFlow>),
}

impl SpanFlow {
    /// The flow on segment i.
    pub fn segment(&self, i: usize) -> SegmentFlow {
        match self {
            SpanFlow::Linear(speed) => SegmentFlow {
                speed: *speed,
                lift_factor: 1.0,
            },
            SpanFlow::Segments(s) => s[i],
        }
    }
}

impl From<SpeedField> for SpanFlow {
    fn from(speed: SpeedField) -> SpanFlow {
        SpanFlow::Linear(speed)
    }
}

/// Gauss–Legendre nodes per segment of [`SegmentFit`].
const FIT_NODES: usize = 8;

/// The least-squares line of a quantity on each segment of the span, on the
/// span coordinate x = (r − r_root)/L: the finite-state theories' generated
/// kernels take the local speed as u₀ + u₁x on each segment, so the
/// blade-frame speed W(x), which is not linear where v ≠ 0, enters them as
/// its L² projection onto lines, segment by segment (exact where W is
/// linear, e.g. v = 0).
#[derive(Clone, Debug, PartialEq)]
pub struct SegmentFit {
    /// Per segment: (x_mid, half width) and the nodes' (t ∈ [−1, 1], weight).
    segments: Vec<(f64, f64)>,
    rule: Vec<(f64, f64)>,
    /// The radii of every node, segment by segment.
    radii: Vec<f64>,
}

impl SegmentFit {
    /// The fit on the segments of a span (as the integrator clips them).
    pub fn new(span: &Span) -> SegmentFit {
        let rule: Vec<(f64, f64)> = gauss_quad::GaussLegendre::new(FIT_NODES)
            .map(|g| g.as_node_weight_pairs().to_vec())
            .unwrap_or_default();
        let segments: Vec<(f64, f64)> = span
            .segments
            .iter()
            .map(|s| {
                let (a, b) = (span.x(s.from).max(0.0), span.x(s.to).min(1.0));
                (0.5 * (a + b), 0.5 * (b - a))
            })
            .collect();
        let radii = segments
            .iter()
            .flat_map(|&(mid, half)| {
                rule.iter()
                    .map(move |&(t, _)| span.root + span.length() * (mid + half * t))
            })
            .collect();
        SegmentFit {
            segments,
            rule,
            radii,
        }
    }

    /// The radii at which the fitted quantity is sampled, segment by segment.
    pub fn radii(&self) -> &[f64] {
        &self.radii
    }

    /// The line u₀ + u₁x of each segment from the values at [`Self::radii`]:
    /// with t = (x − x_mid)/h, the projection onto the orthogonal 1 and t.
    pub fn lines(&self, values: &[f64]) -> Vec<SpeedField> {
        let n = self.rule.len();
        self.segments
            .iter()
            .enumerate()
            .map(|(s, &(mid, half))| {
                let v = &values[s * n..(s + 1) * n];
                let (mut c0, mut w0, mut c1, mut w1) = (0.0, 0.0, 0.0, 0.0);
                for (&(t, w), &f) in self.rule.iter().zip(v) {
                    c0 += w * f;
                    w0 += w;
                    c1 += w * t * f;
                    w1 += w * t * t;
                }
                let (c0, c1) = (c0 / w0, if half > 0.0 { c1 / w1 } else { 0.0 });
                let slope = if half > 0.0 { c1 / half } else { 0.0 };
                SpeedField {
                    u0: c0 - slope * mid,
                    u1: slope,
                }
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::case::section::{Layout, Section, Segment};

    fn span(cuts: &[f64]) -> Span {
        let section = Section::unit(1.0);
        Span {
            root: cuts[0],
            tip: cuts[cuts.len() - 1],
            segments: cuts
                .windows(2)
                .map(|w| Segment {
                    from: w[0],
                    to: w[1],
                    section,
                })
                .collect(),
            layout: Layout::Segments,
        }
    }

    /// W = √(t² + n²) and φ = atan(n/t); without inflow W is Ωr + U∞.
    #[test]
    fn the_local_speed_and_angle_are_the_velocity_triangle() {
        let at = Operating::rotor(20.0, 0.0);
        let f = BladeFrameFlow::at(&at, 3.0, 6.0, 0.05);
        assert_eq!(f.tangential, 60.0);
        assert!((f.normal - 6.0).abs() < 1e-12);
        assert!((f.speed() - (3600.0f64 + 36.0).sqrt()).abs() < 1e-12);
        assert!((f.inflow_angle() - 0.1f64.atan()).abs() < 1e-15);
        assert_eq!(BladeFrameFlow::at(&at, 3.0, 6.0, 0.0).speed(), 60.0);
    }

    /// A line is its own fit on every segment, in the global x; a parabola's
    /// fit has the parabola's mean on each segment (L² projection).
    #[test]
    fn the_segment_fit_is_the_l2_projection() {
        let s = span(&[0.5, 2.0, 3.5, 6.0]);
        let fit = SegmentFit::new(&s);
        let x = |r: f64| s.x(r);
        let line: Vec<f64> = fit.radii().iter().map(|&r| 3.0 + 7.0 * x(r)).collect();
        for l in fit.lines(&line) {
            assert!((l.u0 - 3.0).abs() < 1e-12 && (l.u1 - 7.0).abs() < 1e-12);
        }
        let parabola: Vec<f64> = fit.radii().iter().map(|&r| x(r) * x(r)).collect();
        for (l, w) in fit.lines(&parabola).iter().zip(s.segments.iter()) {
            let (a, b) = (x(w.from), x(w.to));
            let mean_line = l.u0 + l.u1 * 0.5 * (a + b);
            let mean = (b * b * b - a * a * a) / (3.0 * (b - a));
            assert!((mean_line - mean).abs() < 1e-12);
        }
    }
}
