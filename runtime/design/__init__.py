"""Control design on the derived model: steady flight (trim) and the linear model about it (linearize).

`trim(vehicle, speed=..., climb=..., turn_rate=..., wind=..., yaw=...)` solves the full nonlinear model for a steady
flight; `linearize(vehicle, trim)` gives A, B, E, C, D there, its modes, its controllability and python-control's
StateSpace. The names below load on first use.
"""

from __future__ import annotations

import importlib
from typing import Any

_LAZY = {
    "trim": "quadsym.runtime.design.trim",
    "Trim": "quadsym.runtime.design.trim",
    "TrimError": "quadsym.runtime.design.trim",
    "linearize": "quadsym.runtime.design.linearize",
    "Linearization": "quadsym.runtime.design.linearize",
    "Mode": "quadsym.runtime.design.linearize",
}

__all__ = sorted(_LAZY)


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        return getattr(importlib.import_module(_LAZY[name]), name)
    raise AttributeError(f"module 'quadsym.runtime.design' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted([*globals(), *_LAZY])
