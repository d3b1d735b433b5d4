//! Linear systems by LU with partial pivoting, after an exact equilibration.

use super::{all_finite, pow2_near, LinalgError, Scalar};
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::lu::partial_pivoting::factor::{lu_in_place, lu_in_place_scratch};
use faer::linalg::lu::partial_pivoting::solve::{solve_in_place, solve_in_place_scratch};
use faer::{c64, Mat, MatRef, Par};

fn solve_generic<T: Scalar>(a: MatRef<'_, T>, b: MatRef<'_, T>) -> Result<Mat<T>, LinalgError> {
    let n = a.nrows();
    if a.ncols() != n || b.nrows() != n {
        return Err(LinalgError::Dimension);
    }
    if !all_finite(a) || !all_finite(b) {
        return Err(LinalgError::NonFinite);
    }
    let k = b.ncols();
    if n == 0 {
        return Ok(b.to_owned());
    }
    let mut row = vec![1.0; n];
    for (i, r) in row.iter_mut().enumerate() {
        let big = (0..n).map(|j| a[(i, j)].modulus()).fold(0.0, f64::max);
        if big == 0.0 {
            return Err(LinalgError::Singular);
        }
        *r = pow2_near(1.0 / big);
    }
    let mut col = vec![1.0; n];
    for (j, c) in col.iter_mut().enumerate() {
        let big = (0..n)
            .map(|i| a[(i, j)].modulus() * row[i])
            .fold(0.0, f64::max);
        if big == 0.0 {
            return Err(LinalgError::Singular);
        }
        *c = pow2_near(1.0 / big);
    }
    let mut lu = Mat::<T>::from_fn(n, n, |i, j| a[(i, j)].scaled(row[i] * col[j]));
    let mut perm = vec![0usize; n];
    let mut perm_inv = vec![0usize; n];
    let mut mem = MemBuffer::new(lu_in_place_scratch::<usize, T>(
        n,
        n,
        Par::Seq,
        Default::default(),
    ));
    let (_, p) = lu_in_place(
        lu.as_mut(),
        &mut perm,
        &mut perm_inv,
        Par::Seq,
        MemStack::new(&mut mem),
        Default::default(),
    );
    let tiny = n as f64 * f64::EPSILON;
    if (0..n).any(|i| {
        let p = lu[(i, i)].modulus();
        p.is_nan() || p <= tiny
    }) {
        return Err(LinalgError::Singular);
    }
    let mut x = Mat::<T>::from_fn(n, k, |i, j| b[(i, j)].scaled(row[i]));
    let mut mem = MemBuffer::new(solve_in_place_scratch::<usize, T>(n, k, Par::Seq));
    solve_in_place(
        lu.as_ref(),
        lu.as_ref(),
        p,
        x.as_mut(),
        Par::Seq,
        MemStack::new(&mut mem),
    );
    for j in 0..k {
        for (i, &c) in col.iter().enumerate() {
            x[(i, j)] = x[(i, j)].scaled(c);
        }
    }
    if !all_finite(x.as_ref()) {
        return Err(LinalgError::NonFinite);
    }
    Ok(x)
}

/// Solves the real system `A X = B` by LU with partial pivoting.
///
/// Rows and then columns of `A` are first equilibrated by powers of two
/// (exact), so that the singularity test — a pivot of modulus ≤ n·ε, against
/// entries whose largest in every row and column is within √2 of one — does
/// not depend on the units of the unknowns or of the equations.
pub fn solve_real(a: MatRef<'_, f64>, b: MatRef<'_, f64>) -> Result<Mat<f64>, LinalgError> {
    solve_generic(a, b)
}

