"""The paper's cascaded controller (section 3.1, eqs. 35-38), defined once as CasADi SX so that
the simulator, the generated C and users' SIL/HIL runs execute the same law."""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca

GAINS: list[tuple[str, str, str]] = [
    ("kp_h", "N/m", "altitude proportional gain (k_p of eq. 35)"),
    ("ki_h", "N/(m·s)", "altitude integral gain (printed as k_D in eq. 35, erratum 2)"),
    ("kd_h", "N·s/m", "altitude derivative gain (printed as k_I in eq. 35, erratum 2)"),
    ("integral_limit", "m·s", "anti-windup bound of the altitude error integral"),
    ("integral_band", "m", "anti-windup: the integral runs only while |altitude error| < this"),
    ("k_phi1", "1/s", "roll angle → rate gain (eq. 36)"),
    ("k_phi2", "N·m·s/rad", "roll rate → moment gain (eq. 36)"),
    ("k_theta1", "1/s", "pitch angle → rate gain (eq. 36)"),
    ("k_theta2", "N·m·s/rad", "pitch rate → moment gain (eq. 36)"),
    ("k_psi1", "1/s", "yaw angle → rate gain (eq. 36)"),
    ("k_psi2", "N·m·s/rad", "yaw rate → moment gain (eq. 36)"),
    ("rate_limit_rp", "rad/s", "largest commanded roll and pitch rate"),
    ("rate_limit_yaw", "rad/s", "largest commanded yaw rate"),
    ("yaw_moment_limit", "N·m", "largest yaw moment asked of the allocation"),
    ("thrust_max", "N", "one rotor's steady thrust at u = 1 (eq. 38)"),
    ("tilt_compensation", "1", "1 divides the collective thrust by cos φ·cos θ; 0 follows eq. 35 as printed"),
    ("period", "s", "controller sample period (zero-order hold)"),
]
CONTROLLER_STATES = [
    ("altitude_integral", "m·s", "integral of the altitude error"),
]
REFERENCES = [
    ("altitude_cmd", "m", "altitude command"),
    ("phi_cmd", "rad", "roll command"),
    ("theta_cmd", "rad", "pitch command (nose down positive)"),
    ("psi_cmd", "rad", "yaw command"),
]


def euler_zyx(q: ca.SX) -> tuple[ca.SX, ca.SX, ca.SX]:
    """φ, θ, ψ of R = Rz·Ry·Rx from a unit quaternion (qw, qx, qy, qz)."""
    w, x, y, z = q[0], q[1], q[2], q[3]
    phi = ca.atan2(2 * (y * z + w * x), 1 - 2 * (x * x + y * y))
    theta = ca.asin(ca.fmin(ca.fmax(2 * (w * y - x * z), -1), 1))
    psi = ca.atan2(2 * (x * y + w * z), 1 - 2 * (y * y + z * z))
    return phi, theta, psi


def wrap(angle: ca.SX) -> ca.SX:
    return ca.atan2(ca.sin(angle), ca.cos(angle))


@dataclass(frozen=True)
class ControllerParts:
    allocation: ca.Function  # (wrench, p) → rotor thrusts
    thrust_to_command: ca.Function  # (F, p) → u
    mass: ca.SX  # m and g as expressions of p
    gravity: ca.SX


def build_controller(parts: ControllerParts, p: ca.SX, n_rotors: int, state_names: list[str]) -> ca.Function:
    x = ca.SX.sym("x", len(state_names))
    xc = ca.SX.sym("xc", len(CONTROLLER_STATES))
    ref = ca.SX.sym("ref", len(REFERENCES))
    k = ca.SX.sym("k", len(GAINS))
    g = {name: k[i] for i, (name, _, _) in enumerate(GAINS)}
    s = {name: x[i] for i, name in enumerate(state_names)}
    q = ca.vertcat(s["qw"], s["qx"], s["qy"], s["qz"])
    phi, theta, psi = euler_zyx(q)

    # eq. 35 with erratum 2, and anti-windup: the integral is bounded and frozen while saturated
    error = ref[0] - s["z"]
    integral = xc[0]
    thrust = parts.mass * parts.gravity + g["kp_h"] * error - g["kd_h"] * s["vz"] + g["ki_h"] * integral
    tilt = ca.fmax(ca.cos(phi) * ca.cos(theta), 0.5)
    thrust = ca.if_else(g["tilt_compensation"] > 0.5, thrust / tilt, thrust)
    top = n_rotors * g["thrust_max"]
    collective = ca.fmin(ca.fmax(thrust, 0), top)
    saturated = ca.logic_or(thrust >= top, thrust <= 0)
    frozen = ca.logic_or(
        ca.logic_and(saturated, error * (thrust - collective) > 0), ca.fabs(error) >= g["integral_band"]
    )
    grow = ca.if_else(frozen, 0, error * g["period"])
    integral_next = ca.fmin(ca.fmax(integral + grow, -g["integral_limit"]), g["integral_limit"])

    # eq. 36: angle loops command body rates (limited), rate loops command moments
    def loop(err: ca.SX, rate: ca.SX, k1: ca.SX, k2: ca.SX, limit: ca.SX) -> ca.SX:
        return k2 * (ca.fmin(ca.fmax(k1 * err, -limit), limit) - rate)

    m_x = loop(ref[1] - phi, s["wx"], g["k_phi1"], g["k_phi2"], g["rate_limit_rp"])
    m_y = loop(ref[2] - theta, s["wy"], g["k_theta1"], g["k_theta2"], g["rate_limit_rp"])
    m_z = loop(wrap(ref[3] - psi), s["wz"], g["k_psi1"], g["k_psi2"], g["rate_limit_yaw"])

    # allocation (erratum 3: the inverse of the derived mixer); yaw gets only the headroom left
    base = parts.allocation(ca.vertcat(collective, m_x, m_y, 0), p)
    per_yaw = parts.allocation(ca.vertcat(0, 0, 0, 1), p)
    low, high = -g["yaw_moment_limit"], g["yaw_moment_limit"]
    for i in range(n_rotors):
        to_top = (g["thrust_max"] - base[i]) / per_yaw[i]
        to_zero = -base[i] / per_yaw[i]
        high = ca.fmin(high, ca.if_else(per_yaw[i] > 0, to_top, to_zero))
        low = ca.fmax(low, ca.if_else(per_yaw[i] > 0, to_zero, to_top))
    m_z = ca.fmin(ca.fmax(m_z, ca.fmin(low, 0)), ca.fmax(high, 0))
    thrusts = ca.fmin(ca.fmax(base + m_z * per_yaw, 0), g["thrust_max"])
    u = ca.fmin(ca.fmax(parts.thrust_to_command(thrusts, p), 0), 1)  # eq. 38
    return ca.Function(
        "controller", [x, xc, ref, p, k], [u, integral_next], ["x", "xc", "ref", "p", "k"], ["u", "xc_next"]
    )
