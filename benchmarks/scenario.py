"""The 20 s paper scenario: the compiled closed loop against a straightforward pure-Python version
(SciPy solve_ivp on a lambdified right-hand side, the controller called from Python each period),
each error measured against a tight CVODES reference, in one run."""

from __future__ import annotations

import time

import numpy as np
import sympy as sp
from scipy.integrate import solve_ivp

from quadsym.derive.model import derive_model
from quadsym.derive.model_variant import Variant
from quadsym.runtime.flight import euler_from_quaternion
from quadsym.runtime.scenario import load_scenario
from quadsym.runtime.simulate import Vehicle, _ground, initial_state, references, simulate


def scipy_closed_loop(vehicle: Vehicle, t_final: float, rtol: float, method: str = "LSODA") -> np.ndarray:
    """The same closed loop in plain Python: one solve_ivp per controller period; the final state."""
    return scipy_closed_loop_states(vehicle, t_final, rtol, method)[-1]


def scipy_closed_loop_states(vehicle: Vehicle, t_final: float, rtol: float, method: str = "LSODA") -> np.ndarray:
    """The states at every controller period."""
    scenario = load_scenario()
    model = derive_model(variant=Variant(vehicle.c.manifest["model"]))
    rhs = sp.lambdify([list(model.x), list(model.u), list(model.p)], list(model.f), "numpy", cse=True)
    controller = vehicle.casadi["controller"]
    n = round(t_final / scenario.period)
    refs, k = references(scenario, n), vehicle.gains(scenario)
    x, xc, p = initial_state(vehicle, scenario), np.zeros(1), vehicle.p
    out = [x]
    for j in range(n):
        u, xc = (np.array(v).ravel() for v in controller(x, xc, refs[j], p, k))
        sol = solve_ivp(
            lambda _t, y, u=u: rhs(y, u, p), (0.0, scenario.period), x, method=method, rtol=rtol, atol=rtol * 1e-2
        )
        x = sol.y[:, -1].copy()
        _ground(x, vehicle.state_names)
        out.append(x)
    return np.array(out)


def errors(x: np.ndarray, reference: np.ndarray) -> tuple[float, float]:
    position = float(np.abs(x[:3] - reference[:3]).max())
    angles = euler_from_quaternion(np.array([x[6:10], reference[6:10]]))
    return position, float(np.degrees(np.abs(np.angle(np.exp(1j * (angles[0] - angles[1]))))).max())


def report(t_final: float = 20.0, python_horizon: float = 2.0) -> list[str]:
    vehicle = Vehicle.load(None, Variant.FULL)
    scenario = load_scenario()
    simulate(vehicle, scenario, t_final=0.01)  # load and warm up
    runs = []
    for _ in range(5):
        start = time.perf_counter()
        simulate(vehicle, scenario, t_final=t_final)
        runs.append(time.perf_counter() - start)
    compiled = min(runs)
    lines = [
        f"paper scenario, {t_final:g} s, compiled closed loop (RK4 1e-4 s, controller 1 kHz):"
        f" {compiled * 1e3:.1f} ms ({t_final / compiled:,.0f}× real time; goal ≤ 50 ms)"
    ]
    # side by side over a shorter horizon, since the pure-Python path takes minutes for 20 s
    reference = simulate(vehicle, scenario, t_final=python_horizon, method="cvodes", rtol=1e-12, atol=1e-12).x[-1]
    start = time.perf_counter()
    short = simulate(vehicle, scenario, t_final=python_horizon).x[-1]
    fast = time.perf_counter() - start
    for rtol in (1e-4, 1e-6):
        start = time.perf_counter()
        slow_x = scipy_closed_loop(vehicle, python_horizon, rtol)
        slow = time.perf_counter() - start
        e_fast, e_slow = errors(short, reference), errors(slow_x, reference)
        lines.append(
            f"  first {python_horizon:g} s: compiled {fast * 1e3:.2f} ms (error {e_fast[0]:.1e} m, {e_fast[1]:.1e}°)"
            f" vs solve_ivp LSODA rtol {rtol:g} {slow:.2f} s (error {e_slow[0]:.1e} m, {e_slow[1]:.1e}°):"
            f" {slow / fast:,.0f}× faster"
        )
    return lines
