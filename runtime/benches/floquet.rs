//! The Floquet method's cost (docs/theory.md section 21): one sweep point of
//! the Couch blade in forward flight (cases/couch-forward-flight.toml,
//! wagner-p, 12 + 12 terms, 72 states, at U∞ = 40 m/s) under
//! `analysis.forward_flight = "floquet"` (the transition matrix on the
//! default 128 azimuth steps, its eigenproblem and the exponents) next to
//! the frozen blade's p-method point, and one step's matrix exponential.

use aeroflutter::case::{self, FlutterSettings};
use aeroflutter::flutter::problem::FlutterProblem;
use aeroflutter::linalg;
use aeroflutter::model::Model;
use criterion::{criterion_group, criterion_main, Criterion};
use faer::Mat;
use std::hint::black_box;
use std::path::PathBuf;

fn load(sets: &[&str]) -> case::Case {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../cases/couch-forward-flight.toml");
    let sets: Vec<case::Override> = sets
        .iter()
        .map(|s| case::Override::parse(s).expect("a valid override"))
        .collect();
    match case::load(&path, &sets) {
        Ok(c) => c,
        Err(e) => panic!("{e}"),
    }
}

fn point(c: &mut Criterion) {
    let mut g = c.benchmark_group("couch forward flight, 40 m/s");
    for (name, sets) in [
        ("frozen point", vec![]),
        ("floquet point", vec!["analysis.forward_flight=\"floquet\""]),
    ] {
        let case = load(&sets);
        let settings = FlutterSettings::of(&case).expect("valid settings");
        let model = Model::new(&case).expect("well conditioned");
        let problem = FlutterProblem::new(&model, settings).expect("a p-method problem");
        let solver = problem.root_solver().expect("a root solver");
        g.bench_function(name, |b| b.iter(|| solver.roots(black_box(40.0), None)));
    }
    // One azimuth step's exponent: a 72 × 72 matrix of 1-norm 428 (that of
    // the balanced Couch step), here a deterministic stand-in of that norm.
    let mut state = 7u64;
    let a = Mat::from_fn(72, 72, |_, _| {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (2.0 * ((state >> 11) as f64 / (1u64 << 53) as f64) - 1.0) * 428.0 / 36.0
    });
    g.bench_function("expm 72x72", |b| {
        b.iter(|| linalg::expm(black_box(a.as_ref())))
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10);
    targets = point
}
criterion_main!(benches);
