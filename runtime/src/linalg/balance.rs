//! Diagonal balancing of a non-symmetric matrix before its eigensolve.

use super::{all_finite, norm2, Scalar, SAFE_SUM_OF_SQUARES};
use faer::Mat;

/// Balances a square matrix in place: `A ← D⁻¹ A D` with `D` diagonal, made of
/// powers of two (so exact), chosen as LAPACK's `gebal` (scaling only, no
/// permutation) to equalise the 2-norms of each row and column off the
/// diagonal.
///
/// Returns the diagonal of `D`. An eigenvector `y` of the balanced matrix is
/// `x = D y` for the original one. Eigenvalues are unchanged in exact
/// arithmetic, but the QR iteration's backward error is relative to the norm
/// of the matrix it works on, so shrinking that norm shrinks the eigenvalue
/// error of badly scaled matrices by orders of magnitude. A non-square matrix
/// is left alone (empty result); a non-finite one is left alone (all ones).
pub fn balance<T: Scalar>(a: &mut Mat<T>) -> Vec<f64> {
    const RADIX: f64 = 2.0;
    const FACTOR: f64 = 0.95;
    const MAX_SWEEPS: usize = 1000;
    let n = a.nrows();
    if n != a.ncols() {
        return Vec::new();
    }
    let mut scale = vec![1.0; n];
    if !all_finite(a.as_ref()) {
        return scale;
    }
    let sfmin1 = f64::MIN_POSITIVE / f64::EPSILON;
    let sfmax1 = 1.0 / sfmin1;
    let sfmin2 = sfmin1 * RADIX;
    let sfmax2 = 1.0 / sfmin2;
    // The transpose, kept equal to Aᵀ, gives the rows as contiguous columns.
    let mut t = a.transpose().to_owned();
    for _ in 0..MAX_SWEEPS {
        let mut changed = false;
        for i in 0..n {
            let (mut c, mut ca) = norms(a.col_as_slice(i), i);
            let (mut r, mut ra) = norms(t.col_as_slice(i), i);
            if c == 0.0 || r == 0.0 {
                continue;
            }
            let s = c + r;
            let mut f: f64 = 1.0;
            let mut g = r / RADIX;
            while c < g && f.max(c).max(ca) < sfmax2 && r.min(g).min(ra) > sfmin2 {
                f *= RADIX;
                c *= RADIX;
                ca *= RADIX;
                r /= RADIX;
                g /= RADIX;
                ra /= RADIX;
            }
            g = c / RADIX;
            while g >= r && r.max(ra) < sfmax2 && f.min(c).min(g).min(ca) > sfmin2 {
                f /= RADIX;
                c /= RADIX;
                g /= RADIX;
                ca /= RADIX;
                r *= RADIX;
                ra *= RADIX;
            }
            if c + r >= FACTOR * s {
                continue;
            }
            if f < 1.0 && scale[i] < 1.0 && f * scale[i] <= sfmin1 {
                continue;
            }
            if f > 1.0 && scale[i] > 1.0 && scale[i] >= sfmax1 / f {
                continue;
            }
            scale[i] *= f;
            changed = true;
            // Row i, then column i (the diagonal entry both ways), in A and
            // in its transpose alike.
            for j in 0..n {
                a[(i, j)] = a[(i, j)].scaled(1.0 / f);
            }
            for v in t.col_as_slice_mut(i) {
                *v = v.scaled(1.0 / f);
            }
            for v in a.col_as_slice_mut(i) {
                *v = v.scaled(f);
            }
            for j in 0..n {
                t[(i, j)] = t[(i, j)].scaled(f);
            }
        }
        if !changed {
            break;
        }
    }
    scale
}

/// The 2-norm of `x` without entry `skip`, and the largest modulus of all,
/// in one pass (the norm rescaled by [`norm2`] where the plain sum of
/// squares is unsafe).
fn norms<T: Scalar>(x: &[T], skip: usize) -> (f64, f64) {
    let (sum_a, big_a) = sum_and_max(&x[..skip]);
    let (sum_b, big_b) = sum_and_max(&x[skip + 1..]);
    let sum = sum_a + sum_b;
    let big = big_a.max(big_b).max(x[skip].modulus());
    let norm = if sum.is_finite() && sum > SAFE_SUM_OF_SQUARES {
        sum.sqrt()
    } else {
        let others = x.iter().enumerate().filter(|&(j, _)| j != skip);
        norm2(others.map(|(_, v)| v.modulus()))
    };
    (norm, big)
}

/// Σ|xⱼ|² and max |xⱼ| of finite entries, four lanes at a time.
fn sum_and_max<T: Scalar>(x: &[T]) -> (f64, f64) {
    let mut sum = [0.0; 4];
    let mut big = [0.0_f64; 4];
    let mut chunks = x.chunks_exact(4);
    for c in &mut chunks {
        for k in 0..4 {
            let m = c[k].modulus();
            sum[k] += c[k].abs2();
            if m > big[k] {
                big[k] = m;
            }
        }
    }
    for (k, v) in chunks.remainder().iter().enumerate() {
        let m = v.modulus();
        sum[k] += v.abs2();
        if m > big[k] {
            big[k] = m;
        }
    }
    (
        (sum[0] + sum[1]) + (sum[2] + sum[3]),
        big[0].max(big[1]).max(big[2].max(big[3])),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::test_util::*;

    #[test]
    fn balance_is_an_exact_power_of_two_similarity() {
        let mut rng = Rng(3);
        let (a, _) = known_real(&mut rng);
        let a = badly_scaled(a.as_ref());
        let mut b = a.clone();
        let d = balance(&mut b);
        for (i, &di) in d.iter().enumerate() {
            assert_eq!(di, 2f64.powi(di.log2() as i32));
            for (j, &dj) in d.iter().enumerate() {
                assert_eq!(b[(i, j)], a[(i, j)] * dj / di);
            }
        }
        let before = fro(a.as_ref());
        let after = fro(b.as_ref());
        assert!(after < 1e-5 * before, "{before} -> {after}");
        let mut rect = Mat::<f64>::zeros(2, 3);
        assert!(balance(&mut rect).is_empty());
    }
}
