"""Open-loop input files: CSV with a header t,u_1..u_N (and optionally wind_x,wind_y,wind_z, world m/s), one row
per change, each row held until the next."""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from quadsym.runtime.errors import InputError
from quadsym.runtime.spec.quantities import DISTURBANCES, INPUTS, Layout

LARGEST_FILE = 256 << 20  # bytes


@dataclass(frozen=True)
class Inputs:
    times: np.ndarray  # s, when each row starts
    values: np.ndarray  # rows × N ESC commands
    source: str
    notes: list[str] = field(default_factory=list)
    winds: np.ndarray | None = None  # rows × 3, world m/s, where the file has wind columns

    def check_horizon(self, t_final: float) -> list[str]:
        """What the file says that a run to t_final will not use, or holds before its first row."""
        notes = list(self.notes)
        late = int(np.sum(self.times >= t_final))
        if late:
            notes.append(
                f"{self.source}: {late} row(s) from t = {self.times[self.times >= t_final][0]:g} s on come"
                f" at or after the end ({t_final:g} s) and are never applied"
            )
        return notes


def load_inputs(path: str | Path, n_rotors: int) -> Inputs:
    source = str(path)
    commands = ["t", *(q.name for q in INPUTS.group(Layout(n_rotors)).quantities)]
    wind = [q.name for q in DISTURBANCES.group(Layout(n_rotors)).quantities]
    try:
        if Path(path).stat().st_size > LARGEST_FILE:
            raise InputError(source, "", f"the file is larger than {LARGEST_FILE >> 20} MiB")
        with open(path, newline="", encoding="utf-8-sig") as handle:  # a byte-order mark (Excel) is read past
            rows = list(csv.reader(handle))
    except OSError as exc:
        raise InputError(source, "", f"cannot read the file ({exc.strerror})") from None
    except UnicodeDecodeError:
        raise InputError(source, "", "not a UTF-8 text CSV file") from None
    except csv.Error as exc:
        raise InputError(source, "", f"not a readable CSV file ({exc})") from None
    if not rows:
        raise InputError(source, "", "empty file: the header must be " + ",".join(commands))
    header = [h.strip() for h in rows[0]]
    if header not in (commands, commands + wind):
        shown = ",".join(header)[:200]
        raise InputError(
            source,
            "header",
            f"must be {','.join(commands)} for {n_rotors} rotors, optionally then {','.join(wind)} (got {shown})",
        )
    expected = header
    times, values = [], []
    for number, row in enumerate(rows[1:], start=2):
        if not row or all(not c.strip() for c in row):
            continue
        if len(row) != len(expected):
            raise InputError(source, f"row {number}", f"has {len(row)} columns, the header {len(expected)}")
        parsed = [_cell(source, number, name, cell) for name, cell in zip(expected, row, strict=True)]
        if parsed[0] < 0 or (times and parsed[0] <= times[-1]):
            raise InputError(source, f"row {number}, t", "times must start at ≥ 0 and increase")
        times.append(parsed[0])
        values.append(parsed[1:])
    if not times:
        raise InputError(source, "", "no data rows")
    notes = []
    if times[0] > 0:
        notes.append(f"{source}: the first row starts at t = {times[0]:g} s; until then the hover commands are held")
    table = np.array(values)
    n = len(commands) - 1
    return Inputs(np.array(times), table[:, :n], source, notes, table[:, n:] if len(header) > len(commands) else None)


def _cell(source: str, number: int, name: str, cell: str) -> float:
    try:
        value = float(cell)
    except ValueError:
        raise InputError(source, f"row {number}, {name}", f"not a number ({cell.strip()[:40]!r})") from None
    if not math.isfinite(value):
        raise InputError(source, f"row {number}, {name}", f"must be finite (got {cell.strip()[:40]})")
    if name.startswith("u_") and not 0.0 <= value <= 1.0:
        raise InputError(source, f"row {number}, {name}", f"an ESC command must lie in [0, 1] (got {value:g})")
    return value
