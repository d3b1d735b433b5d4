//! The symmetric-definite pencil K x = λ M x and the conditioning of M.

use super::{all_finite, pow2_near, square_finite, LinalgError};
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::factor::{
    cholesky_in_place, cholesky_in_place_scratch, LltRegularization,
};
use faer::linalg::evd::{self_adjoint_evd, self_adjoint_evd_scratch, ComputeEigenvectors};
use faer::linalg::triangular_solve::{
    solve_lower_triangular_in_place, solve_upper_triangular_in_place,
};
use faer::{Mat, MatRef, Par};

/// Solves the free-vibration problem `K x = λ M x` (K symmetric, M symmetric
/// positive definite), the pencil scaled to `D K D`, `D M D` with
/// `D = diag(M)^-½` rounded to powers of two; see `sym_generalized_eig_with`.
///
/// The scaling is exact and Cholesky is scale-equivariant, so the result is
/// bitwise that of no scaling, but entries far from 1 (odd units) cannot
/// overflow or underflow. Measured on monomial-basis bars of 6–12 terms (mass
/// matrices of condition 1e9–3e17, exact integer data, double-double
/// reference; the tests' `check_monomial_bar`): each eigenvalue within the
/// spread that rounding the matrix entries to f64 causes anyway. The exact
/// `diag(M)^-½` is no better: mode by mode from 30× better to 100× worse, and
/// it fails (not positive definite) on the 12-term clamped bar, because the
/// scaled entries are rounded again.
pub fn sym_generalized_eig(
    k: MatRef<'_, f64>,
    m: MatRef<'_, f64>,
) -> Result<(Vec<f64>, Mat<f64>), LinalgError> {
    sym_generalized_eig_with(k, m, |mii| pow2_near(1.0 / mii.sqrt()))
}

/// Solves `K x = λ M x` for symmetric `K` and symmetric positive definite `M`.
///
/// Returns the eigenvalues in ascending order and the eigenvectors as columns,
/// normalised so that `xᵀ M x = 1`, with their largest entry positive. Only the
/// symmetric parts of `K` and `M` are used. Method: scaling, a symmetric
/// permutation `P` that puts the coordinates in ascending order of their
/// stiffness per mass `K_ii / M_ii`, Cholesky `P D M D Pᵀ = L Lᵀ`, the
/// symmetric eigenproblem of `C = L⁻¹ P D K D Pᵀ L⁻ᵀ` (symmetrised, so
/// rounding cannot make it non-symmetric) by [`jacobi_eigen`], then
/// `x = D Pᵀ L⁻ᵀ y`, with `D = diag(scale(M_ii))`.
///
/// Why the ordering and Jacobi: the eigenvalues of a bending–torsion beam
/// can span far more than 1/ε (EI/GJ = 1e12, or a 0.1 mm span, where the
/// bending stiffness per mass grows as L⁻⁴ and the torsion one as L⁻²). A
/// solver accurate to `ε λ_max` in absolute terms (Householder
/// tridiagonalisation and QR) then returns the soft family as zero or
/// noise. With the soft coordinates first, the rows of `L⁻¹` of a soft
/// coordinate involve only soft coordinates, so `C` is graded,
/// `|C_ij| ≲ √(C_ii C_jj)`, and is computed with errors relative to that
/// size; Jacobi's method with the stopping test `|c_pq| ≤ ε √(|c_pp c_qq|)`
/// finds the eigenvalues of such a positive definite matrix to high
/// relative accuracy (Demmel & Veselić, SIAM J. Matrix Anal. Appl. 13(4),
/// 1992), each to a few ulp of its own size rather than of λ_max. The
/// computed pairs are backward stable as before, so on ill-conditioned
/// mass matrices (monomial bases reach 1e16) the low modes stay accurate and
/// the high modes are as accurate as the f64 entries allow.
fn sym_generalized_eig_with(
    k: MatRef<'_, f64>,
    m: MatRef<'_, f64>,
    scale: fn(f64) -> f64,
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
        *di = scale(m[(i, i)]);
    }
    // perm[i]: the coordinate in position i, softest first (a stable sort:
    // equal ratios keep their order).
    let mut perm: Vec<usize> = (0..n).collect();
    perm.sort_by(|&i, &j| (k[(i, i)] / m[(i, i)]).total_cmp(&(k[(j, j)] / m[(j, j)])));
    let sym = |a: MatRef<'_, f64>, i: usize, j: usize| {
        let (p, q) = (perm[i], perm[j]);
        (0.5 * a[(p, q)] + 0.5 * a[(q, p)]) * d[p] * d[q]
    };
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
    let mut c = Mat::<f64>::from_fn(n, n, |i, j| 0.5 * (c[(i, j)] + c[(j, i)]));
    if !all_finite(c.as_ref()) {
        return Err(LinalgError::NonFinite);
    }
    let y = jacobi_eigen(&mut c)?;
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&i, &j| c[(i, i)].total_cmp(&c[(j, j)]));
    let mut u = Mat::<f64>::from_fn(n, n, |i, j| y[(i, order[j])]);
    solve_upper_triangular_in_place(l.transpose(), u.as_mut(), Par::Seq);
    let values: Vec<f64> = order.iter().map(|&i| c[(i, i)]).collect();
    let mut out = Mat::<f64>::zeros(n, n);
    for j in 0..n {
        let mut big = 0.0_f64;
        for i in 0..n {
            let v = u[(i, j)] * d[perm[i]];
            out[(perm[i], j)] = v;
            if v.abs() > big.abs() {
                big = v;
            }
        }
        if big < 0.0 {
            for i in 0..n {
                out[(i, j)] = -out[(i, j)];
            }
        }
    }
    if !values.iter().all(|v| v.is_finite()) || !all_finite(out.as_ref()) {
        return Err(LinalgError::NonFinite);
    }
    Ok((values, out))
}

