"""The vehicle an autopilot flies over its simulator protocol: the compiled model stepped frame by frame (RK4, the
ground contact after each frame), the IMU's specific force over the frame, and the recording that becomes the
usual results (the autopilot's commands as the inputs). The protocols (ardupilot.py, betaflight.py) build on it."""

from __future__ import annotations

import ctypes
from dataclasses import dataclass, field

import numpy as np

from quadsym.runtime.errors import SimulationError
from quadsym.runtime.flight.plan import stable_substeps
from quadsym.runtime.flight.results import Flight, battery_outputs, euler_angles
from quadsym.runtime.spec import axes
from quadsym.runtime.spec.quantities import RIGID_BODY_STATES
from quadsym.runtime.vehicle.vehicle import Vehicle

RK4 = 0  # the compiled loops' method index for classical RK4


@dataclass
class Recording:
    """The states at the sample times and the commands held from them (as in every results CSV), for the CSV."""

    sample: float
    t: list[float] = field(default_factory=list)
    xs: list[np.ndarray] = field(default_factory=list)
    us: list[np.ndarray] = field(default_factory=list)

    def add(self, t: float, x: np.ndarray, u: np.ndarray) -> None:
        if not self.t or t >= self.t[-1] + self.sample * (1 - 1e-9):
            self.t.append(t)
            self.xs.append(x.copy())
            self.us.append(u.copy())


class Plant:
    """The vehicle's state x (ENU/FLU), its ESC commands u, and one frame's step."""

    def __init__(self, vehicle: Vehicle, x0: np.ndarray | None = None, sample: float = 0.01) -> None:
        self.vehicle = vehicle
        self.x0 = vehicle.at_rest() if x0 is None else np.array(x0, dtype=float)
        self.sample = sample
        self.g = vehicle.parameter("g")
        self._advance = vehicle.library["advance"]  # checked once here, then called raw each frame (hot path)
        self._ground = vehicle.library.hot("ground")
        self._substeps: dict[float, int] = {}
        names = vehicle.states
        self.ix = {k: [names.index(n) for n in v] for k, v in RIGID_BODY_STATES.items()}
        self.omega = [names.index(n) for n in names.names if n.startswith("omega_")]
        self.reset()

    def reset(self) -> None:
        """A new flight from x0."""
        self.x = self.x0.copy()
        self.u = np.zeros(self.vehicle.manifest.size("u"))
        self.d = np.zeros(self.vehicle.manifest.size("d"))
        self.p = np.ascontiguousarray(self.vehicle.p, dtype=float)
        self._advance(self.x.copy(), self.u, self.d, self.p, 1e-3, 1, RK4)  # the arguments' checks, once
        self._pointers = [a.ctypes.data_as(ctypes.POINTER(ctypes.c_double)) for a in (self.x, self.u, self.d, self.p)]
        self.t = 0.0
        self.accel = np.array([0.0, 0.0, self.g])  # world ENU specific force at rest on the ground
        self.recording = Recording(self.sample)

    def substeps(self, rate: float) -> int:
        """RK4 steps per frame: the fewest that keep the vehicle's fastest modes stable (the motors' L/R)."""
        if rate not in self._substeps:
            self._substeps[rate] = max(1, stable_substeps(self.vehicle.poles(), "rk4", 1.0 / rate))
        return self._substeps[rate]

    def step(self, dt: float, substeps: int, where: str = "") -> None:
        """The commands u held over dt, then the ground; the IMU's specific force is the frame's mean."""
        v_before = self.x[self.ix["v"]]
        status = self._advance._fn(*self._pointers, dt, substeps, RK4)
        ground_in, ground_out = self._ground.inputs[0], self._ground.outputs[0]
        ground_in[:] = self.x
        self._ground.call()
        self.x[:] = ground_out
        if status or not np.isfinite(self.x).all():
            raise SimulationError(f"the state is not finite at t = {self.t + dt:.4f} s ({where or 'a frame'})")
        self.t += dt
        # the IMU's specific force: the mean acceleration over the frame less gravity (at rest on the ground: +g up)
        self.accel = (self.x[self.ix["v"]] - v_before) / dt + np.array([0.0, 0.0, self.g])

    def specific_force(self) -> np.ndarray:
        """The IMU's specific force in body FLU (m/s²): Rᵀ·a of the frame's mean world acceleration less gravity."""
        q = self.x[self.ix["q"]]
        return self.accel @ axes.rotation(q / np.linalg.norm(q))

    def flight(self, meta: dict[str, str]) -> Flight:
        """The recorded flight as results (the autopilot's commands as the inputs)."""
        v = self.vehicle
        xs, us = np.array(self.recording.xs), np.array(self.recording.us)
        groups = {s: v.group(s) for s in ("x", "u", "euler", "d", "pack") if s in v.manifest.groups}
        return Flight(
            np.array(self.recording.t),
            xs,
            us,
            groups,
            euler_angles(v, np.ascontiguousarray(xs)),
            None,
            np.zeros((len(xs), v.manifest.size("d"))),
            v.label,
            meta,
            battery_outputs(v, xs, us),
        )
