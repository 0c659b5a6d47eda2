"""The 20 s paper scenario: the compiled closed loop against a straightforward pure-Python version
(SciPy solve_ivp on a lambdified right-hand side, the controller called from Python each period),
each error measured against a tight CVODES reference, in one run."""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Callable

import numpy as np
import sympy as sp
from scipy.integrate import solve_ivp

from quadsym.derive.model import derive_model
from quadsym.derive.model_variant import Variant
from quadsym.runtime.flight import euler_from_quaternion
from quadsym.runtime.scenario import load_scenario
from quadsym.runtime.simulate import Vehicle, python_closed_loop, simulate


def lambdified_rhs(vehicle: Vehicle) -> Callable[[np.ndarray, np.ndarray, np.ndarray], list]:
    """The straightforward Python right-hand side: SymPy's f lambdified to NumPy (built once, not timed)."""
    model = derive_model(variant=Variant(vehicle.c.manifest["model"]))
    return sp.lambdify([list(model.x), list(model.u), list(model.p)], list(model.f), "numpy", cse=True)


def scipy_closed_loop(
    vehicle: Vehicle, rhs: Callable, t_final: float, rtol: float, method: str = "LSODA"
) -> np.ndarray:
    """The same closed loop in plain Python, one solve_ivp per controller period: the states at each period."""
    scenario, p = load_scenario(), vehicle.p

    def advance(x: np.ndarray, u: np.ndarray) -> np.ndarray:
        sol = solve_ivp(
            lambda _t, y: rhs(y, u, p), (0.0, scenario.period), x, method=method, rtol=rtol, atol=rtol * 1e-2
        )
        return sol.y[:, -1]

    return python_closed_loop(vehicle, scenario, t_final, advance)[0]


def errors(x: np.ndarray, reference: np.ndarray) -> tuple[float, float]:
    position = float(np.abs(x[:3] - reference[:3]).max())
    angles = euler_from_quaternion(np.array([x[6:10], reference[6:10]]))
    return position, float(np.degrees(np.abs(np.angle(np.exp(1j * (angles[0] - angles[1]))))).max())


def report(t_final: float = 20.0, python_horizon: float = 2.0) -> list[str]:
    vehicle = Vehicle.load(None, Variant.FULL)
    scenario = load_scenario()
    simulate(vehicle, scenario, t_final=0.01)  # load and warm up
    lines = []
    for substeps in dict.fromkeys((scenario.substeps, 10)):
        runs = []
        setting = dataclasses.replace(scenario, substeps=substeps)
        for _ in range(5):
            start = time.perf_counter()
            simulate(vehicle, setting, t_final=t_final)
            runs.append(time.perf_counter() - start)
        compiled = min(runs)
        mark = "the scenario's step" if substeps == scenario.substeps else "for comparison"
        lines.append(
            f"paper scenario, {t_final:g} s, compiled closed loop (RK4 h = {scenario.period / substeps:.0e} s, {mark};"
            f" controller 1 kHz): {compiled * 1e3:.1f} ms ({t_final / compiled:,.0f}× real time; goal ≤ 50 ms)"
        )
    # side by side over a shorter horizon, since the pure-Python path takes minutes for 20 s
    reference = simulate(vehicle, scenario, t_final=python_horizon, method="cvodes", rtol=1e-12, atol=1e-12).x[-1]
    start = time.perf_counter()
    short = simulate(vehicle, scenario, t_final=python_horizon).x[-1]
    fast = time.perf_counter() - start
    rhs = lambdified_rhs(vehicle)
    for rtol in (1e-4, 1e-6):
        start = time.perf_counter()
        slow_x = scipy_closed_loop(vehicle, rhs, python_horizon, rtol)[-1]
        slow = time.perf_counter() - start
        e_fast, e_slow = errors(short, reference), errors(slow_x, reference)
        lines.append(
            f"  first {python_horizon:g} s: compiled {fast * 1e3:.2f} ms (error {e_fast[0]:.1e} m, {e_fast[1]:.1e}°)"
            f" vs solve_ivp LSODA rtol {rtol:g} {slow:.2f} s (error {e_slow[0]:.1e} m, {e_slow[1]:.1e}°):"
            f" {slow / fast:,.0f}× faster"
        )
    return lines
