"""examples/monte_carlo.py: a few hundred samples on a 2-worker LocalCluster."""

import importlib.util
import json
import math
import subprocess
import sys
import tomllib

import pytest

import aeroflutter
from conftest import CASES, ROOT

SCRIPT = ROOT / "examples" / "monte_carlo.py"


def linearised_std(scatter: float, method: str) -> float:
    """The standard deviation of the flutter speed to first order: each
    property's sensitivity, a central difference of two full analyses at
    ±1 %, times its scatter, summed in quadrature over the independent
    factors."""
    spec = importlib.util.spec_from_file_location("monte_carlo", SCRIPT)
    mc = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mc)
    with open(CASES / "goland.toml", "rb") as f:
        case, name = mc.sectioned(tomllib.load(f), 4)
    h, variance = 0.01, 0.0
    for j, entry in enumerate(case["structure"][name]):
        for key in ("ei", "gj", "mass_per_length", "cg_offset"):
            k = f"structure.{name}.{j + 1}.{key}"
            up = mc.boundary(case, {k: entry[key] * (1 + h)}, method)
            down = mc.boundary(case, {k: entry[key] * (1 - h)}, method)
            variance += (scatter * (up - down) / (2 * h)) ** 2
    return math.sqrt(variance)


def run(tmp_path, name: str, *args: str) -> dict:
    out = tmp_path / f"{name}.json"
    plot = tmp_path / f"{name}.png"
    done = subprocess.run(
        [sys.executable, str(SCRIPT), str(CASES / "goland.toml"), "--method", "theodorsen-k",
         "--json", str(out), "--plot", str(plot), *args],
        capture_output=True,
        text=True,
        cwd=tmp_path,
    )
    assert done.returncode == 0, done.stderr
    assert plot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    return json.loads(out.read_text())


def test_the_nominal_boundary_is_inside_the_sampled_range_and_runs_repeat(tmp_path):
    two = run(tmp_path, "two", "--samples", "200", "--seed", "11", "--workers", "2")
    assert two["workers"] == 2 and two["samples"] == 200 and two["no_flutter"] == two["failed"] == 0
    assert two["min"] < two["nominal"] < two["max"]
    assert two["q01"] < two["mean"] and two["std"] > 0
    # At 5 % scatter the spread is the linearised one (its estimate from 200
    # samples has a relative standard error of 1/sqrt(400) = 5 %).
    assert two["std"] == pytest.approx(linearised_std(0.05, "theodorsen-k"), rel=0.25)
    # A second run with the same seed gives the same numbers, on one worker
    # as on two: each sample's result is keyed by its index, not by who ran
    # it or when.
    one = run(tmp_path, "one", "--samples", "200", "--seed", "11", "--workers", "1")
    assert one["workers"] == 1
    for k in ("speeds", "nominal", "mean", "std", "q01", "min", "max"):
        assert one[k] == two[k], k
    # Sample i depends on the seed and i only: a shorter run repeats the
    # first samples.
    short = run(tmp_path, "short", "--samples", "5", "--seed", "11", "--workers", "2")
    assert short["speeds"] == two["speeds"][:5]


def test_without_scatter_every_sample_is_the_uniform_wing(tmp_path):
    """Cutting the uniform section into segments changes nothing: with no
    scatter every sample is the nominal case, whose boundary is the uncut
    case's (146.79 m/s)."""
    flat = run(tmp_path, "flat", "--samples", "4", "--scatter", "0", "--workers", "1")
    uncut = aeroflutter.flutter(aeroflutter.load(CASES / "goland.toml")).boundary.speed_m_s
    assert flat["nominal"] == pytest.approx(uncut, rel=1e-9)
    # Every sample is the same certified direct solve; the nominal is the full
    # analysis's refined crossing, equal to it to round-off (1e-9 here; the
    # design loops' tests hold the two to 1e-7).
    assert len(set(flat["speeds"])) == 1
    assert flat["speeds"][0] == pytest.approx(flat["nominal"], rel=1e-9)


def load_example():
    spec = importlib.util.spec_from_file_location("monte_carlo", SCRIPT)
    mc = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mc)
    return mc


def test_the_quantile_interval_is_the_binomial_one():
    """Issue 26: the 1 % quantile of 20 samples has no lower bound; its upper
    one is the second smallest sample, with coverage P(B <= 1) for
    B ~ Binomial(20, 0.01) = 0.99^20 + 20 * 0.01 * 0.99^19; and over
    repeated draws from a uniform distribution the interval of 1000 samples
    holds the true quantile 0.01 as often as its stated coverage (within 4
    standard errors of 4000 trials)."""
    import numpy as np

    mc = load_example()
    x = np.arange(20.0, 0.0, -1.0)
    lo, hi, cov = mc.quantile_interval(x, 0.01)
    assert lo is None and hi == 2.0
    assert cov == pytest.approx(0.99**20 + 20 * 0.01 * 0.99**19, rel=1e-12)
    rng = np.random.default_rng(7)
    trials, held = 4000, 0
    _, _, cov = mc.quantile_interval(rng.uniform(size=1000), 0.01)
    assert cov >= 0.95
    for _ in range(trials):
        lo, hi, _ = mc.quantile_interval(rng.uniform(size=1000), 0.01)
        held += lo <= 0.01 < hi
    se = math.sqrt(cov * (1 - cov) / trials)
    assert abs(held / trials - cov) < 4 * se, (held / trials, cov)
