//! Theodorsen's lift deficiency function and the Jones approximation of
//! Wagner's indicial function.
//!
//! * Thesis eq. 2-8: `C(k) = F + iG = H1⁽²⁾(k) / (H1⁽²⁾(k) + i H0⁽²⁾(k))`,
//!   with the Hankel functions of the second kind `Hn⁽²⁾ = Jn − i Yn`
//!   (harmonic time dependence `e^{iωt}`, reduced frequency `k = bω/U`).
//! * Thesis eqs. 2-16..2-18: Jones' approximation of Wagner's function,
//!   `φ(s) = 1 − C1 e^{−ε1 s} − C2 e^{−ε2 s}` with `s = Ut/b`.

use num_complex::Complex64;

/// Complex double, as used throughout aeroflutter.
#[allow(non_camel_case_types)]
pub type c64 = Complex64;

/// Jones' first Wagner coefficient `C1` (thesis eq. 2-18).
pub const JONES_C1: f64 = 0.165;
/// Jones' second Wagner coefficient `C2` (thesis eq. 2-18).
pub const JONES_C2: f64 = 0.335;
/// Jones' first Wagner decay rate `ε1`, per unit reduced time `s = Ut/b` (eq. 2-18).
pub const JONES_EPS1: f64 = 0.0455;
/// Jones' second Wagner decay rate `ε2`, per unit reduced time `s = Ut/b` (eq. 2-18).
pub const JONES_EPS2: f64 = 0.3;

/// Euler–Mascheroni constant γ.
const EULER_GAMMA: f64 = 0.577_215_664_901_532_9;

/// Below this |k| the small-argument expansion is used (its neglected terms
/// are O(k² ln²k) < 1e-21 here).
const SMALL_K: f64 = 1e-12;

/// Above this |k| the large-argument expansion is used (neglected terms
/// O(1/k²) < 1e-20 here).
const LARGE_K: f64 = 1e10;

fn nan_c64() -> c64 {
    c64::new(f64::NAN, f64::NAN)
}

/// Theodorsen's lift deficiency function `C(k) = F(k) + i G(k)` (thesis eq. 2-8).
///
/// `C(k) = H1⁽²⁾(k) / (H1⁽²⁾(k) + i H0⁽²⁾(k))`, `Hn⁽²⁾ = Jn − i Yn`, evaluated
/// with libm's `j0, j1, y0, y1`. On k ∈ [1e-4, 20] it agrees to 2.2e-16
/// with an independent Bessel evaluation (Miller recurrence + Neumann
/// series, in the tests).
///
/// * `k = 0` returns exactly 1 (steady flow);
/// * `k < 0` returns `conj(C(−k))` (real time signals);
/// * `0 < |k| < 1e-12` uses `C ≈ 1/(1 + πk/2 − i k (ln(k/2) + γ))`;
/// * `|k| > 1e10` uses `C ≈ 1/(2 + i/(2k))` (→ 1/2 as k → ∞);
/// * non-finite `k` (including ±∞) returns NaN + i NaN.
pub fn theodorsen(k: f64) -> c64 {
    if !k.is_finite() {
        return nan_c64();
    }
    if k < 0.0 {
        return theodorsen(-k).conj();
    }
    if k == 0.0 {
        return c64::new(1.0, 0.0);
    }
    if k < SMALL_K {
        let l = k.ln() - std::f64::consts::LN_2 + EULER_GAMMA;
        return c64::new(1.0, 0.0) / c64::new(1.0 + 0.5 * std::f64::consts::PI * k, -k * l);
    }
    if k > LARGE_K {
        return c64::new(1.0, 0.0) / c64::new(2.0, 0.5 / k);
    }
    let h0 = c64::new(libm::j0(k), -libm::y0(k));
    let h1 = c64::new(libm::j1(k), -libm::y1(k));
    h1 / (h1 + c64::i() * h0)
}

