//! The lift deficiency function of the strip theories: Theodorsen's C(k)
//! (eq. 2-8) or Loewy's returning-wake C(k, h, m) (eqs. 2-9, 2-10).

use super::loewy::{self, WakePhase};
use super::theodorsen::{theodorsen, theodorsen_derivative};
use crate::case::section::Section;
use faer::c64;
use std::f64::consts::PI;

#[derive(Clone, Copy, Debug)]
pub enum Deficiency {
    /// C(k), eq. 2-8.
    Theodorsen,
    /// C(k, h, m), eqs. 2-9, 2-10.
    Loewy {
        /// λ = v/(ΩR).
        inflow_ratio: f64,
        /// R, m.
        radius: f64,
        /// Q.
        blades: u32,
        /// m held fixed, or None for m = ω/(QΩ).
        frequency_ratio: Option<f64>,
    },
}

impl Deficiency {
    /// Loewy's wake spacing h = 2πλΩR/(ΩbQ) = 2πλR/(bQ) (eq. 2-10) of a section.
    pub fn wake_spacing(inflow_ratio: f64, radius: f64, half_chord: f64, blades: u32) -> f64 {
        2.0 * PI * inflow_ratio * radius / (half_chord * f64::from(blades))
    }

    /// m of eq. 2-10: fixed, or ω/(QΩ).
    pub fn frequency_ratio(fixed: Option<f64>, omega: f64, rotor_speed: f64, blades: u32) -> f64 {
        fixed.unwrap_or_else(|| loewy::frequency_ratio(omega, rotor_speed, blades))
    }

    /// dm of eq. 2-10 for increments dω, dΩ: d(ω/(QΩ)) = (dω − ω dΩ/Ω)/(QΩ),
    /// 0 where m is held fixed (and for Theodorsen's C, which has no m).
    pub fn frequency_ratio_increment(
        &self,
        omega: f64,
        rotor_speed: f64,
        d_omega: f64,
        d_rotor_speed: f64,
    ) -> f64 {
        match *self {
            Deficiency::Loewy {
                blades,
                frequency_ratio: None,
                ..
            } => {
                (d_omega - omega * d_rotor_speed / rotor_speed) / (f64::from(blades) * rotor_speed)
            }
            _ => 0.0,
        }
    }

    /// The deficiency of one harmonic motion (ω, Ω): what depends on neither
    /// the section nor k (Loewy's wake phase from m) evaluated once. A
    /// static load (ω = 0) whose returning layers are in phase (m =
    /// ω/(QΩ) = 0, or m held at an integer) gives Loewy's static limit
    /// (eq. W-1); m held off the integers keeps C(0, h, m) = 1.
    pub fn at(&self, omega: f64, rotor_speed: f64) -> MotionDeficiency {
        match *self {
            Deficiency::Theodorsen => MotionDeficiency::Theodorsen,
            Deficiency::Loewy {
                inflow_ratio,
                radius,
                blades,
                frequency_ratio,
            } if omega == 0.0
                && WakePhase::new(Self::frequency_ratio(
                    frequency_ratio,
                    omega,
                    rotor_speed,
                    blades,
                ))
                .in_phase() =>
            {
                MotionDeficiency::StaticWake {
                    far_wake_ratio: far_wake_ratio(inflow_ratio, 0.0),
                    radius,
                    blades,
                }
            }
            Deficiency::Loewy {
                inflow_ratio,
                radius,
                blades,
                frequency_ratio,
            } => MotionDeficiency::Loewy {
                inflow_ratio,
                radius,
                blades,
                phase: WakePhase::new(Self::frequency_ratio(
                    frequency_ratio,
                    omega,
                    rotor_speed,
                    blades,
                )),
            },
        }
    }
}

/// The far wake's through-flow ratio λ_far = max(0, 2λ − λ_∞) of momentum
/// theory (eq. W-2), from the disk's λ and the free stream's λ_∞ = V_∞/(ΩR)
/// (a climb speed or a wind, 0 in hover): the far wake moves at the free
/// stream plus twice the disk's induced speed. Where the disk's flow is
/// below half the free stream's (a wind turbine's induction above ½, the
/// turbulent wake state) momentum theory has no far wake and λ_far is 0;
/// a NaN λ (no balance at the station) stays NaN.
pub fn far_wake_ratio(disk: f64, free_stream: f64) -> f64 {
    let far = 2.0 * disk - free_stream;
    if far < 0.0 {
        0.0
    } else {
        far
    }
}

/// Loewy's static limit (eq. W-1): his in-phase limit C(0, h, 0) = h/(h + π)
/// at the far wake's spacing h = 2πλ_far R/(bQ), which is momentum theory's
/// quasi-steady lift deficiency 1/(1 + QΩb/(2v_far)); 1 for h = ∞.
pub fn static_wake_deficiency(far_wake_spacing: f64) -> f64 {
    if far_wake_spacing == f64::INFINITY {
        1.0
    } else {
        far_wake_spacing / (far_wake_spacing + PI)
    }
}

