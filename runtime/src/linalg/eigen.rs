//! Eigenvalues and right eigenvectors of non-symmetric matrices.

use super::{
    all_finite, balance, norm2, norm2_fast, square_finite, Eigen, LinalgError, Scalar,
    EIG_RESIDUAL_TOL,
};
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::evd::{evd_cplx, evd_real, evd_scratch, ComputeEigenvectors};
use faer::{c64, Mat, MatMut, MatRef, Par};

/// Checks the eigenpairs of the balanced matrix `b` and maps the vectors back.
fn finish_eigen(
    b: MatRef<'_, c64>,
    values: Vec<c64>,
    y: Mat<c64>,
    scale: &[f64],
) -> Result<Eigen, LinalgError> {
    let n = b.nrows();
    if !values.iter().all(|v| v.finite()) || !all_finite(y.as_ref()) {
        return Err(LinalgError::NonFinite);
    }
    let by = b * y.as_ref();
    let b_norm = norm2((0..n).flat_map(|j| (0..n).map(move |i| b[(i, j)].modulus())));
    // A norm that overflows (entries near f64::MAX) makes the residual test
    // vacuous: no result rather than an unchecked one.
    if !b_norm.is_finite() {
        return Err(LinalgError::NonFinite);
    }
    let mut x = Mat::<c64>::zeros(n, n);
    for j in 0..n {
        let lambda = values[j];
        let y_norm = norm2((0..n).map(|i| y[(i, j)].modulus()));
        let res = norm2((0..n).map(|i| (by[(i, j)] - lambda * y[(i, j)]).modulus()));
        if y_norm == 0.0 || res.is_nan() || res > EIG_RESIDUAL_TOL * b_norm * y_norm {
            return Err(LinalgError::NoConvergence);
        }
        normalize_column(y.as_ref(), j, scale, &mut x)?;
    }
    if !all_finite(x.as_ref()) {
        return Err(LinalgError::NonFinite);
    }
    Ok(Eigen { values, vectors: x })
}

/// Column `j` of `x` ← `D y_j` (`D = diag(scale)`), of unit 2-norm, with its
/// largest entry real and positive.
pub(super) fn normalize_column(
    y: MatRef<'_, c64>,
    j: usize,
    scale: &[f64],
    x: &mut Mat<c64>,
) -> Result<(), LinalgError> {
    let n = y.nrows();
    // Compared squared (no hypot per entry) unless that over- or underflows.
    let (big, at) = match largest(n, |i| y[(i, j)].abs2() * (scale[i] * scale[i])) {
        Ok((big2, at)) if big2 > SAFE_SQUARE => (big2.sqrt(), at),
        _ => largest(n, |i| y[(i, j)].modulus() * scale[i])?,
    };
    for i in 0..n {
        x[(i, j)] = y[(i, j)].scaled(scale[i] / big);
    }
    let pivot = x[(at, j)];
    let phase = pivot.conj().scaled(1.0 / pivot.modulus());
    let norm = norm2_fast((0..n).map(|i| x[(i, j)]));
    for i in 0..n {
        x[(i, j)] = (x[(i, j)] * phase).scaled(1.0 / norm);
    }
    Ok(())
}

/// A checked square, finite copy of `a` to decompose, balanced if asked, with
/// its size and the balancing scale (ones when not balanced).
fn prepared<T: Scalar>(
    a: MatRef<'_, T>,
    balanced: bool,
) -> Result<(usize, Mat<T>, Vec<f64>), LinalgError> {
    let n = square_finite(a)?;
    let mut b = a.to_owned();
    let scale = if balanced {
        balance(&mut b)
    } else {
        vec![1.0; n]
    };
    Ok((n, b, scale))
}

/// Eigenvalues and right eigenvectors of a real non-symmetric matrix
/// (balanced first, see [`balance`]). Complex eigenvalues come in conjugate
/// pairs, adjacent, with conjugate eigenvectors.
pub fn eig_real(a: MatRef<'_, f64>) -> Result<Eigen, LinalgError> {
    count_solve();
    eig_real_impl(a, true)
}

