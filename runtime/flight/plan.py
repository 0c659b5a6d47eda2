"""What a flight needs, per controller period: the initial state, the held references and wind, the gains."""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np

from quadsym.runtime.control.law import gain_vector
from quadsym.runtime.errors import InputError, QuadsymError
from quadsym.runtime.flight.commands import references
from quadsym.runtime.flight.wind import wind_series
from quadsym.runtime.spec.mass import parameter_vector
from quadsym.runtime.spec.scenario import MAX_SUBSTEPS, RK_METHODS, Scenario, whole_multiple
from quadsym.runtime.vehicle.controller import Controller, gain_context
from quadsym.runtime.vehicle.vehicle import Vehicle

MAX_RUN_BYTES = 2 << 30  # the per-period commands and the stored samples of one run


@dataclass(frozen=True)
class Plan:
    """One flight's inputs: n_periods controller periods of `period` s, stored every `stride` periods."""

    period: float
    substeps: int
    n_periods: int
    stride: int
    x0: np.ndarray
    xc0: np.ndarray
    refs: np.ndarray  # n_periods × NREF, held over each period
    winds: np.ndarray  # n_periods × ND, world m/s, held over each period
    k: np.ndarray
    ground: bool
    events: tuple[tuple[int, np.ndarray], ...] = ()  # (period, the plant's parameters from its start on)
    method: int = 0  # the compiled loop's Runge–Kutta method, an index of RK_METHODS
    controller: Controller | None = None  # the law's loops; None for an open loop

    @property
    def n_samples(self) -> int:
        return self.n_periods // self.stride

    @property
    def times(self) -> np.ndarray:
        return np.arange(0, (self.n_samples + 1) * self.stride, self.stride) * self.period  # (k·stride)·period

    def at_samples(self, per_period: np.ndarray) -> np.ndarray:
        """Of rows one per period, those of the period starting at each stored sample (the last sample's: the last
        period's)."""
        last = min(self.n_samples * self.stride, self.n_periods - 1)
        return np.concatenate([per_period[: self.n_samples * self.stride : self.stride], per_period[last : last + 1]])


