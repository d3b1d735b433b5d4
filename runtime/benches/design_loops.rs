//! A certified flutter point continued from the last one (`design`) next to
//! one full flutter analysis of the same case: the Goland wing (theodorsen-k,
//! theodorsen-pk, wagner-p, peters-2d-p) and the Couch blade (loewy-k,
//! pitt-peters-p), the previous point that of the case with its cg offset
//! (Goland) or elastic axis (Couch) 2 % lower; and the 50-value cg sweep of
//! the Goland wing, continued, next to one analysis. The target is 0.15 × one
//! analysis for a point, 6 × for the 50-value sweep.

use aeroflutter::case::{self, Case, Method, Override};
use aeroflutter::design::{self, COARSE_POINTS};
use aeroflutter::flutter;
use aeroflutter::parameter_sweep::{self, SweptKey};
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use std::path::PathBuf;

fn path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../cases")
        .join(name)
}

fn load(name: &str, sets: &[String]) -> Case {
    let overrides: Vec<Override> = sets
        .iter()
        .map(|s| Override::parse(s).unwrap_or_else(|e| panic!("{e}")))
        .collect();
    case::load(&path(name), &overrides).unwrap_or_else(|e| panic!("{e}"))
}

fn point(c: &mut Criterion, name: &str, key: &str, value: f64, methods: &[Method]) {
    for &method in methods {
        let m = format!("analysis.method=\"{}\"", method.name());
        let case = load(name, &[m.clone(), format!("{key}={value}")]);
        let before = load(name, &[m, format!("{key}={}", 0.98 * value)]);
        let anchor = design::flutter_point(&before, None, COARSE_POINTS)
            .unwrap_or_else(|e| panic!("{e}"))
            .anchor
            .unwrap_or_else(|| panic!("{name} {} anchors", method.name()));
        let mut g = c.benchmark_group(format!("{name} {}", method.name()));
        g.sample_size(10);
        g.bench_function("one flutter analysis", |b| {
            b.iter(|| black_box(flutter::analyse(&case).map(|a| a.flutter.len()).ok()))
        });
        g.bench_function("certified point from the last", |b| {
            b.iter(|| {
                black_box(
                    design::flutter_point(&case, Some(&anchor), COARSE_POINTS)
                        .map(|p| p.obtained)
                        .ok(),
                )
            })
        });
        g.finish();
    }
}

fn points(c: &mut Criterion) {
    let goland = [
        Method::THEODORSEN_K,
        Method::THEODORSEN_PK,
        Method::WAGNER_P,
        Method::PETERS_2D_P,
    ];
    point(
        c,
        "goland.toml",
        "structure.section.cg_offset",
        0.1829,
        &goland,
    );
    let couch = [Method::LOEWY_K, Method::PITT_PETERS_P];
    point(
        c,
        "couch.toml",
        "structure.station.elastic_axis",
        -0.5,
        &couch,
    );
}

fn sweep(c: &mut Criterion) {
    let path = path("goland.toml");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{e}"));
    let values = (0..50)
        .map(|i| {
            let x = 0.15 + 0.07 * i as f64 / 49.0;
            (x, toml::Value::Float(x))
        })
        .collect();
    let swept = SweptKey {
        key: "structure.section.cg_offset".into(),
        values,
    };
    for method in [Method::THEODORSEN_K, Method::WAGNER_P] {
        let set = Override::parse(&format!("analysis.method=\"{}\"", method.name()))
            .unwrap_or_else(|e| panic!("{e}"));
        let cases = parameter_sweep::cases(&path, &text, &swept, &[set]);
        let mut g = c.benchmark_group(format!("goland {} 50-value cg sweep", method.name()));
        g.sample_size(10);
        g.bench_function("continued", |b| {
            b.iter(|| black_box(parameter_sweep::continue_all(&cases, COARSE_POINTS, &|| {}).len()))
        });
        let nominal = cases[0].as_ref().unwrap_or_else(|e| panic!("{e}"));
        g.bench_function("one flutter analysis", |b| {
            b.iter(|| black_box(flutter::analyse(nominal).map(|a| a.flutter.len()).ok()))
        });
        g.finish();
    }
}

criterion_group!(benches, points, sweep);
criterion_main!(benches);
