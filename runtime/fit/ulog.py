"""PX4's ULog, read with pyulog, as the flight data the fit takes (docs/fitting.md, "ULog").

Topics: the motor commands from actuator_motors (control[i], 0–1) or else actuator_outputs (output[i], PWM µs:
u = (PWM − 1000)/1000); vehicle_angular_velocity (xyz, FRD; xyz_derivative for ω̇ where it is logged, else
vehicle_angular_acceleration, else the rates' central differences); vehicle_attitude (q, FRD → NED);
vehicle_local_position (vx, vy, vz, NED); the specific force from vehicle_acceleration (xyz, FRD) or else
sensor_combined's accelerometer. Every topic is interpolated linearly onto one RATE grid over the span they all
cover; where vehicle_land_detected is logged, the rows on the ground are dropped (and counted)."""

from __future__ import annotations

import hashlib
from pathlib import Path
from typing import Any

import numpy as np

from quadsym.runtime.errors import InputError
from quadsym.runtime.fit.flight import MIN_ROWS, FlightData
from quadsym.runtime.spec import axes

RATE = 100.0  # Hz, as the data-driven-dynamics CSV is resampled
COMMANDS = (("actuator_motors", "control[{}]", 0.0, 1.0), ("actuator_outputs", "output[{}]", 1000.0, 1000.0))


def _open(path: Path) -> Any:
    try:
        from pyulog import ULog
    except ImportError:
        raise InputError(
            "argument --format ulog", "--format", "reading a ULog needs pyulog (pip install pyulog)"
        ) from None
    try:
        log = ULog(str(path))
    except Exception as exc:  # noqa: BLE001 - pyulog's own errors: a file it cannot parse
        raise InputError(
            str(path), "", f"not a ULog file pyulog can read ({type(exc).__name__}: {exc})"[:300]
        ) from None
    if getattr(log, "file_corruption", False):
        raise InputError(str(path), "", "the ULog is corrupt or truncated (pyulog found a broken message)")
    return log


def _topic(log: Any, name: str) -> dict[str, np.ndarray] | None:
    found = [d for d in log.data_list if d.name == name and d.multi_id == 0]
    return found[0].data if found and len(found[0].data["timestamp"]) >= 2 else None


def _fields(data: dict[str, np.ndarray], pattern: str, n: int) -> np.ndarray | None:
    names = [pattern.format(i) for i in range(n)]
    return np.column_stack([data[k] for k in names]).astype(float) if all(k in data for k in names) else None


def _required(log: Any, source: str, names: tuple[str, ...]) -> list[dict[str, np.ndarray]]:
    topics = [_topic(log, n) for n in names]
    missing = [n for n, t in zip(names, topics, strict=True) if t is None]
    if missing:
        raise InputError(source, missing[0], f"missing topic{'s' * (len(missing) > 1)} {', '.join(missing)}")
    return topics  # type: ignore[return-value]


def _commands(log: Any, source: str, n_rotors: int) -> tuple[np.ndarray, np.ndarray]:
    for topic, pattern, zero, span in COMMANDS:
        data = _topic(log, topic)
        values = _fields(data, pattern, n_rotors) if data is not None else None
        if values is not None:
            return data["timestamp"], (values - zero) / span
    raise InputError(
        source, "actuator_motors", f"missing topics actuator_motors and actuator_outputs ({n_rotors} motors)"
    )


def continuous(q: np.ndarray) -> np.ndarray:
    """Quaternions (rows) with each one's sign chosen nearest the one before (q and −q are one attitude): what
    component-wise interpolation between rows needs."""
    flips = np.concatenate([[1.0], np.where(np.sum(q[1:] * q[:-1], axis=1) < 0, -1.0, 1.0)])
    return q * np.cumprod(flips)[:, None]


def _on(grid: np.ndarray, t: np.ndarray, values: np.ndarray) -> np.ndarray:
    return np.column_stack([np.interp(grid, t, values[:, k]) for k in range(values.shape[1])])


def _angular_acceleration(log: Any, rates: dict[str, np.ndarray], grid: np.ndarray, omega: np.ndarray) -> np.ndarray:
    derivative = _fields(rates, "xyz_derivative[{}]", 3)
    if derivative is not None:
        return _on(grid, rates["timestamp"], derivative)
    topic = _topic(log, "vehicle_angular_acceleration")
    if topic is not None and (xyz := _fields(topic, "xyz[{}]", 3)) is not None:
        return _on(grid, topic["timestamp"], xyz)
    return np.gradient(omega, grid * 1e-6, axis=0)


def _airborne(log: Any, grid: np.ndarray) -> np.ndarray:
    land = _topic(log, "vehicle_land_detected")
    if land is None:
        return np.ones(len(grid), dtype=bool)
    index = np.searchsorted(land["timestamp"], grid, side="right") - 1  # the state last published
    return ~np.asarray(land["landed"], dtype=bool)[np.clip(index, 0, None)] & (index >= 0)


def read_ulog(path: str | Path, n_rotors: int) -> FlightData:
    """The log's flight in quadsym's conventions (ENU world, FLU body), on a RATE grid."""
    path = Path(path)
    source = str(path)
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise InputError(source, "", f"cannot read the file ({exc.strerror})") from None
    log = _open(path)
    rates, attitude, position = _required(
        log, source, ("vehicle_angular_velocity", "vehicle_attitude", "vehicle_local_position")
    )
    t_cmd, command = _commands(log, source, n_rotors)
    force_topic = _topic(log, "vehicle_acceleration")
    force_t, force = (force_topic["timestamp"], _fields(force_topic, "xyz[{}]", 3)) if force_topic else (None, None)
    if force is None:
        sensors = _required(log, source, ("sensor_combined",))[0]
        force_t, force = sensors["timestamp"], _fields(sensors, "accelerometer_m_s2[{}]", 3)
    series = [rates["timestamp"], attitude["timestamp"], position["timestamp"], t_cmd, force_t]
    start, stop = max(t[0] for t in series), min(t[-1] for t in series)
    grid = np.arange(start, stop, 1e6 / RATE)
    omega = _on(grid, rates["timestamp"], _fields(rates, "xyz[{}]", 3))
    values = {
        "command": _on(grid, t_cmd, command),
        "velocity": _on(grid, position["timestamp"], np.column_stack([position[k] for k in ("vx", "vy", "vz")])),
        "quaternion": _on(grid, attitude["timestamp"], continuous(_fields(attitude, "q[{}]", 4))),
        "rates": omega,
        "force": _on(grid, force_t, force),
        "angular": _angular_acceleration(log, rates, grid, omega),
    }
    finite = np.all([np.all(np.isfinite(v), axis=1) for v in values.values()], axis=0)
    keep = finite & _airborne(log, grid)
    dropped = int((~keep).sum())
    if keep.sum() < MIN_ROWS:
        raise InputError(
            source, "", f"too few samples in flight: {int(keep.sum())} rows at {RATE:g} Hz, at least {MIN_ROWS}"
        )
    v = {k: a[keep] for k, a in values.items()}
    return FlightData(
        source,
        hashlib.sha256(raw).hexdigest(),
        int(keep.sum()),
        dropped,
        (grid[keep] - grid[keep][0]) * 1e-6,
        np.clip(v["command"], 0.0, 1.0),
        axes.world(v["velocity"]),
        axes.attitude(v["quaternion"]),
        axes.body(v["rates"]),
        axes.body(v["force"]),
        axes.body(v["angular"]),
    )
