//! Where the structure operates: one type for a wing and a rotor blade.
//!
//! A wing is a blade at Ω = 0. At an operating point the local airspeed of
//! the blade frozen at ψ = 90° (eq. 4-30, Figure 4.1) is U(r) = Ωr + U∞, so
//! on the span coordinate x = (r − r_root)/L it is linear,
//! U(x) = (Ω r_root + U∞) + ΩL x: uniform (U∞) on a wing.

pub mod bem;
pub mod compressibility;
pub mod flow;

use crate::case::section::Span;
use std::f64::consts::FRAC_PI_2;

/// One operating point of the structure.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Operating {
    /// U∞, m/s: a wing's airspeed, a rotor's forward speed.
    pub forward_speed: f64,
    /// Ω, rad/s (0 for a wing).
    pub rotor_speed: f64,
    /// ψ, rad: the azimuth of the frozen blade (90°, where U is largest).
    pub azimuth: f64,
    /// V, m/s: a wind turbine's axial wind where a wind-speed sweep sets it
    /// in place of `operating.wind_speed` (None: the case's own).
    pub wind_speed: Option<f64>,
}

/// The local airspeed along the span, U(x) = u₀ + u₁x, m/s.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpeedField {
    pub u0: f64,
    pub u1: f64,
}

impl Operating {
    /// A fixed wing in a stream U∞.
    pub fn wing(airspeed: f64) -> Operating {
        Operating::rotor(0.0, airspeed)
    }

    /// A blade at rotor speed Ω and forward speed U∞, frozen at ψ = 90°.
    pub fn rotor(rotor_speed: f64, forward_speed: f64) -> Operating {
        Operating {
            forward_speed,
            rotor_speed,
            azimuth: FRAC_PI_2,
            wind_speed: None,
        }
    }

    /// The same blade in an axial wind V (a wind-speed sweep's point).
    pub fn in_wind(self, wind_speed: f64) -> Operating {
        Operating {
            wind_speed: Some(wind_speed),
            ..self
        }
    }

    /// U(x) = (Ω r_root + U∞) + ΩL x (eq. 4-30 on the span coordinate).
    pub fn speed_field(&self, span: &Span) -> SpeedField {
        SpeedField {
            u0: self.rotor_speed * span.root + self.forward_speed,
            u1: self.rotor_speed * span.length(),
        }
    }

    /// U at radius r, m/s.
    pub fn speed_at(&self, r: f64) -> f64 {
        self.forward_speed + self.rotor_speed * r
    }

    /// The speed that defines the reported reduced frequency k = b_ref ω/U:
    /// U at three-quarter radius, 0.75 ΩR + U∞ (U∞ on a wing).
    pub fn reference_speed(&self, radius: f64) -> f64 {
        0.75 * self.rotor_speed * radius + self.forward_speed
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::case::section::Section;

    fn span(root: f64, tip: f64) -> Span {
        Span::uniform(root, tip, Section::unit(1.0))
    }

    /// U(x) at the ends of the span is U(r_root) and U(R); a wing's is uniform.
    #[test]
    fn the_speed_field_is_omega_r_plus_u() {
        let s = span(0.5, 6.0);
        let at = Operating::rotor(20.0, 10.0);
        let f = at.speed_field(&s);
        assert_eq!(f.u0, at.speed_at(0.5));
        assert!((f.u0 + f.u1 - at.speed_at(6.0)).abs() < 1e-12);
        let wing = Operating::wing(80.0).speed_field(&s);
        assert_eq!(wing, SpeedField { u0: 80.0, u1: 0.0 });
        assert_eq!(Operating::wing(80.0).reference_speed(6.0), 80.0);
    }
}
