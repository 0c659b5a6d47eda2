"""The closed loop and the replay: one Python version over any plant, and the same loops in compiled C.

Each controller period: the generated controller runs on the state (zero-order hold), the plant advances one
period with the commands and the wind held, then the generated ground model acts. States are stored every
`stride` periods; `us[r]` is the command of the period that starts at stored row r (the last row repeats it).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from quadsym.runtime.errors import SimulationError
from quadsym.runtime.flight.plan import Plan
from quadsym.runtime.flight.plants import Plant
from quadsym.runtime.progress import progress
from quadsym.runtime.vehicle.controller import Controller
from quadsym.runtime.vehicle.library import Library
from quadsym.runtime.vehicle.vehicle import Vehicle


@dataclass
class Periods:
    xs: np.ndarray  # (n_samples + 1) × NX
    us: np.ndarray  # (n_samples + 1) × NU
    xc: np.ndarray  # the controller state at the end


def non_finite(vehicle: Vehicle, x: np.ndarray, t: float) -> SimulationError:
    bad = [vehicle.states.names[i] for i in np.flatnonzero(~np.isfinite(x))] or ["(the step failed)"]
    return SimulationError(f"non-finite state at t = {t:.4f} s: {', '.join(bad)}")


def _status(vehicle: Vehicle, status: int, xs: np.ndarray, plan: Plan) -> None:
    """C's loops return 1 + the period in which a state became non-finite, that state in the row after."""
    if status == 0:
        return
    if status < 0:
        raise SimulationError(f"the compiled loop refused its arguments (status {status})")
    row = min((status - 1) // plan.stride + 1, len(xs) - 1)
    raise non_finite(vehicle, xs[row], status * plan.period)


def _controller(plan: Plan) -> Controller:
    if plan.controller is None:
        raise ValueError("a closed loop needs the plan's controller (plan() sets it)")
    return plan.controller


def compiled_closed_loop(vehicle: Vehicle, plan: Plan) -> Periods:
    """The whole closed loop in one C call; with events, one call per stretch between them."""
    if plan.events:
        return _segmented_closed_loop(vehicle, plan)
    xs = np.zeros((plan.n_samples + 1, vehicle.manifest.size("x")))
    us = np.zeros((plan.n_samples + 1, vehicle.manifest.size("u")))
    xc = plan.xc0.copy()
    status = _simulate(vehicle, plan, plan.x0, xc, 0, plan.n_periods, plan.stride, vehicle.p, xs, us)
    _status(vehicle, status, xs, plan)
    return Periods(xs, us, xc)


def _simulate(
    vehicle: Vehicle,
    plan: Plan,
    x0: np.ndarray,
    xc: np.ndarray,
    start: int,
    end: int,
    stride: int,
    p: np.ndarray,
    xs: np.ndarray,
    us: np.ndarray,
) -> int:
    """Periods start..end of the plan in C, the plant on p, the controller on the vehicle's own parameters."""
    return _controller(plan).library["simulate"](
        x0,
        xc,
        np.ascontiguousarray(plan.refs[start:end]),
        np.ascontiguousarray(plan.winds[start:end]),
        end - start,
        plan.substeps,
        plan.method,
        stride,
        plan.period,
        p,
        vehicle.p,
        plan.k,
        int(plan.ground),
        xs,
        us,
    )


def compiled_batch(
    vehicle: Vehicle,
    plan: Plan,
    x0s: np.ndarray,
    ds: np.ndarray,
    ps: np.ndarray,
    library: Library | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Runs of the plan in one call of `simulate_batch`, run r from x0s[r] in the wind ds[r] (or ds[0] for all,
    where ds holds one series) on parameters ps[r]; the controller of every run on the vehicle's own parameters and
    the plan's gains. States and commands per run and sample, and each run's status (0, or 1 + the period it
    became non-finite). The law's vectorised build unless `library` names another (a single-precision one flies in
    float32, its results come back as float64)."""
    n, m = len(ps), vehicle.manifest
    if len(ds) not in (1, n):
        raise ValueError(f"compiled_batch: {len(ds)} wind series for {n} runs (give 1 or {n})")
    library = library or _controller(plan).batch
    samples, real = plan.n_samples + 1, library.dtype
    xs, us = np.zeros((n, samples, m.size("x")), real), np.zeros((n, samples, m.size("u")), real)
    status = np.zeros(n, real)
    xcs = np.tile(plan.xc0, (n, 1)).astype(real)
    code = library["simulate_batch"](
        n, x0s, xcs, plan.refs, len(ds), ds, plan.n_periods, plan.substeps, plan.method, plan.stride, plan.period, ps,
        np.tile(vehicle.p, (n, 1)), np.tile(plan.k, (n, 1)), int(plan.ground), xs, us, status,
    )  # fmt: skip
    if code:
        raise SimulationError(f"simulate_batch refused its arguments (status {code})")
    return xs.astype(float, copy=False), us.astype(float, copy=False), status.astype(float, copy=False)


def _segmented_closed_loop(vehicle: Vehicle, plan: Plan) -> Periods:
    """The closed loop in stretches between events, every period stored, then the samples picked."""
    nx, nu = vehicle.manifest.size("x"), vehicle.manifest.size("u")
    xs, us = np.zeros((plan.n_periods + 1, nx)), np.zeros((plan.n_periods + 1, nu))
    xc, x, p = plan.xc0.copy(), plan.x0.copy(), vehicle.p
    bounds = [0, *(e for e, _ in plan.events), plan.n_periods]
    parameters = [vehicle.p, *(q for _, q in plan.events)]
    for start, end, p in zip(bounds[:-1], bounds[1:], parameters, strict=True):
        if end == start:
            continue
        part_x, part_u = np.zeros((end - start + 1, nx)), np.zeros((end - start + 1, nu))
        status = _simulate(vehicle, plan, x, xc, start, end, 1, p, part_x, part_u)
        xs[start : end + 1], us[start:end] = part_x, part_u[:-1]
        if status:
            xs[start + status :] = part_x[status]
            _status(vehicle, start + status, xs[:: plan.stride], plan)
        x = part_x[-1].copy()
    us[-1] = us[-2]
    return Periods(xs[:: plan.stride].copy(), us[:: plan.stride].copy(), xc)


Command = Callable[[int, np.ndarray], np.ndarray]  # (period j, state at its start) → ESC commands held over it


def run(vehicle: Vehicle, plant: Plant, plan: Plan, command: Command, label: str = "") -> Periods:
    """The loop in Python: each period's commands from `command`, its motion from `plant` (its parameters changed
    at each event), then the ground."""
    ground = vehicle.library.hot("ground")
    above, below = ground.inputs[0], ground.outputs[0]
    events = dict(plan.events)
    xs = np.zeros((plan.n_samples + 1, len(plan.x0)))
    us = np.zeros((plan.n_samples + 1, vehicle.manifest.size("u")))
    x = plan.x0.copy()
    xs[0] = x
    bar = progress(plan.n_periods, label or plant.name)
    for j in range(plan.n_periods):
        if j % 100 == 0:
            bar.update(min(100, plan.n_periods - j))
        if j in events:
            plant.set_parameters(events[j])
        u = command(j, x)
        if j % plan.stride == 0:
            us[j // plan.stride] = u
        x = plant.advance(x, u, plan.winds[j])
        if plan.ground:
            above[:] = x
            ground.call()
            x = below.copy()
        if not np.all(np.isfinite(x)):
            raise non_finite(vehicle, x, (j + 1) * plan.period)
        if (j + 1) % plan.stride == 0:
            xs[(j + 1) // plan.stride] = x
    bar.close()
    us[-1] = u
    return Periods(xs, us, plan.xc0.copy())


def closed_loop(vehicle: Vehicle, plant: Plant, plan: Plan, label: str = "") -> Periods:
    """The same closed loop as compiled_closed_loop, the period's motion left to `plant`."""
    call = _controller(plan).library.hot("controller")  # its arrays bound once: a period costs the C call
    x_in, xc, ref_in, p_in, k_in, dt_in = call.inputs
    u_out, xc_next = call.outputs
    xc[:], p_in[:], k_in[:], dt_in[:] = plan.xc0, vehicle.p, plan.k, plan.period

    def command(j: int, x: np.ndarray) -> np.ndarray:
        x_in[:], ref_in[:] = x, plan.refs[j]
        if call.call():
            raise SimulationError(f"the controller's output is not finite at t = {j * plan.period:.4f} s")
        xc[:] = xc_next
        return u_out.copy()

    periods = run(vehicle, plant, plan, command, label)
    periods.xc = xc.copy()
    return periods


def compiled_replay(vehicle: Vehicle, plan: Plan, commands: np.ndarray) -> Periods:
    """Open loop in one C call: commands[j] held over period j."""
    xs = np.zeros((plan.n_samples + 1, vehicle.manifest.size("x")))
    status = vehicle.library["replay"](
        plan.x0,
        commands,
        plan.winds,
        plan.n_periods,
        plan.substeps,
        plan.method,
        plan.stride,
        plan.period,
        vehicle.p,
        int(plan.ground),
        xs,
    )
    _status(vehicle, status, xs, plan)
    return Periods(xs, stored_commands(commands, plan), plan.xc0.copy())


def replay(vehicle: Vehicle, plant: Plant, plan: Plan, commands: np.ndarray, label: str = "") -> Periods:
    """Open loop in Python over `plant`: commands[j] held over period j."""
    return run(vehicle, plant, plan, lambda j, _: commands[j], label)


def stored_commands(commands: np.ndarray, plan: Plan) -> np.ndarray:
    """The command of the period starting at each stored row; the last row repeats the last command."""
    return plan.at_samples(commands)
