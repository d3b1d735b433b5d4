//! Flutter solvers and what they share: roots at a sweep parameter, mode
//! tracking along the sweep and refinement of the crossings.
//!
//! A solver turns "the aeroelastic system at parameter P" into roots; it
//! does not know which theory built the system. [`trace`] walks the sweep,
//! follows each structural mode by eigenvector correlation
//! ([`crate::tracking`]), and refines every zero crossing of a tracked mode's
//! damping by the Illinois (modified regula falsi) method well below the
//! sweep step.

pub mod iteration;
pub mod k_method;
pub mod modified_k;
pub mod p_method;
pub mod pk_method;

use crate::error::AnalysisError;
use crate::modes::ModeKind;
use crate::tracking::{assign, match_roots, Candidate, MAX_COST};
use faer::c64;

/// One root of the flutter problem.
#[derive(Clone, Debug, PartialEq)]
pub struct Root {
    /// The physical sweep quantity at this root: airspeed (m/s) for a wing,
    /// rotor speed (rad/s) or forward speed (m/s) for a rotor. For the k
    /// method it follows from the root (U = bω/k); otherwise it is the parameter.
    pub speed: f64,
    /// ω, rad/s.
    pub frequency: f64,
    /// g: k method Im λ/Re λ (eq. 3-35); p methods 2σ/|ω|.
    pub damping: f64,
    /// σ = Re p, 1/s (p-type solvers only).
    pub sigma: Option<f64>,
    /// k = b_ref ω / U, where it applies.
    pub reduced_frequency: Option<f64>,
    /// Structural part of the eigenvector.
    pub shape: Vec<c64>,
}

impl Root {
    fn candidate(&self) -> Candidate {
        Candidate {
            frequency: self.frequency,
            damping: self.damping,
            shape: self.shape.clone(),
        }
    }
}

/// The aeroelastic system along a sweep parameter P.
pub trait RootSolver: Sync {
    /// All roots at P. `hint` holds the tracked roots at a nearby parameter,
    /// for solvers that iterate per mode (p-k, modified k); others ignore it.
    fn roots(
        &self,
        parameter: f64,
        hint: Option<&[Option<Root>]>,
    ) -> Result<Vec<Root>, AnalysisError>;
    /// Whether `roots` needs the hint (then the sweep runs in order).
    fn needs_hint(&self) -> bool {
        false
    }
    /// The root at P that continues `target` alone (refinement follows one
    /// mode); solvers that iterate per mode iterate only this one.
    fn root_of(
        &self,
        parameter: f64,
        target: &Candidate,
        hint: Option<&[Option<Root>]>,
    ) -> Result<Option<Root>, AnalysisError> {
        Ok(continuation(target, &self.roots(parameter, hint)?))
    }
}

/// A flutter or divergence point.
#[derive(Clone, Debug, PartialEq)]
pub struct FlutterPoint {
    pub speed: f64,
    pub frequency: f64,
    /// 1-based index of the tracked mode.
    pub mode: usize,
    pub kind: ModeKind,
    pub reduced_frequency: Option<f64>,
}

/// One tracked mode along the sweep.
#[derive(Clone, Debug)]
pub struct Branch {
    /// 1-based, in the order of the natural frequencies at the start of the sweep.
    pub mode: usize,
    pub kind: ModeKind,
    /// For each sweep parameter, the mode's root (None where it was lost).
    /// Shapes are not kept (memory stays O(points × modes)).
    pub roots: Vec<Option<Root>>,
}

/// Where a tracked mode has no root.
#[derive(Clone, Debug, PartialEq)]
pub struct Gap {
    /// 1-based mode.
    pub mode: usize,
    /// Sweep points without a root.
    pub points: usize,
    /// The first such sweep parameter.
    pub first: f64,
}

/// A flutter point where a mode's damping jumps across zero: the iteration
/// found two solutions on either side of a parameter closer than the
/// refinement tolerance (a k-type problem with several fixed points).
#[derive(Clone, Debug, PartialEq)]
pub struct Jump {
    /// 1-based mode.
    pub mode: usize,
    pub parameter: f64,
    /// g just below and just above the point.
    pub damping: [f64; 2],
}

