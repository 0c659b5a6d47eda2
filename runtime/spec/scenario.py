"""Scenario files: the initial state, timed commands, limits, integration, the controller's gains, and the
weather and events it flies through (wind, gusts, turbulence, a payload released)."""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING, Any

from quadsym.runtime.control.law import Law
from quadsym.runtime.control.laws import load_law
from quadsym.runtime.errors import InputError
from quadsym.runtime.spec.quantities import SCENARIO, Bounds
from quadsym.runtime.spec.reader import Reader, bundled_or_path, read_toml

if TYPE_CHECKING:
    from quadsym.runtime.spec.frame import Frame

SCENARIOS = Path(str(resources.files("quadsym.runtime.scenarios")))
PAPER_SCENARIO = SCENARIOS / "paper.toml"  # the paper's gains, for the paper's vehicle
PAPER_AUTO_SCENARIO = SCENARIOS / "paper_auto.toml"  # the same flight, gains placed from the vehicle
AXES = ("altitude", "roll", "pitch", "yaw", "x", "y", "z", "vx", "vy", "vz")
ANGLES = ("roll", "pitch", "yaw")
LIMITS = ("altitude_max", "roll_max", "pitch_max", "yaw_rate_max")
KEYS = {e.name: e for e in SCENARIO.entries}
MAX_SUBSTEPS = int(KEYS["integration.substeps"].bounds.high)
RK_METHODS = ("rk4", "rk3", "rk2")  # the generated loops' `method` argument is the index
TOP_KEYS = (
    "name",
    "frame",
    "duration",
    "sample",
    "initial",
    "command",
    "limits",
    "integration",
    "controller",
    "wind",
    "gust",
    "turbulence",
    "event",
    "trajectory",
)
TRAJECTORY_KINDS = ("circle", "lissajous", "waypoints")
INTENSITIES = {"light": 15.0, "moderate": 30.0, "severe": 45.0}  # kt: the wind at 20 ft (MIL-HDBK-1797)
KNOT = 1852.0 / 3600.0  # m/s
TURBULENCE_ALTITUDE = (3.048, 304.8)  # m: 10 to 1000 ft, the handbook's low-altitude forms


@dataclass(frozen=True)
class Command:
    t: float
    values: dict[str, float]  # a subset of AXES; angles in radians


@dataclass(frozen=True)
class Trajectory:
    """A path the position laws follow from `start` (s), with its own derivatives (runtime/flight/trajectory.py):
    circle (centre, radius, period), lissajous (centre, amplitude, frequency, phase), or waypoints ([t, x, y, z]
    rows joined by minimum-jerk segments, at rest at each point)."""

    kind: str
    start: float
    centre: tuple[float, float, float] = (0.0, 0.0, 0.0)
    radius: float = 0.0
    period: float = 0.0
    amplitude: tuple[float, float, float] = (0.0, 0.0, 0.0)
    frequency: tuple[float, float, float] = (0.0, 0.0, 0.0)  # Hz
    phase: tuple[float, float, float] = (0.0, 0.0, 0.0)  # rad
    points: tuple[tuple[float, float, float, float], ...] = ()
    yaw: float | None = None  # rad; None: the commands' yaw


@dataclass(frozen=True)
class Gust:
    """A discrete 1 − cos gust: w = peak/2·(1 − cos(2π·(t − start)/duration)) while it lasts."""

    start: float  # s
    duration: float  # s
    peak: tuple[float, float, float]  # m/s, world


@dataclass(frozen=True)
class Turbulence:
    """Dryden turbulence, MIL-HDBK-1797's low-altitude forms (runtime/flight/wind.py)."""

    seed: int
    wind_6m: float  # m/s, the wind at 20 ft that sets the intensities
    altitude: float | None  # m; None: the scenario's highest altitude command
    airspeed: float | None  # m/s; None: |mean wind|, at least 1 m/s


