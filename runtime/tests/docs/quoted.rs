//! Quoted outputs in the docs, checked against the program (issue 26).
//!
//! Two markers, both HTML comments, so they do not render:
//!
//! * `<!-- output: ARGS [| FILTER]… -->` on the line before a fenced block:
//!   the block is what `aeroflutter ARGS` prints, its standard error (the
//!   warnings) first and then its standard output. A block whose first line
//!   is `$ aeroflutter ARGS` keeps that line. Filters: `keys=A,B,…` keeps
//!   those top-level keys of a JSON document (pretty-printed), `file=NAME`
//!   quotes the file NAME the command wrote instead of what it printed, and
//!   `head=N` its first N lines.
//! * `NUMBER <!-- = ARGS : PATH -->` right after a number in prose or a table:
//!   the number is the JSON value at PATH (dots and 0-based indices, e.g.
//!   `flutter.0.speed_m_s`, or `sensitivities[parameter=segment 1 gj].value`
//!   for the entry of a list with that key; an array gives its length) of
//!   `aeroflutter ARGS`,
//!   rounded to the decimals quoted. `rows:NAME` is the number of data rows
//!   (lines after the header) of the file NAME the command wrote.
//!
//! Every distinct command runs once, in a scratch copy of `cases/` and
//! `tests/data/`. With `AEROFLUTTER_BLESS=1` the docs are rewritten with the
//! program's output instead of compared with it.

use super::common::exe;
use std::collections::BTreeMap;
use std::path::Path;

/// What one command printed and the files it wrote, as the quotes use them.
#[derive(Clone, Default)]
pub struct Run {
    stdout: String,
    stderr: String,
    files: BTreeMap<String, String>,
}

/// A quote that is not what the program gives: where, and both texts.
pub struct Drift {
    pub doc: String,
    pub line: usize,
    pub quoted: String,
    pub actual: String,
}

/// A marker's command: its arguments and filters.
struct Marker {
    args: Vec<String>,
    filters: Vec<(String, String)>,
}

fn parse_marker(body: &str) -> Marker {
    let mut parts = body.split(" | ");
    let args = parts
        .next()
        .unwrap_or("")
        .trim()
        .trim_start_matches("aeroflutter ")
        .split_whitespace()
        .map(str::to_string)
        .collect();
    let filters = parts
        .map(|f| {
            let (k, v) = f.trim().split_once('=').unwrap_or((f.trim(), ""));
            (k.to_string(), v.to_string())
        })
        .collect();
    Marker { args, filters }
}

/// The file names the filters and paths of a document's markers read.
fn files_of(m: &Marker, path: Option<&str>) -> Vec<String> {
    let mut out: Vec<String> = m
        .filters
        .iter()
        .filter(|(k, _)| k == "file")
        .map(|(_, v)| v.clone())
        .collect();
    if let Some(p) = path.and_then(|p| p.strip_prefix("rows:")) {
        out.push(p.to_string());
    }
    out
}

/// The commands (with the files they write that are quoted) of every marker of `text`.
pub fn commands(text: &str) -> Vec<(Vec<String>, Vec<String>)> {
    let mut out = Vec::new();
    for line in text.lines() {
        if let Some(body) = output_marker(line) {
            let m = parse_marker(body);
            let f = files_of(&m, None);
            out.push((m.args, f));
        }
        for (_, body, path) in value_markers(line) {
            let m = parse_marker(&body);
            let f = files_of(&m, Some(&path));
            out.push((m.args, f));
        }
    }
    out
}

/// Runs `args` in `dir`, keeping the named files it writes.
pub fn run(dir: &Path, args: &[String], files: &[String]) -> Run {
    let o = exe()
        .args(args)
        .current_dir(dir)
        .output()
        .expect("the binary runs");
    assert!(
        o.status.code() == Some(0),
        "aeroflutter {}: exit {:?}: {}",
        args.join(" "),
        o.status.code(),
        String::from_utf8_lossy(&o.stderr)
    );
    let files = files
        .iter()
        .map(|f| {
            let text = std::fs::read_to_string(dir.join(f))
                .unwrap_or_else(|e| panic!("aeroflutter {}: {f}: {e}", args.join(" ")));
            (f.clone(), text)
        })
        .collect();
    Run {
        stdout: String::from_utf8_lossy(&o.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&o.stderr).into_owned(),
        files,
    }
}

fn output_marker(line: &str) -> Option<&str> {
    line.trim()
        .strip_prefix("<!-- output:")?
        .strip_suffix("-->")
        .map(str::trim)
}

