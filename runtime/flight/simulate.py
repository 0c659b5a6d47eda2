"""Fly a scenario or replay ESC commands: the compiled loop for RK4, the Python loop over CVODES or MuJoCo."""

from __future__ import annotations

import dataclasses

import numpy as np

from quadsym.runtime.errors import InputError
from quadsym.runtime.flight import loop
from quadsym.runtime.flight.plan import Plan, check_size, check_step, periods, plan, positive
from quadsym.runtime.flight.plants import Plant, make_plant
from quadsym.runtime.flight.results import Flight, flight
from quadsym.runtime.spec.scenario import MAX_SUBSTEPS, RK_METHODS, Scenario, whole_multiple
from quadsym.runtime.vehicle.vehicle import Vehicle

METHODS = (*RK_METHODS, "cvodes", "mujoco")


def _meta(vehicle: Vehicle, method: str, scenario: str) -> dict[str, str]:
    frame = vehicle.frame.name if vehicle.frame is not None else vehicle.manifest.frame["name"]
    return {"frame": frame, "scenario": scenario, "method": method}


def simulate(
    vehicle: Vehicle,
    scenario: Scenario,
    t_final: float | None = None,
    sample: float | None = None,
    method: str | None = None,
    plant: Plant | None = None,
    rtol: float = 1e-10,
    atol: float = 1e-10,
) -> Flight:
    """The scenario's closed loop. A Runge–Kutta method (rk4, rk3, rk2; default the scenario's
    `[integration] method`) runs it in one compiled call; "cvodes", "mujoco" or a given plant run the Python
    loop over that plant with the same controller and ground."""
    p = plan(vehicle, scenario, t_final, sample)
    method = method or scenario.method
    if plant is None and method != scenario.method:  # plan checked the scenario's own method
        check_step(vehicle, method, p.period, p.substeps, f"{scenario.source} with method {method}")
    if plant is None and method in RK_METHODS:
        p = dataclasses.replace(p, method=RK_METHODS.index(method))
        periods_ = loop.compiled_closed_loop(vehicle, p)
    else:
        plant = plant or make_plant(vehicle, method, p.period, p.substeps, rtol, atol)
        method = plant.name
        periods_ = loop.closed_loop(vehicle, plant, p)
    return flight(vehicle, p, periods_, True, _meta(vehicle, method, scenario.name))


def held_inputs(inputs: np.ndarray, times: np.ndarray, n_periods: int, period: float, before: np.ndarray) -> np.ndarray:
    """Each period's input: the row last started (inputs[i] held from times[i]); `before` ahead of the first."""
    rows = np.searchsorted(times, np.arange(n_periods) * period + 1e-12, side="right") - 1
    us = np.ascontiguousarray(np.asarray(inputs, dtype=float)[np.clip(rows, 0, None)])
    us[rows < 0] = before
    return us


def replay_plan(
    vehicle: Vehicle, t_final: float, period: float, substeps: int, sample: float, ground: bool = False
) -> Plan:
    """Open loop from the hover equilibrium at the origin."""
    n = periods(t_final, period)
    stride = whole_multiple(sample, period, f"sample {sample:g} s", "sample", "controller periods")
    whole_multiple(t_final, sample, f"t_final {t_final:g} s", "t_final", "samples")
    check_size(vehicle, n, stride, f"t_final {t_final:g} s", "t_final")
    return Plan(
        period,
        substeps,
        n,
        stride,
        vehicle.hover()[0],
        np.zeros(0),
        np.zeros((n, 0)),
        np.zeros((n, vehicle.manifest.size("d"))),
        np.zeros(0),
        ground,
    )


def replay(
    vehicle: Vehicle,
    inputs: np.ndarray,
    times: np.ndarray,
    t_final: float,
    period: float,
    substeps: int,
    sample: float,
    method: str = "rk4",
    rtol: float = 1e-10,
    atol: float = 1e-10,
    plant: Plant | None = None,
    ground: bool = False,
    winds: np.ndarray | None = None,
    x0: np.ndarray | None = None,
) -> Flight:
    """Open loop from the hover equilibrium at the origin (or from x0): inputs[i] (and winds[i], world m/s, still
    air by default) held from times[i] to times[i+1]."""
    inputs, times = _replay_arrays(vehicle, inputs, times, winds)
    for name, value in (("t_final", t_final), ("period", period), ("sample", sample)):
        positive(value, name)
    if isinstance(substeps, bool) or not isinstance(substeps, (int, np.integer)) or not 1 <= substeps <= MAX_SUBSTEPS:
        raise InputError("argument substeps", "substeps", f"must be a whole number from 1 to {MAX_SUBSTEPS}")
    if plant is None:
        check_step(vehicle, method, period, substeps, f"argument substeps of replay ({method})")
    p = replay_plan(vehicle, t_final, period, substeps, sample, ground)
    if x0 is not None:
        p = dataclasses.replace(p, x0=np.array(x0, dtype=float))
    commands = held_inputs(inputs, times, p.n_periods, period, vehicle.hover()[1])
    if winds is not None:
        p.winds[:] = held_inputs(winds, times, p.n_periods, period, np.zeros(p.winds.shape[1]))
    if plant is None and method in RK_METHODS:
        p = dataclasses.replace(p, method=RK_METHODS.index(method))
        periods_ = loop.compiled_replay(vehicle, p, commands)
    else:
        plant = plant or make_plant(vehicle, method, period, substeps, rtol, atol)
        method = plant.name
        periods_ = loop.replay(vehicle, plant, p, commands)
    return flight(vehicle, p, periods_, False, _meta(vehicle, method, "replay"))


def _replay_arrays(
    vehicle: Vehicle, inputs: np.ndarray, times: np.ndarray, winds: np.ndarray | None
) -> tuple[np.ndarray, np.ndarray]:
    """The commands (rows × rotors, each in [0, 1]), their times (increasing, from ≥ 0, one per row) and the
    winds (rows × 3), checked: an InputError (a ValueError) naming the argument."""
    nu = vehicle.manifest.size("u")
    u = np.asarray(inputs, dtype=float)
    t = np.asarray(times, dtype=float)
    if u.ndim != 2 or u.shape[1] != nu:
        raise InputError("argument inputs", "inputs", f"must be rows × {nu} ESC commands (got shape {u.shape})")
    if not np.isfinite(u).all() or (u < 0).any() or (u > 1).any():
        raise InputError("argument inputs", "inputs", "every ESC command must be a number in [0, 1]")
    if t.shape != (len(u),):
        raise InputError("argument times", "times", f"must be one time per row of inputs ({len(u)}, got {t.shape})")
    if not np.isfinite(t).all() or (t < 0).any() or (np.diff(t) <= 0).any():
        raise InputError("argument times", "times", "must start at ≥ 0 and increase")
    if winds is not None and np.asarray(winds, dtype=float).shape != (len(u), vehicle.manifest.size("d")):
        raise InputError("argument winds", "winds", "must be one wind row (world m/s) per row of inputs")
    return u, t
