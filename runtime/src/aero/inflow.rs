//! Runtime dynamic-inflow models: Pitt–Peters (thesis section 2.3.4.1) and
//! Peters–He (section 2.3.4.2), behind one interface.
//!
//! # The common equation
//!
//! With nondimensional time τ = V_ref t / R, inflow λ = v_i / V_ref (positive
//! down through the disk) and the analysed blade's (or wing's) lift per unit
//! span L(r̄) (N/m, positive up), every model is
//!
//! ```text
//!     M dz/dτ + D z = diag(f) · p,
//!     p_n = trig_n(ψ) · ∫₀¹ ℓ(r̄) shape_n(r̄) dr̄,      ℓ = L / (ρ V_ref² R),
//!     λ(r̄, ψ) = Σ_n z_n · shape_n(r̄) · trig_n(ψ).
//! ```
//!
//! V_ref = ΩR for a rotor; for a fixed wing V_ref = U and section 3.4's
//! "ΩR is replaced by U" (the wing is one lifting line at ψ = 90° of a disk
//! of radius R = semi-span, with the free stream in the disk plane: μ = 1,
//! λ = 0, see [`Flow::fixed_wing`]).
//!
//! # Blades (the Q-blade sum of eqs. 2-53..2-55)
//!
//! The caller analyses one blade frozen at azimuth ψ. The constructors take
//! the blade count Q and assume that all Q blades, equally spaced at
//! ψ_q = ψ + 2πq/Q, carry the analysed blade's load (identical blades in
//! collective, in-phase motion). Then Σ_q trig(mψ_q) = S_m · trig(mψ) with
//! S_m = Q when Q divides m and S_m = 0 otherwise ([`blade_sum`]); S_m is
//! folded into f. **Q = 1 reproduces the thesis**: its fixed-wing and rotor
//! analyses use one lifting line at ψ = 90°, where "the summation terms in
//! the forcing functions disappear" (sections 3.5, 4.5). With Q ≥ 2 the
//! harmonics that are not multiples of Q are unforced (they cancel over the
//! blades) and stay in the model as free, decaying inflow modes.
//!
//! # Flow parameters (V_T, V)
//!
//! V_T = √(μ² + λ²) (eqs. 2-31/2-50) and V = (μ² + λ(λ + λ_m))/V_T
//! (eqs. 2-32/2-51, where the thesis's "λ₀" is the mean induced inflow λ_m)
//! with λ = λ_f + λ_m the total steady through-flow. In Peters' nonlinear
//! models the mean-inflow state (Pitt–Peters λ₀, Peters–He α_1^0 only) is
//! multiplied by V_T and every other state by V. A flutter analysis is a
//! perturbation about the steady state, and the perturbation of V_T·λ_m is
//! d(V_T λ_m)/dλ_m · δλ_m = V · δλ_m, so in the linearised equations every
//! state, the mean one included, carries V ([`MeanFlowParameter::Perturbation`],
//! the default). [`MeanFlowParameter::Total`] keeps V_T on the mean state as
//! eqs. 2-29 and 2-49 (He 1989) write it. For the fixed wing (μ = 1, λ = 0)
//! V_T = V = 1 and the choice does not matter; in hover with λ_f = 0 the
//! perturbation value is V = 2λ against V_T = λ. (The terms from the
//! dependence of V and of the skew angle on λ_m multiply trim cyclic
//! inflow and are not included.)
//!
//! A flow for which V_T or V is zero (hover with no through-flow) or for
//! which the influence matrix is singular is rejected with an error.
//!
//! # Azimuth 90°
//!
//! The caller evaluates trig_n(ψ) (see [`InflowModel::forcing_at`]). At the
//! thesis's ψ = 90° the forcing of the odd-m cosine states vanishes
//! (cos(mπ/2) = 0 for odd m), and so does that of the even-m sine states
//! (sin(mπ/2) = 0); the even-m cosine states, the mean-inflow family
//! included, keep theirs. Section 3.5's "which makes τ_n^mc equal to zero"
//! holds only for odd m. Unforced states still couple through D.
//!
//! # Limits (see the tests)
//!
//! * Hover, steady: Pitt–Peters gives λ₀ = C_T/(2V) = ΔP/(2V) for a uniform
//!   disk load. Peters–He gives, for every retained state, the
//!   pressure-weighted projection of the actuator-disk inflow λ = ΔP/(2V)
//!   of the load carried by the retained pressure modes; for a uniform load
//!   the lowest state gives λ₀ = √3 α_1^0 = (9/8) ΔP/(2V) alone (the
//!   elliptic load of equal thrust) and converges to ΔP/(2V) as radial
//!   states are added (65/64 with two, 1.00029 with the 8 of 120 states).
//! * Apparent mass of the mean inflow in C_T = M λ̇₀: 8/(3π) (Peters–He,
//!   impermeable disk), 128/(75π) (Pitt–Peters); 16/(45π) for both cyclic
//!   states in both models.
//! * Three Peters–He states have Pitt–Peters' pattern and skew dependence;
//!   in Pitt–Peters variables their L entries are 9/8 (λ₀λ₀), 75/64 (λ_sλ_s,
//!   λ_cλ_c) and 8/5 (λ₀λ_c, λ_cλ₀) times Pitt–Peters' at every skew angle.
//!   The Peters–He values are the exact Galerkin coefficients of the lowest
//!   Kinner modes (the thrust mode's first harmonic is (π/2) tan(χ/2) r̄ ×
//!   ΔP₀/(2V) in linear potential flow); Pitt–Peters' come from its own
//!   assumed loadings.
//!
//! # Which tables are used
//!
//! The Peters–He shapes, Γ coefficients and apparent masses come from the
//! tables generated at build time (`kernels::peters_he`: exact values rounded
//! once); the per-state-set arrangement of them is cached for the process.

use faer::linalg::solvers::DenseSolveCore;
use faer::Mat;
use kernels::peters_he;
use std::collections::HashMap;
use std::f64::consts::PI;
use std::sync::{Arc, Mutex, OnceLock};

/// Highest radial power (and harmonic) accepted by the Peters–He
/// constructors: 14, i.e. up to 120 states. The monomial form of the
/// normalised shapes cancels: Σ|c_q| reaches 1·10⁴ at order 10, 3.5·10⁵ at
/// order 14 (about 5.5 of 16 digits lost when evaluated in `f64`) and
/// 7·10⁷ at order 20.
pub const PETERS_HE_MAX_ORDER: u32 = peters_he::MAX_ORDER;

/// The azimuthal factor of a state: cos(mψ) or sin(mψ).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Trig {
    Cos(u32),
    Sin(u32),
}

impl Trig {
    /// The harmonic m.
    pub fn harmonic(self) -> u32 {
        match self {
            Trig::Cos(m) | Trig::Sin(m) => m,
        }
    }