/// The `NUMBER <!-- = ARGS : PATH -->` markers of a line: the byte range of
/// the number, the command and the path.
fn value_markers(line: &str) -> Vec<(std::ops::Range<usize>, String, String)> {
    let mut out = Vec::new();
    let mut from = 0;
    while let Some(i) = line[from..].find("<!-- = ") {
        let start = from + i;
        let Some(len) = line[start..].find("-->") else {
            break;
        };
        let body = &line[start + 7..start + len];
        from = start + len + 3;
        let Some((cmd, path)) = body.rsplit_once(" : ") else {
            continue;
        };
        let before = line[..start].trim_end_matches(' ');
        let num_start = before
            .char_indices()
            .rev()
            .take_while(|(_, c)| c.is_ascii_digit() || *c == '.' || *c == '-')
            .last()
            .map_or(before.len(), |(j, _)| j);
        out.push((
            num_start..before.len(),
            cmd.trim().to_string(),
            path.trim().to_string(),
        ));
    }
    out
}

/// The JSON value at a dotted path: keys, 0-based indices, and
/// `list[key=value]`, the entry of `list` whose `key` is `value`.
fn at<'a>(v: &'a serde_json::Value, path: &str) -> Option<&'a serde_json::Value> {
    let mut parts = Vec::new();
    let (mut depth, mut start) = (0, 0);
    for (i, c) in path.char_indices() {
        match c {
            '[' => depth += 1,
            ']' => depth -= 1,
            '.' if depth == 0 => {
                parts.push(&path[start..i]);
                start = i + 1;
            }
            _ => {}
        }
    }
    parts.push(&path[start..]);
    parts.into_iter().try_fold(v, |v, k| {
        if let Some((list, sel)) = k.strip_suffix(']').and_then(|k| k.split_once('[')) {
            let (key, want) = sel.split_once('=')?;
            return v.get(list)?.as_array()?.iter().find(|e| match &e[key] {
                serde_json::Value::String(s) => s == want,
                other => serde_json::from_str::<serde_json::Value>(want).is_ok_and(|w| w == *other),
            });
        }
        match k.parse::<usize>() {
            Ok(i) => v.get(i),
            Err(_) => v.get(k),
        }
    })
}

/// The value a number marker quotes, with the decimals of `quoted`.
fn value(run: &Run, path: &str, quoted: &str) -> String {
    let decimals = quoted.split_once('.').map_or(0, |(_, d)| d.len());
    let x = if let Some(file) = path.strip_prefix("rows:") {
        run.files[file].lines().count().saturating_sub(1) as f64
    } else {
        let doc: serde_json::Value = serde_json::from_str(&run.stdout)
            .unwrap_or_else(|e| panic!("path {path}: the output is not JSON ({e})"));
        match at(&doc, path) {
            Some(serde_json::Value::Array(a)) => a.len() as f64,
            Some(v) => v
                .as_f64()
                .unwrap_or_else(|| panic!("path {path}: {v} is not a number")),
            None => panic!("path {path}: not in the output"),
        }
    };
    format!("{x:.decimals$}")
}

/// The members of the top-level object of a JSON text, in its order and
/// formatting: each key with the text of `"key": value`.
fn members(text: &str) -> Vec<(String, &str)> {
    let body = text.trim();
    let body = &body[1..body.len().saturating_sub(1)];
    let (mut depth, mut in_string, mut escaped, mut start) = (0usize, false, false, 0);
    let mut out = Vec::new();
    let mut push = |from: usize, to: usize| {
        let m = body[from..to].trim();
        if let Some(key) = m.strip_prefix('"').and_then(|r| r.split('"').next()) {
            out.push((key.to_string(), m));
        }
    };
    for (i, c) in body.char_indices() {
        if in_string {
            match c {
                _ if escaped => escaped = false,
                '\\' => escaped = true,
                '"' => in_string = false,
                _ => {}
            }
            continue;
        }
        match c {
            '"' => in_string = true,
            '{' | '[' => depth += 1,
            '}' | ']' => depth -= 1,
            ',' if depth == 0 => {
                push(start, i);
                start = i + 1;
            }
            _ => {}
        }
    }
    push(start, body.len());
    out
}

/// The text of an output block: what `m` quotes of `run`.
fn block(run: &Run, m: &Marker) -> String {
    let mut text = format!("{}{}", run.stderr, run.stdout);
    for (k, v) in &m.filters {
        text = match k.as_str() {
            "file" => run.files[v].clone(),
            "keys" => {
                let keep: Vec<&str> = v.split(',').collect();
                let kept: Vec<&str> = members(&text)
                    .into_iter()
                    .filter(|(k, _)| keep.contains(&k.as_str()))
                    .map(|(_, m)| m)
                    .collect();
                format!("{{\n  {}\n}}\n", kept.join(",\n  "))
            }
            "head" => {
                let n: usize = v.parse().expect("head=N");
                text.lines().take(n).map(|l| format!("{l}\n")).collect()
            }
            other => panic!("unknown filter {other}"),
        };
    }
    text
}

