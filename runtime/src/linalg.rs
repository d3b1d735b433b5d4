//! Dense linear algebra for the flutter solvers, on top of faer.
//!
//! Every routine checks its input (shape, NaN/Inf) and its output and returns
//! a [`LinalgError`] rather than panicking. faer is always called with
//! [`Par::Seq`]: callers run many small solves in parallel with rayon, and
//! nested parallelism would only oversubscribe the cores. faer's high-level
//! wrappers (`Mat::eigen`, `Mat * Mat`, …) read the global parallelism
//! setting, so this module uses the low-level `faer::linalg` entry points.

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::factor::{
    cholesky_in_place, cholesky_in_place_scratch, LltRegularization,
};
use faer::linalg::evd::{
    evd_cplx, evd_real, evd_scratch, self_adjoint_evd, self_adjoint_evd_scratch,
    ComputeEigenvectors,
};
use faer::linalg::lu::partial_pivoting::factor::{lu_in_place, lu_in_place_scratch};
use faer::linalg::lu::partial_pivoting::solve::{solve_in_place, solve_in_place_scratch};
use faer::linalg::matmul::matmul;
use faer::linalg::triangular_solve::{
    solve_lower_triangular_in_place, solve_upper_triangular_in_place,
};
use faer::{c64, Accum, Mat, MatRef, Par};
use std::fmt;

/// Why a linear-algebra routine gave no result.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LinalgError {
    /// An input contains NaN or an infinity, or a result overflowed.
    NonFinite,
    /// The matrix is singular to working precision.
    Singular,
    /// The mass matrix is not symmetric positive definite.
    NotPositiveDefinite,
    /// The eigenvalue iteration did not converge.
    NoConvergence,
    /// The matrix shapes do not fit together.
    Dimension,
}

impl fmt::Display for LinalgError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            LinalgError::NonFinite => {
                "a matrix contains NaN or an infinity, or a result overflowed"
            }
            LinalgError::Singular => "the matrix is singular to working precision",
            LinalgError::NotPositiveDefinite => {
                "the mass matrix is not symmetric positive definite"
            }
            LinalgError::NoConvergence => "the eigenvalue iteration did not converge",
            LinalgError::Dimension => "the matrix dimensions do not match",
        })
    }
}

impl std::error::Error for LinalgError {}

/// A matrix entry this module handles: `f64` or [`c64`].
///
/// Sealed: the generic routines rely on exactly these two types.
pub trait Scalar: faer::traits::ComplexField + Copy + sealed::Sealed {
    /// Modulus |x|.
    fn modulus(self) -> f64;
    /// `x · f` for a real factor.
    fn scaled(self, f: f64) -> Self;
    /// Both parts finite.
    fn finite(self) -> bool;
}

mod sealed {
    pub trait Sealed {}
    impl Sealed for f64 {}
    impl Sealed for faer::c64 {}
}

impl Scalar for f64 {
    fn modulus(self) -> f64 {
        self.abs()
    }
    fn scaled(self, f: f64) -> Self {
        self * f
    }
    fn finite(self) -> bool {
        self.is_finite()
    }
}

impl Scalar for c64 {
    fn modulus(self) -> f64 {
        self.re.hypot(self.im)
    }
    fn scaled(self, f: f64) -> Self {
        c64::new(self.re * f, self.im * f)
    }
    fn finite(self) -> bool {
        self.re.is_finite() && self.im.is_finite()
    }
}

fn all_finite<T: Scalar>(a: MatRef<'_, T>) -> bool {
    (0..a.ncols()).all(|j| (0..a.nrows()).all(|i| a[(i, j)].finite()))
}

/// 2-norm of a sequence of moduli, scaled so that it cannot overflow.
fn norm2(values: impl Iterator<Item = f64> + Clone) -> f64 {
    let big = values.clone().fold(0.0_f64, f64::max);
    if big == 0.0 || !big.is_finite() {
        return big;
    }
    big * values.map(|v| (v / big) * (v / big)).sum::<f64>().sqrt()
}

/// The power of two nearest to `x` (> 0, finite), so that scaling by it is exact.
fn pow2_near(x: f64) -> f64 {
    let e = x.log2().round().clamp(-1000.0, 1000.0);
    2.0_f64.powi(e as i32)
}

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
            let col = (0..n).filter(|&j| j != i).map(|j| a[(j, i)].modulus());
            let row = (0..n).filter(|&j| j != i).map(|j| a[(i, j)].modulus());
            let mut c = norm2(col);
            let mut r = norm2(row);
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

/// Eigenvalues and right eigenvectors of a non-symmetric matrix.
#[derive(Clone, Debug)]
pub struct Eigen {
    /// Eigenvalues, in the order faer's Schur form delivers them (unsorted).
    pub values: Vec<c64>,
    /// Column `j` is the right eigenvector of `values[j]`, in the original
    /// (un-balanced) coordinates, of unit 2-norm, with its largest entry real
    /// and positive so that the result is deterministic.
    pub vectors: Mat<c64>,
}

/// Largest accepted relative residual ‖B y − λ y‖ / (‖B‖_F ‖y‖) of an
/// eigenpair of the balanced matrix `B`. A converged QR iteration gives about
/// n·ε; faer does not report non-convergence of the non-symmetric QR, so an
/// unconverged pair is caught here by its O(1) residual.
const EIG_RESIDUAL_TOL: f64 = 1e-8;

