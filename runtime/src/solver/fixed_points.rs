//! Every fixed point of the modified k method at a sweep point, found
//! without a path (issue 23, item 3).
//!
//! The modified k method's condition at one point is ω_r(ω) = ω: the r-th
//! root in frequency rank of eq. 4-24 with the aerodynamics evaluated at ω
//! must have frequency ω. With Loewy's wake near resonance f_r(ω) = ω_r(ω) − ω
//! has several zeros, and an iteration started from the previous point's
//! root settles on one of them by its path, so on the grid. Here f_r is
//! sampled for every rank at once (one full solve gives every rank) on a
//! lattice of ω fixed in absolute terms, ω_i = 2^(i/[`STEPS_PER_OCTAVE`])
//! rad/s, over the range where any rank can have a zero, and every sign
//! change is closed by the Illinois method. The roots at a point are then a
//! function of the point alone: not of the grid, the sweep's direction or a
//! first guess. The tracker assigns them to the modes.
//!
//! A sign change that closes on a jump of ω_r instead of a zero (at h = 0
//! Loewy's C(k, h, m) is singular at every integer m) is kept as a
//! [`Discontinuity`]; the number of fixed points of each rank at each point
//! is kept too, so that a branch appearing or vanishing between two points
//! (two fixed points meeting and leaving the real line) is reported.

use super::branches::{follow, BranchEnd, Crossing, Seen};
use super::iteration::{same_root, HarmonicPoint};
use super::modified_k::{roots_at, values_at, ModalPencil, SETTINGS};
use super::{continuation, Plant, Root, RootSolver, Work};
use crate::aero::HarmonicAero;
use crate::error::AnalysisError;
use crate::solver::tracking::Candidate;
use rayon::prelude::*;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

/// Lattice points per doubling of ω: a step of 19 %. Two fixed points of one
/// rank closer than a step (a fold about to close) are not seen.
const STEPS_PER_OCTAVE: f64 = 4.0;

/// The scan of a point ends below where every root lies this factor above ω,
/// and above where every ranked root lies this factor below it: no rank can
/// have a fixed point beyond.
const CLEAR: f64 = 1.3;

/// Lattice points solved at once in a scan, at most: one per thread, so
/// that few are solved past the one that ends the walk (they are dropped).
const BATCH: usize = 4;

/// At most this many lattice points per scan (a guard: about 42 octaves).
const MAX_SAMPLES: usize = 256;

/// Relative width of a closed bracket at which a sign change whose |f| is
/// still above [`JUMP_RESIDUAL`]·ω at both ends is a jump of ω_r, not a zero
/// (a slope of ω_r above 100, where the aerodynamics are singular).
const JUMP_WIDTH: f64 = 1e-6;

/// See [`JUMP_WIDTH`].
const JUMP_RESIDUAL: f64 = 1e-4;

/// Relative width at which a bracket is closed whatever its residual.
const CLOSED_WIDTH: f64 = 1e-12;

/// Octaves below the anchor (the rotor speed) that the scan reaches at most:
/// fixed points below an eighth of the rotor speed are quasi-static roots,
/// which the divergence scan covers.
const OCTAVES_BELOW: i64 = 3;

/// Evaluations allowed to close one bracket.
const MAX_CLOSING: usize = 40;

/// The lattice frequency of index i, rad/s.
fn lattice(i: i64) -> f64 {
    (i as f64 / STEPS_PER_OCTAVE).exp2()
}

/// The index of the lattice point at or below ω.
fn index_below(omega: f64) -> i64 {
    (omega.log2() * STEPS_PER_OCTAVE).floor() as i64
}

/// The ranked roots at one ω: entry r is the frequency of the r-th root in
/// ascending frequency (the modified k method's pencil has no overdamped
/// roots: a root with Re λ ≤ 0 is no oscillation and is left out); ranks
/// past the last root are missing. The frequencies alone: a root is solved
/// with its shape only where a bracket closes on it ([`PointProblem::root`]).
struct Sample {
    omega: f64,
    ranks: Vec<f64>,
}

impl Sample {
    /// f_r = ω_r(ω) − ω, `None` where the rank is missing.
    fn residual(&self, rank: usize) -> Option<f64> {
        Some(self.ranks.get(rank)? - self.omega)
    }

