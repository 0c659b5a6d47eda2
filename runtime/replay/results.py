"""A results CSV read back for a replay: its columns by name, checked, and its sidecar's frame name."""

from __future__ import annotations

import csv
import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from quadsym.runtime.errors import InputError

LARGEST_FILE = 512 << 20  # bytes
REQUIRED = ("t", "x", "y", "z", "qw", "qx", "qy", "qz")  # what a replay cannot do without


@dataclass(frozen=True)
class Results:
    source: str
    columns: dict[str, np.ndarray]  # name → one value per row
    sidecar: dict[str, object]  # the <name>.json beside the CSV, {} where there is none

    @property
    def n_rotors(self) -> int:
        """How many omega_i columns the file has (0 where it has none)."""
        return sum(1 for name in self.columns if name.startswith("omega_"))

    def __getitem__(self, name: str) -> np.ndarray:
        return self.columns[name]


def read_results(path: str | Path) -> Results:
    """The CSV's numeric columns; an InputError names the file, the column and what is wrong."""
    source = str(path)
    try:
        if Path(path).stat().st_size > LARGEST_FILE:
            raise InputError(source, "", f"the file is larger than {LARGEST_FILE >> 20} MiB")
        with open(path, newline="", encoding="utf-8-sig") as handle:
            rows = list(csv.reader(handle))
    except OSError as exc:
        raise InputError(source, "", f"cannot read the file ({exc.strerror})") from None
    except UnicodeDecodeError:
        raise InputError(source, "", "not a UTF-8 text CSV file") from None
    except csv.Error as exc:
        raise InputError(source, "", f"not a readable CSV file ({exc})") from None
    if not rows:
        raise InputError(source, "", "empty file: a results CSV starts with a header t,x,y,z,…")
    header = [h.strip() for h in rows[0]]
    missing = [name for name in REQUIRED if name not in header]
    if missing:
        raise InputError(
            source, missing[0], f"no column {', '.join(missing)}: a replay needs the time, position and attitude"
        )
    if len(set(header)) != len(header):
        twice = next(h for h in header if header.count(h) > 1)
        raise InputError(source, twice, "the column appears twice in the header")
    body = rows[1:]
    if not body:
        raise InputError(source, "", "no rows after the header")
    values = np.empty((len(body), len(header)))
    for number, row in enumerate(body, start=2):
        if len(row) != len(header):
            raise InputError(source, f"line {number}", f"has {len(row)} fields, the header {len(header)}")
        for col, text in enumerate(row):
            try:
                values[number - 2, col] = float(text)
            except ValueError:
                raise InputError(source, header[col], f"line {number}: {text[:40]!r} is not a number") from None
    return checked(source, {name: values[:, i] for i, name in enumerate(header)}, _sidecar(Path(path)))


def checked(source: str, columns: dict[str, np.ndarray], sidecar: dict[str, object]) -> Results:
    """The columns as a replay takes them: time, position and a unit attitude quaternion, finite, the times
    increasing; an InputError names the source, the column and the line (the CSV's, header first) where not."""
    missing = [name for name in REQUIRED if name not in columns]
    if missing:
        raise InputError(
            source, missing[0], f"no column {', '.join(missing)}: a replay needs the time, position and attitude"
        )
    for name in REQUIRED:
        if not np.isfinite(columns[name]).all():
            line = int(np.flatnonzero(~np.isfinite(columns[name]))[0]) + 2
            raise InputError(source, name, f"line {line}: not a finite number")
    t = columns["t"]
    if len(t) == 0:
        raise InputError(source, "", "no rows")
    if (np.diff(t) <= 0).any():
        line = int(np.flatnonzero(np.diff(t) <= 0)[0]) + 3
        raise InputError(source, "t", f"line {line}: the times must increase")
    norms = np.sqrt(sum(columns[q] ** 2 for q in ("qw", "qx", "qy", "qz")))
    if (np.abs(norms - 1) > 1e-3).any():
        line = int(np.flatnonzero(np.abs(norms - 1) > 1e-3)[0]) + 2
        raise InputError(source, "qw", f"line {line}: qw, qx, qy, qz is not a unit quaternion")
    return Results(source, columns, sidecar)


def flight_results(flight: Any, source: str) -> Results:
    """A Flight in memory (a verify's two models), as its CSV would read back."""
    return checked(source, {name: np.asarray(flight[name], dtype=float) for name in flight.columns()}, flight.sidecar())


def read_trajectory(path: str | Path) -> Results:
    """A study's kept trajectory (trajectories/run_*.parquet: the time, the states, the commands)."""
    import pyarrow.parquet as pq

    try:
        table = pq.read_table(path)
    except (OSError, ValueError) as exc:
        raise InputError(str(path), "", f"not a readable trajectory ({' '.join(str(exc).split())[:120]})") from None
    columns = {name: table.column(name).to_numpy().astype(float) for name in table.column_names}
    return checked(str(path), columns, {})


def _sidecar(path: Path) -> dict[str, object]:
    """The columns file simulate writes beside the CSV; {} where it is missing or unreadable (it is optional)."""
    side = path.with_suffix(".json")
    try:
        data = json.loads(side.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return {}
    return data if isinstance(data, dict) else {}


def kept_rows(t: np.ndarray, fps: float) -> np.ndarray:
    """Indices of the rows at most `fps` per second of flight time: each kept row at least 1/fps after the one
    before (a little less, for round-off), the first and the last always kept."""
    step = 1.0 / fps
    keep, last = [0], float(t[0])
    for i in range(1, len(t)):
        if t[i] - last >= step * (1 - 1e-9):
            keep.append(i)
            last = float(t[i])
    if keep[-1] != len(t) - 1:
        if len(keep) > 1 and t[-1] - t[keep[-1]] < step * (1 - 1e-9):
            keep[-1] = len(t) - 1  # the last row replaces the one too close before it
        else:
            keep.append(len(t) - 1)
    return np.array(keep)


def finite_or_none(values: np.ndarray, digits: int = 8) -> list[float | None]:
    """JSON numbers at `digits` significant digits; a NaN or infinity (a column that has none) as null."""
    return [float(f"{v:.{digits}g}") if math.isfinite(v) else None for v in values.tolist()]
