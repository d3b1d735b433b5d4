//! The flutter analysis of a rotating blade (chapter 4): hover sweeps of the
//! rotor speed Ω and forward-flight sweeps of U∞ at the nominal Ω0, one blade
//! frozen at ψ = 90° where U = Ωr + U∞ is largest (eq. 4-30, Figure 4.1).
//!
//! - The structure depends on Ω (eqs. 4-11..4-18, [`crate::structure`]): every
//!   sweep point assembles M and K at its own Ω; tracking starts from the
//!   natural modes at the first sweep point (at Ω0 in forward flight).
//! - `loewy-k` (section 4.2) and `theodorsen-k` run the modified k method
//!   ([`crate::solver::modified_k`]) with C(k(r), h, m) or C(k(r)) integrated
//!   along the span by quadrature; `theodorsen-pk` runs the p-k method on the
//!   same loads — an independent check of the modified k method.
//! - `wagner-p`, `peters-2d-p` (section 4.3) and `pitt-peters-p`,
//!   `peters-he-p` (sections 4.4, 4.5) run the p method on generated kernels
//!   with U(x) = (Ω r_root + U∞) + ΩL x.
//!
//! Reduced frequencies are reported at three-quarter radius:
//! k = b_ref ω/(0.75 ΩR + U∞), with b_ref the span-average half chord.

use crate::aero::finite_state::{self, SectionStates};
use crate::aero::inflow::{self, Flow, InflowModel};
use crate::aero::loewy::{loewy, loewy_resonance};
use crate::aero::theodorsen::theodorsen;
use crate::aero::{dynamic_inflow, peters_2d, strip, wagner};
use crate::case::{Case, Kind, Sweep, SweepVariable};
use crate::error::{AnalysisError, Error, InputError};
use crate::flutter::{
    conclude, divergence, linspace, reference_half_chord, FlutterAnalysis, Method,
    PETERS_2D_DEFAULT_STATES, TRACKED_MODES,
};
use crate::model::{rad_s_to_rpm, rpm_to_rad_s, Model};
use crate::quadrature::{SpanQuadrature, DEFAULT_NODES};
use crate::section::Section;
use crate::solver::k_method::HarmonicAero;
use crate::solver::modified_k::ModifiedK;
use crate::solver::p_method::{PMethod, StateSpace, StateSpaceAero};
use crate::solver::pk_method::PkMethod;
use crate::solver::{trace, Root, RootSolver, StartModes, Trace};
use crate::tracking::Candidate;
use faer::{c64, Mat};
use std::f64::consts::{FRAC_PI_2, PI};

/// Blades in the inflow models' blade sum: the thesis's equations are those
/// of one blade frozen at ψ = 90° (Q = 1 in [`inflow::blade_sum`]).
pub const INFLOW_BLADES: u32 = 1;

/// Below this distance from resonance, |e^{kh + i2πm} − 1|, the returning
/// wake amplifies the shed vorticity more than twofold and a warning is given.
pub const RESONANCE_WARNING: f64 = 0.5;

/// Where the blade operates along the sweep.
#[derive(Clone, Copy, Debug)]
pub struct Operating {
    pub variable: SweepVariable,
    /// Ω0, rad/s: the rotor speed of a forward-speed sweep.
    pub nominal_rotor_speed: f64,
    /// U∞, m/s: the forward speed of a rotor-speed sweep.
    pub forward_speed: f64,
}

impl Operating {
    /// (Ω in rad/s, U∞ in m/s) at a sweep parameter.
    pub fn at(&self, parameter: f64) -> (f64, f64) {
        match self.variable {
            SweepVariable::ForwardSpeed => (self.nominal_rotor_speed, parameter),
            _ => (parameter, self.forward_speed),
        }
    }
}

