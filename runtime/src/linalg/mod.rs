//! Dense linear algebra for the flutter solvers, on top of faer.
//!
//! Every routine checks its input (shape, NaN/Inf) and its output and returns
//! a [`LinalgError`] rather than panicking. Callers run many small solves in
//! parallel with rayon, so faer itself must run single-threaded: nested
//! parallelism would only oversubscribe the cores. The low-level
//! `faer::linalg` entry points (factorisations, eigensolvers, triangular
//! solves) take a `Par` argument and have no form that reads the global
//! setting; this module passes them [`Par::Seq`] explicitly, so that its
//! results never depend on whether [`single_threaded`] was called. Plain
//! products use faer's operators, which read the global setting.
//!
//! What faer does not provide is kept here: the diagonal balancing of a
//! non-symmetric (real or complex) matrix before its eigensolve (faer has no
//! `gebal`), and the symmetric-definite pencil `K x = λ M x` composed from
//! faer's Cholesky, triangular solves and symmetric eigensolver (faer 0.24
//! defines a `SelfAdjointGevdError` but no symmetric-definite solver, and its
//! general QZ would give up the real, sorted eigenvalues and the
//! M-orthonormal eigenvectors).

use faer::{c64, Mat, MatRef, Par};
use std::fmt;

mod balance;
mod eigen;
mod expm;
mod generalized;
mod solve;
mod symmetric;
#[cfg(test)]
pub(crate) mod test_util;

pub use balance::balance;
pub use eigen::{eig_complex, eig_real, eigen_solves, eigenvalues_complex};
pub use expm::expm;
pub use generalized::{generalized_eig_complex, generalized_eigenvalues_complex};
pub use solve::{solve_complex, solve_real};
pub use symmetric::{sym_generalized_eig, symmetric_rcond};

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
    /// |x|², without the scaling of |x| (may overflow or underflow).
    fn abs2(self) -> f64;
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
    fn abs2(self) -> f64 {
        self * self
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
    fn abs2(self) -> f64 {
        self.re * self.re + self.im * self.im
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

/// 2-norm of a sequence from the plain sum of squares where that is safe
/// (neither overflowed nor so small that underflow could matter), from the
/// scaled [`norm2`] of the moduli otherwise.
fn norm2_fast<T: Scalar>(values: impl Iterator<Item = T> + Clone) -> f64 {
    let sum: f64 = values.clone().map(Scalar::abs2).sum();
    if sum.is_finite() && sum > SAFE_SUM_OF_SQUARES {
        sum.sqrt()
    } else {
        norm2(values.map(Scalar::modulus))
    }
}

/// |x| as √(|x|²) where the square neither overflows nor underflows (to a
/// rounding error of the scaled modulus, without its hypot), else |x|.
fn modulus_fast(x: c64) -> f64 {
    let square = x.abs2();
    if square.is_finite() && square > SAFE_SUM_OF_SQUARES {
        square.sqrt()
    } else {
        x.modulus()
    }
}

/// Below this a sum of squares may have lost accuracy to underflow (and zero
/// is left to the scaled norm too, which returns it exactly).
const SAFE_SUM_OF_SQUARES: f64 = 1e-250;

/// The power of two nearest to `x` (> 0, finite) on a log scale,
/// 2^round(log₂ x), so that scaling by it is exact; exponents clamped to
/// ±1000. A normal `x = μ 2^e` (μ ∈ [1, 2)) gives 2^e below μ = √2 and
/// 2^(e+1) from it, read off the bits (no logarithm: the equilibration of
/// every pencil takes 2n of these).
fn pow2_near(x: f64) -> f64 {
    let e = if x.is_normal() && x > 0.0 {
        let bits = x.to_bits();
        let e = ((bits >> 52) & 0x7ff) as i32 - 1023;
        let mantissa = f64::from_bits((bits & ((1 << 52) - 1)) | (1023 << 52));
        if mantissa >= std::f64::consts::SQRT_2 {
            e + 1
        } else {
            e
        }
    } else {
        x.log2().round().clamp(-1000.0, 1000.0) as i32
    };
    2.0_f64.powi(e.clamp(-1000, 1000))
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

/// Sets faer's global parallelism to [`Par::Seq`], once per process (later
/// calls return at once). Call it before a rayon sweep, or at the start of
/// `main`: it makes faer's high-level operations (`Mat * Mat`, `Mat::eigen`,
/// …, and [`product`]) single-threaded, as the low-level calls of this module
/// always are. With faer built without its `rayon` feature (as now) `Par::Seq`
/// is the only setting, so this only guards against that feature being
/// switched on.
pub fn single_threaded() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| faer::set_global_parallelism(Par::Seq));
}

/// A·B, with faer's global parallelism setting (see [`single_threaded`]).
pub fn product(a: MatRef<'_, f64>, b: MatRef<'_, f64>) -> Mat<f64> {
    a * b
}

#[cfg(test)]
mod tests {
    use super::*;
    use test_util::*;

    /// 2^round(log₂ x) from the bits: a power of two within a factor √2 of
    /// x, the logarithm's answer away from the midpoint μ = √2, and the
    /// clamped exponent outside the normal range.
    #[test]
    fn nearest_power_of_two() {
        let mut rng = Rng(5);
        for _ in 0..20000 {
            let x = 10f64.powf(300.0 * rng.next()) * (1.0 + rng.next().abs());
            let p = pow2_near(x);
            let ratio = x / p;
            assert_eq!(p.to_bits() & ((1 << 52) - 1), 0, "{x}: {p}");
            assert!((std::f64::consts::FRAC_1_SQRT_2..std::f64::consts::SQRT_2).contains(&ratio));
            if (ratio.log2().abs() - 0.5).abs() > 1e-9 {
                assert_eq!(p, 2.0_f64.powi(x.log2().round() as i32), "{x}");
            }
        }
        let sqrt2 = std::f64::consts::SQRT_2;
        assert_eq!(pow2_near(sqrt2 * 8.0), 16.0);
        assert_eq!(pow2_near(sqrt2 * 8.0 * (1.0 - 1e-15)), 8.0);
        assert_eq!(pow2_near(1.0), 1.0);
        assert_eq!(pow2_near(f64::MAX), 2.0_f64.powi(1000));
        assert_eq!(pow2_near(1e-310), 2.0_f64.powi(-1000));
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
            let zb = Mat::<c64>::from_fn(n, n, |i, j| c(b[(i, j)], a[(j, i)]));
            if let Ok(e) = generalized_eig_complex(z.as_ref(), zb.as_ref()) {
                proptest::prop_assert!(all_finite(e.vectors.as_ref()) && e.values.len() == n);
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