    /// cos(mψ) or sin(mψ).
    pub fn eval(self, psi: f64) -> f64 {
        match self {
            Trig::Cos(m) => (f64::from(m) * psi).cos(),
            Trig::Sin(m) => (f64::from(m) * psi).sin(),
        }
    }
}

/// One inflow state: λ contribution z · shape(r̄) · trig(ψ).
#[derive(Clone, Debug, PartialEq)]
pub struct InflowState {
    /// The harmonic m (r) of the state.
    pub harmonic: u32,
    /// The radial index j (= n of the matching pressure mode). Pitt–Peters
    /// states use the index of their Peters–He twins: λ₀ ↔ 1, λ_s, λ_c ↔ 2.
    pub index: u32,
    /// cos(mψ) or sin(mψ).
    pub trig: Trig,
    /// The radial shape: monomial coefficients in r̄, lowest power first.
    pub shape: Vec<f64>,
}

impl InflowState {
    /// shape(r̄) by Horner's rule.
    pub fn shape_at(&self, r: f64) -> f64 {
        self.shape.iter().rev().fold(0.0, |acc, c| acc * r + c)
    }

    /// shape(r̄) · trig(ψ).
    pub fn value(&self, r: f64, psi: f64) -> f64 {
        self.shape_at(r) * self.trig.eval(psi)
    }
}

/// A dynamic-inflow model `M dz/dτ + D z = diag(f) p` (see the module docs).
#[derive(Clone, Debug)]
pub struct InflowModel {
    pub states: Vec<InflowState>,
    /// M: the coefficient of dz/dτ (apparent mass).
    pub mass: Mat<f64>,
    /// D: the coefficient of z — V L⁻¹ for Pitt–Peters (eq. 2-26), L̃⁻¹ V̂
    /// for Peters–He (eq. 2-42); with the default perturbation flow
    /// parameter V is a scalar and the two orders agree.
    pub damping: Mat<f64>,
    /// f_n: weight of the lift projection p_n in the equation of state n
    /// (normalisation of the forcing, ½ of Peters–He and blade sum included).
    pub forcing: Vec<f64>,
}

impl InflowModel {
    /// Number of states.
    pub fn len(&self) -> usize {
        self.states.len()
    }

    /// True for a model without states (never built by the constructors).
    pub fn is_empty(&self) -> bool {
        self.states.is_empty()
    }

    /// f_n · trig_n(ψ): the weight of ∫ℓ shape_n dr̄ in the equation of
    /// state n for a blade at azimuth ψ.
    pub fn forcing_at(&self, psi: f64) -> Vec<f64> {
        self.states
            .iter()
            .zip(&self.forcing)
            .map(|(s, f)| f * s.trig.eval(psi))
            .collect()
    }

    /// λ(r̄, ψ) = Σ z_n shape_n(r̄) trig_n(ψ).
    pub fn inflow(&self, z: &[f64], r: f64, psi: f64) -> Result<f64, String> {
        if z.len() != self.len() {
            return Err(format!(
                "inflow: {} state values given for a {}-state model",
                z.len(),
                self.len()
            ));
        }
        Ok(self
            .states
            .iter()
            .zip(z)
            .map(|(s, zn)| zn * s.value(r, psi))
            .sum())
    }

    /// The steady solution z of D z = diag(f) p.
    pub fn steady_state(&self, p: &[f64]) -> Result<Vec<f64>, String> {
        let n = self.len();
        if p.len() != n {
            return Err(format!(
                "steady_state: {} load projections given for a {n}-state model",
                p.len()
            ));
        }
        if n == 0 {
            return Ok(Vec::new());
        }
        let inv = inverse_checked(&self.damping, "the inflow damping matrix D")?;
        let rhs: Vec<f64> = self.forcing.iter().zip(p).map(|(f, pn)| f * pn).collect();
        let z: Vec<f64> = (0..n)
            .map(|i| (0..n).map(|k| inv[(i, k)] * rhs[k]).sum())
            .collect();
        if z.iter().all(|v| v.is_finite()) {
            Ok(z)
        } else {
            Err("steady_state: the load projections give a non-finite inflow".into())
        }
    }
}

/// Which flow parameter multiplies the mean-inflow state (see module docs).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum MeanFlowParameter {
    /// V, the derivative of V_T·λ_m: right for perturbation (flutter)
    /// equations. Every state then carries the same V.
    #[default]
    Perturbation,
    /// V_T, as eqs. 2-29 and 2-49 (He 1989) write the nonlinear model.
    Total,
}

/// The steady flow through the disk, normalised by V_ref.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Flow {
    /// μ ≥ 0: the in-plane (edgewise) free-stream speed / V_ref, eq. 2-34.
    /// A fixed wing in its own frame has μ = 1.
    pub advance_ratio: f64,
    /// λ = λ_f + λ_m: the total steady through-flow normal to the disk
    /// (free stream plus mean induced, positive down) / V_ref, eq. 2-33.
    pub inflow_ratio: f64,
    /// λ_m, the steady mean induced inflow (with the normalised shapes
    /// λ_m = √3 α_1^0, not √(3π)/2 α_1^0 as the thesis prints). `None`: the
    /// whole through-flow is induced, λ_m = λ (hover without climb; the
    /// fixed wing has λ = λ_m = 0).
    pub mean_induced: Option<f64>,
    /// χ, the wake skew angle from the disk normal, 0 ≤ χ ≤ π/2 (rad).
    /// `None`: χ = atan2(μ, |λ|) = π/2 − α with α of eq. 2-30.
    pub skew_angle: Option<f64>,
    /// Which flow parameter multiplies the mean-inflow state.
    pub mean_flow_parameter: MeanFlowParameter,
}

/// The derived flow quantities used by the models.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FlowParameters {
    /// V_T = √(μ² + λ²).
    pub total: f64,
    /// V = (μ² + λ(λ + λ_m)) / V_T.
    pub mass_flow: f64,
    /// The flow parameter of the mean-inflow state (V or V_T).
    pub mean_state: f64,
    /// λ_m.
    pub mean_induced: f64,
    /// α = π/2 − χ, the disk angle of attack of eq. 2-30.
    pub disk_angle: f64,
    /// χ.
    pub skew_angle: f64,
    /// X = tan(χ/2) = √((1 − sin α)/(1 + sin α)).
    pub skew_parameter: f64,
}

impl Flow {
    /// The fixed wing of section 3.4 in its own frame: μ = 1 (the free
    /// stream is the in-plane speed U = V_ref), λ = 0, so V_T = V = 1,
    /// α = 0 (χ = 90°, X = 1).
    pub fn fixed_wing() -> Flow {
        Flow {
            advance_ratio: 1.0,
            inflow_ratio: 0.0,
            mean_induced: None,
            skew_angle: None,
            mean_flow_parameter: MeanFlowParameter::Perturbation,
        }
    }

