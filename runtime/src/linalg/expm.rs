//! The matrix exponential e^A of a real matrix by scaling and squaring with
//! Padé approximants (Al-Mohy and Higham, "A new scaling and squaring
//! algorithm for the matrix exponential", SIAM J. Matrix Anal. Appl. 31,
//! 2009, Algorithm 5.1): the degree m ∈ {3, 5, 7, 9, 13} and the squarings s
//! are chosen from the norms of A's powers, d_k = ‖A^k‖₁^{1/k}, so that the
//! [m/m] approximant of 2^−s A meets unit round-off in the backward-error
//! bound (a small step needs a low degree and no squaring, and a non-normal
//! A whose ‖A‖₁ overstates its powers is not over-scaled), and the result
//! is squared s times. faer has no expm.

use super::{square_finite, LinalgError};
use faer::{Mat, MatRef};

/// The [m/m] Padé coefficients b₀..b_m of e^x (Higham, SIAM J. Matrix Anal.
/// Appl. 26, 2005, section 2) for m = 3, 5, 7, 9, with θ_m of Al-Mohy and
/// Higham 2009, Table 3.1: the largest α_p(2^−s A) for which [m/m] meets
/// unit round-off.
const PADE_3: [f64; 4] = [120.0, 60.0, 12.0, 1.0];
const PADE_5: [f64; 6] = [30_240.0, 15_120.0, 3_360.0, 420.0, 30.0, 1.0];
const PADE_7: [f64; 8] = [
    17_297_280.0,
    8_648_640.0,
    1_995_840.0,
    277_200.0,
    25_200.0,
    1_512.0,
    56.0,
    1.0,
];
const PADE_9: [f64; 10] = [
    17_643_225_600.0,
    8_821_612_800.0,
    2_075_673_600.0,
    302_702_400.0,
    30_270_240.0,
    2_162_160.0,
    110_880.0,
    3_960.0,
    90.0,
    1.0,
];
const LOW_DEGREES: [(&[f64], f64); 4] = [
    (&PADE_3, 1.495_585_217_958_292e-2),
    (&PADE_5, 2.539_398_330_063_23e-1),
    (&PADE_7, 9.504_178_996_162_932e-1),
    (&PADE_9, 2.097_847_961_257_068),
];

/// The [13/13] Padé coefficients b₀..b₁₃ (Higham 2005, section 2).
const PADE_13: [f64; 14] = [
    64_764_752_532_480_000.0,
    32_382_376_266_240_000.0,
    7_771_770_303_897_600.0,
    1_187_353_796_428_800.0,
    129_060_195_264_000.0,
    10_559_470_521_600.0,
    670_442_572_800.0,
    33_522_128_640.0,
    1_323_241_920.0,
    40_840_800.0,
    960_960.0,
    16_380.0,
    182.0,
    1.0,
];

/// θ₁₃ (Al-Mohy and Higham 2009, Table 3.1).
const THETA_13: f64 = 5.371_920_351_148_152;

/// Unit round-off u = 2⁻⁵³.
const UNIT_ROUNDOFF: f64 = 1.110_223_024_625_156_5e-16;

/// The 1-norm (largest absolute column sum).
fn norm1(a: MatRef<'_, f64>) -> f64 {
    (0..a.ncols())
        .map(|j| (0..a.nrows()).map(|i| a[(i, j)].abs()).sum::<f64>())
        .fold(0.0, f64::max)
}

/// B y (or Bᵀ y) for B = the product of `factors`, applied right to left.
fn apply(factors: &[&Mat<f64>], y: Mat<f64>, transpose: bool) -> Mat<f64> {
    if transpose {
        factors.iter().fold(y, |y, f| f.transpose() * &y)
    } else {
        factors.iter().rev().fold(y, |y, f| *f * &y)
    }
}