/// The result of one flutter analysis.
#[derive(Clone, Debug)]
pub struct Trace {
    /// Every solved sweep parameter, in order: the requested grid and the
    /// points inserted where the modes moved too far in one step to be followed.
    pub parameters: Vec<f64>,
    pub branches: Vec<Branch>,
    /// Refined crossings of zero damping that stand above the round-off
    /// ([`Trace::noise`]), ordered by speed.
    pub flutter: Vec<FlutterPoint>,
    /// Sweep points whose solve failed, with the reason; the sweep went on.
    pub failures: Vec<(f64, String)>,
    /// Tracked modes with missing roots.
    pub gaps: Vec<Gap>,
    /// Sweep intervals where the modes could not be followed because the
    /// budget of inserted points ran out: the tracking there is uncertain.
    pub unresolved: Vec<(f64, f64)>,
    /// Flutter points where the damping jumps across zero instead of crossing it.
    pub jumps: Vec<Jump>,
    /// The largest |g| of any tracked root: the scale of the aerodynamic damping.
    pub damping_scale: f64,
    /// Damping changes at or below this are round-off, not a crossing.
    pub noise: f64,
    /// Eigen solves spent (sweep and refinement).
    pub solves: usize,
}

impl Trace {
    /// Whether the damping of every solved root stays within round-off: a
    /// neutral structure without aerodynamic damping (e.g. in near vacuum)
    /// has no flutter.
    pub fn is_neutral(&self) -> bool {
        let solved = self
            .branches
            .iter()
            .any(|b| b.roots.iter().any(Option::is_some));
        solved && self.damping_scale <= self.noise
    }

    /// The modes unstable (g above round-off) at `speed`, with their damping:
    /// each branch's damping interpolated at the first root at or beyond
    /// `speed` (the first sweep point of a speed sweep).
    pub fn unstable_at(&self, speed: f64) -> Vec<(usize, f64)> {
        let mut out = Vec::new();
        for b in &self.branches {
            let roots: Vec<&Root> = b.roots.iter().flatten().collect();
            let Some(w) = roots.iter().position(|r| r.speed >= speed) else {
                continue;
            };
            let g = if w == 0 || roots[w].speed == speed {
                roots[w].damping
            } else {
                let (a, c) = (roots[w - 1], roots[w]);
                a.damping + (c.damping - a.damping) * (speed - a.speed) / (c.speed - a.speed)
            };
            if g > self.noise {
                out.push((b.mode, g));
            }
        }
        out
    }
}

/// The structural modes to start tracking from: their kind and shape.
pub struct StartModes {
    pub kinds: Vec<ModeKind>,
    pub shapes: Vec<Vec<c64>>,
    pub frequencies: Vec<f64>,
}

impl StartModes {
    /// The first `count` natural modes.
    pub fn from_modes(modes: &[crate::modes::Mode], count: usize) -> StartModes {
        let tracked = &modes[..modes.len().min(count)];
        StartModes {
            kinds: tracked.iter().map(|m| m.kind).collect(),
            shapes: tracked
                .iter()
                .map(|m| m.shape.iter().map(|x| c64::new(*x, 0.0)).collect())
                .collect(),
            frequencies: tracked.iter().map(|m| m.frequency).collect(),
        }
    }

    /// Where mode j's iteration starts: its root at the hinted parameter, else
    /// the natural mode.
    pub fn target(&self, j: usize, hint: Option<&[Option<Root>]>) -> Candidate {
        match hint.and_then(|h| h.get(j).cloned().flatten()) {
            Some(r) => r.candidate(),
            None => self.candidate(j),
        }
    }

    fn candidate(&self, j: usize) -> Candidate {
        Candidate {
            frequency: self.frequencies[j],
            damping: 0.0,
            shape: self.shapes[j].clone(),
        }
    }
}

/// The root among `roots` that continues `target` (the tracker's choice), if any.
pub fn continuation(target: &Candidate, roots: &[Root]) -> Option<Root> {
    let candidates: Vec<Candidate> = roots.iter().map(Root::candidate).collect();
    let i = match_roots(std::slice::from_ref(target), &candidates)
        .first()
        .copied()
        .flatten()?;
    Some(roots[i].clone())
}

/// Relative tolerance of refined crossings in the sweep parameter.
pub const REFINE_TOL: f64 = 1e-7;

/// A pairing costing more than this (see [`crate::tracking::pair_cost`]) is a
/// step too coarse to trust: the interval is halved.
pub const POOR_MATCH: f64 = 0.3;

/// Halvings allowed per sweep interval where a mode moves too far or is lost
/// (a step of 1/4096 of the original).
pub const MAX_HALVINGS: u32 = 12;

/// A retried step whose worst continuation cost is not below this fraction
/// of the last try's has a discontinuity that halving does not resolve.
const SHRINK: f64 = 0.75;

/// Round-off floor of the damping g: a neutral structure's |g| from the eigen
/// solvers stays below about 1e-12; sign changes within this are not flutter.
pub const DAMPING_NOISE: f64 = 1e-9;

/// The same floor relative to the largest |g| of the sweep (the scale of the
/// aerodynamic damping), for badly scaled problems.
pub const DAMPING_NOISE_RELATIVE: f64 = 1e-7;

/// A refined bracket whose damping still differs by more than this is a jump.
const JUMP: f64 = 1e-3;

