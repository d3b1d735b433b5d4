//! The lift deficiency function of the strip theories: Theodorsen's C(k)
//! (eq. 2-8) or Loewy's returning-wake C(k, h, m) (eqs. 2-9, 2-10).

use super::loewy::{self, WakePhase};
use super::theodorsen::theodorsen;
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
}
