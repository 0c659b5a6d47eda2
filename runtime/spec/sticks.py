"""A stick scenario: what a pilot does with an autopilot's radio (`quadsym sitl betaflight --scenario FILE`).

Each [[stick]] holds from its time (s after the autopilot armed) until the next: roll, pitch and yaw stick
deflections in [−1, 1] (centre 0; full deflection 1500 ± 500 µs), and either the throttle stick in [0, 1] or an
altitude (m) that the pilot's throttle loop holds (climbing or descending to it at `pilot.climb_rate`). An
altitude of 0 lands; the autopilot is disarmed at `duration`."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from quadsym.runtime.spec.quantities import NONNEGATIVE, POSITIVE, SIGNED_UNIT, UNIT_INTERVAL, Bounds
from quadsym.runtime.spec.reader import Reader, bundled_or_path, read_toml

STICKS = Path(__file__).resolve().parent.parent / "scenarios" / "sitl"
DEFAULT = STICKS / "betaflight_hover.toml"
AXES = ("roll", "pitch", "yaw")
MODES = ("angle", "acro")  # Betaflight's self-levelling mode, or its rate mode
DURATION = Bounds(0.0, 3600.0, low_open=True)
ALTITUDE = Bounds(0.0, 100.0)


@dataclass(frozen=True)
class Stick:
    t: float  # s after arming
    roll: float
    pitch: float
    yaw: float
    throttle: float | None  # the stick in [0, 1], or None where the altitude is given
    altitude: float | None  # m


@dataclass(frozen=True)
class Pilot:
    mode: str
    climb_rate: float  # m/s
    altitude_gain: float  # throttle stick per m
    velocity_gain: float  # per m/s
    integral_gain: float  # per m·s


@dataclass(frozen=True)
class StickScenario:
    name: str
    source: str
    frame: str | None
    duration: float  # s after arming
    pilot: Pilot
    sticks: tuple[Stick, ...]

    def at(self, t: float) -> Stick:
        """The stick row in force at t."""
        current = self.sticks[0]
        for stick in self.sticks:
            if stick.t <= t:
                current = stick
        return current


def _stick(r: Reader, table: dict[str, Any], where: str, previous: float) -> Stick:
    t = r.number(table, "t", where, NONNEGATIVE)
    if t < previous:
        raise r.fail(f"{where}.t", f"must not come before the stick above (got {t:g} after {previous:g})")
    given = [k for k in ("throttle", "altitude") if k in table]
    if len(given) != 1:
        raise r.fail(where, "give either throttle (the stick, 0 to 1) or altitude (m, held by the pilot)")
    throttle = r.number(table, "throttle", where, UNIT_INTERVAL) if "throttle" in table else None
    altitude = r.number(table, "altitude", where, ALTITUDE) if "altitude" in table else None
    axes = [r.number(table, a, where, SIGNED_UNIT, default=0.0) for a in AXES]
    return Stick(t, *axes, throttle, altitude)


def parse_sticks(data: dict[str, Any], source: str) -> StickScenario:
    r = Reader(source)
    r.no_unknown(data, ("name", "frame", "duration", "pilot", "stick"))
    name = r.name(data, "name", Path(source).stem)
    frame = data.get("frame")
    if frame is not None and not isinstance(frame, str):
        raise r.fail("frame", f"must be a frame's name or file (got {frame!r})"[:200])
    duration = r.number(data, "duration", "", DURATION)
    keys = ("mode", "climb_rate", "altitude_gain", "velocity_gain", "integral_gain")
    p = r.table(data, "pilot", keys, required=False)
    pilot = Pilot(
        r.choice(p, "mode", "pilot", MODES, "angle"),
        r.number(p, "climb_rate", "pilot", POSITIVE, default=1.0),
        r.number(p, "altitude_gain", "pilot", NONNEGATIVE, default=0.25),
        r.number(p, "velocity_gain", "pilot", NONNEGATIVE, default=0.2),
        r.number(p, "integral_gain", "pilot", NONNEGATIVE, default=0.05),
    )
    sticks, previous = [], 0.0
    for index, table in enumerate(r.tables(data, "stick", ("t", "throttle", "altitude", *AXES)), 1):
        sticks.append(_stick(r, table, f"stick[{index}]", previous))
        previous = sticks[-1].t
    if not sticks:
        raise r.fail("stick", "missing: give at least one [[stick]]")
    if sticks[0].t != 0:
        raise r.fail("stick[1].t", f"must be 0, the moment the autopilot armed (got {sticks[0].t:g})")
    return StickScenario(name, source, frame, duration, pilot, tuple(sticks))


def load_sticks(path: str | Path | None = None) -> StickScenario:
    """A stick scenario file, or a bundled one by name (default: betaflight_hover)."""
    path = bundled_or_path(path, STICKS) if path is not None else DEFAULT
    data, _ = read_toml(path)
    return parse_sticks(data, str(path))