fn square_finite<T: Scalar>(a: MatRef<'_, T>) -> Result<usize, LinalgError> {
    if a.nrows() != a.ncols() {
        return Err(LinalgError::Dimension);
    }
    if !all_finite(a) {
        return Err(LinalgError::NonFinite);
    }
    Ok(a.nrows())
}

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
    let mut by = Mat::<c64>::zeros(n, n);
    matmul(
        by.as_mut(),
        Accum::Replace,
        b,
        y.as_ref(),
        c64::new(1.0, 0.0),
        Par::Seq,
    );
    let b_norm = norm2((0..n).flat_map(|j| (0..n).map(move |i| b[(i, j)].modulus())));
    let mut x = Mat::<c64>::zeros(n, n);
    for j in 0..n {
        let lambda = values[j];
        let y_norm = norm2((0..n).map(|i| y[(i, j)].modulus()));
        let res = norm2((0..n).map(|i| (by[(i, j)] - lambda * y[(i, j)]).modulus()));
        if y_norm == 0.0 || res.is_nan() || res > EIG_RESIDUAL_TOL * b_norm * y_norm {
            return Err(LinalgError::NoConvergence);
        }
        let mut big = 0.0;
        let mut at = 0;
        for i in 0..n {
            let m = y[(i, j)].modulus() * scale[i];
            if m > big {
                big = m;
                at = i;
            }
        }
        if !(big > 0.0 && big.is_finite()) {
            return Err(LinalgError::NonFinite);
        }
        for i in 0..n {
            x[(i, j)] = y[(i, j)].scaled(scale[i] / big);
        }
        let pivot = x[(at, j)];
        let phase = pivot.conj().scaled(1.0 / pivot.modulus());
        let norm = norm2((0..n).map(|i| x[(i, j)].modulus()));
        for i in 0..n {
            x[(i, j)] = (x[(i, j)] * phase).scaled(1.0 / norm);
        }
    }
    Ok(Eigen { values, vectors: x })
}

/// Eigenvalues and right eigenvectors of a real non-symmetric matrix
/// (balanced first, see [`balance`]). Complex eigenvalues come in conjugate
/// pairs, adjacent, with conjugate eigenvectors.
pub fn eig_real(a: MatRef<'_, f64>) -> Result<Eigen, LinalgError> {
    eig_real_impl(a, true)
}

fn eig_real_impl(a: MatRef<'_, f64>, balanced: bool) -> Result<Eigen, LinalgError> {
    let n = square_finite(a)?;
    let mut b = a.to_owned();
    let scale = if balanced {
        balance(&mut b)
    } else {
        vec![1.0; n]
    };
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
    let mut values = vec![c64::new(0.0, 0.0); n];
    let mut y = Mat::<c64>::zeros(n, n);
    let mut j = 0;
    while j < n {
        let (re, im) = (s_re[j], s_im[j]);
        if im == 0.0 {
            values[j] = c64::new(re, 0.0);
            for i in 0..n {
                y[(i, j)] = c64::new(u[(i, j)], 0.0);
            }
            j += 1;
        } else {
            if j + 1 >= n {
                return Err(LinalgError::NoConvergence);
            }
            values[j] = c64::new(re, im);
            values[j + 1] = c64::new(re, -im);
            for i in 0..n {
                y[(i, j)] = c64::new(u[(i, j)], u[(i, j + 1)]);
                y[(i, j + 1)] = c64::new(u[(i, j)], -u[(i, j + 1)]);
            }
            j += 2;
        }
    }
    let bc = Mat::<c64>::from_fn(n, n, |i, j| c64::new(b[(i, j)], 0.0));
    finish_eigen(bc.as_ref(), values, y, &scale)
}

/// Eigenvalues and right eigenvectors of a complex matrix (balanced first,
/// see [`balance`]).
pub fn eig_complex(a: MatRef<'_, c64>) -> Result<Eigen, LinalgError> {
    eig_complex_impl(a, true)
}

fn eig_complex_impl(a: MatRef<'_, c64>, balanced: bool) -> Result<Eigen, LinalgError> {
    let n = square_finite(a)?;
    let mut b = a.to_owned();
    let scale = if balanced {
        balance(&mut b)
    } else {
        vec![1.0; n]
    };
    let mut s = faer::diag::Diag::<c64>::zeros(n);
    let mut u = Mat::<c64>::zeros(n, n);
    let req = evd_scratch::<c64>(
        n,
        ComputeEigenvectors::No,
        ComputeEigenvectors::Yes,
        Par::Seq,
        Default::default(),
    );
    let mut mem = MemBuffer::new(req);
    evd_cplx(
        b.as_ref(),
        s.as_mut(),
        None,
        Some(u.as_mut()),
        Par::Seq,
        MemStack::new(&mut mem),
        Default::default(),
    )
    .map_err(|_| LinalgError::NoConvergence)?;
    let values = (0..n).map(|i| s[i]).collect();
    finish_eigen(b.as_ref(), values, u, &scale)
}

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

/// How [`sym_generalized_eig_with`] scales the pencil, `D K D` and `D M D`
/// with `D ≈ diag(M)^-½`, before the Cholesky factorisation.
///
/// Measured on monomial-basis bars of 6–12 terms (mass matrices of condition
/// 1e9–3e17, exact integer data, double-double reference): `None` and
/// `DiagonalPow2` give identical results, each eigenvalue within the spread
/// that rounding the matrix entries to f64 causes anyway. `Diagonal` is no
/// better: mode by mode from 30× better to 100× worse, and it fails (not
/// positive definite) on the 12-term clamped bar, because the scaled entries
/// are rounded again.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MassScaling {
    /// No scaling.
    None,
    /// `D = diag(M)^-½` exactly.
    Diagonal,
    /// `D = diag(M)^-½` rounded to powers of two. The scaling is then exact and
    /// Cholesky is scale-equivariant, so the result is bitwise that of `None`,
    /// but entries far from 1 (odd units) cannot overflow or underflow.
    DiagonalPow2,
}

