//! The refinement of a flutter crossing: Illinois iteration on the damping
//! of one tracked mode between the two sweep points that bracket it.

use super::{Root, RootSolver};

/// Relative tolerance of refined crossings in the sweep parameter.
pub const REFINE_TOL: f64 = 1e-7;

/// Illinois iteration on the damping of one tracked mode between a bracket
/// (g(a) ≤ 0 < g(b): a neutral mode turning unstable counts too); each
/// trial root is the continuation of the nearer end.
/// Returns the refined root, the damping at the ends of the final bracket
/// (far apart where g jumps rather than crosses zero) and the number of
/// solves spent. If a trial solve fails, the better end of the bracket is
/// returned.
pub(super) fn refine(
    solver: &dyn RootSolver,
    a: (f64, &Root),
    b: (f64, &Root),
) -> (Root, [f64; 2], usize) {
    let (mut pa, mut ra) = (a.0, a.1.clone());
    let (mut pb, mut rb) = (b.0, b.1.clone());
    let (mut ga, mut gb) = (ra.damping, rb.damping);
    let mut side = 0i8;
    let mut used = 0;
    for _ in 0..80 {
        if (pb - pa).abs() <= REFINE_TOL * pa.abs().max(pb.abs()) {
            break;
        }
        let mut p = pb - gb * (pb - pa) / (gb - ga);
        if !(p > pa.min(pb) && p < pa.max(pb)) {
            p = 0.5 * (pa + pb);
        }
        let nearer = if (p - pa).abs() < (p - pb).abs() {
            &ra
        } else {
            &rb
        };
        used += 1;
        let Ok(Some(r)) = solver.root_of(p, &nearer.candidate()) else {
            break;
        };
        let g = r.damping;
        if g <= 0.0 {
            pa = p;
            ra = r;
            ga = g;
            if side == -1 {
                gb *= 0.5;
            }
            side = -1;
        } else {
            pb = p;
            rb = r;
            gb = g;
            if side == 1 {
                ga *= 0.5;
            }
            side = 1;
        }
    }
    // Interpolate the final bracket linearly in the damping.
    let t = if (rb.damping - ra.damping).abs() > 0.0 {
        -ra.damping / (rb.damping - ra.damping)
    } else {
        0.5
    };
    let lerp = |x: f64, y: f64| x + t * (y - x);
    let root = Root {
        speed: lerp(ra.speed, rb.speed),
        frequency: lerp(ra.frequency, rb.frequency),
        damping: 0.0,
        sigma: ra.sigma.zip(rb.sigma).map(|(x, y)| lerp(x, y)),
        reduced_frequency: ra
            .reduced_frequency
            .zip(rb.reduced_frequency)
            .map(|(x, y)| lerp(x, y)),
        shape: rb.shape.clone(),
    };
    (root, [ra.damping, rb.damping], used)
}
