"""Monte Carlo flutter study on Dask distributed: how far the flutter boundary
moves when the section properties scatter.

Needs the examples' extras besides the package: pip install "./python[examples]"
(matplotlib, dask and distributed).

    python examples/monte_carlo.py [CASE] [--samples N] [--seed S] [--scatter 0.05]
        [--method M] [--segments K] [--workers W | --scheduler ADDRESS]
        [--plot FILE.png] [--json FILE.json]

Each sample multiplies EI, GJ, the mass per length and the cg offset from the
elastic axis of every segment (or station) by its own factor 1 + s·N(0, 1)
(s = --scatter, a standard deviation, default 5 %: a 1σ scatter, so that
about a third of the factors lie beyond ±5 %), drawn from one seeded numpy
Generator; a case
with one uniform section is first cut into --segments equal segments (default
4), so that the scatter varies along the span. The polar inertia, chord and
elastic axis are kept. Every sample is one flutter point (continued from the
nominal one by the exact sensitivities and certified by a coarse sweep,
``aeroflutter.flutter_point``; with --full a whole flutter analysis), a Dask task keyed
by its sample index, so sample i depends on the seed and i only — not on
the number of workers or the order they finish in (and a run of k samples
repeats the first k of a longer run with the same seed).

Without --scheduler the script starts a LocalCluster of --workers processes
(default: one per core); with --scheduler ADDRESS (e.g. tcp://host:8786) it
uses that cluster, whose workers must have the aeroflutter package installed.
It prints the mean, the standard deviation and the 1 % quantile of the
flutter speed and draws their histogram (matplotlib, Agg backend). The 1 %
quantile comes with its exact 95 % confidence interval from the order
statistics (the number of samples below the true quantile is binomial): from
few samples it has no lower bound (20 samples: the quantile lies below the
second smallest with 98 % confidence, and may lie below the smallest), so
take several hundred samples before reading it.
"""

import argparse
import copy
import json
import math
import os
import time
import tomllib
from pathlib import Path

import numpy as np

import aeroflutter

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from distributed import Client, LocalCluster
except ImportError as e:
    raise SystemExit(
        f"examples/monte_carlo.py needs matplotlib and dask distributed ({e}): "
        'pip install "./python[examples]"'
    ) from e

ROOT = Path(__file__).resolve().parent.parent

#: The scattered properties: the keys a section may give each one by, the
#: first it has being scattered (EI may be e_modulus × i_zz, GJ g_modulus × j).
PROPERTIES = {
    "ei": ("ei", "i_zz"),
    "gj": ("gj", "j"),
    "mass": ("mass_per_length",),
    "cg": ("cg_offset", "cg_position"),
}


def sectioned(table: dict, segments: int) -> tuple[dict, str]:
    """The case with its sections as a list of tables: segments or stations
    as given, or a uniform section cut into equal segments. Returns the case
    and the name of its list ("segment" or "station")."""
    table = copy.deepcopy(table)
    structure = table["structure"]
    for name in ("segment", "station"):
        if name in structure:
            return table, name
    section = structure.pop("section")
    root, tip = structure.get("root", 0.0), structure["length"]
    cuts = np.linspace(root, tip, segments + 1)
    structure["segment"] = [
        dict(section, **{"from": float(a), "to": float(b)}) for a, b in zip(cuts[:-1], cuts[1:])
    ]
    return table, "segment"


def nominal_values(entries: list[dict]) -> list[dict[str, tuple[str, float]]]:
    """For each section, each scattered property's key and nominal value."""
    out = []
    for entry in entries:
        values = {}
        for prop, keys in PROPERTIES.items():
            key = next((k for k in keys if k in entry), None)
            if key is None:
                raise SystemExit(f"a section gives none of {', '.join(keys)}")
            values[prop] = (key, float(entry[key]))
        out.append(values)
    return out


def sample_overrides(
    name: str, entries: list[dict], factors: np.ndarray
) -> list[dict[str, float]]:
    """The overrides of each sample: factors[i, j, p] scales property p of
    section j in sample i. The cg is scattered as an offset from the elastic
    axis: a cg_position e (half-chords aft of mid-chord) becomes
    a + (e − a)·f, a being the elastic axis."""
    nominal = nominal_values(entries)
    samples = []
    for f in factors:
        overrides = {}
        for j, (entry, values) in enumerate(zip(entries, nominal)):
            for p, prop in enumerate(PROPERTIES):
                key, value = values[prop]
                if key == "cg_position":
                    a = float(entry["elastic_axis"])
                    scattered = a + (value - a) * f[j, p]
                else:
                    scattered = value * f[j, p]
                overrides[f"structure.{name}.{j + 1}.{key}"] = float(scattered)
        samples.append(overrides)
    return samples


#: Each worker's nominal design point, by case and method: the start every
#: sample of that worker continues from (a DesignPoint does not travel
#: between processes).
_NOMINAL: dict[tuple[str, str | None], "aeroflutter.DesignPoint"] = {}