@dataclass(frozen=True)
class Event:
    t: float  # s
    drop: str  # a payload's or part's name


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
    gains: dict[str, float]  # every key of the law that the file gives, SI units (rad, rad/s)
    notes: list[str] = field(default_factory=list)
    gains_auto: bool = False  # the gains it leaves out are placed from the vehicle (the law's rules)
    wind: tuple[float, float, float] = (0.0, 0.0, 0.0)  # m/s, world: the mean wind
    gusts: tuple[Gust, ...] = ()
    turbulence: Turbulence | None = None
    events: tuple[Event, ...] = ()
    frame: str | None = None  # the frame flown when none is named: a bundled name or a path
    method: str = "rk4"  # the compiled loop's Runge–Kutta method (RK_METHODS)
    law: Law | None = None  # the control law ([controller] law; the paper's by default)
    trajectory: Trajectory | None = None

    @property
    def still_air(self) -> bool:
        return not any(self.wind) and not self.gusts and self.turbulence is None

    @property
    def period(self) -> float:
        return 1.0 / self.controller_rate

    @property
    def tilt_compensation(self) -> bool:
        return self.gains.get("tilt_compensation", 0.0) > 0.5

    @property
    def control(self) -> Law:
        return self.law if self.law is not None else load_law("paper")


def whole_multiple(value: float, step: float, source: str, key: str, what: str) -> int:
    """value / step, which must be a whole number ≥ 1 (else an InputError naming the key)."""
    ratio = value / step
    if not math.isfinite(ratio) or round(ratio) < 1 or abs(ratio - round(ratio)) > 1e-9 * max(1.0, ratio):
        raise InputError(source, key, f"must be a whole number of {what} ({step:g} s), got {value:g}")
    return round(ratio)


def default_scenario(frame: Frame) -> Path:
    """The paper scenario: with the paper's hand-tuned gains for the paper's frame (by its content, whatever its
    file's name), with gains = "auto" for any other."""
    return PAPER_SCENARIO if is_papers(frame) else PAPER_AUTO_SCENARIO


def is_papers(frame: Frame) -> bool:
    """The frame has the paper frame's content: every number, part and option, whatever it is named."""
    from quadsym.runtime.spec.frame import PAPER_FRAME, load_frame

    def content(f: Frame) -> Frame:
        return dataclasses.replace(f, name="", source="", sha256="")

    paper = load_frame(PAPER_FRAME)
    return frame.sha256 == paper.sha256 or content(frame) == content(paper)


def frame_and_scenario(frame_arg: str | None, scenario_arg: str | None) -> tuple[Frame, Scenario]:
    """What a command flies: the frame named, else the scenario's own (`frame = ...`), else the paper's; the
    scenario named, else the paper scenario for that frame."""
    from quadsym.runtime.spec.frame import load_frame

    if frame_arg is None and scenario_arg is not None:
        scenario = load_scenario(scenario_arg)
        return load_frame(scenario.frame), scenario
    frame = load_frame(frame_arg)
    return frame, load_scenario(scenario_arg or default_scenario(frame))


def load_scenario(path: str | Path | None = None) -> Scenario:
    """Read and check a scenario file (or a bundled scenario by name); the paper's when no path is given."""
    path = bundled_or_path(path, SCENARIOS) if path is not None else PAPER_SCENARIO
    data, _ = read_toml(path)
    return parse_scenario(data, str(path))


def _to_si(value: float, file_unit: str) -> float:
    return math.radians(value) if file_unit.startswith("deg") else value


AUTO = "auto"


def _gains(r: Reader, data: dict[str, Any], law: Law) -> tuple[dict[str, float], bool]:
    """The law's keys this file gives ([controller], and [limits] where a key is sourced there), in SI units, and
    whether the rest are placed from the vehicle (`gains = "auto"`: the law's rules place any key left out)."""
    controller_keys = [e.source.split(".", 1)[1] for e in law.keys if e.source.startswith("controller.")]
    table = r.table(data, "controller", [*controller_keys, "gains", "law"])
    if "gains" in table and (table["gains"] != AUTO or not law.auto):
        allowed = (
            f'must be "{AUTO}" (or left out: every gain given)' if law.auto else f"law {law.name} has no auto gains"
        )
        raise r.fail("controller.gains", f"{allowed} (got {table['gains']!r})")
    auto = "gains" in table
    limits = r.table(data, "limits", LIMITS)
    sections = {"controller": table, "limits": limits}
    gains: dict[str, float] = {}
    for entry in law.keys:
        section, key = entry.source.split(".", 1)
        if entry.unit == "1" and entry.bounds.low == 0 and entry.bounds.high == 1 and entry.name in law.defaults:
            if key in sections[section]:  # a switch: true or false
                gains[entry.name] = float(r.boolean(sections[section], key, section))
        elif key in sections[section] or not (auto or entry.name in law.defaults):
            gains[entry.name] = _to_si(r.number(sections[section], key, section, entry.bounds), entry.file_unit)
    return gains, auto