thread_local! {
    /// Dense eigen solves of [`eig_real`] and [`eig_complex`] on this thread.
    static SOLVES: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
}

fn count_solve() {
    SOLVES.with(|s| s.set(s.get() + 1));
}

/// The dense eigen solves ([`eig_real`], [`eig_complex`]) this thread has
/// made so far: what a direct flutter solve spends is the difference
/// around it (`design`).
pub fn eigen_solves() -> usize {
    SOLVES.with(std::cell::Cell::get)
}

fn eig_real_impl(a: MatRef<'_, f64>, balanced: bool) -> Result<Eigen, LinalgError> {
    let (n, b, scale) = prepared(a, balanced)?;
    let mut s_re = faer::diag::Diag::<f64>::zeros(n);
    let mut s_im = faer::diag::Diag::<f64>::zeros(n);
    let mut u = Mat::<f64>::zeros(n, n);
    let req = evd_scratch::<f64>(
        n,
        ComputeEigenvectors::No,
        ComputeEigenvectors::Yes,
        Par::Seq,
        Default::default(),
    );
    let mut mem = MemBuffer::new(req);
    evd_real(
        b.as_ref(),
        s_re.as_mut(),
        s_im.as_mut(),
        None,
        Some(u.as_mut()),
        Par::Seq,
        MemStack::new(&mut mem),
        Default::default(),
    )
    .map_err(|_| LinalgError::NoConvergence)?;
    finish_real(b.as_ref(), &s_re, &s_im, u, &scale)
}

/// [`finish_eigen`] for a real matrix, in real arithmetic on the real Schur
/// vectors: the pair y = p ± iq of λ = α ± iβ has the residual
/// (Bp − αp + βq) ± i(Bq − βp − αq), so one real product B·U checks every
/// eigenpair (the same test as [`finish_eigen`]'s, a quarter of its work).
fn finish_real(
    b: MatRef<'_, f64>,
    s_re: &faer::diag::Diag<f64>,
    s_im: &faer::diag::Diag<f64>,
    u: Mat<f64>,
    scale: &[f64],
) -> Result<Eigen, LinalgError> {
    let n = b.nrows();
    if !(0..n).all(|j| s_re[j].is_finite() && s_im[j].is_finite()) || !all_finite(u.as_ref()) {
        return Err(LinalgError::NonFinite);
    }
    let bu = b * u.as_ref();
    let b_norm = norm2_fast((0..n).flat_map(|j| (0..n).map(move |i| b[(i, j)])));
    // A norm that overflows (entries near f64::MAX) makes the residual test
    // vacuous: no result rather than an unchecked one.
    if !b_norm.is_finite() || !all_finite(bu.as_ref()) {
        return Err(LinalgError::NonFinite);
    }
    let check = |res: f64, y_norm: f64| {
        if y_norm == 0.0 || res.is_nan() || res > EIG_RESIDUAL_TOL * b_norm * y_norm {
            Err(LinalgError::NoConvergence)
        } else {
            Ok(())
        }
    };
    let mut values = vec![c64::new(0.0, 0.0); n];
    let mut x = Mat::<c64>::zeros(n, n);
    let mut j = 0;
    while j < n {
        let (re, im) = (s_re[j], s_im[j]);
        if im == 0.0 {
            values[j] = c64::new(re, 0.0);
            let p = u.col(j);
            let y_norm = norm2_fast((0..n).map(|i| p[i]));
            let res = norm2_fast((0..n).map(|i| bu[(i, j)] - re * p[i]));
            check(res, y_norm)?;
            let (big, at) = largest(n, |i| p[i].abs() * scale[i])?;
            // Real and positive at its largest entry, of unit norm.
            let f = if p[at] < 0.0 { -1.0 / big } else { 1.0 / big };
            let norm = norm2_fast((0..n).map(|i| p[i] * scale[i] * f));
            for i in 0..n {
                x[(i, j)] = c64::new(p[i] * scale[i] * f / norm, 0.0);
            }
            j += 1;
        } else {
            if j + 1 >= n {
                return Err(LinalgError::NoConvergence);
            }
            values[j] = c64::new(re, im);
            values[j + 1] = c64::new(re, -im);
            let (p, q) = (u.col(j), u.col(j + 1));
            let y_norm = norm2_fast((0..n).flat_map(|i| [p[i], q[i]]));
            let res = norm2_fast((0..n).flat_map(|i| {
                [
                    bu[(i, j)] - re * p[i] + im * q[i],
                    bu[(i, j + 1)] - im * p[i] - re * q[i],
                ]
            }));
            check(res, y_norm)?;
            // As `normalize_column`; the conjugate column is the conjugate.
            let y = |i: usize| c64::new(p[i], q[i]);
            // Compared squared (no hypot per entry) unless that over- or
            // underflows.
            let (big, at) = match largest(n, |i| y(i).abs2() * (scale[i] * scale[i])) {
                Ok((big2, at)) if big2 > SAFE_SQUARE => (big2.sqrt(), at),
                _ => largest(n, |i| y(i).modulus() * scale[i])?,
            };
            for i in 0..n {
                x[(i, j)] = y(i).scaled(scale[i] / big);
            }
            let pivot = x[(at, j)];
            let phase = pivot.conj().scaled(1.0 / pivot.modulus());
            let norm = norm2_fast((0..n).map(|i| x[(i, j)]));
            for i in 0..n {
                let v = (x[(i, j)] * phase).scaled(1.0 / norm);
                x[(i, j)] = v;
                x[(i, j + 1)] = v.conj();
            }
            j += 2;
        }
    }
    if !all_finite(x.as_ref()) {
        return Err(LinalgError::NonFinite);
    }
    Ok(Eigen { values, vectors: x })
}