/// Solves the free-vibration problem `K x = λ M x` (K symmetric, M symmetric
/// positive definite) with [`MassScaling::DiagonalPow2`]; see
/// [`sym_generalized_eig_with`].
pub fn sym_generalized_eig(
    k: MatRef<'_, f64>,
    m: MatRef<'_, f64>,
) -> Result<(Vec<f64>, Mat<f64>), LinalgError> {
    sym_generalized_eig_with(k, m, MassScaling::DiagonalPow2)
}

/// Solves `K x = λ M x` for symmetric `K` and symmetric positive definite `M`.
///
/// Returns the eigenvalues in ascending order and the eigenvectors as columns,
/// normalised so that `xᵀ M x = 1`, with their largest entry positive. Only the
/// symmetric parts of `K` and `M` are used. Method: scaling, Cholesky
/// `D M D = L Lᵀ`, the symmetric eigenproblem of `C = L⁻¹ D K D L⁻ᵀ`
/// (symmetrised, so rounding cannot make it non-symmetric), then
/// `x = D L⁻ᵀ y`. The computed pairs are backward stable, so on ill-conditioned
/// mass matrices (monomial bases reach 1e16) the low modes stay accurate and
/// the high modes are as accurate as the f64 entries allow.
pub fn sym_generalized_eig_with(
    k: MatRef<'_, f64>,
    m: MatRef<'_, f64>,
    scaling: MassScaling,
) -> Result<(Vec<f64>, Mat<f64>), LinalgError> {
    let n = k.nrows();
    if k.ncols() != n || m.nrows() != n || m.ncols() != n {
        return Err(LinalgError::Dimension);
    }
    if !all_finite(k) || !all_finite(m) {
        return Err(LinalgError::NonFinite);
    }
    if n == 0 {
        return Ok((Vec::new(), Mat::zeros(0, 0)));
    }
    let mut d = vec![1.0; n];
    for (i, di) in d.iter_mut().enumerate() {
        if m[(i, i)] <= 0.0 {
            return Err(LinalgError::NotPositiveDefinite);
        }
        *di = match scaling {
            MassScaling::None => 1.0,
            MassScaling::Diagonal => 1.0 / m[(i, i)].sqrt(),
            MassScaling::DiagonalPow2 => pow2_near(1.0 / m[(i, i)].sqrt()),
        };
    }
    let sym =
        |a: MatRef<'_, f64>, i: usize, j: usize| (0.5 * a[(i, j)] + 0.5 * a[(j, i)]) * d[i] * d[j];
    let mut l = Mat::<f64>::from_fn(n, n, |i, j| sym(m, i, j));
    let ks = Mat::<f64>::from_fn(n, n, |i, j| sym(k, i, j));
    if !all_finite(l.as_ref()) || !all_finite(ks.as_ref()) {
        return Err(LinalgError::NonFinite);
    }
    let mut mem = MemBuffer::new(cholesky_in_place_scratch::<f64>(
        n,
        Par::Seq,
        Default::default(),
    ));
    cholesky_in_place(
        l.as_mut(),
        LltRegularization::default(),
        Par::Seq,
        MemStack::new(&mut mem),
        Default::default(),
    )
    .map_err(|_| LinalgError::NotPositiveDefinite)?;
    for j in 0..n {
        for i in 0..j {
            l[(i, j)] = 0.0;
        }
    }
    let mut x = ks;
    solve_lower_triangular_in_place(l.as_ref(), x.as_mut(), Par::Seq);
    let mut c = x.transpose().to_owned();
    solve_lower_triangular_in_place(l.as_ref(), c.as_mut(), Par::Seq);
    let c = Mat::<f64>::from_fn(n, n, |i, j| 0.5 * (c[(i, j)] + c[(j, i)]));
    if !all_finite(c.as_ref()) {
        return Err(LinalgError::NonFinite);
    }
    let mut s = faer::diag::Diag::<f64>::zeros(n);
    let mut u = Mat::<f64>::zeros(n, n);
    let mut mem = MemBuffer::new(self_adjoint_evd_scratch::<f64>(
        n,
        ComputeEigenvectors::Yes,
        Par::Seq,
        Default::default(),
    ));
    self_adjoint_evd(
        c.as_ref(),
        s.as_mut(),
        Some(u.as_mut()),
        Par::Seq,
        MemStack::new(&mut mem),
        Default::default(),
    )
    .map_err(|_| LinalgError::NoConvergence)?;
    solve_upper_triangular_in_place(l.transpose(), u.as_mut(), Par::Seq);
    let values: Vec<f64> = (0..n).map(|i| s[i]).collect();
    for j in 0..n {
        let mut big = 0.0_f64;
        for i in 0..n {
            u[(i, j)] *= d[i];
            if u[(i, j)].abs() > big.abs() {
                big = u[(i, j)];
            }
        }
        if big < 0.0 {
            for i in 0..n {
                u[(i, j)] = -u[(i, j)];
            }
        }
    }
    if !values.iter().all(|v| v.is_finite()) || !all_finite(u.as_ref()) {
        return Err(LinalgError::NonFinite);
    }
    Ok((values, u))
}