    /// Hover (μ = 0) with steady inflow ratio λ, all of it induced
    /// (λ_m = λ): V_T = λ, V = 2λ, α = 90°, χ = 0.
    pub fn hover(inflow_ratio: f64) -> Flow {
        Flow {
            advance_ratio: 0.0,
            inflow_ratio,
            mean_induced: None,
            skew_angle: None,
            mean_flow_parameter: MeanFlowParameter::Perturbation,
        }
    }

    /// Forward flight: advance ratio μ, total inflow λ and mean induced λ_m.
    pub fn forward_flight(advance_ratio: f64, inflow_ratio: f64, mean_induced: f64) -> Flow {
        Flow {
            advance_ratio,
            inflow_ratio,
            mean_induced: Some(mean_induced),
            skew_angle: None,
            mean_flow_parameter: MeanFlowParameter::Perturbation,
        }
    }

    /// Validates the flow and derives V_T, V, α, χ and X.
    pub fn parameters(&self) -> Result<FlowParameters, String> {
        let mu = self.advance_ratio;
        let lambda = self.inflow_ratio;
        if !mu.is_finite() || mu < 0.0 {
            return Err(format!(
                "flow: the advance ratio μ must be finite and ≥ 0, not {mu}"
            ));
        }
        if !lambda.is_finite() {
            return Err(format!(
                "flow: the inflow ratio λ must be finite, not {lambda}"
            ));
        }
        let lambda_m = self.mean_induced.unwrap_or(lambda);
        if !lambda_m.is_finite() {
            return Err(format!(
                "flow: the mean induced inflow λ_m must be finite, not {lambda_m}"
            ));
        }
        let total = mu.hypot(lambda);
        if total.is_nan() || total <= 1e-12 {
            return Err(
                "flow: V_T = √(μ² + λ²) is zero (no flow through or along the disk, e.g. hover \
                 with λ = 0); give a non-zero steady inflow ratio λ or advance ratio μ"
                    .into(),
            );
        }
        let mass_flow = (mu * mu + lambda * (lambda + lambda_m)) / total;
        if !mass_flow.is_finite() || mass_flow <= 1e-12 * total {
            return Err(format!(
                "flow: the mass-flow parameter V = (μ² + λ(λ + λ_m))/V_T = {mass_flow} is not \
                 positive, so the inflow equations have no restoring term (λ_m opposing λ, as in \
                 the vortex-ring state)"
            ));
        }
        // X = tan(χ/2); from the flow itself X = μ/(V_T + |λ|), which is
        // exactly 1 for the fixed wing and exactly 0 in axial flow
        let (skew, skew_parameter) = match self.skew_angle {
            Some(chi) => {
                if !chi.is_finite() || !(-1e-12..=PI / 2.0 + 1e-12).contains(&chi) {
                    return Err(format!(
                        "flow: the wake skew angle χ must lie in [0, π/2] rad, not {chi}"
                    ));
                }
                let chi = chi.clamp(0.0, PI / 2.0);
                (chi, chi.sin() / (1.0 + chi.cos()))
            }
            None => (mu.atan2(lambda.abs()), mu / (total + lambda.abs())),
        };
        let mean_state = match self.mean_flow_parameter {
            MeanFlowParameter::Perturbation => mass_flow,
            MeanFlowParameter::Total => total,
        };
        Ok(FlowParameters {
            total,
            mass_flow,
            mean_state,
            mean_induced: lambda_m,
            disk_angle: PI / 2.0 - skew,
            skew_angle: skew,
            skew_parameter,
        })
    }
}

/// S_m(Q) = Σ_q trig(m ψ_q) / trig(m ψ) over Q equally spaced blades:
/// Q when Q divides m (m = 0 included), 0 otherwise.
pub fn blade_sum(m: u32, blades: u32) -> f64 {
    if blades > 0 && m.is_multiple_of(blades) {
        f64::from(blades)
    } else {
        0.0
    }
}

fn check_blades(blades: u32) -> Result<(), String> {
    if blades == 0 {
        Err("the blade count Q must be at least 1 (1 for a fixed wing)".into())
    } else {
        Ok(())
    }
}

/// ‖A‖₁, the largest column sum.
fn norm1(a: &Mat<f64>) -> f64 {
    (0..a.ncols())
        .map(|j| (0..a.nrows()).map(|i| a[(i, j)].abs()).sum::<f64>())
        .fold(0.0, f64::max)
}

/// A⁻¹, or an error if A is not finite or numerically singular.
fn inverse_checked(a: &Mat<f64>, what: &str) -> Result<Mat<f64>, String> {
    let n = a.nrows();
    if n != a.ncols() {
        return Err(format!("{what} is not square ({n}×{})", a.ncols()));
    }
    if n == 0 {
        return Ok(Mat::zeros(0, 0));
    }
    if (0..n).any(|i| (0..n).any(|j| !a[(i, j)].is_finite())) {
        return Err(format!("{what} has non-finite entries"));
    }
    let inv = a.full_piv_lu().inverse();
    let cond = norm1(a) * norm1(&inv);
    if !cond.is_finite() || cond > 1e12 {
        return Err(format!(
            "{what} is singular for this flow (1-norm condition number {cond:.3e})"
        ));
    }
    Ok(inv)
}

fn diagonal(values: &[f64]) -> Mat<f64> {
    Mat::from_fn(values.len(), values.len(), |i, j| {
        if i == j {
            values[i]
        } else {
            0.0
        }
    })
}

