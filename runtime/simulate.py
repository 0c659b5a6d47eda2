"""Closed-loop and open-loop runs of the generated model: compiled RK4, or CVODES for reference."""

from __future__ import annotations

import ctypes
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import casadi as ca
import numpy as np
from scipy.optimize import brentq

from quadsym.derive import __version__
from quadsym.derive.cli import GENERATED
from quadsym.derive.codegen import emit
from quadsym.derive.frame import PAPER_FRAME, load_frame
from quadsym.derive.model_variant import Variant
from quadsym.derive.parameters import default_values, parameters
from quadsym.runtime.c_library import CACHE, GeneratedModel
from quadsym.runtime.casadi_functions import load_functions
from quadsym.runtime.errors import SimulationError
from quadsym.runtime.flight import Flight, quaternion_from_yaw
from quadsym.runtime.progress import Progress
from quadsym.runtime.scenario import Scenario

_D = ctypes.POINTER(ctypes.c_double)


def is_bundled(frame_path: str | Path | None) -> bool:
    return frame_path is None or Path(frame_path).resolve() == PAPER_FRAME.resolve()


def model_folder(frame_path: str | Path | None, variant: Variant) -> Path:
    """The committed folder for the paper frame; for any other frame, a generation cached by structure.

    Numbers are parameters p of the generated code, so frames that differ only in numbers share one
    generation (keyed by rotor count, spins, variant and the generator's version); see Vehicle.load."""
    if is_bundled(frame_path):
        return GENERATED / f"paper_{variant.value}"
    frame = load_frame(frame_path)
    spins = "".join("+" if s > 0 else "-" for s in frame.spins)
    root = (
        CACHE / "structures" / f"{len(frame.rotors)}rotors{spins}-{variant.value}-{__version__}-casadi{ca.__version__}"
    )
    found = sorted(root.glob(f"*_{variant.value}/manifest.json"))
    if not found:
        emit.generate(frame_path, [variant], root)
        found = sorted(root.glob(f"*_{variant.value}/manifest.json"))
    return found[0].parent


@dataclass
class Vehicle:
    """A generated model loaded both ways: the compiled C and the CasADi functions."""

    c: GeneratedModel
    casadi: dict[str, ca.Function]
    p: np.ndarray

    @classmethod
    def load(cls, frame_path: str | Path | None = None, variant: Variant = Variant.FULL) -> Vehicle:
        folder = model_folder(frame_path, variant)
        c = GeneratedModel(folder)
        if is_bundled(frame_path):
            return cls(c, load_functions(folder), c.p_default.copy())
        frame = load_frame(frame_path)  # this frame's numbers, in the generated code's parameter order
        values = default_values(frame, parameters(len(frame.rotors)))
        return cls(c, load_functions(folder), np.array([values[name] for name in c.names("parameters")]))

    @property
    def state_names(self) -> list[str]:
        return self.c.names("states")

    @property
    def input_names(self) -> list[str]:
        return self.c.names("inputs")

    def hover(self) -> tuple[np.ndarray, np.ndarray]:
        x, u = self.c.call("hover_trim", self.p)
        return x, u

    def thrust_max(self) -> float:
        """One rotor's steady thrust at u = 1 (eq. 38), from the derived steady-state inverse."""
        n = self.c.nu
        return brentq(
            lambda f: self.c.call("thrust_to_command", np.full(n, f), self.p)[0][0] - 1.0, 1e-6, 1e4, xtol=1e-12
        )

    def gains(self, scenario: Scenario) -> np.ndarray:
        values = dict(scenario.gains)
        values.update(
            rate_limit_yaw=scenario.limits["yaw_rate_max"],
            thrust_max=self.thrust_max(),
            tilt_compensation=float(scenario.tilt_compensation),
            period=scenario.period,
        )
        return np.array([values[g["name"]] for g in self.c.manifest["controller"]["gains"]])


def initial_state(vehicle: Vehicle, scenario: Scenario) -> np.ndarray:
    names = vehicle.state_names
    if scenario.on_ground:
        x = np.zeros(len(names))
    else:
        x, _ = vehicle.hover()
    x[names.index("x") : names.index("x") + 3] = scenario.position
    x[names.index("qw") : names.index("qw") + 4] = quaternion_from_yaw(scenario.yaw)
    return x


