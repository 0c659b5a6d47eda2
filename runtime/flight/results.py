"""A flown flight as arrays: states, commands, references and wind at the sample times, with the Euler angles
from the generated `attitude` function, and the results CSV."""

from __future__ import annotations

import csv
import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from quadsym.runtime.files import atomic_write_all
from quadsym.runtime.flight.loop import Periods
from quadsym.runtime.flight.plan import Plan
from quadsym.runtime.spec.columns import DEGREES, Column, csv_columns
from quadsym.runtime.spec.quantities import Group
from quadsym.runtime.vehicle.vehicle import Vehicle


@dataclass
class Flight:
    """Rows at the sample times. `flight["name"]` is any column: a state, an input, an angle, a reference."""

    t: np.ndarray
    x: np.ndarray
    u: np.ndarray
    groups: dict[str, Group]  # x, u, euler, and where present ref and d
    angles: np.ndarray  # φ, θ, ψ (rad), unwrapped over time
    refs: np.ndarray | None = None
    winds: np.ndarray | None = None
    model: str = ""
    meta: dict[str, str] = field(default_factory=dict)  # frame, scenario, method
    pack: np.ndarray | None = None  # the battery's V_batt, I_batt, where the vehicle has one

    def _columns(self) -> dict[str, tuple[np.ndarray, Group]]:
        out = {
            "x": (self.x, self.groups["x"]),
            "u": (self.u, self.groups["u"]),
            "euler": (self.angles, self.groups["euler"]),
        }
        if self.refs is not None:
            out["ref"] = (self.refs, self.groups["ref"])
        if self.winds is not None:
            out["d"] = (self.winds, self.groups["d"])
        if self.pack is not None:
            out["pack"] = (self.pack, self.groups["pack"])
        return out

    def __getitem__(self, name: str) -> np.ndarray:
        if name == "t":
            return self.t
        if name.endswith(DEGREES) and name[: -len(DEGREES)] in self.groups["euler"]:
            return np.degrees(self[name[: -len(DEGREES)]])
        for values, group in self._columns().values():
            if name in group:
                return values[:, group.index(name)]
        raise KeyError(f"no column {name!r} (columns: {', '.join(self.columns())})")

    @property
    def state_names(self) -> list[str]:
        return self.groups["x"].names

    @property
    def euler(self) -> np.ndarray:
        return self.angles

    def at(self, time: float, name: str) -> float:
        return float(self[name][int(np.argmin(np.abs(self.t - time)))])

    def family(self, family: str) -> np.ndarray:
        """Every rotor's column of a per-rotor state or input family, e.g. "omega" → samples × N."""
        for values, group in self._columns().values():
            try:
                return values[:, group.family(family)]
            except KeyError:
                continue
        raise KeyError(f"no per-rotor family {family!r}")

    def described_columns(self) -> list[Column]:
        """Every CSV column with its unit and meaning, in order."""
        g = self.groups
        return csv_columns(
            g["x"].quantities,
            g["euler"].quantities,
            g["u"].quantities,
            g["ref"].quantities if self.refs is not None else (),
            g["d"].quantities if self.winds is not None else (),
            g["pack"].quantities if self.pack is not None else (),
        )

    def columns(self) -> list[str]:
        return [c.name for c in self.described_columns()]

    def table(self) -> np.ndarray:
        return np.column_stack([self[c] for c in self.columns()])

    def sidecar(self) -> dict[str, object]:
        return {
            **self.meta,
            "model": self.model,
            "rows": len(self.t),
            "pitch": "theta is nose down positive; the paper plots −theta (nose up positive)",
            "columns": [{"name": c.name, "unit": c.unit, "meaning": c.meaning} for c in self.described_columns()],
        }

    def to_csv(self, path: str | Path) -> list[Path]:
        """The CSV and its sidecar `<name>.json` (columns, units, meanings), each whole or not at all."""
        path = Path(path)

        def write_csv(tmp: Path) -> None:
            with open(tmp, "w", newline="") as handle:
                writer = csv.writer(handle)
                writer.writerow(self.columns())
                writer.writerows([[f"{v:.12g}" for v in row] for row in self.table()])

        def write_json(tmp: Path) -> None:
            tmp.write_text(json.dumps(self.sidecar(), indent=2, ensure_ascii=False) + "\n", encoding="utf-8")

        return atomic_write_all({path: write_csv, path.with_suffix(".json"): write_json})


