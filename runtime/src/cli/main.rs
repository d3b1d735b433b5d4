//! The `aeroflutter` command line (docs/design.md, "Command line").

use aeroflutter::case::{self, Case, Override};
use aeroflutter::error::{AnalysisError, Error, InputError};
use aeroflutter::flutter;
use aeroflutter::model::Model;
use aeroflutter::parameter_sweep::Shard;
use aeroflutter::report;
use aeroflutter::report::documents::{self, FanDocument, FlutterDocument, ModesDocument};
use aeroflutter::report::{output, plot};
use aeroflutter::units::rpm_to_rad_s;
use clap::Parser;
use std::fmt::Display;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// mimalloc keeps freed blocks for reuse: the sweep's many small eigen
/// solves, run across threads, otherwise cost glibc's arenas a trim and a page
/// fault per solve (about 5–10 % of a p-method run).
#[cfg(feature = "mimalloc")]
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

mod args;
mod interrupt;
mod sweep;

use args::{Cli, Command, Common, ImportFormat, MethodArgs, SweepTarget};

/// A count option's value, which must be a positive integer.
pub(crate) fn positive_integer(file: &Path, option: &str, n: i64) -> Result<usize, Error> {
    usize::try_from(n)
        .ok()
        .filter(|n| *n > 0)
        .ok_or_else(|| usage(file, option, format!("must be a positive integer, not {n}")))
}

fn main() -> ExitCode {
    interrupt::clean_up_on_signals();
    aeroflutter::linalg::single_threaded();
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => return clap_exit(&e),
    };
    match run(&cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            let e = match cli.command.common() {
                Some(common) => explain(&common, &cli.command.options(), e),
                None => e,
            };
            say(&e);
            ExitCode::from(e.exit_code() as u8)
        }
    }
}

/// Writes one line to stderr. A closed stderr is ignored: `eprintln!` would panic.
fn say(message: impl Display) {
    let _ = writeln!(std::io::stderr(), "aeroflutter: {message}");
}

/// Prints clap's help, version or usage error; help that cannot be written
/// (a full device) is an error, a closed pipe is not.
fn clap_exit(e: &clap::Error) -> ExitCode {
    match e.print().and_then(|()| std::io::stdout().flush()) {
        Err(w) if !e.use_stderr() && w.kind() != std::io::ErrorKind::BrokenPipe => {
            say(format!("cannot write to standard output ({w})"));
            ExitCode::FAILURE
        }
        _ => ExitCode::from(e.exit_code() as u8),
    }
}

/// Writes the command's output on stdout. A closed pipe (`aeroflutter … | head`)
/// ends quietly; any other failure (a full device) is an error.
fn emit(text: &str) -> Result<(), Error> {
    let mut out = std::io::stdout().lock();
    written(out.write_all(text.as_bytes()).and_then(|()| out.flush()))
}

/// Writes a JSON document on stdout as it is serialized, through a buffer
/// ([`documents::write_json`]); failures as in [`emit`].
fn emit_json(doc: &impl serde::Serialize) -> Result<(), Error> {
    let mut out = std::io::BufWriter::with_capacity(1 << 16, std::io::stdout().lock());
    written(documents::write_json(&mut out, doc).and_then(|()| out.flush()))
}

/// The outcome of a write to stdout: a closed pipe is no error.
fn written(result: std::io::Result<()>) -> Result<(), Error> {
    match result {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => {
            Err(Error::Analysis(AnalysisError::Stdout {
                source: std::sync::Arc::new(e),
            }))
        }
        _ => Ok(()),
    }
}

