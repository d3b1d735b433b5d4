//! The flutter analysis of a case: the method's theory and solver, the
//! sweep, mode tracking, flutter and divergence points.

use crate::aero::finite_state::{self, SectionStates};
use crate::aero::theodorsen::theodorsen;
use crate::aero::{dynamic_inflow, inflow, peters_2d, strip, wagner};
use crate::case::{Case, Kind, SweepVariable};
use crate::error::{AnalysisError, Error, InputError};
use crate::linalg;
use crate::model::Model;
use crate::solver::k_method::{HarmonicAero, KMethod};
use crate::solver::p_method::{PMethod, StateSpace, StateSpaceAero};
use crate::solver::pk_method::PkMethod;
use crate::solver::{trace, DivergencePoint, FlutterPoint, StartModes, Trace};
use faer::{c64, Mat};

/// The analysis methods (DESIGN.md, "Command line").
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    TheodorsenK,
    TheodorsenPk,
    LoewyK,
    WagnerP,
    PittPetersP,
    PetersHeP,
    Peters2dP,
}

/// Default number of Peters–He states (a Table 3.1 total).
pub const PETERS_HE_DEFAULT_STATES: usize = 21;

/// Default number of Peters 2-D inflow states: the most accurate closed-form
/// model (see [`crate::aero::peters_2d`]).
pub const PETERS_2D_DEFAULT_STATES: usize = 8;

impl Method {
    pub const ALL: [Method; 7] = [
        Method::TheodorsenK,
        Method::TheodorsenPk,
        Method::LoewyK,
        Method::WagnerP,
        Method::PittPetersP,
        Method::PetersHeP,
        Method::Peters2dP,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Method::TheodorsenK => "theodorsen-k",
            Method::TheodorsenPk => "theodorsen-pk",
            Method::LoewyK => "loewy-k",
            Method::WagnerP => "wagner-p",
            Method::PittPetersP => "pitt-peters-p",
            Method::PetersHeP => "peters-he-p",
            Method::Peters2dP => "peters-2d-p",
        }
    }

    /// One line on the method, for help texts and errors.
    pub fn summary(self) -> &'static str {
        match self {
            Method::TheodorsenK => "Theodorsen strip theory, k method (V-g; on a rotor the modified k method): damping meaningful only at g = 0",
            Method::TheodorsenPk => "Theodorsen strip theory, p-k method: damping meaningful at every speed",
            Method::LoewyK => "Loewy's returning wake C(k, h, m), modified k method, rotor in hover only; analysis.frequency_ratio fixes m, analysis.inflow_ratio sets h",
            Method::WagnerP => "Wagner's function (Jones's two lag states), p method; optional 3-D lift slope (analysis.aspect_ratio)",
            Method::PittPetersP => "Pitt-Peters 3-state dynamic inflow on one blade frozen at 90° azimuth, p method",
            Method::PetersHeP => "Peters-He finite-state wake on one blade frozen at 90° azimuth, p method; --states: a Table 3.1 total (1, 3, 6, 10, 15, 21, 28, …; default 21)",
            Method::Peters2dP => "Peters' 2-D finite-state inflow, p method; --states N (1 to 15, best 8 to 10; default 8)",
        }
    }

    pub fn parse(s: &str) -> Result<Method, String> {
        Method::ALL
            .iter()
            .copied()
            .find(|m| m.name() == s)
            .ok_or_else(|| {
                let names: Vec<&str> = Method::ALL.iter().map(|m| m.name()).collect();
                format!(
                    "unknown method \"{s}\"; the methods are {}",
                    names.join(", ")
                )
            })
    }

    /// Whether the solver is a k-type (g is artificial damping, meaningful only at zero).
    pub fn is_k_type(self) -> bool {
        matches!(self, Method::TheodorsenK | Method::LoewyK)
    }
}