def check_size(vehicle: Vehicle, n_periods: int, stride: int, source: str, key: str, n_refs: int = 32) -> None:
    """Refuse a run whose commands and stored samples would not fit in MAX_RUN_BYTES."""
    per_period = 8 * (n_refs + vehicle.manifest.size("d") + vehicle.manifest.size("u"))
    per_sample = 8 * (vehicle.manifest.size("x") + vehicle.manifest.size("u"))
    needed = n_periods * per_period + (n_periods // stride + 1) * per_sample
    if needed > MAX_RUN_BYTES:
        largest = MAX_RUN_BYTES / (per_period + per_sample / stride)
        raise InputError(
            source,
            key,
            f"this run would hold {needed / 2**30:.1f} GiB of commands and samples; the largest run at this controller"
            f" rate and sample interval is {largest:.3g} periods ({MAX_RUN_BYTES >> 30} GiB)",
        )


def periods(t_final: float, period: float, source: str = "t_final", key: str = "t_final") -> int:
    return whole_multiple(t_final, period, source, key, "controller periods")


def gains(vehicle: Vehicle, scenario: Scenario, controller: Controller) -> np.ndarray:
    """The law's gain vector k for this vehicle and scenario, in k's order: its rules for the scenario's keys,
    each value checked against its bounds."""
    law = controller.law
    ctx = gain_context(vehicle, law.settings(scenario.gains), scenario.period, scenario.source)
    return np.array(gain_vector(law, controller.group("k"), ctx, scenario.source))


def initial_state(vehicle: Vehicle, scenario: Scenario) -> np.ndarray:
    """At rest on the ground with the motors stopped, or in hover; at the scenario's position and yaw."""
    x = vehicle.at_rest() if scenario.on_ground else vehicle.hover(scenario.position[2])[0]
    s = vehicle.states
    x[s.indices(("x", "y", "z"))] = scenario.position
    x[s.indices(("qw", "qx", "qy", "qz"))] = [np.cos(scenario.yaw / 2), 0.0, 0.0, np.sin(scenario.yaw / 2)]
    return x


def positive(value: float, name: str) -> float:
    """A positive, finite number of seconds (an InputError, a ValueError, naming the argument otherwise)."""
    if not isinstance(value, (int, float, np.floating, np.integer)) or not math.isfinite(value) or value <= 0:
        raise InputError(f"argument {name}", name, f"must be a positive number of seconds (got {value!r})")
    return float(value)


STAGES = {"rk4": 4, "rk3": 3, "rk2": 2}  # each an explicit method whose stability function is exp's Taylor polynomial


def stable_substeps(poles: np.ndarray, method: str, period: float) -> int:
    """The fewest substeps per period for which every decaying mode stays decaying: |R(λ·h)| ≤ 1 with
    R(z) = Σ_{k ≤ s} z^k/k! for the method's s stages."""
    return _stable_substeps(np.asarray(poles, dtype=complex).tobytes(), method, period)  # once per vehicle and step


@functools.lru_cache(maxsize=256)
def _stable_substeps(poles_bytes: bytes, method: str, period: float) -> int:
    poles = np.frombuffer(poles_bytes, dtype=complex)
    decaying = poles[poles.real < -1e-9]
    s = STAGES[method]
    for n in range(1, MAX_SUBSTEPS + 1):
        z = decaying * (period / n)
        if (np.abs(sum(z**k / math.factorial(k) for k in range(s + 1))) <= 1 + 1e-12).all():
            return n
    return MAX_SUBSTEPS + 1


def check_step(vehicle: Vehicle, method: str, period: float, substeps: int, source: str) -> None:
    """Refuse a fixed step outside the method's stability region for the vehicle's fastest poles at hover."""
    if method not in STAGES:
        return
    try:
        poles = vehicle.poles()
    except QuadsymError:  # no finite linearisation (e.g. an inductance of 0): the flight itself will say where
        return
    if not np.isfinite(poles).all():
        return
    need = stable_substeps(poles, method, period)
    if substeps < need:
        fastest = poles[np.argmax(np.abs(poles) * (poles.real < 0))]
        h = period / substeps
        raise InputError(
            source,
            "integration.substeps",
            f"{method} with {substeps} step(s) per {period * 1e3:g} ms period (h = {h:.3g} s) is unstable for this"
            f" vehicle: its fastest pole λ = {fastest.real:.4g} 1/s gives |λ·h| = {abs(fastest) * h:.3g}; use"
            f" substeps ≥ {need}" + (" or another method" if need > MAX_SUBSTEPS else ""),
        )


def plan(
    vehicle: Vehicle,
    scenario: Scenario,
    t_final: float | None = None,
    sample: float | None = None,
    x0: np.ndarray | None = None,
) -> Plan:
    """The scenario's flight on the vehicle, from its initial state (or x0) to t_final (default: its duration)."""
    t_final = scenario.duration if t_final is None else positive(t_final, "t_final")
    sample = scenario.sample if sample is None else positive(sample, "sample")
    n = periods(t_final, scenario.period, f"t_final {t_final:g} s", "t_final")
    stride = whole_multiple(sample, scenario.period, f"sample {sample:g} s", "sample", "controller periods")
    whole_multiple(t_final, sample, f"t_final {t_final:g} s", "t_final", "samples")
    events = event_parameters(vehicle, scenario, n)
    check_size(vehicle, n, 1 if events else stride, scenario.source, "duration")
    check_step(vehicle, scenario.method, scenario.period, scenario.substeps, scenario.source)
    start = initial_state(vehicle, scenario) if x0 is None else np.array(x0, dtype=float)
    controller = vehicle.controller(scenario.control, scenario.source)
    return Plan(
        scenario.period,
        scenario.substeps,
        n,
        stride,
        start,
        np.zeros(controller.manifest.size("xc")),
        references(controller.group("ref"), scenario, n),
        wind_series(scenario, scenario.period, n),
        gains(vehicle, scenario, controller),
        scenario.on_ground,
        events,
        RK_METHODS.index(scenario.method),
        controller,
    )


def event_parameters(vehicle: Vehicle, scenario: Scenario, n_periods: int) -> tuple[tuple[int, np.ndarray], ...]:
    """For each event within the flight, the period it starts and the plant's parameters from then on: the frame
    less everything released so far, about the same origin. The controller keeps the parameters it started with."""
    out: list[tuple[int, np.ndarray]] = []
    dropped: list[str] = []
    for event in sorted(scenario.events, key=lambda e: e.t):
        key = f"event[{scenario.events.index(event) + 1}].drop"
        if vehicle.frame is None:
            raise InputError(scenario.source, key, "a release needs the vehicle's frame file (not a bare model folder)")
        dropped.append(event.drop)
        try:
            p = parameter_vector(vehicle.frame, vehicle.group("p"), dropped)
        except KeyError:
            names = [q.name for q in (*vehicle.frame.payloads, *vehicle.frame.parts)]
            raise InputError(
                scenario.source,
                key,
                f"frame {vehicle.frame.name} has no payload or part {event.drop!r} (it has {names})",
            ) from None
        except InputError as exc:  # the frame refuses what the release leaves: say which event asked for it
            raise InputError(scenario.source, key, f"releasing {event.drop!r}: {exc}") from None
        start = math.floor(event.t / scenario.period + 1e-9)
        if start < n_periods:
            out.append((start, p))
    return tuple(out)
