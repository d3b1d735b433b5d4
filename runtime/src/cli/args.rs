//! The command line's arguments (clap), and the case-key overrides its method
//! options stand for.

use aeroflutter::case::{
    method_overrides, methods_with_states, option_values, Case, MethodOption, Override, PAIRS,
    SOLVERS, THEORIES,
};
use aeroflutter::error::Error;
use clap::{ArgGroup, Args, Parser, Subcommand};
use std::path::{Path, PathBuf};

use super::{positive_integer, usage};

#[derive(Parser)]
#[command(
    name = "aeroflutter",
    version,
    about = "Flutter boundaries of fixed wings and rotor blades",
    long_about = "Flutter boundaries of fixed wings and rotor blades: a bending-torsion beam expanded in assumed modes, \
                  coupled to Theodorsen, Loewy, Wagner, Pitt-Peters, Peters-He or Peters 2-D aerodynamics.\n\n\
                  Exit status: 0 success, 1 the analysis failed, 2 bad input."
)]
pub(crate) struct Cli {
    #[command(subcommand)]
    pub(crate) command: Command,
}

#[derive(Args, Clone)]
pub(crate) struct Common {
    /// The case file (TOML).
    pub(crate) case: PathBuf,
    /// Override a case key by its dotted path, e.g. air.density=1.225 (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub(crate) set: Vec<String>,
    /// Print one JSON document on stdout instead of a table.
    #[arg(long)]
    pub(crate) json: bool,
}

/// The method options of `flutter`, `sweep` and `sensitivity`.
#[derive(Args, Clone)]
pub(crate) struct MethodArgs {
    #[arg(long, help = option_help(MethodOption::Method))]
    pub(crate) method: Option<String>,
    #[arg(long, help = option_help(MethodOption::Theory))]
    pub(crate) theory: Option<String>,
    #[arg(long, help = option_help(MethodOption::Solver))]
    pub(crate) solver: Option<String>,
    /// Inflow states, for the methods that have them.
    #[arg(long, allow_negative_numbers = true)]
    pub(crate) states: Option<i64>,
    /// How many modes to track, from the lowest up (default: analysis.tracked_modes, else 6).
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    pub(crate) tracked_modes: Option<i64>,
}

/// The help of `--method`, `--theory` and `--solver`, naming what each
/// takes from the method table.
fn option_help(option: MethodOption) -> String {
    let names = option_values(option);
    match option {
        MethodOption::Method => format!("Analysis method, a shorthand for a theory and a solver: {names} (default: analysis.method of the case, else theodorsen-k)"),
        MethodOption::Theory => format!("Aerodynamic theory, replacing the method's: {names} (default: analysis.theory)"),
        MethodOption::Solver => format!("Solver, replacing the method's: {names} (default: analysis.solver)"),
    }
}

