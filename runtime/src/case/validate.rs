//! Validation: the raw case → a validated [`Case`], with unit conversions
//! (rpm → rad/s, E × I → EI, cg_position → cg_offset).

use super::raw::{RawCase, RawSection, RawStructure};
use super::{
    bad, Analysis, BasisKind, Case, Expansion, ExpansionMethod, FlapRoot, Invalid, Kind, Sweep,
    SweepVariable, MAX_TERMS,
};
use crate::section::{Section, Segment, Span};
use std::path::Path;

fn positive(key: &str, v: f64) -> Result<f64, Invalid> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(bad(key, format!("must be a positive number, not {v}")))
    }
}

fn finite(key: &str, v: f64) -> Result<f64, Invalid> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(bad(key, format!("must be a finite number, not {v}")))
    }
}

pub(super) fn validate(path: &Path, raw: RawCase) -> Result<Case, Invalid> {
    let s = &raw.structure;
    let length = positive("structure.length", s.length)?;
    let root = finite("structure.root", s.root.unwrap_or(0.0))?;
    if root < 0.0 || root >= length {
        return Err(bad(
            "structure.root",
            format!("must lie in [0, length = {length}) m, not {root}"),
        ));
    }
    let kind = match s.kind.as_str() {
        "wing" => {
            for (k, present) in [
                ("structure.flap", s.flap.is_some()),
                ("structure.blades", s.blades.is_some()),
                ("structure.rotor_speed_rpm", s.rotor_speed_rpm.is_some()),
            ] {
                if present {
                    return Err(bad(
                        k,
                        "applies to a rotor only (structure.kind = \"rotor\")",
                    ));
                }
            }
            Kind::Wing
        }
        "rotor" => {
            let flap = match s.flap.as_deref().unwrap_or("hinged") {
                "hinged" => FlapRoot::Hinged,
                "clamped" => FlapRoot::Clamped,
                other => {
                    return Err(bad(
                        "structure.flap",
                        format!("must be \"hinged\" or \"clamped\", not \"{other}\""),
                    ))
                }
            };
            let blades = s.blades.ok_or_else(|| {
                bad(
                    "structure.blades",
                    "is required for a rotor (the number of blades)",
                )
            })?;
            if !(1..=64).contains(&blades) {
                return Err(bad(
                    "structure.blades",
                    format!("must be a whole number from 1 to 64, not {blades}"),
                ));
            }
            let rpm = s.rotor_speed_rpm.ok_or_else(|| {
                bad(
                    "structure.rotor_speed_rpm",
                    "is required for a rotor (the nominal rotor speed)",
                )
            })?;
            let rpm = positive("structure.rotor_speed_rpm", rpm)?;
            Kind::Rotor {
                flap,
                blades: blades as u32,
                rotor_speed: crate::model::rpm_to_rad_s(rpm),
            }
        }
        other => {
            return Err(bad(
                "structure.kind",
                format!("must be \"wing\" or \"rotor\", not \"{other}\""),
            ))
        }
    };
    let span = validate_span(s, root, length)?;

    let e = raw.expansion.as_ref();
    let method = match e
        .and_then(|e| e.method.as_deref())
        .unwrap_or("rayleigh-ritz")
    {
        "rayleigh-ritz" => ExpansionMethod::RayleighRitz,
        "galerkin" => ExpansionMethod::Galerkin,
        other => {
            return Err(bad(
                "expansion.method",
                format!("must be \"rayleigh-ritz\" or \"galerkin\", not \"{other}\""),
            ))
        }
    };
    let basis = match e.and_then(|e| e.basis.as_deref()).unwrap_or("legendre") {
        "monomial" => BasisKind::Monomial,
        "legendre" => BasisKind::Legendre,
        other => {
            return Err(bad(
                "expansion.basis",
                format!("must be \"monomial\" or \"legendre\", not \"{other}\""),
            ))
        }
    };
    let (max, default) = match method {
        ExpansionMethod::RayleighRitz => (MAX_TERMS, 10),
        ExpansionMethod::Galerkin => (2, 2),
    };
    let terms = |key: &str, v: Option<i64>| -> Result<usize, Invalid> {
        let v = v.unwrap_or(default);
        if v < 1 || v as usize > max {
            Err(bad(
                key,
                format!(
                    "must be a whole number from 1 to {max} for this expansion method, not {v}"
                ),
            ))
        } else {
            Ok(v as usize)
        }
    };
    let expansion = Expansion {
        method,
        basis,
        bending_terms: terms("expansion.bending_terms", e.and_then(|e| e.bending_terms))?,
        torsion_terms: terms("expansion.torsion_terms", e.and_then(|e| e.torsion_terms))?,
    };
    if method == ExpansionMethod::Galerkin && span.segments.len() > 1 {
        return Err(bad(
            "expansion.method",
            "\"galerkin\" uses the Newtonian form with EI W'''' and GJ Θ'', which needs a uniform section ([structure.section]); use \"rayleigh-ritz\" for segments or stations",
        ));
    }

    let air_density = match &raw.air {
        Some(a) => positive("air.density", a.density)?,
        None => 1.225,
    };

    let analysis = match raw.analysis {
        None => Analysis::default(),
        Some(a) => {
            let states = match a.states {
                None => None,
                Some(n) if n >= 1 => Some(n as usize),
                Some(n) => {
                    return Err(bad(
                        "analysis.states",
                        format!("must be a positive whole number, not {n}"),
                    ))
                }
            };
            let (harmonics, order) = match (a.harmonics, a.order) {
                (None, None) => (None, None),
                (Some(h), Some(o)) => {
                    let max = i64::from(kernels::peters_he::MAX_ORDER);
                    if !(0..=max).contains(&o) {
                        return Err(bad(
                            "analysis.order",
                            format!("must be a whole number from 0 to {max}, not {o}"),
                        ));
                    }
                    if !(0..=o).contains(&h) {
                        return Err(bad("analysis.harmonics", format!("must be a whole number from 0 to analysis.order = {o} (Table 3.1), not {h}")));
                    }
                    (Some(h as u32), Some(o as u32))
                }
                (Some(_), None) => {
                    return Err(bad(
                        "analysis.order",
                        "is missing: analysis.harmonics and analysis.order go together",
                    ))
                }
                (None, Some(_)) => {
                    return Err(bad(
                        "analysis.harmonics",
                        "is missing: analysis.harmonics and analysis.order go together",
                    ))
                }
            };
            if let Some(v) = a.aspect_ratio {
                positive("analysis.aspect_ratio", v)?;
            }
            if let Some(v) = a.inflow_ratio {
                finite("analysis.inflow_ratio", v)?;
            }
            if let Some(v) = a.frequency_ratio {
                positive("analysis.frequency_ratio", v)?;
            }
            if let Some(v) = a.forward_speed {
                finite("analysis.forward_speed", v)?;
            }
            Analysis {
                method: a.method,
                states,
                harmonics,
                order,
                aspect_ratio: a.aspect_ratio,
                inflow_ratio: a.inflow_ratio,
                frequency_ratio: a.frequency_ratio,
                forward_speed: a.forward_speed,
            }
        }
    };

    let sweep = match raw.sweep {
        None => None,
        Some(w) => {
            let variable = match w.variable.as_str() {
                "airspeed" => SweepVariable::Airspeed,
                "rotor_speed" => SweepVariable::RotorSpeed,
                "forward_speed" => SweepVariable::ForwardSpeed,
                other => {
                    return Err(bad(
                        "sweep.variable",
                        format!("must be \"airspeed\", \"rotor_speed\" or \"forward_speed\", not \"{other}\""),
                    ))
                }
            };
            let from = finite("sweep.from", w.from)?;
            let to = finite("sweep.to", w.to)?;
            if to <= from {
                return Err(bad(
                    "sweep.to",
                    format!("must be greater than sweep.from = {from}, not {to}"),
                ));
            }
            if variable != SweepVariable::ForwardSpeed && from < 0.0 {
                return Err(bad(
                    "sweep.from",
                    format!("must not be negative, not {from}"),
                ));
            }
            if !(2..=100_000).contains(&w.points) {
                return Err(bad(
                    "sweep.points",
                    format!("must be a whole number from 2 to 100000, not {}", w.points),
                ));
            }
            match (variable, kind) {
                (SweepVariable::Airspeed, Kind::Rotor { .. }) => {
                    return Err(bad(
                        "sweep.variable",
                        "a rotor sweeps \"rotor_speed\" or \"forward_speed\"",
                    ))
                }
                (SweepVariable::RotorSpeed | SweepVariable::ForwardSpeed, Kind::Wing) => {
                    return Err(bad("sweep.variable", "a wing sweeps \"airspeed\""))
                }
                _ => {}
            }
            Some(Sweep {
                variable,
                from,
                to,
                points: w.points as usize,
            })
        }
    };

    Ok(Case {
        file: path.to_path_buf(),
        title: raw.title.unwrap_or_else(|| "untitled case".to_string()),
        kind,
        span,
        expansion,
        air_density,
        analysis,
        sweep,
    })
}

