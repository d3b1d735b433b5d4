//! Newton steps on one eigenpair of a matrix polynomial T(s) = A₀ + s A₁ +
//! s² A₂: the local iteration of a tracked root, one LU per step instead of a
//! full eigen decomposition.
//!
//! Newton's method on T(s) v = 0 with the normalisation wᴴv = 1 (nonlinear
//! inverse iteration, Ruhe 1973): u = T(s)⁻¹ T′(s) v, s ← s − 1/(wᴴu),
//! v ← u/(wᴴu). It converges quadratically to a simple eigenvalue from a
//! start near it, such as the root at the previous sweep point or the
//! previous frequency iterate.

use faer::linalg::solvers::Solve;
use faer::{c64, Mat, Scale};

/// A matrix polynomial in the eigenvalue s.
pub struct Polynomial {
    pub a0: Mat<c64>,
    pub a1: Mat<c64>,
    /// Absent for a linear pencil.
    pub a2: Option<Mat<c64>>,
}

/// Newton steps allowed for one eigenpair.
const STEPS: usize = 12;

/// |Δs| ≤ this · |s| ends the steps: convergence being quadratic, the
/// eigenvalue after that step is good to about the square, round-off.
const TOLERANCE: f64 = 1e-8;

impl Polynomial {
    fn at(&self, s: c64) -> Mat<c64> {
        let n = self.a0.nrows();
        match &self.a2 {
            Some(a2) => Mat::from_fn(n, n, |i, j| {
                (a2[(i, j)] * s + self.a1[(i, j)]) * s + self.a0[(i, j)]
            }),
            None => Mat::from_fn(n, n, |i, j| self.a1[(i, j)] * s + self.a0[(i, j)]),
        }
    }

    /// T′(s) v.
    fn derivative_times(&self, s: c64, v: &Mat<c64>) -> Mat<c64> {
        match &self.a2 {
            Some(a2) => &self.a1 * v + Scale(2.0 * s) * (a2 * v),
            None => &self.a1 * v,
        }
    }

    /// The eigenpair nearest (s, v), converged by Newton steps; `None` where
    /// the steps do not settle or leave the finite numbers. `steps` counts
    /// the steps taken (one LU each).
    pub fn eigenpair(&self, mut s: c64, v: &[c64], steps: &mut usize) -> Option<(c64, Vec<c64>)> {
        let n = self.a0.nrows();
        if v.len() != n || n == 0 {
            return None;
        }
        let scale: f64 = v.iter().map(|z| z.norm_sqr()).sum();
        if !(scale > 0.0 && scale.is_finite()) {
            return None;
        }
        // w = v₀/‖v₀‖², so that wᴴv₀ = 1.
        let w: Vec<c64> = v.iter().map(|z| z / scale).collect();
        let mut v = Mat::from_fn(n, 1, |i, _| v[i]);
        for _ in 0..STEPS {
            *steps += 1;
            let mut u = self.derivative_times(s, &v);
            self.at(s).partial_piv_lu().solve_in_place(u.as_mut());
            let wu: c64 = (0..n).map(|i| w[i].conj() * u[(i, 0)]).sum();
            if !(wu.re.is_finite() && wu.im.is_finite()) || wu == c64::new(0.0, 0.0) {
                return None;
            }
            let step = wu.inv();
            s -= step;
            v = Scale(step) * u;
            if !(s.re.is_finite() && s.im.is_finite()) {
                return None;
            }
            if step.norm() <= TOLERANCE * s.norm() {
                return Some((s, (0..n).map(|i| v[(i, 0)]).collect()));
            }
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A damped two-mass chain: every eigenvalue of the quadratic from a
    /// start 5 % off converges to the companion matrix's eigenvalue.
    #[test]
    fn newton_reaches_the_eigenvalues_of_a_quadratic() {
        let real = |rows: [[f64; 2]; 2]| Mat::from_fn(2, 2, |i, j| c64::new(rows[i][j], 0.0));
        let m = [[2.0, 0.0], [0.0, 1.0]];
        let c = [[0.3, -0.1], [-0.1, 0.1]];
        let k = [[6.0, -2.0], [-2.0, 4.0]];
        let t = Polynomial {
            a0: real(k),
            a1: real(c),
            a2: Some(real(m)),
        };
        // The state matrix [0 I; −M⁻¹K −M⁻¹C] by its own eigen solve.
        let a = Mat::<f64>::from_fn(4, 4, |i, j| match (i, j) {
            (0, 2) | (1, 3) => 1.0,
            (2..=3, 0..=1) => -k[i - 2][j] / m[i - 2][i - 2],
            (2..=3, 2..=3) => -c[i - 2][j - 2] / m[i - 2][i - 2],
            _ => 0.0,
        });
        let eig = crate::linalg::eig_real(a.as_ref()).expect("a small real eigenproblem");
        for (i, &p) in eig.values.iter().enumerate() {
            let v: Vec<c64> = (0..2).map(|r| eig.vectors[(r, i)]).collect();
            let mut steps = 0;
            let (s, x) = t
                .eigenpair(p * 1.05, &v, &mut steps)
                .expect("Newton converges");
            assert!(
                steps <= 6,
                "{steps} steps: quadratic convergence from 5 % off"
            );
            assert!((s - p).norm() <= 1e-10 * p.norm(), "{s} against {p}");
            let residual = t.at(s) * Mat::from_fn(2, 1, |i, _| x[i]);
            let size: f64 = x.iter().map(|z| z.norm()).fold(0.0, f64::max);
            assert!(residual.norm_l2() <= 1e-10 * size * 10.0);
        }
    }
}