/// ‖B‖₁ of the product B of `factors`, estimated without forming it by
/// Hager's method (Higham, *Accuracy and Stability of Numerical
/// Algorithms*, 2002, Algorithm 15.4): a lower bound, usually exact.
fn norm1_estimate(factors: &[&Mat<f64>]) -> f64 {
    let n = factors.first().map_or(0, |f| f.nrows());
    if n == 0 {
        return 0.0;
    }
    let mut x = Mat::<f64>::from_fn(n, 1, |_, _| 1.0 / n as f64);
    let mut estimate = 0.0_f64;
    for _ in 0..5 {
        let y = apply(factors, x.clone(), false);
        estimate = estimate.max(norm1(y.as_ref()));
        let signs = Mat::<f64>::from_fn(n, 1, |i, _| if y[(i, 0)] < 0.0 { -1.0 } else { 1.0 });
        let z = apply(factors, signs, true);
        let zx: f64 = (0..n).map(|i| z[(i, 0)] * x[(i, 0)]).sum();
        let (j, big) = (0..n).fold((0, 0.0_f64), |(k, m), i| {
            let v = z[(i, 0)].abs();
            if v > m {
                (i, v)
            } else {
                (k, m)
            }
        });
        if big <= zx {
            break;
        }
        x = Mat::<f64>::zeros(n, 1);
        x[(j, 0)] = 1.0;
    }
    estimate
}

/// ℓ(A, m) of Al-Mohy and Higham 2009, eq. (5.1): the squarings to add so
/// that the truncation term c_{2m+1}‖|A|^{2m+1}‖₁/‖A‖₁ is below u, with
/// c_{2m+1} = (m!)²/((2m)!(2m+1)!). ‖|A|^k‖₁ of a non-negative matrix is
/// the largest entry of (|A|ᵀ)^k 1, exact by k products with a vector.
fn extra_squarings(a: &Mat<f64>, scale: f64, m: usize) -> i32 {
    let n = a.nrows();
    let norm = scale * norm1(a.as_ref());
    if norm == 0.0 {
        return 0;
    }
    // |A|ᵀᵏ 1 (its largest entry is ‖|A|ᵏ‖₁), renormalised at each product
    // (its log kept) against overflow.
    let absolute = Mat::<f64>::from_fn(n, n, |i, j| scale * a[(i, j)].abs());
    let mut column = Mat::<f64>::from_fn(n, 1, |_, _| 1.0);
    let mut log2_power = 0.0;
    for _ in 0..(2 * m + 1) {
        column = absolute.transpose() * &column;
        let big = (0..n).map(|i| column[(i, 0)]).fold(0.0, f64::max);
        if !(big > 0.0 && big.is_finite()) {
            return 0;
        }
        log2_power += big.log2();
        column = Mat::from_fn(n, 1, |i, _| column[(i, 0)] / big);
    }
    let log2_c = (1..=m).map(|k| 2.0 * (k as f64).log2()).sum::<f64>()
        - (1..=2 * m + 1).map(|k| (k as f64).log2()).sum::<f64>()
        - (1..=2 * m).map(|k| (k as f64).log2()).sum::<f64>();
    let log2_alpha = log2_c + log2_power - norm.log2();
    ((log2_alpha - UNIT_ROUNDOFF.log2()) / (2 * m) as f64)
        .ceil()
        .clamp(0.0, 64.0) as i32
}

/// Σ cᵢ Xᵢ over matrices of one shape, plus d·I.
fn combine(terms: &[(f64, &Mat<f64>)], identity: f64, n: usize) -> Mat<f64> {
    let mut out = Mat::<f64>::zeros(n, n);
    for j in 0..n {
        let column = out.col_as_slice_mut(j);
        for (c, x) in terms {
            for (o, v) in column.iter_mut().zip(x.col_as_slice(j)) {
                *o += c * v;
            }
        }
        column[j] += identity;
    }
    out
}

/// U and V of the [m/m] approximant for m ≤ 9 (Higham 2005, eq. 2.8):
/// U = A Σ_{k odd} b_k A^{k−1}, V = Σ_{k even} b_k A^k, from the even
/// powers `even` = [A², A⁴, …] of A.
fn low_degree(a: &Mat<f64>, even: &[Mat<f64>], b: &[f64]) -> (Mat<f64>, Mat<f64>) {
    let n = a.nrows();
    let m = b.len() - 1;
    let odd: Vec<(f64, &Mat<f64>)> = (1..=m / 2).map(|k| (b[2 * k + 1], &even[k - 1])).collect();
    let u = a * combine(&odd, b[1], n);
    let evens: Vec<(f64, &Mat<f64>)> = (1..=m / 2).map(|k| (b[2 * k], &even[k - 1])).collect();
    (u, combine(&evens, b[0], n))
}

