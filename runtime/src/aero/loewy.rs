//! Loewy's lift deficiency function for a hovering rotor with returning
//! shed wakes (thesis section 2.3.2, eqs. 2-9 and 2-10).
//!
//! `C(k,h,m) = [H1⁽²⁾ + 2 J1 W] / [H1⁽²⁾ + i H0⁽²⁾ + 2 (J1 + i J0) W]` (eq. 2-9),
//! `W(k,h,m) = [e^{kh + i2πm} − 1]⁻¹` (eq. 2-10), all Bessel/Hankel functions
//! evaluated at the reduced frequency `k = bω/U`, `Hn⁽²⁾ = Jn − i Yn`.
//! `h = 2π U_inflow / (Ω b Q)` is the dimensionless wake spacing and
//! `m = ω / (QΩ)` the frequency ratio (eq. 2-10).

use crate::aero::theodorsen::{c64, theodorsen};

/// Below this k the scaled Bessel products k·Hn, k·Jn use their leading
/// small-argument terms (neglected terms relatively O(k² ln k) < 1e-22).
const SMALL_K: f64 = 1e-12;

/// `kh` above which `W` is evaluated as `e^{−z}/(1 − e^{−z})`, `z = kh + i2πm`.
const W_FORM_KH: f64 = 1.0;

/// Euler–Mascheroni constant γ.
const EULER_GAMMA: f64 = 0.577_215_664_901_532_9;

fn nan_c64() -> c64 {
    c64::new(f64::NAN, f64::NAN)
}

/// Smith's complex division, safe for operands far from unit magnitude.
fn cdiv(a: c64, b: c64) -> c64 {
    if b.re.abs() >= b.im.abs() {
        let r = b.im / b.re;
        let d = b.re + b.im * r;
        c64::new((a.re + a.im * r) / d, (a.im - a.re * r) / d)
    } else {
        let r = b.re / b.im;
        let d = b.re * r + b.im;
        c64::new((a.re * r + a.im) / d, (a.im * r - a.re) / d)
    }
}

/// Fractional part of `m` about the nearest integer, in [−½, ½].
fn frac_about_integer(m: f64) -> f64 {
    m - m.round()
}

/// The factors of `C(k, h, m)` fixed by the frequency ratio `m` alone: the
/// phase `θ = 2π·(m − round(m))` of the returning wake layers (eq. 2-10) and
/// its sines and cosines. One harmonic motion has one `m` for every section
/// of a blade, so these are evaluated once per motion, not once per node.
#[derive(Clone, Copy, Debug)]
pub struct WakePhase {
    /// m.
    m: f64,
    /// `m` is an integer: the layers are in phase (the `k → 0` limit differs).
    in_phase: bool,
    /// `sin θ`, `cos θ` and `2 sin²(θ/2)`, for `D = e^{kh + iθ} − 1`.
    sin: f64,
    cos: f64,
    two_sin2_half: f64,
    /// `e^{−iθ}`, for `W = e^{−z}/(1 − e^{−z})`.
    rotation: c64,
    /// `D` at `kh = 0` (no inflow: every section's wake is at the blade).
    d_at_zero: c64,
}

impl WakePhase {
    pub fn new(m: f64) -> WakePhase {
        let frac = frac_about_integer(m);
        let half_theta = std::f64::consts::PI * frac;
        let (sin, cos) = (2.0 * half_theta).sin_cos();
        let sh = half_theta.sin();
        let theta = 2.0 * std::f64::consts::PI * frac;
        let mut phase = WakePhase {
            m,
            in_phase: frac == 0.0,
            sin,
            cos,
            two_sin2_half: 2.0 * sh * sh,
            rotation: c64::from_polar(1.0, -theta),
            d_at_zero: c64::new(0.0, 0.0),
        };
        phase.d_at_zero = phase.wake_denominator(0.0);
        phase
    }

    /// `D = e^{kh + i2πm} − 1` for `kh ≤ W_FORM_KH`, computed without
    /// cancellation: `Re D = expm1(kh) cos θ − 2 sin²(θ/2)`, `Im D = e^{kh} sin θ`.
    fn wake_denominator(&self, kh: f64) -> c64 {
        c64::new(
            libm::expm1(kh) * self.cos - self.two_sin2_half,
            kh.exp() * self.sin,
        )
    }