/// The outcome of `aeroflutter flutter`.
#[derive(Clone, Debug)]
pub struct FlutterAnalysis {
    pub method: Method,
    pub variable: SweepVariable,
    /// Sweep bounds in SI (rad/s for a rotor-speed sweep).
    pub from: f64,
    pub to: f64,
    pub trace: Trace,
    /// Flutter points inside [from, to].
    pub flutter: Vec<FlutterPoint>,
    pub divergence: Vec<DivergencePoint>,
    pub verdict: Verdict,
    pub warnings: Vec<String>,
}

/// What the analysis says of the flutter boundary.
#[derive(Clone, Debug, PartialEq)]
pub enum Verdict {
    /// The first flutter point is the boundary.
    Flutter,
    /// A mode is already unstable at the start of the sweep: the boundary
    /// lies below it.
    UnstableAtStart { mode: usize, damping: f64 },
    /// No tracked mode crosses to instability in the sweep.
    Stable,
    /// No crossing was found, but some sweep points could not be solved: the
    /// sweep cannot back "no flutter".
    Incomplete { failed: usize, points: usize },
    /// The damping stays within round-off everywhere (e.g. near vacuum): a
    /// neutral structure, whose sign flips of g are noise, not flutter.
    Neutral { damping_scale: f64 },
}

/// One warning for the sweep points whose solve failed: how many, the first
/// and why.
pub(crate) fn failure_summary(
    failures: &[(f64, String)],
    points: usize,
    describe: &dyn Fn(f64) -> String,
) -> Option<String> {
    let (first, why) = failures.first()?;
    Some(if failures.len() == 1 {
        format!("no solution at {}: {why}", describe(*first))
    } else {
        format!(
            "no solution at {} of {points} points (first at {}: {why})",
            failures.len(),
            describe(*first)
        )
    })
}

/// The flutter points inside [from, to], the verdict, and the warnings of a
/// trace (`describe` names a sweep parameter).
pub(crate) fn conclude(
    trace: &Trace,
    from: f64,
    to: f64,
    describe: &dyn Fn(f64) -> String,
) -> (Vec<FlutterPoint>, Verdict, Vec<String>) {
    let mut warnings: Vec<String> =
        failure_summary(&trace.failures, trace.parameters.len(), describe)
            .into_iter()
            .collect();
    for g in &trace.gaps {
        let kind = trace.branches[g.mode - 1].kind.name();
        warnings.push(format!(
            "mode {} ({kind}) has no oscillatory root at {} of {} sweep points (from {}: overdamped, or its iteration did not converge); it is shown as a gap there",
            g.mode,
            g.points,
            trace.parameters.len(),
            describe(g.first)
        ));
    }
    for j in &trace.jumps {
        warnings.push(format!(
            "at {} the damping of mode {} jumps from {:.4} to {:.4} instead of crossing zero: the iteration has two solutions there (e.g. Loewy's wake near resonance); the flutter point is where the unstable one appears",
            describe(j.parameter),
            j.mode,
            j.damping[0],
            j.damping[1]
        ));
    }
    for (a, b) in &trace.unresolved {
        warnings.push(format!(
            "the modes could not be followed between {} and {}: the sweep is too coarse there; add sweep points",
            describe(*a),
            describe(*b),
        ));
    }
    let flutter: Vec<FlutterPoint> = trace
        .flutter
        .iter()
        .filter(|f| f.speed >= from && f.speed <= to)
        .cloned()
        .collect();
    let unstable = trace.unstable_at(from);
    let verdict = if let Some(&(mode, damping)) = unstable.first() {
        Verdict::UnstableAtStart { mode, damping }
    } else if !flutter.is_empty() {
        Verdict::Flutter
    } else if trace.is_neutral() {
        Verdict::Neutral {
            damping_scale: trace.damping_scale,
        }
    } else if !trace.failures.is_empty() {
        Verdict::Incomplete {
            failed: trace.failures.len(),
            points: trace.parameters.len(),
        }
    } else {
        Verdict::Stable
    };
    (flutter, verdict, warnings)
}