def references(scenario: Scenario, n_periods: int) -> np.ndarray:
    """Each period's held commands: altitude, roll, pitch, yaw (the last given value of each)."""
    times = np.arange(n_periods) * scenario.period
    refs = np.zeros((n_periods, 4))
    start = {"altitude": scenario.position[2], "roll": 0.0, "pitch": 0.0, "yaw": scenario.yaw}
    for column, axis in enumerate(("altitude", "roll", "pitch", "yaw")):
        refs[:, column] = start[axis]
        for command in scenario.commands:
            if axis in command.values:
                refs[times >= command.t - 1e-12, column] = command.values[axis]
    return refs


def whole_periods(t_final: float, period: float) -> int:
    """The number of controller periods in t_final, which must be a whole number of them."""
    n = round(t_final / period)
    if abs(n * period - t_final) > 1e-9 * max(1.0, t_final) or n < 1:
        raise ValueError(f"t_final {t_final} is not a whole number of periods of {period} s")
    return n


def _check(status: int, xs: np.ndarray, period: float, names: list[str]) -> None:
    if status == 0:
        return
    row = xs[status] if status < len(xs) else xs[-1]
    bad = [names[i] for i in np.flatnonzero(~np.isfinite(row))] or ["(the step failed)"]
    raise SimulationError(f"non-finite state at t = {status * period:.4f} s: {', '.join(bad)}")


def sampled_flight(
    vehicle: Vehicle, xs: np.ndarray, us: np.ndarray, refs: np.ndarray | None, period: float, sample: float, model: str
) -> Flight:
    """Every state at the period boundaries reduced to rows every `sample` s; the last command repeats."""
    every = round(sample / period)
    us_full = np.vstack([us, us[-1:]])
    rows = np.arange(0, len(xs), every)
    refs_full = None if refs is None else np.vstack([refs, refs[-1:]])[rows]
    return Flight(rows * period, xs[rows], us_full[rows], vehicle.state_names, vehicle.input_names, refs_full, model)


def simulate(
    vehicle: Vehicle,
    scenario: Scenario,
    t_final: float | None = None,
    sample: float | None = None,
    method: str = "rk4",
    rtol: float = 1e-10,
    atol: float = 1e-10,
) -> Flight:
    """Run the scenario's closed loop; "rk4" runs the whole loop in compiled C in one call."""
    period = scenario.period
    n = whole_periods(t_final or scenario.duration, period)
    refs = references(scenario, n)
    x0, k = initial_state(vehicle, scenario), vehicle.gains(scenario)
    xc0 = np.zeros(len(vehicle.c.manifest["controller"]["states"]))
    if method == "rk4":
        xs, us = _compiled_closed_loop(vehicle, x0, xc0, refs, scenario, k)
    elif method == "cvodes":
        stepper = cvodes_stepper(vehicle, period, rtol, atol)

        def advance(x: np.ndarray, u: np.ndarray) -> np.ndarray:
            return np.array(stepper(x0=x, p=np.concatenate([u, vehicle.p]))["xf"])

        xs, us = python_closed_loop(vehicle, scenario, n * period, advance, "CVODES")
    else:
        raise ValueError(f"unknown method {method!r} (rk4, cvodes)")
    return sampled_flight(vehicle, xs, us, refs, period, sample or scenario.sample, vehicle.c.manifest["model"])


