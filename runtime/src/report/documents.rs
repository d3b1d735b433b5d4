//! The JSON documents of the commands (docs/design.md, "Command line"), as
//! `Serialize` types: what each key holds is said once, in its type.

use super::flutter::{display_parameter, display_root_speed, variable_label};
use super::operating::OperatingDocument;
use super::verdict::verdict_entry;
pub use super::verdict::{UncertaintyEntry, VerdictDocument, VerdictEntry};
use crate::case::{Case, Kind, SweepVariable};
use crate::design::Obtained;
use crate::error::Error;
use crate::flutter::FlutterAnalysis;
use crate::model::fan::Fan;
use crate::model::modes::{Mode, ModeKind, ModeShape};
use crate::model::Model;
use crate::solver::{Branch, DivergencePoint, FlutterPoint, Root};
use crate::units::rad_s_to_rpm;
use serde::Serialize;
use std::f64::consts::PI;

/// One natural mode.
#[derive(Serialize)]
pub struct ModeEntry {
    pub index: usize,
    pub frequency_rad_s: f64,
    pub frequency_hz: f64,
    pub kind: ModeKind,
    /// Share of the strain energy in bending, 0..1.
    pub flap_energy_share: f64,
}

impl From<&Mode> for ModeEntry {
    fn from(m: &Mode) -> Self {
        ModeEntry {
            index: m.index,
            frequency_rad_s: m.frequency,
            frequency_hz: m.frequency_hz(),
            kind: m.kind,
            flap_energy_share: m.flap_share,
        }
    }
}

/// One natural mode with its shape along the span (`modes --json`).
#[derive(Serialize)]
pub struct ShapedModeEntry {
    #[serde(flatten)]
    pub mode: ModeEntry,
    pub shape: ModeShape,
}

/// `aeroflutter modes --json`.
#[derive(Serialize)]
pub struct ModesDocument {
    pub modes: Vec<ShapedModeEntry>,
}

/// Radii at which `modes --json` gives each shape.
pub const SHAPE_POINTS: usize = 21;

impl ModesDocument {
    /// The modes, each with its shape at [`SHAPE_POINTS`] radii.
    pub fn new(model: &Model, modes: &[Mode]) -> Self {
        ModesDocument {
            modes: modes
                .iter()
                .map(|m| ShapedModeEntry {
                    mode: ModeEntry::from(m),
                    shape: m.along_span(&model.basis, &model.case.span, SHAPE_POINTS),
                })
                .collect(),
        }
    }
}

/// The modes at one rotor speed of a fan diagram.
#[derive(Serialize)]
pub struct FanRow {
    pub rotor_speed_rpm: f64,
    pub modes: Vec<ModeEntry>,
}

/// `aeroflutter fan --json`.
#[derive(Serialize)]
pub struct FanDocument {
    pub fan: Vec<FanRow>,
}

impl FanDocument {
    pub fn new(fan: &Fan) -> Self {
        FanDocument {
            fan: fan
                .rpm
                .iter()
                .zip(&fan.modes)
                .map(|(r, m)| FanRow {
                    rotor_speed_rpm: *r,
                    modes: m.iter().map(ModeEntry::from).collect(),
                })
                .collect(),
        }
    }
}

/// Where a point lies: airspeed of a wing; rotor speed (its ratio to Ω0 and
/// the tip speed) and, in forward flight, the forward speed of a rotor; the
/// wind of a wind-speed sweep.
#[derive(Serialize, Default)]
pub struct Place {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub speed_m_s: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rotor_speed_rpm: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rotor_speed_ratio: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tip_speed_m_s: Option<f64>,
    /// V of a wind-speed sweep, m/s.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub wind_speed_m_s: Option<f64>,
}