/// A [`Deficiency`] at one motion frequency ω and rotor speed Ω.
#[derive(Clone, Copy, Debug)]
pub enum MotionDeficiency {
    /// C(k), eq. 2-8.
    Theodorsen,
    /// C(k, h, m), eqs. 2-9, 2-10, with m's wake phase evaluated.
    Loewy {
        inflow_ratio: f64,
        radius: f64,
        blades: u32,
        phase: WakePhase,
    },
    /// Loewy's wake under a static load (ω = 0): [`static_wake_deficiency`]
    /// with the far wake's λ_far of [`far_wake_ratio`] (eqs. W-1, W-2).
    StaticWake {
        far_wake_ratio: f64,
        radius: f64,
        blades: u32,
    },
}

impl MotionDeficiency {
    /// This deficiency with Loewy's λ replaced by a local one (the steady
    /// flow's at one station, with the free stream's λ_∞ of the static
    /// limit's far wake); Theodorsen's C(k) has none.
    pub fn with_inflow(self, local: f64, free_stream: f64) -> MotionDeficiency {
        match self {
            MotionDeficiency::Loewy {
                radius,
                blades,
                phase,
                ..
            } => MotionDeficiency::Loewy {
                inflow_ratio: local,
                radius,
                blades,
                phase,
            },
            MotionDeficiency::StaticWake { radius, blades, .. } => MotionDeficiency::StaticWake {
                far_wake_ratio: far_wake_ratio(local, free_stream),
                radius,
                blades,
            },
            theodorsen => theodorsen,
        }
    }

    /// C at local reduced frequency k on a section.
    pub fn eval(&self, k: f64, section: &Section) -> c64 {
        match *self {
            MotionDeficiency::Theodorsen => theodorsen(k),
            MotionDeficiency::Loewy {
                inflow_ratio,
                radius,
                blades,
                phase,
            } => phase.deficiency(
                k,
                Deficiency::wake_spacing(inflow_ratio, radius, section.half_chord(), blades),
            ),
            MotionDeficiency::StaticWake {
                far_wake_ratio,
                radius,
                blades,
            } => c64::new(
                static_wake_deficiency(Deficiency::wake_spacing(
                    far_wake_ratio,
                    radius,
                    section.half_chord(),
                    blades,
                )),
                0.0,
            ),
        }
    }

