"""Scenario files: the initial state, timed commands, limits, integration and controller gains."""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from quadsym.derive.errors import InputError

PAPER_SCENARIO = Path(__file__).with_name("paper_scenario.toml")
AXES = ("altitude", "roll", "pitch", "yaw")
GAIN_KEYS = {
    "kp_h": False,
    "ki_h": False,
    "kd_h": False,
    "integral_limit": True,
    "integral_band": True,
    "k_phi1": True,
    "k_phi2": True,
    "k_theta1": True,
    "k_theta2": True,
    "k_psi1": True,
    "k_psi2": True,
    "rate_limit_rp": True,
    "yaw_moment_limit": True,
}


@dataclass(frozen=True)
class Command:
    t: float
    values: dict[str, float]  # a subset of AXES; angles in radians


@dataclass(frozen=True)
class Scenario:
    name: str
    source: str
    duration: float
    sample: float
    on_ground: bool
    position: tuple[float, float, float]
    yaw: float  # rad
    commands: list[Command]
    limits: dict[str, float]  # altitude_max m, roll_max/pitch_max rad, yaw_rate_max rad/s
    controller_rate: float
    substeps: int
    gains: dict[str, float]  # SI: rad, rad/s
    tilt_compensation: bool = False
    notes: list[str] = field(default_factory=list)

    @property
    def period(self) -> float:
        return 1.0 / self.controller_rate


def whole_multiple(value: float, step: float, source: str, key: str, what: str) -> int:
    """value / step, which must be a whole number ≥ 1 (else an InputError naming the key)."""
    ratio = value / step
    if round(ratio) < 1 or abs(ratio - round(ratio)) > 1e-9 * max(1.0, ratio):
        raise InputError(source, key, f"must be a whole number of {what} ({step:g} s), got {value:g}")
    return round(ratio)


class _Reader:
    def __init__(self, source: str) -> None:
        self.source = source

    def fail(self, key: str, problem: str) -> InputError:
        return InputError(self.source, key, problem)

    def table(self, data: dict[str, Any], key: str, allowed: set[str], required: bool = True) -> dict[str, Any]:
        if key not in data:
            if required:
                raise self.fail(key, "missing table")
            return {}
        value = data[key]
        if not isinstance(value, dict):
            raise self.fail(key, "must be a table")
        for name in value:
            if name not in allowed:
                raise self.fail(f"{key}.{name}", f"unknown key (allowed: {', '.join(sorted(allowed))})")
        return value

    def number(
        self, data: dict[str, Any], key: str, where: str, positive: bool = False, default: float | None = None
    ) -> float:
        full = f"{where}.{key}" if where else key
        if key not in data:
            if default is None:
                raise self.fail(full, "missing key")
            return default
        value = data[key]
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            raise self.fail(full, f"must be a finite number (got {value!r})")
        if positive and value <= 0:
            raise self.fail(full, f"must be positive (got {value})")
        return float(value)


def load_scenario(path: str | Path | None = None) -> Scenario:
    path = Path(path) if path is not None else PAPER_SCENARIO
    source = str(path)
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise InputError(source, "", f"cannot read the file ({exc.strerror})") from None
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise InputError(source, "", f"not a valid TOML file ({exc})") from None
    return parse_scenario(data, source)