    /// Every root lies above ω by [`CLEAR`].
    fn clear_below(&self) -> bool {
        self.ranks
            .iter()
            .all(|&frequency| frequency >= CLEAR * self.omega)
    }

    /// Every ranked root of the ranks sought lies below ω by [`CLEAR`].
    fn clear_above(&self, ranks: usize) -> bool {
        self.ranks
            .iter()
            .take(ranks)
            .all(|&frequency| frequency * CLEAR <= self.omega)
    }
}

/// Whether a root of a solve at frozen ω takes a rank: an oscillation with
/// finite values.
fn oscillatory(frequency: f64, damping: f64) -> bool {
    frequency > 0.0 && frequency.is_finite() && damping.is_finite()
}

/// What the search has spent: eigen solves by their values alone, and with
/// the shapes.
#[derive(Default)]
struct Spent {
    values: AtomicUsize,
    full: AtomicUsize,
}

/// The eigenproblem of one sweep point as a function of ω.
struct PointProblem<'p> {
    point: HarmonicPoint<'p>,
    /// The point's pencil in its natural modes, where they diagonalise it.
    modal: Option<ModalPencil>,
    parameter: f64,
    spent: &'p Spent,
}

impl PointProblem<'_> {
    /// The ranked values at ω.
    fn sample(&self, omega: f64) -> Result<Sample, AnalysisError> {
        self.spent.values.fetch_add(1, Ordering::Relaxed);
        let values = match &self.modal {
            Some(modal) => modal.values_at(&self.point, self.parameter, omega)?,
            None => values_at(&self.point, self.parameter, omega)?,
        };
        let mut ranks: Vec<f64> = values
            .into_iter()
            .filter(|&(frequency, damping)| oscillatory(frequency, damping))
            .map(|(frequency, _)| frequency)
            .collect();
        ranks.sort_by(f64::total_cmp);
        Ok(Sample { omega, ranks })
    }

    /// The root of rank `rank` at ω with its shape: a full solve, ranked as
    /// [`Self::sample`] ranks the same values.
    fn root(&self, omega: f64, rank: usize) -> Result<Option<Root>, AnalysisError> {
        self.spent.full.fetch_add(1, Ordering::Relaxed);
        let mut roots: Vec<Root> = roots_at(&self.point, self.parameter, omega)?
            .into_iter()
            .filter(|r| oscillatory(r.frequency, r.damping))
            .collect();
        roots.sort_by(|a, b| a.frequency.total_cmp(&b.frequency));
        Ok(roots.into_iter().nth(rank))
    }
}

/// The lattice samples from index `from` on in steps of `step` (±1), solved
/// [`BATCH`] (or one per thread, if fewer) at a time, up to and including
/// the first that `done` accepts: the samples are those of the lattice
/// whatever the batch, so the batch changes only the work.
fn walk(
    problem: &PointProblem,
    from: i64,
    step: i64,
    floor: i64,
    done: &(dyn Fn(&Sample) -> bool + Sync),
) -> Result<Vec<Sample>, AnalysisError> {
    let mut out = Vec::new();
    let mut next = from;
    let size = rayon::current_num_threads().clamp(1, BATCH) as i64;
    while out.len() < MAX_SAMPLES {
        let batch: Vec<i64> = (0..size)
            .map(|k| next + step * k)
            .take_while(|&i| i >= floor)
            .collect();
        if batch.is_empty() {
            break;
        }
        next += step * batch.len() as i64;
        let solved: Vec<Result<Sample, AnalysisError>> = batch
            .par_iter()
            .map(|&i| problem.sample(lattice(i)))
            .collect();
        for s in solved {
            let s = s?;
            let stop = done(&s);
            out.push(s);
            if stop {
                return Ok(out);
            }
        }
    }
    Ok(out)
}

/// A sign change of f_r across which ω_r jumps instead of passing through ω:
/// a singularity of the aerodynamics in ω.
#[derive(Clone, Debug, PartialEq)]
pub struct Discontinuity {
    pub rank: usize,
    /// ω of the jump, rad/s.
    pub frequency: f64,
    /// ω_r just below and just above it, rad/s (0 for an overdamped rank).
    pub across: [f64; 2],
}

