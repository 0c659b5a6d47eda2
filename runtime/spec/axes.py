"""quadsym's axes (world ENU, body FLU) and the aerospace ones autopilots and their logs use (world NED, body FRD):
one place for both directions, for the flight-log fit and the autopilot bridges alike.

ENU ↔ NED swaps x and y and negates z: the half turn about (1, 1, 0)/√2. FLU ↔ FRD negates y and z: the half turn
about x. Each is its own inverse, so one function converts each kind of quantity either way; an attitude (body →
world) takes a half turn on each side: q' = q_world ⊗ q ⊗ q_body, scalar first, returned with w ≥ 0."""

from __future__ import annotations

import math

import numpy as np

WORLD = np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])  # ENU ↔ NED
BODY = np.diag([1.0, -1.0, -1.0])  # FLU ↔ FRD
Q_WORLD = np.array([0.0, math.sqrt(0.5), math.sqrt(0.5), 0.0])
Q_BODY = np.array([0.0, 1.0, 0.0, 0.0])


def world(v: np.ndarray) -> np.ndarray:
    """World vectors (…, 3) ENU ↔ NED."""
    return np.asarray(v, dtype=float) @ WORLD.T


def body(v: np.ndarray) -> np.ndarray:
    """Body vectors (…, 3) FLU ↔ FRD."""
    return np.asarray(v, dtype=float) @ BODY.T


def product(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Hamilton products a ⊗ b of quaternions (…, 4), scalar first."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    w1, x1, y1, z1 = np.moveaxis(a, -1, 0)
    w2, x2, y2, z2 = np.moveaxis(b, -1, 0)
    return np.stack(
        [
            w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
            w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
            w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
        ],
        axis=-1,
    )


def unit(q: np.ndarray) -> np.ndarray:
    """Quaternions (…, 4) normalised, with w ≥ 0 (q and −q are one attitude); one quaternion in plain floats (a
    bridge's hot path, where numpy's small-array calls would cost more than the arithmetic)."""
    q = np.asarray(q, dtype=float)
    if q.ndim == 1:
        w, x, y, z = q.tolist()
        n = math.sqrt(w * w + x * x + y * y + z * z) * (1.0 if w >= 0 else -1.0)
        return np.array([w / n, x / n, y / n, z / n])
    q = q / np.linalg.norm(q, axis=-1, keepdims=True)
    return np.where(q[..., :1] < 0, -q, q)


# q ↦ Q_WORLD ⊗ q ⊗ Q_BODY is linear in q: its matrix, column by column
ATTITUDE = np.column_stack([product(product(Q_WORLD, e), Q_BODY) for e in np.eye(4)])


def attitude(q: np.ndarray) -> np.ndarray:
    """Unit attitude quaternions (…, 4), body FLU → world ENU ↔ body FRD → world NED (normalised, w ≥ 0)."""
    return unit(unit(q) @ ATTITUDE.T)


def rotation(q: np.ndarray) -> np.ndarray:
    """Rotation matrices (…, 3, 3) of quaternions (…, 4), scalar first (one quaternion in plain floats: a bridge's
    hot path, where numpy's stacking of scalars would cost more than the arithmetic)."""
    q = np.asarray(q, dtype=float)
    w, x, y, z = q.tolist() if q.ndim == 1 else np.moveaxis(q, -1, 0)
    rows = [
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ]
    return np.array(rows) if q.ndim == 1 else np.stack([np.stack(r, -1) for r in rows], -2)
