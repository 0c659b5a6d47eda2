"""A simulated flight as arrays, with the Euler angles and the results CSV of conventions.md §7."""

from __future__ import annotations

import csv
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from quadsym.derive.files import atomic_write


def euler_from_quaternion(q: np.ndarray) -> np.ndarray:
    """Z-Y-X angles (φ, θ, ψ) of R = Rz·Ry·Rx for rows of unit quaternions (qw, qx, qy, qz)."""
    w, x, y, z = q.T
    phi = np.arctan2(2 * (y * z + w * x), 1 - 2 * (x * x + y * y))
    theta = np.arcsin(np.clip(2 * (w * y - x * z), -1.0, 1.0))
    psi = np.arctan2(2 * (x * y + w * z), 1 - 2 * (y * y + z * z))
    return np.column_stack([phi, theta, psi])


def quaternion_from_yaw(yaw: float) -> np.ndarray:
    return np.array([np.cos(yaw / 2), 0.0, 0.0, np.sin(yaw / 2)])


REFERENCE_NAMES = ["altitude_cmd", "phi_cmd", "theta_cmd", "psi_cmd"]


@dataclass
class Flight:
    """Rows at the sample times: states, ESC commands and the controller's references."""

    t: np.ndarray
    x: np.ndarray
    u: np.ndarray
    state_names: list[str]
    input_names: list[str]
    refs: np.ndarray | None = None
    model: str = ""

    def __getitem__(self, name: str) -> np.ndarray:
        if name in self.state_names:
            return self.x[:, self.state_names.index(name)]
        if name in self.input_names:
            return self.u[:, self.input_names.index(name)]
        if name in ("phi", "theta", "psi"):
            return self.euler[:, ("phi", "theta", "psi").index(name)]
        if self.refs is not None and name in REFERENCE_NAMES:
            return self.refs[:, REFERENCE_NAMES.index(name)]
        if name == "t":
            return self.t
        raise KeyError(name)

    @property
    def euler(self) -> np.ndarray:
        i = self.state_names.index("qw")
        return np.unwrap(euler_from_quaternion(self.x[:, i : i + 4]), axis=0)

    def at(self, time: float, name: str) -> float:
        return float(self[name][int(np.argmin(np.abs(self.t - time)))])

    def columns(self) -> list[str]:
        names = ["t", *self.state_names[:10], "phi", "theta", "psi", *self.state_names[10:], *self.input_names]
        return names + (REFERENCE_NAMES if self.refs is not None else [])

    def table(self) -> np.ndarray:
        return np.column_stack([self[c] for c in self.columns()])

    def to_csv(self, path: str | Path) -> Path:
        """Write atomically: a temporary file in the same folder, then a rename."""

        def write(tmp: Path) -> None:
            with open(tmp, "w", newline="") as handle:
                writer = csv.writer(handle)
                writer.writerow(self.columns())
                writer.writerows([[f"{v:.12g}" for v in row] for row in self.table()])

        return atomic_write(path, write)