/// Grid points solved at once in parallel by solvers that need no hint.
const CHUNK: usize = 256;

/// A zero crossing of one mode's damping between two accepted sweep points,
/// kept with the shapes and the roots of every mode at its lower end (the
/// hint of the refinement).
struct Bracket {
    mode: usize,
    a: (f64, Root),
    b: (f64, Root),
    hint: Vec<Option<Root>>,
}

/// Walks the sweep, tracks the modes and refines their flutter crossings.
///
/// At every point the modes are assigned jointly to distinct roots (at the
/// first point without a cost cap, since a heavy fluid may move every root
/// far from the bare structure's). Where a mode is lost or moves too far
/// ([`POOR_MATCH`]), the interval is halved, up to [`MAX_HALVINGS`] times.
pub fn trace(solver: &dyn RootSolver, parameters: &[f64], start: &StartModes) -> Trace {
    use rayon::prelude::*;
    let n = start.shapes.len();
    let budget = 4 * parameters.len() + 64;
    let mut failures = Vec::new();
    let mut solves = 0;
    let mut previous: Vec<Candidate> = (0..n).map(|j| start.candidate(j)).collect();
    let mut present = vec![false; n];
    let mut last: Vec<Option<Root>> = vec![None; n];
    let mut solved: Vec<f64> = Vec::with_capacity(parameters.len());
    let mut tracked: Vec<Vec<Option<Root>>> = vec![Vec::with_capacity(parameters.len()); n];
    let mut brackets = Vec::new();
    let mut unresolved = Vec::new();
    let mut inserted = 0;
    let solve = |p: f64, last: &[Option<Root>]| {
        let hint = solver.needs_hint().then_some(last);
        solver.roots(p, hint)
    };
    for chunk in parameters.chunks(CHUNK) {
        let mut ready: Vec<Option<Result<Vec<Root>, AnalysisError>>> = if solver.needs_hint() {
            vec![None; chunk.len()]
        } else {
            chunk
                .par_iter()
                .map(|p| Some(solver.roots(*p, None)))
                .collect()
        };
        for (i, &p) in chunk.iter().enumerate() {
            // Points still to solve before `p`, nearest last, with their
            // depth of halving and the worst continuation cost at the last try.
            let mut pending = vec![(p, 0u32, f64::INFINITY)];
            while let Some(&(q, depth, before)) = pending.last() {
                let result = match (q == p, ready[i].take()) {
                    (true, Some(r)) => r,
                    _ => solve(q, &last),
                };
                solves += 1;
                let roots = match result {
                    Ok(r) => r,
                    Err(e) => {
                        failures.push((q, e.0));
                        pending.pop();
                        solved.push(q);
                        tracked.iter_mut().for_each(|t| t.push(None));
                        continue;
                    }
                };
                let candidates: Vec<Candidate> = roots.iter().map(Root::candidate).collect();
                let refs: Vec<&Candidate> = previous.iter().collect();
                let first = !present.iter().any(|&p| p);
                let assignment = assign(&refs, &candidates, !first);
                // The worst continuation of the modes that had a root at the
                // previous point (a lost one costs MAX_COST).
                let worst = assignment
                    .iter()
                    .zip(&last)
                    .filter(|(_, l)| l.is_some())
                    .map(|(a, _)| a.map_or(MAX_COST, |(_, cost)| cost))
                    .fold(0.0, f64::max);
                let left = solved.last().copied();
                // Halving a coarse step shrinks the jump; a jump that does not
                // shrink is the problem's (a mode turning overdamped, a k-type
                // iteration with two solutions), not the grid's.
                let shrinking = worst < SHRINK * before;
                if let (false, true, Some(l)) = (first, worst > POOR_MATCH && shrinking, left) {
                    if depth < MAX_HALVINGS && inserted < budget {
                        inserted += 1;
                        if q == p {
                            ready[i] = Some(Ok(roots));
                        }
                        // `q` is tried again once the midpoint is in, one level deeper.
                        if let Some(top) = pending.last_mut() {
                            *top = (q, depth + 1, worst);
                        }
                        pending.push((0.5 * (l + q), depth + 1, f64::INFINITY));
                        continue;
                    }
                    if inserted >= budget {
                        unresolved.push((l, q));
                    }
                }
                pending.pop();
                let hint_before = last.clone();
                for (j, a) in assignment.iter().enumerate() {
                    let root = a.map(|(k, _)| roots[k].clone());
                    if let (Some(r), Some(l), Some(Some(before))) = (&root, left, last.get(j)) {
                        if before.damping < 0.0 && r.damping >= 0.0 {
                            brackets.push(Bracket {
                                mode: j,
                                a: (l, before.clone()),
                                b: (q, r.clone()),
                                hint: hint_before.clone(),
                            });
                        }
                    }
                    if let Some(r) = &root {
                        previous[j] = r.candidate();
                        present[j] = true;
                    }
                    last[j] = root.clone();
                    tracked[j].push(root.map(|r| Root {
                        shape: Vec::new(),
                        ..r
                    }));
                }
                solved.push(q);
            }
        }
    }
    let damping_scale = tracked
        .iter()
        .flatten()
        .flatten()
        .map(|r| r.damping.abs())
        .filter(|g| g.is_finite())
        .fold(0.0, f64::max);
    let noise = DAMPING_NOISE.max(DAMPING_NOISE_RELATIVE * damping_scale);
    let mut flutter = Vec::new();
    let mut jumps = Vec::new();
    for b in brackets {
        if b.b.1.damping - b.a.1.damping <= noise {
            continue;
        }
        let (root, ends, used) = refine(solver, b.mode, (b.a.0, &b.a.1), (b.b.0, &b.b.1), &b.hint);
        solves += used;
        if ends[1] - ends[0] > JUMP {
            jumps.push(Jump {
                mode: b.mode + 1,
                parameter: root.speed,
                damping: ends,
            });
        }
        flutter.push(FlutterPoint {
            speed: root.speed,
            frequency: root.frequency,
            mode: b.mode + 1,
            kind: start.kinds[b.mode],
            reduced_frequency: root.reduced_frequency,
        });
    }
    flutter.sort_by(|a, b| a.speed.total_cmp(&b.speed));
    let mut gaps = Vec::new();
    let mut branches = Vec::with_capacity(n);
    for (j, roots) in tracked.into_iter().enumerate() {
        let missing: Vec<usize> = (0..roots.len()).filter(|&k| roots[k].is_none()).collect();
        if let Some(&k) = missing.first() {
            gaps.push(Gap {
                mode: j + 1,
                points: missing.len(),
                first: solved[k],
            });
        }
        branches.push(Branch {
            mode: j + 1,
            kind: start.kinds[j],
            roots,
        });
    }
    Trace {
        parameters: solved,
        branches,
        flutter,
        failures,
        gaps,
        unresolved,
        jumps,
        damping_scale,
        noise,
        solves,
    }
}

