//! The inputs a flutter point is differentiated with respect to: a section
//! property of one segment, or a scalar key of the case. The structure
//! (`structure::Structure::derivative`) and the aerodynamic theories
//! (`aero::StateSpaceDerivatives`, `aero::HarmonicDerivatives`) differentiate
//! along them; `sensitivity` combines their derivatives.

use crate::case::section::Layout;
use crate::case::{Case, Kind, SweepVariable, TheoryName};
use kernels::Input;

/// A section property of a segment.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Property {
    MassPerLength,
    PolarInertia,
    CgOffset,
    Ei,
    Gj,
    /// K_bt, the bend–twist coupling stiffness.
    BendTwist,
    ElasticAxis,
    Chord,
}

impl Property {
    pub const ALL: [Property; 8] = [
        Property::MassPerLength,
        Property::PolarInertia,
        Property::CgOffset,
        Property::Ei,
        Property::Gj,
        Property::BendTwist,
        Property::ElasticAxis,
        Property::Chord,
    ];

    /// The properties a case is differentiated with respect to: all, but
    /// K_bt only where the case gives a coupling on some segment.
    pub fn of(case: &Case) -> Vec<Property> {
        let coupled = case.span.segments.iter().any(|s| s.section.k_bt != 0.0);
        Property::ALL
            .into_iter()
            .filter(|&p| coupled || p != Property::BendTwist)
            .collect()
    }

    /// The case key of the property.
    pub fn key(self) -> &'static str {
        match self {
            Property::MassPerLength => "mass_per_length",
            Property::PolarInertia => "polar_inertia",
            Property::CgOffset => "cg_offset",
            Property::Ei => "ei",
            Property::Gj => "gj",
            Property::BendTwist => "k_bt",
            Property::ElasticAxis => "elastic_axis",
            Property::Chord => "chord",
        }
    }

    /// The input of the generated `structure` blocks the property is
    /// (`None`: aerodynamic only).
    pub fn structural(self) -> Option<Input> {
        match self {
            Property::MassPerLength => Some(Input::M),
            Property::PolarInertia => Some(Input::ITheta),
            Property::CgOffset => Some(Input::XCg),
            Property::Ei => Some(Input::Ei),
            Property::Gj => Some(Input::Gj),
            Property::BendTwist => Some(Input::KBt),
            Property::ElasticAxis | Property::Chord => None,
        }
    }
}

/// One input of the flutter point.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Parameter {
    /// A property of segment `segment` (0-based, root first) of the span.
    Section { segment: usize, property: Property },
    /// `air.density`.
    AirDensity,
    /// `analysis.forward_speed`, U∞ (m/s) of a rotor-speed sweep of a rotor.
    ForwardSpeed,
    /// `structure.rotor_speed_rpm`, Ω0 of a forward-speed sweep (SI: rad/s).
    RotorSpeed,
    /// `analysis.aspect_ratio` of wagner-p (the 3-D lift slope of eq. 2-15), where given.
    AspectRatio,
}

impl Parameter {
    /// The parameter in words (segments 1-based).
    pub fn name(&self) -> String {
        self.name_in(Layout::Segments)
    }

    /// The parameter in words, as a case of `layout` names it: "station 3
    /// gj" where the case gives stations, "segment 3 gj" otherwise.
    pub fn name_in(&self, layout: Layout) -> String {
        match self {
            Parameter::Section { segment, property } => {
                format!("{} {} {}", layout.entry(), segment + 1, property.key())
            }
            _ => self.key().into(),
        }
    }

