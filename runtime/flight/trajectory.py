"""A scenario's trajectory and its derivatives from its own formula: position, velocity, acceleration and jerk at
any time (what a feed-forward needs)."""

from __future__ import annotations

import numpy as np

from quadsym.runtime.spec.scenario import Trajectory


def _periodic(t: np.ndarray, tr: Trajectory) -> np.ndarray:
    """(4, 3, n) of a circle, c + r·(cos ωτ, sin ωτ, 0), or a Lissajous figure, c + A ⊙ sin(ωτ + φ); τ = t − start."""
    tau = (t - tr.start)[None, :]
    c = np.array(tr.centre)[:, None]
    if tr.kind == "circle":
        w, r = 2 * np.pi / tr.period, tr.radius
        cos, sin, zero = np.cos(w * tau[0]), np.sin(w * tau[0]), np.zeros(tau.shape[1])
        unit = [np.stack([cos, sin, zero]), np.stack([-sin, cos, zero]), np.stack([-cos, -sin, zero])]
        unit.append(np.stack([sin, -cos, zero]))
        return np.stack([c + r * unit[0], *[r * w**k * unit[k] for k in (1, 2, 3)]])
    a, w = np.array(tr.amplitude)[:, None], 2 * np.pi * np.array(tr.frequency)[:, None]
    arg = w * tau + np.array(tr.phase)[:, None]
    return np.stack([c + a * np.sin(arg), a * w * np.cos(arg), -a * w**2 * np.sin(arg), -a * w**3 * np.cos(arg)])


def _waypoints(t: np.ndarray, tr: Trajectory) -> np.ndarray:
    """Minimum-jerk segments between the points (at rest at each): s = 10σ³ − 15σ⁴ + 6σ⁵."""
    pts = np.array(tr.points)
    times, xyz = pts[:, 0], pts[:, 1:]
    k = np.clip(np.searchsorted(times, t, side="right") - 1, 0, len(times) - 2)
    length = times[k + 1] - times[k]
    sigma = np.clip((t - times[k]) / length, 0.0, 1.0)
    s = [10 * sigma**3 - 15 * sigma**4 + 6 * sigma**5]
    s.append((30 * sigma**2 - 60 * sigma**3 + 30 * sigma**4) / length)
    s.append((60 * sigma - 180 * sigma**2 + 120 * sigma**3) / length**2)
    s.append((60 - 360 * sigma + 360 * sigma**2) / length**3)
    inside = (t >= times[0]) & (t <= times[-1])
    delta = (xyz[k + 1] - xyz[k]).T
    out = np.stack([xyz[k].T + s[0] * delta, *[np.where(inside, d * delta, 0.0) for d in s[1:]]])
    return out


def evaluate(tr: Trajectory, t: np.ndarray) -> np.ndarray:
    """(4, 3, n): position, velocity, acceleration and jerk at times t (from `start` on)."""
    t = np.asarray(t, dtype=float)
    return _waypoints(t, tr) if tr.kind == "waypoints" else _periodic(t, tr)


def active(tr: Trajectory, t: np.ndarray) -> np.ndarray:
    """Where the trajectory sets the references: from its start (a periodic one for ever, waypoints to the last)."""
    if tr.kind == "waypoints":
        return t >= tr.points[0][0] - 1e-12
    return t >= tr.start - 1e-12