    /// dC at local reduced frequency k on a section for the increments dk,
    /// db of the section's half chord and dm (see
    /// [`Deficiency::frequency_ratio_increment`]): Theodorsen's dC/dk dk, or
    /// Loewy's ∂C/∂k dk + ∂C/∂h dh + ∂C/∂m dm with dh = −h db/b, since
    /// h = 2πλR/(bQ) ([`loewy::WakePhase::deficiency_slope`]).
    pub fn increment(&self, k: f64, section: &Section, dk: f64, db: f64, dm: f64) -> c64 {
        match *self {
            MotionDeficiency::Theodorsen if dk == 0.0 => c64::new(0.0, 0.0),
            MotionDeficiency::Theodorsen => theodorsen_derivative(k) * dk,
            MotionDeficiency::Loewy {
                inflow_ratio,
                radius,
                blades,
                phase,
            } => {
                let b = section.half_chord();
                let h = Deficiency::wake_spacing(inflow_ratio, radius, b, blades);
                let dh = if db == 0.0 { 0.0 } else { -h * db / b };
                phase.deficiency_slope(k, h).along(dk, dh, dm)
            }
            // d(h/(h + π)) = π/(h + π)² dh, dh = −h db/b; k and m do not enter.
            MotionDeficiency::StaticWake {
                far_wake_ratio,
                radius,
                blades,
            } => {
                let b = section.half_chord();
                let h = Deficiency::wake_spacing(far_wake_ratio, radius, b, blades);
                if db == 0.0 || h == f64::INFINITY {
                    return c64::new(0.0, 0.0);
                }
                c64::new(PI / ((h + PI) * (h + PI)) * (-h * db / b), 0.0)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The quasi-steady lift deficiency of momentum theory on one annulus of a
    /// rotor in hover or axial climb at V_c: with the thrust of Q blades of
    /// chord c and lift slope 2π, dT = Q ½ρ(Ωr)² c 2π (θ − v/(Ωr)) dr, equal
    /// to the momentum balance dT = 4πρ r v (v − V_c) dr (v the disk's
    /// through-flow, eq. B-3), the effective angle θ − v/(Ωr) changes by C·dθ
    /// for a slow change dθ of pitch. Solved for v at θ ± dθ (the quadratic's
    /// positive root) and differenced; returns C and the disk's λ = v/(ΩR)
    /// at θ.
    fn momentum_deficiency(
        theta: f64,
        r: f64,
        radius: f64,
        chord: f64,
        blades: u32,
        climb: f64,
    ) -> (f64, f64) {
        let omega = 20.0;
        // Q ½ (Ωr)² c 2π (θ − v/(Ωr)) = 4π r v (v − V_c), per ρ dr: a v² + b v − c0 = 0.
        let q = f64::from(blades);
        let inflow = |theta: f64| {
            let a = 4.0 * PI * r;
            let b = q * PI * omega * r * chord - 4.0 * PI * r * climb;
            let c0 = q * PI * (omega * r).powi(2) * chord * theta;
            (-b + (b * b + 4.0 * a * c0).sqrt()) / (2.0 * a)
        };
        let d = 1e-6 * theta;
        let dv = (inflow(theta + d) - inflow(theta - d)) / (2.0 * d);
        (1.0 - dv / (omega * r), inflow(theta) / (omega * radius))
    }

    /// Loewy's static limit (eq. W-1), as the divergence scan evaluates it
    /// (ω = 0, m = ω/(QΩ) or held at an integer), against momentum theory's
    /// quasi-steady deficiency at the same disk inflow, in hover and climb:
    /// equal to 1e-8, and in hover equal to the closed form
    /// 1/(1 + σa/(16λ)), σ = Qc/(πR), a = 2π (to 1e-12). Loewy's in-phase
    /// limit at the disk's spacing instead, C(0, h, 0) = h/(h + π), has
    /// twice the hover deficiency 1/C − 1: his layers convect at the disk's
    /// v, momentum theory's far wake at 2v. With m held off the integers the
    /// layers are out of phase and C(0, h, m) = 1 stays. Blades, chords,
    /// stations and pitches of rotors from the Couch blade to NREL 5 MW.
    #[test]
    fn the_static_limit_is_momentum_theorys_quasi_steady_deficiency() {
        let omega = 20.0;
        for (radius, chord, blades) in [(4.0, 0.3, 4), (63.0, 3.5, 3), (10.0, 0.6, 2)] {
            for share in [0.3, 0.75, 1.0] {
                for theta in [0.01, 0.05, 0.15] {
                    // Climb at a quarter of the blade element's θΩr: inside
                    // momentum theory's working state (thrust at v > V_c).
                    for climb_share in [0.0, 0.25] {
                        let r = share * radius;
                        let climb = climb_share * theta * omega * r;
                        let (c_momentum, lambda) =
                            momentum_deficiency(theta, r, radius, chord, blades, climb);
                        let free_stream = climb / (omega * radius);
                        for frequency_ratio in [None, Some(1.0)] {
                            let d = Deficiency::Loewy {
                                inflow_ratio: lambda,
                                radius,
                                blades,
                                frequency_ratio,
                            };
                            let given = d.at(0.0, omega).eval(0.0, &Section::unit(chord)).re;
                            let local = d
                                .at(0.0, omega)
                                .with_inflow(lambda, free_stream)
                                .eval(0.0, &Section::unit(chord))
                                .re;
                            assert!((local - c_momentum).abs() < 1e-8, "{local} vs {c_momentum}");
                            if climb_share == 0.0 {
                                let sigma = f64::from(blades) * chord / (PI * radius);
                                let closed = 1.0 / (1.0 + sigma * 2.0 * PI / (16.0 * lambda));
                                assert!((given - closed).abs() < 1e-12, "{given} vs {closed}");
                                assert!((local - given).abs() < 1e-15);
                            }
                        }
                        if climb_share == 0.0 {
                            let off = Deficiency::Loewy {
                                inflow_ratio: lambda,
                                radius,
                                blades,
                                frequency_ratio: Some(0.25),
                            };
                            let off = off.at(0.0, omega).eval(0.0, &Section::unit(chord));
                            assert_eq!(off, c64::new(1.0, 0.0), "m off the integers");
                            let h = Deficiency::wake_spacing(lambda, radius, 0.5 * chord, blades);
                            let disk = super::loewy::loewy(0.0, h, 0.0).re;
                            let twice = 2.0 * (1.0 / c_momentum - 1.0);
                            assert!(((1.0 / disk - 1.0) / twice - 1.0).abs() < 1e-7);
                        }
                    }
                }
            }
        }
    }

    /// The static limit's slope in the half chord (dh = −h db/b) against a
    /// central difference, and no slope in k or m.
    #[test]
    fn the_static_limit_slope_is_its_derivative() {
        let d = Deficiency::Loewy {
            inflow_ratio: 0.04,
            radius: 9.0,
            blades: 4,
            frequency_ratio: None,
        };
        let s = d.at(0.0, 20.0);
        let db = 1e-6;
        let fd = (s.eval(0.0, &Section::unit(0.4 + 2.0 * db)).re
            - s.eval(0.0, &Section::unit(0.4 - 2.0 * db)).re)
            / (2.0 * db);
        let slope = s.increment(0.0, &Section::unit(0.4), 0.3, 1.0, 0.7).re;
        assert!((slope - fd).abs() < 1e-6 * fd.abs(), "{slope} vs {fd}");
        assert_eq!(s.increment(0.0, &Section::unit(0.4), 1.0, 0.0, 1.0).re, 0.0);
    }
}