def boundary(table: dict, overrides: dict, method: str | None, full: bool = False) -> float:
    """The flutter speed of one sample, in the case's unit (NaN: none in the
    sweep): continued from the nominal point and certified
    (``aeroflutter.flutter_point``), or with ``full`` a full analysis."""
    case = aeroflutter.load(table, overrides=overrides)
    if full:
        result = aeroflutter.flutter(case, method=method)
    else:
        key = (json.dumps(table, sort_keys=True), method)
        if key not in _NOMINAL:
            _NOMINAL[key] = aeroflutter.flutter_point(aeroflutter.load(table), method=method)
        result = aeroflutter.flutter_point(case, start=_NOMINAL[key], method=method)
    b = result.boundary
    if b is None:
        return math.nan
    unit = result.unit if full else result.analysis.unit
    return b.speed_m_s if unit == "m/s" else b.rotor_speed_rpm


def analyse(
    index: int, table: dict, overrides: dict, method: str | None, full: bool
) -> tuple[int, float, str | None]:
    """One Dask task: sample `index`, its flutter speed, and why it failed
    (a sample whose scattered section is refused), or None."""
    try:
        return index, boundary(table, overrides, method, full), None
    except aeroflutter.AeroflutterError as e:
        return index, math.nan, str(e)


def study(
    client: Client,
    table: dict,
    samples: int,
    seed: int,
    scatter: float,
    method: str | None,
    segments: int,
    full: bool = False,
) -> dict:
    """Samples the case, runs the analyses on the client's cluster and
    returns the statistics and every sample's flutter speed."""
    case, name = sectioned(table, segments)
    entries = case["structure"][name]
    rng = np.random.default_rng(seed)
    factors = 1.0 + scatter * rng.standard_normal((samples, len(entries), len(PROPERTIES)))
    overrides = sample_overrides(name, entries, factors)
    # The nominal boundary by a full analysis: the reference of the
    # statistics, and the client's start cache stays empty (a DesignPoint
    # cannot be pickled to the workers with the task).
    nominal = boundary(case, {}, method, full=True)
    shared = client.scatter(case, broadcast=True)
    start = time.perf_counter()
    futures = client.map(
        analyse,
        range(samples),
        [shared] * samples,
        overrides,
        [method] * samples,
        [full] * samples,
        key=[f"flutter-{seed}-{samples}-{i}" for i in range(samples)],
        pure=False,
    )
    speeds = np.full(samples, math.nan)
    errors = {}
    for index, speed, error in client.gather(futures):
        speeds[index] = speed
        if error is not None:
            errors[index] = error
    seconds = time.perf_counter() - start
    found = speeds[np.isfinite(speeds)]
    stats = {
        "mean": float(found.mean()) if found.size else math.nan,
        "std": float(found.std(ddof=1)) if found.size > 1 else math.nan,
        "q01": float(np.quantile(found, 0.01)) if found.size else math.nan,
        "q01_interval": quantile_interval(found, 0.01),
        "min": float(found.min()) if found.size else math.nan,
        "max": float(found.max()) if found.size else math.nan,
    }
    return {
        "case": case.get("title", ""),
        "method": method or aeroflutter.load(case).method,
        "samples": samples,
        "seed": seed,
        "scatter": scatter,
        "sections": len(entries),
        "nominal": nominal,
        **stats,
        "no_flutter": int(samples - found.size - len(errors)),
        "failed": len(errors),
        "first_failure": errors[min(errors)] if errors else None,
        "workers": len(client.scheduler_info()["workers"]),
        "seconds": seconds,
        "samples_per_second": samples / seconds,
        "speeds": speeds.tolist(),
    }


def quantile_interval(
    values: np.ndarray, q: float, level: float = 0.95
) -> tuple[float | None, float | None, float]:
    """The order-statistic confidence interval of the q quantile of the
    distribution the samples `values` come from: (x_(j), x_(k), coverage)
    with P(x_(j) <= quantile < x_(k)) = coverage >= level, exact for any
    continuous distribution, since the count of samples below the quantile
    is binomial (n, q). An end that the samples cannot bound is None."""
    x = np.sort(values)
    n = x.size
    cdf, pmf = [0.0], (1 - q) ** n  # cdf[m + 1] = P(B <= m), B ~ Binomial(n, q)
    for m in range(n + 1):
        cdf.append(cdf[-1] + pmf)
        pmf *= (n - m) / (m + 1) * q / (1 - q)
    tail = (1 - level) / 2
    lower = max((j for j in range(1, n + 1) if cdf[j] <= tail), default=None)
    upper = min((k for k in range(1, n + 1) if 1 - cdf[k] <= tail), default=None)
    coverage = (cdf[upper] if upper else 1.0) - (cdf[lower] if lower else 0.0)
    return (
        float(x[lower - 1]) if lower else None,
        float(x[upper - 1]) if upper else None,
        coverage,
    )