/// The steady flow the inflow models see on the frozen blade, normalised by
/// V_ref = ΩR.
///
/// The thesis's blades hover at zero angle of attack without thrust, so the
/// physical hover flow (μ = 0, λ = 0) has V_T = V = 0: the inflow equations
/// would have no restoring term at all. The thesis calls hover α = 0
/// (section 2.3.4.1; by eq. 2-30 axial flow is really α = 90°, errata) and
/// uses the fixed-wing matrices of section 3.4, i.e. the flow of a lifting
/// line moving edgewise through still air (α = 0 by eq. 2-30). We do the same
/// in the blade's frame: the in-plane speed at the frozen blade's tip is
/// ΩR + U∞, so the edgewise ratio is 1 + μ (μ = U∞/(ΩR)), and the steady
/// through-flow λ = `analysis.inflow_ratio` (default 0) is all induced:
/// V_T = √((1 + μ)² + λ²), V = ((1 + μ)² + 2λ²)/V_T. This reproduces the
/// fixed-wing model at Ω → U/R and stays regular for every λ ≥ 0.
pub fn blade_flow(rotor_speed: f64, forward_speed: f64, radius: f64, inflow_ratio: f64) -> Flow {
    Flow::forward_flight(
        1.0 + forward_speed / (rotor_speed * radius),
        inflow_ratio,
        inflow_ratio,
    )
}

/// The lift deficiency function of the harmonic methods.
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
        fixed.unwrap_or_else(|| crate::aero::loewy::frequency_ratio(omega, rotor_speed, blades))
    }

    /// C at local reduced frequency k on a section, for motion at ω and rotor speed Ω.
    pub fn eval(&self, k: f64, section: &Section, omega: f64, rotor_speed: f64) -> c64 {
        match *self {
            Deficiency::Theodorsen => theodorsen(k),
            Deficiency::Loewy {
                inflow_ratio,
                radius,
                blades,
                frequency_ratio,
            } => {
                let h = Self::wake_spacing(inflow_ratio, radius, section.half_chord(), blades);
                let m = Self::frequency_ratio(frequency_ratio, omega, rotor_speed, blades);
                loewy(k, h, m)
            }
        }
    }
}

/// Strip loads of the blade by run-time quadrature, as a harmonic theory
/// F(ω, parameter).
pub struct RotorStrip<'a> {
    pub quadrature: &'a SpanQuadrature,
    pub nw: usize,
    pub nt: usize,
    pub rho: f64,
    pub operating: Operating,
    pub deficiency: Deficiency,
}

impl HarmonicAero for RotorStrip<'_> {
    fn force(&self, omega: f64, parameter: f64) -> Mat<c64> {
        let (rotor_speed, forward) = self.operating.at(parameter);
        let d = self.deficiency;
        strip::rotor_force(
            self.quadrature,
            self.nw,
            self.nt,
            self.rho,
            omega,
            [forward, rotor_speed],
            &|k, s| d.eval(k, s, omega, rotor_speed),
        )
    }
}

/// A harmonic solver (modified k or p-k) with M, K assembled at each point's Ω.
struct HarmonicRotor<'a> {
    model: &'a Model<'a>,
    aero: &'a RotorStrip<'a>,
    start: &'a StartModes,
    pk: bool,
}

impl HarmonicRotor<'_> {
    /// `f` applied to the solver with M, K assembled at the point's Ω.
    fn at<T>(&self, parameter: f64, f: impl FnOnce(&dyn RootSolver) -> T) -> T {
        let (rotor_speed, _) = self.aero.operating.at(parameter);
        let s = self.model.structure(rotor_speed);
        if self.pk {
            f(&PkMethod {
                mass: &s.mass,
                stiffness: &s.stiffness,
                aero: self.aero,
                reference_half_chord: 1.0,
                start: self.start,
            })
        } else {
            f(&ModifiedK {
                mass: &s.mass,
                stiffness: &s.stiffness,
                aero: self.aero,
                start: self.start,
            })
        }
    }
}

impl RootSolver for HarmonicRotor<'_> {
    fn needs_hint(&self) -> bool {
        true
    }

    fn roots(
        &self,
        parameter: f64,
        hint: Option<&[Option<Root>]>,
    ) -> Result<Vec<Root>, AnalysisError> {
        self.at(parameter, |s| s.roots(parameter, hint))
    }

    fn root_of(&self, parameter: f64, target: &Candidate) -> Result<Option<Root>, AnalysisError> {
        self.at(parameter, |s| s.root_of(parameter, target))
    }
}

