"""The C API's functions that the templates implement around the kernels: the model's RK4 step, one controller
period and the open loop; a control law's closed loops. Their arguments are data here; the header, the manifest and
the runtime's bindings are all made from them."""

from __future__ import annotations

from collections.abc import Callable

from quadsym.runtime.spec.manifest import Arg, FunctionSpec
from quadsym.runtime.spec.quantities import Group
from quadsym.runtime.spec.scenario import MAX_SUBSTEPS, RK_METHODS

MAX_PERIODS = 2**40  # controller periods in one call: 35 years at 1 kHz, far inside int64_t indices
MAX_RUNS = 2**20  # flights in one batch call
STEP_RANGE = (0.0, 10.0)  # s, dt and period


def _vector(name: str, kind: str, groups: dict[str, Group], symbol: str, **extra: object) -> Arg:
    return Arg(name, kind, len(groups[symbol]), symbol, **extra)  # type: ignore[arg-type]


def _loop_specs(groups: dict[str, Group]) -> dict[str, Callable[[], FunctionSpec]]:
    n_periods = Arg("n_periods", "int", low=1, high=MAX_PERIODS, doc="controller periods to run")
    substeps = Arg("substeps", "int", low=1, high=MAX_SUBSTEPS, doc="integration steps per controller period")
    method = Arg(
        "method",
        "int",
        low=0,
        high=len(RK_METHODS) - 1,
        doc="0 classical RK4, 1 Kutta's third order, 2 the midpoint rule",
    )
    n_runs = Arg("n_runs", "int", low=1, high=MAX_RUNS, doc="flights, each with its own x0, xc, p, pc, k")
    n_winds = Arg(
        "n_winds", "int", low=1, high=MAX_RUNS, doc="wind series in ds: 1 (every run flies it) or n_runs (one each)"
    )
    per_wind_period = {"rows": "n_periods", "runs": "n_winds"}
    per_run_sample = {"rows": "n_periods", "per": "stride", "extra_rows": 1, "runs": "n_runs"}
    stride = Arg("stride", "int", low=1, high=MAX_PERIODS, doc="periods between stored samples; divides n_periods")
    ground = Arg("ground", "int", low=0, high=1, doc="1: the generated ground model acts after each period")
    period = Arg("period", "real", low=1e-9, high=STEP_RANGE[1], doc="s, one controller period")
    per_period = {"rows": "n_periods"}
    per_sample = {"rows": "n_periods", "per": "stride", "extra_rows": 1}
    v = lambda name, kind, symbol, **extra: _vector(name, kind, groups, symbol, **extra)  # noqa: E731
    return {
        "step": lambda: FunctionSpec(
            "step",
            "one classical RK4 step of length dt with u and d held, x overwritten; 1 where the new state is not finite",
            (
                v("x", "inout", "x"),
                v("u", "in", "u"),
                v("d", "in", "d"),
                v("p", "in", "p"),
                Arg("dt", "real", low=0.0, high=STEP_RANGE[1], doc="s"),
            ),
            "step.casadi",
        ),
        "advance": lambda: FunctionSpec(
            "advance",
            "one controller period: `substeps` steps of `method` with u and d held, x overwritten; 1 where it is not"
            " finite",
            (v("x", "inout", "x"), v("u", "in", "u"), v("d", "in", "d"), v("p", "in", "p"), period, substeps, method),
        ),
        "simulate": lambda: FunctionSpec(
            "simulate",
            "closed loop: each period of length `period` the controller (with parameters pc) runs on the state"
            " (zero-order hold), the"
            " dynamics (with parameters p) take `substeps` steps of `method` with the commands and refs/ds rows held,"
            " then the ground acts (if `ground`). xc is updated in place; xs and us get the states and commands every"
            " `stride` periods (the last command repeated). Returns 0, or 1 + the period in which a state became"
            " non-finite",
            (
                v("x0", "in", "x"),
                v("xc", "inout", "xc"),
                v("refs", "in", "ref", **per_period),
                v("ds", "in", "d", **per_period),
                n_periods,
                substeps,
                method,
                stride,
                period,
                v("p", "in", "p"),
                v("pc", "in", "p", doc="the parameters the controller assumes (p, unless the plant changed)"),
                v("k", "in", "k"),
                ground,
                v("xs", "out", "x", **per_sample),
                v("us", "out", "u", **per_sample),
            ),
            returns="int64_t",
        ),
        "simulate_batch": lambda: FunctionSpec(
            "simulate_batch",
            "n_runs closed loops as `simulate`, run r with its own x0s, xcs, ps, pcs, ks rows (run-major), its own ds"
            " series or the one all share, and the shared refs; xs and us get each run's samples, status[r] what"
            " simulate returned for it; -1 where n_winds is neither 1 nor n_runs",
            (
                n_runs,
                v("x0s", "in", "x", rows="n_runs"),
                v("xcs", "inout", "xc", rows="n_runs"),
                v("refs", "in", "ref", **per_period),
                n_winds,
                v("ds", "in", "d", **per_wind_period),
                n_periods,
                substeps,
                method,
                stride,
                period,
                v("ps", "in", "p", rows="n_runs"),
                v("pcs", "in", "p", rows="n_runs"),
                v("ks", "in", "k", rows="n_runs"),
                ground,
                v("xs", "out", "x", **per_run_sample),
                v("us", "out", "u", **per_run_sample),
                Arg(
                    "status", "out", 1, rows="n_runs", doc="per run: 0, or 1 + the period in which it became non-finite"
                ),
            ),
            returns="int64_t",
        ),
        "attitudes": lambda: FunctionSpec(
            "attitudes",
            "the Euler angles φ, θ, ψ (rad) of each of n_rows states: `attitude` row by row",
            (
                v("xs", "in", "x", rows="n_rows"),
                Arg("n_rows", "int", low=1, high=MAX_PERIODS),
                v("euler", "out", "euler", rows="n_rows"),
            ),
        ),
        "replay": lambda: FunctionSpec(
            "replay",
            "open loop: us and ds rows held over each period of length `period`; xs as for simulate",
            (
                v("x0", "in", "x"),
                v("us", "in", "u", **per_period),
                v("ds", "in", "d", **per_period),
                n_periods,
                substeps,
                method,
                stride,
                period,
                v("p", "in", "p"),
                ground,
                v("xs", "out", "x", **per_sample),
            ),
            returns="int64_t",
        ),
    }


MODEL_LOOPS = ("step", "advance", "attitudes", "replay")
LAW_LOOPS = ("simulate", "simulate_batch")


def model_loop_specs(groups: dict[str, Group]) -> dict[str, FunctionSpec]:
    """The model's own loops: a step, a period, the attitudes of many states, the open loop."""
    specs = _loop_specs(groups)
    return {name: specs[name]() for name in MODEL_LOOPS}


def law_loop_specs(groups: dict[str, Group]) -> dict[str, FunctionSpec]:
    """A control law's closed loops around the model: one flight, and many in lock step."""
    specs = _loop_specs(groups)
    return {name: specs[name]() for name in LAW_LOOPS}