impl Place {
    /// The place of a sweep parameter (SI).
    pub fn of(case: &Case, variable: SweepVariable, speed: f64) -> Place {
        match (case.kind, variable) {
            (Kind::Wing, _) => Place {
                speed_m_s: Some(speed),
                ..Place::default()
            },
            (Kind::Rotor { rotor_speed, .. }, SweepVariable::RotorSpeed) => Place {
                speed_m_s: None,
                rotor_speed_rpm: Some(rad_s_to_rpm(speed)),
                rotor_speed_ratio: Some(speed / rotor_speed),
                tip_speed_m_s: Some(speed * case.span.tip),
                wind_speed_m_s: None,
            },
            (Kind::Rotor { rotor_speed, .. }, SweepVariable::WindSpeed) => Place {
                rotor_speed_rpm: Some(rad_s_to_rpm(rotor_speed)),
                rotor_speed_ratio: Some(1.0),
                tip_speed_m_s: Some(rotor_speed * case.span.tip),
                wind_speed_m_s: Some(speed),
                ..Place::default()
            },
            (Kind::Rotor { rotor_speed, .. }, _) => Place {
                speed_m_s: Some(speed),
                rotor_speed_rpm: Some(rad_s_to_rpm(rotor_speed)),
                rotor_speed_ratio: Some(1.0),
                tip_speed_m_s: Some(rotor_speed * case.span.tip + speed),
                wind_speed_m_s: None,
            },
        }
    }
}

/// A flutter point.
#[derive(Serialize)]
pub struct FlutterEntry {
    #[serde(flatten)]
    pub place: Place,
    pub frequency_rad_s: f64,
    pub frequency_hz: f64,
    /// The tracked mode, from 1.
    pub mode: usize,
    pub kind: ModeKind,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reduced_frequency: Option<f64>,
}

impl FlutterEntry {
    pub fn new(case: &Case, a: &FlutterAnalysis, p: &FlutterPoint) -> Self {
        FlutterEntry {
            place: Place::of(case, a.variable, p.speed),
            frequency_rad_s: p.frequency,
            frequency_hz: p.frequency / (2.0 * PI),
            mode: p.mode,
            kind: p.kind,
            reduced_frequency: p.reduced_frequency,
        }
    }
}

/// A static divergence point (ω = 0), of no tracked mode.
#[derive(Serialize)]
pub struct DivergenceEntry {
    #[serde(flatten)]
    pub place: Place,
    pub frequency_rad_s: f64,
    pub frequency_hz: f64,
    /// Always "static".
    pub kind: &'static str,
}

impl DivergenceEntry {
    pub fn new(case: &Case, a: &FlutterAnalysis, p: &DivergencePoint) -> Self {
        DivergenceEntry {
            place: Place::of(case, a.variable, p.speed),
            frequency_rad_s: 0.0,
            frequency_hz: 0.0,
            kind: "static",
        }
    }
}

/// The swept quantity and its range, in the case's unit.
#[derive(Serialize)]
pub struct SweepRange {
    pub variable: &'static str,
    pub unit: &'static str,
    pub from: f64,
    pub to: f64,
}

/// One tracked mode's roots at every solved sweep point (null where it has
/// none): the V-g / V-ω data.
#[derive(Serialize)]
pub struct RootColumns {
    pub mode: usize,
    pub kind: ModeKind,
    /// In the case's unit (rotor speeds in rpm).
    pub speed: Vec<Option<f64>>,
    pub frequency_rad_s: Vec<Option<f64>>,
    pub damping_g: Vec<Option<f64>>,
    pub sigma_1_s: Vec<Option<f64>>,
    pub reduced_frequency: Vec<Option<f64>>,
}

/// Every tracked root.
#[derive(Serialize)]
pub struct Roots {
    pub points: usize,
    pub modes: Vec<RootColumns>,
}

/// A tracked mode.
#[derive(Serialize)]
pub struct ModeRef {
    pub mode: usize,
    pub kind: ModeKind,
}

/// Where a mode's root has drifted off the mode.
#[derive(Serialize)]
pub struct DriftEntry {
    pub mode: usize,
    pub points: usize,
    /// The first sweep point of the drift, in the case's unit.
    pub first: f64,
}

/// Where a mode has no root.
#[derive(Serialize)]
pub struct GapEntry {
    pub mode: usize,
    pub points: usize,
    /// The first sweep point of the gap, in the case's unit.
    pub first: f64,
    /// Each run of consecutive sweep points without a root: its first and
    /// last point, in the case's unit.
    pub intervals: Vec<[f64; 2]>,
}

/// A branch of fixed points that appears or vanishes between two solved
/// points (loewy-k, [`crate::solver::fixed_points`]).
#[derive(Serialize)]
pub struct BranchEndEntry {
    /// The solved sweep points it lies between, in the case's unit.
    pub between: [f64; 2],
    /// Its root on the side where it exists.
    pub frequency_rad_s: f64,
    pub damping: f64,
    /// true: it appears going up the sweep; false: it vanishes.
    pub appears: bool,
}

