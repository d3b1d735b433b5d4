//! Diagonal balancing of a non-symmetric matrix before its eigensolve.

use super::{all_finite, norm2_fast, Scalar};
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
    for _ in 0..MAX_SWEEPS {
        let mut changed = false;
        for i in 0..n {
            let col = (0..n).filter(|&j| j != i).map(|j| a[(j, i)]);
            let row = (0..n).filter(|&j| j != i).map(|j| a[(i, j)]);
            let mut c = norm2_fast(col);
            let mut r = norm2_fast(row);
            let mut ca = (0..n).map(|j| a[(j, i)].modulus()).fold(0.0, f64::max);
            let mut ra = (0..n).map(|j| a[(i, j)].modulus()).fold(0.0, f64::max);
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
            for j in 0..n {
                a[(i, j)] = a[(i, j)].scaled(1.0 / f);
            }
            for j in 0..n {
                a[(j, i)] = a[(j, i)].scaled(f);
            }
        }
        if !changed {
            break;
        }
    }
    scale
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