/// Gives an input error its line in the case file, unless a `--set` or an
/// option gave the key's value; a key an option gave is named as the option.
pub(crate) fn explain(common: &Common, options: &[(&'static str, Override)], e: Error) -> Error {
    let Error::Input(mut e) = e else { return e };
    if e.file == common.case {
        if let Ok(text) = case::read_text(&common.case) {
            e = case::locate(e, &text, &overrides(common, options).unwrap_or_default());
        }
    }
    if let Some((option, _)) = options.iter().find(|(_, o)| e.key.as_ref() == Some(&o.key)) {
        e.key = Some(option.to_string());
    }
    e.into()
}

/// The `--set` overrides, then the options'.
fn overrides(
    common: &Common,
    options: &[(&'static str, Override)],
) -> Result<Vec<Override>, Error> {
    let mut out = common
        .set
        .iter()
        .map(|s| Override::parse(s).map_err(|m| InputError::new(&common.case, None, None, m)))
        .collect::<Result<Vec<_>, _>>()?;
    out.extend(options.iter().map(|(_, o)| o.clone()));
    Ok(out)
}

fn load(common: &Common, options: &[(&'static str, Override)]) -> Result<Case, Error> {
    Ok(case::load(&common.case, &overrides(common, options)?)?)
}

fn usage(file: &Path, option: &str, message: impl std::fmt::Display) -> Error {
    Error::Input(InputError::new(file, Some(option), None, message))
}

/// Checks the output files before the analysis ([`output::check_all`]).
fn check_outputs(case: &Path, outputs: &[(&str, Option<&Path>)]) -> Result<(), Error> {
    output::check_all(case, outputs).map_err(|(option, m)| usage(case, option, m))
}

/// Writes one output file, whole or not at all.
fn write_file(path: &Path, bytes: &[u8]) -> Result<(), Error> {
    output::write(path, bytes).map_err(|e| AnalysisError::write(path, e).into())
}

fn run(cli: &Cli) -> Result<(), Error> {
    match &cli.command {
        Command::Init { wing, rotor, force } => {
            init_command(wing.as_deref(), rotor.as_deref(), *force)
        }
        Command::Import(format) => import_command(format),
        Command::Schema => emit(&format!(
            "{}\n",
            serde_json::to_string_pretty(&aeroflutter::case::schema::case_schema())
                .unwrap_or_default()
        )),
        Command::Modes {
            common,
            count,
            rpm,
            plot: plot_path,
        } => modes_command(common, *count, *rpm, plot_path.as_deref()),
        Command::Flutter {
            common,
            analysis,
            plot: plot_path,
            locus,
            csv,
        } => flutter_command(
            common,
            analysis,
            plot_path.as_deref(),
            locus.as_deref(),
            csv.as_deref(),
        ),
        Command::Sweep {
            target,
            analysis,
            plot: plot_path,
            csv,
            shard,
            merge,
            full,
            coarse_points,
        } => sweep_command(
            target,
            analysis,
            plot_path.as_deref(),
            csv.as_deref(),
            shard.as_deref(),
            (!*full).then_some(*coarse_points),
            merge,
        ),
        Command::Sensitivity {
            common,
            analysis,
            csv,
            plot: plot_path,
            check,
        } => sensitivity_command(
            common,
            analysis,
            csv.as_deref(),
            plot_path.as_deref(),
            *check,
        ),
        Command::Fan {
            common,
            rpm,
            count,
            plot: plot_path,
            csv,
        } => fan(common, rpm, *count, plot_path.as_deref(), csv.as_deref()),
    }
}

/// `aeroflutter init`: a template case.
fn init_command(wing: Option<&Path>, rotor: Option<&Path>, force: bool) -> Result<(), Error> {
    let (path, template, next) = match (wing, rotor) {
        (Some(p), _) => (p, aeroflutter::case::templates::WING, "flutter"),
        (None, Some(p)) => (p, aeroflutter::case::templates::ROTOR, "modes"),
        (None, None) => {
            return Err(usage(
                Path::new("init"),
                "--wing",
                "give --wing FILE or --rotor FILE",
            ))
        }
    };
    init(path, template, force)?;
    emit(&format!(
        "Wrote {}; run: aeroflutter {next} {}\n",
        path.display(),
        path.display()
    ))
}

/// `aeroflutter import hawc2`: a station case from a HAWC2 blade.
fn import_command(format: &ImportFormat) -> Result<(), Error> {
    let ImportFormat::Hawc2 {
        st,
        set_number,
        ae,
        ae_set,
        htc,
        body,
        blades,
        hub_radius,
        rotor_speed_rpm,
        density,
        sweep_rpm,
        title,
        out,
    } = format;
    let option_error = |option: &str, m: String| usage(htc, option, m);
    let positive = |option: &str, x: f64| {
        if x.is_finite() && x > 0.0 {
            Ok(x)
        } else {
            Err(option_error(
                option,
                format!("must be a positive number, not {x}"),
            ))
        }
    };
    let st_set = set_number
        .as_deref()
        .map(|s| {
            parse_set_number(s).ok_or_else(|| {
                option_error(
                    "--set-number",
                    format!("must be M or M.S with positive integers, not `{s}`"),
                )
            })
        })
        .transpose()?;
    let rotor_speed_rpm = positive("--rotor-speed-rpm", *rotor_speed_rpm)?;
    use aeroflutter::case::hawc2::RotorSpeedSweep;
    let sweep = match sweep_rpm {
        Some(s) => {
            let v = parse_range(s).map_err(|m| option_error("--sweep-rpm", m))?;
            RotorSpeedSweep {
                from_rpm: v[0],
                to_rpm: v[v.len() - 1],
                points: v.len(),
            }
        }
        None => RotorSpeedSweep {
            from_rpm: 0.1 * rotor_speed_rpm,
            to_rpm: 3.0 * rotor_speed_rpm,
            points: 59,
        },
    };
    if sweep.from_rpm <= 0.0 {
        return Err(option_error("--sweep-rpm", "must start above 0 rpm".into()));
    }
    let options = aeroflutter::case::hawc2::ImportOptions {
        title: title.clone(),
        body: body.clone(),
        st_set,
        ae_set: *ae_set,
        blades: match blades {
            Some(0) => return Err(option_error("--blades", "must be at least 1".into())),
            b => *b,
        },
        hub_radius: match hub_radius {
            Some(h) if !(h.is_finite() && *h >= 0.0) => {
                return Err(option_error(
                    "--hub-radius",
                    format!("must be a non-negative radius in m, not {h}"),
                ))
            }
            h => *h,
        },
        rotor_speed_rpm,
        density: positive("--density", *density)?,
        sweep,
    };
    let files = aeroflutter::case::hawc2::Hawc2Files { st, ae, htc };
    // --out must not be one of the files it is made from.
    for input in [st, ae, htc] {
        check_outputs(input, &[("--out", Some(out))])?;
    }
    let blade = aeroflutter::case::hawc2::read_blade(files, &options)?;
    let text = aeroflutter::case::hawc2::case_text(files, &options, &blade);
    // The case must load as written before it replaces --out.
    case::parse(out, &text, &[])?;
    write_file(out, text.as_bytes())?;
    emit(&format!(
        "Wrote {} ({} stations, r = {} to {} m); run: aeroflutter modes {}\n",
        out.display(),
        blade.stations.len(),
        blade.root,
        blade.tip,
        out.display()
    ))
}

/// `aeroflutter modes`: natural frequencies and mode shapes.
fn modes_command(
    common: &Common,
    count: i64,
    rpm: Option<f64>,
    plot_path: Option<&Path>,
) -> Result<(), Error> {
    let count = positive_integer(&common.case, "--count", count)?;
    let case = load(common, &[])?;
    let model = Model::new(&case)?;
    let omega = match rpm {
        Some(r) if !(r.is_finite() && r >= 0.0) => {
            return Err(usage(
                &common.case,
                "--rpm",
                format!("must be a non-negative rotor speed in rpm, not {r}"),
            ))
        }
        Some(_) if model.nominal_rotor_speed() == 0.0 => {
            return Err(usage(&common.case, "--rpm", "applies to rotor cases only"))
        }
        Some(r) => rpm_to_rad_s(r),
        None => model.nominal_rotor_speed(),
    };
    check_outputs(&common.case, &[("--plot", plot_path)])?;
    let modes = model.modes(omega)?;
    let modes = &modes[..count.min(modes.len())];
    if let Some(path) = plot_path {
        let p = report::modes::plot(&model, omega, modes);
        let svg = plot::shape_svg(&p, 900, 700).map_err(plot_error)?;
        write_file(path, svg.as_bytes())?;
    }
    if common.json {
        emit_json(&ModesDocument::new(&model, modes))
    } else {
        emit(&report::modes::table(&case, omega, modes))
    }
}

/// `aeroflutter flutter`: the flutter boundary.
fn flutter_command(
    common: &Common,
    analysis: &MethodArgs,
    plot_path: Option<&Path>,
    locus: Option<&Path>,
    csv: Option<&Path>,
) -> Result<(), Error> {
    let case = load(common, &analysis.overrides(&common.case)?)?;
    analysis.check(&case)?;
    let method = case.analysis.method;
    if locus.is_some() && method.is_k_type() {
        return Err(locus_refused(&common.case));
    }
    check_outputs(
        &common.case,
        &[("--csv", csv), ("--plot", plot_path), ("--locus", locus)],
    )?;
    let analysis = flutter::analyse(&case)?;
    for w in &analysis.warnings {
        say(format!("warning: {w}"));
    }
    // Every output is made before any is written.
    let mut files = Vec::new();
    if let Some(path) = csv {
        files.push((path, report::flutter::csv(&analysis)));
    }
    if let Some(path) = plot_path {
        let vg = report::flutter::vg_plot(&case, &analysis);
        files.push((path, plot::vg_svg(&vg, 900, 760).map_err(plot_error)?));
    }
    if let Some(path) = locus {
        let locus = report::flutter::locus_plot(&case, &analysis)
            .ok_or_else(|| locus_refused(&common.case))?;
        files.push((path, plot::locus_svg(&locus, 900, 700).map_err(plot_error)?));
    }
    for (path, text) in &files {
        write_file(path, text.as_bytes())?;
    }
    if common.json {
        emit_json(&FlutterDocument::new(&case, &analysis))
    } else {
        emit(&report::flutter::table(&case, &analysis))
    }
}

/// `aeroflutter sweep`: the flutter boundary against a case key, or the
/// shards of one joined.
fn sweep_command(
    target: &SweepTarget,
    analysis: &MethodArgs,
    plot_path: Option<&Path>,
    csv: Option<&Path>,
    shard: Option<&str>,
    continued: Option<usize>,
    merge: &[PathBuf],
) -> Result<(), Error> {
    match target.common() {
        _ if !merge.is_empty() => sweep::merge_shards(merge, target.json, csv),
        Some(common) => {
            let shard = shard
                .map(|s| Shard::parse(s).map_err(|m| usage(&common.case, "--shard", m)))
                .transpose()?;
            sweep::sweep(&common, analysis, (plot_path, csv), shard, continued)
        }
        None => Err(usage(
            Path::new("sweep"),
            "CASE",
            "give the case file, or --merge SHARD.json...",
        )),
    }
}

/// `aeroflutter sensitivity`: the flutter sensitivities, optionally checked
/// against central differences.
fn sensitivity_command(
    common: &Common,
    analysis: &MethodArgs,
    csv: Option<&Path>,
    plot_path: Option<&Path>,
    check: i64,
) -> Result<(), Error> {
    let check = usize::try_from(check).map_err(|_| {
        usage(
            &common.case,
            "--check",
            format!("must be a whole number ≥ 0 (how many sensitivities to check), not {check}"),
        )
    })?;
    let case = load(common, &analysis.overrides(&common.case)?)?;
    analysis.check(&case)?;
    check_outputs(&common.case, &[("--csv", csv), ("--plot", plot_path)])?;
    let s = aeroflutter::sensitivity::analyse(&case)?;
    for w in &s.analysis.warnings {
        say(format!("warning: {w}"));
    }
    // A check whose analyses fail leaves its row unchecked, with a
    // warning: the table itself stands.
    let checks: Vec<report::sensitivity::Check> = s
        .flutter
        .iter()
        .take(check)
        .map(|e| {
            use aeroflutter::sensitivity::{central_difference, Boundary, CHECK_STEP};
            let fd = |b| {
                central_difference(&case, e.parameter, CHECK_STEP, b).map_err(|error| {
                    report::sensitivity::CheckFailure {
                        step: CHECK_STEP,
                        error,
                    }
                })
            };
            report::sensitivity::Check {
                parameter: e.parameter,
                central_difference: fd(Boundary::Flutter),
                divergence: s.divergence.map(|_| fd(Boundary::Divergence)),
            }
        })
        .collect();
    for c in &checks {
        if let Some(why) = c.failure() {
            say(format!(
                "warning: the central difference of {} is unchecked: {why}",
                c.parameter.name()
            ));
        }
    }
    let mut files = Vec::new();
    if let Some(path) = csv {
        files.push((path, report::sensitivity::csv(&case, &s)));
    }
    if let Some(path) = plot_path {
        files.push((path, report::sensitivity::span_svg(&case, &s, 900)));
    }
    for (path, text) in &files {
        write_file(path, text.as_bytes())?;
    }
    if common.json {
        emit_json(&report::sensitivity::SensitivityDocument::new(
            &case, &s, &checks,
        ))
    } else {
        emit(&report::sensitivity::table(&case, &s, &checks))
    }
}

fn locus_refused(file: &Path) -> Error {
    usage(
        file,
        "--locus",
        "a root locus needs a p-type method (the k method has no roots p)",
    )
}

/// `aeroflutter fan`: natural frequencies against rotor speed.
fn fan(
    common: &Common,
    rpm: &str,
    count: i64,
    plot_path: Option<&Path>,
    csv: Option<&Path>,
) -> Result<(), Error> {
    let count = positive_integer(&common.case, "--count", count)?;
    let case = load(common, &[])?;
    let model = Model::new(&case)?;
    if model.nominal_rotor_speed() == 0.0 {
        return Err(usage(
            &common.case,
            "fan",
            "a fan diagram needs a rotor case (structure.kind = \"rotor\")",
        ));
    }
    let speeds = parse_range(rpm).map_err(|m| usage(&common.case, "--rpm", m))?;
    check_outputs(&common.case, &[("--csv", csv), ("--plot", plot_path)])?;
    let fan = aeroflutter::model::fan::fan(&model, &speeds, count)?;
    let mut files = Vec::new();
    if let Some(path) = csv {
        files.push((path, report::fan::csv(&fan)));
    }
    if let Some(path) = plot_path {
        let p = report::fan::plot(&case, &fan, model.nominal_rotor_speed());
        files.push((path, plot::fan_svg(&p, 900, 600).map_err(plot_error)?));
    }
    for (path, text) in &files {
        write_file(path, text.as_bytes())?;
    }
    if common.json {
        emit_json(&FanDocument::new(&fan))
    } else {
        emit(&report::fan::table(&fan, count))
    }
}

/// Writes a template case, whole or not at all; refuses to replace an
/// existing file unless `force`.
fn init(path: &Path, template: &str, force: bool) -> Result<(), Error> {
    if !force && std::fs::symlink_metadata(path).is_ok() {
        return Err(Error::Input(InputError::new(
            path,
            None,
            None,
            "the file exists; pass --force to overwrite it",
        )));
    }
    write_file(path, template.as_bytes())
}

fn plot_error(e: plot::PlotError) -> Error {
    Error::Analysis(AnalysisError::plot(e))
}

/// `M` or `M.S`: an st main set and subset (subset 1 when not given).
fn parse_set_number(s: &str) -> Option<aeroflutter::case::hawc2::st::SetNumber> {
    let (m, sub) = s.split_once('.').unwrap_or((s, "1"));
    let main = m.trim().parse().ok().filter(|n| *n > 0)?;
    let sub = sub.trim().parse().ok().filter(|n| *n > 0)?;
    Some(aeroflutter::case::hawc2::st::SetNumber { main, sub })
}

fn parse_range(s: &str) -> Result<Vec<f64>, String> {
    let parts: Vec<&str> = s.split(':').collect();
    let bad = || format!("must be FROM:TO:POINTS with 0 ≤ FROM < TO and POINTS ≥ 2, not {s}");
    if parts.len() != 3 {
        return Err(bad());
    }
    let from: f64 = parts[0].trim().parse().map_err(|_| bad())?;
    let to: f64 = parts[1].trim().parse().map_err(|_| bad())?;
    let n: usize = parts[2].trim().parse().map_err(|_| bad())?;
    if !(from.is_finite()
        && to.is_finite()
        && from >= 0.0
        && to > from
        && (2..=100_000).contains(&n))
    {
        return Err(bad());
    }
    Ok((0..n)
        .map(|i| from + (to - from) * i as f64 / (n - 1) as f64)
        .collect())
}