    /// [`loewy`]`(k, h, m)` at this phase's `m`.
    pub fn deficiency(&self, k: f64, h: f64) -> c64 {
        let m = self.m;
        if !k.is_finite() || !m.is_finite() || h.is_nan() || h < 0.0 {
            return nan_c64();
        }
        if k < 0.0 {
            return WakePhase::new(-m).deficiency(-k, h).conj();
        }
        if h == f64::INFINITY {
            return theodorsen(k);
        }
        if k == 0.0 {
            return if self.in_phase {
                c64::new(h / (h + std::f64::consts::PI), 0.0)
            } else {
                c64::new(1.0, 0.0)
            };
        }
        let kh = k * h;
        let (kh0, kh1, kj0, kj1) = scaled_bessel(k);
        let i = c64::i();
        if kh > W_FORM_KH {
            let e = (-kh).exp();
            if e == 0.0 {
                return theodorsen(k);
            }
            let emz = c64::new(e * self.rotation.re, e * self.rotation.im);
            let w = emz / (1.0 - emz);
            let num = kh1 + 2.0 * kj1 * w;
            let den = kh1 + i * kh0 + 2.0 * (kj1 + i * kj0) * w;
            return cdiv(num, den);
        }
        let d = if kh == 0.0 {
            self.d_at_zero
        } else {
            self.wake_denominator(kh)
        };
        if k < SMALL_K {
            // Divide numerator and denominator by s = max(|D|, k) so that
            // subnormal k and D near resonance cannot underflow to 0/0.
            let s = d.norm().max(k);
            let dn = d / s;
            let kn = k / s;
            let num = kh1 * dn + k * kn;
            let den = (kh1 + i * kh0) * dn + 2.0 * c64::new(0.5 * k * kn, kn);
            return cdiv(num, den);
        }
        let num = kh1 * d + 2.0 * kj1;
        let den = (kh1 + i * kh0) * d + 2.0 * c64::new(kj1, kj0);
        cdiv(num, den)
    }
}

/// The scaled Bessel/Hankel values `(k H0⁽²⁾, k H1⁽²⁾, k J0, k J1)` at `k > 0`.
fn scaled_bessel(k: f64) -> (c64, c64, f64, f64) {
    if k < SMALL_K {
        // J0 ≈ 1, J1 ≈ k/2, Y0 ≈ (2/π)(ln(k/2) + γ), Y1 ≈ −2/(πk).
        let y0 = std::f64::consts::FRAC_2_PI * (k.ln() - std::f64::consts::LN_2 + EULER_GAMMA);
        let kh0 = c64::new(k, -k * y0);
        let kh1 = c64::new(0.5 * k * k, std::f64::consts::FRAC_2_PI);
        (kh0, kh1, k, 0.5 * k * k)
    } else {
        let (j0, j1) = (libm::j0(k), libm::j1(k));
        let (y0, y1) = (libm::y0(k), libm::y1(k));
        (
            c64::new(k * j0, -k * y0),
            c64::new(k * j1, -k * y1),
            k * j0,
            k * j1,
        )
    }
}

/// Distance from Loewy's wake resonance: `|e^{|k|h + i2πm} − 1|` (the modulus
/// of the denominator of `W`, eq. 2-10), so `1/value = |W|` is the
/// amplification of the returning wake.
///
/// The value is 0 at exact resonance (`kh = 0` with integer `m`), small near
/// integer `m` with small `kh` (a caller should warn there: the lift
/// deficiency then tends to `J1/(J1 + iJ0)`, the wake-dominated limit), and
/// `+∞` for `h = +∞`. It is symmetric in `m → −m`, periodic in `m` with
/// period 1 and depends on `k` only through `|k|`.
///
/// Returns `None` for NaN arguments, infinite `k` or `m`, or `h < 0`
/// (a wake above the rotor is not physical).
pub fn loewy_resonance(k: f64, h: f64, m: f64) -> Option<f64> {
    if !k.is_finite() || !m.is_finite() || h.is_nan() || h < 0.0 {
        return None;
    }
    let kh = k.abs() * h;
    if kh.is_nan() {
        // 0 · ∞: steady flow with an infinitely spaced wake — no resonance.
        return Some(f64::INFINITY);
    }
    if kh > W_FORM_KH {
        // |e^{z} − 1| = e^{kh} |1 − e^{−z}|; overflows gracefully to +∞.
        let e = (-kh).exp();
        let theta = 2.0 * std::f64::consts::PI * frac_about_integer(m);
        let one_minus = c64::new(1.0 - e * theta.cos(), e * theta.sin());
        return Some(one_minus.norm() * kh.exp());
    }
    Some(WakePhase::new(m).wake_denominator(kh).norm())
}