/// U and V of the [13/13] approximant (Higham 2005, eq. 2.9), from A², A⁴,
/// A⁶.
fn degree_13(a: &Mat<f64>, a2: &Mat<f64>, a4: &Mat<f64>, a6: &Mat<f64>) -> (Mat<f64>, Mat<f64>) {
    let n = a.nrows();
    let b = &PADE_13;
    let inner_u = combine(&[(b[13], a6), (b[11], a4), (b[9], a2)], 0.0, n);
    let outer_u = combine(&[(b[7], a6), (b[5], a4), (b[3], a2)], b[1], n);
    let u = a * (a6 * &inner_u + &outer_u);
    let inner_v = combine(&[(b[12], a6), (b[10], a4), (b[8], a2)], 0.0, n);
    let outer_v = combine(&[(b[6], a6), (b[4], a4), (b[2], a2)], b[0], n);
    (u, a6 * &inner_v + &outer_v)
}

/// e^A for a square real matrix (Al-Mohy and Higham 2009, Algorithm 5.1):
/// the lowest degree m ≤ 9 with η ≤ θ_m and ℓ(A, m) = 0 (η = max(d₄, d₆)
/// for m = 3, 5 and max(d₆, d₈) for m = 7, 9), without squaring; else
/// m = 13 with s = ⌈log₂(η/θ₁₃)⌉ + ℓ(2^−s A, 13) squarings,
/// η = min(max(d₆, d₈), max(d₈, d₁₀)). d₆ (for m ≤ 5), d₈ and d₁₀ are
/// estimates, the others exact.
pub fn expm(a: MatRef<'_, f64>) -> Result<Mat<f64>, LinalgError> {
    let n = square_finite(a)?;
    let a = a.to_owned();
    let root = |x: f64, k: i32| x.powf(1.0 / k as f64);
    let [(b3, theta3), (b5, theta5), (b7, theta7), (b9, theta9)] = LOW_DEGREES;
    let a2 = &a * &a;
    let a4 = &a2 * &a2;
    if !super::all_finite(a4.as_ref()) {
        // A's powers overflow: scale A by ‖A‖₁ first (Higham 2005).
        let squarings = (norm1(a.as_ref()) / THETA_13).log2().ceil().max(1.0) as i32;
        let f = 2.0_f64.powi(-squarings);
        let mut r = expm(Mat::from_fn(n, n, |i, j| f * a[(i, j)]).as_ref())?;
        for _ in 0..squarings {
            r = &r * &r;
        }
        return finite(r);
    }
    let eta = root(norm1(a4.as_ref()), 4).max(root(norm1_estimate(&[&a2, &a4]), 6));
    if eta <= theta3 && extra_squarings(&a, 1.0, 3) == 0 {
        let (u, v) = low_degree(&a, &[a2], b3);
        return pade_quotient(&u, &v, 0);
    }
    if eta <= theta5 && extra_squarings(&a, 1.0, 5) == 0 {
        let (u, v) = low_degree(&a, &[a2, a4], b5);
        return pade_quotient(&u, &v, 0);
    }
    let a6 = &a2 * &a4;
    let d6 = root(norm1(a6.as_ref()), 6);
    let d8 = root(norm1_estimate(&[&a4, &a4]), 8);
    let eta = d6.max(d8);
    if eta <= theta7 && extra_squarings(&a, 1.0, 7) == 0 {
        let (u, v) = low_degree(&a, &[a2, a4, a6], b7);
        return pade_quotient(&u, &v, 0);
    }
    if eta <= theta9 && extra_squarings(&a, 1.0, 9) == 0 {
        let a8 = &a4 * &a4;
        let (u, v) = low_degree(&a, &[a2, a4, a6, a8], b9);
        return pade_quotient(&u, &v, 0);
    }
    let d10 = root(norm1_estimate(&[&a4, &a6]), 10);
    let eta = eta.min(d8.max(d10));
    let mut squarings = if eta > THETA_13 {
        (eta / THETA_13).log2().ceil() as i32
    } else {
        0
    };
    squarings += extra_squarings(&a, 2.0_f64.powi(-squarings), 13);
    let scaled = |x: &Mat<f64>, k: i32| {
        let f = 2.0_f64.powi(-k * squarings);
        Mat::from_fn(n, n, |i, j| f * x[(i, j)])
    };
    let (u, v) = degree_13(
        &scaled(&a, 1),
        &scaled(&a2, 2),
        &scaled(&a4, 4),
        &scaled(&a6, 6),
    );
    pade_quotient(&u, &v, squarings)
}