/// The fixed points at one point and the jumps found between them.
#[derive(Default)]
struct AtPoint {
    roots: Vec<Root>,
    discontinuities: Vec<Discontinuity>,
}

/// What closing one bracket of f_r gave.
enum Closed {
    Root(Root),
    Jump(Discontinuity),
    Nothing,
}

/// The Illinois method on f_r between two samples of opposite sign; the
/// root it settles on solved again with its shape.
fn close(
    problem: &PointProblem,
    rank: usize,
    a: &Sample,
    b: &Sample,
    tolerance: f64,
) -> Result<Closed, AnalysisError> {
    let at = |s: &Sample| (s.omega, s.residual(rank).unwrap_or(f64::NAN));
    let ((mut wa, mut fa), (mut wb, mut fb)) = (at(a), at(b));
    let (mut ra, mut rb) = (a.ranks[rank], b.ranks[rank]);
    let mut side = 0i8;
    for _ in 0..MAX_CLOSING {
        for (w, f) in [(wa, fa), (wb, fb)] {
            if f.abs() <= tolerance * w {
                return Ok(problem.root(w, rank)?.map_or(Closed::Nothing, Closed::Root));
            }
        }
        let width = (wb - wa).abs() / wa.max(wb);
        let jumps = width <= JUMP_WIDTH && fa.abs().min(fb.abs()) > JUMP_RESIDUAL * wa.max(wb);
        if jumps || width <= CLOSED_WIDTH {
            return Ok(Closed::Jump(Discontinuity {
                rank,
                frequency: 0.5 * (wa + wb),
                across: [ra, rb],
            }));
        }
        let mut w = wb - fb * (wb - wa) / (fb - fa);
        if !(w > wa.min(wb) && w < wa.max(wb)) {
            w = 0.5 * (wa + wb);
        }
        let s = problem.sample(w)?;
        let Some(f) = s.residual(rank) else {
            return Ok(Closed::Nothing);
        };
        let r = s.ranks[rank];
        if (f > 0.0) == (fa > 0.0) {
            (wa, fa, ra) = (w, f, r);
            if side == 1 {
                fb *= 0.5;
            }
            side = 1;
        } else {
            (wb, fb, rb) = (w, f, r);
            if side == -1 {
                fa *= 0.5;
            }
            side = -1;
        }
    }
    Ok(Closed::Nothing)
}

/// Every zero of f_r, r < `ranks`, between consecutive `samples`.
fn close_all(
    problem: &PointProblem,
    samples: &[Sample],
    ranks: usize,
    tolerance: f64,
) -> Result<AtPoint, AnalysisError> {
    let mut brackets = Vec::new();
    for rank in 0..ranks {
        for (i, pair) in samples.windows(2).enumerate() {
            if let (Some(fa), Some(fb)) = (pair[0].residual(rank), pair[1].residual(rank)) {
                if (fa > 0.0) != (fb > 0.0) {
                    brackets.push((rank, i));
                }
            }
        }
    }
    let closed: Vec<Result<Closed, AnalysisError>> = brackets
        .par_iter()
        .map(|&(rank, i)| close(problem, rank, &samples[i], &samples[i + 1], tolerance))
        .collect();
    let mut out = AtPoint::default();
    for c in closed {
        match c? {
            Closed::Root(r) => {
                if out.roots.iter().all(|o| !same_root(o, &r, tolerance)) {
                    out.roots.push(r);
                }
            }
            Closed::Jump(d) => out.discontinuities.push(d),
            Closed::Nothing => {}
        }
    }
    Ok(out)
}

/// Every fixed point of ranks 0 .. `ranks` at a point: the lattice scanned
/// down from `anchor` until every root is clear above ω, and up from it until
/// every ranked root is clear below.
fn every_fixed_point(
    problem: &PointProblem,
    anchor: f64,
    ranks: usize,
    tolerance: f64,
) -> Result<AtPoint, AnalysisError> {
    let i0 = index_below(anchor.max(1e-6));
    let floor = i0 - OCTAVES_BELOW * STEPS_PER_OCTAVE as i64;
    let mut samples = walk(problem, i0 - 1, -1, floor, &Sample::clear_below)?;
    samples.reverse();
    samples.extend(walk(problem, i0, 1, floor, &|s: &Sample| {
        s.clear_above(ranks)
    })?);
    close_all(problem, &samples, ranks, tolerance)
}