def unwrap(angles: np.ndarray, axis: int) -> np.ndarray:
    """np.unwrap(angles, axis=axis), the same numbers, with its corrections worked out only at the steps of π or
    more (an attitude's few wraps through ±180°) instead of at every step."""
    later = [slice(None)] * angles.ndim
    later[axis] = slice(1, None)
    steps = np.diff(angles, axis=axis)
    wraps = np.abs(steps) >= np.pi
    correction = 0.0  # np.unwrap adds its zeros all the same: -0.0 comes out as 0.0
    if wraps.any():
        step = steps[wraps]
        wrapped = np.mod(step + np.pi, 2 * np.pi) - np.pi
        wrapped[(wrapped == -np.pi) & (step > 0)] = np.pi
        correction = np.zeros_like(steps)
        correction[wraps] = wrapped - step
        correction = np.cumsum(correction, axis=axis)
    out = angles.copy()
    np.add(angles[tuple(later)], correction, out=out[tuple(later)])
    return out


def euler_angles(vehicle: Vehicle, xs: np.ndarray) -> np.ndarray:
    """φ, θ, ψ of each row's quaternion by the generated `attitude` function, unwrapped over the rows; of many
    runs at once (runs × rows × states) in one call, each run unwrapped over its own rows."""
    rows = xs.reshape(-1, xs.shape[-1])
    out = np.zeros((len(rows), 3))
    if len(rows):
        vehicle.library["attitudes"](np.ascontiguousarray(rows), len(rows), out)
    return unwrap(out.reshape(*xs.shape[:-1], 3), axis=-2)


def flight(vehicle: Vehicle, plan: Plan, periods: Periods, with_refs: bool, meta: dict[str, str]) -> Flight:
    """The stored rows of a run as a Flight."""
    groups = {s: vehicle.group(s) for s in ("x", "u", "euler", "d", "pack") if s in vehicle.manifest.groups}
    if plan.controller is not None:
        groups["ref"] = plan.controller.group("ref")
    return Flight(
        plan.times,
        periods.xs,
        periods.us,
        groups,
        euler_angles(vehicle, periods.xs),
        plan.at_samples(plan.refs) if with_refs else None,
        plan.at_samples(plan.winds),
        vehicle.label,
        meta,
        battery_outputs(vehicle, periods.xs, periods.us),
    )


def battery_outputs(vehicle: Vehicle, xs: np.ndarray, us: np.ndarray) -> np.ndarray | None:
    """V_batt and I_batt of each row by the generated `battery` function; None without a battery."""
    if "battery" not in vehicle.manifest.functions:
        return None
    call = vehicle.library.hot("battery")
    x_in, u_in, p_in = call.inputs
    p_in[:] = vehicle.p
    out = np.zeros((len(xs), 2))
    for row, (x, u) in enumerate(zip(xs, us, strict=True)):
        x_in[:], u_in[:] = x, u
        call.call()
        out[row] = call.outputs[0]
    return out


def battery_notes(vehicle: Vehicle, flight: Flight) -> list[str]:
    """A flight whose battery fell below its cutoff voltage per cell, or ran flat."""
    if flight.pack is None:
        return []
    notes = []
    cells, cutoff = vehicle.parameter("cells"), vehicle.parameter("v_cutoff")
    per_cell = flight["V_batt"] / cells
    low = np.flatnonzero(per_cell < cutoff)
    if low.size:
        spent = low.size * float(np.mean(np.diff(flight.t))) if len(flight.t) > 1 else 0.0
        notes.append(
            f"the battery fell below its cutoff ({cutoff:g} V per cell) first at t = {flight.t[low[0]]:.2f} s, for"
            f" {spent:.2f} s in all, to {per_cell.min():.3f} V per cell"
        )
    flat = np.flatnonzero(flight["soc"] <= 0)
    if flat.size:
        notes.append(f"the battery ran flat at t = {flight.t[flat[0]]:.2f} s (state of charge 0)")
    return notes
