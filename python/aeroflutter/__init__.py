"""aeroflutter: flutter boundaries of fixed wings and rotor blades.

The Python interface of the aeroflutter library (the same code as the
``aeroflutter`` command line)::

    import aeroflutter
    case = aeroflutter.load("cases/goland.toml", overrides={"air.density": 1.1})
    result = aeroflutter.flutter(case, method="theodorsen-pk")
    print(result.flutter[0])          # the flutter boundary
    result.plot("goland-vg.svg")      # the CLI's V-g / V-omega plot

``load`` takes a path, TOML text, a dict of the case's tables or a ``Case``;
``modes``, ``flutter``, ``fan``, ``sweep`` and ``sensitivity`` run the analyses of the CLI's
commands with the GIL released; ``flutter_point(case, start=previous)`` solves
the first flutter point directly from a previous one, certified by a coarse
sweep (or by the full analysis, saying so). Every result has ``to_dict()``, equal to the
CLI's ``--json`` document. Bad input raises ``InputError`` (with ``.file``,
``.key``, ``.line``), a failed analysis ``AnalysisError`` (of a kind:
``SolveError``, ``SensitivityError``, ``OutputError``). docs/python.md is
the guide.
"""

from ._core import (
    AeroflutterError,
    AnalysisError,
    Case,
    DesignPoint,
    Fan,
    Flutter,
    InputError,
    Modes,
    OutputError,
    Point,
    Sensitivity,
    SensitivityError,
    SolveError,
    Sweep,
    fan,
    flutter,
    flutter_point,
    load,
    modes,
    sensitivity,
    sweep,
)

__all__ = [
    "AeroflutterError",
    "AnalysisError",
    "Case",
    "DesignPoint",
    "Fan",
    "Flutter",
    "InputError",
    "Modes",
    "OutputError",
    "Point",
    "Sensitivity",
    "SensitivityError",
    "SolveError",
    "Sweep",
    "fan",
    "flutter",
    "flutter_point",
    "load",
    "modes",
    "sensitivity",
    "sweep",
]