/// Illinois iteration on the damping of one tracked mode between a bracket
/// (g(a) < 0 ≤ g(b)); each trial root is the continuation of the nearer end.
/// Returns the refined root, the damping at the ends of the final bracket
/// (far apart where g jumps rather than crosses zero) and the number of
/// solves spent. If a trial solve fails, the better end of the bracket is
/// returned.
fn refine(
    solver: &dyn RootSolver,
    mode: usize,
    a: (f64, &Root),
    b: (f64, &Root),
    hint: &[Option<Root>],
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
        let mut h: Vec<Option<Root>> = hint.to_vec();
        if mode < h.len() {
            h[mode] = Some(nearer.clone());
        }
        used += 1;
        let Ok(Some(r)) = solver.root_of(p, &nearer.candidate(), Some(&h)) else {
            break;
        };
        let g = r.damping;
        if g < 0.0 {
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
        if g == 0.0 {
            break;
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

#[cfg(test)]
mod tests {
    use super::*;

    /// One mode whose damping g(P) = (P − 3)/10 crosses zero at P = 3; the solve
    /// fails at P = 2, which is reported while the sweep goes on.
    struct Line;

    impl RootSolver for Line {
        fn roots(
            &self,
            p: f64,
            _hint: Option<&[Option<Root>]>,
        ) -> Result<Vec<Root>, AnalysisError> {
            if p == 2.0 {
                return Err(AnalysisError("the matrix is singular".into()));
            }
            Ok(vec![Root {
                speed: p,
                frequency: 10.0,
                damping: (p - 3.0) / 10.0,
                sigma: None,
                reduced_frequency: None,
                shape: vec![c64::new(1.0, 0.0)],
            }])
        }
    }

    #[test]
    fn failed_points_are_reported_and_crossings_refined() {
        let start = StartModes {
            kinds: vec![ModeKind::Flap],
            shapes: vec![vec![c64::new(1.0, 0.0)]],
            frequencies: vec![10.0],
        };
        let t = trace(&Line, &[0.0, 1.0, 2.0, 2.5, 3.5, 4.0], &start);
        assert_eq!(t.failures.len(), 1);
        assert_eq!(t.failures[0].0, 2.0);
        assert!(t.branches[0].roots[2].is_none() && t.branches[0].roots[3].is_some());
        assert_eq!(t.flutter.len(), 1);
        assert!(
            (t.flutter[0].speed - 3.0).abs() < 1e-9,
            "{}",
            t.flutter[0].speed
        );
    }
}
