"""Column maps for flight logs: which CSV columns hold the time, the commands, the velocity, the attitude, the body
rates, the specific force and (optionally) the angular acceleration, each with its unit and its axes (docs/fitting.md,
"Column maps for flights"). The data-driven-dynamics CSV is the bundled map formats/flight/ddd.toml."""

from __future__ import annotations

import hashlib
import math
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from quadsym.runtime.errors import InputError
from quadsym.runtime.fit.columns import command_scale, read_table
from quadsym.runtime.fit.flight import MIN_ROWS, FlightData
from quadsym.runtime.spec import axes
from quadsym.runtime.spec.reader import read_toml

FLIGHT_FORMATS = Path(str(resources.files("quadsym.runtime.fit") / "formats" / "flight"))
G = 9.80665  # m/s² per g


@dataclass(frozen=True)
class Signal:
    """A quantity of the log: how many columns, the units it may be given in (factor to SI), its axes' choices."""

    size: int | None  # None: one column per rotor
    units: dict[str, float]
    frames: tuple[str, ...] = ()  # the first is quadsym's own
    required: bool = True


SIGNALS: dict[str, Signal] = {
    "time": Signal(1, {"s": 1.0, "ms": 1e-3, "us": 1e-6, "µs": 1e-6}),
    "command": Signal(None, {}),
    "velocity": Signal(3, {"m/s": 1.0, "km/h": 1 / 3.6}, ("ENU", "NED")),
    "attitude": Signal(4, {"1": 1.0}, ("FLU-ENU", "FRD-NED")),  # body → world, scalar first
    "rates": Signal(3, {"rad/s": 1.0, "deg/s": math.pi / 180}, ("FLU", "FRD")),
    "force": Signal(3, {"m/s2": 1.0, "m/s²": 1.0, "g": G}, ("FLU", "FRD")),  # specific force
    "angular": Signal(3, {"rad/s2": 1.0, "rad/s²": 1.0, "deg/s2": math.pi / 180}, ("FLU", "FRD"), required=False),
}
KEYS = ("columns", "unit", "frame", "range")


@dataclass(frozen=True)
class Column:
    names: tuple[str, ...]
    scale: float
    offset: float = 0.0
    frame: str = ""


@dataclass(frozen=True)
class FlightMap:
    source: str
    signals: dict[str, Column]

    def columns(self) -> list[str]:
        return [c for s in self.signals.values() for c in s.names]


def flight_format_names() -> list[str]:
    return sorted(p.stem for p in FLIGHT_FORMATS.glob("*.toml"))


def flight_format(name: str) -> FlightMap:
    path = FLIGHT_FORMATS / f"{name}.toml"
    if not path.is_file():
        known = ", ".join([*flight_format_names(), "ulog"])
        raise InputError(f"argument --format {name}", "--format", f"unknown flight format (known: {known})")
    return read_flight_map(path, f"--format {name}")


def read_flight_map(path: str | Path, label: str | None = None) -> FlightMap:
    """Read and check a flight map: every required signal, each with its columns, unit and axes."""
    data, _ = read_toml(path)
    source = label or str(path)
    for key in data:
        if key not in (*SIGNALS, "description"):
            raise InputError(source, key, f"unknown key (allowed: description, {', '.join(SIGNALS)})")
    signals = {}
    for name, signal in SIGNALS.items():
        if name in data:
            signals[name] = _column(source, name, signal, data[name])
        elif signal.required:
            raise InputError(source, name, f"missing table: a flight map needs {', '.join(_required())}")
    return FlightMap(source, signals)


def _required() -> list[str]:
    return [n for n, s in SIGNALS.items() if s.required]