/// The static aeroelastic stiffness at a sweep parameter (for divergence).
type StaticStiffness<'a> = Box<dyn Fn(f64) -> Result<Mat<f64>, AnalysisError> + 'a>;

/// Number of structural modes tracked.
pub const TRACKED_MODES: usize = 6;

/// Theodorsen's strip theory on a fixed wing.
struct TheodorsenWing<'a> {
    model: &'a Model<'a>,
}

impl HarmonicAero for TheodorsenWing<'_> {
    fn force(&self, omega: f64, speed: f64) -> Mat<c64> {
        strip::wing_force(
            &self.model.integrator,
            &self.model.basis,
            self.model.case.air_density,
            speed,
            omega,
            &theodorsen,
        )
    }
}

/// A 2-D finite-state model (Wagner, Peters 2-D) on a fixed wing.
struct FiniteStateWing<'a> {
    structure: &'a crate::structure::Structure,
    model: &'a Model<'a>,
    rho: f64,
    states: SectionStates,
    lag_terms: usize,
}

impl StateSpaceAero for FiniteStateWing<'_> {
    fn model(&self, speed: f64) -> Result<StateSpace, AnalysisError> {
        Ok(finite_state::state_space(
            self.structure,
            &self.model.integrator,
            self.rho,
            [speed, 0.0],
            &self.states,
            self.lag_terms,
        ))
    }
}

/// The Peters–He state set: `--states` (a Table 3.1 total) if given, else
/// analysis.harmonics × analysis.order if given, else analysis.states or 21.
pub fn peters_he_states(case: &Case, cli_states: Option<usize>) -> inflow::PetersHeStates {
    match (cli_states, case.analysis.harmonics, case.analysis.order) {
        (Some(n), _, _) => inflow::PetersHeStates::Total(n),
        (None, Some(harmonics), Some(order)) => {
            inflow::PetersHeStates::Harmonics { harmonics, order }
        }
        _ => {
            inflow::PetersHeStates::Total(case.analysis.states.unwrap_or(PETERS_HE_DEFAULT_STATES))
        }
    }
}

/// A dynamic-inflow model on a fixed wing: V_ref = U, R = semi-span, ψ = 90°.
struct InflowWing<'a> {
    structure: &'a crate::structure::Structure,
    model: &'a Model<'a>,
    rho: f64,
    inflow: inflow::InflowModel,
}

impl StateSpaceAero for InflowWing<'_> {
    fn model(&self, speed: f64) -> Result<StateSpace, AnalysisError> {
        let at = dynamic_inflow::Frozen {
            speed: [speed, 0.0],
            reference_speed: speed,
            radius: self.model.case.span.tip,
            azimuth: std::f64::consts::FRAC_PI_2,
        };
        Ok(dynamic_inflow::state_space(
            self.structure,
            &self.model.integrator,
            self.rho,
            &at,
            &self.inflow,
        ))
    }
}

/// The half chord that defines k: the span average ∫ b dr / L.
pub fn reference_half_chord(case: &Case) -> f64 {
    let s = &case.span;
    s.segments
        .iter()
        .map(|g| g.section.half_chord() * (g.to - g.from))
        .sum::<f64>()
        / s.length()
}