/// Loewy's lift deficiency function `C(k, h, m)` (thesis eqs. 2-9, 2-10).
///
/// * `h = +∞` (or `kh` so large that `e^{−kh}` underflows) gives `W = 0` and
///   returns exactly [`theodorsen`]`(k)`.
/// * For `kh > 1`, `W = e^{−z}/(1 − e^{−z})`, `z = kh + i2πm` (no overflow);
///   otherwise eq. 2-9 is multiplied through by `D = 1/W = e^{z} − 1`:
///   `C = [H1 D + 2 J1] / [(H1 + iH0) D + 2 (J1 + iJ0)]`, which stays finite
///   at exact resonance (`D = 0` gives `J1/(J1 + iJ0)`); numerator and
///   denominator are scaled by `k` so that small `k` does not overflow.
/// * `k = 0`: the limit `k → 0` at fixed `h`, `m`: 1 for non-integer `m`,
///   `h/(h + π)` for integer `m` (quasi-steady returning-wake inflow).
/// * `k < 0`: `conj(C(−k, h, −m))`, the real-signal extension (`m = ω/(QΩ)`
///   changes sign with ω).
/// * NaN or infinite `k`/`m`, NaN `h` or `h < 0` return NaN + i NaN.
///
/// The result is finite for every other input.
pub fn loewy(k: f64, h: f64, m: f64) -> c64 {
    WakePhase::new(m).deficiency(k, h)
}

/// Dimensionless wake spacing `h = 2π U_inflow / (Ω b Q)` (thesis eq. 2-10).
///
/// `inflow_velocity_m_s` is the induced (plus climb) velocity through the
/// disk, `rotor_speed_rad_s` Ω, `half_chord` b in metres, `blades` Q.
/// Returns NaN for `blades == 0`, non-positive Ω or b, negative inflow or
/// non-finite arguments.
pub fn wake_spacing(
    inflow_velocity_m_s: f64,
    rotor_speed_rad_s: f64,
    half_chord: f64,
    blades: u32,
) -> f64 {
    let ok = inflow_velocity_m_s.is_finite()
        && inflow_velocity_m_s >= 0.0
        && rotor_speed_rad_s.is_finite()
        && rotor_speed_rad_s > 0.0
        && half_chord.is_finite()
        && half_chord > 0.0
        && blades > 0;
    if !ok {
        return f64::NAN;
    }
    2.0 * std::f64::consts::PI * inflow_velocity_m_s
        / (rotor_speed_rad_s * half_chord * f64::from(blades))
}