/// Cyclic Jacobi rotations on the symmetric `a` until every off-diagonal
/// pair satisfies `|a_pq| ≤ ε √(|a_pp a_qq|)` (or is zero): the diagonal
/// of `a` is left holding the eigenvalues, and the returned orthogonal
/// matrix holds the eigenvectors as columns. The rotation angles are those
/// of Rutishauser's formulation (Golub & Van Loan, Algorithm 8.5.2,
/// `t = sign(θ)/(|θ| + √(1 + θ²))`), whose updates keep the relative
/// accuracy of graded matrices (see [`sym_generalized_eig_with`]).
fn jacobi_eigen(a: &mut Mat<f64>) -> Result<Mat<f64>, LinalgError> {
    /// Sweeps allowed: Jacobi converges quadratically, in 6–10 sweeps for
    /// the sizes of a beam model.
    const SWEEPS: usize = 60;
    let n = a.nrows();
    let mut v = Mat::<f64>::identity(n, n);
    for _ in 0..SWEEPS {
        let mut rotated = false;
        for p in 0..n {
            for q in p + 1..n {
                let apq = a[(p, q)];
                let (app, aqq) = (a[(p, p)], a[(q, q)]);
                if apq == 0.0 || apq.abs() <= f64::EPSILON * (app * aqq).abs().sqrt() {
                    continue;
                }
                rotated = true;
                let theta = (aqq - app) / (2.0 * apq);
                let t = if theta.abs() > 1e150 {
                    0.5 / theta
                } else {
                    theta.signum() / (theta.abs() + (1.0 + theta * theta).sqrt())
                };
                let cs = 1.0 / (1.0 + t * t).sqrt();
                let sn = t * cs;
                a[(p, p)] = app - t * apq;
                a[(q, q)] = aqq + t * apq;
                a[(p, q)] = 0.0;
                a[(q, p)] = 0.0;
                for r in (0..n).filter(|&r| r != p && r != q) {
                    let (arp, arq) = (a[(r, p)], a[(r, q)]);
                    a[(r, p)] = cs * arp - sn * arq;
                    a[(p, r)] = a[(r, p)];
                    a[(r, q)] = sn * arp + cs * arq;
                    a[(q, r)] = a[(r, q)];
                }
                for r in 0..n {
                    let (vrp, vrq) = (v[(r, p)], v[(r, q)]);
                    v[(r, p)] = cs * vrp - sn * vrq;
                    v[(r, q)] = sn * vrp + cs * vrq;
                }
            }
        }
        if !rotated {
            return Ok(v);
        }
    }
    Err(LinalgError::NoConvergence)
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

#[cfg(test)]
mod tests {
    use super::*;

    /// The scalings of the pencil compared (see [`sym_generalized_eig`]).
    #[derive(Clone, Copy, Debug, PartialEq, Eq)]
    enum MassScaling {
        None,
        Diagonal,
        DiagonalPow2,
    }

    impl MassScaling {
        fn scale(self) -> fn(f64) -> f64 {
            match self {
                MassScaling::None => |_| 1.0,
                MassScaling::Diagonal => |mii| 1.0 / mii.sqrt(),
                MassScaling::DiagonalPow2 => |mii| pow2_near(1.0 / mii.sqrt()),
            }
        }
    }
    use crate::linalg::test_util::*;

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
            let (vals, x) =
                sym_generalized_eig_with(k.as_ref(), m.as_ref(), scaling.scale()).unwrap();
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
                    kp[i][j] *= fk;
                    kp[j][i] = kp[i][j];
                    mp[i][j] *= fm;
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
            let Ok((vals, x)) = sym_generalized_eig_with(kf.as_ref(), mf.as_ref(), scaling.scale())
            else {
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
                            s += dd(x[(i, a)]) * dd(m[i][j]) * dd(x[(j, b)]);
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
            sym_generalized_eig_with(kf.as_ref(), mf.as_ref(), MassScaling::None.scale()).unwrap();
        let (b, xb) =
            sym_generalized_eig_with(kf.as_ref(), mf.as_ref(), MassScaling::DiagonalPow2.scale())
                .unwrap();
        assert_eq!(a, b);
        assert_eq!(xa, xb);
    }
}
