//! The every-fixed-point modified k method (loewy-k, issue 23 item 3)
//! against its reference: the NREL 5 MW blade at the rated wind
//! (cases/nrel-5mw-rated.toml) beside the Goland wing's theodorsen-k, whole
//! analyses (the target: within 10 ×), and the two ways one sample
//! ω_r(ω) of a scan is solved at the middle of the sweep: the pencil of
//! eq. 4-24 by QZ, or its standard form in the point's natural modes.
//!
//! `cargo bench -p aeroflutter --bench fixed_points` (add `-- --quick` for
//! a short run).

use aeroflutter::aero::Theory;
use aeroflutter::case::{self, Case, FlutterSettings, Method};
use aeroflutter::flutter::analyse;
use aeroflutter::flutter::problem::FlutterProblem;
use aeroflutter::linalg;
use aeroflutter::model::Model;
use aeroflutter::solver::Plant;
use criterion::{criterion_group, criterion_main, Criterion};
use faer::{c64, Mat};
use std::hint::black_box;
use std::path::PathBuf;

fn load(name: &str, method: Method) -> Case {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../cases")
        .join(name);
    let mut c = case::load(&path, &[]).unwrap_or_else(|e| panic!("{e}"));
    c.analysis.method = method;
    c
}

fn whole(c: &mut Criterion) {
    let mut g = c.benchmark_group("fixed_points");
    g.sample_size(10);
    for (name, method) in [
        ("goland.toml", Method::THEODORSEN_K),
        ("nrel-5mw-rated.toml", Method::LOEWY_K),
    ] {
        let case = load(name, method);
        let label = format!("{} {}", name.trim_end_matches(".toml"), method.name());
        g.bench_function(format!("{label}: whole analysis"), |b| {
            b.iter(|| analyse(black_box(&case)).map(|a| a.flutter.len()))
        });
    }
    g.finish();
}

/// One sample of a scan at the sweep's middle and the first natural
/// frequency: the pencil (M + A, K) by QZ, and diag(ω_j⁻²)(I + Φᵀ A Φ) by
/// the standard eigensolver, Φ solved once beforehand as the scan does.
fn one_sample(c: &mut Criterion) {
    let case = load("nrel-5mw-rated.toml", Method::LOEWY_K);
    let settings = FlutterSettings::of(&case).expect("valid settings");
    let model = Model::new(&case).expect("a well-conditioned case");
    let problem = FlutterProblem::new(&model, settings).expect("a problem");
    let s = &problem.settings;
    let at = problem.operating(0.5 * (s.from + s.to));
    let structure = problem.structure(&at).into_owned();
    let Theory::Harmonic(aero) = &problem.theory else {
        panic!("loewy-k is harmonic");
    };
    let omega = problem.start.frequencies[0];
    let f = aero.force(omega, &at);
    let n = structure.mass.nrows();
    let lhs = Mat::from_fn(n, n, |i, j| {
        c64::new(structure.mass[(i, j)], 0.0) + f[(i, j)] / (omega * omega)
    });
    let k = Mat::from_fn(n, n, |i, j| c64::new(structure.stiffness[(i, j)], 0.0));
    let (omega2, phi) =
        linalg::sym_generalized_eig(structure.stiffness.as_ref(), structure.mass.as_ref())
            .expect("modes");
    let phi = Mat::from_fn(n, n, |i, j| c64::new(phi[(i, j)], 0.0));
    let mut g = c.benchmark_group("fixed_points");
    g.bench_function("nrel-5mw-rated: one sample by QZ", |b| {
        b.iter(|| {
            linalg::generalized_eigenvalues_complex(lhs.as_ref(), k.as_ref()).map(|v| v.len())
        })
    });
    g.bench_function("nrel-5mw-rated: one sample in the natural modes", |b| {
        b.iter(|| {
            let a = Mat::from_fn(n, n, |i, j| f[(i, j)] / (omega * omega));
            let modal = phi.transpose() * &a * &phi;
            let m = Mat::from_fn(n, n, |i, j| {
                let identity = if i == j { 1.0 } else { 0.0 };
                (modal[(i, j)] + c64::new(identity, 0.0)) / omega2[i]
            });
            linalg::eigenvalues_complex(m.as_ref()).map(|v| v.len())
        })
    });
    g.finish();
}

criterion_group!(benches, whole, one_sample);
criterion_main!(benches);