/// Squares above this lost no accuracy to underflow.
const SAFE_SQUARE: f64 = 1e-250;

/// The largest of `m(0..n)` and where it is (the first such), refused if it
/// is zero or not finite.
fn largest(n: usize, m: impl Fn(usize) -> f64) -> Result<(f64, usize), LinalgError> {
    let mut big = 0.0;
    let mut at = 0;
    for i in 0..n {
        let v = m(i);
        if v > big {
            big = v;
            at = i;
        }
    }
    if !(big > 0.0 && big.is_finite()) {
        return Err(LinalgError::NonFinite);
    }
    Ok((big, at))
}

/// Eigenvalues and right eigenvectors of a complex matrix (balanced first,
/// see [`balance`]).
pub fn eig_complex(a: MatRef<'_, c64>) -> Result<Eigen, LinalgError> {
    count_solve();
    eig_complex_impl(a, true)
}

fn eig_complex_impl(a: MatRef<'_, c64>, balanced: bool) -> Result<Eigen, LinalgError> {
    let (n, b, scale) = prepared(a, balanced)?;
    let mut u = Mat::<c64>::zeros(n, n);
    let values = complex_evd(b.as_ref(), Some(u.as_mut()))?;
    finish_eigen(b.as_ref(), values, u, &scale)
}

/// faer's complex Hessenberg QR of `b`: its eigenvalues, and its right
/// eigenvectors into `vectors` where given.
fn complex_evd(
    b: MatRef<'_, c64>,
    vectors: Option<MatMut<'_, c64>>,
) -> Result<Vec<c64>, LinalgError> {
    let n = b.nrows();
    let mut s = faer::diag::Diag::<c64>::zeros(n);
    let right = if vectors.is_some() {
        ComputeEigenvectors::Yes
    } else {
        ComputeEigenvectors::No
    };
    let req = evd_scratch::<c64>(
        n,
        ComputeEigenvectors::No,
        right,
        Par::Seq,
        Default::default(),
    );
    let mut mem = MemBuffer::new(req);
    evd_cplx(
        b,
        s.as_mut(),
        None,
        vectors,
        Par::Seq,
        MemStack::new(&mut mem),
        Default::default(),
    )
    .map_err(|_| LinalgError::NoConvergence)?;
    Ok((0..n).map(|i| s[i]).collect())
}