def _law(r: Reader, data: dict[str, Any]) -> Law:
    controller = data.get("controller", {})
    spec = controller.get("law", "paper") if isinstance(controller, dict) else "paper"
    return load_law(spec, r.source, "controller.law")


def _bounds(key: str) -> Bounds:
    return KEYS[key].bounds


def parse_scenario(data: dict[str, Any], source: str) -> Scenario:
    r = Reader(source)
    r.no_unknown(data, TOP_KEYS)
    name = r.name(data, "name", Path(source).stem)
    duration = r.number(data, "duration", "", _bounds("duration"))
    sample = r.number(data, "sample", "", _bounds("sample"), default=0.01)
    initial = r.table(data, "initial", ("on_ground", "position", "yaw"), required=False)
    on_ground = r.boolean(initial, "on_ground", "initial", default=True)
    position = (
        r.vector(initial, "position", "initial", bounds=_bounds("initial.position"))
        if "position" in initial
        else (0.0, 0.0, 0.0)
    )
    if on_ground and position[2] != 0:
        raise r.fail("initial.position", "an on_ground start needs z = 0")
    limits_raw = r.table(data, "limits", LIMITS)
    limits = {key: r.number(limits_raw, key, "limits", _bounds(f"limits.{key}")) for key in LIMITS}
    for key in ("roll_max", "pitch_max", "yaw_rate_max"):
        limits[key] = math.radians(limits[key])
    integration = r.table(data, "integration", ("controller_rate", "substeps", "method"))
    rate = r.number(integration, "controller_rate", "integration", _bounds("integration.controller_rate"))
    substeps = r.integer(integration, "substeps", "integration", 1, MAX_SUBSTEPS)
    method = r.choice(integration, "method", "integration", RK_METHODS, "rk4")
    period = 1.0 / rate
    whole_multiple(sample, period, source, "sample", "controller periods")
    whole_multiple(duration, sample, source, "duration", "samples")
    law = _law(r, data)
    gains, auto = _gains(r, data, law)
    commands, notes = _commands(r, data, limits, duration)
    trajectory = _trajectory(r, data, duration)
    _followed(r, law, commands, trajectory)
    yaw = math.radians(r.number(initial, "yaw", "initial", default=0.0))
    wind = r.table(data, "wind", ("mean",), required=False)
    mean = r.vector(wind, "mean", "wind", bounds=_bounds("wind.mean")) if wind else (0.0, 0.0, 0.0)
    events = _events(r, data, duration, notes)
    return Scenario(
        name,
        source,
        duration,
        sample,
        on_ground,
        position,
        yaw,
        commands,
        limits,
        rate,
        substeps,
        gains,
        notes,
        auto,
        (mean[0], mean[1], mean[2]),
        _gusts(r, data),
        _turbulence(r, data),
        events,
        _frame(r, data, source),
        method,
        law,
        trajectory,
    )


def with_law(scenario: Scenario, spec: str, source: str = "argument --law") -> Scenario:
    """The scenario flown by another law, with that law's default keys; refused where it cannot follow the
    scenario's commands."""
    law = load_law(spec, source, "--law")
    if law.source == scenario.control.source:
        return scenario
    r = Reader(scenario.source)
    try:
        _followed(r, law, scenario.commands, scenario.trajectory)
    except InputError as exc:
        raise InputError(source, "", f"{scenario.source}: key '{exc.key}': {exc.problem}") from None
    return dataclasses.replace(scenario, law=law, gains={}, gains_auto=False)


def _followed(r: Reader, law: Law, commands: list[Command], trajectory: Trajectory | None) -> None:
    """Refuse a command the law cannot follow, naming both."""
    for index, command in enumerate(commands, 1):
        for axis in command.values:
            if axis not in law.commands:
                raise r.fail(
                    f"command[{index}].{axis}",
                    f"law {law.name!r} cannot follow a {axis} command (it follows {', '.join(sorted(law.commands))})",
                )
    if trajectory is not None and "trajectory" not in law.commands:
        raise r.fail(
            "trajectory", f"law {law.name!r} follows no trajectory (the position laws do: px4, geometric, lqr)"
        )


