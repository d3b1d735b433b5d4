//! The command line loses nothing and refuses bad input precisely (issue 8,
//! findings 6 and 7): outputs are checked before the analysis and written
//! atomically, write errors are errors, a closed stderr never panics, and
//! every input error names the file, the key and the line.

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

fn exe() -> Command {
    Command::new(env!("CARGO_BIN_EXE_aeroflutter"))
}

fn case(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../cases")
        .join(name)
}

fn run(args: &[&str]) -> Output {
    exe().args(args).output().expect("the binary runs")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// A fresh scratch directory for one test.
fn scratch_dir(test: &str) -> PathBuf {
    let dir =
        std::env::temp_dir().join(format!("aeroflutter-safety-{}-{test}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// A copy of a shipped case in `dir`, with `from` replaced by `to` once.
fn case_with(dir: &Path, shipped: &str, from: &str, to: &str) -> PathBuf {
    let text = std::fs::read_to_string(case(shipped)).unwrap();
    assert!(text.contains(from), "{from} not in {shipped}");
    let path = dir.join(shipped);
    std::fs::write(&path, text.replacen(from, to, 1)).unwrap();
    path
}

/// The line (from 1) of the first line of `path` that contains `needle`.
fn line_of(path: &Path, needle: &str) -> usize {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .position(|l| l.contains(needle))
        .unwrap_or_else(|| panic!("{needle} not in {}", path.display()))
        + 1
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// Asserts exit status 2 and one sentence naming the file, the key and the line.
fn assert_located(o: &Output, file: &Path, key: &str, line: usize) {
    let e = stderr(o);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(e.contains(s(file)), "names the file: {e}");
    assert!(e.contains(&format!("key `{key}`")), "names {key}: {e}");
    assert!(
        e.contains(&format!("line {line}")),
        "names line {line}: {e}"
    );
    assert_eq!(e.trim().lines().count(), 1, "one sentence: {e}");
}

const FAST: [&str; 2] = ["--set", "sweep.points=11"];

// ------------------------------------------------------------ finding 6

#[test]
fn csv_naming_the_case_file_is_refused() {
    let dir = scratch_dir("self");
    let c = case_with(&dir, "goland.toml", "title", "title");
    let before = std::fs::read_to_string(&c).unwrap();
    let mut args = vec!["flutter", s(&c), "--csv", s(&c)];
    args.extend(FAST);
    let o = run(&args);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("`--csv`"), "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(&c).unwrap(), before);
    // Through another spelling of the same path, and for --plot.
    let other = dir.join(".").join("goland.toml");
    let o = run(&[
        "flutter",
        s(&c),
        "--plot",
        s(&other),
        "--set",
        "sweep.points=11",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("`--plot`"), "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(&c).unwrap(), before);
}

#[test]
fn two_outputs_with_one_path_are_refused() {
    let dir = scratch_dir("same");
    let c = case("goland.toml");
    let x = dir.join("x.out");
    let mut args = vec!["flutter", s(&c), "--csv", s(&x), "--plot", s(&x)];
    args.extend(FAST);
    let o = run(&args);
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(e.contains("--csv") && e.contains("--plot"), "{e}");
    assert_eq!(e.trim().lines().count(), 1, "one sentence: {e}");
    assert!(!x.exists(), "nothing is written");
    let mut args = vec!["flutter", s(&c), "--method", "wagner-p"];
    args.extend(["--plot", s(&x), "--locus", s(&x)]);
    args.extend(FAST);
    let o = run(&args);
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(e.contains("--plot") && e.contains("--locus"), "{e}");
    let o = run(&[
        "sweep",
        s(&c),
        "--set",
        "air.density=1.0,1.1",
        "--set",
        "sweep.points=11",
        "--csv",
        s(&x),
        "--plot",
        s(&x),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(!x.exists(), "nothing is written");
}

#[test]
fn output_paths_are_checked_before_anything_is_written() {
    let dir = scratch_dir("before");
    let c = case("goland.toml");
    let old = dir.join("old.csv");
    std::fs::write(&old, "old\n").unwrap();
    let missing = dir.join("no/such/dir/vg.svg");
    let mut args = vec!["flutter", s(&c), "--csv", s(&old), "--plot", s(&missing)];
    args.extend(FAST);
    let o = run(&args);
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(e.contains("--plot") && e.contains(s(&missing)), "{e}");
    assert_eq!(std::fs::read_to_string(&old).unwrap(), "old\n");
    // A root locus of the k method is refused before the CSV is replaced.
    let locus = dir.join("locus.svg");
    let mut args = vec!["flutter", s(&c), "--csv", s(&old), "--locus", s(&locus)];
    args.extend(FAST);
    let o = run(&args);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("--locus"), "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(&old).unwrap(), "old\n");
    assert!(!locus.exists());
    // A directory is not a file to write.
    let mut args = vec!["flutter", s(&c), "--csv", s(&old), "--plot", s(&dir)];
    args.extend(FAST);
    let o = run(&args);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("directory"), "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(&old).unwrap(), "old\n");
    // Fan and sweep check theirs too.
    let o = run(&[
        "fan",
        s(&case("couch.toml")),
        "--rpm",
        "0:300:4",
        "--csv",
        s(&old),
        "--plot",
        s(&missing),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(&old).unwrap(), "old\n");
    let o = run(&[
        "sweep",
        s(&c),
        "--set",
        "air.density=1.0,1.1",
        "--set",
        "sweep.points=11",
        "--csv",
        s(&old),
        "--plot",
        s(&missing),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(&old).unwrap(), "old\n");
}

/// A write cut off (here by a file-size limit, as by a full disk) is an error
/// with exit status 1, and the old file stays as it was.
#[test]
#[cfg(target_os = "linux")]
fn a_write_cut_off_keeps_the_old_file() {
    let dir = scratch_dir("cut");
    let old = dir.join("old.csv");
    std::fs::write(&old, "old\n").unwrap();
    let script = format!(
        "trap '' XFSZ; ulimit -f 8; exec '{}' flutter '{}' --csv '{}'",
        env!("CARGO_BIN_EXE_aeroflutter"),
        s(&case("goland.toml")),
        s(&old)
    );
    let o = Command::new("sh").args(["-c", &script]).output().unwrap();
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{e}");
    assert!(e.contains("cannot write") && e.contains(s(&old)), "{e}");
    assert_eq!(std::fs::read_to_string(&old).unwrap(), "old\n");
    let left: Vec<_> = std::fs::read_dir(&dir).unwrap().collect();
    assert_eq!(left.len(), 1, "no temporary file is left behind");
    // A file that is no regular file is written in place: a full device is an error.
    let g = case("goland.toml");
    let mut args = vec!["flutter", s(&g), "--csv", "/dev/full"];
    args.extend(FAST);
    let o = run(&args);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("/dev/full"), "{}", stderr(&o));
}

#[test]
#[cfg(target_os = "linux")]
fn stdout_to_a_full_device_is_an_error() {
    for args in [
        vec!["modes", s(&case("goland.toml"))],
        vec!["schema"],
        vec![
            "flutter",
            s(&case("goland.toml")),
            "--json",
            FAST[0],
            FAST[1],
        ],
    ] {
        let full = std::fs::OpenOptions::new()
            .write(true)
            .open("/dev/full")
            .unwrap();
        let o = exe().args(&args).stdout(full).output().unwrap();
        let e = stderr(&o);
        assert_eq!(o.status.code(), Some(1), "{args:?}: {e}");
        assert!(e.contains("standard output"), "{args:?}: {e}");
    }
}

#[test]
fn a_closed_stdout_pipe_ends_quietly() {
    let (reader, writer) = std::io::pipe().unwrap();
    drop(reader);
    let o = exe()
        .args(["modes", s(&case("goland.toml")), "--json"])
        .stdout(writer)
        .stderr(Stdio::piped())
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_eq!(stderr(&o), "");
}

#[test]
fn a_closed_stderr_pipe_never_panics() {
    let dir = scratch_dir("stderr");
    let bad = case_with(&dir, "goland.toml", "chord = 1.8288", "chord = -1.0");
    let g = case("goland.toml");
    let cases: [(Vec<&str>, i32); 3] = [
        (vec!["modes", s(&bad)], 2),
        (vec!["flutter", s(&g), "--method", "nope"], 2),
        // One value fails and is reported as a warning; the other is kept.
        (
            vec![
                "sweep",
                s(&g),
                "--set",
                "air.density=1.02,-1",
                "--set",
                "sweep.points=11",
            ],
            0,
        ),
    ];
    for (args, code) in cases {
        let (reader, writer) = std::io::pipe().unwrap();
        drop(reader);
        let o = exe()
            .args(&args)
            .stdout(Stdio::null())
            .stderr(writer)
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(code), "{args:?}");
    }
}

// ------------------------------------------------------------ finding 7

#[test]
fn negative_numbers_reach_the_validation() {
    let c = case("goland.toml");
    for (args, option) in [
        (
            vec![
                "flutter",
                s(&c),
                "--method",
                "peters-2d-p",
                "--states",
                "-1",
            ],
            "--states",
        ),
        (vec!["flutter", s(&c), "--states", "0"], "--states"),
        (
            vec!["modes", s(&case("couch.toml")), "--rpm", "-5"],
            "--rpm",
        ),
        (vec!["modes", s(&c), "--count", "-1"], "--count"),
        (
            vec!["fan", s(&case("couch.toml")), "--rpm", "-5:10:3"],
            "--rpm",
        ),
        (
            vec![
                "fan",
                s(&case("couch.toml")),
                "--rpm",
                "0:300:4",
                "--count",
                "-2",
            ],
            "--count",
        ),
    ] {
        let o = run(&args);
        let e = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {e}");
        assert!(e.contains(&format!("key `{option}`")), "{args:?}: {e}");
        assert!(e.contains(args[1]), "{args:?}: {e}");
        assert!(!e.contains("unexpected argument"), "{args:?}: {e}");
    }
    let o = run(&["flutter", s(&c), "--states", "-1"]);
    assert!(
        stderr(&o).contains("must be a positive integer"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn a_failing_sweep_value_keeps_the_others() {
    let dir = scratch_dir("sweep");
    let c = case("goland.toml");
    let csv = dir.join("sweep.csv");
    let svg = dir.join("sweep.svg");
    for bad in ["-1", "0"] {
        let o = run(&[
            "sweep",
            s(&c),
            "--set",
            &format!("air.density=1.02,{bad},0.9"),
            "--set",
            "sweep.points=21",
            "--json",
            "--csv",
            s(&csv),
            "--plot",
            s(&svg),
        ]);
        let e = stderr(&o);
        assert_eq!(o.status.code(), Some(0), "{bad}: {e}");
        assert!(e.contains("warning") && e.contains("air.density"), "{e}");
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        let rows = v["sweep"].as_array().unwrap();
        assert_eq!(rows.len(), 3);
        assert!(!rows[0]["flutter"].as_array().unwrap().is_empty());
        assert!(!rows[2]["flutter"].as_array().unwrap().is_empty());
        assert!(rows[1]["error"].as_str().unwrap().contains("air.density"));
        assert!(rows[1]["flutter"].is_null(), "a failed value has no result");
        let text = std::fs::read_to_string(&csv).unwrap();
        assert!(text.lines().any(|l| l.starts_with("1.02,")), "{text}");
        assert!(text.lines().any(|l| l.starts_with("0.9,")), "{text}");
        assert!(svg.exists());
    }
    // The table says which value failed.
    let o = run(&[
        "sweep",
        s(&c),
        "--set",
        "structure.section.cg_offset=0.1829,100",
        "--set",
        "sweep.points=21",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(
        out.contains("structure.section.cg_offset = 0.1829: Flutter at"),
        "{out}"
    );
    assert!(
        out.contains("structure.section.cg_offset = 100: failed"),
        "{out}"
    );
    // Input errors that apply to every value still exit 2.
    let o = run(&[
        "sweep",
        s(&c),
        "--set",
        "air.density=-1,-2",
        "--set",
        "sweep.points=11",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let o = run(&[
        "sweep",
        s(&c),
        "--set",
        "air.density=1,2",
        "--method",
        "peters-he-p",
        "--states",
        "7",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("key `--states`"), "{}", stderr(&o));
}

#[test]
fn an_array_where_a_table_belongs_is_refused() {
    let dir = scratch_dir("array");
    let c = case_with(
        &dir,
        "goland.toml",
        "[air]\ndensity = 1.02             # kg/m³\n",
        "",
    );
    let text = std::fs::read_to_string(&c).unwrap();
    std::fs::write(
        &c,
        text.replacen("\n[structure]", "air = [5.0]\n\n[structure]", 1),
    )
    .unwrap();
    let o = run(&["modes", s(&c)]);
    assert_located(&o, &c, "air", line_of(&c, "air = [5.0]"));
    // And the same for [sweep], from its header to the end of the file.
    let text = std::fs::read_to_string(case("goland.toml")).unwrap();
    let text = &text[..text.find("[sweep]").unwrap()];
    let text = text.replacen(
        "\n[structure]",
        "sweep = [\"airspeed\", 50.0, 250.0, 201]\n\n[structure]",
        1,
    );
    let c = dir.join("sweep.toml");
    std::fs::write(&c, text).unwrap();
    let o = run(&["flutter", s(&c)]);
    assert_located(&o, &c, "sweep", line_of(&c, "sweep = ["));
}

#[test]
fn a_polar_inertia_below_the_parallel_axis_bound_names_both_keys() {
    let dir = scratch_dir("inertia");
    let c = case_with(&dir, "goland.toml", "cg_offset = 0.1829", "cg_offset = 100");
    let o = run(&["modes", s(&c)]);
    assert_located(
        &o,
        &c,
        "structure.section.cg_offset",
        line_of(&c, "cg_offset = 100"),
    );
    assert!(
        stderr(&o).contains("structure.section.polar_inertia"),
        "{}",
        stderr(&o)
    );
    // In one station of a station-defined blade: the entry is named.
    let c = case_with(
        &dir,
        "couch.toml",
        "cg_position = -0.5",
        "cg_position = 60.0",
    );
    let o = run(&["modes", s(&c)]);
    assert_located(
        &o,
        &c,
        "structure.station.1.cg_position",
        line_of(&c, "cg_position = 60.0"),
    );
    assert!(
        stderr(&o).contains("structure.station.1.polar_inertia"),
        "{}",
        stderr(&o)
    );
}

/// Keys rejected by the analysis (not by reading the case) get their line too.
#[test]
fn keys_rejected_by_the_analysis_have_their_line() {
    let dir = scratch_dir("analysis");
    let c = case_with(
        &dir,
        "goland.toml",
        "method = \"theodorsen-k\"",
        "method = \"peters-he-p\"\nstates = 7",
    );
    let o = run(&["flutter", s(&c), "--set", "sweep.points=11"]);
    assert_located(&o, &c, "analysis.states", line_of(&c, "states = 7"));
    let c = case_with(
        &dir,
        "couch.toml",
        "inflow_ratio = 0.0",
        "inflow_ratio = -0.1",
    );
    let o = run(&["flutter", s(&c), "--set", "sweep.points=11"]);
    assert_located(
        &o,
        &c,
        "analysis.inflow_ratio",
        line_of(&c, "inflow_ratio = -0.1"),
    );
    let c = case_with(&dir, "couch.toml", "from = 150.0", "from = 0.0");
    let o = run(&["flutter", s(&c), "--set", "sweep.points=11"]);
    assert_located(&o, &c, "sweep.from", line_of(&c, "from = 0.0"));
    // A key set on the command line has no line in the file.
    let o = run(&[
        "flutter",
        s(&case("goland.toml")),
        "--method",
        "peters-he-p",
        "--set",
        "analysis.states=7",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("key `analysis.states`"),
        "{}",
        stderr(&o)
    );
    assert!(!stderr(&o).contains("line"), "{}", stderr(&o));
}

#[test]
fn keys_in_inline_tables_and_after_multiline_strings_have_their_line() {
    let dir = scratch_dir("lines");
    let text = std::fs::read_to_string(case("goland.toml")).unwrap();
    let start = text.find("[structure.section]").unwrap();
    let end = text.find("[expansion]").unwrap();
    let inline = "section = { mass_per_length = 35.7187, chord = 1.8288, cg_offset = 0.1829, \
                  polar_inertia = 8.6429, ei = -1.0, gj = 9.88e5, elastic_axis = -0.34 }\n\n";
    let body = format!("{}{inline}{}", &text[..start], &text[end..]);
    let c = dir.join("inline.toml");
    std::fs::write(&c, &body).unwrap();
    let o = run(&["modes", s(&c)]);
    assert_located(&o, &c, "structure.section.ei", line_of(&c, "section = {"));
    // A multi-line title whose text looks like a table and a key.
    let title =
        "title = \"\"\"Goland wing\n[structure.section]\nchord = 1.8288 m, Table 5.1\n\"\"\"";
    let c = case_with(&dir, "goland.toml", "title = \"Goland wing\"", title);
    let body =
        std::fs::read_to_string(&c)
            .unwrap()
            .replacen("chord = 1.8288  ", "chord = -1.0    ", 1);
    std::fs::write(&c, body).unwrap();
    let o = run(&["modes", s(&c)]);
    assert_located(
        &o,
        &c,
        "structure.section.chord",
        line_of(&c, "chord = -1.0"),
    );
    // Quoted and dotted keys.
    let c = case_with(
        &dir,
        "goland.toml",
        "[air]\ndensity = 1.02",
        "[air]\n\"density\" = -1.0",
    );
    let o = run(&["modes", s(&c)]);
    assert_located(&o, &c, "air.density", line_of(&c, "\"density\" = -1.0"));
    let c = case_with(
        &dir,
        "goland.toml",
        "[air]\ndensity = 1.02             # kg/m³\n",
        "",
    );
    let body = std::fs::read_to_string(&c).unwrap().replacen(
        "\n[structure]",
        "air.density = -1.0\n\n[structure]",
        1,
    );
    std::fs::write(&c, body).unwrap();
    let o = run(&["modes", s(&c)]);
    assert_located(&o, &c, "air.density", line_of(&c, "air.density = -1.0"));
}

#[test]
fn a_bad_method_is_named_where_it_was_given() {
    let dir = scratch_dir("method");
    let c = case_with(
        &dir,
        "goland.toml",
        "method = \"theodorsen-k\"",
        "method = \"bogus\"",
    );
    let o = run(&["flutter", s(&c)]);
    assert_located(&o, &c, "analysis.method", line_of(&c, "method = \"bogus\""));
    let o = run(&["flutter", s(&case("goland.toml")), "--method", "bogus"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("key `--method`"), "{}", stderr(&o));
    assert!(!stderr(&o).contains("line"), "{}", stderr(&o));
    // A valid method that does not apply: loewy-k on a wing.
    let c = case_with(
        &dir,
        "goland.toml",
        "method = \"theodorsen-k\"",
        "method = \"loewy-k\"",
    );
    let o = run(&["flutter", s(&c)]);
    assert_located(
        &o,
        &c,
        "analysis.method",
        line_of(&c, "method = \"loewy-k\""),
    );
    let o = run(&["flutter", s(&case("goland.toml")), "--method", "loewy-k"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("key `--method`"), "{}", stderr(&o));
    // --states on the command line is named as such.
    let o = run(&[
        "flutter",
        s(&case("goland.toml")),
        "--method",
        "peters-he-p",
        "--states",
        "7",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("key `--states`"), "{}", stderr(&o));
}
