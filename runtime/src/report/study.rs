//! Reports of a parameter study (`aeroflutter sweep`): CSV, the terminal
//! lines and the plot of the flutter boundary against the swept key.

use super::flutter::{display_speed, summary, variable_label};
use crate::case::{Case, SweepVariable};
use crate::error::Error;
use crate::flutter::FlutterAnalysis;
use crate::report::plot;
use std::f64::consts::PI;

/// The runs of a study, one per value.
pub type Runs<'a> = [Result<(&'a Case, FlutterAnalysis), Error>];

/// The CSV column of the flutter boundary.
fn boundary_column(v: SweepVariable) -> &'static str {
    match v {
        SweepVariable::Airspeed => "flutter_airspeed_m_s",
        SweepVariable::RotorSpeed => "flutter_rotor_speed_rpm",
        SweepVariable::ForwardSpeed => "flutter_forward_speed_m_s",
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
    let mut out = format!("{} — {method} over {key}\n", case.title);
    for (v, r) in values.iter().zip(runs) {
        match r {
            Ok((_, a)) => out.push_str(&format!("{key} = {v}: {}\n", summary(a))),
            Err(e) => out.push_str(&format!("{key} = {v}: failed: {e}\n")),
        }
    }
    out
}