/// What the p-k or modified k iteration spent: full eigen solves and Newton
/// steps in all, and on average per mode and point.
#[derive(Serialize)]
pub struct IterationEntry {
    pub mode_points: usize,
    pub full_solves: usize,
    pub newton_steps: usize,
    pub full_solves_per_mode_point: f64,
    pub newton_steps_per_mode_point: f64,
}

impl IterationEntry {
    fn of(w: crate::solver::Work) -> IterationEntry {
        let per = |n: usize| n as f64 / w.mode_points.max(1) as f64;
        IterationEntry {
            mode_points: w.mode_points,
            full_solves: w.full_solves,
            newton_steps: w.newton_steps,
            full_solves_per_mode_point: per(w.full_solves),
            newton_steps_per_mode_point: per(w.newton_steps),
        }
    }
}

/// `aeroflutter flutter --json`.
#[derive(Serialize)]
pub struct FlutterDocument<'a> {
    pub case: &'a str,
    pub method: &'static str,
    pub sweep: SweepRange,
    pub flutter: Vec<FlutterEntry>,
    pub divergence: Vec<DivergenceEntry>,
    pub roots: Roots,
    pub modes: Vec<ModeRef>,
    pub verdict: VerdictDocument,
    pub gaps: Vec<GapEntry>,
    /// Branches of fixed points appearing or vanishing (loewy-k only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub branch_ends: Option<Vec<BranchEndEntry>>,
    /// Modes whose root drifted off the mode (shown as gaps), when any.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub drifts: Vec<DriftEntry>,
    pub eigen_solves: usize,
    /// The frequency iteration's work (p-k and modified k only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub iteration: Option<IterationEntry>,
    /// g_s of `structure.damping`.
    pub structural_damping: f64,
    /// g_j of `structure.mode_damping`, when the case gives them.
    #[serde(skip_serializing_if = "<[f64]>::is_empty")]
    pub mode_damping: &'a [f64],
    /// The rotor's operating state per sweep point, where `[operating]`
    /// computes the flow.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub operating: Option<OperatingDocument>,
    pub warnings: &'a [String],
}

impl<'a> FlutterDocument<'a> {
    pub fn new(case: &'a Case, a: &'a FlutterAnalysis) -> Self {
        let v = a.variable;
        let (variable, unit) = variable_label(v);
        let column = |b: &Branch, f: &dyn Fn(&Root) -> Option<f64>| -> Vec<Option<f64>> {
            b.roots
                .iter()
                .map(|r| r.as_ref().and_then(f).filter(|x| x.is_finite()))
                .collect()
        };
        let branches = &a.trace.branches;
        FlutterDocument {
            case: &case.title,
            method: a.method.name(),
            sweep: SweepRange {
                variable,
                unit,
                from: display_parameter(v, a.from),
                to: display_parameter(v, a.to),
            },
            flutter: a
                .flutter
                .iter()
                .map(|p| FlutterEntry::new(case, a, p))
                .collect(),
            divergence: a
                .divergence
                .iter()
                .map(|p| DivergenceEntry::new(case, a, p))
                .collect(),
            roots: Roots {
                points: a.trace.parameters.len(),
                modes: branches
                    .iter()
                    .map(|b| RootColumns {
                        mode: b.mode,
                        kind: b.kind,
                        speed: b
                            .roots
                            .iter()
                            .zip(&a.trace.parameters)
                            .map(|(r, &p)| {
                                r.as_ref()
                                    .map(|r| display_root_speed(v, p, r.speed))
                                    .filter(|x| x.is_finite())
                            })
                            .collect(),
                        frequency_rad_s: column(b, &|r| Some(r.frequency)),
                        damping_g: column(b, &|r| Some(r.damping)),
                        sigma_1_s: column(b, &|r| r.sigma),
                        reduced_frequency: column(b, &|r| r.reduced_frequency),
                    })
                    .collect(),
            },
            modes: branches
                .iter()
                .map(|b| ModeRef {
                    mode: b.mode,
                    kind: b.kind,
                })
                .collect(),
            verdict: VerdictDocument {
                verdict: verdict_entry(a),
                holds_only_at: a.singular.clone(),
            },
            gaps: a
                .trace
                .gaps
                .iter()
                .map(|g| GapEntry {
                    mode: g.mode,
                    points: g.points,
                    first: display_parameter(v, g.first),
                    intervals: g
                        .intervals
                        .iter()
                        .map(|&(x, y)| [display_parameter(v, x), display_parameter(v, y)])
                        .collect(),
                })
                .collect(),
            branch_ends: a.trace.fixed_points.as_ref().map(|f| {
                f.ends
                    .iter()
                    .map(|e| BranchEndEntry {
                        between: e.between.map(|p| display_parameter(v, p)),
                        frequency_rad_s: e.frequency,
                        damping: e.damping,
                        appears: e.appears,
                    })
                    .collect()
            }),
            drifts: a
                .trace
                .drifts
                .iter()
                .map(|d| DriftEntry {
                    mode: d.mode,
                    points: d.points,
                    first: display_parameter(v, d.first),
                })
                .collect(),
            eigen_solves: a.trace.solves,
            iteration: a.trace.work.map(IterationEntry::of),
            structural_damping: case.structural_damping,
            mode_damping: &case.mode_damping,
            operating: OperatingDocument::of(case, a),
            warnings: &a.warnings,
        }
    }
}

