"""What a study records of each run (docs/studies.md, "Metrics"): Table 2 per angle and window, altitude tracking,
settling times, rotor speed and saturation, the battery, crashes. Angles in degrees, the paper's: yaw ψ, roll φ,
pitch −θ (nose up positive)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from quadsym.runtime.verify import ANGLES, SETTLED

TAKE_OFF = 0.1  # m: a run has taken off once its origin is this high
GROUND = 1e-6  # m: at or below this after take-off, it is back on the ground
TILT_LIMIT = 90.0  # deg of roll or pitch: beyond it, a crash
SATURATED = 1e-9  # a command within this of 0 or 1 is saturated


@dataclass(frozen=True)
class Trace:
    """The stored samples of one run, or of many (a leading run axis on every per-run array): times, paper angles
    and their commands (deg), altitude and its command (m), rotor speeds (rad/s), ESC commands, battery voltage
    (V, or None). The commands, like the times, are the study's: the same for every run."""

    t: np.ndarray
    angles: np.ndarray  # [runs ×] samples × (yaw, roll, pitch)
    commands: np.ndarray  # samples × 3
    z: np.ndarray  # [runs ×] samples
    z_cmd: np.ndarray  # samples
    omega: np.ndarray  # [runs ×] samples × rotors
    u: np.ndarray
    v_batt: np.ndarray | None
    soc: np.ndarray | None

    @property
    def single(self) -> bool:
        return self.z.ndim == 1

    def runs(self) -> Trace:
        """Every per-run array with its run axis (one run where this is a single run's)."""
        if not self.single:
            return self
        one = lambda a: None if a is None else a[None]  # noqa: E731
        return Trace(self.t, one(self.angles), self.commands, one(self.z), self.z_cmd, one(self.omega), one(self.u),
                     one(self.v_batt), one(self.soc))  # fmt: skip


Metrics = dict[str, np.ndarray]  # name → one value per run


def _out(tr: Trace, values: Metrics) -> dict[str, Any]:
    """A single run's metrics as numbers, many runs' as arrays."""
    return {k: float(v[0]) for k, v in values.items()} if tr.single else values


def _window(t: np.ndarray, window: tuple[float, float]) -> np.ndarray:
    return (t >= window[0] - 1e-9) & (t <= window[1] + 1e-9)