/// Any rotor solver, with reduced frequencies at three-quarter radius.
struct Reduced<'a> {
    inner: &'a dyn RootSolver,
    operating: Operating,
    half_chord: f64,
    radius: f64,
}

impl Reduced<'_> {
    /// The root's speed is the sweep parameter; k at 0.75 R.
    fn reduce(&self, parameter: f64, r: &mut Root) {
        let (rotor_speed, forward) = self.operating.at(parameter);
        let u = 0.75 * rotor_speed * self.radius + forward;
        r.speed = parameter;
        r.reduced_frequency = (u > 0.0).then(|| self.half_chord * r.frequency / u);
    }
}

impl RootSolver for Reduced<'_> {
    fn needs_hint(&self) -> bool {
        self.inner.needs_hint()
    }

    fn roots(
        &self,
        parameter: f64,
        hint: Option<&[Option<Root>]>,
    ) -> Result<Vec<Root>, AnalysisError> {
        let mut roots = self.inner.roots(parameter, hint)?;
        roots.iter_mut().for_each(|r| self.reduce(parameter, r));
        Ok(roots)
    }

    fn root_of(&self, parameter: f64, target: &Candidate) -> Result<Option<Root>, AnalysisError> {
        let mut root = self.inner.root_of(parameter, target)?;
        if let Some(r) = &mut root {
            self.reduce(parameter, r);
        }
        Ok(root)
    }
}

/// A 2-D finite-state model (Wagner, Peters 2-D) on the rotating blade.
struct FiniteStateRotor<'a> {
    model: &'a Model<'a>,
    rho: f64,
    states: SectionStates,
    operating: Operating,
}

impl StateSpaceAero for FiniteStateRotor<'_> {
    fn model(&self, parameter: f64) -> Result<StateSpace, AnalysisError> {
        let (rotor_speed, forward) = self.operating.at(parameter);
        let s = self.model.structure(rotor_speed);
        let span = &self.model.case.span;
        let speed = [
            rotor_speed * span.root + forward,
            rotor_speed * span.length(),
        ];
        Ok(finite_state::state_space(
            &s,
            &self.model.integrator,
            self.rho,
            speed,
            &self.states,
            self.model.basis.nt,
        ))
    }
}

/// Which dynamic-inflow model.
#[derive(Clone, Copy, Debug)]
enum InflowKind {
    PittPeters,
    PetersHe(inflow::PetersHeStates),
}

/// A dynamic-inflow model on the rotating blade: V_ref = ΩR, R = tip radius, ψ = 90°.
struct InflowRotor<'a> {
    model: &'a Model<'a>,
    rho: f64,
    kind: InflowKind,
    inflow_ratio: f64,
    operating: Operating,
}

impl InflowRotor<'_> {
    fn inflow(&self, rotor_speed: f64, forward: f64) -> Result<InflowModel, String> {
        let flow = blade_flow(
            rotor_speed,
            forward,
            self.model.case.span.tip,
            self.inflow_ratio,
        );
        match self.kind {
            InflowKind::PittPeters => inflow::pitt_peters(&flow, INFLOW_BLADES),
            InflowKind::PetersHe(n) => inflow::peters_he_selected(n, &flow, INFLOW_BLADES),
        }
    }
}

impl StateSpaceAero for InflowRotor<'_> {
    fn model(&self, parameter: f64) -> Result<StateSpace, AnalysisError> {
        let (rotor_speed, forward) = self.operating.at(parameter);
        let inflow = self.inflow(rotor_speed, forward).map_err(AnalysisError)?;
        let s = self.model.structure(rotor_speed);
        let span = &self.model.case.span;
        let at = dynamic_inflow::Frozen {
            speed: [
                rotor_speed * span.root + forward,
                rotor_speed * span.length(),
            ],
            reference_speed: rotor_speed * span.tip,
            radius: span.tip,
            azimuth: FRAC_PI_2,
        };
        Ok(dynamic_inflow::state_space(
            &s,
            &self.model.integrator,
            self.rho,
            &at,
            &inflow,
        ))
    }
}

