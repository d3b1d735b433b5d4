//! Helpers shared by the tests of the linalg modules (and, for the
//! double-double reference, of the structure).

use super::*;
use faer::{c64, Mat, MatRef};

/// Deterministic uniform numbers in [-1, 1) (xorshift64*).
pub(crate) struct Rng(pub(crate) u64);
impl Rng {
    pub(crate) fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let v = self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11;
        v as f64 / (1u64 << 52) as f64 - 1.0
    }
}

pub(crate) fn c(re: f64, im: f64) -> c64 {
    c64::new(re, im)
}

pub(crate) fn mul<T: Scalar>(a: MatRef<'_, T>, b: MatRef<'_, T>) -> Mat<T> {
    a * b
}

pub(crate) fn fro<T: Scalar>(a: MatRef<'_, T>) -> f64 {
    norm2((0..a.ncols()).flat_map(|j| (0..a.nrows()).map(move |i| a[(i, j)].modulus())))
}

/// Largest ‖A v − λ v‖ / (‖A‖_F ‖v‖) over all eigenpairs.
pub(crate) fn worst_residual(a: MatRef<'_, c64>, e: &Eigen) -> f64 {
    let av = mul(a, e.vectors.as_ref());
    let n = a.nrows();
    (0..n)
        .map(|j| {
            let r = norm2((0..n).map(|i| (av[(i, j)] - e.values[j] * e.vectors[(i, j)]).modulus()));
            let v = norm2((0..n).map(|i| e.vectors[(i, j)].modulus()));
            r / (fro(a) * v)
        })
        .fold(0.0, f64::max)
}

pub(crate) fn to_c(a: MatRef<'_, f64>) -> Mat<c64> {
    Mat::from_fn(a.nrows(), a.ncols(), |i, j| c(a[(i, j)], 0.0))
}

/// Largest relative distance from each expected value to the computed
/// values, matched one to one (greedy, nearest first).
pub(crate) fn worst_rel_error(expected: &[c64], got: &[c64]) -> f64 {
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
pub(crate) fn reflector<T: Scalar>(u: &[T]) -> Mat<T> {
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
pub(crate) fn known_real(rng: &mut Rng) -> (Mat<f64>, Vec<c64>) {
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

pub(crate) fn known_complex(rng: &mut Rng) -> (Mat<c64>, Vec<c64>) {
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
pub(crate) fn badly_scaled<T: Scalar>(a: MatRef<'_, T>) -> Mat<T> {
    let n = a.nrows();
    let d: Vec<f64> = (0..n)
        .map(|i| 10f64.powf(-6.0 + 12.0 * i as f64 / (n - 1) as f64))
        .collect();
    Mat::from_fn(n, n, |i, j| a[(i, j)].scaled(d[i] / d[j]))
}

/// faer's double-double (qd's `Quad`, ~31 digits) for reference solutions.
pub(crate) type Dd = faer::fx128;

pub(crate) fn dd(x: f64) -> Dd {
    Dd::from_f64(x)
}

fn dd_sqrt(a: Dd) -> Dd {
    if a.0 <= 0.0 {
        return dd(0.0);
    }
    a.sqrt()
}

/// Eigenvalues of the pencil (K, M) in double-double: Cholesky, the
/// reduction to L⁻¹ K L⁻ᵀ, and cyclic Jacobi, all in ~32 digits.
pub(crate) fn dd_pencil_eigenvalues(k: &[Vec<Dd>], m: &[Vec<Dd>]) -> Vec<f64> {
    let n = k.len();
    let mut l = vec![vec![dd(0.0); n]; n];
    for j in 0..n {
        for i in j..n {
            let mut s = m[i][j];
            for (a, b) in l[i][..j].iter().zip(&l[j][..j]) {
                s -= *a * *b;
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
                    s -= *lp * prev[col];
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
                    (-1.0, -theta)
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