/// Runs the flutter analysis of a case with a method.
/// `states` overrides `analysis.states` for the methods that have inflow states.
pub fn analyse(
    case: &Case,
    method: Method,
    cli_states: Option<usize>,
) -> Result<FlutterAnalysis, Error> {
    let states = cli_states.or(case.analysis.states);
    let peters_he = peters_he_states(case, cli_states);
    let sweep = case.sweep.ok_or_else(|| {
        InputError::new(
            &case.file,
            Some("sweep"),
            None,
            "a flutter analysis needs a [sweep] table (variable, from, to, points)",
        )
    })?;
    if let Kind::Rotor { .. } = case.kind {
        return crate::rotor::analyse(case, method, states, peters_he, sweep);
    }
    let model = Model::new(case)?;
    let structure = model.structure(0.0);
    let start = StartModes::from_modes(&crate::modes::natural_modes(&structure)?, TRACKED_MODES);
    let b = reference_half_chord(case);
    let speeds = linspace(sweep.from, sweep.to, sweep.points);
    let mut warnings = Vec::new();
    let rho = case.air_density;
    let harmonic = TheodorsenWing { model: &model };
    let (trace, static_stiffness): (Trace, StaticStiffness<'_>) = match method {
        Method::LoewyK => {
            return Err(InputError::new(&case.file, Some("analysis.method"), None, "loewy-k applies to a rotor (structure.kind = \"rotor\"): Loewy's returning wake needs a rotor speed").into());
        }
        Method::TheodorsenK | Method::TheodorsenPk => {
            let trace = if method == Method::TheodorsenK {
                // Reduced velocities 1/k covering every tracked mode over [from, to].
                let w_hi = start.frequencies.last().copied().unwrap_or(1.0) * 1.5;
                let w_lo = start.frequencies[0] * 0.5;
                let lo = above_zero(sweep.from, sweep.to) / (b * w_hi);
                let hi = sweep.to / (b * w_lo);
                let params = geomspace(lo, hi, sweep.points.max(2) * 2);
                let solver = KMethod {
                    mass: &structure.mass,
                    stiffness: &structure.stiffness,
                    aero: &harmonic,
                    reference_half_chord: b,
                };
                trace(&solver, &params, &start)
            } else {
                let solver = PkMethod {
                    mass: &structure.mass,
                    stiffness: &structure.stiffness,
                    aero: &harmonic,
                    reference_half_chord: b,
                    start: &start,
                };
                trace(&solver, &speeds, &start)
            };
            let k = structure.stiffness.clone();
            let harmonic = &harmonic;
            (
                trace,
                Box::new(move |u| {
                    let f = harmonic.force(0.0, u);
                    Ok(Mat::from_fn(k.nrows(), k.ncols(), |i, j| {
                        k[(i, j)] - f[(i, j)].re
                    }))
                }),
            )
        }
        Method::PittPetersP | Method::PetersHeP => {
            let flow = inflow::Flow::fixed_wing();
            // One lifting line (Q = 1), as the thesis's fixed-wing equations have it.
            let inflow = match method {
                Method::PittPetersP => inflow::pitt_peters(&flow, 1),
                _ => inflow::peters_he_selected(peters_he, &flow, 1),
            }
            .map_err(|m| InputError::new(&case.file, Some("analysis.states"), None, m))?;
            let aero = InflowWing {
                structure: &structure,
                model: &model,
                rho,
                inflow,
            };
            let solver = PMethod {
                aero: &aero,
                reference_half_chord: b,
            };
            let trace = trace(&solver, &speeds, &start);
            (trace, Box::new(move |u| aero.model(u)?.static_stiffness()))
        }
        Method::WagnerP | Method::Peters2dP => {
            let states = match method {
                Method::WagnerP => wagner::jones_states(case.analysis.aspect_ratio),
                _ => {
                    let n = states.unwrap_or(PETERS_2D_DEFAULT_STATES);
                    peters_2d::section_states(n).map_err(|m| {
                        InputError::new(&case.file, Some("analysis.states"), None, m)
                    })?
                }
            };
            let aero = FiniteStateWing {
                structure: &structure,
                model: &model,
                rho,
                states,
                lag_terms: model.basis.nt,
            };
            let solver = PMethod {
                aero: &aero,
                reference_half_chord: b,
            };
            let trace = trace(&solver, &speeds, &start);
            let structure = &structure;
            let model = &model;
            let states = aero.states.clone();
            (
                trace,
                Box::new(move |u| {
                    let aero = FiniteStateWing {
                        structure,
                        model,
                        rho,
                        states: states.clone(),
                        lag_terms: model.basis.nt,
                    };
                    aero.model(u)?.static_stiffness()
                }),
            )
        }
    };
    let (flutter, verdict, found) = conclude(&trace, sweep.from, sweep.to, &|u| {
        if method.is_k_type() {
            format!("1/k = {u:.4}")
        } else {
            format!("{u:.2} m/s")
        }
    });
    warnings.extend(found);
    let (divergence, failed) = divergence(
        &*static_stiffness,
        sweep.from,
        sweep.to,
        sweep.points,
        &|u| format!("{u:.2} m/s"),
    );
    warnings.extend(failed);
    Ok(FlutterAnalysis {
        method,
        variable: sweep.variable,
        from: sweep.from,
        to: sweep.to,
        trace,
        flutter,
        divergence,
        verdict,
        warnings,
    })
}

