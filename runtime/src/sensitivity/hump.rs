//! Hump modes: a flutter crossing that the same mode undoes soon after.
//!
//! Where the flutter mode's damping rises through zero at U_F and returns
//! below it at U_S, the unstable interval [U_F, U_S] is a hump of width
//! W = U_S − U_F. Near its top, Re λ ≈ g_p(θ) − κ(U − U_p)², so W = 2√(g_p/κ),
//! and the hump closes (the crossing disappears, and the boundary jumps to
//! the next crossing or there is none) where g_p(θ) = 0: to first order at
//!   Δθ = −g_p/g_p′ = −W / (2 dW/dθ),  dW/dθ = dU_S/dθ − dU_F/dθ,
//! from the slopes of both crossings (exact as W → 0). The slope dU_F/dθ is
//! right, but holds only for changes of θ well inside that one.

use crate::flutter::FlutterAnalysis;
use crate::solver::FlutterPoint;

/// Where the flutter mode of `first` first returns to stability after it,
/// guessed from the sweep (g linear between the two sweep points that
/// bracket it), as a point for the refinement.
pub(super) fn restabilisation(
    analysis: &FlutterAnalysis,
    first: &FlutterPoint,
) -> Option<FlutterPoint> {
    let branch = analysis.trace.branches.get(first.mode.checked_sub(1)?)?;
    let roots: Vec<_> = branch
        .roots
        .iter()
        .flatten()
        .filter(|r| r.speed > first.speed)
        .collect();
    let pair = roots
        .windows(2)
        .find(|w| w[0].damping > 0.0 && w[1].damping <= 0.0)?;
    let (a, b) = (pair[0], pair[1]);
    let t = a.damping / (a.damping - b.damping);
    Some(FlutterPoint {
        speed: a.speed + t * (b.speed - a.speed),
        frequency: a.frequency + t * (b.frequency - a.frequency),
        mode: first.mode,
        kind: first.kind,
        reduced_frequency: None,
    })
}

/// Δθ = −W / (2 dW/dθ), the change of θ that closes a hump of width
/// `width`, from the slopes of its two ends (`None` where W does not change).
pub(super) fn closure(width: f64, d_flutter: f64, d_restabilise: f64) -> Option<f64> {
    let dw = d_restabilise - d_flutter;
    (dw != 0.0).then(|| -width / (2.0 * dw))
}