/// The natural modes at Ω to start tracking from.
fn start_modes(model: &Model, rotor_speed: f64) -> Result<StartModes, AnalysisError> {
    Ok(StartModes::from_modes(
        &model.modes(rotor_speed)?,
        TRACKED_MODES,
    ))
}

/// Runs the flutter analysis of a rotor case (called by [`crate::flutter::analyse`]).
pub fn analyse(
    case: &Case,
    method: Method,
    states: Option<usize>,
    peters_he: inflow::PetersHeStates,
    sweep: Sweep,
) -> Result<FlutterAnalysis, Error> {
    let Kind::Rotor {
        rotor_speed: omega0,
        blades,
        ..
    } = case.kind
    else {
        return Err(InputError::new(
            &case.file,
            Some("structure.kind"),
            None,
            "the rotor analysis needs structure.kind = \"rotor\"",
        )
        .into());
    };
    let bad = |key: &str, msg: String| -> Error {
        InputError::new(&case.file, Some(key), None, msg).into()
    };
    let (from, to) = match sweep.variable {
        SweepVariable::RotorSpeed => (rpm_to_rad_s(sweep.from), rpm_to_rad_s(sweep.to)),
        _ => (sweep.from, sweep.to),
    };
    if sweep.variable == SweepVariable::RotorSpeed && from <= 0.0 {
        return Err(bad("sweep.from", "must be positive for a rotor-speed flutter sweep (the aerodynamics of a blade at rest vanish)".into()));
    }
    let inflow_ratio = case.analysis.inflow_ratio.unwrap_or(0.0);
    if inflow_ratio < 0.0 {
        return Err(bad(
            "analysis.inflow_ratio",
            format!("must not be negative, not {inflow_ratio} (λ = v/(ΩR) is the steady flow down through the disk; a wake above the rotor is not modelled)"),
        ));
    }
    let mut warnings = Vec::new();
    let forward_speed = match sweep.variable {
        SweepVariable::ForwardSpeed => {
            if case.analysis.forward_speed.is_some() {
                warnings.push(
                    "analysis.forward_speed is ignored: the sweep is over the forward speed"
                        .to_string(),
                );
            }
            0.0
        }
        _ => case.analysis.forward_speed.unwrap_or(0.0),
    };
    if forward_speed < 0.0 {
        return Err(bad(
            "analysis.forward_speed",
            format!("must not be negative, not {forward_speed}"),
        ));
    }
    let operating = Operating {
        variable: sweep.variable,
        nominal_rotor_speed: omega0,
        forward_speed,
    };
    if method == Method::LoewyK
        && (sweep.variable == SweepVariable::ForwardSpeed || forward_speed != 0.0)
    {
        return Err(bad("analysis.method", "loewy-k applies to hover only (section 4.2): sweep the rotor speed with analysis.forward_speed = 0".into()));
    }
    let model = Model::new(case)?;
    let params = linspace(from, to, sweep.points);
    let first = operating.at(params[0]).0;
    let start = start_modes(&model, first)?;
    let rho = case.air_density;
    let b = reference_half_chord(case);
    let radius = case.span.tip;
    let harmonic_method = matches!(
        method,
        Method::TheodorsenK | Method::TheodorsenPk | Method::LoewyK
    );
    let quadrature =
        harmonic_method.then(|| SpanQuadrature::new(&case.span, &model.basis, DEFAULT_NODES));
    let deficiency = harmonic_deficiency(
        method,
        inflow_ratio,
        radius,
        blades,
        case.analysis.frequency_ratio,
    );
    let strip_aero = quadrature.as_ref().map(|q| RotorStrip {
        quadrature: q,
        nw: model.basis.nw,
        nt: model.basis.nt,
        rho,
        operating,
        deficiency,
    });
    let p_aero: Option<Box<dyn StateSpaceAero + '_>> = match method {
        Method::WagnerP | Method::Peters2dP => {
            let states = match method {
                Method::WagnerP => wagner::jones_states(case.analysis.aspect_ratio),
                _ => peters_2d::section_states(states.unwrap_or(PETERS_2D_DEFAULT_STATES))
                    .map_err(|m| bad("analysis.states", m))?,
            };
            Some(Box::new(FiniteStateRotor {
                model: &model,
                rho,
                states,
                operating,
            }))
        }
        Method::PittPetersP | Method::PetersHeP => {
            let kind = match method {
                Method::PittPetersP => InflowKind::PittPeters,
                _ => InflowKind::PetersHe(peters_he),
            };
            let aero = InflowRotor {
                model: &model,
                rho,
                kind,
                inflow_ratio,
                operating,
            };
            // Surface a bad state count or flow as input errors before the sweep.
            let (w, u) = operating.at(params[0]);
            if let Err(m) = aero.inflow(w, u) {
                let key = if m.contains("Table 3.1") {
                    "analysis.states"
                } else {
                    "analysis.inflow_ratio"
                };
                return Err(bad(key, m));
            }
            Some(Box::new(aero))
        }
        _ => None,
    };
    let harmonic = strip_aero.as_ref().map(|aero| HarmonicRotor {
        model: &model,
        aero,
        start: &start,
        pk: method == Method::TheodorsenPk,
    });
    let p_solver = p_aero.as_deref().map(|aero| PMethod {
        aero,
        reference_half_chord: b,
    });
    let inner: &dyn RootSolver = match (&harmonic, &p_solver) {
        (Some(h), _) => h,
        (_, Some(p)) => p,
        _ => return Err(AnalysisError(format!("{} has no rotor solver", method.name())).into()),
    };
    let solver = Reduced {
        inner,
        operating,
        half_chord: b,
        radius,
    };
    let trace: Trace = trace(&solver, &params, &start);
    let (flutter, verdict, found) = conclude(&trace, from, to, &|p| describe(operating, p));
    warnings.extend(found);
    if let Deficiency::Loewy { .. } = deficiency {
        for f in flutter.iter().take(1) {
            let (w, _) = operating.at(f.speed);
            let bt = case.span.section_at(0.75 * radius).half_chord();
            let h = Deficiency::wake_spacing(inflow_ratio, radius, bt, blades);
            let m =
                Deficiency::frequency_ratio(case.analysis.frequency_ratio, f.frequency, w, blades);
            let k = bt * f.frequency / (0.75 * w * radius);
            if let Some(d) = loewy_resonance(k, h, m) {
                if d < RESONANCE_WARNING {
                    warnings.push(format!(
                        "Loewy's returning wake is near resonance at the flutter point (m = {m:.3}, kh = {:.3} at 0.75 R: |e^(kh + i2πm) − 1| = {d:.3}); C(k, h, m) tends to J1/(J1 + iJ0) there and the result is sensitive to m and λ",
                        k * h
                    ));
                }
            }
        }
    }
    let static_stiffness = |p: f64| -> Result<Mat<f64>, AnalysisError> {
        match (&strip_aero, &p_aero) {
            (Some(aero), _) => {
                let (w, _) = operating.at(p);
                let k = model.structure(w).stiffness;
                let f = aero.force(0.0, p);
                Ok(Mat::from_fn(k.nrows(), k.ncols(), |i, j| {
                    k[(i, j)] - f[(i, j)].re
                }))
            }
            (_, Some(aero)) => aero.model(p)?.static_stiffness(),
            _ => Ok(model.structure(operating.at(p).0).stiffness),
        }
    };
    let (divergence, failed) = divergence(&static_stiffness, from, to, sweep.points, &|p| {
        describe(operating, p)
    });
    warnings.extend(failed);
    Ok(FlutterAnalysis {
        method,
        variable: sweep.variable,
        from,
        to,
        trace,
        flutter,
        divergence,
        verdict,
        warnings,
    })
}