impl MethodArgs {
    /// The options as overrides of the case keys they stand for (one
    /// precedence rule: an option beats the file), each with its name.
    pub(crate) fn overrides(&self, file: &Path) -> Result<Vec<(&'static str, Override)>, Error> {
        let methods = method_overrides(
            self.method.as_deref(),
            self.theory.as_deref(),
            self.solver.as_deref(),
        );
        let mut out: Vec<(&'static str, Override)> = methods
            .into_iter()
            .map(|(option, o)| {
                let name = match option {
                    MethodOption::Method => "--method",
                    MethodOption::Theory => "--theory",
                    MethodOption::Solver => "--solver",
                };
                (name, o)
            })
            .collect();
        let counts = [
            ("--states", "analysis.states", self.states),
            (
                "--tracked-modes",
                "analysis.tracked_modes",
                self.tracked_modes,
            ),
        ];
        for (option, key, n) in counts {
            if let Some(n) = n {
                let value = toml::Value::Integer(positive_integer(file, option, n)? as i64);
                let key = key.into();
                out.push((option, Override { key, value }));
            }
        }
        Ok(out)
    }

    /// An option the case's method would ignore is refused.
    pub(crate) fn check(&self, case: &Case) -> Result<(), Error> {
        let method = case.analysis.method;
        if self.states.is_some() && !method.has_states() {
            return Err(usage(
                &case.file,
                "--states",
                format!(
                    "{} has no inflow states to set; --states applies to {}",
                    method.name(),
                    methods_with_states()
                ),
            ));
        }
        Ok(())
    }
}

/// The case options of `sweep`, whose case is absent with --merge.
#[derive(Args, Clone)]
pub(crate) struct SweepTarget {
    /// The case file (TOML).
    #[arg(required_unless_present = "merge")]
    pub(crate) case: Option<PathBuf>,
    /// Override a case key by its dotted path; one takes the swept values KEY=V1,V2,... (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub(crate) set: Vec<String>,
    /// Print one JSON document on stdout instead of a table.
    #[arg(long)]
    pub(crate) json: bool,
}

impl SweepTarget {
    pub(crate) fn common(&self) -> Option<Common> {
        Some(Common {
            case: self.case.clone()?,
            set: self.set.clone(),
            json: self.json,
        })
    }
}

#[derive(Subcommand)]
pub(crate) enum Command {
    /// Natural frequencies and mode shapes (free vibration; --json gives each shape along the span, --plot draws them).
    #[command(
        after_help = "Example:\n  aeroflutter modes cases/goland.toml --count 5 --plot goland-modes.svg\n  aeroflutter modes cases/couch.toml --rpm 0"
    )]
    Modes {
        #[command(flatten)]
        common: Common,
        /// How many modes to report.
        #[arg(long, default_value_t = 6, allow_negative_numbers = true)]
        count: i64,
        /// Rotor speed in rpm (rotor cases; default: the case's nominal rotor speed).
        #[arg(long, allow_negative_numbers = true)]
        rpm: Option<f64>,
        /// Write the mode-shape plot (SVG: bending and torsion along the span) to this file.
        #[arg(long, value_name = "FILE.svg")]
        plot: Option<PathBuf>,
    },
    /// Flutter boundary: damping and frequency of every mode across the sweep (V-g, V-ω).
    #[command(
        after_help = flutter_help()
    )]
    Flutter {
        #[command(flatten)]
        common: Common,
        #[command(flatten)]
        analysis: MethodArgs,
        /// Write the V-g / V-ω plot (SVG) to this file.
        #[arg(long, value_name = "FILE.svg")]
        plot: Option<PathBuf>,
        /// Write the root locus (SVG, p-type methods) to this file.
        #[arg(long, value_name = "FILE.svg")]
        locus: Option<PathBuf>,
        /// Write one row per sweep point and mode (CSV) to this file.
        #[arg(long, value_name = "FILE.csv")]
        csv: Option<PathBuf>,
    },
    /// Flutter boundary against a case key: one flutter analysis per value, in parallel.
    #[command(
        after_help = "One --set takes a comma-separated list of numbers: the swept key (dotted path; an \
                            array-of-tables key without an index sets every entry). Other --set options fix keys.\n\n\
                            Example:\n  aeroflutter sweep cases/couch.toml --set structure.station.elastic_axis=-0.7,-0.5,-0.3,-0.1 \
                            --method wagner-p --plot couch-a.svg\n\n\
                            A value whose case or analysis fails is reported (a warning on stderr, `failed` in the table, \
                            an `error` in its JSON row, no CSV row, a gap in the plot) and the other values are kept: \
                            the exit status is then 0. When every value fails, the sweep fails with the first error.\n\n\
                            Large studies: --shard K/N --json runs the K-th of N equal parts of the values (e.g. one part per \
                            task of a Slurm array job), and `aeroflutter sweep --merge part-*.json` joins the parts' JSON into \
                            the table, --json and --csv output of the unsharded sweep."
    )]
    Sweep {
        #[command(flatten)]
        target: SweepTarget,
        #[command(flatten)]
        analysis: MethodArgs,
        /// Write the flutter boundary against the swept key (SVG) to this file.
        #[arg(long, value_name = "FILE.svg")]
        plot: Option<PathBuf>,
        /// Write one row per value and flutter point (CSV) to this file.
        #[arg(long, value_name = "FILE.csv")]
        csv: Option<PathBuf>,
        /// Run only the K-th of N equal parts of the values (with --json: a shard for --merge).
        #[arg(long, value_name = "K/N", allow_hyphen_values = true)]
        shard: Option<String>,
        /// Join the JSON of every shard of one sweep (no case file).
        #[arg(long, value_name = "SHARD.json", num_args = 1.., conflicts_with_all = ["case", "set", "shard", "plot", "method", "theory", "solver", "states", "tracked_modes", "full", "coarse_points"])]
        merge: Vec<PathBuf>,
        /// Run the full analysis of every value instead of continuing each value's flutter point from the last one (certified by a coarse sweep).
        #[arg(long)]
        full: bool,
        /// Points of the coarse sweep that certifies each continued flutter point as the first.
        #[arg(long, value_name = "N", default_value_t = aeroflutter::design::COARSE_POINTS, conflicts_with = "full")]
        coarse_points: usize,
    },
    /// Flutter sensitivities: the derivative of the flutter (and divergence) point with respect to every section property of every segment.
    #[command(
        after_help = "Methods: wagner-p and peters-2d-p (every sweep variable), pitt-peters-p and peters-he-p (every sweep variable), theodorsen-pk and theodorsen-k (wings and blades), loewy-k (blades in hover).\n\n\
                      Example:\n  aeroflutter sensitivity cases/goland.toml --method wagner-p --plot goland-sensitivity.svg --check 5"
    )]
    Sensitivity {
        #[command(flatten)]
        common: Common,
        #[command(flatten)]
        analysis: MethodArgs,
        /// Write every sensitivity (CSV) to this file.
        #[arg(long, value_name = "FILE.csv")]
        csv: Option<PathBuf>,
        /// Write each property's sensitivity along the span (SVG) to this file.
        #[arg(long, value_name = "FILE.svg")]
        plot: Option<PathBuf>,
        /// Check the N largest against central differences of two full analyses each (flutter, and divergence where the sweep has it).
        #[arg(
            long,
            value_name = "N",
            default_value_t = 0,
            allow_negative_numbers = true
        )]
        check: i64,
    },
    /// Fan (Campbell) diagram: natural frequencies against rotor speed.
    #[command(
        after_help = "Example:\n  aeroflutter fan cases/couch.toml --rpm 0:300:31 --plot couch-fan.svg"
    )]
    Fan {
        #[command(flatten)]
        common: Common,
        /// Rotor speeds FROM:TO:POINTS in rpm.
        #[arg(long, value_name = "FROM:TO:POINTS", allow_hyphen_values = true)]
        rpm: String,
        /// How many modes to follow.
        #[arg(long, default_value_t = 6, allow_negative_numbers = true)]
        count: i64,
        /// Write the fan plot (SVG) to this file.
        #[arg(long, value_name = "FILE.svg")]
        plot: Option<PathBuf>,
        /// Write one row per rotor speed and mode (CSV) to this file.
        #[arg(long, value_name = "FILE.csv")]
        csv: Option<PathBuf>,
    },
    /// Write a commented template case (every key, its unit, default and alternatives) that runs as written.
    #[command(
        group(ArgGroup::new("kind").required(true).args(["wing", "rotor"])),
        after_help = "Examples:\n  aeroflutter init --wing my-wing.toml && aeroflutter flutter my-wing.toml\n  \
                      aeroflutter init --rotor my-blade.toml && aeroflutter fan my-blade.toml --rpm 0:300:31\n\n\
                      An existing file is not overwritten unless --force is given (exit status 2)."
    )]
    Init {
        /// Write a fixed-wing template (the Goland wing's data; runs with `flutter`).
        #[arg(long, value_name = "FILE")]
        wing: Option<PathBuf>,
        /// Write a rotor-blade template (a hinged blade; runs with `modes` and `fan`).
        #[arg(long, value_name = "FILE")]
        rotor: Option<PathBuf>,
        /// Overwrite the file if it exists.
        #[arg(long)]
        force: bool,
    },
    /// Write a case file from another code's blade files.
    #[command(subcommand)]
    Import(ImportFormat),
    /// Print a JSON Schema (draft 2020-12) of the case file on stdout, for editors that check TOML.
    #[command(
        after_help = "Example:\n  aeroflutter schema > aeroflutter-case.schema.json\n\n\
                            Then point the editor's TOML schema setting at the file (e.g. Taplo / Even Better TOML: \
                            a `#:schema ./aeroflutter-case.schema.json` first line in the case)."
    )]
    Schema,
}