/// The fixed points of ranks 0 .. `ranks` in the lattice steps about ω: the
/// same brackets, closed the same way, as [`every_fixed_point`] finds there.
fn fixed_points_near(
    problem: &PointProblem,
    omega: f64,
    ranks: usize,
    tolerance: f64,
) -> Result<AtPoint, AnalysisError> {
    let i = index_below(omega.max(1e-6));
    let samples: Vec<Sample> = (i - 2..=i + 3)
        .into_par_iter()
        .map(|i| problem.sample(lattice(i)))
        .collect::<Result<_, _>>()?;
    close_all(problem, &samples, ranks, tolerance)
}

/// Lattice points of the sweep parameter per doubling: a step of 9 %, which
/// the pairing halves where it is too coarse ([`super::branches`]). At 4 per
/// octave the IEA 15 MW blade's first flutter point at λ = 0 (5.43 rpm, on
/// Loewy's resonance) is stepped over between 5 and 6 rpm
/// (`tests/tests/fixed_points.rs`).
const SWEEP_STEPS_PER_OCTAVE: f64 = 8.0;

/// The points branches are followed at over [lo, hi] (SI, > 0): the ends
/// and the lattice 2^(j/[`SWEEP_STEPS_PER_OCTAVE`]) between them, fixed in
/// absolute terms as the ω lattice is ([`lattice`]). A point at or below 0
/// has no lattice; the ends alone are returned then.
fn sweep_lattice(lo: f64, hi: f64) -> Vec<f64> {
    let mut out = vec![lo];
    if lo > 0.0 && hi > lo {
        let index = |p: f64| p.log2() * SWEEP_STEPS_PER_OCTAVE;
        let first = index(lo).floor() as i64 + 1;
        let last = index(hi).ceil() as i64 - 1;
        out.extend(
            (first..=last)
                .map(|j| (j as f64 / SWEEP_STEPS_PER_OCTAVE).exp2())
                .filter(|&p| p > lo && p < hi),
        );
    }
    if hi > lo {
        out.push(hi);
    }
    out
}

/// A jump of ω_r at a sweep point.
#[derive(Clone, Debug, PartialEq)]
pub struct PointDiscontinuity {
    pub parameter: f64,
    pub jump: Discontinuity,
}

/// What the fixed-point search saw over a sweep: where branches appear or
/// vanish, their crossings of g = 0, and where ω_r jumps.
#[derive(Clone, Debug, Default)]
pub struct FixedPointReport {
    pub ends: Vec<BranchEnd>,
    pub crossings: Vec<Crossing>,
    pub discontinuities: Vec<PointDiscontinuity>,
}

/// A solved sweep point: its parameter, fixed points and jumps.
type SeenPoint = (f64, Vec<Root>, Vec<Discontinuity>);

/// The modified k method by every fixed point of every rank
/// ([`every_fixed_point`]) of eq. 4-24.
pub struct EveryFixedPoint<'a> {
    plant: &'a dyn Plant,
    aero: &'a dyn HarmonicAero,
    /// Ranks sought: the tracked modes and one more.
    ranks: usize,
    spent: Spent,
    /// Per sweep point solved: its parameter, fixed points, jumps. A point
    /// asked for again (tracking's halved steps, the branches' pairing) is
    /// answered from here.
    seen: Mutex<Vec<SeenPoint>>,
}

impl<'a> EveryFixedPoint<'a> {
    pub fn new(plant: &'a dyn Plant, aero: &'a dyn HarmonicAero, ranks: usize) -> Self {
        EveryFixedPoint {
            plant,
            aero,
            ranks,
            spent: Spent::default(),
            seen: Mutex::new(Vec::new()),
        }
    }
}

