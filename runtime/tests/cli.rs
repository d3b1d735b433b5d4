//! The command line: its contract (DESIGN.md), outputs and errors.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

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

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("aeroflutter-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// A copy of the Goland case with one line replaced.
fn goland_with(name: &str, from: &str, to: &str) -> PathBuf {
    let text = std::fs::read_to_string(case("goland.toml")).unwrap();
    assert!(text.contains(from), "{from} not in goland.toml");
    let path = scratch(name);
    std::fs::write(&path, text.replacen(from, to, 1)).unwrap();
    path
}

fn line_of(path: &Path, needle: &str) -> usize {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .position(|l| l.contains(needle))
        .unwrap()
        + 1
}

#[test]
fn modes_json_gives_table_5_2() {
    let o = run(&[
        "modes",
        case("goland.toml").to_str().unwrap(),
        "--json",
        "--count",
        "5",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let table = [48.16, 95.72, 243.77, 347.61, 444.19];
    for (m, t) in v["modes"].as_array().unwrap().iter().zip(table) {
        let w = m["frequency_rad_s"].as_f64().unwrap();
        assert!((w / t - 1.0).abs() < 0.005, "{w} vs Table 5.2 {t}");
        assert!(
            (m["frequency_hz"].as_f64().unwrap() * 2.0 * std::f64::consts::PI / w - 1.0).abs()
                < 1e-12
        );
        assert!(["flap", "torsion", "coupled"].contains(&m["kind"].as_str().unwrap()));
    }
}

#[test]
fn bad_values_name_file_key_and_line() {
    for (name, from, to, key, needle) in [
        (
            "neg-mass.toml",
            "mass_per_length = 35.7187",
            "mass_per_length = -1.0",
            "structure.section.mass_per_length",
            "mass_per_length",
        ),
        (
            "zero-chord.toml",
            "chord = 1.8288",
            "chord = 0.0",
            "structure.section.chord",
            "chord =",
        ),
        (
            "bad-type.toml",
            "ei = 9.77e6",
            "ei = \"stiff\"",
            "structure.section.ei",
            "ei =",
        ),
        (
            "unknown.toml",
            "gj = 9.88e5",
            "gjj = 9.88e5",
            "structure.section.gjj",
            "gjj",
        ),
        (
            "terms.toml",
            "bending_terms = 8",
            "bending_terms = 40",
            "expansion.bending_terms",
            "bending_terms",
        ),
        (
            "length.toml",
            "length = 6.096",
            "length = -6.096",
            "structure.length",
            "length =",
        ),
    ] {
        let path = goland_with(name, from, to);
        let o = run(&["modes", path.to_str().unwrap()]);
        assert_eq!(o.status.code(), Some(2), "{name}: {}", stderr(&o));
        let e = stderr(&o);
        let line = line_of(&path, needle);
        assert!(e.contains(path.to_str().unwrap()), "{name}: {e}");
        assert!(e.contains(&format!("key `{key}`")), "{name}: {e}");
        assert!(e.contains(&format!("line {line}")), "{name}: {e}");
        assert_eq!(e.trim().lines().count(), 1, "one sentence: {e}");
        assert!(!e.contains("panicked"));
    }
}

#[test]
fn missing_key_and_broken_toml() {
    let path = goland_with("missing.toml", "gj = 9.88e5", "");
    let o = run(&["modes", path.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("key `structure.section.gj`: is missing"),
        "{}",
        stderr(&o)
    );
    let path = goland_with("broken.toml", "[air]", "[air");
    let o = run(&["modes", path.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains(&format!("line {}", line_of(&path, "[air"))),
        "{}",
        stderr(&o)
    );
    let o = run(&["modes", "/no/such/case.toml"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("/no/such/case.toml: cannot read the case file"));
}

#[test]
fn segments_out_of_order_and_stations_outside_the_blade() {
    let text = "title = \"t\"\n[structure]\nkind = \"wing\"\nlength = 2.0\n\
        [[structure.segment]]\nfrom = 0.0\nto = 1.2\nmass_per_length = 1.0\nchord = 1.0\ncg_offset = 0.0\npolar_inertia = 1.0\nei = 1.0\ngj = 1.0\nelastic_axis = 0.0\n\
        [[structure.segment]]\nfrom = 1.0\nto = 2.0\nmass_per_length = 1.0\nchord = 1.0\ncg_offset = 0.0\npolar_inertia = 1.0\nei = 1.0\ngj = 1.0\nelastic_axis = 0.0\n";
    let path = scratch("overlap.toml");
    std::fs::write(&path, text).unwrap();
    let o = run(&["modes", path.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(
        e.contains("key `structure.segment.2.from`")
            && e.contains("overlaps")
            && e.contains("line 16"),
        "{e}"
    );

    let rotor = std::fs::read_to_string(case("couch.toml"))
        .unwrap()
        .replacen("r = 9.4488", "r = 9.9", 1);
    let path = scratch("station.toml");
    std::fs::write(&path, rotor).unwrap();
    let o = run(&["modes", path.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("key `structure.station.22.r`: lies outside the blade"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn set_overrides_and_their_errors() {
    let c = case("goland.toml");
    let o = run(&[
        "modes",
        c.to_str().unwrap(),
        "--json",
        "--set",
        "structure.section.gj=1.976e6",
    ]);
    assert!(o.status.success());
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    // Doubling GJ raises the first torsion frequency by about √2.
    assert!(v["modes"][1]["frequency_rad_s"].as_f64().unwrap() > 130.0);
    let o = run(&["modes", c.to_str().unwrap(), "--set", "air.density"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("KEY=VALUE"));
    let o = run(&["modes", c.to_str().unwrap(), "--set", "air.densty=1.2"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("key `air.densty`: is not a case key"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn flutter_json_csv_and_plot() {
    let c = case("goland.toml");
    let csv = scratch("goland.csv");
    let svg = scratch("goland-vg.svg");
    let o = run(&[
        "flutter",
        c.to_str().unwrap(),
        "--method",
        "theodorsen-pk",
        "--json",
        "--set",
        "sweep.points=41",
        "--csv",
        csv.to_str().unwrap(),
        "--plot",
        svg.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["method"], "theodorsen-pk");
    let f = &v["flutter"][0];
    for key in ["speed_m_s", "frequency_rad_s", "frequency_hz", "mode"] {
        assert!(!f[key].is_null(), "flutter point lacks {key}: {f}");
    }
    assert!(v["divergence"].is_array());
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next().unwrap(),
        "airspeed_m_s,mode,kind,frequency_rad_s,frequency_hz,damping_g,sigma_1_s,reduced_frequency"
    );
    let rows: Vec<&str> = lines.collect();
    // A row per sweep point and tracked mode (empty values where the mode
    // has no root): 41 points and those inserted where the modes moved fast.
    assert!(
        rows.len() >= 41 * 6 && rows.len().is_multiple_of(6),
        "{} rows",
        rows.len()
    );
    assert!(rows.iter().all(|r| r.split(',').count() == 8));
    let plot = std::fs::read_to_string(&svg).unwrap();
    assert!(plot.starts_with("<svg") || plot.contains("<svg"));
    for needle in [
        "Airspeed U (m/s)",
        "Damping g",
        "Frequency",
        "mode 1 (flap)",
        "mode 2 (torsion)",
        "flutter 146.",
    ] {
        assert!(plot.contains(needle), "the V-g plot lacks {needle}");
    }
}

#[test]
fn terminal_summary_and_no_flutter() {
    let c = case("goland.toml");
    let o = run(&["flutter", c.to_str().unwrap(), "--set", "sweep.points=41"]);
    assert!(o.status.success());
    assert!(
        stdout(&o).contains("Flutter at 146.79 m/s, 69.70 rad/s (11.093 Hz), mode 2 (torsion)"),
        "{}",
        stdout(&o)
    );
    let o = run(&[
        "flutter",
        c.to_str().unwrap(),
        "--set",
        "sweep.to=120",
        "--set",
        "sweep.points=12",
    ]);
    assert_eq!(o.status.code(), Some(0));
    assert!(
        stdout(&o).contains("No flutter between 50.00 and 120.00 m/s"),
        "{}",
        stdout(&o)
    );
}

/// A V-g sweep may start in still air (U = 0) with every fixed-wing method.
#[test]
fn a_sweep_from_zero_airspeed_runs() {
    let c = case("goland.toml");
    for m in [
        "theodorsen-k",
        "theodorsen-pk",
        "wagner-p",
        "peters-2d-p",
        "pitt-peters-p",
    ] {
        let o = run(&[
            "flutter",
            c.to_str().unwrap(),
            "--method",
            m,
            "--set",
            "sweep.from=0",
            "--set",
            "sweep.points=21",
        ]);
        assert!(o.status.success(), "{m}: {}", stderr(&o));
        assert!(stdout(&o).contains("Flutter at"), "{m}: {}", stdout(&o));
    }
}

#[test]
fn unknown_method_and_state_counts_list_the_valid_ones() {
    let c = case("goland.toml");
    let o = run(&[
        "flutter",
        c.to_str().unwrap(),
        "--method",
        "doublet-lattice",
    ]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    for m in [
        "theodorsen-k",
        "theodorsen-pk",
        "wagner-p",
        "pitt-peters-p",
        "peters-he-p",
        "peters-2d-p",
    ] {
        assert!(e.contains(m), "{e}");
    }
    let o = run(&[
        "flutter",
        c.to_str().unwrap(),
        "--method",
        "peters-he-p",
        "--states",
        "7",
    ]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(e.contains("1, 3, 6, 10, 15, 21, 28"), "{e}");
}