/// The formats `aeroflutter import` reads.
#[derive(Subcommand)]
pub(crate) enum ImportFormat {
    /// A HAWC2 blade (st, ae and htc files) as a station case of a clamped flap-torsion beam (docs/hawc2-import.md).
    #[command(
        after_help = "Example:\n  aeroflutter import hawc2 --st tests/data/iea-15-240-rwt/IEA_15MW_RWT_Blade_st_noFPM.st \\\n    \
                      --ae tests/data/iea-15-240-rwt/IEA_15MW_RWT_ae.dat --htc tests/data/iea-15-240-rwt/IEA_15MW_RWT_WTG_bodies_noFPM.htc \\\n    \
                      --rotor-speed-rpm 7.56 --out iea.toml\n\n\
                      A bad file is reported with its line and column or key (exit status 2) and --out is left as it was."
    )]
    Hawc2 {
        /// The HAWC2 structural (st) file.
        #[arg(long, value_name = "FILE")]
        st: PathBuf,
        /// The st set: M (subset 1) or M.S (default: the blade body's `set M S` in the htc, else 1.1).
        #[arg(long, value_name = "M[.S]")]
        set_number: Option<String>,
        /// The HAWC2 aerodynamic layout (ae) file.
        #[arg(long, value_name = "FILE")]
        ae: PathBuf,
        /// The ae set.
        #[arg(long, value_name = "N", default_value_t = 1)]
        ae_set: usize,
        /// The htc file with the blade's main body and its c2_def.
        #[arg(long, value_name = "FILE")]
        htc: PathBuf,
        /// The blade's main body (default: the first body named blade… with a c2_def).
        #[arg(long, value_name = "NAME")]
        body: Option<String>,
        /// Number of blades (default: the htc's bodies blade1, blade2, …).
        #[arg(long, value_name = "N")]
        blades: Option<usize>,
        /// Blade root radius in m (default: the length of the htc's hub body).
        #[arg(long, value_name = "M", allow_negative_numbers = true)]
        hub_radius: Option<f64>,
        /// Nominal (rated) rotor speed in rpm.
        #[arg(long, value_name = "RPM", allow_negative_numbers = true)]
        rotor_speed_rpm: f64,
        /// Air density in kg/m³.
        #[arg(
            long,
            value_name = "KG_M3",
            default_value_t = 1.225,
            allow_negative_numbers = true
        )]
        density: f64,
        /// The case's rotor-speed sweep FROM:TO:POINTS in rpm (default: 0.1 to 3 times the rotor speed, 59 points).
        #[arg(long, value_name = "FROM:TO:POINTS")]
        sweep_rpm: Option<String>,
        /// The case's title (default: "HAWC2 blade BODY (ST FILE NAME)").
        #[arg(long)]
        title: Option<String>,
        /// The case file to write (whole or not at all).
        #[arg(long, value_name = "CASE.toml")]
        out: PathBuf,
    },
}