def quantile_words(result: dict, unit: str) -> str:
    """The 1 % quantile with its interval, in words."""
    lo, hi, cov = result["q01_interval"]
    if lo is None and hi is None:
        bound = "the samples bound it neither way"
    elif lo is None:
        bound = f"below {hi:.3f} with {100 * cov:.0f} % confidence, no lower bound from the samples"
    elif hi is None:
        bound = f"above {lo:.3f} with {100 * cov:.0f} % confidence, no upper bound from the samples"
    else:
        bound = f"{100 * cov:.0f} % interval {lo:.3f}..{hi:.3f} {unit}"
    return f"1 % quantile {result['q01']:.3f} {unit} ({bound})"


def histogram(result: dict, unit: str, out: Path) -> None:
    """The histogram of the flutter speeds with the nominal boundary, the
    mean and the 1 % quantile."""
    speeds = np.array(result["speeds"])
    speeds = speeds[np.isfinite(speeds)]
    fig, ax = plt.subplots(figsize=(8, 5))
    ax.hist(speeds, bins=max(10, int(np.sqrt(speeds.size))), color="#4c72b0", alpha=0.8)
    for value, style, label in [
        (result["nominal"], "k-", "nominal"),
        (result["mean"], "r--", "mean"),
        (result["q01"], "m:", "1 % quantile"),
    ]:
        ax.axvline(value, linestyle=style[1:], color=style[0], label=f"{label} {value:.2f} {unit}")
    ax.set_xlabel(f"flutter speed ({unit})")
    ax.set_ylabel("samples")
    ax.set_title(
        f"{result['case']}, {result['method']}: {result['samples']} samples, "
        f"σ = {100 * result['scatter']:g} % scatter (flutter speed σ = {result['std']:.2f} {unit})"
    )
    ax.legend()
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    plt.close(fig)


def main() -> None:
    class Formatter(argparse.RawDescriptionHelpFormatter, argparse.ArgumentDefaultsHelpFormatter):
        """The docstring as written, and every option's default."""

    parser = argparse.ArgumentParser(description=__doc__, formatter_class=Formatter)
    parser.add_argument(
        "case", nargs="?", default=str(ROOT / "cases" / "goland.toml"), help="the case file"
    )
    parser.add_argument("--samples", type=int, default=1000, help="flutter analyses")
    parser.add_argument("--seed", type=int, default=1, help="of the numpy Generator")
    parser.add_argument(
        "--scatter", type=float, default=0.05, help="relative standard deviation of each factor"
    )
    parser.add_argument("--method", default=None, help="default: the case's analysis.method")
    parser.add_argument("--segments", type=int, default=4, help="segments of a uniform section")
    parser.add_argument(
        "--workers", type=int, default=os.cpu_count() or 1, help="local worker processes"
    )
    parser.add_argument("--scheduler", default=None, help="the address of a Dask scheduler")
    parser.add_argument(
        "--full",
        action="store_true",
        help="a full analysis per sample instead of the certified point continued from the nominal one",
    )
    parser.add_argument("--plot", default="monte-carlo.png", help="the histogram")
    parser.add_argument("--json", default=None, help="write the statistics and samples here")
    args = parser.parse_args()
    if args.samples < 2 or args.segments < 1 or args.workers < 1 or args.scatter < 0:
        parser.error("--samples ≥ 2, --segments ≥ 1, --workers ≥ 1 and --scatter ≥ 0, please")
    with open(args.case, "rb") as f:
        table = tomllib.load(f)
    unit = "rpm" if table.get("sweep", {}).get("variable") == "rotor_speed" else "m/s"
    if args.scheduler:
        client, cluster = Client(args.scheduler), None
    else:
        cluster = LocalCluster(
            n_workers=args.workers, threads_per_worker=1, dashboard_address=None
        )
        client = Client(cluster)
    try:
        result = study(
            client,
            table,
            args.samples,
            args.seed,
            args.scatter,
            args.method,
            args.segments,
            args.full,
        )
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    if result["failed"]:
        print(f"{result['failed']} samples failed, the first: {result['first_failure']}")
    histogram(result, unit, Path(args.plot))
    if args.json:
        Path(args.json).write_text(json.dumps(result, indent=1) + "\n")
    print(
        f"{result['case']}, {result['method']}: {result['samples']} samples "
        f"(seed {result['seed']}, a {100 * result['scatter']:g} % standard deviation on EI, GJ, mass and cg "
        f"of {result['sections']} sections)\n"
        f"nominal {result['nominal']:.3f} {unit}; mean {result['mean']:.3f}, "
        f"std {result['std']:.3f}, {quantile_words(result, unit)}"
        f" (range {result['min']:.3f}..{result['max']:.3f}; {result['no_flutter']} without flutter,"
        f" {result['failed']} failed)\n"
        f"{result['workers']} workers, {result['seconds']:.2f} s, "
        f"{result['samples_per_second']:.1f} samples/s; wrote {args.plot}"
    )


if __name__ == "__main__":
    main()
