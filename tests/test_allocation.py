"""The saturating allocation against its priorities solved another way: each bound a linear program (scipy's
HiGHS) on the frame's own mixer inverse, for random wrenches that saturate in every way."""

from __future__ import annotations

import casadi as ca
import numpy as np
import pytest
from scipy.optimize import linprog

from quadsym.runtime import Vehicle
from quadsym.runtime.control.allocation import allocate

TOP = 6.0  # N, one rotor's largest thrust


def _interval(t: np.ndarray, direction: np.ndarray) -> tuple[float, float]:
    """The k with 0 ≤ t + k·direction ≤ TOP for every rotor: two linear programs."""
    bounds = np.concatenate([TOP - t, t])
    a = np.concatenate([direction, -direction])[:, None]
    ends = [linprog(c, A_ub=a, b_ub=bounds, bounds=[(-1e6, 1e6)], method="highs").x[0] for c in (1.0, -1.0)]
    return ends[0], ends[1]


def _reference(inverse: np.ndarray, wrench: np.ndarray, yaw_limit: float) -> np.ndarray:
    """Roll and pitch scaled by the largest λ ≤ 1 that some collective fits (a linear program in λ and k), the
    collective moved as little as it must, then yaw within what is left."""
    collective, per_yaw = inverse[:, 0], inverse[:, 3]
    moments = inverse[:, 1:3] @ wrench[1:3]
    n = len(collective)
    a = np.block([[moments[:, None], collective[:, None]], [-moments[:, None], -collective[:, None]]])
    lp = linprog([-1.0, 0.0], A_ub=a, b_ub=np.concatenate([np.full(n, TOP), np.zeros(n)]),
                 bounds=[(0, 1), (None, None)], method="highs")  # fmt: skip
    thrusts = wrench[0] * collective + lp.x[0] * moments
    low, high = _interval(thrusts, collective)
    thrusts = thrusts + min(max(0.0, low), high) * collective
    low, high = _interval(thrusts, per_yaw)
    m_z = min(max(np.clip(wrench[3], -yaw_limit, yaw_limit), min(low, 0.0)), max(high, 0.0))
    return np.clip(thrusts + m_z * per_yaw, 0.0, TOP)


@pytest.mark.parametrize("frame", ["paper", "hexa_x", "octo_coax_x8"])
def test_allocation_meets_its_priorities_as_linear_programs_do(frame: str) -> None:
    vehicle = Vehicle.load(frame)
    n = vehicle.n_rotors
    p, w = ca.SX.sym("p", len(vehicle.p)), ca.SX.sym("w", 5)
    f = vehicle.casadi["allocation"]
    fn = ca.Function("a", [p, w], [allocate(f, p, w[0], w[1], w[2], w[3], TOP, w[4], n)])
    inverse = np.column_stack([np.array(f(e, vehicle.p)).ravel() for e in np.eye(4)])
    rng = np.random.default_rng(7)
    saturated = 0
    for _ in range(60):
        wrench = np.array([rng.uniform(0.0, 1.1 * n * TOP), *rng.normal(0.0, rng.choice([0.05, 1.0, 4.0]), 2),
                           rng.normal(0.0, rng.choice([0.01, 0.3, 2.0]))])  # fmt: skip
        yaw_limit = rng.uniform(0.05, 1.0)
        mine = np.array(fn(vehicle.p, [*wrench, yaw_limit])).ravel()
        theirs = _reference(inverse, wrench, yaw_limit)
        assert np.abs(mine - theirs).max() < 1e-7, (wrench, mine, theirs)
        assert mine.min() >= 0.0 and mine.max() <= TOP
        saturated += bool(np.any(np.isclose(mine, 0.0) | np.isclose(mine, TOP)))
    assert saturated >= 20  # the priorities were exercised, not only the plain inverse
