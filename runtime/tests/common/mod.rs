//! Helpers shared by the command-line tests: running the binary, its output
//! as text, scratch directories and case files.

// Each test crate uses its own subset of these.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The `aeroflutter` binary, to be given arguments.
pub fn exe() -> Command {
    Command::new(env!("CARGO_BIN_EXE_aeroflutter"))
}

/// Runs the binary with `args` and waits for it.
pub fn run(args: &[&str]) -> Output {
    exe().args(args).output().expect("the binary runs")
}

/// Runs the binary with `args`, asserts that it exits with `code`, and
/// returns its standard error.
pub fn exits(code: i32, args: &[&str]) -> String {
    let o = run(args);
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(code), "{args:?}: {e}");
    e
}

pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// A path as the `&str` of an argument.
pub fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// The whole text of a file.
pub fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap()
}

/// A shipped case file in `cases/`.
pub fn case(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../cases")
        .join(name)
}

/// The text of the shipped case `shipped` with `from` replaced by `to` once.
pub fn shipped_with(shipped: &str, from: &str, to: &str) -> String {
    let text = read(&case(shipped));
    assert!(text.contains(from), "{from} not in {shipped}");
    text.replacen(from, to, 1)
}

/// A fresh, empty scratch directory for one test.
pub fn scratch_dir(test: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("aeroflutter-{test}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// `text` written to the file `name` in `dir`; its path.
pub fn write_case(dir: &Path, name: &str, text: &str) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

/// A copy of a shipped case in `dir`, under its own name, with `from`
/// replaced by `to` once.
pub fn case_with(dir: &Path, shipped: &str, from: &str, to: &str) -> PathBuf {
    write_case(dir, shipped, &shipped_with(shipped, from, to))
}

/// The line (from 1) of the first line of `path` that contains `needle`.
pub fn line_of(path: &Path, needle: &str) -> usize {
    read(path)
        .lines()
        .position(|l| l.contains(needle))
        .unwrap_or_else(|| panic!("{needle} not in {}", path.display()))
        + 1
}

/// Asserts exit status 2 and one sentence naming the file, the key and the line.
pub fn assert_located(o: &Output, file: &Path, key: &str, line: usize) {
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