def _trajectory(r: Reader, data: dict[str, Any], duration: float) -> Trajectory | None:
    if "trajectory" not in data:
        return None
    keys = ("kind", "start", "centre", "radius", "period", "amplitude", "frequency", "phase", "points", "yaw")
    table = r.table(data, "trajectory", keys)
    kind = r.choice(table, "kind", "trajectory", TRAJECTORY_KINDS, "")
    start = r.number(table, "start", "trajectory", Bounds(0.0, duration), default=0.0)
    yaw = math.radians(r.number(table, "yaw", "trajectory")) if "yaw" in table else None
    centre = r.vector(table, "centre", "trajectory") if "centre" in table else (0.0, 0.0, 0.0)
    common = {"kind": kind, "start": start, "yaw": yaw, "centre": (centre[0], centre[1], centre[2])}
    if kind == "circle":
        radius = r.number(table, "radius", "trajectory", Bounds(0.0, 1e4, low_open=True))
        period = r.number(table, "period", "trajectory", Bounds(0.1, 1e6))
        return Trajectory(radius=radius, period=period, **common)  # type: ignore[arg-type]
    if kind == "lissajous":
        amplitude = r.vector(table, "amplitude", "trajectory")
        frequency = r.vector(table, "frequency", "trajectory")
        if any(not 0 <= f <= 10 for f in frequency) or any(abs(a) > 1e4 for a in amplitude):
            raise r.fail("trajectory", "frequencies must be within [0, 10] Hz and amplitudes within ±1e4 m")
        phase = r.vector(table, "phase", "trajectory") if "phase" in table else (0.0, 0.0, 0.0)
        return Trajectory(
            amplitude=tuple(amplitude),  # type: ignore[arg-type]
            frequency=tuple(frequency),  # type: ignore[arg-type]
            phase=tuple(math.radians(v) for v in phase),  # type: ignore[arg-type]
            **common,  # type: ignore[arg-type]
        )
    raw = table.get("points")
    if not isinstance(raw, list) or len(raw) < 2 or len(raw) > 10_000:
        raise r.fail("trajectory.points", "must be a list of 2 to 10000 [t, x, y, z] rows")
    points = []
    for index, row in enumerate(raw, 1):
        where = f"trajectory.points[{index}]"
        if not isinstance(row, list) or len(row) != 4:
            raise r.fail(where, f"must be [t, x, y, z] (got {row!r})"[:200])
        t, *xyz = (r.real(v, where) for v in row)
        if points and t <= points[-1][0]:
            raise r.fail(where, f"times must increase (got {t:g} after {points[-1][0]:g})")
        if not 0 <= t <= 1e7 or any(abs(v) > 1e6 for v in xyz):
            raise r.fail(where, "t must be within [0, 1e7] s and positions within ±1e6 m")
        points.append((start + t, xyz[0], xyz[1], xyz[2]))
    return Trajectory(points=tuple(points), **common)  # type: ignore[arg-type]


def _frame(r: Reader, data: dict[str, Any], source: str) -> str | None:
    """The scenario's own frame: a bundled name as it is, a path relative to the scenario file."""
    if "frame" not in data:
        return None
    value = data["frame"]
    if not isinstance(value, str) or not value or len(value) > 4096:
        raise r.fail("frame", f"must be a frame file's path or a bundled frame's name (got {value!r})"[:200])
    path = Path(value)
    if path.suffix and not path.is_absolute():
        path = Path(source).parent / path
    return str(path)


def _gusts(r: Reader, data: dict[str, Any]) -> tuple[Gust, ...]:
    out = []
    for index, table in enumerate(r.tables(data, "gust", ("start", "duration", "peak")), 1):
        where = f"gust[{index}]"
        start = r.number(table, "start", where, _bounds("gust.start"))
        length = r.number(table, "duration", where, _bounds("gust.duration"))
        peak = r.vector(table, "peak", where, bounds=_bounds("gust.peak"))
        out.append(Gust(start, length, (peak[0], peak[1], peak[2])))
    return tuple(out)


