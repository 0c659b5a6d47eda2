"""The 20 s paper flight against the Python alternative a user would write: one scipy.integrate.solve_ivp call
over the whole flight (LSODA, rtol = atol = 1e-8) on the SymPy-lambdified right-hand side, the controller
evaluated inside it: the paper law as a Python user writes it (benchmarks/numpy_controller.py), and beside it the
generated C controller or the CasADi Function (so that the peer's cost is its integrator's alone). Each side's
attitude error is against its own fine reference: Radau at 1e-11 for the peer's continuous loop, RK4 at
h = 2e-5 s for quadsym's sampled one. quadsym's figure is the cheapest of its methods whose error is no larger
than the peer's."""

from __future__ import annotations

import dataclasses
import time

import numpy as np
from scipy.integrate import solve_ivp

from benchmarks.numpy_controller import PaperController
from benchmarks.scenario import lambdified_rhs
from quadsym.runtime.flight.plan import plan
from quadsym.runtime.flight.results import euler_angles
from quadsym.runtime.flight.simulate import simulate
from quadsym.runtime.spec.scenario import RK_METHODS, load_scenario
from quadsym.runtime.vehicle.vehicle import Vehicle


def continuous_loop(
    vehicle: Vehicle, rhs, t_final: float, method: str, rtol: float, atol: float, controller_kind: str = "c"
):
    """y = (x, xc): the controller on the state at every evaluation (the generated C through ctypes, the CasADi
    Function, or NumPy), its integral state as an ODE, the ground as a floor that stops sinking; the references
    piecewise constant in time."""
    scenario = load_scenario()
    p_plan = plan(vehicle, scenario)
    controller = p_plan.controller.library.hot("controller")
    x_in, xc_in, ref_in, p_in, k_in, dt_in = controller.inputs
    u_out, xc_out = controller.outputs
    p_in[:], k_in[:], dt_in[:] = vehicle.p, p_plan.k, scenario.period
    casadi_controller = None
    if controller_kind == "casadi":
        import casadi as ca

        casadi_controller = ca.Function.load(str(p_plan.controller.library.folder / "controller.casadi"))
    numpy_controller = None
    if controller_kind == "numpy":
        names = list(p_plan.controller.group("k").names)
        numpy_controller = PaperController(vehicle, names, p_plan.k, scenario.period)
    s = vehicle.states
    z, vz = s.index("z"), s.index("vz")
    nx, period = len(s), scenario.period
    d = np.zeros(3)

    def f(t: float, y: np.ndarray) -> np.ndarray:
        x_in[:], xc_in[:] = y[:nx], y[nx:]
        ref_in[:] = p_plan.refs[min(int(t / period + 1e-9), p_plan.n_periods - 1)]
        if numpy_controller is not None:
            u_out[:], xc_out[:] = numpy_controller(y[:nx], y[nx:], ref_in)
        elif casadi_controller is None:
            controller.call()
        else:
            u, xc = casadi_controller(x_in, xc_in, ref_in, p_in, k_in, dt_in)
            u_out[:], xc_out[:] = np.asarray(u).ravel(), np.asarray(xc).ravel()
        out = np.empty_like(y)
        out[:nx] = rhs(y[:nx], u_out, d, vehicle.p)
        out[nx:] = (xc_out - y[nx:]) / period
        if y[z] <= 0.0 and out[vz] < 0.0 and y[vz] <= 0.0:  # on the ground
            out[z], out[vz] = 0.0, 0.0
        return out

    y0 = np.concatenate([p_plan.x0, p_plan.xc0])
    t_eval = p_plan.times
    start = time.perf_counter()
    sol = solve_ivp(f, (0.0, t_final), y0, method=method, rtol=rtol, atol=atol, t_eval=t_eval)
    wall = time.perf_counter() - start
    return euler_angles(vehicle, sol.y[:nx].T), wall, sol.nfev


def quadsym_flights(vehicle: Vehicle) -> list[tuple[str, float, float]]:
    """(method, ms per flight, attitude error °) at one step per period, and the fine reference's error floor."""
    scenario = load_scenario()
    reference = simulate(vehicle, dataclasses.replace(scenario, substeps=50, method="rk4"))
    out = []
    for method in RK_METHODS:
        setting = dataclasses.replace(scenario, substeps=1, method=method)
        simulate(vehicle, setting)
        walls = []
        for _ in range(7):
            start = time.perf_counter()
            flight = simulate(vehicle, setting)
            walls.append(time.perf_counter() - start)
        error = float(np.degrees(np.abs(flight.angles - reference.angles)).max())
        out.append((method, min(walls) * 1e3, error))
    return out