/// dC/dk of Theodorsen's function for k > 0 in the range of the Bessel
/// evaluation of [`theodorsen`]: with H₀′ = −H₁ and H₁′ = H₀ − H₁/k,
///   dC/dk = i (H₀² − H₀H₁/k + H₁²) / (H₁ + iH₀)²,
/// NaN outside [1e-12, 1e10] (the p-k sensitivities need it at the flutter
/// point's k only).
pub fn theodorsen_derivative(k: f64) -> c64 {
    if !(SMALL_K..=LARGE_K).contains(&k) {
        return nan_c64();
    }
    let h0 = c64::new(libm::j0(k), -libm::y0(k));
    let h1 = c64::new(libm::j1(k), -libm::y1(k));
    let d = h1 + c64::i() * h0;
    c64::i() * (h0 * h0 - h0 * h1 / k + h1 * h1) / (d * d)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// Lift deficiency implied by the Jones approximation of Wagner's function
    /// (thesis eqs. 2-16..2-18).
    ///
    /// Harmonic forcing `w = ŵ e^{iks}` through the Duhamel integral of eq. 2-11
    /// with `φ(s) = 1 − C1 e^{−ε1 s} − C2 e^{−ε2 s}` gives
    /// `C_J(k) = 1 − C1·ik/(ik + ε1) − C2·ik/(ik + ε2)`.
    /// This is an approximation of the same function as [`theodorsen`]: it is
    /// within 1.5e-2 of it on k ∈ [0, 2] (measured maximum |C_J − C| =
    /// 1.45e-2 at k ≈ 0.41), exact at k = 0 (value 1) and k → ∞ (value 1/2).
    /// Non-finite `k` returns NaN; `k < 0` gives `conj(C_J(−k))` by construction.
    fn jones_wagner_c(k: f64) -> c64 {
        if !k.is_finite() {
            return nan_c64();
        }
        let ik = c64::new(0.0, k);
        c64::new(1.0, 0.0) - JONES_C1 * ik / (ik + JONES_EPS1) - JONES_C2 * ik / (ik + JONES_EPS2)
    }

    /// Independent Bessel reference: Miller's backward recurrence for
    /// J_0..J_{2K+1}, normalised by J0 + 2ΣJ_{2k} = 1 (A&S 9.1.46), then
    /// Neumann series for Y0 (A&S 9.1.88) and its derivative for Y1 = −Y0'.
    /// Returns (J0, J1, Y0, Y1).
    fn bessel_reference(x: f64) -> (f64, f64, f64, f64) {
        let start = 2 * ((x + 40.0 + (60.0 * x).sqrt()) as usize / 2 + 2);
        let mut j = vec![0.0_f64; start + 2];
        j[start] = 1e-30;
        for n in (1..=start).rev() {
            j[n - 1] = 2.0 * n as f64 / x * j[n] - j[n + 1];
            if j[n - 1].abs() > 1e200 {
                for v in j.iter_mut() {
                    *v *= 1e-200;
                }
            }
        }
        let norm: f64 = j[0] + 2.0 * j.iter().skip(2).step_by(2).sum::<f64>();
        for v in j.iter_mut() {
            *v /= norm;
        }
        let l = (0.5 * x).ln() + EULER_GAMMA;
        let mut s0 = 0.0;
        let mut s1 = 0.0;
        let mut kk = 1;
        while 2 * kk < start {
            let sign = if kk % 2 == 0 { 1.0 } else { -1.0 };
            s0 += sign * j[2 * kk] / kk as f64;
            s1 += sign * (j[2 * kk - 1] - j[2 * kk + 1]) / kk as f64;
            kk += 1;
        }
        let y0 = 2.0 / PI * (l * j[0] - 2.0 * s0);
        let y1 = -2.0 / PI * (j[0] / x - l * j[1] - s1);
        (j[0], j[1], y0, y1)
    }

    fn theodorsen_reference(k: f64) -> c64 {
        let (j0, j1, y0, y1) = bessel_reference(k);
        let h0 = c64::new(j0, -y0);
        let h1 = c64::new(j1, -y1);
        h1 / (h1 + c64::i() * h0)
    }

    #[test]
    fn reference_bessel_matches_known_values() {
        // A&S table 9.1 values at x = 1.
        let (j0, j1, y0, y1) = bessel_reference(1.0);
        assert!((j0 - 0.765_197_686_557_966_6).abs() < 1e-14);
        assert!((j1 - 0.440_050_585_744_933_5).abs() < 1e-14);
        assert!((y0 - 0.088_256_964_215_676_96).abs() < 1e-14);
        assert!((y1 + 0.781_212_821_300_288_7).abs() < 1e-14);
    }

    #[test]
    fn matches_independent_reference() {
        let ks = [
            1e-4, 1e-3, 0.01, 0.05, 0.1, 0.2, 0.3, 0.5, 0.8, 1.0, 1.5, 2.0, 3.0, 5.0, 7.5, 10.0,
            15.0, 20.0,
        ];
        let mut worst = 0.0_f64;
        for &k in &ks {
            let e = (theodorsen(k) - theodorsen_reference(k)).norm();
            worst = worst.max(e);
            assert!(e < 1e-10, "k = {k}: |C - C_ref| = {e:e}");
        }
        println!("theodorsen vs Miller/Neumann reference: max error {worst:e}");
    }

    #[test]
    fn published_values() {
        // Bisplinghoff, Ashley & Halfman table 5-1 (4 decimals).
        let c = theodorsen(0.1);
        assert!(
            (c.re - 0.8319).abs() < 5e-5 && (c.im + 0.1723).abs() < 5e-5,
            "{c}"
        );
        let c = theodorsen(0.5);
        assert!(
            (c.re - 0.5979).abs() < 5e-5 && (c.im + 0.1507).abs() < 5e-5,
            "{c}"
        );
        let c = theodorsen(1.0);
        assert!(
            (c.re - 0.5394).abs() < 5e-5 && (c.im + 0.1003).abs() < 5e-5,
            "{c}"
        );
    }

    /// The closed-form dC/dk is the slope of C(k): a central difference
    /// with step 1e-5 k (truncation ~1e-10) agrees to 1e-8.
    #[test]
    fn derivative_is_the_slope() {
        for k in [0.01, 0.1, 0.43, 1.0, 3.0, 12.0] {
            let h = 1e-5 * k;
            let fd = (theodorsen(k + h) - theodorsen(k - h)) / (2.0 * h);
            let d = theodorsen_derivative(k);
            assert!(
                (d - fd).norm() < 1e-8 * d.norm().max(1e-3),
                "k = {k}: {d} vs {fd}"
            );
        }
    }

    #[test]
    fn limits() {
        assert_eq!(theodorsen(0.0), c64::new(1.0, 0.0));
        assert!((theodorsen(1e-8) - 1.0).norm() < 1e-6);
        assert!((theodorsen(1e4) - 0.5).norm() < 1e-4);
        // Large-k expansion G ≈ −1/(8k).
        let c = theodorsen(1e4);
        assert!((c.im + 1.0 / 8e4).abs() < 1e-9);
    }

    #[test]
    fn branch_continuity() {
        for &k in &[SMALL_K, LARGE_K] {
            let lo = theodorsen(k * (1.0 - 1e-9));
            let hi = theodorsen(k * (1.0 + 1e-9));
            assert!((lo - hi).norm() < 1e-13, "k = {k}: {lo} vs {hi}");
        }
    }

    #[test]
    fn symmetry_and_non_finite() {
        for &k in &[1e-13, 0.3, 4.0, 1e11] {
            assert_eq!(theodorsen(-k), theodorsen(k).conj());
            assert_eq!(jones_wagner_c(-k), jones_wagner_c(k).conj());
        }
        for &k in &[f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert!(theodorsen(k).re.is_nan() && theodorsen(k).im.is_nan());
            assert!(jones_wagner_c(k).re.is_nan());
        }
        for &k in &[f64::MIN_POSITIVE, 5e-324, 1e-300, 1e300, f64::MAX] {
            let c = theodorsen(k);
            assert!(c.re.is_finite() && c.im.is_finite(), "k = {k}: {c}");
        }
    }

    #[test]
    fn jones_approximates_theodorsen() {
        assert_eq!(jones_wagner_c(0.0), c64::new(1.0, 0.0));
        assert!((jones_wagner_c(1e9) - 0.5).norm() < 1e-9);
        let mut worst = (0.0_f64, 0.0_f64);
        for i in 0..=2000 {
            let k = 2.0 * i as f64 / 2000.0;
            let e = (jones_wagner_c(k) - theodorsen(k)).norm();
            if e > worst.0 {
                worst = (e, k);
            }
        }
        println!(
            "|C_Jones − C| on [0, 2]: max {:e} at k = {}",
            worst.0, worst.1
        );
        assert!(worst.0 < 1.5e-2);
    }
}