/// The Pitt–Peters model (eqs. 2-25..2-34), states (λ₀, λ_s, λ_c) with
/// λ = λ₀ + λ_s r̄ sinψ + λ_c r̄ cosψ (eq. 2-25):
///
/// ```text
/// M̃ λ̇ + V L⁻¹ λ = (C_T, −C_L, −C_M)                          (2-26)
/// M̃ = diag(128/(75π), 16/(45π), 16/(45π))                     (2-27)
/// L = [ ½           0            −(15π/64) X ]
///     [ 0           4/(1+sinα)    0          ]                 (2-28)
///     [ (15π/64) X  0             4 sinα/(1+sinα) ],  X = √((1−sinα)/(1+sinα)) = tan(χ/2)
/// V = diag(V_mean, V, V)                                       (2-29)
/// ```
///
/// with α of eq. 2-30 (axial flow μ = 0 is α = 90°, where L = diag(½, 2, 2);
/// section 2.3.4.1's "hover is α = 0" is a slip) and the forcing
/// C_T = (1/π) Σ_q ∫ℓ_q dr̄, −C_L = (1/π) Σ_q ∫ℓ_q r̄ sinψ_q dr̄,
/// −C_M = (1/π) Σ_q ∫ℓ_q r̄ cosψ_q dr̄ (eqs. 2-35..2-37 with the azimuth
/// integral replaced by the blade sum and one consistent normalisation
/// ℓ = L/(ρV_ref²R); eqs. 3-103/3-106 and 4-96/4-99 mix 1/ρπR²U² with
/// 1/ρπR³U² and dimensional with normalised lift). So f = (S₀/π, S₁/π, S₁/π).
/// D = V L⁻¹ (eq. 2-26; eq. 3-172's order). Apparent mass of λ₀: 128/(75π)
/// (Pitt–Peters; the classical impermeable-disk value 8/(3π) is the
/// Peters–He one).
pub fn pitt_peters(flow: &Flow, blades: u32) -> Result<InflowModel, String> {
    check_blades(blades)?;
    let fp = flow.parameters()?;
    let x = fp.skew_parameter;
    // sin α = cos χ = (1 − X²)/(1 + X²), exact at both ends of the range
    let sin_a = (1.0 - x * x) / (1.0 + x * x);
    let k = 15.0 * PI / 64.0 * x;
    let mut l = Mat::<f64>::zeros(3, 3);
    l[(0, 0)] = 0.5;
    l[(0, 2)] = -k;
    l[(1, 1)] = 4.0 / (1.0 + sin_a);
    l[(2, 0)] = k;
    l[(2, 2)] = 4.0 * sin_a / (1.0 + sin_a);
    let l_inv = inverse_checked(&l, "the Pitt–Peters influence matrix L")?;
    let v = [fp.mean_state, fp.mass_flow, fp.mass_flow];
    let damping = Mat::from_fn(3, 3, |i, j| v[i] * l_inv[(i, j)]);
    let mass = diagonal(&[128.0 / (75.0 * PI), 16.0 / (45.0 * PI), 16.0 / (45.0 * PI)]);
    let forcing = vec![
        blade_sum(0, blades) / PI,
        blade_sum(1, blades) / PI,
        blade_sum(1, blades) / PI,
    ];
    let states = vec![
        InflowState {
            harmonic: 0,
            index: 1,
            trig: Trig::Cos(0),
            shape: vec![1.0],
        },
        InflowState {
            harmonic: 1,
            index: 2,
            trig: Trig::Sin(1),
            shape: vec![0.0, 1.0],
        },
        InflowState {
            harmonic: 1,
            index: 2,
            trig: Trig::Cos(1),
            shape: vec![0.0, 1.0],
        },
    ];
    finish(InflowModel {
        states,
        mass,
        damping,
        forcing,
    })
}

/// The state totals of Table 3.1 (max harmonic = max radial power = N,
/// total (N+1)(N+2)/2) accepted by [`peters_he`]: 1, 3, 6, …, 120.
pub fn peters_he_totals() -> Vec<usize> {
    (0..=PETERS_HE_MAX_ORDER as usize)
        .map(|n| (n + 1) * (n + 2) / 2)
        .collect()
}

