"""A scenario's trajectory and its derivatives from its own formula: position, velocity, acceleration and jerk at
any time (what a feed-forward needs)."""

from __future__ import annotations

import numpy as np

from quadsym.runtime.spec.scenario import Trajectory


def _periodic(t: np.ndarray, tr: Trajectory) -> np.ndarray:
    """(4, 3, n) of a circle, c + r·(cos ωτ, sin ωτ, 0), or a Lissajous figure, c + A ⊙ sin(ωτ + φ); τ = t − start.
    One sine and one cosine per axis, written in place: the derivatives are the same two series, turned and scaled
    (fresh arrays of a long flight cost more in first touches than their arithmetic)."""
    tau = t - tr.start
    out = np.empty((4, 3, len(t)))
    if tr.kind == "circle":
        w, r = 2 * np.pi / tr.period, tr.radius
        angle = np.multiply(tau, w, out=out[3, 2])
        cos, sin = np.cos(angle, out=out[0, 0]), np.sin(angle, out=out[0, 1])
        out[1, 0], out[1, 1] = sin, cos  # (−sin, cos): signs below
        out[2, :2], out[3, 0], out[3, 1] = out[0, :2], sin, cos
        scale = np.array([[r, r], [-r * w, r * w], [-r * w**2, -r * w**2], [r * w**3, -r * w**3]])
        out[:, :2] *= scale[:, :, None]
        out[0, :2] += np.array(tr.centre[:2])[:, None]
        out[1:, 2] = 0.0
        out[0, 2] = tr.centre[2]
        return out
    a, w = np.array(tr.amplitude)[:, None], 2 * np.pi * np.array(tr.frequency)[:, None]
    arg = np.multiply(w, tau[None, :], out=out[2])
    arg += np.array(tr.phase)[:, None]
    np.cos(arg, out=out[1])
    np.sin(arg, out=out[0])
    out[2], out[3] = out[0], out[1]
    for k, sign in enumerate((1.0, 1.0, -1.0, -1.0)):
        out[k] *= sign * a * w**k
    out[0] += np.array(tr.centre)[:, None]
    return out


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