impl EveryFixedPoint<'_> {
    /// Where the scan of a point starts: the rotor speed there (a blade's
    /// lowest modes lie about 1/rev and above), else the lowest natural
    /// frequency. A frequency of the point itself, so that the scan does not
    /// depend on the sweep.
    fn anchor(&self, parameter: f64) -> f64 {
        let omega = self.plant.operating(parameter).rotor_speed;
        if omega > 0.0 {
            omega
        } else {
            self.plant
                .start()
                .frequencies
                .first()
                .copied()
                .unwrap_or(1.0)
        }
    }

    /// `f` applied to the eigenproblem at a sweep point; the roots it finds
    /// placed on the sweep.
    fn at(
        &self,
        parameter: f64,
        f: impl FnOnce(&PointProblem) -> Result<AtPoint, AnalysisError>,
    ) -> Result<AtPoint, AnalysisError> {
        let at = self.plant.operating(parameter);
        let structure = self.plant.structure(&at);
        let point = HarmonicPoint {
            structure: &structure,
            aero: self.aero,
            at,
            hysteretic_damping: structure.hysteretic_damping(self.plant.structural_damping())?,
        };
        let mut out = f(&PointProblem {
            modal: ModalPencil::new(&point),
            point,
            parameter,
            spent: &self.spent,
        })?;
        self.plant.place(&at, &mut out.roots);
        Ok(out)
    }
}

impl RootSolver for EveryFixedPoint<'_> {
    fn roots(
        &self,
        parameter: f64,
        _hint: Option<&[Option<Root>]>,
    ) -> Result<Vec<Root>, AnalysisError> {
        let known = |seen: &[SeenPoint]| {
            seen.iter()
                .find(|(p, ..)| p.to_bits() == parameter.to_bits())
                .map(|(_, roots, _)| roots.clone())
        };
        if let Some(roots) = known(&self.seen.lock().expect("no solve panics")) {
            return Ok(roots);
        }
        let tolerance = SETTINGS.tolerance;
        let found = self.at(parameter, |p| {
            every_fixed_point(p, self.anchor(parameter), self.ranks, tolerance)
        })?;
        self.seen.lock().expect("no solve panics").push((
            parameter,
            found.roots.clone(),
            found.discontinuities,
        ));
        Ok(found.roots)
    }

    /// Eigen solves spent, by their values alone or with the shapes, as
    /// `full_solves` (the search iterates no mode).
    fn work(&self) -> Option<Work> {
        let spent = |c: &AtomicUsize| c.load(Ordering::Relaxed);
        Some(Work {
            mode_points: 0,
            full_solves: spent(&self.spent.values) + spent(&self.spent.full),
            newton_steps: 0,
        })
    }

    fn root_of(&self, parameter: f64, target: &Candidate) -> Result<Option<Root>, AnalysisError> {
        let tolerance = SETTINGS.tolerance;
        let near = self.at(parameter, |p| {
            fixed_points_near(p, target.frequency, self.ranks, tolerance)
        })?;
        Ok(continuation(target, &near.roots))
    }

    /// The branches are followed over [`sweep_lattice`] between the sweep's
    /// ends, not over its grid: the points they are paired at, and so the
    /// crossings they give, are the same whatever the grid.
    fn fixed_points(&self, noise: f64) -> Option<FixedPointReport> {
        let ends = {
            let seen = self.seen.lock().expect("no solve panics");
            let lo = seen.iter().map(|s| s.0).reduce(f64::min);
            let hi = seen.iter().map(|s| s.0).reduce(f64::max);
            lo.zip(hi)
        };
        let lattice = ends.map_or_else(Vec::new, |(lo, hi)| sweep_lattice(lo, hi));
        let roots: Seen = lattice
            .par_iter()
            .filter_map(|&p| Some((p, self.roots(p, None).ok()?)))
            .collect();
        let (ends, crossings) = follow(self, roots, noise);
        let seen = self.seen.lock().expect("no solve panics").clone();
        let mut discontinuities: Vec<PointDiscontinuity> = seen
            .into_iter()
            .flat_map(|(parameter, _, jumps)| {
                jumps
                    .into_iter()
                    .map(move |jump| PointDiscontinuity { parameter, jump })
            })
            .collect();
        discontinuities.sort_by(|a, b| a.parameter.total_cmp(&b.parameter));
        discontinuities.dedup();
        Some(FixedPointReport {
            ends,
            crossings,
            discontinuities,
        })
    }
}