/// The reciprocal 2-norm condition number 1/κ₂ = λ_min/λ_max of `D A D`,
/// for a symmetric `A` (only its symmetric part is used), with
/// `D = diag(A)^-½` rounded to powers of two.
///
/// `D` is the scaling [`sym_generalized_eig`] applies to M before its
/// Cholesky factorisation, and close to the row and column equilibration of
/// [`solve_real`]: it takes out the units of the coordinates (bending and
/// torsion terms differ by metres), so what is left is the conditioning the
/// factorisations actually meet — and by van der Sluis's theorem this
/// scaling (before the rounding, which costs at most a factor 4) is within a
/// factor n of the best diagonal one. For a symmetric
/// positive definite matrix the extreme eigenvalues are its extreme singular
/// values, so the ratio is exactly 1/κ₂; a matrix that is not positive
/// definite (a diagonal entry ≤ 0, or λ_min ≤ 0) gives 0. Computed
/// eigenvalues carry an absolute error of about n·ε·λ_max, so values below
/// about 1e-15 only say "singular to working precision".
pub fn symmetric_rcond(a: MatRef<'_, f64>) -> Result<f64, LinalgError> {
    let n = square_finite(a)?;
    if n == 0 {
        return Ok(1.0);
    }
    if (0..n).any(|i| a[(i, i)] <= 0.0) {
        return Ok(0.0);
    }
    let d: Vec<f64> = (0..n).map(|i| pow2_near(1.0 / a[(i, i)].sqrt())).collect();
    let s = Mat::<f64>::from_fn(n, n, |i, j| {
        (0.5 * a[(i, j)] + 0.5 * a[(j, i)]) * d[i] * d[j]
    });
    if !all_finite(s.as_ref()) {
        return Err(LinalgError::NonFinite);
    }
    let mut values = faer::diag::Diag::<f64>::zeros(n);
    let mut mem = MemBuffer::new(self_adjoint_evd_scratch::<f64>(
        n,
        ComputeEigenvectors::No,
        Par::Seq,
        Default::default(),
    ));
    self_adjoint_evd(
        s.as_ref(),
        values.as_mut(),
        None,
        Par::Seq,
        MemStack::new(&mut mem),
        Default::default(),
    )
    .map_err(|_| LinalgError::NoConvergence)?;
    let (lo, hi) = (0..n).fold((f64::INFINITY, 0.0_f64), |(lo, hi), i| {
        (lo.min(values[i]), hi.max(values[i]))
    });
    if !(lo.is_finite() && hi.is_finite()) {
        return Err(LinalgError::NonFinite);
    }
    Ok(if lo > 0.0 { lo / hi } else { 0.0 })
}