/// Text and numbers, in order: a number is a maximal run of digits with
/// an optional sign, decimal point and exponent.
fn tokens(text: &str) -> Vec<Result<f64, String>> {
    let mut out: Vec<Result<f64, String>> = Vec::new();
    let mut rest = text;
    while !rest.is_empty() {
        let num_len = rest
            .char_indices()
            .take_while(|&(i, c)| {
                c.is_ascii_digit()
                    || (c == '-' && (i == 0 || rest[..i].ends_with('e')))
                    || c == '.'
                    || (c == 'e' && i > 0)
            })
            .last()
            .map_or(0, |(i, c)| i + c.len_utf8());
        let num = rest[..num_len].trim_end_matches(['e', '.', '-']);
        match num.parse::<f64>() {
            Ok(x) if num.chars().any(|c| c.is_ascii_digit()) => {
                out.push(Ok(x));
                rest = &rest[num.len()..];
            }
            _ => {
                let c = rest.chars().next().expect("not empty");
                match out.last_mut() {
                    Some(Err(s)) => s.push(c),
                    _ => out.push(Err(c.to_string())),
                }
                rest = &rest[c.len_utf8()..];
            }
        }
    }
    out
}

/// A quote is the program's output when its text is, and its numbers agree
/// to 1e-6 relative (the last digits of round-off, which a CPU's SIMD width
/// can move, are not drift); numbers below 1e-6 in size (the relative
/// differences of `--check`, at round-off level) need only both be small.
fn same(quoted: &str, actual: &str) -> bool {
    if quoted == actual {
        return true;
    }
    let (q, a) = (tokens(quoted), tokens(actual));
    q.len() == a.len()
        && q.iter().zip(&a).all(|(q, a)| match (q, a) {
            (Err(q), Err(a)) => q == a,
            (Ok(q), Ok(a)) => {
                (q.abs() < 1e-6 && a.abs() < 1e-6) || (q - a).abs() <= 1e-6 * q.abs().max(a.abs())
            }
            _ => false,
        })
}

/// Checks (or, with `bless`, rewrites) every marker of `text`; returns the
/// new text and the drifts found.
pub fn check(
    doc: &str,
    text: &str,
    runs: &BTreeMap<Vec<String>, Run>,
    bless: bool,
) -> (String, Vec<Drift>) {
    let lines: Vec<&str> = text.lines().collect();
    let mut out: Vec<String> = Vec::new();
    let mut drifts = Vec::new();
    let mut i = 0;
    while i < lines.len() {
        let mut line = lines[i].to_string();
        for (range, cmd, path) in value_markers(lines[i]).into_iter().rev() {
            let m = parse_marker(&cmd);
            let quoted = &lines[i][range.clone()];
            let actual = value(&runs[&m.args], &path, quoted);
            if actual != quoted {
                drifts.push(Drift {
                    doc: doc.into(),
                    line: i + 1,
                    quoted: format!("{quoted} ({cmd} : {path})"),
                    actual: actual.clone(),
                });
                line.replace_range(range, &actual);
            }
        }
        out.push(line);
        let Some(body) = output_marker(lines[i]) else {
            i += 1;
            continue;
        };
        let m = parse_marker(body);
        let fence = lines.get(i + 1).copied().unwrap_or("");
        assert!(
            fence.trim_start().starts_with("```"),
            "{doc}:{}: an output marker must be followed by a fenced block",
            i + 1
        );
        out.push(fence.to_string());
        let end = (i + 2..lines.len())
            .find(|&j| lines[j].trim_start().starts_with("```"))
            .unwrap_or_else(|| panic!("{doc}:{}: the block is not closed", i + 2));
        let quoted: String = lines[i + 2..end].iter().map(|l| format!("{l}\n")).collect();
        let mut actual = String::new();
        if quoted.starts_with("$ aeroflutter") {
            actual = format!("$ aeroflutter {}\n", m.args.join(" "));
        }
        actual.push_str(&block(&runs[&m.args], &m));
        if same(&quoted, &actual) {
            out.extend(quoted.lines().map(str::to_string));
        } else {
            out.extend(actual.lines().map(str::to_string));
            drifts.push(Drift {
                doc: doc.into(),
                line: i + 2,
                quoted,
                actual,
            });
        }
        out.push(lines[end].to_string());
        i = end + 1;
    }
    let mut new = out.join("\n");
    if text.ends_with('\n') {
        new.push('\n');
    }
    if !bless {
        new = text.to_string();
    }
    (new, drifts)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn drift_is_told_from_round_off() {
        assert!(same("at 7 of 35 points", "at 7 of 35 points"));
        assert!(!same("at 7 of 35 points", "at 6 of 33 points"));
        assert!(!same("146.794 m/s", "146.795 m/s"));
        assert!(same("146.79416685955567", "146.79416685955570"));
        assert!(same("(1.4e-9)", "(2.2e-9)"));
        assert!(!same("(1.4e-9)", "(2.2e-5)"));
        assert!(!same("-0.33", "0.33"));
        assert!(!same("raises U_F", "lowers U_F"));
    }

    #[test]
    fn members_keep_the_order_and_the_text() {
        let text = "{\n  \"b\": [1, {\"x\": \"a,}\"}],\n  \"a\": 2\n}\n";
        let m = members(text);
        assert_eq!(m[0], ("b".to_string(), "\"b\": [1, {\"x\": \"a,}\"}]"));
        assert_eq!(m[1], ("a".to_string(), "\"a\": 2"));
    }
}
