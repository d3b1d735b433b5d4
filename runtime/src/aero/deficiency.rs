//! The lift deficiency function of the strip theories: Theodorsen's C(k)
//! (eq. 2-8) or Loewy's returning-wake C(k, h, m) (eqs. 2-9, 2-10).

use super::loewy::{self, WakePhase};
use super::theodorsen::{theodorsen, theodorsen_derivative};
use crate::section::Section;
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
    /// the section nor k (Loewy's wake phase from m) evaluated once.
    pub fn at(&self, omega: f64, rotor_speed: f64) -> MotionDeficiency {
        match *self {
            Deficiency::Theodorsen => MotionDeficiency::Theodorsen,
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
}

impl MotionDeficiency {
    /// This deficiency with Loewy's λ replaced by a local one (the steady
    /// flow's at one station); Theodorsen's C(k) has none.
    pub fn with_inflow(self, local: f64) -> MotionDeficiency {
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
        }
    }
}
