//! Rotor flutter benchmarks: the Couch Peters–He 55-state hover analysis and
//! the Loewy modified-k hover sweep (cases/couch.toml, 31 rotor speeds).

use aeroflutter::case::{self, Method};
use aeroflutter::flutter::analyse;
use criterion::{criterion_group, criterion_main, Criterion};
use std::path::PathBuf;

fn couch() -> case::Case {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../cases/couch.toml");
    match case::load(&path, &[]) {
        Ok(c) => c,
        Err(e) => panic!("{e}"),
    }
}

/// The Couch case with a method and a state count, as --method and --states set them.
fn couch_with(method: Method, states: Option<usize>) -> case::Case {
    let mut c = couch();
    c.analysis.method = method;
    c.analysis.states = states.or(c.analysis.states);
    c
}

fn rotor(c: &mut Criterion) {
    let (he, loewy) = (
        couch_with(Method::PetersHeP, Some(55)),
        couch_with(Method::LoewyK, None),
    );
    let mut g = c.benchmark_group("couch-hover");
    g.sample_size(10);
    g.bench_function("peters-he-p 55 states", |b| {
        b.iter(|| analyse(&he).map(|a| a.flutter.len()))
    });
    g.bench_function("loewy-k m = 0.25", |b| {
        b.iter(|| analyse(&loewy).map(|a| a.flutter.len()))
    });
    g.finish();
}

criterion_group!(benches, rotor);
criterion_main!(benches);
