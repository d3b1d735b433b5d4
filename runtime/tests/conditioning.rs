//! Ill-conditioned shape-function bases are refused before any solve
//! (issue 8, finding 4), and what is accepted is accurate.

mod common;

use aeroflutter::case::DEFAULT_TRACKED_MODES;
use aeroflutter::case::{self, Case, Override};
use aeroflutter::model::Model;
use common::{case, run, s, stderr};

/// Goland at sea level in the monomial basis with 11 + 11 terms used to give
/// about 39 false flutter points under wagner-p, exit 0. Now every command
/// that builds the structure refuses it as bad input, naming the basis and
/// the term counts and pointing at the Legendre basis.
#[test]
fn goland_monomial_11_terms_is_refused_by_every_command() {
    let goland = case("goland.toml");
    let goland = s(&goland);
    let sets = [
        "--set",
        "expansion.basis=monomial",
        "--set",
        "expansion.bending_terms=11",
        "--set",
        "expansion.torsion_terms=11",
    ];
    let commands: [&[&str]; 3] = [
        &[
            "flutter",
            goland,
            "--method",
            "wagner-p",
            "--set",
            "air.density=1.225",
        ],
        &["modes", goland],
        &["sweep", goland, "--set", "air.density=1.0,1.225"],
    ];
    for command in commands {
        let args: Vec<&str> = command.iter().chain(&sets).copied().collect();
        let o = run(&args);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        for needle in [
            "expansion.basis",
            "expansion.bending_terms",
            "expansion.torsion_terms",
            "11 + 11",
            "basis = \"legendre\"",
        ] {
            assert!(err.contains(needle), "{args:?}: no {needle:?} in {err}");
        }
        assert!(
            o.stdout.is_empty(),
            "{args:?}: a refused case prints no result"
        );
    }
}

/// The hinged blade's `fan` diagram builds the structure too.
#[test]
fn fan_of_an_ill_conditioned_rotor_is_refused() {
    let o = run(&[
        "fan",
        s(&case("goland-rotating.toml")),
        "--rpm",
        "0:300:4",
        "--set",
        "expansion.basis=monomial",
        "--set",
        "expansion.bending_terms=12",
        "--set",
        "expansion.torsion_terms=12",
    ]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("expansion.basis") && err.contains("legendre"),
        "{err}"
    );
}

fn load(name: &str, basis: &str, nw: usize, nt: usize) -> Case {
    let sets = [
        format!("expansion.basis={basis}"),
        format!("expansion.bending_terms={nw}"),
        format!("expansion.torsion_terms={nt}"),
    ];
    let overrides: Vec<Override> = sets.iter().map(|s| Override::parse(s).unwrap()).collect();
    case::load(&case(name), &overrides).unwrap()
}

/// Natural frequencies at the nominal rotor speed (0 for a wing), or `None`
/// when the model is refused.
fn frequencies(case: &Case) -> Option<Vec<f64>> {
    let model = Model::new(case).ok()?;
    let modes = model
        .modes(model.nominal_rotor_speed())
        .expect("an accepted model has natural modes");
    Some(modes.iter().map(|m| m.frequency).collect())
}

/// The monomial and Legendre bases span the same space, so wherever the
/// conditioning check accepts the monomial basis its natural frequencies must
/// agree with the Legendre ones at the same term counts: the modes the flutter
/// analyses track within 1e-6. Every bending and torsion term count from 1 to
/// 16, on every shipped structure, wing and rotor; the Legendre basis is never
/// refused, and the check is not vacuous (it accepts Table 5.2's 8 + 8
/// monomial Goland and refuses 11 + 11).
#[test]
fn every_accepted_basis_gives_the_legendre_frequencies() {
    let mut accepted = 0;
    for name in [
        "goland.toml",
        "goland-rotating.toml",
        "couch.toml",
        "nrel-5mw.toml",
    ] {
        for nw in 1..=16 {
            for nt in 1..=16 {
                let reference = frequencies(&load(name, "legendre", nw, nt))
                    .unwrap_or_else(|| panic!("{name}: Legendre {nw} + {nt} refused"));
                let Some(monomial) = frequencies(&load(name, "monomial", nw, nt)) else {
                    continue;
                };
                accepted += 1;
                for (i, (m, l)) in monomial
                    .iter()
                    .zip(&reference)
                    .take(DEFAULT_TRACKED_MODES)
                    .enumerate()
                {
                    let error = if *l == 0.0 { *m } else { (m / l - 1.0).abs() };
                    assert!(
                        error < 1e-6,
                        "{name}, monomial {nw} + {nt}: mode {} at {m} rad/s against Legendre {l} (relative {error:.1e})",
                        i + 1
                    );
                }
            }
        }
    }
    assert!(
        accepted > 4 * 50,
        "only {accepted} monomial configurations accepted"
    );
    assert!(frequencies(&load("goland.toml", "monomial", 8, 8)).is_some());
    assert!(frequencies(&load("goland.toml", "monomial", 11, 11)).is_none());
}
