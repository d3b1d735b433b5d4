//! The whole sensitivity table of the NREL 5 MW blade (cases/nrel-5mw.toml,
//! wagner-p: 17 segments × 7 properties, the air density and the other
//! speed key) next to one flutter analysis of it. The table includes that
//! analysis, the Newton refinement of its flutter and divergence points and
//! the exact derivatives of both; the target is at most two analyses' time.

use aeroflutter::case;
use aeroflutter::flutter;
use aeroflutter::sensitivity;
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use std::path::PathBuf;

fn nrel(c: &mut Criterion) {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../cases/nrel-5mw.toml");
    let case = case::load(&path, &[]).unwrap_or_else(|e| panic!("{e}"));
    let mut g = c.benchmark_group("nrel-5mw wagner-p");
    g.sample_size(10);
    g.bench_function("one flutter analysis", |b| {
        b.iter(|| black_box(flutter::analyse(&case).map(|a| a.flutter.len()).ok()))
    });
    g.bench_function("sensitivity table", |b| {
        b.iter(|| black_box(sensitivity::analyse(&case).map(|s| s.flutter.len()).ok()))
    });
    g.finish();
}

criterion_group!(benches, nrel);
criterion_main!(benches);
