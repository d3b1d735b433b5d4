//! The analysis methods (DESIGN.md, "Command line"): `analysis.method` and
//! `--method`, read by serde as one enum so that a bad name is reported
//! with its key and line like any other value.

use serde::Deserialize;

/// A flutter method: one aerodynamic theory and one solver.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Method {
    /// Theodorsen strip theory, k method (V-g; on a rotor the modified k
    /// method): damping meaningful only at g = 0.
    #[default]
    TheodorsenK,
    /// Theodorsen strip theory, p-k method: damping meaningful at every speed.
    TheodorsenPk,
    /// Loewy's returning wake C(k, h, m), modified k method, rotor in hover
    /// only; analysis.frequency_ratio fixes m, analysis.inflow_ratio sets h.
    LoewyK,
    /// Wagner's function (Jones's two lag states), p method; optional 3-D
    /// lift slope (analysis.aspect_ratio).
    WagnerP,
    /// Pitt-Peters 3-state dynamic inflow on one blade frozen at 90°
    /// azimuth, p method.
    PittPetersP,
    /// Peters-He finite-state wake on one blade frozen at 90° azimuth, p
    /// method; --states: a Table 3.1 total (1, 3, 6, 10, 15, 21, 28, …;
    /// default 21).
    PetersHeP,
    /// Peters' 2-D finite-state inflow, p method; --states N (1 to 10, best
    /// 8 to 10; default 8).
    #[serde(rename = "peters-2d-p")]
    Peters2dP,
}

impl Method {
    pub const ALL: [Method; 7] = [
        Method::TheodorsenK,
        Method::TheodorsenPk,
        Method::LoewyK,
        Method::WagnerP,
        Method::PittPetersP,
        Method::PetersHeP,
        Method::Peters2dP,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Method::TheodorsenK => "theodorsen-k",
            Method::TheodorsenPk => "theodorsen-pk",
            Method::LoewyK => "loewy-k",
            Method::WagnerP => "wagner-p",
            Method::PittPetersP => "pitt-peters-p",
            Method::PetersHeP => "peters-he-p",
            Method::Peters2dP => "peters-2d-p",
        }
    }

    /// One line on the method, for help texts and the schema.
    pub fn summary(self) -> &'static str {
        match self {
            Method::TheodorsenK => "Theodorsen strip theory, k method (V-g; on a rotor the modified k method): damping meaningful only at g = 0",
            Method::TheodorsenPk => "Theodorsen strip theory, p-k method: damping meaningful at every speed",
            Method::LoewyK => "Loewy's returning wake C(k, h, m), modified k method, rotor in hover only; analysis.frequency_ratio fixes m, analysis.inflow_ratio sets h",
            Method::WagnerP => "Wagner's function (Jones's two lag states), p method; optional 3-D lift slope (analysis.aspect_ratio)",
            Method::PittPetersP => "Pitt-Peters 3-state dynamic inflow on one blade frozen at 90° azimuth, p method",
            Method::PetersHeP => "Peters-He finite-state wake on one blade frozen at 90° azimuth, p method; --states: a Table 3.1 total (1, 3, 6, 10, 15, 21, 28, …; default 21)",
            Method::Peters2dP => "Peters' 2-D finite-state inflow, p method; --states N (1 to 10, best 8 to 10; default 8)",
        }
    }

    /// Whether the solver is a k-type (g is artificial damping, meaningful only at zero).
    pub fn is_k_type(self) -> bool {
        matches!(self, Method::TheodorsenK | Method::LoewyK)
    }

    /// Whether the method has inflow states (`analysis.states`, `--states`).
    pub fn has_states(self) -> bool {
        matches!(self, Method::PetersHeP | Method::Peters2dP)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// serde reads every method by its name, and nothing else.
    #[test]
    fn names_are_the_serde_names() {
        for m in Method::ALL {
            let v: Method = serde_json::from_value(serde_json::json!(m.name())).unwrap();
            assert_eq!(v, m);
        }
        let e = serde_json::from_value::<Method>(serde_json::json!("theodorsen")).unwrap_err();
        assert!(
            e.to_string().contains("unknown variant `theodorsen`"),
            "{e}"
        );
    }
}