/// The start of a scan over [from, to]: `from`, or just above zero where
/// the sweep starts at rest (the aerodynamic states of the p-type models
/// decouple there, and 1/k = 0 has no k-method problem).
fn above_zero(from: f64, to: f64) -> f64 {
    if from > 0.0 {
        from
    } else {
        1e-3 * to
    }
}

/// Static divergence: speeds where the static aeroelastic stiffness becomes
/// singular, i.e. where a real root of the aeroelastic system crosses zero.
/// The count of negative real eigenvalues of the static stiffness is scanned
/// over the whole sweep and every increase is bisected to 1e-9 relative (two
/// in one step are found one by one). Points whose solve fails are skipped;
/// the warning on them (if any) is returned, `describe` naming a point.
pub(crate) fn divergence(
    static_stiffness: &dyn Fn(f64) -> Result<Mat<f64>, AnalysisError>,
    from: f64,
    to: f64,
    points: usize,
    describe: &dyn Fn(f64) -> String,
) -> (Vec<DivergencePoint>, Option<String>) {
    let negatives = |u: f64| -> Result<usize, AnalysisError> {
        let s = static_stiffness(u)?;
        let e = linalg::eig_real(s.as_ref()).map_err(|e| {
            AnalysisError(format!(
                "the static stiffness at {u:.4} could not be solved ({e})"
            ))
        })?;
        Ok(e.values
            .iter()
            .filter(|v| v.re < 0.0 && v.im.abs() <= 1e-9 * v.re.abs())
            .count())
    };
    let mut out = Vec::new();
    let mut failed = Vec::new();
    let mut prev: Option<(f64, usize)> = None;
    for u in linspace(above_zero(from, to), to, points) {
        match negatives(u) {
            Ok(now) => {
                if let Some((a, before)) = prev {
                    if now > before {
                        bisect_increases(&negatives, (a, before), (u, now), &mut out);
                    }
                }
                prev = Some((u, now));
            }
            Err(e) => failed.push((u, e.0)),
        }
    }
    let warning =
        failure_summary(&failed, points, describe).map(|w| format!("divergence scan: {w}"));
    (out, warning)
}

/// Every increase of the negative-eigenvalue count between `a` and `b`,
/// bisected to 1e-9 relative.
fn bisect_increases(
    negatives: &dyn Fn(f64) -> Result<usize, AnalysisError>,
    a: (f64, usize),
    b: (f64, usize),
    out: &mut Vec<DivergencePoint>,
) {
    let m = 0.5 * (a.0 + b.0);
    let count = match negatives(m) {
        Ok(count) if b.0 - a.0 > 1e-9 * b.0.abs() => count,
        // Converged, or unsolvable inside the bracket: its middle is the point.
        _ => {
            out.push(DivergencePoint { speed: m });
            return;
        }
    };
    if count > a.1 {
        bisect_increases(negatives, a, (m, count), out);
    }
    if b.1 > count {
        bisect_increases(negatives, (m, count), b, out);
    }
}

pub fn linspace(a: f64, b: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| a + (b - a) * i as f64 / (n.max(2) - 1) as f64)
        .collect()
}

fn geomspace(a: f64, b: f64, n: usize) -> Vec<f64> {
    let (la, lb) = (a.ln(), b.ln());
    (0..n)
        .map(|i| (la + (lb - la) * i as f64 / (n.max(2) - 1) as f64).exp())
        .collect()
}