def _compiled_closed_loop(
    vehicle: Vehicle, x0: np.ndarray, xc0: np.ndarray, refs: np.ndarray, scenario: Scenario, k: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    n = len(refs)
    xs = np.zeros((n + 1, vehicle.c.nx))
    us = np.zeros((n, vehicle.c.nu))
    fn = vehicle.c.lib[f"{vehicle.c.prefix}_simulate"]
    fn.restype = ctypes.c_int
    refs = np.ascontiguousarray(refs)
    args = [np.ascontiguousarray(a, dtype=float) for a in (x0, xc0)]
    status = fn(
        args[0].ctypes.data_as(_D),
        args[1].ctypes.data_as(_D),
        refs.ctypes.data_as(_D),
        ctypes.c_int(n),
        ctypes.c_int(scenario.substeps),
        vehicle.p.ctypes.data_as(_D),
        k.ctypes.data_as(_D),
        ctypes.c_int(int(scenario.on_ground)),
        xs.ctypes.data_as(_D),
        us.ctypes.data_as(_D),
    )
    _check(status, xs, scenario.period, vehicle.state_names)
    return xs, us


def cvodes_stepper(vehicle: Vehicle, period: float, rtol: float, atol: float) -> ca.Function:
    f = vehicle.casadi["dynamics"]
    x = ca.SX.sym("x", vehicle.c.nx)
    up = ca.SX.sym("up", vehicle.c.nu + vehicle.c.np)
    ode = f(x, up[: vehicle.c.nu], up[vehicle.c.nu :])
    return ca.integrator(
        "stepper",
        "cvodes",
        {"x": x, "p": up, "ode": ode},
        0.0,
        period,
        {"abstol": atol, "reltol": rtol, "max_num_steps": 100000},
    )


def ground(x: np.ndarray, names: list[str]) -> None:
    """On the ground the vehicle cannot sink: z ≥ 0, no downward or sliding velocity."""
    z = names.index("z")
    if x[z] < 0:
        x[z] = 0.0
        x[names.index("vz")] = max(x[names.index("vz")], 0.0)
        x[names.index("vx")] = x[names.index("vy")] = 0.0


def python_closed_loop(
    vehicle: Vehicle,
    scenario: Scenario,
    t_final: float,
    advance: Callable[[np.ndarray, np.ndarray], np.ndarray],
    label: str = "run",
) -> tuple[np.ndarray, np.ndarray]:
    """The scenario's closed loop with the period's integration in Python: advance(x, u) → x a period on.

    The generated controller runs once per period on the state, as in the compiled loop; the ground
    acts at the end of each period. States at the period boundaries, and each period's commands."""
    n = whole_periods(t_final, scenario.period)
    refs, k = references(scenario, n), vehicle.gains(scenario)
    controller = vehicle.casadi["controller"]
    xs = [initial_state(vehicle, scenario)]
    us, xc = [], np.zeros(len(vehicle.c.manifest["controller"]["states"]))
    progress = Progress(n, label)
    for j in range(n):
        progress.update(j)
        u, xc = (np.array(v).ravel() for v in controller(xs[-1], xc, refs[j], vehicle.p, k))
        x = np.array(advance(xs[-1], u), dtype=float).ravel()
        if scenario.on_ground:
            ground(x, vehicle.state_names)
        if not np.all(np.isfinite(x)):
            _check(j + 1, np.vstack([*xs, x]), scenario.period, vehicle.state_names)
        xs.append(x)
        us.append(u)
    progress.done()
    return np.array(xs), np.array(us)


def held_inputs(inputs: np.ndarray, times: np.ndarray, n_periods: int, period: float, before: np.ndarray) -> np.ndarray:
    """Each period's input: the row last started (inputs[i] held from times[i]); `before` ahead of the first."""
    rows = np.searchsorted(times, np.arange(n_periods) * period + 1e-12, side="right") - 1
    us = np.ascontiguousarray(np.asarray(inputs, dtype=float)[np.clip(rows, 0, None)])
    us[rows < 0] = before
    return us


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
) -> Flight:
    """Open loop from the hover equilibrium at the origin: inputs[i] held from times[i] to times[i+1]."""
    n = whole_periods(t_final, period)
    hover_x, hover_u = vehicle.hover()
    us = held_inputs(inputs, times, n, period, hover_u)
    if method == "rk4":
        xs = np.zeros((n + 1, vehicle.c.nx))
        fn = vehicle.c.lib[f"{vehicle.c.prefix}_replay"]
        fn.restype = ctypes.c_int
        status = fn(
            hover_x.ctypes.data_as(_D),
            us.ctypes.data_as(_D),
            ctypes.c_int(n),
            ctypes.c_int(substeps),
            ctypes.c_double(period),
            vehicle.p.ctypes.data_as(_D),
            ctypes.c_int(0),
            xs.ctypes.data_as(_D),
        )
        _check(status, xs, period, vehicle.state_names)
    else:
        stepper = cvodes_stepper(vehicle, period, rtol, atol)
        xs_list = [hover_x]
        for j in range(n):
            xs_list.append(np.array(stepper(x0=xs_list[-1], p=np.concatenate([us[j], vehicle.p]))["xf"]).ravel())
        xs = np.array(xs_list)
        _check(
            0 if np.all(np.isfinite(xs)) else int(np.argmax(~np.isfinite(xs).all(axis=1))),
            xs,
            period,
            vehicle.state_names,
        )
    return sampled_flight(vehicle, xs, us, None, period, sample, vehicle.c.manifest["model"])
