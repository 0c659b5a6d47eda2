"""Column maps: which CSV column holds which quantity in which unit, and the stand data they read into SI arrays.

A map is a TOML file with one table per quantity (`[thrust]`, `[speed]`, ...), each naming its `column` (or, for
`speed`, several `columns`: one per rotor) and its `unit`; the bundled formats in formats/ are maps too."""

from __future__ import annotations

import csv
import hashlib
import io
import math
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from quadsym.runtime.errors import InputError
from quadsym.runtime.spec.reader import read_toml

FORMATS = Path(str(resources.files("quadsym.runtime.fit") / "formats"))
GF = 9.80665e-3  # N per gram-force
TWO_PI = 2.0 * math.pi
LARGEST_DATA = 256 << 20  # bytes: a stand file is a few hundred kB


@dataclass(frozen=True)
class Quantity:
    what: str  # "a force": for messages
    si: str  # the unit the fit works in
    units: dict[str, float]  # accepted unit → factor to si
    several: bool = False  # may name several columns (one per rotor)


QUANTITIES: dict[str, Quantity] = {
    "thrust": Quantity("a force", "N", {"N": 1.0, "mN": 1e-3, "gf": GF, "kgf": 1e3 * GF}),
    "torque": Quantity(
        "a torque", "N·m", {"N·m": 1.0, "N*m": 1.0, "Nm": 1.0, "N·mm": 1e-3, "N*mm": 1e-3, "Nmm": 1e-3, "mN·m": 1e-3}
    ),
    "speed": Quantity("a rotation rate", "rad/s", {"rad/s": 1.0, "rpm": TWO_PI / 60.0, "Hz": TWO_PI}, several=True),
    "command": Quantity("a command", "1", {"1": 1.0}),
    "voltage": Quantity("a voltage", "V", {"V": 1.0, "mV": 1e-3}),
    "current": Quantity("a current", "A", {"A": 1.0, "mA": 1e-3}),
    "time": Quantity("a time", "s", {"s": 1.0, "ms": 1e-3, "us": 1e-6, "µs": 1e-6}),
}
REQUIRED = ("thrust", "speed")
MAP_KEYS = ("column", "columns", "unit", "range")
MISREAD = {"g": "a mass: for grams-force write 'gf'", "kg": "a mass: for kilograms-force write 'kgf'"}


@dataclass(frozen=True)
class ColumnMap:
    source: str  # the map file, or "--format NAME"
    quantities: dict[str, tuple[tuple[str, ...], float, float]]  # name → (columns, scale to SI, offset)

    def columns(self, quantity: str) -> tuple[str, ...]:
        return self.quantities[quantity][0] if quantity in self.quantities else ()


@dataclass
class StandData:
    """Every mapped column in SI, one row per sample (speeds: one column per rotor)."""

    source: str
    sha256: str
    rows: int
    map: ColumnMap
    thrust: np.ndarray  # N, of all the rotors listed in speed
    speeds: np.ndarray  # rad/s, rows × rotors
    torque: np.ndarray | None = None  # N·m, of the same rotors
    command: np.ndarray | None = None  # 1: 0 at the map's range start, 1 at its end
    voltage: np.ndarray | None = None  # V, supply
    current: np.ndarray | None = None  # A, drawn from the supply by the rotors listed (and the electronics)
    time: np.ndarray | None = None  # s
    extra: dict[str, Any] = field(default_factory=dict)

    @property
    def rotors(self) -> int:
        return int(self.speeds.shape[1])


def format_names() -> list[str]:
    return sorted(p.stem for p in FORMATS.glob("*.toml"))


def format_path(name: str) -> Path:
    path = FORMATS / f"{name}.toml"
    if not path.is_file():
        raise InputError(
            f"argument --format {name}", "--format", f"unknown format (known: {', '.join(format_names())})"
        )
    return path


def read_map(path: str | Path, label: str | None = None) -> ColumnMap:
    """Read and check a column map; `label` names it in messages (a bundled format)."""
    data, _ = read_toml(path)
    source = label or str(path)
    allowed = {*QUANTITIES, "description"}
    for key in data:
        if key not in allowed:
            raise InputError(source, key, f"unknown key (allowed: {', '.join(sorted(allowed))})")
    quantities: dict[str, tuple[tuple[str, ...], float, float]] = {}
    for name, quantity in QUANTITIES.items():
        if name not in data:
            if name in REQUIRED:
                raise InputError(source, name, "missing table: the fit needs thrust and speed columns")
            continue
        quantities[name] = _entry(source, name, quantity, data[name])
    return ColumnMap(source, quantities)


def _entry(source: str, name: str, quantity: Quantity, table: Any) -> tuple[tuple[str, ...], float, float]:
    if not isinstance(table, dict):
        raise InputError(source, name, "must be a table with column and unit")
    for key in table:
        if key not in MAP_KEYS:
            raise InputError(source, f"{name}.{key}", f"unknown key (allowed: {', '.join(MAP_KEYS)})")
    columns = _columns(source, name, quantity, table)
    if name == "command":
        return columns, *command_scale(source, table)
    if "range" in table:
        raise InputError(source, f"{name}.range", "only [command] takes a range")
    unit = table.get("unit")
    if unit is None:
        raise InputError(source, f"{name}.unit", f"missing: the unit of {quantity.what} ({_units(quantity)})")
    if not isinstance(unit, str) or unit not in quantity.units:
        other = next((q for q in QUANTITIES.values() if q is not quantity and unit in q.units), None)
        why = MISREAD.get(unit) if isinstance(unit, str) else None
        why = why or (f"{other.what}" if other else "not a unit this map knows")
        raise InputError(source, f"{name}.unit", f"{unit!r} is {why}, not {quantity.what} ({_units(quantity)})")
    return columns, quantity.units[unit], 0.0