def _turbulence(r: Reader, data: dict[str, Any]) -> Turbulence | None:
    if "turbulence" not in data:
        return None
    keys = ("seed", "intensity", "wind_6m", "altitude", "airspeed")
    table = r.table(data, "turbulence", keys)
    if "seed" not in table:
        raise r.fail("turbulence.seed", "missing key: a seed makes the same turbulence, so that flights repeat")
    seed = r.integer(table, "seed", "turbulence", 0, 2**63 - 1)
    if ("intensity" in table) == ("wind_6m" in table):
        raise r.fail("turbulence", "give one of intensity (light, moderate, severe) or wind_6m (m/s)")
    if "intensity" in table:
        wind_6m = INTENSITIES[r.choice(table, "intensity", "turbulence", INTENSITIES, "")] * KNOT
    else:
        wind_6m = r.number(table, "wind_6m", "turbulence", _bounds("turbulence.wind_6m"))
    altitude = None
    if "altitude" in table:
        altitude = r.number(table, "altitude", "turbulence", Bounds(*TURBULENCE_ALTITUDE))
    airspeed = (
        r.number(table, "airspeed", "turbulence", _bounds("turbulence.airspeed")) if "airspeed" in table else None
    )
    return Turbulence(seed, wind_6m, altitude, airspeed)


def _events(r: Reader, data: dict[str, Any], duration: float, notes: list[str]) -> tuple[Event, ...]:
    out = []
    for index, table in enumerate(r.tables(data, "event", ("t", "drop")), 1):
        where = f"event[{index}]"
        t = r.number(table, "t", where, _bounds("event.t"))
        drop = table.get("drop")
        if not isinstance(drop, str) or not drop or len(drop) > 64:
            raise r.fail(f"{where}.drop", f"must name a [[payload]] or [[part]] of the frame (got {drop!r})"[:200])
        if any(e.drop == drop for e in out):
            raise r.fail(f"{where}.drop", f"{drop!r} is dropped twice")
        if t >= duration:
            notes.append(f"{where} at t = {t:g} s comes at or after the end ({duration:g} s) and never happens")
        out.append(Event(t, drop))
    return tuple(out)


def _commands(
    r: Reader, data: dict[str, Any], limits: dict[str, float], duration: float
) -> tuple[list[Command], list[str]]:
    out: list[Command] = []
    notes: list[str] = []
    previous = -math.inf
    for index, table in enumerate(r.tables(data, "command", ("t", *AXES)), 1):
        where = f"command[{index}]"
        t = r.number(table, "t", where, _bounds("command.t"))
        if t < previous:
            raise r.fail(f"{where}.t", f"must not come before the command above (got {t:g} after {previous:g})")
        if t > duration:
            notes.append(f"{where} at t = {t:g} s comes after the end ({duration:g} s) and is never applied")
        previous = t
        values: dict[str, float] = {}
        for axis in AXES:
            if axis in table:
                values[axis], note = _clip(axis, r.number(table, axis, where), limits, where)
                if note:
                    notes.append(note)
        if not values:
            raise r.fail(where, f"commands nothing: give one of {', '.join(AXES)}")
        out.append(Command(t, values))
    return out, notes


def _clip(axis: str, value: float, limits: dict[str, float], where: str) -> tuple[float, str]:
    """Command shaping: altitude in [0, max], roll and pitch within ±max (eq. 38's companions)."""
    if axis == "altitude":
        clipped = min(max(value, 0.0), limits["altitude_max"])
        return clipped, (f"{where}.altitude {value:g} m clipped to {clipped:g} m" if clipped != value else "")
    if axis == "yaw":
        return math.radians(value), ""
    if axis not in ANGLES:  # positions and velocities: bounded where floats stay meaningful
        if abs(value) > 1e6:
            raise InputError("", f"{where}.{axis}", f"must be within ±1e6 (got {value:g})")
        return value, ""
    bound = limits[f"{axis}_max"]
    rad = math.radians(value)
    clipped = min(max(rad, -bound), bound)
    note = f"{where}.{axis} {value:g}° clipped to {math.degrees(clipped):g}°" if clipped != rad else ""
    return clipped, note