def _first(mask: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per run (rows of mask): the first True's index, and whether there is one."""
    return np.argmax(mask, axis=1), mask.any(axis=1)


def reached_from(t: np.ndarray, error: np.ndarray, command: np.ndarray, window: tuple[float, float]) -> np.ndarray:
    """verify.reached_from for every run (rows of error) at once: the first sample of the window after the angle
    first reached its command."""
    start = int(np.searchsorted(t, window[0] - 1e-9))
    end = int(np.searchsorted(t, window[1] + 1e-9))
    changes = np.flatnonzero(np.abs(np.diff(command[:end])) > 1e-12)
    if not len(changes):
        return np.full(len(error), start)
    change = int(changes[-1]) + 1
    band = SETTLED * abs(command[change] - command[change - 1])
    after = error[:, change:end]
    first, found = _first((np.sign(after) != np.sign(after[:, :1])) | (np.abs(after) <= band))
    return np.where(found, np.maximum(start, change + first), start)


def table2(tr: Trace, window: tuple[float, float]) -> dict[str, Any]:
    """Deviation (|error| at the window's end) and max. error (after the angle reached its command) per angle."""
    r = tr.runs()
    out: Metrics = {}
    rows = _window(r.t, window)
    end = int(np.argmin(np.abs(r.t - window[1])))
    tag = f"{window[0]:g}_{window[1]:g}"
    for k, name in enumerate(ANGLES):
        error = r.angles[:, :, k] - r.commands[:, k]
        start = reached_from(r.t, error, r.commands[:, k], window)
        after = rows & (np.arange(len(r.t)) >= start[:, None])
        out[f"{name}_deviation_{tag}"] = np.abs(error[:, end])
        largest = np.max(np.abs(error), axis=1, where=after, initial=0.0)
        out[f"{name}_max_error_{tag}"] = np.where(after.any(axis=1), largest, np.nan)
    return _out(tr, out)


def altitude(tr: Trace, window: tuple[float, float]) -> dict[str, Any]:
    r = tr.runs()
    rows = _window(r.t, window)
    tag = f"{window[0]:g}_{window[1]:g}"
    error = r.z[:, rows] - r.z_cmd[rows]
    return _out(tr, {
        f"altitude_min_{tag}": r.z[:, rows].min(axis=1),
        f"altitude_max_{tag}": r.z[:, rows].max(axis=1),
        f"altitude_rms_error_{tag}": np.sqrt([np.mean(e**2) for e in error]),  # row by row: the sum's order
    })  # fmt: skip


def settling(tr: Trace) -> dict[str, Any]:
    """Per angle and for the altitude, the time from the last step of the command until the error stays within
    SETTLED (2 %) of that step; NaN where it never settles, or without a step."""
    r = tr.runs()
    series = {name: (r.angles[:, :, k], r.commands[:, k]) for k, name in enumerate(ANGLES)}
    series["altitude"] = (r.z, r.z_cmd)
    out: Metrics = {}
    n = len(r.t)
    for name, (value, command) in series.items():
        changes = np.flatnonzero(np.abs(np.diff(command)) > 1e-12)
        result = np.full(len(value), np.nan)
        if len(changes):
            step = int(changes[-1]) + 1
            band = SETTLED * abs(command[step] - command[step - 1])
            outside = np.abs(value[:, step:] - command[step:]) > band
            back, found = _first(outside[:, ::-1])
            last = outside.shape[1] - 1 - back  # the last sample outside the band
            later = last + step + 1
            settled = np.where(later < n, r.t[np.minimum(later, n - 1)] - r.t[step], np.nan)
            result = np.where(found, settled, 0.0)
        out[f"{name}_settling_time"] = result
    return _out(tr, out)


def rotors(tr: Trace) -> dict[str, Any]:
    r = tr.runs()
    dt = float(np.mean(np.diff(r.t))) if len(r.t) > 1 else 0.0
    saturated = np.any((r.u <= SATURATED) | (r.u >= 1 - SATURATED), axis=2)
    airborne = r.z > TAKE_OFF  # motors stopped on the ground are not saturation
    return _out(tr, {
        "omega_max": r.omega.max(axis=(1, 2)),
        "saturation_time": np.count_nonzero(saturated & airborne, axis=1) * dt,
    })  # fmt: skip


def battery(tr: Trace) -> dict[str, Any]:
    r = tr.runs()
    if r.v_batt is None or r.soc is None:
        return {}
    return _out(tr, {"v_batt_min": r.v_batt.min(axis=1), "soc_final": r.soc[:, -1]})


def crash(tr: Trace) -> dict[str, Any]:
    """The first time the run came back to the ground after take-off, or rolled or pitched past 90°."""
    r = tr.runs()
    index = np.arange(len(r.t))
    up, took_off = _first(r.z > TAKE_OFF)
    down, landed = _first((r.z <= GROUND) & (index >= up[:, None]))
    tilt, tilted = _first(np.abs(r.angles[:, :, 1:]).max(axis=2) > TILT_LIMIT)
    landed &= took_off
    time = np.minimum(np.where(landed, r.t[down], np.inf), np.where(tilted, r.t[tilt], np.inf))
    crashed = landed | tilted
    return _out(tr, {"crashed": crashed.astype(float), "crash_time": np.where(crashed, time, np.nan)})


def run_metrics(tr: Trace, windows: tuple[tuple[float, float], ...], chosen: tuple[str, ...]) -> dict[str, Any]:
    """The chosen metrics of one run (numbers) or of many (an array each, one value per run)."""
    out: dict[str, Any] = {}
    for window in windows:
        if "table2" in chosen:
            out |= table2(tr, window)
        if "altitude" in chosen:
            out |= altitude(tr, window)
    if "settling" in chosen:
        out |= settling(tr)
    if "rotors" in chosen:
        out |= rotors(tr)
    if "battery" in chosen:
        out |= battery(tr)
    if "crash" in chosen:
        out |= crash(tr)
    return out
