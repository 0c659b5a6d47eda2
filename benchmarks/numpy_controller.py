"""The paper's cascade as a Python user writes it for scipy: Python floats on one state, the mixer inverted once
with NumPy, the thrust → command map lambdified from SymPy, the allocation's priorities in a few vector lines. The
law is quadsym's paper law (runtime/control/paper.py, allocation.py); tests/test_benchmarks.py checks that it
gives the compiled controller's commands."""

from __future__ import annotations

import functools
import math
from collections.abc import Callable

import numpy as np
import sympy as sp

from quadsym.derive.mechanics.trim import thrust_to_command
from quadsym.derive.model import derive_model
from quadsym.runtime.spec.options import Variant
from quadsym.runtime.vehicle.vehicle import Vehicle

BIG = 1e30


@functools.cache
def _command_map(variant: Variant, p: tuple[float, ...]) -> Callable[[float], float]:
    """Eq. 38's u(F) at the parameters p, lambdified once per model and parameters (the derivation takes seconds)."""
    model = derive_model(None, variant)
    force, command = thrust_to_command(model)
    return sp.lambdify([force], command.subs(dict(zip(model.p.symbols, p, strict=True))), "math")


def _interval(t: list[float], d: list[float], top: float) -> tuple[float, float]:
    """[low, high] of k with 0 ≤ t + k·d ≤ top for every rotor that d moves."""
    low, high = -BIG, BIG
    for ti, di in zip(t, d):
        if abs(di) > 1e-12:
            a, b = -ti / di, (top - ti) / di
            low, high = max(low, min(a, b)), min(high, max(a, b))
    return low, high


class PaperController:
    """controller(x, xc, ref) → (u, xc_next) of the paper law, with the gains k of a plan (by name)."""

    def __init__(self, vehicle: Vehicle, names: list[str], k: np.ndarray, period: float) -> None:
        self.g = dict(zip(names, np.asarray(k, dtype=float).tolist(), strict=True))
        self.s = {n: i for i, n in enumerate(vehicle.states.names)}
        self.m, self.gravity, self.dt = vehicle.parameter("m"), vehicle.parameter("g"), period
        inverse = np.linalg.pinv(vehicle.allocation_mixer())  # thrusts per (F, M_x, M_y, M_z)
        self.per_collective, self.per_yaw = inverse[:, 0].tolist(), inverse[:, 3].tolist()
        self.per_moment = inverse[:, 1:3].tolist()
        self.shares = [max(c, 1e-12) for c in self.per_collective]
        self.command = _command_map(vehicle.manifest.variant, tuple(vehicle.p.tolist()))

    def attitude(self, x: list[float]) -> tuple[float, float, float]:
        s = self.s
        w, a, b, c = (x[s[n]] for n in ("qw", "qx", "qy", "qz"))
        phi = math.atan2(2 * (w * a + b * c), 1 - 2 * (a * a + b * b))
        theta = math.asin(min(max(2 * (w * b - c * a), -1.0), 1.0))
        psi = math.atan2(2 * (w * c + a * b), 1 - 2 * (b * b + c * c))
        return phi, theta, psi

    def allocate(self, collective: float, m_x: float, m_y: float, m_z: float) -> list[float]:
        g, top = self.g, self.g["thrust_max"]
        per_collective, per_yaw = self.per_collective, self.per_yaw
        moments = [a * m_x + b * m_y for a, b in self.per_moment]
        shares = self.shares
        rho = [m / c for m, c in zip(moments, shares)]
        lowest = min(rho)
        scale = min([1.0] + [top / c / (r - lowest) for r, c in zip(rho, shares, strict=True) if r - lowest > 1e-12])
        thrusts = [collective * c + scale * m for c, m in zip(per_collective, moments)]
        low, high = _interval(thrusts, per_collective, top)
        shift = min(max(0.0, low), high)
        thrusts = [t + shift * c for t, c in zip(thrusts, per_collective)]
        low, high = _interval(thrusts, per_yaw, top)
        limit = g["yaw_moment_limit"]
        m_z = min(max(min(max(m_z, -limit), limit), min(low, 0.0)), max(high, 0.0))
        return [min(max(t + m_z * y, 0.0), top) for t, y in zip(thrusts, per_yaw)]

    def __call__(self, state: np.ndarray, xc: np.ndarray, ref: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        g, s, x, xc, ref = self.g, self.s, state.tolist(), xc.tolist(), ref.tolist()  # floats: cheaper than NumPy's
        phi, theta, psi = self.attitude(x)
        error = ref[0] - x[s["z"]]  # eq. 35, erratum 2, anti-windup
        thrust = self.m * self.gravity + g["kp_h"] * error - g["kd_h"] * x[s["vz"]] + g["ki_h"] * xc[0]
        if g["tilt_compensation"] > 0.5:
            qx, qy = x[s["qx"]], x[s["qy"]]
            thrust /= max(1 - 2 * (qx * qx + qy * qy), 0.5)
        top = len(self.per_yaw) * g["thrust_max"]
        collective = min(max(thrust, 0.0), top)
        saturated = thrust >= top or thrust <= 0
        frozen = (saturated and error * (thrust - collective) > 0) or abs(error) >= g["integral_band"]
        integral = min(max(xc[0] + (0.0 if frozen else error * self.dt), -g["integral_limit"]), g["integral_limit"])

        def loop(err: float, rate: float, k1: float, k2: float, limit: float) -> float:  # eq. 36
            return k2 * (min(max(k1 * err, -limit), limit) - rate)

        yaw_error = ref[3] - psi
        yaw_error -= 2 * math.pi * math.floor((yaw_error + math.pi) / (2 * math.pi))
        m_x = loop(ref[1] - phi, x[s["wx"]], g["k_phi1"], g["k_phi2"], g["rate_limit_rp"])
        m_y = loop(ref[2] - theta, x[s["wy"]], g["k_theta1"], g["k_theta2"], g["rate_limit_rp"])
        m_z = loop(yaw_error, x[s["wz"]], g["k_psi1"], g["k_psi2"], g["rate_limit_yaw"])
        u = [min(max(self.command(max(t, 0.0)), 0.0), 1.0) for t in self.allocate(collective, m_x, m_y, m_z)]
        return np.array(u), np.array([integral])  # eq. 38