def _columns(source: str, name: str, quantity: Quantity, table: dict[str, Any]) -> tuple[str, ...]:
    if ("column" in table) == ("columns" in table):
        raise InputError(source, name, 'give either column = "NAME" or columns = ["NAME", ...]')
    if "columns" in table and not quantity.several:
        raise InputError(source, f"{name}.columns", "takes one column (only speed takes one per rotor)")
    columns = [table["column"]] if "column" in table else table["columns"]
    if not isinstance(columns, list) or not columns or not all(isinstance(c, str) and c for c in columns):
        raise InputError(source, name, "column names must be non-empty strings")
    if len(set(columns)) != len(columns):
        raise InputError(source, f"{name}.columns", "names a column twice")
    return tuple(columns)


def command_scale(source: str, table: dict[str, Any]) -> tuple[float, float]:
    """u = (value − lo)/(hi − lo): a range maps the raw command to [0, 1]; unit = "1" takes it as it is."""
    if "range" not in table:
        if table.get("unit") == "1":
            return 1.0, 0.0
        why = 'missing: [lo, hi], the raw values of u = 0 and u = 1 (or unit = "1")'
        raise InputError(source, "command.range", why)
    if "unit" in table and table["unit"] != "1":
        raise InputError(source, "command.unit", f'{table["unit"]!r}: a command is scaled by its range, unit "1"')
    span = table["range"]
    ok = isinstance(span, list) and len(span) == 2 and all(isinstance(v, (int, float)) for v in span)
    if not ok or not all(math.isfinite(v) for v in span) or span[1] == span[0]:
        raise InputError(source, "command.range", f"must be two different finite numbers [lo, hi] (got {span!r})")
    lo, hi = float(span[0]), float(span[1])
    return 1.0 / (hi - lo), -lo / (hi - lo)


def _units(quantity: Quantity) -> str:
    return ", ".join(quantity.units)


def read_table(path: Path, largest: int | None = LARGEST_DATA) -> tuple[bytes, list[str], list[list[str]]]:
    """A CSV's bytes, its header (names stripped) and its rows, each as long as the header: read and decoded (a
    BOM allowed), trailing blank lines dropped; an InputError naming the file otherwise."""
    source = str(path)
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise InputError(source, "", f"cannot read the file ({exc.strerror})") from None
    if largest is not None and len(raw) > largest:
        raise InputError(source, "", f"the file is too large ({len(raw)} bytes)")
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError:
        raise InputError(source, "", "not a UTF-8 text file") from None
    table = list(csv.reader(io.StringIO(text)))
    while table and not any(cell.strip() for cell in table[-1]):
        table.pop()  # trailing blank lines
    if not table:
        raise InputError(source, "", "empty: a header line of column names is needed")
    header = [h.strip() for h in table[0]]
    for row_number, row in enumerate(table[1:], 2):
        if len(row) != len(header):
            raise InputError(source, "", f"line {row_number} has {len(row)} fields, the header {len(header)}")
    return raw, header, table[1:]


def read_stand(path: str | Path, columns: ColumnMap) -> StandData:
    """Read the CSV through the map: every mapped column present, every value a finite number."""
    path = Path(path)
    source = str(path)
    raw, header, body = read_table(path)
    wanted = {c for quantity in columns.quantities.values() for c in quantity[0]}
    for name in sorted(wanted):
        if name not in header:
            why = f"missing column (named by {columns.source}; the file has {', '.join(header)})"
            raise InputError(source, name, why)
    index = {name: header.index(name) for name in wanted}
    values = {name: np.empty(len(body)) for name in wanted}
    for row_number, row in enumerate(body, 2):
        for name in wanted:
            cell = row[index[name]].strip()
            try:
                number = float(cell)
            except ValueError:
                raise InputError(source, name, f"line {row_number}: {cell[:40]!r} is not a number") from None
            if not math.isfinite(number):
                raise InputError(source, name, f"line {row_number}: {cell!r} is not a finite number")
            values[name][row_number - 2] = number

    def si(quantity: str) -> np.ndarray | None:
        if quantity not in columns.quantities:
            return None
        names, scale, offset = columns.quantities[quantity]
        stacked = np.column_stack([values[n] * scale + offset for n in names])
        return stacked if QUANTITIES[quantity].several else stacked[:, 0]

    data = StandData(
        source,
        hashlib.sha256(raw).hexdigest(),
        len(body),
        columns,
        si("thrust"),  # type: ignore[arg-type]
        si("speed"),  # type: ignore[arg-type]
        si("torque"),
        si("command"),
        si("voltage"),
        si("current"),
        si("time"),
    )
    if data.time is not None and len(body) > 1 and not np.all(np.diff(data.time) > 0):
        bad = int(np.argmax(np.diff(data.time) <= 0)) + 3
        raise InputError(source, columns.columns("time")[0], f"line {bad}: time does not increase")
    return data


def detect_format(path: str | Path) -> str | None:
    """The bundled format whose every column the file's header has (None: none, or more than one)."""
    try:
        with open(path, encoding="utf-8-sig", newline="") as handle:
            header = {h.strip() for h in next(csv.reader(handle), [])}
    except (OSError, UnicodeDecodeError):
        return None
    fits = []
    for name in format_names():
        mapped = read_map(format_path(name), f"--format {name}")
        if all(c in header for q in mapped.quantities.values() for c in q[0]):
            fits.append(name)
    return fits[0] if len(fits) == 1 else None