/// Frequency ratio `m = ω / (QΩ)` (thesis eq. 2-10): `omega` the motion
/// frequency and `rotor_speed` Ω, both in rad/s, `blades` Q.
/// Returns NaN for `blades == 0`, non-positive Ω or non-finite arguments.
pub fn frequency_ratio(omega: f64, rotor_speed: f64, blades: u32) -> f64 {
    if !omega.is_finite() || !rotor_speed.is_finite() || rotor_speed <= 0.0 || blades == 0 {
        return f64::NAN;
    }
    omega / (f64::from(blades) * rotor_speed)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// Eq. 2-9 written literally, with `W` from eq. 2-10 (for moderate kh).
    fn loewy_literal(k: f64, h: f64, m: f64) -> c64 {
        let i = c64::i();
        let h0 = c64::new(libm::j0(k), -libm::y0(k));
        let h1 = c64::new(libm::j1(k), -libm::y1(k));
        let w = 1.0 / (c64::new(k * h, 2.0 * PI * m).exp() - 1.0);
        (h1 + 2.0 * libm::j1(k) * w) / (h1 + i * h0 + 2.0 * c64::new(libm::j1(k), libm::j0(k)) * w)
    }

    #[test]
    fn matches_literal_formula() {
        for &(k, h, m) in &[
            (0.1, 0.5, 0.3),
            (0.3, 2.0, 0.0),
            (0.5, 1.0, 1.25),
            (1.0, 0.2, 0.5),
            (2.0, 3.0, 0.9),
            (0.05, 10.0, 2.0),
        ] {
            let a = loewy(k, h, m);
            let b = loewy_literal(k, h, m);
            assert!((a - b).norm() < 1e-12, "({k},{h},{m}): {a} vs {b}");
        }
    }

    /// One phase serves every section and reduced frequency of a motion:
    /// evaluated at many (k, h) in turn, it matches eq. 2-9 at each, in both
    /// forms of W (kh below and above 1) and at h = 0 (no inflow, exact
    /// resonance at integer m).
    #[test]
    fn one_phase_serves_every_node() {
        for &m in &[0.0, 0.25, 0.5, 1.3, -0.7] {
            let phase = WakePhase::new(m);
            for &k in &[0.02, 0.1, 0.4, 1.0, 3.0] {
                for &h in &[0.0, 0.3, 1.5, 4.0] {
                    let a = phase.deficiency(k, h);
                    let b = if h == 0.0 && m.fract() == 0.0 {
                        // Exact resonance: the wake-dominated limit J1/(J1 + iJ0).
                        c64::new(libm::j1(k), 0.0) / c64::new(libm::j1(k), libm::j0(k))
                    } else {
                        loewy_literal(k, h.max(1e-300), m)
                    };
                    assert!((a - b).norm() < 1e-12, "({k},{h},{m}): {a} vs {b}");
                    assert_eq!(a, loewy(k, h, m));
                }
            }
        }
    }

    #[test]
    fn infinite_spacing_is_theodorsen() {
        for &k in &[1e-13, 0.01, 0.1, 0.5, 1.0, 5.0, 20.0] {
            for &m in &[0.0, 0.37, 1.0, -2.5] {
                assert_eq!(loewy(k, f64::INFINITY, m), theodorsen(k));
            }
        }
        // Large finite h converges to Theodorsen like e^{−kh}.
        for &k in &[0.05, 0.2, 1.0] {
            let mut prev = f64::INFINITY;
            for &h in &[10.0, 30.0, 100.0, 300.0] {
                let e = (loewy(k, h, 0.0) - theodorsen(k)).norm();
                assert!(e <= prev + 1e-15, "k={k} h={h}: {e} > {prev}");
                assert!(e < 2.0 * (-k * h).exp() + 1e-15, "k={k} h={h}: {e}");
                prev = e;
            }
            assert!((loewy(k, 1e4 / k, 0.3) - theodorsen(k)).norm() < 1e-15);
        }
    }

    #[test]
    fn returning_wake_reduces_lift_at_integer_m() {
        // m = 0 (in-phase wake layers) with close spacing: Re C falls far
        // below Theodorsen's F(k) (measured: k = 0.1, h = 0.5 gives
        // Re C = 0.140 vs F = 0.832; the wake-dominated limit is
        // J1²/(J0² + J1²)). m = ½ (anti-phase layers) raises it instead
        // (k = 0.1, h = 0.5: 0.943).
        for &k in &[0.05, 0.1, 0.2, 0.5, 1.0] {
            for &h in &[0.1, 0.5, 1.0, 2.0] {
                let ct = theodorsen(k);
                for &m in &[0.0, 1.0] {
                    let cl = loewy(k, h, m);
                    assert!(cl.re < ct.re, "k={k} h={h} m={m}: {} >= {}", cl.re, ct.re);
                }
                let cl = loewy(k, h, 0.5);
                assert!(cl.re > ct.re, "k={k} h={h} m=0.5: {} <= {}", cl.re, ct.re);
            }
        }
        let c = loewy(0.1, 0.5, 0.0);
        assert!((c.re - 0.1397).abs() < 1e-4, "{c}");
        // Exact resonance: wake-dominated limit J1/(J1 + iJ0).
        let k = 0.2;
        let (j0, j1) = (libm::j0(k), libm::j1(k));
        let lim = c64::new(j1, 0.0) / c64::new(j1, j0);
        assert!((loewy(k, 0.0, 0.0) - lim).norm() < 1e-14);
        assert!((loewy(k, 1e-9, 3.0) - lim).norm() < 1e-7);
    }

    #[test]
    fn resonance_detector_symmetry() {
        for &(k, h) in &[(0.1, 0.5), (0.4, 0.05), (1.0, 2.0), (0.0, 1.0)] {
            for &m in &[0.0, 0.01, 0.1, 0.25, 0.5, 0.77] {
                let r = loewy_resonance(k, h, m).unwrap();
                let r_neg = loewy_resonance(k, h, -m).unwrap();
                let r_shift = loewy_resonance(k, h, m + 3.0).unwrap();
                let r_kneg = loewy_resonance(-k, h, m).unwrap();
                assert!((r - r_neg).abs() <= 1e-14 * r.max(1.0));
                assert!((r - r_shift).abs() <= 1e-12 * r.max(1.0));
                assert_eq!(r, r_kneg);
                // About an integer: n + δ and n − δ are equally close.
                let a = loewy_resonance(k, h, 2.0 + m / 10.0).unwrap();
                let b = loewy_resonance(k, h, 2.0 - m / 10.0).unwrap();
                assert!((a - b).abs() <= 1e-13 * a.max(1.0));
                // Agrees with the literal modulus.
                let lit = (c64::new(k.abs() * h, 2.0 * PI * m).exp() - 1.0).norm();
                assert!((r - lit).abs() <= 1e-12 * lit.max(1.0), "{r} vs {lit}");
            }
        }
        assert_eq!(loewy_resonance(0.3, 0.0, 2.0), Some(0.0));
        assert!(loewy_resonance(0.3, 1e-3, 0.0).unwrap() < 1e-3);
        assert_eq!(
            loewy_resonance(0.3, f64::INFINITY, 0.0),
            Some(f64::INFINITY)
        );
        assert_eq!(loewy_resonance(0.3, -1.0, 0.0), None);
        assert_eq!(loewy_resonance(f64::NAN, 1.0, 0.0), None);
    }

    #[test]
    fn finite_everywhere_off_resonance() {
        let ks = [0.0, 5e-324, 1e-300, 1e-12, 1e-6, 0.1, 1.0, 50.0, 1e8, 1e300];
        let hs = [0.0, 1e-300, 1e-6, 0.1, 1.0, 1e3, 1e300, f64::MAX];
        let ms = [0.0, 1e-12, 0.5, 1.0, -3.0, 1e15, 1e300];
        for &k in &ks {
            for &h in &hs {
                for &m in &ms {
                    let c = loewy(k, h, m);
                    assert!(c.re.is_finite() && c.im.is_finite(), "({k},{h},{m}): {c}");
                    let c = loewy(-k, h, m);
                    assert!(c.re.is_finite() && c.im.is_finite(), "(-{k},{h},{m}): {c}");
                }
            }
        }
        assert!(loewy(f64::NAN, 1.0, 0.0).re.is_nan());
        assert!(loewy(0.1, -1.0, 0.0).re.is_nan());
        assert!(loewy(0.1, 1.0, f64::INFINITY).re.is_nan());
    }

    #[test]
    fn low_frequency_limit_and_symmetry() {
        // k → 0 at integer m: h/(h + π); at non-integer m: 1.
        let h = 2.0;
        assert!((loewy(1e-7, h, 0.0) - h / (h + PI)).norm() < 1e-5);
        assert_eq!(loewy(0.0, h, 0.0), c64::new(h / (h + PI), 0.0));
        assert!((loewy(1e-9, h, 0.3) - 1.0).norm() < 1e-7);
        assert_eq!(loewy(0.0, h, 0.3), c64::new(1.0, 0.0));
        // Small-k branch of the scaled Bessel values is continuous.
        let a = loewy(SMALL_K * (1.0 - 1e-9), 0.3, 0.2);
        let b = loewy(SMALL_K * (1.0 + 1e-9), 0.3, 0.2);
        assert!((a - b).norm() < 1e-12);
        // Real-signal symmetry.
        assert_eq!(loewy(-0.4, 0.7, 0.3), loewy(0.4, 0.7, -0.3).conj());
    }

    #[test]
    fn helpers() {
        // 2π·10/(40·0.25·4) = π/2.
        assert!((wake_spacing(10.0, 40.0, 0.25, 4) - PI / 2.0).abs() < 1e-15);
        assert!((frequency_ratio(120.0, 40.0, 3) - 1.0).abs() < 1e-15);
        assert!(wake_spacing(10.0, 40.0, 0.25, 0).is_nan());
        assert!(wake_spacing(10.0, 0.0, 0.25, 2).is_nan());
        assert!(frequency_ratio(1.0, 40.0, 0).is_nan());
        assert!(frequency_ratio(1.0, -1.0, 2).is_nan());
    }
}