/// The deficiency a harmonic method uses (Theodorsen for the non-Loewy ones).
fn harmonic_deficiency(
    method: Method,
    inflow_ratio: f64,
    radius: f64,
    blades: u32,
    frequency_ratio: Option<f64>,
) -> Deficiency {
    if method == Method::LoewyK {
        Deficiency::Loewy {
            inflow_ratio,
            radius,
            blades,
            frequency_ratio,
        }
    } else {
        Deficiency::Theodorsen
    }
}

/// A sweep point in words.
fn describe(operating: Operating, p: f64) -> String {
    match operating.variable {
        SweepVariable::ForwardSpeed => format!("U∞ = {p:.3} m/s"),
        _ => format!("Ω = {:.3} rpm", rad_s_to_rpm(p)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::aero::inflow::PetersHeStates;
    use crate::case;
    use std::path::Path;

    fn blade() -> Case {
        let text = "title = \"t\"\n[structure]\nkind = \"rotor\"\nlength = 6.0\nroot = 0.3\nflap = \"clamped\"\nblades = 4\nrotor_speed_rpm = 200.0\n[structure.section]\nmass_per_length = 10.0\nchord = 0.4\ncg_offset = 0.02\npolar_inertia = 0.2\nei = 1e5\ngj = 1e4\nelastic_axis = -0.4\n[expansion]\nbasis = \"legendre\"\nbending_terms = 6\ntorsion_terms = 6\n";
        case::parse(Path::new("t.toml"), text, &[]).expect("valid case")
    }

    /// h → ∞ (a large steady inflow) turns Loewy's blade loads into Theodorsen's.
    #[test]
    fn loewy_with_infinite_wake_spacing_is_theodorsen() {
        let c = blade();
        let model = Model::new(&c).unwrap();
        let q = SpanQuadrature::new(&c.span, &model.basis, 8);
        let operating = Operating {
            variable: SweepVariable::RotorSpeed,
            nominal_rotor_speed: 20.0,
            forward_speed: 0.0,
        };
        let strip = |deficiency| RotorStrip {
            quadrature: &q,
            nw: 6,
            nt: 6,
            rho: 1.2,
            operating,
            deficiency,
        };
        let loewy = strip(Deficiency::Loewy {
            inflow_ratio: 1e6,
            radius: 6.0,
            blades: 4,
            frequency_ratio: Some(0.25),
        })
        .force(60.0, 21.0);
        let theo = strip(Deficiency::Theodorsen).force(60.0, 21.0);
        for i in 0..12 {
            for j in 0..12 {
                assert!(
                    (loewy[(i, j)] - theo[(i, j)]).norm() <= 1e-12 * theo[(i, i)].norm(),
                    "({i}, {j})"
                );
            }
        }
    }

    /// The modified k method and the p-k method on the same loads agree at
    /// the flutter point, where both are exact (g = 0, σ = 0).
    #[test]
    fn modified_k_and_pk_agree_on_a_rotor() {
        let mut c = blade();
        let sweep = Sweep {
            variable: SweepVariable::RotorSpeed,
            from: 100.0,
            to: 900.0,
            points: 17,
        };
        c.sweep = Some(sweep);
        let k = analyse(
            &c,
            Method::TheodorsenK,
            None,
            PetersHeStates::Total(21),
            sweep,
        )
        .map(|a| a.flutter.first().map(|p| p.speed));
        let pk = analyse(
            &c,
            Method::TheodorsenPk,
            None,
            PetersHeStates::Total(21),
            sweep,
        )
        .map(|a| a.flutter.first().map(|p| p.speed));
        let (Ok(Some(k)), Ok(Some(pk))) = (k, pk) else {
            panic!("both methods find the flutter point")
        };
        assert!(
            (k / pk - 1.0).abs() < 1e-4,
            "modified k {k} vs p-k {pk} rad/s"
        );
    }

    /// The blade-frame flow is regular for zero inflow and in forward flight.
    #[test]
    fn blade_flow_is_regular() {
        for (mu, lambda) in [(0.0, 0.0), (0.2, 0.0), (0.0, 0.05)] {
            let p = blade_flow(20.0, mu * 20.0 * 6.0, 6.0, lambda)
                .parameters()
                .expect("regular flow");
            assert!(p.mass_flow >= 1.0 + mu - 1e-12);
        }
    }
}
