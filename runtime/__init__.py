"""Runs generated code: vehicles, flights (compiled, CVODES, MuJoCo), the controller, scenarios, plots.

Nothing here needs SymPy once the generated code exists. The names below are the public API and load on first
use: `Vehicle`, `simulate`, `replay`, `Flight`, `load_frame`, `load_scenario`, `with_law`, `trim`, `linearize`,
`load_study`, `run_study`, `evaluate` (a trajectory's path and derivatives), `gain_context` (what a law's
gain rules read).
"""

from __future__ import annotations

import importlib
from typing import Any

__version__ = "0.2.0"

_LAZY = {
    "Vehicle": "quadsym.runtime.vehicle.vehicle",
    "simulate": "quadsym.runtime.flight.simulate",
    "replay": "quadsym.runtime.flight.simulate",
    "Flight": "quadsym.runtime.flight.results",
    "load_frame": "quadsym.runtime.spec.frame",
    "load_scenario": "quadsym.runtime.spec.scenario",
    "ModelOptions": "quadsym.runtime.spec.options",
    "Variant": "quadsym.runtime.spec.options",
    "PAPER_FRAME": "quadsym.runtime.spec.frame",
    "with_law": "quadsym.runtime.spec.scenario",
    "trim": "quadsym.runtime.design.trim",
    "linearize": "quadsym.runtime.design.linearize",
    "load_study": "quadsym.runtime.spec.study",
    "run_study": "quadsym.runtime.study.sweep",
    "evaluate": "quadsym.runtime.flight.trajectory",
    "gain_context": "quadsym.runtime.vehicle.controller",
}


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        return getattr(importlib.import_module(_LAZY[name]), name)
    raise AttributeError(f"module 'quadsym.runtime' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted([*globals(), *_LAZY])