/// Solves the complex system `A X = B` by LU with partial pivoting, with the
/// equilibration and singularity test of [`solve_real`].
pub fn solve_complex(a: MatRef<'_, c64>, b: MatRef<'_, c64>) -> Result<Mat<c64>, LinalgError> {
    solve_generic(a, b)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::test_util::*;

    #[test]
    fn singular_systems_are_rejected() {
        let a = Mat::<f64>::from_fn(3, 3, |i, j| (i * 3 + j) as f64 + 1.0);
        let b = Mat::<f64>::ones(3, 2);
        assert_eq!(
            solve_real(a.as_ref(), b.as_ref()).unwrap_err(),
            LinalgError::Singular
        );
        let fractions = Mat::<f64>::from_fn(2, 2, |i, j| [[0.1, 0.3], [0.2, 0.6]][i][j]);
        assert_eq!(
            solve_real(fractions.as_ref(), Mat::<f64>::ones(2, 1).as_ref()).unwrap_err(),
            LinalgError::Singular
        );
        let zero_row = Mat::<c64>::from_fn(2, 2, |i, _| c(i as f64, 1.0));
        let bc = Mat::<c64>::ones(2, 1);
        let mut zr = zero_row.clone();
        zr[(0, 0)] = c(0.0, 0.0);
        zr[(0, 1)] = c(0.0, 0.0);
        assert_eq!(
            solve_complex(zr.as_ref(), bc.as_ref()).unwrap_err(),
            LinalgError::Singular
        );
        let rank1 = Mat::<c64>::from_fn(3, 3, |i, j| {
            c(1.0 + i as f64, 0.5) * c(2.0 - j as f64, 1.0 + j as f64)
        });
        assert_eq!(
            solve_complex(rank1.as_ref(), Mat::<c64>::ones(3, 1).as_ref()).unwrap_err(),
            LinalgError::Singular
        );
        assert_eq!(
            solve_real(
                Mat::<f64>::zeros(2, 2).as_ref(),
                Mat::<f64>::ones(2, 1).as_ref()
            )
            .unwrap_err(),
            LinalgError::Singular
        );
    }

    #[test]
    fn solves_well_and_badly_scaled_systems() {
        let mut rng = Rng(5);
        let n = 30;
        let a = Mat::<c64>::from_fn(n, n, |_, _| c(rng.next(), rng.next()));
        let x = Mat::<c64>::from_fn(n, 3, |_, _| c(rng.next(), rng.next()));
        let b = mul(a.as_ref(), x.as_ref());
        let got = solve_complex(a.as_ref(), b.as_ref()).unwrap();
        let err = fro((&got - &x).as_ref()) / fro(x.as_ref());
        assert!(err < 1e-12, "{err}");
        let ar = Mat::<f64>::from_fn(n, n, |_, _| rng.next());
        let y = Mat::<f64>::from_fn(n, 1, |_, _| rng.next());
        let c0 = mul(ar.as_ref(), y.as_ref());
        let r: Vec<f64> = (0..n).map(|i| 2f64.powi(5 * i as i32 - 70)).collect();
        let s: Vec<f64> = (0..n).map(|j| 2f64.powi(60 - 4 * j as i32)).collect();
        let scaled = Mat::<f64>::from_fn(n, n, |i, j| r[i] * ar[(i, j)] * s[j]);
        let rb = Mat::<f64>::from_fn(n, 1, |i, _| r[i] * c0[(i, 0)]);
        let got = solve_real(scaled.as_ref(), rb.as_ref()).unwrap();
        let err = (0..n)
            .map(|j| (got[(j, 0)] * s[j] - y[(j, 0)]).abs())
            .fold(0.0, f64::max);
        eprintln!("solve with rows and columns scaled by 2^-70..2^75: worst error {err:.1e}");
        assert!(err < 1e-12, "{err}");
        let tiny = Mat::<f64>::from_fn(2, 2, |i, j| if i == j { [1.0, 1e-200][i] } else { 0.0 });
        let got = solve_real(tiny.as_ref(), Mat::<f64>::ones(2, 1).as_ref()).unwrap();
        assert_eq!(got[(1, 0)], 1e200);
        let empty = solve_real(
            Mat::<f64>::zeros(0, 0).as_ref(),
            Mat::<f64>::zeros(0, 2).as_ref(),
        )
        .unwrap();
        assert_eq!(empty.shape(), (0, 2));
        let overflow = solve_real(
            tiny.as_ref(),
            Mat::<f64>::from_fn(2, 1, |_, _| 1e200).as_ref(),
        );
        assert_eq!(overflow.unwrap_err(), LinalgError::NonFinite);
    }
}