impl Command {
    /// The method options of `flutter` and `sweep` as case-key overrides.
    pub(crate) fn options(&self) -> Vec<(&'static str, Override)> {
        match self {
            Command::Flutter {
                common, analysis, ..
            }
            | Command::Sensitivity {
                common, analysis, ..
            } => analysis.overrides(&common.case).unwrap_or_default(),
            Command::Sweep {
                target, analysis, ..
            } => target
                .case
                .as_deref()
                .and_then(|case| analysis.overrides(case).ok())
                .unwrap_or_default(),
            _ => Vec::new(),
        }
    }

    /// The case options of the commands that read a case.
    pub(crate) fn common(&self) -> Option<Common> {
        match self {
            Command::Modes { common, .. }
            | Command::Fan { common, .. }
            | Command::Flutter { common, .. }
            | Command::Sensitivity { common, .. } => Some(common.clone()),
            Command::Sweep { target, .. } => target.common(),
            Command::Init { .. } | Command::Schema | Command::Import(_) => None,
        }
    }
}

/// The methods, theories and solvers of the method table, one line each.
fn methods_help() -> String {
    let width = PAIRS.iter().map(|p| p.name.len()).max().unwrap_or(0) + 2;
    let line = |name: &str, summary: &str| format!("  {name:width$}{summary}\n");
    let mut out = String::from(
        "Methods (--method takes the shorthands; every pair T+S by --theory T --solver S):\n",
    );
    for p in &PAIRS {
        out += &line(p.name, p.summary);
    }
    out += "\nTheories (--theory):\n";
    for t in &THEORIES {
        out += &line(t.name, t.summary);
    }
    out += "\nSolvers (--solver):\n";
    for s in &SOLVERS {
        out += &line(s.name, s.summary);
    }
    out
}

/// `flutter --help`'s text after the options.
fn flutter_help() -> String {
    methods_help()
        + "\nExamples:\n  aeroflutter flutter cases/goland.toml --method theodorsen-pk --plot goland-vg.svg --csv goland.csv\n  \
           aeroflutter flutter cases/couch.toml --method loewy-k --set analysis.frequency_ratio=0.5\n  \
           aeroflutter flutter cases/couch.toml --solver p-k"
}