/// A·B, single-threaded (callers run many solves in parallel).
pub fn product(a: MatRef<'_, f64>, b: MatRef<'_, f64>) -> Mat<f64> {
    let mut c = Mat::<f64>::zeros(a.nrows(), b.ncols());
    matmul(c.as_mut(), Accum::Replace, a, b, 1.0, Par::Seq);
    c
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Deterministic uniform numbers in [-1, 1) (xorshift64*).
    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> f64 {
            self.0 ^= self.0 >> 12;
            self.0 ^= self.0 << 25;
            self.0 ^= self.0 >> 27;
            let v = self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11;
            v as f64 / (1u64 << 52) as f64 - 1.0
        }
    }

    fn c(re: f64, im: f64) -> c64 {
        c64::new(re, im)
    }

    fn mul<T: Scalar>(a: MatRef<'_, T>, b: MatRef<'_, T>) -> Mat<T> {
        let mut out = Mat::<T>::zeros(a.nrows(), b.ncols());
        matmul(
            out.as_mut(),
            Accum::Replace,
            a,
            b,
            T::from_f64_impl(1.0),
            Par::Seq,
        );
        out
    }

    fn fro<T: Scalar>(a: MatRef<'_, T>) -> f64 {
        norm2((0..a.ncols()).flat_map(|j| (0..a.nrows()).map(move |i| a[(i, j)].modulus())))
    }

    /// Largest ‖A v − λ v‖ / (‖A‖_F ‖v‖) over all eigenpairs.
    fn worst_residual(a: MatRef<'_, c64>, e: &Eigen) -> f64 {
        let av = mul(a, e.vectors.as_ref());
        let n = a.nrows();
        (0..n)
            .map(|j| {
                let r =
                    norm2((0..n).map(|i| (av[(i, j)] - e.values[j] * e.vectors[(i, j)]).modulus()));
                let v = norm2((0..n).map(|i| e.vectors[(i, j)].modulus()));
                r / (fro(a) * v)
            })
            .fold(0.0, f64::max)
    }

    fn to_c(a: MatRef<'_, f64>) -> Mat<c64> {
        Mat::from_fn(a.nrows(), a.ncols(), |i, j| c(a[(i, j)], 0.0))
    }

    /// Largest relative distance from each expected value to the computed
    /// values, matched one to one (greedy, nearest first).
    fn worst_rel_error(expected: &[c64], got: &[c64]) -> f64 {
        assert_eq!(expected.len(), got.len());
        let mut used = vec![false; got.len()];
        let mut worst = 0.0_f64;
        for &e in expected {
            let (best, dist) = got
                .iter()
                .enumerate()
                .filter(|(i, _)| !used[*i])
                .map(|(i, &g)| (i, (g - e).modulus()))
                .fold((usize::MAX, f64::INFINITY), |acc, x| {
                    if x.1 < acc.1 {
                        x
                    } else {
                        acc
                    }
                });
            used[best] = true;
            worst = worst.max(dist / e.modulus());
        }
        worst
    }

    /// Householder reflector I − 2 u uᴴ / (uᴴ u).
    fn reflector<T: Scalar>(u: &[T]) -> Mat<T> {
        let n = u.len();
        let uu: f64 = u.iter().map(|x| x.modulus().powi(2)).sum();
        Mat::from_fn(n, n, |i, j| {
            let id = if i == j {
                T::from_f64_impl(1.0)
            } else {
                T::from_f64_impl(0.0)
            };
            id - (u[i] * T::conj_impl(&u[j])).scaled(2.0 / uu)
        })
    }

    /// A dense real 10×10 matrix with known eigenvalues: Q T Qᵀ with T
    /// quasi-triangular and Q a product of two reflectors.
    fn known_real(rng: &mut Rng) -> (Mat<f64>, Vec<c64>) {
        let n = 10;
        let diag = [1.0, -2.0, 3.0, 4.5, -5.0, 6.0, 7.5, -8.0];
        let mut t = Mat::<f64>::from_fn(n, n, |i, j| if j > i { rng.next() } else { 0.0 });
        for (i, &d) in diag.iter().enumerate() {
            t[(i, i)] = d;
        }
        t[(8, 8)] = 2.0;
        t[(9, 9)] = 2.0;
        t[(8, 9)] = 3.0;
        t[(9, 8)] = -3.0;
        let mut expected: Vec<c64> = diag.iter().map(|&d| c(d, 0.0)).collect();
        expected.push(c(2.0, 3.0));
        expected.push(c(2.0, -3.0));
        let u1: Vec<f64> = (0..n).map(|_| rng.next()).collect();
        let u2: Vec<f64> = (0..n).map(|_| rng.next()).collect();
        let q = mul(reflector(&u1).as_ref(), reflector(&u2).as_ref());
        let a = mul(mul(q.as_ref(), t.as_ref()).as_ref(), q.transpose());
        (a, expected)
    }

    fn known_complex(rng: &mut Rng) -> (Mat<c64>, Vec<c64>) {
        let n = 10;
        let expected: Vec<c64> = (0..n)
            .map(|i| c(1.0 + i as f64, 0.5 * i as f64 - 2.0))
            .collect();
        let t = Mat::<c64>::from_fn(n, n, |i, j| match (i, j) {
            _ if i == j => expected[i],
            _ if j > i => c(rng.next(), rng.next()),
            _ => c(0.0, 0.0),
        });
        let u1: Vec<c64> = (0..n).map(|_| c(rng.next(), rng.next())).collect();
        let u2: Vec<c64> = (0..n).map(|_| c(rng.next(), rng.next())).collect();
        let q = mul(reflector(&u1).as_ref(), reflector(&u2).as_ref());
        let a = mul(
            mul(q.as_ref(), t.as_ref()).as_ref(),
            q.adjoint().to_owned().as_ref(),
        );
        (a, expected)
    }

    /// D A D⁻¹ with D = diag(10^-6 … 10^6), log-spaced.
    fn badly_scaled<T: Scalar>(a: MatRef<'_, T>) -> Mat<T> {
        let n = a.nrows();
        let d: Vec<f64> = (0..n)
            .map(|i| 10f64.powf(-6.0 + 12.0 * i as f64 / (n - 1) as f64))
            .collect();
        Mat::from_fn(n, n, |i, j| a[(i, j)].scaled(d[i] / d[j]))
    }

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

    #[test]
    fn errors_on_bad_input() {
        let mut a = Mat::<f64>::identity(3, 3);
        a[(1, 2)] = f64::NAN;
        let b = Mat::<f64>::ones(3, 1);
        assert_eq!(eig_real(a.as_ref()).unwrap_err(), LinalgError::NonFinite);
        assert_eq!(
            eig_complex(to_c(a.as_ref()).as_ref()).unwrap_err(),
            LinalgError::NonFinite
        );
        assert_eq!(
            solve_real(a.as_ref(), b.as_ref()).unwrap_err(),
            LinalgError::NonFinite
        );
        let i3 = Mat::<f64>::identity(3, 3);
        assert_eq!(
            sym_generalized_eig(a.as_ref(), i3.as_ref()).unwrap_err(),
            LinalgError::NonFinite
        );
        assert_eq!(
            sym_generalized_eig(i3.as_ref(), a.as_ref()).unwrap_err(),
            LinalgError::NonFinite
        );
        let mut inf = Mat::<f64>::identity(3, 3);
        inf[(0, 0)] = f64::INFINITY;
        assert_eq!(eig_real(inf.as_ref()).unwrap_err(), LinalgError::NonFinite);
        let rect = Mat::<f64>::zeros(2, 3);
        assert_eq!(eig_real(rect.as_ref()).unwrap_err(), LinalgError::Dimension);
        assert_eq!(
            solve_real(i3.as_ref(), Mat::<f64>::ones(2, 1).as_ref()).unwrap_err(),
            LinalgError::Dimension
        );
        assert_eq!(
            sym_generalized_eig(i3.as_ref(), rect.as_ref()).unwrap_err(),
            LinalgError::Dimension
        );
        let indefinite = Mat::<f64>::from_fn(2, 2, |i, j| if i == j { 1.0 } else { 2.0 });
        let i2 = Mat::<f64>::identity(2, 2);
        assert_eq!(
            sym_generalized_eig(i2.as_ref(), indefinite.as_ref()).unwrap_err(),
            LinalgError::NotPositiveDefinite
        );
        let negative = Mat::<f64>::from_fn(2, 2, |i, j| if i == j { -1.0 } else { 0.0 });
        assert_eq!(
            sym_generalized_eig(i2.as_ref(), negative.as_ref()).unwrap_err(),
            LinalgError::NotPositiveDefinite
        );
        for e in [
            LinalgError::NonFinite,
            LinalgError::Singular,
            LinalgError::NotPositiveDefinite,
            LinalgError::NoConvergence,
            LinalgError::Dimension,
        ] {
            assert!(e.to_string().len() > 10);
        }
    }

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

    #[test]
    fn generalized_2x2_closed_form() {
        let k = Mat::<f64>::from_fn(2, 2, |i, j| [[6.0, -2.0], [-2.0, 4.0]][i][j]);
        let m = Mat::<f64>::from_fn(2, 2, |i, j| [[2.0, 0.5], [0.5, 1.0]][i][j]);
        let qa: f64 = 2.0 * 1.0 - 0.25;
        let qb = -(6.0 * 1.0 + 4.0 * 2.0 - 2.0 * (-2.0) * 0.5);
        let qc = 6.0 * 4.0 - 4.0;
        let disc = (qb * qb - 4.0 * qa * qc).sqrt();
        let (lo, hi) = ((-qb - disc) / (2.0 * qa), (-qb + disc) / (2.0 * qa));
        for scaling in [
            MassScaling::None,
            MassScaling::Diagonal,
            MassScaling::DiagonalPow2,
        ] {
            let (vals, x) = sym_generalized_eig_with(k.as_ref(), m.as_ref(), scaling).unwrap();
            assert!((vals[0] - lo).abs() < 1e-14 * hi && (vals[1] - hi).abs() < 1e-14 * hi);
            let xmx = mul(mul(x.transpose(), m.as_ref()).as_ref(), x.as_ref());
            let xkx = mul(mul(x.transpose(), k.as_ref()).as_ref(), x.as_ref());
            for i in 0..2 {
                for j in 0..2 {
                    let id = if i == j { 1.0 } else { 0.0 };
                    assert!((xmx[(i, j)] - id).abs() < 1e-14);
                    assert!((xkx[(i, j)] - id * vals[i]).abs() < 1e-13);
                }
            }
        }
    }

    /// Double-double number (hi + lo, ~32 digits) for reference solutions.
    #[derive(Clone, Copy)]
    struct Dd(f64, f64);

    fn two_sum(a: f64, b: f64) -> Dd {
        let s = a + b;
        let bb = s - a;
        Dd(s, (a - (s - bb)) + (b - bb))
    }

    fn quick(a: f64, b: f64) -> Dd {
        let s = a + b;
        Dd(s, b - (s - a))
    }

    impl std::ops::Add for Dd {
        type Output = Dd;
        fn add(self, o: Dd) -> Dd {
            let s = two_sum(self.0, o.0);
            let t = two_sum(self.1, o.1);
            let r = quick(s.0, s.1 + t.0);
            quick(r.0, r.1 + t.1)
        }
    }

    impl std::ops::Sub for Dd {
        type Output = Dd;
        fn sub(self, o: Dd) -> Dd {
            self + Dd(-o.0, -o.1)
        }
    }

    impl std::ops::Mul for Dd {
        type Output = Dd;
        fn mul(self, o: Dd) -> Dd {
            let p = self.0 * o.0;
            quick(p, self.0.mul_add(o.0, -p) + (self.0 * o.1 + self.1 * o.0))
        }
    }

    impl std::ops::Div for Dd {
        type Output = Dd;
        fn div(self, o: Dd) -> Dd {
            let q1 = self.0 / o.0;
            let r = self - o * dd(q1);
            let q2 = r.0 / o.0;
            let r = r - o * dd(q2);
            quick(q1, q2) + dd(r.0 / o.0)
        }
    }

    fn dd(x: f64) -> Dd {
        Dd(x, 0.0)
    }

    fn dd_sqrt(a: Dd) -> Dd {
        if a.0 <= 0.0 {
            return dd(0.0);
        }
        let s = dd(a.0.sqrt());
        s + (a - s * s) / (dd(2.0) * s)
    }

    /// Eigenvalues of the pencil (K, M) in double-double: Cholesky, the
    /// reduction to L⁻¹ K L⁻ᵀ, and cyclic Jacobi, all in ~32 digits.
    fn dd_pencil_eigenvalues(k: &[Vec<Dd>], m: &[Vec<Dd>]) -> Vec<f64> {
        let n = k.len();
        let mut l = vec![vec![dd(0.0); n]; n];
        for j in 0..n {
            for i in j..n {
                let mut s = m[i][j];
                for (a, b) in l[i][..j].iter().zip(&l[j][..j]) {
                    s = s - *a * *b;
                }
                l[i][j] = if i == j { dd_sqrt(s) } else { s / l[j][j] };
            }
        }
        let lower_solve = |x: &mut Vec<Vec<Dd>>| {
            for (i, li) in l.iter().enumerate() {
                let (done, rest) = x.split_at_mut(i);
                for (col, v) in rest[0].iter_mut().enumerate() {
                    let mut s = *v;
                    for (lp, prev) in li.iter().zip(done.iter()) {
                        s = s - *lp * prev[col];
                    }
                    *v = s / li[i];
                }
            }
        };
        let mut x = k.to_vec();
        lower_solve(&mut x);
        let mut c: Vec<Vec<Dd>> = (0..n).map(|i| (0..n).map(|j| x[j][i]).collect()).collect();
        lower_solve(&mut c);
        for _ in 0..60 {
            let mut rotated = false;
            for p in 0..n {
                for q in p + 1..n {
                    let apq = (c[p][q] + c[q][p]) * dd(0.5);
                    if apq.0.abs() <= 1e-34 * (c[p][p].0.abs() + c[q][q].0.abs()) {
                        continue;
                    }
                    rotated = true;
                    let theta = (c[q][q] - c[p][p]) / (dd(2.0) * apq);
                    let (sign, at) = if theta.0 >= 0.0 {
                        (1.0, theta)
                    } else {
                        (-1.0, Dd(-theta.0, -theta.1))
                    };
                    let t = dd(sign) / (at + dd_sqrt(at * at + dd(1.0)));
                    let cs = dd(1.0) / dd_sqrt(t * t + dd(1.0));
                    let sn = t * cs;
                    for row in c.iter_mut() {
                        let (a, b) = (row[p], row[q]);
                        row[p] = cs * a - sn * b;
                        row[q] = sn * a + cs * b;
                    }
                    let (top, bottom) = c.split_at_mut(q);
                    for (a, b) in top[p].iter_mut().zip(bottom[0].iter_mut()) {
                        let (x, y) = (*a, *b);
                        *a = cs * x - sn * y;
                        *b = sn * x + cs * y;
                    }
                }
            }
            if !rotated {
                break;
            }
        }
        let mut e: Vec<f64> = (0..n).map(|i| c[i][i].0 + c[i][i].1).collect();
        e.sort_by(f64::total_cmp);
        e
    }

    fn gcd(a: u64, b: u64) -> u64 {
        if b == 0 {
            a
        } else {
            gcd(b, a % b)
        }
    }

    /// Rayleigh–Ritz bar on [0, 1] with the monomials x^(first) … x^(first+n−1):
    /// M_ij = ∫ x^(i+j), K_ij = ∫ (x^i)′(x^j)′. `first = 0` (free-free) makes M
    /// the Hilbert matrix, `first = 1` is the clamped-free bar. Both matrices
    /// are multiplied by the lcm of all denominators so that every entry is an
    /// exact integer and the only error is the solver's.
    fn monomial_bar(n: usize, first: usize) -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
        let lcm = (1..(2 * (n + first)) as u64).fold(1u64, |l, k| l / gcd(l, k) * k) as f64;
        let m = (0..n)
            .map(|i| {
                (0..n)
                    .map(|j| lcm / (i + j + 2 * first + 1) as f64)
                    .collect()
            })
            .collect();
        let k = (0..n)
            .map(|i| {
                (0..n)
                    .map(|j| {
                        let (a, b) = (i + first, j + first);
                        if a == 0 || b == 0 {
                            0.0
                        } else {
                            lcm * (a * b) as f64 / (a + b - 1) as f64
                        }
                    })
                    .collect()
            })
            .collect();
        (k, m)
    }

    fn to_dd(a: &[Vec<f64>]) -> Vec<Vec<Dd>> {
        a.iter()
            .map(|r| r.iter().map(|&x| dd(x)).collect())
            .collect()
    }

    /// Per mode, the largest relative eigenvalue change (in double-double)
    /// when every entry of K and M is perturbed by up to ε/2 relative: the
    /// accuracy that rounding the entries to f64 alone permits.
    fn rounding_floor(k: &[Vec<f64>], m: &[Vec<f64>], exact: &[f64]) -> Vec<f64> {
        let n = k.len();
        let mut rng = Rng(42);
        let mut floor = vec![0.0_f64; n];
        for _ in 0..5 {
            let mut kp = to_dd(k);
            let mut mp = to_dd(m);
            for i in 0..n {
                for j in 0..=i {
                    let fk = dd(1.0) + dd(rng.next() * f64::EPSILON / 2.0);
                    let fm = dd(1.0) + dd(rng.next() * f64::EPSILON / 2.0);
                    kp[i][j] = kp[i][j] * fk;
                    kp[j][i] = kp[i][j];
                    mp[i][j] = mp[i][j] * fm;
                    mp[j][i] = mp[i][j];
                }
            }
            let e = dd_pencil_eigenvalues(&kp, &mp);
            for i in 0..n {
                if exact[i] != 0.0 {
                    floor[i] = floor[i].max(((e[i] - exact[i]) / exact[i]).abs());
                }
            }
        }
        floor
    }

    fn check_monomial_bar(n: usize, first: usize) {
        let (k, m) = monomial_bar(n, first);
        let exact = dd_pencil_eigenvalues(&to_dd(&k), &to_dd(&m));
        let floor = rounding_floor(&k, &m, &exact);
        let kf = Mat::<f64>::from_fn(n, n, |i, j| k[i][j]);
        let mf = Mat::<f64>::from_fn(n, n, |i, j| m[i][j]);
        let sv = mf.as_ref().singular_values().unwrap();
        eprintln!(
            "monomial bar, {n} terms from x^{first}: cond(M) ~ {:.1e}",
            sv[0] / sv[n - 1]
        );
        let fmt = |v: &[f64]| {
            v.iter()
                .map(|e| format!("{e:.0e}"))
                .collect::<Vec<_>>()
                .join(" ")
        };
        eprintln!(
            "  f64 rounding floor  {}",
            fmt(&floor[first.max(1) - first..])
        );
        for scaling in [
            MassScaling::None,
            MassScaling::Diagonal,
            MassScaling::DiagonalPow2,
        ] {
            let Ok((vals, x)) = sym_generalized_eig_with(kf.as_ref(), mf.as_ref(), scaling) else {
                eprintln!("  {scaling:?}: Err");
                assert_eq!(scaling, MassScaling::Diagonal);
                continue;
            };
            let err: Vec<f64> = (0..n)
                .map(|i| {
                    if exact[i] == 0.0 {
                        vals[i].abs()
                    } else {
                        ((vals[i] - exact[i]) / exact[i]).abs()
                    }
                })
                .collect();
            let mut xmx_low = 0.0_f64;
            for a in 0..4 {
                for b in 0..4 {
                    let mut s = dd(0.0);
                    for i in 0..n {
                        for j in 0..n {
                            s = s + dd(x[(i, a)]) * dd(m[i][j]) * dd(x[(j, b)]);
                        }
                    }
                    let target = if a == b { 1.0 } else { 0.0 };
                    xmx_low = xmx_low.max((s - dd(target)).0.abs());
                }
            }
            eprintln!(
                "  {:<13} {}; |XtMX - I| of modes 1-4 {xmx_low:.0e}",
                format!("{scaling:?}"),
                fmt(&err[first.max(1) - first..])
            );
            assert!(vals.windows(2).all(|w| w[0] <= w[1]));
            if scaling != MassScaling::Diagonal {
                for i in 0..n {
                    assert!(
                        err[i] <= 2.0 * floor[i] + 1e-13,
                        "mode {i}: {} vs floor {}",
                        err[i],
                        floor[i]
                    );
                }
                assert!(err[..4].iter().all(|&e| e < 1e-7));
                assert!(xmx_low < 1e-8);
            }
        }
    }

    #[test]
    fn hilbert_mass_size_12() {
        check_monomial_bar(12, 0);
    }

    #[test]
    fn clamped_monomial_bar_size_12() {
        check_monomial_bar(12, 1);
    }

    /// 1/κ₂ after the Jacobi scaling: units of the coordinates drop out
    /// (up to the power-of-two rounding of D),
    /// the 2 × 2 correlation matrix [1 c; c 1] has (1 − c)/(1 + c), and a
    /// matrix that is not positive definite has 0.
    #[test]
    fn symmetric_rcond_is_unit_free_and_exact() {
        let diagonal = |a: f64, b: f64| {
            Mat::<f64>::from_fn(2, 2, move |i, j| if i == j { [a, b][i] } else { 0.0 })
        };
        let exact = diagonal(2f64.powi(-20), 2f64.powi(20));
        assert_eq!(symmetric_rcond(exact.as_ref()), Ok(1.0));
        // D is rounded to powers of two: each scaled diagonal entry lies in [1/2, 2].
        let r = symmetric_rcond(diagonal(1e-6, 1e6).as_ref()).unwrap();
        assert!(r >= 0.25, "{r}");
        let c = 0.5;
        let corr = Mat::<f64>::from_fn(2, 2, |i, j| if i == j { 4.0 } else { 4.0 * c });
        let r = symmetric_rcond(corr.as_ref()).unwrap();
        assert!((r - (1.0 - c) / (1.0 + c)).abs() < 1e-15, "{r}");
        let indefinite = Mat::<f64>::from_fn(2, 2, |i, j| if i == j { 1.0 } else { 2.0 });
        assert_eq!(symmetric_rcond(indefinite.as_ref()), Ok(0.0));
        let zero_diagonal = Mat::<f64>::from_fn(2, 2, |i, j| if i == j { 0.0 } else { 1.0 });
        assert_eq!(symmetric_rcond(zero_diagonal.as_ref()), Ok(0.0));
        let (_, m) = monomial_bar(10, 1);
        let m = Mat::<f64>::from_fn(10, 10, |i, j| m[i][j]);
        assert!(symmetric_rcond(m.as_ref()).unwrap() < 1e-12);
    }

    #[test]
    fn pow2_scaling_is_bitwise_neutral() {
        let (k, m) = monomial_bar(10, 1);
        let kf = Mat::<f64>::from_fn(10, 10, |i, j| k[i][j]);
        let mf = Mat::<f64>::from_fn(10, 10, |i, j| m[i][j]);
        let (a, xa) =
            sym_generalized_eig_with(kf.as_ref(), mf.as_ref(), MassScaling::None).unwrap();
        let (b, xb) =
            sym_generalized_eig_with(kf.as_ref(), mf.as_ref(), MassScaling::DiagonalPow2).unwrap();
        assert_eq!(a, b);
        assert_eq!(xa, xb);
    }

    fn entry() -> impl proptest::strategy::Strategy<Value = f64> {
        use proptest::prelude::*;
        prop_oneof![
            6 => -10.0..10.0f64,
            1 => Just(0.0),
            1 => prop_oneof![Just(f64::NAN), Just(f64::INFINITY), Just(f64::NEG_INFINITY)],
            1 => prop_oneof![Just(1e300), Just(-1e-300), Just(5e-324), Just(f64::MAX)],
        ]
    }

    fn matrix(n: usize, v: &[f64]) -> Mat<f64> {
        Mat::from_fn(n, n, |i, j| v[i * n + j])
    }

    proptest::proptest! {
        #[test]
        fn never_panics(n in 0usize..6, v in proptest::collection::vec(entry(), 72)) {
            let a = matrix(n, &v);
            let b = matrix(n, &v[36..]);
            let z = Mat::<c64>::from_fn(n, n, |i, j| c(a[(i, j)], b[(i, j)]));
            if let Ok(e) = eig_real(a.as_ref()) {
                proptest::prop_assert!(all_finite(e.vectors.as_ref()) && e.values.len() == n);
            }
            if let Ok(e) = eig_complex(z.as_ref()) {
                proptest::prop_assert!(all_finite(e.vectors.as_ref()));
            }
            if let Ok(x) = solve_real(a.as_ref(), b.as_ref()) {
                proptest::prop_assert!(all_finite(x.as_ref()));
            }
            if let Ok(x) = solve_complex(z.as_ref(), z.as_ref()) {
                proptest::prop_assert!(all_finite(x.as_ref()));
            }
            let mt = Mat::<f64>::from_fn(n, n, |i, j| b[(i, j)] + b[(j, i)] + if i == j { 40.0 } else { 0.0 });
            for m in [&b, &mt] {
                if let Ok((vals, x)) = sym_generalized_eig(a.as_ref(), m.as_ref()) {
                    proptest::prop_assert!(all_finite(x.as_ref()) && vals.windows(2).all(|w| w[0] <= w[1]));
                }
            }
            let mut bal = z.clone();
            let d = balance(&mut bal);
            proptest::prop_assert_eq!(d.len(), n);
        }
    }
}
