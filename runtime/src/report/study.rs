//! Reports of a parameter study (`aeroflutter sweep`): CSV, the terminal
//! lines and the plot of the flutter boundary against the swept key.

use super::flutter::{display_speed, margin_line, summary, variable_label};
use crate::case::{Case, SweepVariable};
use crate::design::Obtained;
use crate::error::Error;
use crate::error::InputError;
use crate::flutter::FlutterAnalysis;
use crate::parameter_sweep::Shard;
use crate::report::documents::{to_json, StudyDocument};
use crate::report::plot;
use serde::{Deserialize, Serialize};
use serde_json::value::RawValue;
use std::f64::consts::PI;
use std::path::{Path, PathBuf};

/// The runs of a study, one per value.
pub type Runs<'a> = [Result<(&'a Case, FlutterAnalysis), Error>];

/// The CSV column of the flutter boundary.
fn boundary_column(v: SweepVariable) -> &'static str {
    match v {
        SweepVariable::Airspeed => "flutter_airspeed_m_s",
        SweepVariable::RotorSpeed => "flutter_rotor_speed_rpm",
        SweepVariable::ForwardSpeed => "flutter_forward_speed_m_s",
        SweepVariable::WindSpeed => "flutter_wind_speed_m_s",
    }
}

/// One row per value and flutter point (failed values have none).
pub fn csv(key: &str, variable: SweepVariable, values: &[f64], runs: &Runs) -> String {
    let mut out = format!(
        "{key},{},frequency_rad_s,frequency_hz,mode,kind\n",
        boundary_column(variable)
    );
    for (v, r) in values.iter().zip(runs) {
        let Ok((_, a)) = r else { continue };
        for p in &a.flutter {
            out.push_str(&format!(
                "{v},{},{},{},{},{}\n",
                display_speed(a.variable, p.speed),
                p.frequency,
                p.frequency / (2.0 * PI),
                p.mode,
                p.kind.name()
            ));
        }
    }
    out
}

/// The first flutter point of each value against the value.
pub fn plot(
    case: &Case,
    key: &str,
    method: &str,
    variable: SweepVariable,
    values: &[f64],
    runs: &Runs,
) -> plot::SweepPlot {
    let (var, unit) = variable_label(variable);
    plot::SweepPlot {
        title: format!("{}: flutter boundary against {key}", case.title),
        x_label: key.to_string(),
        // Lower-case the first word only: "Ω" must not become "ω".
        y_label: format!("Flutter {}{} ({unit})", var[..1].to_lowercase(), &var[1..]),
        curves: vec![plot::SweepCurve {
            name: method.to_string(),
            x: values.to_vec(),
            y: runs
                .iter()
                .map(|r| {
                    let (_, a) = r.as_ref().ok()?;
                    let p = a.flutter.first()?;
                    Some(display_speed(a.variable, p.speed))
                })
                .collect(),
        }],
    }
}

/// A title line and one summary line per value.
pub fn table(case: &Case, key: &str, method: &str, values: &[f64], runs: &Runs) -> String {
    continued_table(case, key, method, values, runs, &[])
}

/// The table of a continued sweep: each value's line ends with how its
/// flutter point was obtained ("; certified", "; full (why)"), `ways` in
/// the values' order (none: [`table`]).
pub fn continued_table(
    case: &Case,
    key: &str,
    method: &str,
    values: &[f64],
    runs: &Runs,
    ways: &[Option<Obtained>],
) -> String {
    let mut out = format!("{} — {method} over {key}\n", case.title);
    for (i, (v, r)) in values.iter().zip(runs).enumerate() {
        match r {
            Ok((c, a)) => {
                let margin =
                    margin_line(c, a).map_or(String::new(), |m| format!("; flutter margin {m}"));
                let way = match ways.get(i) {
                    Some(Some(w)) => format!("; {}", w.describe()),
                    _ => String::new(),
                };
                out.push_str(&format!("{key} = {v}: {}{margin}{way}\n", summary(a)));
            }
            Err(e) => out.push_str(&format!("{key} = {v}: failed: {e}\n")),
        }
    }
    out
}

/// What a shard's JSON carries besides its part of the study, so that
/// `sweep --merge` can rebuild the unsharded JSON, table and CSV exactly.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq)]
pub struct ShardInfo {
    /// K of `--shard K/N`, from 1.
    pub index: usize,
    /// N.
    pub count: usize,
    /// Every value of the unsharded sweep.
    pub values: Vec<f64>,
    /// This shard's table: the title line, then one line per value.
    pub table: Vec<String>,
    /// This shard's CSV: the header, then its rows.
    pub csv: Vec<String>,
}

/// `aeroflutter sweep --shard K/N --json`: the study's part and its shard.
#[derive(Serialize)]
pub struct ShardDocument<'a> {
    #[serde(flatten)]
    pub study: StudyDocument<'a>,
    pub shard: ShardInfo,
}

/// A shard's JSON as read back: the entries kept as written.
#[derive(Deserialize)]
struct ShardFile {
    key: String,
    method: String,
    sweep: Vec<Box<RawValue>>,
    shard: ShardInfo,
}

/// The swept value of a shard's entry, as read back.
#[derive(Deserialize)]
struct EntryValue {
    value: f64,
}

