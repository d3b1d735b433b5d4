"""The V-g and V-omega plot of a flutter analysis, drawn with matplotlib.

    python examples/vg_plot.py [CASE] [--method M] [--out FILE.png]

Damping g and frequency omega of every tracked mode against the sweep
parameter (airspeed, or rotor speed for a rotor), the flutter boundary
marked. Defaults: cases/goland.toml, the case's method, goland-vg.png.

Needs matplotlib besides the package: pip install "./python[examples]".
"""

import argparse
from pathlib import Path

import numpy as np

import aeroflutter

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError as e:
    raise SystemExit(
        f'examples/vg_plot.py needs matplotlib ({e}): pip install "./python[examples]"'
    ) from e

ROOT = Path(__file__).resolve().parent.parent


def draw(result: aeroflutter.Flutter, title: str, out: Path) -> None:
    """Writes the two panels (g, omega against speed) of a flutter result."""
    fig, (g_ax, w_ax) = plt.subplots(2, 1, sharex=True, figsize=(8, 8))
    for j, kind in enumerate(result.mode_kinds):
        speed = result.speed[:, j]
        order = np.argsort(speed)  # the k method's speeds follow from its roots
        label = f"mode {j + 1} ({kind})"
        g_ax.plot(speed[order], result.damping[order, j], label=label)
        w_ax.plot(speed[order], result.frequency[order, j], label=label)
    if result.boundary is not None:
        b = result.boundary
        at = b.speed_m_s if result.unit == "m/s" else b.rotor_speed_rpm
        g_ax.plot([at], [0.0], "kx", markersize=10, label=f"flutter {at:.2f} {result.unit}")
        w_ax.plot([at], [b.frequency_rad_s], "kx", markersize=10)
    g_ax.axhline(0.0, color="grey", linewidth=0.8)
    g_ax.set_xlim(*result.sweep_range)
    g_ax.set_ylim(-0.6, 0.3)
    g_ax.set_ylabel("damping g")
    w_ax.set_ylabel("frequency ω (rad/s)")
    w_ax.set_xlabel(f"{result.variable.replace('_', ' ')} ({result.unit})")
    g_ax.set_title(f"{title}: {result.method}")
    g_ax.legend(fontsize="small")
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    plt.close(fig)


def main() -> None:
    class Formatter(argparse.RawDescriptionHelpFormatter, argparse.ArgumentDefaultsHelpFormatter):
        """The docstring as written, and every option's default."""

    parser = argparse.ArgumentParser(description=__doc__, formatter_class=Formatter)
    parser.add_argument("case", nargs="?", default=str(ROOT / "cases" / "goland.toml"))
    parser.add_argument("--method", default=None)
    parser.add_argument("--out", default="goland-vg.png")
    args = parser.parse_args()
    case = aeroflutter.load(args.case)
    result = aeroflutter.flutter(case, method=args.method)
    draw(result, case.title, Path(args.out))
    if result.boundary is not None:
        print(f"flutter boundary: {result.boundary}")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