    /// The case key: the property's for a section property (see `segment`),
    /// the dotted key of a scalar.
    pub fn key(&self) -> &'static str {
        match self {
            Parameter::Section { property, .. } => property.key(),
            Parameter::AirDensity => "air.density",
            Parameter::ForwardSpeed => "analysis.forward_speed",
            Parameter::RotorSpeed => "structure.rotor_speed_rpm",
            Parameter::AspectRatio => "analysis.aspect_ratio",
        }
    }

    /// The 1-based segment of a section property.
    pub fn segment(&self) -> Option<usize> {
        match self {
            Parameter::Section { segment, .. } => Some(segment + 1),
            _ => None,
        }
    }

    /// Its value in a case, SI.
    pub fn value(&self, case: &Case) -> f64 {
        match *self {
            Parameter::Section { segment, property } => {
                let s = &case.span.segments[segment].section;
                match property {
                    Property::MassPerLength => s.mass_per_length,
                    Property::PolarInertia => s.polar_inertia,
                    Property::CgOffset => s.cg_offset,
                    Property::Ei => s.ei,
                    Property::Gj => s.gj,
                    Property::BendTwist => s.k_bt,
                    Property::ElasticAxis => s.elastic_axis,
                    Property::Chord => s.chord,
                }
            }
            Parameter::AirDensity => case.air_density,
            Parameter::ForwardSpeed => case.analysis.forward_speed.unwrap_or(0.0),
            Parameter::RotorSpeed => match case.kind {
                Kind::Rotor { rotor_speed, .. } => rotor_speed,
                Kind::Wing => 0.0,
            },
            Parameter::AspectRatio => case.analysis.aspect_ratio.unwrap_or(0.0),
        }
    }

    /// The case with this parameter set to `value` (everything else as it was).
    pub fn set(&self, case: &Case, value: f64) -> Case {
        let mut c = case.clone();
        match *self {
            Parameter::Section { segment, property } => {
                let s = &mut c.span.segments[segment].section;
                let field = match property {
                    Property::MassPerLength => &mut s.mass_per_length,
                    Property::PolarInertia => &mut s.polar_inertia,
                    Property::CgOffset => &mut s.cg_offset,
                    Property::Ei => &mut s.ei,
                    Property::Gj => &mut s.gj,
                    Property::BendTwist => &mut s.k_bt,
                    Property::ElasticAxis => &mut s.elastic_axis,
                    Property::Chord => &mut s.chord,
                };
                *field = value;
            }
            Parameter::AirDensity => c.air_density = value,
            Parameter::ForwardSpeed => c.analysis.forward_speed = Some(value),
            Parameter::RotorSpeed => {
                if let Kind::Rotor { rotor_speed, .. } = &mut c.kind {
                    *rotor_speed = value;
                }
            }
            Parameter::AspectRatio => c.analysis.aspect_ratio = Some(value),
        }
        c
    }

    /// Every parameter of a case: each property of each segment
    /// ([`Property::of`]), then the
    /// scalar keys that apply: the air density; a rotor's forward speed
    /// where the sweep is over rotor speed (not for loewy-k, a hover theory
    /// that refuses any forward speed), its rotor speed where the sweep
    /// is over forward speed; wagner-p's aspect ratio where the case gives one.
    pub fn all(case: &Case) -> Vec<Parameter> {
        let properties = Property::of(case);
        let mut out: Vec<Parameter> = (0..case.span.segments.len())
            .flat_map(|segment| {
                properties
                    .iter()
                    .map(move |&property| Parameter::Section { segment, property })
            })
            .collect();
        out.push(Parameter::AirDensity);
        let rotor = matches!(case.kind, Kind::Rotor { .. });
        match case.sweep.map(|s| s.variable) {
            Some(SweepVariable::RotorSpeed)
                if rotor && case.analysis.method.theory() != TheoryName::Loewy =>
            {
                out.push(Parameter::ForwardSpeed)
            }
            Some(SweepVariable::ForwardSpeed) if rotor => out.push(Parameter::RotorSpeed),
            _ => {}
        }
        if case.analysis.method.theory() == TheoryName::Wagner
            && case.analysis.aspect_ratio.is_some()
        {
            out.push(Parameter::AspectRatio);
        }
        out
    }
}
