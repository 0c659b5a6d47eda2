"""The paper's cascaded controller (section 3.1, eqs. 35-38): altitude PID with anti-windup, angle → rate → moment
loops, the derived mixer inverted with priorities. Written once in CasADi so that the simulator, the generated C
and users' SIL/HIL loops run the same law."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from quadsym.runtime.control.law import ATTITUDE_COMMANDS, GainContext, Law, ModelView, clip, wrap
from quadsym.runtime.spec.quantities import (
    ATTITUDE_REFERENCES,
    NONNEGATIVE,
    POSITIVE,
    UNIT_INTERVAL,
    Entry,
    Table,
)

if TYPE_CHECKING:
    import casadi as ca

GAINS = Table(
    "k",
    "gain",
    'Gains and limits of the paper\'s controller (law = "paper")',
    (
        Entry("kp_h", "N/m", "altitude proportional gain (k_p of eq. 35)", NONNEGATIVE, "controller.kp_h"),
        Entry(
            "ki_h",
            "N/(m·s)",
            "altitude integral gain (printed as k_D in eq. 35, erratum 2)",
            NONNEGATIVE,
            "controller.ki_h",
        ),
        Entry(
            "kd_h",
            "N·s/m",
            "altitude derivative gain (printed as k_I in eq. 35, erratum 2)",
            NONNEGATIVE,
            "controller.kd_h",
        ),
        Entry(
            "integral_limit",
            "m·s",
            "anti-windup bound of the altitude error integral",
            POSITIVE,
            "controller.integral_limit",
        ),
        Entry(
            "integral_band",
            "m",
            "anti-windup: the integral runs only while |altitude error| < this",
            POSITIVE,
            "controller.integral_band",
        ),
        Entry("k_phi1", "1/s", "roll angle → rate gain (eq. 36)", POSITIVE, "controller.k_phi1"),
        Entry("k_phi2", "N·m·s/rad", "roll rate → moment gain (eq. 36)", POSITIVE, "controller.k_phi2"),
        Entry("k_theta1", "1/s", "pitch angle → rate gain (eq. 36)", POSITIVE, "controller.k_theta1"),
        Entry("k_theta2", "N·m·s/rad", "pitch rate → moment gain (eq. 36)", POSITIVE, "controller.k_theta2"),
        Entry("k_psi1", "1/s", "yaw angle → rate gain (eq. 36)", POSITIVE, "controller.k_psi1"),
        Entry("k_psi2", "N·m·s/rad", "yaw rate → moment gain (eq. 36)", POSITIVE, "controller.k_psi2"),
        Entry(
            "rate_limit_rp",
            "rad/s",
            "largest commanded roll and pitch rate",
            POSITIVE,
            "controller.rate_limit_rp",
            "deg/s",
        ),
        Entry("rate_limit_yaw", "rad/s", "largest commanded yaw rate", POSITIVE, "limits.yaw_rate_max", "deg/s"),
        Entry(
            "yaw_moment_limit",
            "N·m",
            "largest yaw moment asked of the allocation",
            POSITIVE,
            "controller.yaw_moment_limit",
        ),
        Entry("thrust_max", "N", "one rotor's steady thrust at u = 1 (eq. 38), from the model", POSITIVE),
        Entry(
            "tilt_compensation",
            "1",
            "1 divides the collective thrust by cos φ·cos θ; 0 follows eq. 35 as printed",
            UNIT_INTERVAL,
            "controller.tilt_compensation",
        ),
    ),
)

STATES = Table(
    "xc",
    "controller state",
    "States of the paper's controller",
    (Entry("altitude_integral", "m·s", "integral of the altitude error"),),
)

# The paper scenario's design (runtime/scenarios/paper.toml), as rules of the vehicle's own numbers.
ALTITUDE = (2.5, 0.9)  # rad/s, 1: natural frequency and damping of m·s² + kd·s + kp
ROLL_PITCH = (3.0, 1.0)  # rad/s, 1: of J·s² + k2·s + k2·k1, J about the centre of mass
YAW_RATE = 6.62  # 1/s: k_psi2 / J_zz (the paper's 6 N·m·s/rad over its 0.9066 kg·m²)
YAW_ANGLE = 1.5  # 1/s
INTEGRAL_SHARE = 1 / 35  # ki_h / kp_h
YAW_SHARE = 0.6  # yaw_moment_limit / (k_m/k_F · m·g): the paper's 1 N·m of its 1.65 N·m of drag torque at hover
AUTO_DEFAULTS = {
    "integral_limit": 20.0,
    "integral_band": 0.5,
    "rate_limit_rp": float(np.radians(180.0)),
    "rate_limit_yaw": float(np.radians(90.0)),  # the paper scenario's limits.yaw_rate_max
}


def auto_gains(ctx: GainContext) -> dict[str, float]:
    """Gains placed from a vehicle's parameters (mass, inertia, rotors) with the paper scenario's frequencies and
    damping, so that a vehicle of another size flies the paper scenario alike (`[controller] gains = "auto"`)."""
    v = ctx.parameters
    m, j = v["m"], ctx.central_inertia()
    wn, zeta = ALTITUDE
    out = dict(AUTO_DEFAULTS, kp_h=m * wn**2, kd_h=2 * zeta * wn * m)
    out["ki_h"] = INTEGRAL_SHARE * out["kp_h"]
    wn, zeta = ROLL_PITCH
    for axis, k in (("phi", 0), ("theta", 1)):
        out[f"k_{axis}2"] = 2 * zeta * wn * j[k, k]
        out[f"k_{axis}1"] = wn**2 * j[k, k] / out[f"k_{axis}2"]
    out |= {"k_psi2": YAW_RATE * (j[2, 2] + ctx.n_rotors * v["I_rot"]), "k_psi1": YAW_ANGLE}
    out["yaw_moment_limit"] = YAW_SHARE * v["k_m"] / v["k_F"] * m * v["g"]
    return out


def rules(ctx: GainContext) -> dict[str, float]:
    """The scenario's gains, the rest placed by auto_gains (where the scenario says "auto"), and the thrust at
    full command."""
    return auto_gains(ctx) | dict(ctx.settings) | {"thrust_max": ctx.thrust_max}


def build(view: ModelView) -> tuple[ca.SX, ca.SX]:
    import casadi as ca

    s, r, g = view.x, view.ref, view.k
    phi, theta, psi = view.attitude()

    # eq. 35 with erratum 2, and anti-windup: the integral is bounded and frozen while saturated
    error = r["altitude_cmd"] - s["z"]
    integral = view.xc["altitude_integral"]
    thrust = view.mass * view.gravity + g["kp_h"] * error - g["kd_h"] * s["vz"] + g["ki_h"] * integral
    tilt = ca.fmax(view.tilt(), 0.5)  # cos φ·cos θ
    thrust = ca.if_else(g["tilt_compensation"] > 0.5, thrust / tilt, thrust)
    top = view.n_rotors * g["thrust_max"]
    collective = clip(thrust, 0, top)
    saturated = ca.logic_or(thrust >= top, thrust <= 0)
    frozen = ca.logic_or(
        ca.logic_and(saturated, error * (thrust - collective) > 0), ca.fabs(error) >= g["integral_band"]
    )
    grow = ca.if_else(frozen, 0, error * view.dt)
    integral_next = clip(integral + grow, -g["integral_limit"], g["integral_limit"])

    # eq. 36: angle loops command body rates (limited), rate loops command moments
    def loop(err: ca.SX, rate: ca.SX, k1: ca.SX, k2: ca.SX, limit: ca.SX) -> ca.SX:
        return k2 * (clip(k1 * err, -limit, limit) - rate)

    m_x = loop(r["phi_cmd"] - phi, s["wx"], g["k_phi1"], g["k_phi2"], g["rate_limit_rp"])
    m_y = loop(r["theta_cmd"] - theta, s["wy"], g["k_theta1"], g["k_theta2"], g["rate_limit_rp"])
    m_z = loop(wrap(r["psi_cmd"] - psi), s["wz"], g["k_psi1"], g["k_psi2"], g["rate_limit_yaw"])

    # allocation (erratum 3: the derived mixer inverted) with roll and pitch first, then collective, then yaw
    thrusts = view.allocate(collective, m_x, m_y, m_z, g["thrust_max"], g["yaw_moment_limit"])
    return view.thrusts_to_commands(thrusts), integral_next  # eq. 38


LAW = Law(
    name="paper",
    title="the paper's cascaded controller (eqs. 35-38)",
    keys=tuple(e for e in GAINS.entries if e.source),
    gains=GAINS,
    references=ATTITUDE_REFERENCES,
    states=STATES,
    build=build,
    rules=rules,
    commands=ATTITUDE_COMMANDS,
    defaults={"tilt_compensation": 0.0},
    source=__file__,
)
