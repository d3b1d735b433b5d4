//! The raw case schema: the TOML keys as serde reads them, before any
//! value is checked.

use super::{bad, first_line, Invalid};
use serde::Deserialize;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawCase {
    pub(super) title: Option<String>,
    pub(super) structure: RawStructure,
    pub(super) expansion: Option<RawExpansion>,
    pub(super) air: Option<RawAir>,
    pub(super) analysis: Option<RawAnalysis>,
    pub(super) sweep: Option<RawSweep>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawStructure {
    pub(super) kind: String,
    pub(super) length: f64,
    pub(super) root: Option<f64>,
    pub(super) flap: Option<String>,
    pub(super) blades: Option<i64>,
    pub(super) rotor_speed_rpm: Option<f64>,
    pub(super) e_modulus: Option<f64>,
    pub(super) g_modulus: Option<f64>,
    pub(super) section: Option<RawSection>,
    pub(super) segment: Option<Vec<RawSection>>,
    pub(super) station: Option<Vec<RawSection>>,
}

/// The keys of [structure.section], [[structure.segment]] (with `from`, `to`)
/// and [[structure.station]] (with `r`).
#[derive(Deserialize, Default, Clone)]
#[serde(deny_unknown_fields)]
pub(super) struct RawSection {
    pub(super) from: Option<f64>,
    pub(super) to: Option<f64>,
    pub(super) r: Option<f64>,
    pub(super) mass_per_length: Option<f64>,
    pub(super) chord: Option<f64>,
    pub(super) cg_offset: Option<f64>,
    pub(super) cg_position: Option<f64>,
    pub(super) polar_inertia: Option<f64>,
    pub(super) ei: Option<f64>,
    pub(super) gj: Option<f64>,
    pub(super) e_modulus: Option<f64>,
    pub(super) i_zz: Option<f64>,
    pub(super) g_modulus: Option<f64>,
    pub(super) j: Option<f64>,
    pub(super) elastic_axis: Option<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawExpansion {
    pub(super) method: Option<String>,
    pub(super) basis: Option<String>,
    pub(super) bending_terms: Option<i64>,
    pub(super) torsion_terms: Option<i64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawAir {
    pub(super) density: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawAnalysis {
    pub(super) method: Option<String>,
    pub(super) states: Option<i64>,
    pub(super) harmonics: Option<i64>,
    pub(super) order: Option<i64>,
    pub(super) aspect_ratio: Option<f64>,
    pub(super) inflow_ratio: Option<f64>,
    pub(super) frequency_ratio: Option<f64>,
    pub(super) forward_speed: Option<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawSweep {
    pub(super) variable: String,
    pub(super) from: f64,
    pub(super) to: f64,
    pub(super) points: i64,
}

/// Reads the typed raw case from the TOML table; an error gives the dotted
/// key (entries counted from 1) where serde knows it, and the message.
pub(super) fn read(table: toml::Table) -> Result<RawCase, (Option<String>, String)> {
    serde_path_to_error::deserialize(toml::Value::Table(table)).map_err(|e| {
        let key = display_path(&e.path().to_string());
        let msg = first_line(&e.inner().to_string()).to_string();
        split_unknown_field(key, msg)
    })
}

/// The keys that hold tables, and those that hold arrays of tables: serde
/// would read a table's keys from an array too (`air = [5.0]` as density 5).
const TABLES: [&str; 6] = [
    "structure",
    "structure.section",
    "expansion",
    "air",
    "analysis",
    "sweep",
];
const TABLE_ARRAYS: [&str; 2] = ["structure.segment", "structure.station"];

/// Checks that each table key holds a table, and each array of tables tables.
pub(super) fn check_tables(table: &toml::Table) -> Result<(), Invalid> {
    let get = |key: &str| {
        let (parent, name) = key.rsplit_once('.').unwrap_or(("", key));
        let parent = match parent {
            "" => Some(table),
            p => table.get(p).and_then(toml::Value::as_table),
        };
        parent.and_then(|t| t.get(name))
    };
    for key in TABLES {
        match get(key) {
            Some(v) if !v.is_table() => {
                return Err(bad(
                    key,
                    format!(
                        "must be a table ([{key}] and its keys), not {}",
                        v.type_str()
                    ),
                ))
            }
            _ => {}
        }
    }
    for key in TABLE_ARRAYS {
        match get(key) {
            Some(toml::Value::Array(items)) => {
                if let Some(i) = items.iter().position(|v| !v.is_table()) {
                    return Err(bad(
                        format!("{key}.{}", i + 1),
                        format!(
                            "must be a table of section keys ([[{key}]]), not {}",
                            items[i].type_str()
                        ),
                    ));
                }
            }
            Some(v) => {
                return Err(bad(
                    key,
                    format!(
                        "must be an array of tables ([[{key}]] entries), not {}",
                        v.type_str()
                    ),
                ))
            }
            None => {}
        }
    }
    Ok(())
}

/// serde reports an unknown key as a message about its parent; move the key into the path.
fn split_unknown_field(key: Option<String>, msg: String) -> (Option<String>, String) {
    if let Some(rest) = msg.strip_prefix("unknown field `") {
        if let Some((field, _)) = rest.split_once('`') {
            let full = match &key {
                Some(k) if k == field || k.ends_with(&format!(".{field}")) => k.clone(),
                Some(k) => format!("{k}.{field}"),
                None => field.to_string(),
            };
            return (
                Some(full),
                "is not a case key (see the case-file reference in README.md)".to_string(),
            );
        }
    }
    (key, msg)
}

fn display_path(p: &str) -> Option<String> {
    // serde_path_to_error writes array indices as `[i]`; the case contract counts entries from 1.
    let mut out = String::new();
    let mut rest = p;
    while let Some(open) = rest.find('[') {
        out.push_str(&rest[..open]);
        let close = rest[open..]
            .find(']')
            .map(|c| open + c)
            .unwrap_or(rest.len() - 1);
        let idx: usize = rest[open + 1..close].parse().unwrap_or(0);
        out.push_str(&format!(".{}", idx + 1));
        rest = &rest[(close + 1).min(rest.len())..];
    }
    out.push_str(rest);
    if out.is_empty() || out == "." {
        None
    } else {
        Some(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table(text: &str) -> toml::Table {
        text.parse().expect("valid TOML")
    }

    fn read_err(text: &str) -> (Option<String>, String) {
        read(table(text)).err().expect("a raw-schema error")
    }

    #[test]
    fn unknown_keys_are_named_in_full() {
        let not_a_key = "is not a case key (see the case-file reference in README.md)";
        let head = "[structure]\nkind = \"wing\"\nlength = 1\n";
        for (extra, key) in [
            ("colour = 1\n", "structure.colour"),
            (
                "[[structure.segment]]\n[[structure.segment]]\nchrd = 1\n",
                "structure.segment.2.chrd",
            ),
            ("[air]\ndensity = 1\ntemp = 1\n", "air.temp"),
        ] {
            assert_eq!(
                read_err(&format!("{head}{extra}")),
                (Some(key.to_string()), not_a_key.to_string()),
                "{extra}"
            );
        }
        assert_eq!(
            read_err(&format!("speed = 1\n{head}")),
            (Some("speed".to_string()), not_a_key.to_string())
        );
    }

    #[test]
    fn type_errors_give_the_key() {
        let (key, msg) = read_err("[structure]\nkind = \"wing\"\nlength = \"long\"\n");
        assert_eq!(key.as_deref(), Some("structure.length"));
        assert!(msg.starts_with("invalid type: string \"long\""), "{msg}");
        let (key, msg) = read_err("[structure]\nkind = \"wing\"\n");
        assert_eq!(key.as_deref(), Some("structure"));
        assert_eq!(msg, "missing field `length`");
        let (key, msg) = read_err("title = \"t\"\n");
        assert_eq!(key, None);
        assert_eq!(msg, "missing field `structure`");
    }

    #[test]
    fn entries_are_counted_from_one() {
        assert_eq!(
            display_path("structure.segment[0].chord").as_deref(),
            Some("structure.segment.1.chord")
        );
        assert_eq!(
            display_path("structure.station[11]").as_deref(),
            Some("structure.station.12")
        );
        assert_eq!(display_path("."), None);
        assert_eq!(display_path(""), None);
    }

    #[test]
    fn tables_must_be_tables() {
        for (text, key, msg) in [
            (
                "air = [5.0]\n",
                "air",
                "must be a table ([air] and its keys), not array",
            ),
            (
                "[structure]\nsection = 3\n",
                "structure.section",
                "must be a table ([structure.section] and its keys), not integer",
            ),
            (
                "[structure]\nsegment = { from = 0 }\n",
                "structure.segment",
                "must be an array of tables ([[structure.segment]] entries), not table",
            ),
            (
                "[structure]\nstation = [{ r = 0 }, 1]\n",
                "structure.station.2",
                "must be a table of section keys ([[structure.station]]), not integer",
            ),
        ] {
            assert_eq!(
                check_tables(&table(text)),
                Err((key.to_string(), msg.to_string())),
                "{text}"
            );
        }
        assert_eq!(check_tables(&table("[air]\ndensity = 1\n")), Ok(()));
    }
}