/// The Peters–He model with the state count of a Table 3.1 row (harmonics
/// and radial power both N, total (N+1)(N+2)/2); see [`peters_he_harmonics`].
pub fn peters_he(total_states: usize, flow: &Flow, blades: u32) -> Result<InflowModel, String> {
    let totals = peters_he_totals();
    match totals.iter().position(|&t| t == total_states) {
        Some(order) => peters_he_harmonics(order as u32, order as u32, flow, blades),
        None => Err(format!(
            "Peters–He: {total_states} is not a state total of Table 3.1; valid totals are {}",
            totals
                .iter()
                .map(|t| t.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        )),
    }
}

/// The Peters–He model (eqs. 2-38..2-55, corrected) with harmonics
/// r = 0..=max_harmonic and radial shapes up to r̄^max_order.
///
/// States (Tables 3.1/3.2, eqs. 3-152/3-153): for each harmonic r the
/// indices j = r+1, r+3, … ≤ max_order + 1 (S_r = ⌊(max_order − r)/2⌋ + 1 of
/// them); first all cosine states α_j^r (r = 0, 1, …, j ascending), then
/// all sine states β_j^r (r = 1, 2, …). Total S₀ + 2(S₁ + … + S_M) (3-151).
///
/// Equations (normalised form of He 1989 / Peters & He 1995; eq. 2-42
/// lacks the apparent mass and the ½):
///
/// ```text
/// K α̇ + L̃ᶜ⁻¹ V̂ α = ½ τᶜ,     K β̇ + L̃ˢ⁻¹ V̂ β = ½ τˢ
/// K = diag((2/π) H_n^m)
/// L̃ᶜ (row (r,j), column (m,n)) = X^m Γ_jn^0m                       r = 0   (2-43)
///                             = [X^|m−r| + (−1)^l X^(m+r)] Γ_jn^rm  r ≥ 1   (2-44)
/// L̃ˢ                          = [X^|m−r| − (−1)^l X^(m+r)] Γ_jn^rm          (2-45, corrected:
///                                                    the thesis repeats 2-44's plus sign)
/// l = min(r, m), X = tan(χ/2), 0⁰ = 1, Γ normalised as in the generator's `peters_he`
/// V̂ = diag(V_mean for α_1^0, V for all others)                  (2-49..2-52)
/// τ_n^0 = (1/2π) Σ_q ∫ℓ_q φ_n^0 dr̄,  τ_n^mc,ms = (1/π) Σ_q ∫ℓ_q φ_n^m dr̄ {cos, sin}(mψ_q)
/// ```
///
/// (eqs. 2-53..2-55; the 1/(2π) of m = 0 pairs with the single X^m of the
/// r = 0 rows. Eqs. 3-158ff/4-146ff's factor 2 for m = 0 should be 1, i.e.
/// 2π·(1/2π).) Hence f_n = ½ · (1/(2π) for m = 0, 1/π otherwise) · S_m(Q)
/// and D = L̃⁻¹ V̂ (eq. 2-42's order; eqs. 3-172/4-160 write V L⁻¹, which is
/// the same for the default scalar V).
pub use crate::case::PetersHeStates;

/// The Peters–He model of a state selection.
pub fn peters_he_selected(
    states: PetersHeStates,
    flow: &Flow,
    blades: u32,
) -> Result<InflowModel, String> {
    match states {
        PetersHeStates::Total(n) => peters_he(n, flow, blades),
        PetersHeStates::Harmonics { harmonics, order } => {
            peters_he_harmonics(harmonics, order, flow, blades)
        }
    }
}

pub fn peters_he_harmonics(
    max_harmonic: u32,
    max_order: u32,
    flow: &Flow,
    blades: u32,
) -> Result<InflowModel, String> {
    check_blades(blades)?;
    if max_order > PETERS_HE_MAX_ORDER {
        return Err(format!(
            "Peters–He: radial power {max_order} is above the supported maximum \
             {PETERS_HE_MAX_ORDER}"
        ));
    }
    if max_harmonic > max_order {
        return Err(format!(
            "Peters–He: the number of harmonics ({max_harmonic}) cannot exceed the polynomial \
             order ({max_order}) (section 3.5)"
        ));
    }
    let fp = flow.parameters()?;
    let x = fp.skew_parameter;
    let tables = tables(max_harmonic, max_order)?;
    let (cos_pairs, sin_pairs) = (&tables.cos_pairs, &tables.sin_pairs);

    let xp = |k: u32| x.powi(k as i32);
    let cos_multiplier = |r: u32, m: u32| {
        if r == 0 {
            xp(m)
        } else {
            xp(m.abs_diff(r)) + sign_pow(r.min(m)) * xp(m + r)
        }
    };
    let sin_multiplier = |r: u32, m: u32| xp(m.abs_diff(r)) - sign_pow(r.min(m)) * xp(m + r);

    let l_cos = influence(cos_pairs, &tables.gamma_cos, cos_multiplier);
    let l_sin = influence(sin_pairs, &tables.gamma_sin, sin_multiplier);
    let v_cos: Vec<f64> = cos_pairs
        .iter()
        .map(|&(r, j)| {
            if (r, j) == (0, 1) {
                fp.mean_state
            } else {
                fp.mass_flow
            }
        })
        .collect();
    let v_sin = vec![fp.mass_flow; sin_pairs.len()];
    let d_cos = solve_right(&l_cos, &v_cos, "the Peters–He cosine influence matrix L̃ᶜ")?;
    let d_sin = solve_right(&l_sin, &v_sin, "the Peters–He sine influence matrix L̃ˢ")?;

    let (nc, ns) = (cos_pairs.len(), sin_pairs.len());
    let n = nc + ns;
    let mut damping = Mat::<f64>::zeros(n, n);
    for i in 0..nc {
        for j in 0..nc {
            damping[(i, j)] = d_cos[(i, j)];
        }
    }
    for i in 0..ns {
        for j in 0..ns {
            damping[(nc + i, nc + j)] = d_sin[(i, j)];
        }
    }

    let families = cos_pairs
        .iter()
        .map(|&(r, j)| (r, j, Trig::Cos(r)))
        .chain(sin_pairs.iter().map(|&(r, j)| (r, j, Trig::Sin(r))));
    let states: Vec<InflowState> = families
        .zip(&tables.shapes)
        .map(|((r, j, trig), shape)| InflowState {
            harmonic: r,
            index: j,
            trig,
            shape: shape.clone(),
        })
        .collect();
    let forcing = states
        .iter()
        .map(|s| {
            let c = if s.harmonic == 0 {
                1.0 / (2.0 * PI)
            } else {
                1.0 / PI
            };
            0.5 * c * blade_sum(s.harmonic, blades)
        })
        .collect();
    finish(InflowModel {
        states,
        mass: diagonal(&tables.masses),
        damping,
        forcing,
    })
}

/// The flow-independent Peters–He data of one state set: the state pairs,
/// Γ of both families (row-major), shapes and apparent masses, in state
/// order (cosine states, then sine states).
struct Tables {
    cos_pairs: Vec<(u32, u32)>,
    sin_pairs: Vec<(u32, u32)>,
    gamma_cos: Vec<f64>,
    gamma_sin: Vec<f64>,
    shapes: Vec<Vec<f64>>,
    masses: Vec<f64>,
}

type TableCache = Mutex<HashMap<(u32, u32), Arc<Tables>>>;

/// The tables for (max_harmonic, max_order), computed once per process from
/// the exact module (the three table look-ups to replace with generated
/// data: `phi_coefficients`, `gamma`, `apparent_mass`).
fn tables(max_harmonic: u32, max_order: u32) -> Result<Arc<Tables>, String> {
    static CACHE: OnceLock<TableCache> = OnceLock::new();
    let cache = CACHE.get_or_init(|| Mutex::new(HashMap::new()));
    let key = (max_harmonic, max_order);
    if let Some(t) = cache.lock().ok().and_then(|c| c.get(&key).cloned()) {
        return Ok(t);
    }
    let mut cos_pairs = Vec::new();
    let mut sin_pairs = Vec::new();
    for r in 0..=max_harmonic {
        for j in (r + 1..=max_order + 1).step_by(2) {
            cos_pairs.push((r, j));
            if r > 0 {
                sin_pairs.push((r, j));
            }
        }
    }
    let gammas = |pairs: &[(u32, u32)]| -> Result<Vec<f64>, String> {
        let mut g = Vec::with_capacity(pairs.len() * pairs.len());
        for &(r, j) in pairs {
            for &(m, n) in pairs {
                g.push(
                    peters_he::gamma(r, j, m, n)
                        .ok_or_else(|| format!("Γ_{j}{n}^{r}{m} is beyond the generated tables"))?,
                );
            }
        }
        Ok(g)
    };
    let gamma_cos = gammas(&cos_pairs)?;
    let gamma_sin = gammas(&sin_pairs)?;
    let mut shapes = Vec::new();
    let mut masses = Vec::new();
    for &(r, j) in cos_pairs.iter().chain(&sin_pairs) {
        shapes.push(
            peters_he::phi(r, j)
                .ok_or_else(|| format!("φ_{j}^{r} is beyond the generated tables"))?
                .to_vec(),
        );
        masses.push(peters_he::apparent_mass(r, j).ok_or_else(|| {
            format!("the apparent mass of (r, j) = ({r}, {j}) is beyond the generated tables")
        })?);
    }
    let t = Arc::new(Tables {
        cos_pairs,
        sin_pairs,
        gamma_cos,
        gamma_sin,
        shapes,
        masses,
    });
    if let Ok(mut c) = cache.lock() {
        c.insert(key, Arc::clone(&t));
    }
    Ok(t)
}

/// (−1)^l.
fn sign_pow(l: u32) -> f64 {
    if l.is_multiple_of(2) {
        1.0
    } else {
        -1.0
    }
}

/// L̃ for one family: entry (row (r,j), column (m,n)) = multiplier(r,m)·Γ_jn^rm.
fn influence(
    pairs: &[(u32, u32)],
    gamma: &[f64],
    multiplier: impl Fn(u32, u32) -> f64,
) -> Mat<f64> {
    let n = pairs.len();
    Mat::from_fn(n, n, |a, b| {
        let g = gamma[a * n + b];
        if g == 0.0 {
            0.0
        } else {
            multiplier(pairs[a].0, pairs[b].0) * g
        }
    })
}

/// L⁻¹ diag(v).
fn solve_right(l: &Mat<f64>, v: &[f64], what: &str) -> Result<Mat<f64>, String> {
    let inv = inverse_checked(l, what)?;
    Ok(Mat::from_fn(l.nrows(), l.ncols(), |i, j| {
        inv[(i, j)] * v[j]
    }))
}

/// Final sanity check: every matrix finite and of matching size.
fn finish(model: InflowModel) -> Result<InflowModel, String> {
    let n = model.states.len();
    let square = |m: &Mat<f64>| m.nrows() == n && m.ncols() == n;
    if !square(&model.mass) || !square(&model.damping) || model.forcing.len() != n {
        return Err("inflow model: inconsistent matrix sizes".into());
    }
    let finite = |m: &Mat<f64>| (0..n).all(|i| (0..n).all(|j| m[(i, j)].is_finite()));
    if !finite(&model.mass)
        || !finite(&model.damping)
        || !model.forcing.iter().all(|f| f.is_finite())
        || !model
            .states
            .iter()
            .all(|s| s.shape.iter().all(|c| c.is_finite()))
    {
        return Err("inflow model: non-finite coefficients for this flow".into());
    }
    Ok(model)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Gauss–Legendre nodes and weights on [0, 1].
    fn gauss(n: usize) -> Vec<(f64, f64)> {
        (1..=n)
            .map(|i| {
                let mut x = (PI * (i as f64 - 0.25) / (n as f64 + 0.5)).cos();
                let mut dp = 1.0;
                for _ in 0..100 {
                    let (mut p0, mut p1) = (1.0, x);
                    for k in 2..=n {
                        let kf = k as f64;
                        let p2 = ((2.0 * kf - 1.0) * x * p1 - (kf - 1.0) * p0) / kf;
                        p0 = p1;
                        p1 = p2;
                    }
                    dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
                    let dx = p1 / dp;
                    x -= dx;
                    if dx.abs() < 1e-16 {
                        break;
                    }
                }
                ((x + 1.0) / 2.0, 1.0 / ((1.0 - x * x) * dp * dp))
            })
            .collect()
    }

    /// ∫₀¹ g(r̄) dr̄ with r̄ = sin θ (smooth for √(1−r̄²) factors).
    fn integrate(g: impl Fn(f64) -> f64) -> f64 {
        gauss(48)
            .iter()
            .map(|&(u, w)| {
                let th = u * PI / 2.0;
                w * PI / 2.0 * g(th.sin()) * th.cos()
            })
            .sum()
    }

    /// p_n for a blade load ℓ(r̄) at azimuth ψ.
    fn projections(model: &InflowModel, lift: &dyn Fn(f64) -> f64, psi: f64) -> Vec<f64> {
        model
            .states
            .iter()
            .map(|s| s.trig.eval(psi) * integrate(|r| lift(r) * s.shape_at(r)))
            .collect()
    }

    fn state_pos(model: &InflowModel, trig: Trig, index: u32) -> usize {
        model
            .states
            .iter()
            .position(|s| s.trig == trig && s.index == index)
            .unwrap()
    }

    const MANY: u32 = 1000; // more blades than harmonics: an axisymmetric disk

    #[test]
    fn hover_uniform_load_pitt_peters_is_momentum() {
        let dp = 0.01; // ΔP / (ρ V_ref²)
        for (flow, v) in [
            (Flow::hover(0.05), 0.1),
            (
                Flow {
                    mean_flow_parameter: MeanFlowParameter::Total,
                    ..Flow::hover(0.05)
                },
                0.05,
            ),
        ] {
            let pp = pitt_peters(&flow, MANY).unwrap();
            // Q blades share the uniform disk load: Σ_q ℓ_q = 2π r̄ ΔP
            let lift = |r: f64| 2.0 * PI * r * dp / f64::from(MANY);
            let z = pp.steady_state(&projections(&pp, &lift, 0.3)).unwrap();
            assert!((z[0] - dp / (2.0 * v)).abs() < 1e-15, "{z:?}");
            assert!(z[1].abs() < 1e-15 && z[2].abs() < 1e-15);
            // D⁻¹ = L V⁻¹ with L = diag(½, 2, 2) in axial flow
            let l = pp.damping.full_piv_lu().inverse();
            let vs = [v, 0.1, 0.1];
            for (i, want) in [0.5, 2.0, 2.0].into_iter().enumerate() {
                assert!((l[(i, i)] * vs[i] - want).abs() < 1e-14);
            }
        }
    }

    /// Hover, steady: the Peters–He steady solution is the pressure-weighted
    /// projection of the actuator-disk relation λ = ΔP/(2V) onto the
    /// retained shapes, exactly, for a load in the span of the retained
    /// pressure modes (the elliptic load of the lowest mode). For the uniform
    /// load the lowest state alone sees only the thrust and gives the
    /// projection for the elliptic load of equal thrust, λ₀ = √3 α_1^0 =
    /// (9/8) ΔP/(2V); with every radial state added λ₀ converges to ΔP/(2V)
    /// (65/64 with two, then 1 + 5/1024, 1 + 35/16384, …), and so, more
    /// slowly because of the load's jump at the rim, does the disk-mean
    /// inflow.
    #[test]
    fn hover_peters_he_reproduces_actuator_disk() {
        let flow = Flow::hover(0.05);
        let v = 0.1;
        let dp = 0.01;
        let q = f64::from(MANY);
        let elliptic = |r: f64| 2.0 * PI * r * dp * (1.0 - r * r).sqrt() / q;
        let uniform = |r: f64| 2.0 * PI * r * dp / q;
        let momentum = dp / (2.0 * v);
        let (mut last_lowest, mut last_mean) = (f64::INFINITY, f64::INFINITY);
        println!("total  √3·α_1^0/(ΔP/2V)  disk-mean λ/(ΔP/2V)  λ(r̄=0.5)/(ΔP/2V)");
        for total in peters_he_totals() {
            let model = peters_he(total, &flow, MANY).unwrap();
            let z = model
                .steady_state(&projections(&model, &elliptic, 0.0))
                .unwrap();
            for (s, zn) in model.states.iter().zip(&z) {
                let want = if s.harmonic == 0 {
                    momentum * integrate(|r| (1.0 - r * r) * r * s.shape_at(r))
                } else {
                    0.0
                };
                assert!(
                    (zn - want).abs() < 1e-14,
                    "total {total} state {s:?}: {zn} vs {want}"
                );
            }
            let z = model
                .steady_state(&projections(&model, &uniform, 0.0))
                .unwrap();
            let lowest = 3f64.sqrt() * z[0] / momentum;
            let mean: f64 = model
                .states
                .iter()
                .zip(&z)
                .filter(|(s, _)| s.harmonic == 0)
                .map(|(s, zn)| zn * 2.0 * integrate(|r| r * s.shape_at(r)))
                .sum::<f64>()
                / momentum;
            let mid = model.inflow(&z, 0.5, 0.0).unwrap() / momentum;
            println!("{total:5}  {lowest:.6}  {mean:.6}  {mid:.6}");
            match total {
                1 => assert!((lowest - 9.0 / 8.0).abs() < 1e-14),
                6 => assert!((lowest - 65.0 / 64.0).abs() < 1e-14),
                15 => assert!((lowest - (1.0 + 5.0 / 1024.0)).abs() < 1e-14),
                _ => {}
            }
            assert!(lowest >= 1.0 && lowest <= last_lowest + 1e-15);
            assert!(mean >= 1.0 && mean <= last_mean + 1e-15);
            last_lowest = lowest;
            last_mean = mean;
        }
        assert!(last_lowest - 1.0 < 3e-4);
        assert!(last_mean - 1.0 < 6e-3);
    }

    #[test]
    fn lowest_state_apparent_masses() {
        let flow = Flow::fixed_wing();
        // C_T = (1/π)∫ℓ, λ₀ = √3 α_1^0, p₀ = ∫ℓ φ_1^0 = √3 π C_T  ⇒  C_T = M₀₀ λ̇₀ /(3π f₀)
        let ph = peters_he(3, &flow, 1).unwrap();
        let m_ph = ph.mass[(0, 0)] / (3.0 * PI * ph.forcing[0]);
        assert!((m_ph - 8.0 / (3.0 * PI)).abs() < 1e-15, "{m_ph}");
        let pp = pitt_peters(&flow, 1).unwrap();
        let m_pp = pp.mass[(0, 0)] / (PI * pp.forcing[0]);
        assert!((m_pp - 128.0 / (75.0 * PI)).abs() < 1e-15);
        // cyclic: −C_M = (1/π)∫ℓ r̄ cosψ, λ_c = (√30/2) α_2^1 ⇒ −C_M = M (4/30)/(π f) λ̇_c
        let c = state_pos(&ph, Trig::Cos(1), 2);
        let m_c = ph.mass[(c, c)] * (4.0 / 30.0) / (PI * ph.forcing[c]);
        assert!((m_c - 16.0 / (45.0 * PI)).abs() < 1e-15);
        assert!((pp.mass[(2, 2)] / (PI * pp.forcing[2]) - 16.0 / (45.0 * PI)).abs() < 1e-15);
        println!(
            "λ0 apparent mass: Peters–He {m_ph:.9} = 8/(3π), Pitt–Peters {m_pp:.9} = 128/(75π)"
        );
    }

    /// The three lowest Peters–He states have the structure of Pitt–Peters:
    /// after λ₀ = √3 α_1^0, λ_c = √(15/2) α_2^1, λ_s = √(15/2) β_2^1 and the
    /// matching rescaling of the forcing, the influence matrices have the
    /// same zero pattern and the same dependence on the skew angle; the
    /// constant ratios are the difference between Pitt–Peters' assumed
    /// loadings and the Galerkin projection with the lowest Kinner modes.
    #[test]
    fn three_states_have_pitt_peters_structure() {
        let pi = PI;
        for deg in [0.0f64, 10.0, 30.0, 45.0, 60.0, 80.0, 90.0] {
            let flow = Flow {
                skew_angle: Some(deg.to_radians()),
                ..Flow::forward_flight(0.2, 0.04, 0.03)
            };
            let v = flow.parameters().unwrap().mass_flow;
            let pp = pitt_peters(&flow, 1).unwrap();
            let ph = peters_he(3, &flow, 1).unwrap();
            // PH order (α_1^0, α_2^1, β_2^1) ↦ PP order (λ₀, λ_c, λ_s)
            let map = [0usize, 2, 1];
            let scale: Vec<f64> = ph.states.iter().map(|s| *s.shape.last().unwrap()).collect();
            let mut d_eq = Mat::<f64>::zeros(3, 3);
            let mut m_eq = [0.0; 3];
            for a in 0..3 {
                let fpp = pp.forcing[map[a]];
                m_eq[map[a]] = fpp * ph.mass[(a, a)] / (ph.forcing[a] * scale[a] * scale[a]);
                for b in 0..3 {
                    d_eq[(map[a], map[b])] =
                        fpp * ph.damping[(a, b)] / (ph.forcing[a] * scale[a] * scale[b]);
                }
            }
            let l_ph = d_eq.full_piv_lu().inverse();
            let l_pp = pp.damping.full_piv_lu().inverse();
            let mut row = String::new();
            for i in 0..3 {
                for j in 0..3 {
                    let (a, b) = (v * l_ph[(i, j)], v * l_pp[(i, j)]);
                    assert_eq!(
                        a.abs() < 1e-13,
                        b.abs() < 1e-13,
                        "pattern χ={deg} ({i},{j})"
                    );
                    if b.abs() > 1e-13 {
                        let want = match (i, j) {
                            (0, 0) => 9.0 / 8.0,
                            (1, 1) | (2, 2) => 75.0 / 64.0,
                            _ => 8.0 / 5.0,
                        };
                        assert!((a / b - want).abs() < 1e-12, "χ={deg} ({i},{j}) {a}/{b}");
                        row.push_str(&format!(" L{i}{j}: PH {a:+.6} PP {b:+.6};"));
                    }
                }
            }
            println!("χ={deg:4}°{row}");
            assert!((m_eq[0] - 8.0 / (3.0 * pi)).abs() < 1e-14);
            assert!((pp.mass[(0, 0)] - 128.0 / (75.0 * pi)).abs() < 1e-15);
            for (k, mk) in m_eq.iter().enumerate().skip(1) {
                assert!((mk - pp.mass[(k, k)]).abs() < 1e-14);
            }
        }
    }

    #[test]
    fn azimuth_90_only_odd_cosines_lose_their_forcing() {
        let model = peters_he(21, &Flow::fixed_wing(), 1).unwrap();
        let w = model.forcing_at(PI / 2.0);
        for ((s, wn), f) in model.states.iter().zip(&w).zip(&model.forcing) {
            let m = s.harmonic;
            let vanishes = match s.trig {
                Trig::Cos(_) => m % 2 == 1,
                Trig::Sin(_) => m % 2 == 0,
            };
            if vanishes {
                assert!(wn.abs() < 1e-15 * f.abs().max(1.0), "{s:?}");
            } else {
                assert!((wn.abs() - f.abs()).abs() < 1e-15, "{s:?}");
            }
        }
        // the even-m cosine states (mean-inflow family included) keep forcing
        assert!(model
            .states
            .iter()
            .zip(&w)
            .any(|(s, wn)| s.trig == Trig::Cos(2) && wn.abs() > 0.0));
    }

    #[test]
    fn all_totals_finite_and_sized() {
        let flows = [
            Flow::fixed_wing(),
            Flow::hover(0.05),
            Flow::forward_flight(0.3, 0.04, 0.03),
            Flow {
                mean_flow_parameter: MeanFlowParameter::Total,
                ..Flow::forward_flight(0.3, 0.04, 0.03)
            },
            Flow {
                skew_angle: Some(1e-3),
                ..Flow::hover(0.05)
            },
        ];
        for flow in &flows {
            for total in peters_he_totals() {
                let model = peters_he(total, flow, 1).unwrap();
                assert_eq!(model.len(), total);
                assert_eq!(model.mass.nrows(), total);
                assert_eq!(model.damping.ncols(), total);
                assert_eq!(model.forcing.len(), total);
                let z = model.steady_state(&vec![1.0; total]).unwrap();
                assert!(z.iter().all(|v| v.is_finite()));
            }
            let pp = pitt_peters(flow, 1).unwrap();
            assert_eq!(pp.len(), 3);
        }
        let m = peters_he_harmonics(3, 8, &Flow::fixed_wing(), 4).unwrap();
        assert_eq!(m.len(), 5 + 2 * (4 + 4 + 3));
    }

    /// Independent check of the skewed-wake coefficients: the linearised
    /// potential-flow inflow of single Kinner pressure modes, convected along
    /// a free stream skewed by X = tan(χ/2) = 0.5, was integrated numerically
    /// (pressure potential P_n^m(ν)Q_n^m(iη) in spheroidal coordinates,
    /// integrated upstream along the skewed streamline, then projected on
    /// the shapes with the pressure weight). The projections, which the
    /// steady Peters–He solution must reproduce, were (quadrature accuracy
    /// about 1e-5 for the thrust mode, 2e-3 for the moment modes):
    /// thrust mode (ΔP/2V = ν): α_1^0 0.433013, α_3^0 0.110240,
    /// α_2^1 0.286787 (= π/(2√30): first harmonic (π/2)X r̄ exactly),
    /// α_3^2 0.0503171; cosψ mode (ΔP/2V = ν r̄ cosψ): α_1^0 −0.09070,
    /// α_3^0 −0.08916, α_2^1 0.17130, α_3^2 0.06090; sinψ mode:
    /// β_2^1 0.285272, β_3^2 0.101621.
    #[test]
    fn skewed_wake_matches_potential_flow_quadrature() {
        let chi = 2.0 * 0.5f64.atan();
        let flow = Flow {
            skew_angle: Some(chi),
            ..Flow::forward_flight(0.2, 0.04, 0.03)
        };
        let v = flow.parameters().unwrap().mass_flow;
        let model = peters_he(10, &flow, 1).unwrap();
        let n = model.len();
        // steady response to one pressure mode: D z = ½ τ e_k
        let respond = |k: usize, tau: f64| {
            let p: Vec<f64> = (0..n)
                .map(|i| {
                    if i == k {
                        0.5 * tau / model.forcing[i]
                    } else {
                        0.0
                    }
                })
                .collect();
            model.steady_state(&p).unwrap()
        };
        let c01 = state_pos(&model, Trig::Cos(0), 1);
        let c03 = state_pos(&model, Trig::Cos(0), 3);
        let c12 = state_pos(&model, Trig::Cos(1), 2);
        let c23 = state_pos(&model, Trig::Cos(2), 3);
        let s12 = state_pos(&model, Trig::Sin(1), 2);
        let s23 = state_pos(&model, Trig::Sin(2), 3);
        let check = |got: f64, want: f64, tol: f64| {
            assert!((got - want).abs() <= tol * want.abs(), "{got} vs {want}");
        };
        let z = respond(c01, 2.0 * v / 3f64.sqrt());
        check(z[c01], 0.433013, 1e-5);
        check(z[c03], 0.110240, 1e-5);
        check(z[c12], 0.286787, 1e-5);
        check(z[c12], PI / (2.0 * 30f64.sqrt()), 1e-14);
        check(z[c23], 0.0503171, 1e-5);
        let z = respond(c12, 2.0 * v * 2.0 / 30f64.sqrt());
        check(z[c01], -0.09070, 3e-3);
        check(z[c03], -0.08916, 3e-3);
        check(z[c12], 0.17130, 3e-3);
        check(z[c23], 0.06090, 3e-3);
        let z = respond(s12, 2.0 * v * 2.0 / 30f64.sqrt());
        check(z[s12], 0.285272, 1e-5);
        check(z[s23], 0.101621, 1e-5);
    }

    #[test]
    fn bad_inputs_are_errors() {
        let ok = Flow::fixed_wing();
        for total in [0usize, 2, 4, 7, 67, 121, 136] {
            let e = peters_he(total, &ok, 1).unwrap_err();
            assert!(e.contains("1, 3, 6, 10"), "{e}");
        }
        let bad_flows = [
            Flow::hover(0.0),
            Flow::forward_flight(-0.1, 0.05, 0.05),
            Flow::forward_flight(f64::NAN, 0.05, 0.05),
            Flow::forward_flight(0.1, f64::INFINITY, 0.05),
            Flow::forward_flight(0.0, 0.05, -0.2),
            Flow {
                skew_angle: Some(2.0),
                ..ok
            },
            Flow {
                skew_angle: Some(-0.1),
                ..ok
            },
            Flow {
                mean_induced: Some(f64::NAN),
                ..ok
            },
        ];
        for flow in &bad_flows {
            assert!(pitt_peters(flow, 1).is_err(), "{flow:?}");
            assert!(peters_he(6, flow, 1).is_err(), "{flow:?}");
        }
        assert!(pitt_peters(&ok, 0).is_err());
        assert!(peters_he(3, &ok, 0).is_err());
        assert!(peters_he_harmonics(4, 3, &ok, 1).is_err());
        assert!(peters_he_harmonics(2, PETERS_HE_MAX_ORDER + 1, &ok, 1).is_err());
        let m = peters_he(3, &ok, 1).unwrap();
        assert!(m.inflow(&[1.0], 0.5, 0.0).is_err());
        assert!(m.steady_state(&[1.0, 2.0]).is_err());
    }

    #[test]
    fn blade_sums() {
        assert_eq!(blade_sum(0, 1), 1.0);
        assert_eq!(blade_sum(3, 1), 1.0);
        assert_eq!(blade_sum(0, 4), 4.0);
        assert_eq!(blade_sum(1, 4), 0.0);
        assert_eq!(blade_sum(8, 4), 4.0);
        assert_eq!(blade_sum(2, 0), 0.0);
        let m = peters_he(10, &Flow::hover(0.05), 2).unwrap();
        for (s, f) in m.states.iter().zip(&m.forcing) {
            assert_eq!(*f == 0.0, s.harmonic % 2 == 1);
        }
    }
}