/// r = (V − U)⁻¹(V + U), squared `squarings` times.
fn pade_quotient(u: &Mat<f64>, v: &Mat<f64>, squarings: i32) -> Result<Mat<f64>, LinalgError> {
    let n = u.nrows();
    let minus = combine(&[(1.0, v), (-1.0, u)], 0.0, n);
    let plus = combine(&[(1.0, v), (1.0, u)], 0.0, n);
    let mut r = super::solve_real(minus.as_ref(), plus.as_ref())?;
    for _ in 0..squarings {
        r = &r * &r;
    }
    finite(r)
}

/// r, or an error if it overflowed.
fn finite(r: Mat<f64>) -> Result<Mat<f64>, LinalgError> {
    if super::all_finite(r.as_ref()) {
        Ok(r)
    } else {
        Err(LinalgError::NonFinite)
    }
}
#[cfg(test)]
mod tests {
    use super::*;

    fn worst(a: &Mat<f64>, b: &[[f64; 2]; 2]) -> f64 {
        let mut w = 0.0_f64;
        for i in 0..2 {
            for j in 0..2 {
                w = w.max((a[(i, j)] - b[i][j]).abs());
            }
        }
        w
    }

    /// The closed forms of two 2×2 exponentials: a rotation
    /// e^{[0 ω; −ω 0]} = [cos ω, sin ω; −sin ω, cos ω] (ω from 10⁻³, degree
    /// 3, to 200, degree 13 with 6 squarings) and an upper triangle with distinct eigenvalues,
    /// e^{[λ₁ 1; 0 λ₂]} = [e^λ₁, (e^λ₁ − e^λ₂)/(λ₁ − λ₂); 0, e^λ₂]; within
    /// 1e-12 of the largest entry.
    #[test]
    fn closed_forms() {
        for w in [1e-3, 0.1, 0.5, 1.0, 1.8, 5.0, 37.0, 200.0] {
            let a = Mat::from_fn(2, 2, |i, j| match (i, j) {
                (0, 1) => w,
                (1, 0) => -w,
                _ => 0.0,
            });
            let e = expm(a.as_ref()).unwrap();
            let (s, c) = f64::sin_cos(w);
            let err = worst(&e, &[[c, s], [-s, c]]);
            assert!(err < 1e-12, "ω = {w}: {err:.2e}");
        }
        for (l1, l2) in [(-0.3, 0.2), (-20.0, -3.0), (1.5, -40.0)] {
            let a = Mat::from_fn(2, 2, |i, j| match (i, j) {
                (0, 0) => l1,
                (0, 1) => 1.0,
                (1, 1) => l2,
                _ => 0.0,
            });
            let e = expm(a.as_ref()).unwrap();
            let (e1, e2) = (f64::exp(l1), f64::exp(l2));
            let want = [[e1, (e1 - e2) / (l1 - l2)], [0.0, e2]];
            let big = e1.max(e2);
            let err = worst(&e, &want) / big;
            assert!(err < 1e-12, "λ = ({l1}, {l2}): {err:.2e}");
        }
    }

    /// Bad input is an error, not a panic.
    #[test]
    fn refuses_non_finite_and_non_square() {
        let a = Mat::from_fn(2, 2, |_, _| f64::NAN);
        assert_eq!(expm(a.as_ref()).unwrap_err(), LinalgError::NonFinite);
        let b = Mat::<f64>::zeros(2, 3);
        assert_eq!(expm(b.as_ref()).unwrap_err(), LinalgError::Dimension);
    }
}