/// Checks a shard's values as the sweep checks its own: finite numbers, and
/// each entry's `value` the unsharded sweep's value at its place (`part`).
fn check_values(
    path: &Path,
    s: &ShardFile,
    part: std::ops::Range<usize>,
) -> Result<(), InputError> {
    let bad = |key: String, m: String| InputError::new(path, Some(&key), None, m);
    if let Some((i, v)) = s
        .shard
        .values
        .iter()
        .enumerate()
        .find(|(_, v)| !v.is_finite())
    {
        return Err(bad(
            format!("shard.values.{}", i + 1),
            format!("must be a finite number, not {v}"),
        ));
    }
    for (i, (entry, expected)) in s.sweep.iter().zip(&s.shard.values[part]).enumerate() {
        let key = format!("sweep.{}.value", i + 1);
        let read: EntryValue = serde_json::from_str(entry.get())
            .map_err(|e| bad(key.clone(), format!("must be a finite number ({e})")))?;
        if read.value != *expected {
            return Err(bad(
                key,
                format!(
                    "is {}, not the value {expected} the shard's `shard.values` give it",
                    read.value
                ),
            ));
        }
    }
    Ok(())
}

/// The unsharded study rebuilt from its shards.
#[derive(Debug, PartialEq)]
pub struct MergedStudy {
    /// As `sweep --json` prints it.
    pub json: String,
    /// As `sweep` prints it.
    pub table: String,
    /// As `sweep --csv` writes it.
    pub csv: String,
}

/// The merged document, fields in [`StudyDocument`]'s order.
#[derive(Serialize)]
struct Merged<'a> {
    key: &'a str,
    method: &'a str,
    sweep: Vec<&'a RawValue>,
}

/// Joins the JSON of every shard of one sweep (each file's path and text),
/// in any order. Files that are not shards of the same sweep, a shard given
/// twice or missing, are refused, naming the file.
pub fn merge(files: &[(PathBuf, String)]) -> Result<MergedStudy, InputError> {
    let mut shards: Vec<(&PathBuf, ShardFile)> = Vec::with_capacity(files.len());
    for (path, text) in files {
        let f: ShardFile = serde_json::from_str(text).map_err(|e| {
            InputError::new(
                path,
                None,
                Some(e.line()),
                format!("is not the JSON of `sweep --shard K/N --json` ({e})"),
            )
        })?;
        shards.push((path, f));
    }
    shards.sort_by_key(|(_, s)| s.shard.index);
    let Some((first_path, first)) = shards.first() else {
        return Err(InputError::new(
            Path::new("--merge"),
            None,
            None,
            "needs the shard files to merge",
        ));
    };
    let count = first.shard.count;
    for (path, s) in &shards {
        let differs = |what: &str| {
            InputError::new(
                path,
                Some(what),
                None,
                format!(
                    "belongs to another sweep than {}: its `{what}` differs",
                    first_path.display()
                ),
            )
        };
        if s.key != first.key {
            return Err(differs("key"));
        }
        if s.method != first.method {
            return Err(differs("method"));
        }
        if s.shard.count != count {
            return Err(differs("shard.count"));
        }
        if s.shard.values != first.shard.values {
            return Err(differs("shard.values"));
        }
        if s.shard.table.first() != first.shard.table.first() {
            return Err(differs("shard.table"));
        }
        if s.shard.csv.first() != first.shard.csv.first() {
            return Err(differs("shard.csv"));
        }
        let not_a_shard = || {
            InputError::new(
                path,
                Some("shard.index"),
                None,
                format!(
                    "is not shard {}/{count} of {} values as `sweep --shard` writes it",
                    s.shard.index,
                    s.shard.values.len()
                ),
            )
        };
        if s.shard.index == 0 {
            return Err(not_a_shard());
        }
        let part = Shard {
            index: s.shard.index,
            count,
        }
        .range(s.shard.values.len())
        .map_err(|m| InputError::new(path, Some("shard.count"), None, m))?;
        if s.sweep.len() != part.len() || s.shard.table.len() != part.len() + 1 {
            return Err(not_a_shard());
        }
        check_values(path, s, part)?;
    }
    for pair in shards.windows(2) {
        if pair[0].1.shard.index == pair[1].1.shard.index {
            return Err(InputError::new(
                pair[1].0,
                Some("shard.index"),
                None,
                format!(
                    "is shard {}/{count} again (also {})",
                    pair[1].1.shard.index,
                    pair[0].0.display()
                ),
            ));
        }
    }
    let given: Vec<usize> = shards.iter().map(|(_, s)| s.shard.index).collect();
    if let Some(missing) = (1..=count).find(|k| !given.contains(k)) {
        return Err(InputError::new(
            first_path,
            Some("shard.index"),
            None,
            format!("shard {missing}/{count} of this sweep is missing from --merge"),
        ));
    }
    let doc = Merged {
        key: &first.key,
        method: &first.method,
        sweep: shards
            .iter()
            .flat_map(|(_, s)| s.sweep.iter().map(AsRef::as_ref))
            .collect(),
    };
    let mut table = format!("{}\n", first.shard.table[0]);
    let mut csv = format!("{}\n", first.shard.csv[0]);
    for (_, s) in &shards {
        for line in &s.shard.table[1..] {
            table.push_str(line);
            table.push('\n');
        }
        for line in s.shard.csv.iter().skip(1) {
            csv.push_str(line);
            csv.push('\n');
        }
    }
    Ok(MergedStudy {
        json: to_json(&doc),
        table,
        csv,
    })
}