def _column(source: str, name: str, signal: Signal, table: Any) -> Column:
    if not isinstance(table, dict):
        raise InputError(source, name, "must be a table with columns, unit and frame")
    for key in table:
        if key not in KEYS:
            raise InputError(source, f"{name}.{key}", f"unknown key (allowed: {', '.join(KEYS)})")
    names = table.get("columns")
    if isinstance(names, str):
        names = [names]
    if not isinstance(names, list) or not names or not all(isinstance(n, str) and n for n in names):
        raise InputError(source, f"{name}.columns", "must be a list of column names")
    if signal.size is not None and len(names) != signal.size:
        raise InputError(source, f"{name}.columns", f"needs {signal.size} columns, has {len(names)}")
    if name == "command":  # the stand maps' rule for a range, [0, 1] where none is given
        return Column(tuple(names), *(command_scale(source, table) if "range" in table else (1.0, 0.0)))
    unit = table.get("unit")
    if unit not in signal.units:
        what = "missing" if unit is None else f"{unit!r} is not one of"
        raise InputError(source, f"{name}.unit", f"{what} the units of {name}: {', '.join(signal.units)}")
    frame = table.get("frame", "" if not signal.frames else None)
    if signal.frames and frame not in signal.frames:
        what = "missing" if frame is None else f"{frame!r} is not one of"
        raise InputError(source, f"{name}.frame", f"{what} the axes of {name}: {', '.join(signal.frames)}")
    return Column(tuple(names), signal.units[unit], 0.0, frame)


def _values(path: Path, header: list[str], rows: list[list[str]], wanted: list[str]) -> np.ndarray:
    """The wanted columns as numbers, rows × columns; an empty cell is NaN (its row dropped later)."""
    source = str(path)
    missing = [c for c in wanted if c not in header]
    if missing:
        raise InputError(source, missing[0], f"missing column{'s' * (len(missing) > 1)} {', '.join(missing)}")
    index = [header.index(c) for c in wanted]
    values = np.empty((len(rows), len(wanted)))
    for line, row in enumerate(rows, 2):
        for k, i in enumerate(index):
            try:
                values[line - 2, k] = float(row[i]) if row[i].strip() else math.nan
            except ValueError:
                raise InputError(source, wanted[k], f"line {line}: {row[i][:40]!r} is not a number") from None
    return values


def _own_axes(name: str, column: Column, values: np.ndarray) -> np.ndarray:
    """The signal in SI and quadsym's axes (ENU world, FLU body)."""
    si = values * column.scale
    native = column.frame == SIGNALS[name].frames[0]
    if name == "attitude":
        return axes.unit(si) if native else axes.attitude(si)
    if native:
        return si
    return axes.world(si) if name == "velocity" else axes.body(si)


def read_mapped(path: str | Path, flight_map: FlightMap) -> FlightData:
    """A CSV flight log through its map; rows with a NaN are dropped and counted."""
    path = Path(path)
    raw, header, rows = read_table(path, largest=None)  # a flight log may be long
    values = _values(path, header, rows, flight_map.columns())
    keep = np.all(np.isfinite(values), axis=1)
    dropped, values = int((~keep).sum()), values[keep]
    if len(values) < MIN_ROWS:
        raise InputError(str(path), "", f"too few samples: {len(values)} complete rows, at least {MIN_ROWS} needed")
    split, start = {}, 0
    for name, column in flight_map.signals.items():
        split[name] = values[:, start : start + len(column.names)]
        start += len(column.names)
    time = (split["time"][:, 0] - split["time"][0, 0]) * flight_map.signals["time"].scale
    steps = np.diff(time)
    if np.any(steps <= 0):
        bad = int(np.argmax(steps <= 0)) + 3
        raise InputError(
            str(path),
            flight_map.signals["time"].names[0],
            f"row {bad}: time does not increase (repeated or going back)",
        )
    own = {n: _own_axes(n, flight_map.signals[n], split[n]) for n in flight_map.signals if n not in ("time", "command")}
    angular = own["angular"] if "angular" in own else np.gradient(own["rates"], time, axis=0)
    command = split["command"] * flight_map.signals["command"].scale + flight_map.signals["command"].offset
    return FlightData(
        str(path),
        hashlib.sha256(raw).hexdigest(),
        len(values),
        dropped,
        time,
        np.clip(command, 0.0, 1.0),
        own["velocity"],
        own["attitude"],
        own["rates"],
        own["force"],
        angular,
    )


def read_ddd(path: str | Path) -> FlightData:
    """The data-driven-dynamics CSV, through its bundled map."""
    return read_mapped(path, flight_format("ddd"))
