"""Fly a batch of a study's runs in one call of the generated `simulate_batch`, and reduce each to its metrics,
its envelope channels and, for the runs to keep, its whole trajectory.

The plant of each run flies its own drawn frame (its parameter vector p, initial state and wind); the controller
is the nominal vehicle's, with the nominal parameters and gains, as a flight controller tuned on the nominal
vehicle would be: the study measures how that controller copes with the dispersions."""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from quadsym.runtime.flight.loop import compiled_batch
from quadsym.runtime.flight.plan import Plan, initial_state, plan
from quadsym.runtime.flight.results import battery_outputs, euler_angles
from quadsym.runtime.flight.wind import wind_series
from quadsym.runtime.spec.mass import parameter_vector
from quadsym.runtime.spec.scenario import Scenario
from quadsym.runtime.spec.study import Study
from quadsym.runtime.study.metrics import Trace, run_metrics
from quadsym.runtime.study.sampling import draws, run_frame, run_scenario
from quadsym.runtime.vehicle.vehicle import Vehicle
from quadsym.runtime.verify import paper_order

CHANNELS = ("yaw_deg", "roll_deg", "pitch_deg", "z")  # envelope channels, then omega_1..N


@dataclass
class Batch:
    """What a batch of runs gives back: one metrics row per run, the envelope channels (runs × samples ×
    channels, float32) and the kept runs' trajectories (run: samples × columns)."""

    runs: list[int]
    rows: list[dict[str, float]]
    envelopes: np.ndarray
    kept: dict[int, np.ndarray]


_NOMINAL: dict[str, tuple[Vehicle, Scenario, Plan]] = {}  # per process, by study digest


def nominal(study: Study) -> tuple[Vehicle, Scenario, Plan]:
    """The nominal vehicle and the study's scenario and plan, built once per process."""
    key = study.digest
    if key not in _NOMINAL:
        vehicle = Vehicle.load(study.frame, study.variant)
        scenario = study_scenario(study, study.scenario)
        _NOMINAL.clear()
        _NOMINAL[key] = (vehicle, scenario, plan(vehicle, scenario))
    return _NOMINAL[key]


def study_scenario(study: Study, scenario: Scenario) -> Scenario:
    return dataclasses.replace(
        scenario, method=study.method or scenario.method, substeps=study.substeps or scenario.substeps
    )


def envelope_step(study: Study, base: Plan) -> int:
    """Stored samples between envelope samples: every `keep.sample` seconds."""
    return max(1, round(study.keep.sample / (base.stride * base.period)))


def channel_names(vehicle: Vehicle) -> list[str]:
    return [*CHANNELS, *(f"omega_{k + 1}" for k in range(vehicle.n_rotors))]


def fly(study: Study, runs: Sequence[int]) -> Batch:
    vehicle, scenario, base = nominal(study)
    m = vehicle.manifest
    n = len(runs)
    x0s, ps = np.zeros((n, m.size("x"))), np.zeros((n, m.size("p")))
    scenarios: list[Scenario] = []
    varied: list[dict[str, Any]] = []
    for row, d in enumerate(draws(study, list(runs))):
        frame = run_frame(study, d)
        ps[row] = parameter_vector(frame, vehicle.group("p")) if frame is not study.frame else vehicle.p
        own = run_scenario(study, d)
        scenarios.append(scenario if own is study.scenario else study_scenario(study, own))
        x0s[row] = initial_state(dataclasses.replace(vehicle, p=ps[row]), scenarios[-1])
        varied.append(_inputs(study, d.values, d.turbulence_seed))
    library = base.controller.batch_in(study.precision) if base.controller is not None else None
    xs, us, status = compiled_batch(vehicle, base, x0s, _winds(base, scenario, scenarios), ps, library)
    return _reduce(study, vehicle, base, list(runs), varied, ps, xs, us, status)


def _winds(base: Plan, common: Scenario, scenarios: list[Scenario]) -> np.ndarray:
    """The batch call's wind: the study's one series where no run has its own air (no copy per run), else each
    run's written into its row."""
    if all(sc is common for sc in scenarios):
        return base.winds[None]
    out = np.empty((len(scenarios), *base.winds.shape))
    for row, sc in enumerate(scenarios):
        if sc is common:
            out[row] = base.winds
        else:
            wind_series(sc, sc.period, base.n_periods, out[row])
    return out


def _inputs(study: Study, values: dict[str, tuple[float, ...]], seed: int | None) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for v in study.varies:
        value = values[v.key]
        if v.size == 1:
            out[v.column] = float(value[0])
        else:
            out |= {f"{v.column}_{k}": float(x) for k, x in enumerate(value)}
    if seed is not None:
        out["turbulence_seed"] = seed  # an integer column: the seed that flies the run again
    return out


def _reduce(
    study: Study,
    vehicle: Vehicle,
    base: Plan,
    runs: list[int],
    varied: list[dict[str, float]],
    ps: np.ndarray,
    xs: np.ndarray,
    us: np.ndarray,
    status: np.ndarray,
) -> Batch:
    t = base.times
    every = envelope_step(study, base)
    envelopes = np.full((len(runs), len(t[::every]), len(channel_names(vehicle))), np.nan, dtype=np.float32)
    rows, kept = [], {}
    s = vehicle.states
    refs = base.at_samples(base.refs)
    ref = base.controller.group("ref") if base.controller is not None else None
    angle_refs = ("phi_cmd", "theta_cmd", "psi_cmd")
    has_angles = ref is not None and all(n in ref for n in angle_refs)
    commands = paper_order(refs[:, ref.indices(angle_refs)] if has_angles else np.zeros((len(refs), 3)))
    altitude = ref.index("altitude_cmd" if "altitude_cmd" in ref else "z_cmd") if ref is not None else 0
    omega = [s.index(f"omega_{k + 1}") for k in range(vehicle.n_rotors)]
    flown = np.flatnonzero(status[: len(runs)] == 0)
    x = xs[: len(runs)] if len(flown) == len(runs) else xs[flown]  # no copy where every run flew
    u = us[: len(runs)] if len(flown) == len(runs) else us[flown]
    euler = np.degrees(euler_angles(vehicle, x))
    angles = np.stack([euler[..., 2], euler[..., 0], -euler[..., 1]], axis=-1)  # paper_order, for every run
    packs = [battery_outputs(dataclasses.replace(vehicle, p=ps[j]), xs[j], us[j]) for j in flown]
    z = x[:, :, s.index("z")]
    tr = Trace(
        t, angles, commands, z, refs[:, altitude], x[:, :, omega], u,
        np.array([pack[:, 0] for pack in packs]) if packs and packs[0] is not None else None,
        x[:, :, s.index("soc")] if "soc" in s else None,
    )  # fmt: skip
    metrics = run_metrics(tr, study.windows, study.metrics) if len(flown) else {}
    where = {int(j): k for k, j in enumerate(flown)}
    for j, run in enumerate(runs):
        row: dict[str, float] = {"run": float(run), **varied[j]}
        failed = int(status[j])
        row["nonfinite_time"] = failed * base.period if failed else float("nan")
        if not failed:
            k = where[j]
            row |= {name: float(values[k]) for name, values in metrics.items()}
            envelopes[j] = np.column_stack([angles[k, ::every], z[k, ::every], tr.omega[k, ::every]])
            if run in study.keep.runs:
                kept[run] = np.column_stack([t, xs[j], us[j], angles[k]])
        rows.append(row)
    return Batch(runs, rows, envelopes, kept)