fn validate_span(s: &RawStructure, root: f64, tip: f64) -> Result<Span, Invalid> {
    let given = [
        s.section.is_some(),
        s.segment.is_some(),
        s.station.is_some(),
    ];
    match given.iter().filter(|g| **g).count() {
        1 => {}
        0 => return Err(bad("structure.section", "is missing: give [structure.section], [[structure.segment]] or [[structure.station]]")),
        _ => return Err(bad("structure", "gives more than one of [structure.section], [[structure.segment]] and [[structure.station]]; give one")),
    }
    let moduli = (s.e_modulus, s.g_modulus);
    let only = |key: &str, sec: &RawSection, allowed: &[&str]| -> Result<(), Invalid> {
        for (name, given) in [
            ("from", sec.from.is_some()),
            ("to", sec.to.is_some()),
            ("r", sec.r.is_some()),
        ] {
            if given && !allowed.contains(&name) {
                return Err(bad(format!("{key}.{name}"), "is not a key of this table"));
            }
        }
        Ok(())
    };
    let segments = if let Some(sec) = &s.section {
        only("structure.section", sec, &[])?;
        vec![Segment {
            from: root,
            to: tip,
            section: section("structure.section", sec, moduli)?,
        }]
    } else if let Some(segs) = &s.segment {
        if segs.is_empty() {
            return Err(bad("structure.segment", "is empty"));
        }
        let mut out = Vec::with_capacity(segs.len());
        for (i, g) in segs.iter().enumerate() {
            let key = format!("structure.segment.{}", i + 1);
            only(&key, g, &["from", "to"])?;
            let from = finite(
                &format!("{key}.from"),
                g.from
                    .ok_or_else(|| bad(format!("{key}.from"), "is missing"))?,
            )?;
            let to = finite(
                &format!("{key}.to"),
                g.to.ok_or_else(|| bad(format!("{key}.to"), "is missing"))?,
            )?;
            if to <= from {
                return Err(bad(
                    format!("{key}.to"),
                    format!("must be greater than `from` = {from} m, not {to}"),
                ));
            }
            let expected = if i == 0 {
                root
            } else {
                out.last().map(|p: &Segment| p.to).unwrap_or(root)
            };
            if (from - expected).abs() > 1e-9 * tip.max(1.0) {
                let what = if i == 0 {
                    format!("must start at the root, r = {root} m")
                } else if from < expected {
                    format!("overlaps the previous segment, which ends at {expected} m")
                } else {
                    format!("leaves a gap after the previous segment, which ends at {expected} m")
                };
                return Err(bad(format!("{key}.from"), format!("{what}; it is {from}")));
            }
            out.push(Segment {
                from: expected,
                to,
                section: section(&key, g, moduli)?,
            });
        }
        let last = out.last().map(|s| s.to).unwrap_or(tip);
        if (last - tip).abs() > 1e-6 * tip.max(1.0) {
            return Err(bad(
                format!("structure.segment.{}.to", out.len()),
                format!("must end at the tip, structure.length = {tip} m; it is {last}"),
            ));
        }
        if let Some(l) = out.last_mut() {
            l.to = tip;
        }
        out
    } else {
        // Stations: each station's properties hold from the midpoint with the
        // previous station to the midpoint with the next; the first reaches back
        // to the root and the last out to the tip ("nearest station", as the
        // thesis distributes Couch's lumped masses, Appendix A).
        let st = s.station.as_deref().unwrap_or(&[]);
        if st.is_empty() {
            return Err(bad("structure.station", "is empty"));
        }
        let mut prev = f64::NEG_INFINITY;
        let mut rs = Vec::with_capacity(st.len());
        for (i, p) in st.iter().enumerate() {
            only(&format!("structure.station.{}", i + 1), p, &["r"])?;
            let key = format!("structure.station.{}.r", i + 1);
            let r = finite(&key, p.r.ok_or_else(|| bad(key.clone(), "is missing"))?)?;
            if r < root || r > tip {
                return Err(bad(
                    key,
                    format!("lies outside the blade [{root}, {tip}] m: {r}"),
                ));
            }
            if r <= prev {
                return Err(bad(
                    key,
                    format!("must be greater than the previous station's r = {prev} m, not {r}"),
                ));
            }
            prev = r;
            rs.push(r);
        }
        let mut out = Vec::with_capacity(st.len());
        for (i, p) in st.iter().enumerate() {
            let from = if i == 0 {
                root
            } else {
                0.5 * (rs[i - 1] + rs[i])
            };
            let to = if i + 1 == st.len() {
                tip
            } else {
                0.5 * (rs[i] + rs[i + 1])
            };
            out.push(Segment {
                from,
                to,
                section: section(&format!("structure.station.{}", i + 1), p, moduli)?,
            });
        }
        out
    };
    Ok(Span {
        root,
        tip,
        segments,
    })
}