def around_loop(vehicle: Vehicle, repeats: int = 15) -> tuple[float, float, float]:
    """ms of simulate()'s work around its compiled loop at RK3 h = 1 ms, as simulate does it: plan, the loop,
    then the results (Euler angles included), each right after the other so that the caches are as the loop leaves
    them. The best of `repeats` for plan, results, and the loop."""
    from quadsym.runtime.flight.loop import compiled_closed_loop
    from quadsym.runtime.flight.results import flight

    setting = dataclasses.replace(load_scenario(), substeps=1, method="rk3")
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        p_plan = dataclasses.replace(plan(vehicle, setting), method=RK_METHODS.index("rk3"))
        planned = time.perf_counter()
        periods = compiled_closed_loop(vehicle, p_plan)
        flown = time.perf_counter()
        flight(vehicle, p_plan, periods, True, {"frame": "paper", "scenario": "paper", "method": "rk3"})
        times.append((planned - start, time.perf_counter() - flown, flown - planned))
    best = np.min(np.array(times), axis=0) * 1e3
    return float(best[0]), float(best[1]), float(best[2])


PEER_RUNS = 3  # the NumPy-controller peer's runs: its best counts (one run moved 0.91-1.10 s between sessions)


def report() -> list[str]:
    vehicle = Vehicle.load()
    rhs = lambdified_rhs(vehicle)
    lines = ["single 20 s paper flight against one solve_ivp call (LSODA, rtol = atol = 1e-8, lambdified RHS)"]
    fine, _, _ = continuous_loop(vehicle, rhs, 20.0, "Radau", 1e-11, 1e-11, "numpy")
    runs = [continuous_loop(vehicle, rhs, 20.0, "LSODA", 1e-8, 1e-8, "numpy") for _ in range(PEER_RUNS)]
    peer, peer_wall, nfev = min(runs, key=lambda run: run[1])  # its best, as quadsym's figure is its best of 7
    peer_error = float(np.degrees(np.abs(peer - fine)).max())
    lines.append(
        f"  solve_ivp LSODA, controller in NumPy: {peer_wall:.3f} s (best of {PEER_RUNS}), {nfev} evaluations,"
        f" attitude error {peer_error:.1e}° (vs Radau 1e-11)"
    )
    _, c_wall, _ = continuous_loop(vehicle, rhs, 20.0, "LSODA", 1e-8, 1e-8)
    _, casadi_wall, _ = continuous_loop(vehicle, rhs, 20.0, "LSODA", 1e-8, 1e-8, "casadi")
    lines.append(f"  the same, controller the generated C: {c_wall:.3f} s; the CasADi Function: {casadi_wall:.3f} s")
    flights = quadsym_flights(vehicle)
    for method, ms, error in flights:
        lines.append(
            f"  quadsym {method} h = 1 ms: {ms:.2f} ms, attitude error {error:.1e}°"
            f" ({peer_wall * 1e3 / ms:,.0f}× / {c_wall * 1e3 / ms:,.0f}× / {casadi_wall * 1e3 / ms:,.0f}× faster)"
        )
    planned, results, looped = around_loop(vehicle)
    lines.append(
        f"  simulate() around its compiled loop (RK3, loop {looped:.2f} ms): plan {planned:.2f} ms + results"
        f" {results:.2f} ms = {planned + results:.2f} ms (goal ≤ 1 ms)"
    )
    eligible = [(ms, method) for method, ms, error in flights if error <= peer_error]
    if eligible:
        ms, method = min(eligible)
        ratio = peer_wall * 1e3 / ms
        lines.append(
            f"  at no larger an error than the peer: {method}, {ratio:,.0f}× faster than the NumPy-controller peer"
            f" (goal ≥ 150×: {'met' if ratio >= 150 else 'not met'}), {c_wall * 1e3 / ms:,.0f}× than the C-controller"
            f" one, {casadi_wall * 1e3 / ms:,.0f}× than the CasADi one"
        )
    return lines
