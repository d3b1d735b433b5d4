//! Case files: reading, `--set` overrides and validation.
//!
//! A case is one TOML file (DESIGN.md, "Case files"). Reading goes
//! text → TOML table → overrides → typed raw case → validated [`Case`]; every
//! error names the file, the dotted key and, where the key is in the file,
//! its line. Unknown keys are rejected (a misspelt key silently ignored would
//! change the analysis without telling anyone).

use crate::error::InputError;
use crate::section::{Section, Segment, Span};
use serde::Deserialize;
use std::path::{Path, PathBuf};

/// Largest term count per shape-function family the kernels were generated for.
pub const MAX_TERMS: usize = kernels::MAX_TERMS;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FlapRoot {
    /// W starts at x (eqs. 2-4, 4-5): a flap hinge at the root.
    Hinged,
    /// W starts at x² (eq. 3-8): a clamped root.
    Clamped,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Kind {
    /// A cantilevered fixed wing.
    Wing,
    /// A rotating blade.
    Rotor {
        flap: FlapRoot,
        blades: u32,
        /// Nominal rotor speed Ω0, rad/s.
        rotor_speed: f64,
    },
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ExpansionMethod {
    RayleighRitz,
    Galerkin,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BasisKind {
    /// The thesis's monomials (eqs. 3-8, 4-5).
    Monomial,
    /// xᵖ × shifted Legendre: the same space, well conditioned.
    Legendre,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Expansion {
    pub method: ExpansionMethod,
    pub basis: BasisKind,
    pub bending_terms: usize,
    pub torsion_terms: usize,
}

/// Optional analysis settings; each method reads the ones it needs.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Analysis {
    pub method: Option<String>,
    pub states: Option<usize>,
    /// Peters–He by harmonics × order (Table 3.1): the highest harmonic r and
    /// polynomial order j − 1; both or neither.
    pub harmonics: Option<u32>,
    pub order: Option<u32>,
    pub aspect_ratio: Option<f64>,
    pub inflow_ratio: Option<f64>,
    pub frequency_ratio: Option<f64>,
    pub forward_speed: Option<f64>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SweepVariable {
    Airspeed,
    RotorSpeed,
    ForwardSpeed,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sweep {
    pub variable: SweepVariable,
    /// In the variable's unit: m/s, or rpm for the rotor speed.
    pub from: f64,
    pub to: f64,
    pub points: usize,
}

/// A validated case.
#[derive(Clone, Debug, PartialEq)]
pub struct Case {
    pub file: PathBuf,
    pub title: String,
    pub kind: Kind,
    pub span: Span,
    pub expansion: Expansion,
    pub air_density: f64,
    pub analysis: Analysis,
    pub sweep: Option<Sweep>,
}

// ---------------------------------------------------------------- raw form

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawCase {
    title: Option<String>,
    structure: RawStructure,
    expansion: Option<RawExpansion>,
    air: Option<RawAir>,
    analysis: Option<RawAnalysis>,
    sweep: Option<RawSweep>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawStructure {
    kind: String,
    length: f64,
    root: Option<f64>,
    flap: Option<String>,
    blades: Option<i64>,
    rotor_speed_rpm: Option<f64>,
    e_modulus: Option<f64>,
    g_modulus: Option<f64>,
    section: Option<RawSection>,
    segment: Option<Vec<RawSection>>,
    station: Option<Vec<RawSection>>,
}

/// The keys of [structure.section], [[structure.segment]] (with `from`, `to`)
/// and [[structure.station]] (with `r`).
#[derive(Deserialize, Default, Clone)]
#[serde(deny_unknown_fields)]
struct RawSection {
    from: Option<f64>,
    to: Option<f64>,
    r: Option<f64>,
    mass_per_length: Option<f64>,
    chord: Option<f64>,
    cg_offset: Option<f64>,
    cg_position: Option<f64>,
    polar_inertia: Option<f64>,
    ei: Option<f64>,
    gj: Option<f64>,
    e_modulus: Option<f64>,
    i_zz: Option<f64>,
    g_modulus: Option<f64>,
    j: Option<f64>,
    elastic_axis: Option<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawExpansion {
    method: Option<String>,
    basis: Option<String>,
    bending_terms: Option<i64>,
    torsion_terms: Option<i64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawAir {
    density: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawAnalysis {
    method: Option<String>,
    states: Option<i64>,
    harmonics: Option<i64>,
    order: Option<i64>,
    aspect_ratio: Option<f64>,
    inflow_ratio: Option<f64>,
    frequency_ratio: Option<f64>,
    forward_speed: Option<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSweep {
    variable: String,
    from: f64,
    to: f64,
    points: i64,
}

// ---------------------------------------------------------------- reading

/// One `--set KEY=VALUE` override.
#[derive(Clone, Debug, PartialEq)]
pub struct Override {
    pub key: String,
    pub value: toml::Value,
}

impl Override {
    /// Parses `KEY=VALUE`; VALUE is read as a TOML value (number, boolean,
    /// quoted or bare string).
    pub fn parse(s: &str) -> Result<Override, String> {
        let (key, value) = s
            .split_once('=')
            .ok_or_else(|| format!("`--set {s}` needs the form KEY=VALUE"))?;
        let key = key.trim();
        if key.is_empty() {
            return Err(format!("`--set {s}` has an empty key"));
        }
        Ok(Override {
            key: key.to_string(),
            value: parse_value(value.trim()),
        })
    }

    /// Whether this override gave the value of `key`: the same key, one
    /// inside it or around it, or an entry's key set in every entry.
    pub fn covers(&self, key: &str) -> bool {
        let mut set = self.key.split('.').peekable();
        for part in key.split('.') {
            match set.peek() {
                None => return true,
                Some(s) if *s == part => {
                    set.next();
                }
                Some(_) if part.parse::<usize>().is_ok() => {}
                Some(_) => return false,
            }
        }
        true
    }
}

/// A command-line value as TOML: `1.5` is a float, `8` an integer, `x` a string.
pub fn parse_value(v: &str) -> toml::Value {
    toml::from_str::<toml::Table>(&format!("v = {v}"))
        .ok()
        .and_then(|mut t| t.remove("v"))
        .unwrap_or_else(|| toml::Value::String(v.to_string()))
}

/// Reads and validates a case file, applying overrides first.
pub fn load(path: &Path, overrides: &[Override]) -> Result<Case, InputError> {
    let text = std::fs::read_to_string(path).map_err(|e| {
        InputError::new(path, None, None, format!("cannot read the case file ({e})"))
    })?;
    parse(path, &text, overrides)
}

/// Parses case text (as read from `path`), applying overrides first.
pub fn parse(path: &Path, text: &str, overrides: &[Override]) -> Result<Case, InputError> {
    let mut table: toml::Table = text.parse().map_err(|e: toml::de::Error| {
        let line = e.span().map(|s| line_of(text, s.start));
        InputError::new(
            path,
            None,
            line,
            format!("is not valid TOML: {}", first_line(e.message())),
        )
    })?;
    for o in overrides {
        apply_override(&mut table, o)
            .map_err(|m| InputError::new(path, Some(&o.key), None, format!("--set: {m}")))?;
    }
    let invalid =
        |(key, msg): Invalid| InputError::new(path, Some(&key), None, msg).locate(text, overrides);
    check_tables(&table).map_err(invalid)?;
    let raw: RawCase =
        serde_path_to_error::deserialize(toml::Value::Table(table)).map_err(|e| {
            let key = display_path(&e.path().to_string());
            let msg = first_line(&e.inner().to_string()).to_string();
            let (key, msg) = split_unknown_field(key, msg);
            InputError::new(path, key.as_deref(), None, msg).locate(text, overrides)
        })?;
    validate(path, raw).map_err(invalid)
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
fn check_tables(table: &toml::Table) -> Result<(), Invalid> {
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

fn first_line(s: &str) -> &str {
    s.lines().next().unwrap_or(s).trim()
}

fn line_of(text: &str, offset: usize) -> usize {
    text[..offset.min(text.len())].matches('\n').count() + 1
}

/// The line of a dotted key (`structure.segment.3.mass_per_length`, entries
/// counted from 1) in TOML text: where the key is written, or for an
/// `[[array]]` entry its header.
pub fn locate_line(text: &str, key: &str) -> Option<usize> {
    let parts: Vec<&str> = key.split('.').collect();
    read_located(text)?.find(&parts).map(|at| line_of(text, at))
}

/// TOML read for where its keys are written: each key with its byte span,
/// each array entry with its own.
enum Located {
    Value,
    Table(Vec<(toml::Spanned<String>, Located)>),
    Array(Vec<toml::Spanned<Located>>),
}

impl Located {
    /// The byte offset of a dotted path (entries counted from 1).
    fn find(&self, parts: &[&str]) -> Option<usize> {
        let (head, rest) = parts.split_first()?;
        let (at, next) = match self {
            Located::Table(entries) => {
                let (k, v) = entries.iter().find(|(k, _)| k.get_ref() == head)?;
                (k.span().start, v)
            }
            Located::Array(items) => {
                let item = items.get(head.parse::<usize>().ok()?.checked_sub(1)?)?;
                (item.span().start, item.get_ref())
            }
            Located::Value => return None,
        };
        if rest.is_empty() {
            Some(at)
        } else {
            next.find(rest)
        }
    }
}

impl<'de> Deserialize<'de> for Located {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Visit;
        impl<'de> serde::de::Visitor<'de> for Visit {
            type Value = Located;
            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str("a TOML value")
            }
            fn visit_bool<E>(self, _: bool) -> Result<Located, E> {
                Ok(Located::Value)
            }
            fn visit_i64<E>(self, _: i64) -> Result<Located, E> {
                Ok(Located::Value)
            }
            fn visit_u64<E>(self, _: u64) -> Result<Located, E> {
                Ok(Located::Value)
            }
            fn visit_f64<E>(self, _: f64) -> Result<Located, E> {
                Ok(Located::Value)
            }
            fn visit_str<E>(self, _: &str) -> Result<Located, E> {
                Ok(Located::Value)
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(
                self,
                mut m: A,
            ) -> Result<Located, A::Error> {
                let mut entries = Vec::new();
                while let Some(entry) = m.next_entry()? {
                    entries.push(entry);
                }
                Ok(Located::Table(entries))
            }
            fn visit_seq<A: serde::de::SeqAccess<'de>>(
                self,
                mut s: A,
            ) -> Result<Located, A::Error> {
                let mut items = Vec::new();
                while let Some(item) = s.next_element()? {
                    items.push(item);
                }
                Ok(Located::Array(items))
            }
        }
        d.deserialize_any(Visit)
    }
}

/// Reads TOML text with spans. A datetime (never a case value) cannot be read
/// so: each is blanked to a number of the same width, which keeps every
/// offset, and the text read again.
fn read_located(text: &str) -> Option<Located> {
    let mut text = std::borrow::Cow::Borrowed(text);
    for _ in 0..64 {
        match toml::from_str(&text) {
            Ok(located) => return Some(located),
            Err(e) => {
                let span = e.span()?;
                let value = text.get(span.clone())?;
                if value.contains('\n') || value.trim() == "0" {
                    return None;
                }
                let blank = format!("{:<1$}", 0, value.len());
                text.to_mut().replace_range(span, &blank);
            }
        }
    }
    None
}

/// Checks that a dotted key, where the case text holds it, holds a number in
/// every entry it names (array-of-table entries are broadcast as in
/// overrides). A key the text does not hold passes: reading the case with
/// the override then decides whether it is a case key.
pub fn check_numeric_key(text: &str, key: &str) -> Result<(), String> {
    let table: toml::Table = text
        .parse()
        .map_err(|e: toml::de::Error| format!("is not valid TOML: {}", first_line(e.message())))?;
    let parts: Vec<&str> = key.split('.').collect();
    let mut found = Vec::new();
    let root = toml::Value::Table(table);
    collect_values(&root, &parts, &mut found);
    match found
        .iter()
        .find(|v| !matches!(v, toml::Value::Integer(_) | toml::Value::Float(_)))
    {
        Some(toml::Value::Table(_)) => Err(format!("`{key}` is a table, not a numeric key")),
        Some(v) => Err(format!("`{key}` is not a numeric key (the case gives {v})")),
        None => Ok(()),
    }
}

fn collect_values<'a>(value: &'a toml::Value, parts: &[&str], out: &mut Vec<&'a toml::Value>) {
    let Some((head, rest)) = parts.split_first() else {
        out.push(value);
        return;
    };
    match value {
        toml::Value::Table(t) => {
            if let Some(v) = t.get(*head) {
                collect_values(v, rest, out);
            }
        }
        toml::Value::Array(items) => match head.parse::<usize>() {
            Ok(i) => {
                if let Some(v) = i.checked_sub(1).and_then(|i| items.get(i)) {
                    collect_values(v, rest, out);
                }
            }
            Err(_) => {
                for item in items {
                    collect_values(item, parts, out);
                }
            }
        },
        _ => {}
    }
}

/// Sets a dotted key in the table. A key through an array of tables without an
/// index (`structure.segment.cg_offset`) sets it in every entry; with an index
/// (`structure.segment.3.cg_offset`, counted from 1) in that entry only.
fn apply_override(table: &mut toml::Table, o: &Override) -> Result<(), String> {
    let parts: Vec<&str> = o.key.split('.').collect();
    set_in(table, &parts, &o.value)
}

fn set_in(table: &mut toml::Table, parts: &[&str], value: &toml::Value) -> Result<(), String> {
    let (head, rest) = parts.split_first().ok_or("empty key")?;
    if rest.is_empty() {
        table.insert(head.to_string(), value.clone());
        return Ok(());
    }
    let entry = table
        .entry(head.to_string())
        .or_insert_with(|| toml::Value::Table(toml::Table::new()));
    match entry {
        toml::Value::Table(t) => set_in(t, rest, value),
        toml::Value::Array(items) => {
            if let Ok(i) = rest[0].parse::<usize>() {
                let n = items.len();
                let item = i
                    .checked_sub(1)
                    .and_then(|i| items.get_mut(i))
                    .ok_or_else(|| {
                        format!(
                            "`{head}` has {n} entries, counted from 1, so there is no entry {i}"
                        )
                    })?;
                match item {
                    toml::Value::Table(t) => set_in(t, &rest[1..], value),
                    _ => Err(format!("entry {i} of `{head}` is not a table")),
                }
            } else {
                for item in items.iter_mut() {
                    match item {
                        toml::Value::Table(t) => set_in(t, rest, value)?,
                        _ => return Err(format!("`{head}` is not an array of tables")),
                    }
                }
                Ok(())
            }
        }
        _ => Err(format!("`{head}` is a value, not a table")),
    }
}

// ---------------------------------------------------------------- validation

type Invalid = (String, String);

fn bad(key: impl Into<String>, msg: impl Into<String>) -> Invalid {
    (key.into(), msg.into())
}

fn positive(key: &str, v: f64) -> Result<f64, Invalid> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(bad(key, format!("must be a positive number, not {v}")))
    }
}

fn finite(key: &str, v: f64) -> Result<f64, Invalid> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(bad(key, format!("must be a finite number, not {v}")))
    }
}

fn validate(_path: &Path, raw: RawCase) -> Result<Case, Invalid> {
    let s = &raw.structure;
    let length = positive("structure.length", s.length)?;
    let root = finite("structure.root", s.root.unwrap_or(0.0))?;
    if root < 0.0 || root >= length {
        return Err(bad(
            "structure.root",
            format!("must lie in [0, length = {length}) m, not {root}"),
        ));
    }
    let kind = match s.kind.as_str() {
        "wing" => {
            for (k, present) in [
                ("structure.flap", s.flap.is_some()),
                ("structure.blades", s.blades.is_some()),
                ("structure.rotor_speed_rpm", s.rotor_speed_rpm.is_some()),
            ] {
                if present {
                    return Err(bad(
                        k,
                        "applies to a rotor only (structure.kind = \"rotor\")",
                    ));
                }
            }
            Kind::Wing
        }
        "rotor" => {
            let flap = match s.flap.as_deref().unwrap_or("hinged") {
                "hinged" => FlapRoot::Hinged,
                "clamped" => FlapRoot::Clamped,
                other => {
                    return Err(bad(
                        "structure.flap",
                        format!("must be \"hinged\" or \"clamped\", not \"{other}\""),
                    ))
                }
            };
            let blades = s.blades.ok_or_else(|| {
                bad(
                    "structure.blades",
                    "is required for a rotor (the number of blades)",
                )
            })?;
            if !(1..=64).contains(&blades) {
                return Err(bad(
                    "structure.blades",
                    format!("must be a whole number from 1 to 64, not {blades}"),
                ));
            }
            let rpm = s.rotor_speed_rpm.ok_or_else(|| {
                bad(
                    "structure.rotor_speed_rpm",
                    "is required for a rotor (the nominal rotor speed)",
                )
            })?;
            let rpm = positive("structure.rotor_speed_rpm", rpm)?;
            Kind::Rotor {
                flap,
                blades: blades as u32,
                rotor_speed: crate::model::rpm_to_rad_s(rpm),
            }
        }
        other => {
            return Err(bad(
                "structure.kind",
                format!("must be \"wing\" or \"rotor\", not \"{other}\""),
            ))
        }
    };
    let span = validate_span(s, root, length)?;

    let e = raw.expansion.as_ref();
    let method = match e
        .and_then(|e| e.method.as_deref())
        .unwrap_or("rayleigh-ritz")
    {
        "rayleigh-ritz" => ExpansionMethod::RayleighRitz,
        "galerkin" => ExpansionMethod::Galerkin,
        other => {
            return Err(bad(
                "expansion.method",
                format!("must be \"rayleigh-ritz\" or \"galerkin\", not \"{other}\""),
            ))
        }
    };
    let basis = match e.and_then(|e| e.basis.as_deref()).unwrap_or("legendre") {
        "monomial" => BasisKind::Monomial,
        "legendre" => BasisKind::Legendre,
        other => {
            return Err(bad(
                "expansion.basis",
                format!("must be \"monomial\" or \"legendre\", not \"{other}\""),
            ))
        }
    };
    let (max, default) = match method {
        ExpansionMethod::RayleighRitz => (MAX_TERMS, 10),
        ExpansionMethod::Galerkin => (2, 2),
    };
    let terms = |key: &str, v: Option<i64>| -> Result<usize, Invalid> {
        let v = v.unwrap_or(default);
        if v < 1 || v as usize > max {
            Err(bad(
                key,
                format!(
                    "must be a whole number from 1 to {max} for this expansion method, not {v}"
                ),
            ))
        } else {
            Ok(v as usize)
        }
    };
    let expansion = Expansion {
        method,
        basis,
        bending_terms: terms("expansion.bending_terms", e.and_then(|e| e.bending_terms))?,
        torsion_terms: terms("expansion.torsion_terms", e.and_then(|e| e.torsion_terms))?,
    };
    if method == ExpansionMethod::Galerkin && span.segments.len() > 1 {
        return Err(bad(
            "expansion.method",
            "\"galerkin\" uses the Newtonian form with EI W'''' and GJ Θ'', which needs a uniform section ([structure.section]); use \"rayleigh-ritz\" for segments or stations",
        ));
    }

    let air_density = match &raw.air {
        Some(a) => positive("air.density", a.density)?,
        None => 1.225,
    };

    let analysis = match raw.analysis {
        None => Analysis::default(),
        Some(a) => {
            let states = match a.states {
                None => None,
                Some(n) if n >= 1 => Some(n as usize),
                Some(n) => {
                    return Err(bad(
                        "analysis.states",
                        format!("must be a positive whole number, not {n}"),
                    ))
                }
            };
            let (harmonics, order) = match (a.harmonics, a.order) {
                (None, None) => (None, None),
                (Some(h), Some(o)) => {
                    let max = i64::from(kernels::peters_he::MAX_ORDER);
                    if !(0..=max).contains(&o) {
                        return Err(bad(
                            "analysis.order",
                            format!("must be a whole number from 0 to {max}, not {o}"),
                        ));
                    }
                    if !(0..=o).contains(&h) {
                        return Err(bad("analysis.harmonics", format!("must be a whole number from 0 to analysis.order = {o} (Table 3.1), not {h}")));
                    }
                    (Some(h as u32), Some(o as u32))
                }
                (Some(_), None) => {
                    return Err(bad(
                        "analysis.order",
                        "is missing: analysis.harmonics and analysis.order go together",
                    ))
                }
                (None, Some(_)) => {
                    return Err(bad(
                        "analysis.harmonics",
                        "is missing: analysis.harmonics and analysis.order go together",
                    ))
                }
            };
            if let Some(v) = a.aspect_ratio {
                positive("analysis.aspect_ratio", v)?;
            }
            if let Some(v) = a.inflow_ratio {
                finite("analysis.inflow_ratio", v)?;
            }
            if let Some(v) = a.frequency_ratio {
                positive("analysis.frequency_ratio", v)?;
            }
            if let Some(v) = a.forward_speed {
                finite("analysis.forward_speed", v)?;
            }
            Analysis {
                method: a.method,
                states,
                harmonics,
                order,
                aspect_ratio: a.aspect_ratio,
                inflow_ratio: a.inflow_ratio,
                frequency_ratio: a.frequency_ratio,
                forward_speed: a.forward_speed,
            }
        }
    };

    let sweep = match raw.sweep {
        None => None,
        Some(w) => {
            let variable = match w.variable.as_str() {
                "airspeed" => SweepVariable::Airspeed,
                "rotor_speed" => SweepVariable::RotorSpeed,
                "forward_speed" => SweepVariable::ForwardSpeed,
                other => {
                    return Err(bad(
                        "sweep.variable",
                        format!("must be \"airspeed\", \"rotor_speed\" or \"forward_speed\", not \"{other}\""),
                    ))
                }
            };
            let from = finite("sweep.from", w.from)?;
            let to = finite("sweep.to", w.to)?;
            if to <= from {
                return Err(bad(
                    "sweep.to",
                    format!("must be greater than sweep.from = {from}, not {to}"),
                ));
            }
            if variable != SweepVariable::ForwardSpeed && from < 0.0 {
                return Err(bad(
                    "sweep.from",
                    format!("must not be negative, not {from}"),
                ));
            }
            if !(2..=100_000).contains(&w.points) {
                return Err(bad(
                    "sweep.points",
                    format!("must be a whole number from 2 to 100000, not {}", w.points),
                ));
            }
            match (variable, kind) {
                (SweepVariable::Airspeed, Kind::Rotor { .. }) => {
                    return Err(bad(
                        "sweep.variable",
                        "a rotor sweeps \"rotor_speed\" or \"forward_speed\"",
                    ))
                }
                (SweepVariable::RotorSpeed | SweepVariable::ForwardSpeed, Kind::Wing) => {
                    return Err(bad("sweep.variable", "a wing sweeps \"airspeed\""))
                }
                _ => {}
            }
            Some(Sweep {
                variable,
                from,
                to,
                points: w.points as usize,
            })
        }
    };

    Ok(Case {
        file: _path.to_path_buf(),
        title: raw.title.unwrap_or_else(|| "untitled case".to_string()),
        kind,
        span,
        expansion,
        air_density,
        analysis,
        sweep,
    })
}

fn validate_span(s: &RawStructure, root: f64, tip: f64) -> Result<Span, Invalid> {
    let given = [
        s.section.is_some(),
        s.segment.is_some(),
        s.station.is_some(),
    ];
    match given.iter().filter(|g| **g).count() {
        1 => {}
        0 => return Err(bad("structure.section", "is missing: give [structure.section], [[structure.segment]] or [[structure.station]]")),
        _ => return Err(bad("structure", "gives more than one of [structure.section], [[structure.segment]] and [[structure.station]]; give one")),
    }
    let moduli = (s.e_modulus, s.g_modulus);
    let only = |key: &str, sec: &RawSection, allowed: &[&str]| -> Result<(), Invalid> {
        for (name, given) in [
            ("from", sec.from.is_some()),
            ("to", sec.to.is_some()),
            ("r", sec.r.is_some()),
        ] {
            if given && !allowed.contains(&name) {
                return Err(bad(format!("{key}.{name}"), "is not a key of this table"));
            }
        }
        Ok(())
    };
    let segments = if let Some(sec) = &s.section {
        only("structure.section", sec, &[])?;
        vec![Segment {
            from: root,
            to: tip,
            section: section("structure.section", sec, moduli)?,
        }]
    } else if let Some(segs) = &s.segment {
        if segs.is_empty() {
            return Err(bad("structure.segment", "is empty"));
        }
        let mut out = Vec::with_capacity(segs.len());
        for (i, g) in segs.iter().enumerate() {
            let key = format!("structure.segment.{}", i + 1);
            only(&key, g, &["from", "to"])?;
            let from = finite(
                &format!("{key}.from"),
                g.from
                    .ok_or_else(|| bad(format!("{key}.from"), "is missing"))?,
            )?;
            let to = finite(
                &format!("{key}.to"),
                g.to.ok_or_else(|| bad(format!("{key}.to"), "is missing"))?,
            )?;
            if to <= from {
                return Err(bad(
                    format!("{key}.to"),
                    format!("must be greater than `from` = {from} m, not {to}"),
                ));
            }
            let expected = if i == 0 {
                root
            } else {
                out.last().map(|p: &Segment| p.to).unwrap_or(root)
            };
            if (from - expected).abs() > 1e-9 * tip.max(1.0) {
                let what = if i == 0 {
                    format!("must start at the root, r = {root} m")
                } else if from < expected {
                    format!("overlaps the previous segment, which ends at {expected} m")
                } else {
                    format!("leaves a gap after the previous segment, which ends at {expected} m")
                };
                return Err(bad(format!("{key}.from"), format!("{what}; it is {from}")));
            }
            out.push(Segment {
                from: expected,
                to,
                section: section(&key, g, moduli)?,
            });
        }
        let last = out.last().map(|s| s.to).unwrap_or(tip);
        if (last - tip).abs() > 1e-6 * tip.max(1.0) {
            return Err(bad(
                format!("structure.segment.{}.to", out.len()),
                format!("must end at the tip, structure.length = {tip} m; it is {last}"),
            ));
        }
        if let Some(l) = out.last_mut() {
            l.to = tip;
        }
        out
    } else {
        // Stations: each station's properties hold from the midpoint with the
        // previous station to the midpoint with the next; the first reaches back
        // to the root and the last out to the tip ("nearest station", as the
        // thesis distributes Couch's lumped masses, Appendix A).
        let st = s.station.as_deref().unwrap_or(&[]);
        if st.is_empty() {
            return Err(bad("structure.station", "is empty"));
        }
        let mut prev = f64::NEG_INFINITY;
        let mut rs = Vec::with_capacity(st.len());
        for (i, p) in st.iter().enumerate() {
            only(&format!("structure.station.{}", i + 1), p, &["r"])?;
            let key = format!("structure.station.{}.r", i + 1);
            let r = finite(&key, p.r.ok_or_else(|| bad(key.clone(), "is missing"))?)?;
            if r < root || r > tip {
                return Err(bad(
                    key,
                    format!("lies outside the blade [{root}, {tip}] m: {r}"),
                ));
            }
            if r <= prev {
                return Err(bad(
                    key,
                    format!("must be greater than the previous station's r = {prev} m, not {r}"),
                ));
            }
            prev = r;
            rs.push(r);
        }
        let mut out = Vec::with_capacity(st.len());
        for (i, p) in st.iter().enumerate() {
            let from = if i == 0 {
                root
            } else {
                0.5 * (rs[i - 1] + rs[i])
            };
            let to = if i + 1 == st.len() {
                tip
            } else {
                0.5 * (rs[i] + rs[i + 1])
            };
            out.push(Segment {
                from,
                to,
                section: section(&format!("structure.station.{}", i + 1), p, moduli)?,
            });
        }
        out
    };
    Ok(Span {
        root,
        tip,
        segments,
    })
}

fn section(
    key: &str,
    s: &RawSection,
    (e_default, g_default): (Option<f64>, Option<f64>),
) -> Result<Section, Invalid> {
    let req = |name: &str, v: Option<f64>| -> Result<f64, Invalid> {
        v.ok_or_else(|| bad(format!("{key}.{name}"), "is missing"))
    };
    let mass = positive(
        &format!("{key}.mass_per_length"),
        req("mass_per_length", s.mass_per_length)?,
    )?;
    let chord = positive(&format!("{key}.chord"), req("chord", s.chord)?)?;
    let polar = positive(
        &format!("{key}.polar_inertia"),
        req("polar_inertia", s.polar_inertia)?,
    )?;
    let a = finite(
        &format!("{key}.elastic_axis"),
        req("elastic_axis", s.elastic_axis)?,
    )?;
    if !(-1.0..=1.0).contains(&a) {
        return Err(bad(
            format!("{key}.elastic_axis"),
            format!("must lie on the chord, in [-1, 1] half-chords, not {a}"),
        ));
    }
    let b = 0.5 * chord;
    let (cg_key, cg_offset) = match (s.cg_offset, s.cg_position) {
        (Some(x), None) => ("cg_offset", finite(&format!("{key}.cg_offset"), x)?),
        (None, Some(e)) => (
            "cg_position",
            b * (finite(&format!("{key}.cg_position"), e)? - a),
        ),
        (None, None) => {
            return Err(bad(
                format!("{key}.cg_offset"),
                "is missing (or give cg_position, e in half-chords aft of mid-chord)",
            ))
        }
        (Some(_), Some(_)) => {
            return Err(bad(
                format!("{key}.cg_position"),
                "and cg_offset both given; give one",
            ))
        }
    };
    // Parallel axes: the inertia about the elastic axis is the inertia about
    // the centre of gravity, which is positive, plus m x_cg².
    let least = mass * cg_offset * cg_offset;
    if polar <= least {
        return Err(bad(
            format!("{key}.{cg_key}"),
            format!(
                "puts the centre of gravity {cg_offset} m from the elastic axis, so `{key}.polar_inertia` \
                 (= {polar} kg m) must exceed `{key}.mass_per_length` × cg_offset² = {least} kg m \
                 (parallel axis theorem); one of the two is wrong"
            ),
        ));
    }
    let stiffness = |name: &str,
                     direct: Option<f64>,
                     modulus_name: &str,
                     modulus: Option<f64>,
                     inertia_name: &str,
                     inertia: Option<f64>|
     -> Result<f64, Invalid> {
        match (direct, inertia) {
            (Some(v), None) => positive(&format!("{key}.{name}"), v),
            (None, Some(i)) => {
                let i = positive(&format!("{key}.{inertia_name}"), i)?;
                let m = modulus.ok_or_else(|| bad(format!("{key}.{modulus_name}"), format!("is missing (needed with {inertia_name}; it may also be given once in [structure])")))?;
                Ok(positive(&format!("{key}.{modulus_name}"), m)? * i)
            }
            (None, None) => Err(bad(
                format!("{key}.{name}"),
                format!("is missing (or give {modulus_name} and {inertia_name})"),
            )),
            (Some(_), Some(_)) => Err(bad(
                format!("{key}.{inertia_name}"),
                format!("and {name} both given; give one"),
            )),
        }
    };
    let ei = stiffness(
        "ei",
        s.ei,
        "e_modulus",
        s.e_modulus.or(e_default),
        "i_zz",
        s.i_zz,
    )?;
    let gj = stiffness("gj", s.gj, "g_modulus", s.g_modulus.or(g_default), "j", s.j)?;
    Ok(Section {
        mass_per_length: mass,
        chord,
        cg_offset,
        polar_inertia: polar,
        ei,
        gj,
        elastic_axis: a,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_are_located_where_they_are_written() {
        let text = "title = \"\"\"a\n[air]\ndensity = 1\n\"\"\"\nwhen = 1979-05-27\n\
                    [structure]\nsection = { ei = -1, gj = 2 }\nroot.x = 3\n\
                    [[structure.segment]]\nfrom = 0\n[[structure.segment]]\n\"from\" = 1\n\
                    [air]\ndensity = 2\n";
        for (key, line) in [
            ("air.density", 14),
            ("structure.section.ei", 7),
            ("structure.root.x", 8),
            ("structure.segment.2", 11),
            ("structure.segment.2.from", 12),
            ("when", 5),
        ] {
            assert_eq!(locate_line(text, key), Some(line), "{key}");
        }
        assert_eq!(locate_line(text, "structure.segment.3"), None);
        assert_eq!(locate_line(text, "--states"), None);
    }

    #[test]
    fn an_override_covers_its_keys() {
        let o = |k: &str| Override {
            key: k.into(),
            value: toml::Value::Integer(1),
        };
        assert!(o("air.density").covers("air.density"));
        assert!(o("air").covers("air.density"));
        assert!(o("structure.segment.cg_offset").covers("structure.segment.3.cg_offset"));
        assert!(!o("structure.segment.2.cg_offset").covers("structure.segment.3.cg_offset"));
        assert!(!o("air.density").covers("analysis.states"));
    }
}