fn section(
    key: &str,
    s: &RawSection,
    (e_default, g_default): (Option<f64>, Option<f64>),
) -> Result<Section, Invalid> {
    let req = |name: &str, v: Option<f64>| -> Result<f64, Invalid> {
        v.ok_or_else(|| bad(format!("{key}.{name}"), "is missing"))
    };
    let mass = positive(
        &format!("{key}.mass_per_length"),
        req("mass_per_length", s.mass_per_length)?,
    )?;
    let chord = positive(&format!("{key}.chord"), req("chord", s.chord)?)?;
    let polar = positive(
        &format!("{key}.polar_inertia"),
        req("polar_inertia", s.polar_inertia)?,
    )?;
    let a = finite(
        &format!("{key}.elastic_axis"),
        req("elastic_axis", s.elastic_axis)?,
    )?;
    if !(-1.0..=1.0).contains(&a) {
        return Err(bad(
            format!("{key}.elastic_axis"),
            format!("must lie on the chord, in [-1, 1] half-chords, not {a}"),
        ));
    }
    let b = 0.5 * chord;
    let (cg_key, cg_offset) = match (s.cg_offset, s.cg_position) {
        (Some(x), None) => ("cg_offset", finite(&format!("{key}.cg_offset"), x)?),
        (None, Some(e)) => (
            "cg_position",
            b * (finite(&format!("{key}.cg_position"), e)? - a),
        ),
        (None, None) => {
            return Err(bad(
                format!("{key}.cg_offset"),
                "is missing (or give cg_position, e in half-chords aft of mid-chord)",
            ))
        }
        (Some(_), Some(_)) => {
            return Err(bad(
                format!("{key}.cg_position"),
                "and cg_offset both given; give one",
            ))
        }
    };
    // Parallel axes: the inertia about the elastic axis is the inertia about
    // the centre of gravity, which is positive, plus m x_cg².
    let least = mass * cg_offset * cg_offset;
    if polar <= least {
        return Err(bad(
            format!("{key}.{cg_key}"),
            format!(
                "puts the centre of gravity {cg_offset} m from the elastic axis, so `{key}.polar_inertia` \
                 (= {polar} kg m) must exceed `{key}.mass_per_length` × cg_offset² = {least} kg m \
                 (parallel axis theorem); one of the two is wrong"
            ),
        ));
    }
    let stiffness = |name: &str,
                     direct: Option<f64>,
                     modulus_name: &str,
                     modulus: Option<f64>,
                     inertia_name: &str,
                     inertia: Option<f64>|
     -> Result<f64, Invalid> {
        match (direct, inertia) {
            (Some(v), None) => positive(&format!("{key}.{name}"), v),
            (None, Some(i)) => {
                let i = positive(&format!("{key}.{inertia_name}"), i)?;
                let m = modulus.ok_or_else(|| bad(format!("{key}.{modulus_name}"), format!("is missing (needed with {inertia_name}; it may also be given once in [structure])")))?;
                Ok(positive(&format!("{key}.{modulus_name}"), m)? * i)
            }
            (None, None) => Err(bad(
                format!("{key}.{name}"),
                format!("is missing (or give {modulus_name} and {inertia_name})"),
            )),
            (Some(_), Some(_)) => Err(bad(
                format!("{key}.{inertia_name}"),
                format!("and {name} both given; give one"),
            )),
        }
    };
    let ei = stiffness(
        "ei",
        s.ei,
        "e_modulus",
        s.e_modulus.or(e_default),
        "i_zz",
        s.i_zz,
    )?;
    let gj = stiffness("gj", s.gj, "g_modulus", s.g_modulus.or(g_default), "j", s.j)?;
    Ok(Section {
        mass_per_length: mass,
        chord,
        cg_offset,
        polar_inertia: polar,
        ei,
        gj,
        elastic_axis: a,
    })
}