/// The eigenvalues alone of a complex matrix, balanced first (see
/// [`balance`]): those of [`eig_complex`] up to rounding, by the same
/// Hessenberg QR without accumulating the vectors (about a third of the
/// work). Without eigenvectors no residual checks them: a caller that needs
/// the check solves again with them.
pub fn eigenvalues_complex(a: MatRef<'_, c64>) -> Result<Vec<c64>, LinalgError> {
    let (_, b, _) = prepared(a, true)?;
    let values = complex_evd(b.as_ref(), None)?;
    if !values.iter().all(|v| v.finite()) {
        return Err(LinalgError::NonFinite);
    }
    Ok(values)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::test_util::*;

    #[test]
    fn companion_matrix_roots() {
        let roots = [
            c(1.0, 0.0),
            c(-2.0, 0.0),
            c(3.0, 0.0),
            c(0.5, 0.0),
            c(-1.0, 2.0),
            c(-1.0, -2.0),
            c(0.25, 1.5),
            c(0.25, -1.5),
        ];
        let mut coef = vec![c(1.0, 0.0)];
        for &r in &roots {
            let mut next = vec![c(0.0, 0.0); coef.len() + 1];
            for (k, &a) in coef.iter().enumerate() {
                next[k + 1] += a;
                next[k] -= a * r;
            }
            coef = next;
        }
        let n = roots.len();
        let a = Mat::<f64>::from_fn(n, n, |i, j| {
            if i == 0 {
                -coef[n - 1 - j].re
            } else if i == j + 1 {
                1.0
            } else {
                0.0
            }
        });
        let e = eig_real(a.as_ref()).unwrap();
        let err = worst_rel_error(&roots, &e.values);
        eprintln!("companion: worst relative root error {err:.2e}");
        assert!(err < 1e-12, "{err}");
        assert!(worst_residual(to_c(a.as_ref()).as_ref(), &e) < 1e-14);
    }

    #[test]
    fn balancing_recovers_badly_scaled_real() {
        let mut rng = Rng(7);
        let (a, expected) = known_real(&mut rng);
        let plain = eig_real(a.as_ref()).unwrap();
        let err_plain = worst_rel_error(&expected, &plain.values);
        let b = badly_scaled(a.as_ref());
        let bal = eig_real(b.as_ref()).unwrap();
        let unbal = eig_real_impl(b.as_ref(), false).unwrap();
        let err_bal = worst_rel_error(&expected, &bal.values);
        let err_unbal = worst_rel_error(&expected, &unbal.values);
        eprintln!(
            "real 10x10: well scaled {err_plain:.2e}; D A D^-1 balanced {err_bal:.2e}, unbalanced {err_unbal:.2e}"
        );
        assert!(err_plain < 1e-13);
        assert!(err_bal < 1e-12, "{err_bal}");
        assert!(err_unbal > 100.0 * err_bal);
        assert!(worst_residual(to_c(b.as_ref()).as_ref(), &bal) < 1e-14);
    }

    #[test]
    fn balancing_recovers_badly_scaled_complex() {
        let mut rng = Rng(11);
        let (a, expected) = known_complex(&mut rng);
        let plain = eig_complex(a.as_ref()).unwrap();
        let err_plain = worst_rel_error(&expected, &plain.values);
        let b = badly_scaled(a.as_ref());
        let bal = eig_complex(b.as_ref()).unwrap();
        let unbal = eig_complex_impl(b.as_ref(), false).unwrap();
        let err_bal = worst_rel_error(&expected, &bal.values);
        let err_unbal = worst_rel_error(&expected, &unbal.values);
        eprintln!(
            "complex 10x10: well scaled {err_plain:.2e}; D A D^-1 balanced {err_bal:.2e}, unbalanced {err_unbal:.2e}"
        );
        assert!(err_plain < 1e-13);
        assert!(err_bal < 1e-12, "{err_bal}");
        assert!(err_unbal > 100.0 * err_bal);
        assert!(worst_residual(b.as_ref(), &bal) < 1e-14);
    }

    /// The values alone of a badly scaled matrix with known eigenvalues
    /// (a unitary similarity of a triangular matrix, then D A D⁻¹) are
    /// those of the full solve, each to 1e-12 of the known value.
    #[test]
    fn eigenvalues_alone_match_the_known_ones() {
        let mut rng = Rng(13);
        let (a, expected) = known_complex(&mut rng);
        let b = badly_scaled(a.as_ref());
        let alone = eigenvalues_complex(b.as_ref()).unwrap();
        let full = eig_complex(b.as_ref()).unwrap();
        assert!(worst_rel_error(&expected, &alone) < 1e-12);
        assert!(worst_rel_error(&full.values, &alone) < 1e-12);
    }

    #[test]
    fn residuals_of_random_matrices() {
        let mut rng = Rng(99);
        for &n in &[1usize, 2, 5, 40, 120] {
            let a = Mat::<f64>::from_fn(n, n, |_, _| rng.next());
            let e = eig_real(a.as_ref()).unwrap();
            let r = worst_residual(to_c(a.as_ref()).as_ref(), &e);
            let z = Mat::<c64>::from_fn(n, n, |_, _| c(rng.next(), rng.next()));
            let ez = eig_complex(z.as_ref()).unwrap();
            let rz = worst_residual(z.as_ref(), &ez);
            eprintln!("random n={n}: worst residual real {r:.2e}, complex {rz:.2e}");
            assert!(r < 1e-13 && rz < 1e-13);
            for j in 0..n {
                let norm = norm2((0..n).map(|i| e.vectors[(i, j)].modulus()));
                assert!((norm - 1.0).abs() < 1e-14);
            }
        }
    }

    #[test]
    fn conjugate_pairs_have_conjugate_vectors() {
        let a = Mat::<f64>::from_fn(3, 3, |i, j| {
            [[0.0, -2.0, 0.0], [2.0, 0.0, 0.0], [0.0, 0.0, 5.0]][i][j]
        });
        let e = eig_real(a.as_ref()).unwrap();
        let mut got = e.values.clone();
        got.sort_by(|x, y| x.im.total_cmp(&y.im));
        assert!(worst_rel_error(&[c(0.0, -2.0), c(5.0, 0.0), c(0.0, 2.0)], &got) < 1e-15);
        assert!(worst_residual(to_c(a.as_ref()).as_ref(), &e) < 1e-15);
    }

    #[test]
    fn degenerate_matrices_do_not_panic() {
        let empty = Mat::<f64>::zeros(0, 0);
        assert!(eig_real(empty.as_ref()).unwrap().values.is_empty());
        let zero = Mat::<f64>::zeros(4, 4);
        let e = eig_real(zero.as_ref()).unwrap();
        assert!(e.values.iter().all(|v| v.modulus() == 0.0));
        let jordan = Mat::<f64>::from_fn(4, 4, |i, j| {
            if i == j {
                2.0
            } else if j == i + 1 {
                1.0
            } else {
                0.0
            }
        });
        if let Ok(e) = eig_real(jordan.as_ref()) {
            assert!(worst_residual(to_c(jordan.as_ref()).as_ref(), &e) < 1e-10);
        }
        let huge = Mat::<f64>::from_fn(3, 3, |i, j| 1e300 * (1.0 + i as f64 - j as f64));
        let _ = eig_real(huge.as_ref());
        let _ = eig_complex(to_c(huge.as_ref()).as_ref());
    }
}
