//! The certificate that a directly solved flutter point is the first: a
//! coarse sweep of every root from `sweep.from` to just past the point
//! (`points` points, tracked as a full analysis tracks them, with the
//! divergence scan over the same interval) whose first flutter crossing is
//! the point, with nothing the sweep cannot back: no other mode unstable
//! earlier, no divergence below it, no damping jump, gap, drifted mode,
//! unresolved interval or failed solve (any warning the case's own
//! settings do not give).

use crate::case::{FlutterSettings, SweepVariable};
use crate::error::Error;
use crate::flutter::problem::{FlutterProblem, SolverKind};
use crate::flutter::{FlutterAnalysis, Verdict};
use crate::model::Model;
use crate::sensitivity::RefinedPoint;
use crate::solver::{FlutterPoint, Plant};
use crate::units::rad_s_to_rpm;

/// How far past the point the coarse sweep ends, relative: its last
/// interval brackets the point's crossing.
pub const PAST: f64 = 1e-3;

/// The coarse sweep's crossing is the point where they agree to this
/// (relative; the sweep's crossing is refined to 1e-7, `solver::refine`).
pub const AGREE: f64 = 1e-6;

/// What the coarse sweep says of a point.
pub(super) enum Check {
    /// It is the first: the coarse sweep's analysis, its first flutter
    /// point replaced by the refined one.
    Certified(Box<FlutterAnalysis>),
    /// A clean coarse sweep whose first crossing is another, lower one.
    Lower(FlutterPoint),
    /// Something the coarse sweep cannot back, in words.
    Fails(String),
}

/// The end of the coarse sweep behind a point: just past it, within the sweep.
pub(super) fn end_of(refined: &RefinedPoint, to: f64) -> f64 {
    (refined.speed * (1.0 + PAST)).min(to)
}

/// The problem of the coarse sweep: the case's settings over [from, end]
/// with `points` points.
pub fn coarse_problem<'a>(
    model: &'a Model<'a>,
    settings: &FlutterSettings,
    end: f64,
    points: usize,
) -> Result<FlutterProblem<'a>, Error> {
    let mut s = settings.clone();
    s.to = end;
    s.sweep.to = match s.sweep.variable {
        SweepVariable::RotorSpeed => rad_s_to_rpm(end),
        _ => end,
    };
    s.sweep.points = points.max(2);
    FlutterProblem::new(model, s)
}

/// The end of the gap and drift warnings of the executor (`flutter::conclude`).
const GAP_WARNING: &str = "it is shown as a gap there";

/// Why the coarse sweep cannot back a point at `u` of mode `mode`, if it
/// cannot: a verdict other than flutter, or a warning beyond the case's own
/// — except the gaps and drifted roots of another mode that all lie past
/// `u` on a speed sweep (every root of that mode below `u` was followed;
/// the k method's gaps are in 1/k, and are all refused).
fn clean(problem: &FlutterProblem, a: &FlutterAnalysis, u: f64, mode: usize) -> Result<(), String> {
    if a.verdict != Verdict::Flutter {
        return Err(format!("the coarse sweep's verdict is {:?}", a.verdict));
    }
    let speeds = problem.solver != SolverKind::K;
    let past = |m: usize, first: f64| speeds && m != mode && first > u;
    let gaps_past = a.trace.gaps.iter().all(|g| past(g.mode, g.first))
        && a.trace.drifts.iter().all(|d| past(d.mode, d.first));
    let own = &problem.settings.warnings;
    match a
        .warnings
        .iter()
        .find(|w| !(own.contains(w) || gaps_past && w.ends_with(GAP_WARNING)))
    {
        Some(w) => Err(format!("the coarse sweep warns: {w}")),
        None => Ok(()),
    }
}

/// Checks the refined point against the coarse sweep over [from, just past
/// it] (`analysis`, of `problem`).
pub(super) fn check(
    problem: &FlutterProblem,
    mut analysis: FlutterAnalysis,
    refined: &RefinedPoint,
) -> Check {
    let s = &problem.settings;
    let u = refined.speed;
    if !(u > s.from && u <= s.to) {
        return Check::Fails(format!(
            "the direct solve lands at {}, outside the sweep",
            problem.schedule.describe(u)
        ));
    }
    let Some(first) = analysis.flutter.first().cloned() else {
        return Check::Fails(format!(
            "the coarse sweep sees no crossing at {}",
            problem.schedule.describe(u)
        ));
    };
    if let Err(why) = clean(problem, &analysis, u, first.mode) {
        return Check::Fails(why);
    }
    let w = refined.frequency;
    let agrees = (first.speed - u).abs() <= AGREE * u
        && (first.frequency - w).abs() <= 1e3 * AGREE * w.abs().max(1e-12);
    if !agrees && first.speed < u {
        return Check::Lower(first);
    }
    if let Some(d) = analysis.divergence.iter().find(|d| d.speed < u) {
        return Check::Fails(format!(
            "the coarse sweep finds divergence below it, at {}",
            problem.schedule.describe(d.speed)
        ));
    }
    if !agrees {
        return Check::Fails(format!(
            "the coarse sweep's first crossing, at {} ({:.4} rad/s), is not the direct solve's at {} ({w:.4} rad/s)",
            problem.schedule.describe(first.speed),
            first.frequency,
            problem.schedule.describe(u)
        ));
    }
    let at = problem.operating(u);
    let reference = at.reference_speed(problem.model.case.span.tip);
    analysis.flutter = vec![FlutterPoint {
        speed: u,
        frequency: w,
        reduced_frequency: (reference > 0.0).then(|| problem.reference_half_chord * w / reference),
        ..first
    }];
    analysis.divergence.clear();
    Check::Certified(Box::new(analysis))
}
