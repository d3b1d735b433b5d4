//! The k method's pencil two ways: `generalized_eig_complex(A, B)` (QZ) against
//! `eig_complex(solve_complex(B, A))` (B⁻¹A, then QR), on random complex
//! pencils with a well-conditioned B, at the sizes the k method meets.

use aeroflutter::linalg::{eig_complex, generalized_eig_complex, solve_complex};
use criterion::{black_box, criterion_group, criterion_main, BenchmarkId, Criterion};
use faer::{c64, Mat};
use std::time::Duration;

fn pencil(n: usize, seed: u64) -> (Mat<c64>, Mat<c64>) {
    let mut s = seed;
    let mut next = move || {
        s ^= s >> 12;
        s ^= s << 25;
        s ^= s >> 27;
        (s.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    };
    let a = Mat::<c64>::from_fn(n, n, |_, _| c64::new(next(), next()));
    let shift = 2.0 * (n as f64).sqrt();
    let b = Mat::<c64>::from_fn(n, n, |i, j| {
        c64::new(next() + if i == j { shift } else { 0.0 }, next())
    });
    (a, b)
}

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("k_pencil");
    group
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2));
    for n in [12usize, 16, 24] {
        let (a, b) = pencil(n, 7 + n as u64);
        group.bench_with_input(
            BenchmarkId::new("generalized_eig_complex", n),
            &n,
            |bn, _| {
                bn.iter(|| generalized_eig_complex(black_box(a.as_ref()), black_box(b.as_ref())))
            },
        );
        group.bench_with_input(
            BenchmarkId::new("solve_complex+eig_complex", n),
            &n,
            |bn, _| {
                bn.iter(|| {
                    let p = solve_complex(black_box(b.as_ref()), black_box(a.as_ref())).unwrap();
                    eig_complex(p.as_ref())
                })
            },
        );
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
