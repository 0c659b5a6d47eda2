"""Control design on the derived model: steady flight (trim) and the linear model about it (linearize).

`trim(vehicle, speed=..., climb=..., turn_rate=..., wind=..., yaw=...)` solves the full nonlinear model for a steady
flight; `linearize(vehicle, trim)` gives A, B, E, C, D there, its modes, its controllability and python-control's
StateSpace. The functions are bound here after their modules load, so that `from quadsym.runtime.design import
trim` is the function whichever module was imported first (a lazy name would be shadowed by the submodule)."""

from __future__ import annotations

from quadsym.runtime.design.linearize import Linearization, Mode, linearize
from quadsym.runtime.design.trim import Trim, TrimError, trim

__all__ = ["Linearization", "Mode", "Trim", "TrimError", "linearize", "trim"]