/// One value of a parameter study: its flutter and divergence points, or
/// the error that stopped it.
#[derive(Serialize)]
pub struct StudyEntry<'a> {
    pub value: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
    pub flutter: Option<Vec<FlutterEntry>>,
    pub divergence: Option<Vec<DivergenceEntry>>,
    pub warnings: &'a [String],
    /// How a continued sweep obtained the value's flutter point: "certified"
    /// or "full" (absent in a full sweep).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub obtained: Option<&'static str>,
    /// Why a continued sweep ran the full analysis (`obtained` = "full").
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fallback: Option<String>,
}

/// `aeroflutter sweep --json`.
#[derive(Serialize)]
pub struct StudyDocument<'a> {
    pub key: &'a str,
    pub method: &'static str,
    pub sweep: Vec<StudyEntry<'a>>,
}

impl<'a> StudyDocument<'a> {
    pub fn new(
        key: &'a str,
        method: &'static str,
        values: &[f64],
        runs: &'a [Result<(&'a Case, FlutterAnalysis), Error>],
    ) -> Self {
        let sweep = values
            .iter()
            .zip(runs)
            .map(|(v, r)| match r {
                Ok((c, a)) => StudyEntry {
                    value: *v,
                    error: None,
                    flutter: Some(
                        a.flutter
                            .iter()
                            .map(|p| FlutterEntry::new(c, a, p))
                            .collect(),
                    ),
                    divergence: Some(
                        a.divergence
                            .iter()
                            .map(|p| DivergenceEntry::new(c, a, p))
                            .collect(),
                    ),
                    warnings: &a.warnings,
                    obtained: None,
                    fallback: None,
                },
                Err(e) => StudyEntry {
                    value: *v,
                    error: Some(e.to_string()),
                    flutter: None,
                    divergence: None,
                    warnings: &[],
                    obtained: None,
                    fallback: None,
                },
            })
            .collect();
        StudyDocument { key, method, sweep }
    }

    /// The document of a continued sweep: each value's way (`design`), in order.
    pub fn obtained(mut self, ways: &[Option<Obtained>]) -> Self {
        for (entry, way) in self.sweep.iter_mut().zip(ways) {
            if let Some(way) = way {
                entry.obtained = Some(way.name());
                if let Obtained::Full { reason } = way {
                    entry.fallback = Some(reason.to_string());
                }
            }
        }
        self
    }
}

/// Pretty JSON and a final newline.
pub fn to_json(doc: &impl Serialize) -> String {
    let mut out = Vec::new();
    // Writing to memory fails only where serializing does, which these
    // documents do not (their maps have string keys).
    let _ = write_json(&mut out, doc);
    String::from_utf8(out).unwrap_or_default()
}

/// Writes pretty JSON and a final newline to `out` as it is serialized: a
/// document of 10⁵ sweep points is never held whole as text.
pub fn write_json(out: &mut impl std::io::Write, doc: &impl Serialize) -> std::io::Result<()> {
    serde_json::to_writer_pretty(&mut *out, doc)?;
    out.write_all(b"\n")
}