def parse_scenario(data: dict[str, Any], source: str) -> Scenario:
    r = _Reader(source)
    allowed = {"name", "duration", "sample", "initial", "command", "limits", "integration", "controller"}
    for key in data:
        if key not in allowed:
            raise r.fail(key, f"unknown key (allowed: {', '.join(sorted(allowed))})")
    duration = r.number(data, "duration", "", positive=True)
    sample = r.number(data, "sample", "", positive=True, default=0.01)
    initial = r.table(data, "initial", {"on_ground", "position", "yaw"}, required=False)
    on_ground = initial.get("on_ground", True)
    if not isinstance(on_ground, bool):
        raise r.fail("initial.on_ground", f"must be true or false (got {on_ground!r})")
    position = initial.get("position", [0.0, 0.0, 0.0])
    if (
        not isinstance(position, list)
        or len(position) != 3
        or not all(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in position)
    ):
        raise r.fail("initial.position", f"must be 3 finite numbers (got {position!r})")
    if on_ground and position[2] != 0:
        raise r.fail("initial.position", "an on_ground start needs z = 0")
    limits_raw = r.table(data, "limits", {"altitude_max", "roll_max", "pitch_max", "yaw_rate_max"})
    limits = {
        "altitude_max": r.number(limits_raw, "altitude_max", "limits", positive=True),
        "roll_max": math.radians(r.number(limits_raw, "roll_max", "limits", positive=True)),
        "pitch_max": math.radians(r.number(limits_raw, "pitch_max", "limits", positive=True)),
        "yaw_rate_max": math.radians(r.number(limits_raw, "yaw_rate_max", "limits", positive=True)),
    }
    integration = r.table(data, "integration", {"controller_rate", "substeps"})
    rate = r.number(integration, "controller_rate", "integration", positive=True)
    substeps = integration.get("substeps")
    if isinstance(substeps, bool) or not isinstance(substeps, int) or substeps < 1:
        raise r.fail("integration.substeps", f"must be a whole number ≥ 1 (got {substeps!r})")
    period = 1.0 / rate
    whole_multiple(sample, period, source, "sample", "controller periods")
    whole_multiple(duration, sample, source, "duration", "samples")
    gains_raw = r.table(data, "controller", {*GAIN_KEYS, "tilt_compensation"})
    gains = {k: r.number(gains_raw, k, "controller", positive=pos) for k, pos in GAIN_KEYS.items()}
    gains["rate_limit_rp"] = math.radians(gains["rate_limit_rp"])
    tilt = gains_raw.get("tilt_compensation", False)
    if not isinstance(tilt, bool):
        raise r.fail("controller.tilt_compensation", f"must be true or false (got {tilt!r})")
    name = data.get("name", Path(source).stem)
    if not isinstance(name, str) or not name.isidentifier():
        raise r.fail("name", f"must be an identifier-like string, it names the output files (got {name!r})")
    commands, notes = _commands(r, data.get("command"), limits, duration)
    return Scenario(
        str(name),
        source,
        duration,
        sample,
        on_ground,
        tuple(float(v) for v in position),
        math.radians(r.number(initial, "yaw", "initial", default=0.0)),
        commands,
        limits,
        rate,
        substeps,
        gains,
        tilt,
        notes,
    )


def _commands(r: _Reader, raw: Any, limits: dict[str, float], duration: float) -> tuple[list[Command], list[str]]:
    if raw is None:
        return [], []
    if not isinstance(raw, list):
        raise r.fail("command", "must be a list of [[command]] tables")
    out: list[Command] = []
    notes: list[str] = []
    previous = -math.inf
    for index, table in enumerate(raw, 1):
        where = f"command[{index}]"
        if not isinstance(table, dict):
            raise r.fail(where, "must be a table")
        for key in table:
            if key not in ("t", *AXES):
                raise r.fail(f"{where}.{key}", f"unknown key (allowed: t, {', '.join(AXES)})")
        t = r.number(table, "t", where)
        if t < 0 or t < previous:
            raise r.fail(f"{where}.t", f"must be ≥ 0 and not before the command above (got {t})")
        if t > duration:
            notes.append(f"{where} at t = {t} s comes after the end ({duration} s) and is never applied")
        previous = t
        values: dict[str, float] = {}
        for axis in AXES:
            if axis in table:
                value = r.number(table, axis, where)
                values[axis], note = _clip(axis, value, limits, where)
                if note:
                    notes.append(note)
        if not values:
            raise r.fail(where, f"commands nothing: give one of {', '.join(AXES)}")
        out.append(Command(t, values))
    return out, notes


def _clip(axis: str, value: float, limits: dict[str, float], where: str) -> tuple[float, str]:
    """Command shaping: altitude in [0, max], roll and pitch within ±max (eq. 38's companions)."""
    if axis == "altitude":
        low, high, unit, shown = 0.0, limits["altitude_max"], "m", value
        clipped = min(max(value, low), high)
        return clipped, (f"{where}.altitude {shown:g} {unit} clipped to {clipped:g} {unit}" if clipped != value else "")
    if axis == "yaw":
        return math.radians(value), ""
    bound = limits[f"{axis}_max"]
    rad = math.radians(value)
    clipped = min(max(rad, -bound), bound)
    note = f"{where}.{axis} {value:g}° clipped to {math.degrees(clipped):g}°" if clipped != rad else ""
    return clipped, note
