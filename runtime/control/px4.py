"""PX4's multicopter cascade (PX4-Autopilot main, 02e73e3, 2026-03: mc_pos_control's PositionControl and
ControlMath, mc_att_control's AttitudeControl, the rate_control library and mc_rate_control), one loop per period:

position P → velocity PID on the measured acceleration, with acceleration feed-forward and anti-windup →
thrust vector (tilt limit, vertical priority with a horizontal margin) → attitude setpoint from body z and yaw →
quaternion attitude P with the yaw weighted down (MC_YAW_WEIGHT) → body rate PID (derivative on the measured
rate, integrator reduced for large errors and frozen towards an axis the rotors cannot give) → normalised thrust
and torques → rotor thrusts.

PX4 works in NED and FRD; this law is the same equations in quadsym's ENU and FLU (up is +z, the yaw command
counter-clockwise). The normalised torque is scaled as PX4's allocator normalises its mix matrix: roll and pitch
so that the rotors' share of a unit torque has the RMS of ½ per active rotor, yaw so that its largest share is 1;
a normalised thrust T gives each rotor T·thrust_max. docs/control.md lists what it leaves out."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from quadsym.runtime.control.law import POSITION_COMMANDS, GainContext, Law, ModelView, clip, normalized, reciprocal
from quadsym.runtime.spec.quantities import NONNEGATIVE, POSITION_REFERENCES, POSITIVE, Bounds, Entry, Table

if TYPE_CHECKING:
    import casadi as ca

G = 9.80665  # m/s², CONSTANTS_ONE_G
FLT_EPSILON = 1.1920929e-07  # <float.h>'s, as PX4 compares in single precision
SHARE = Bounds(0.0, 1.0)
_RATE = "rad/s per rad"
_NORM = "torque per rad/s"

# (name, unit, meaning, bounds, PX4's default in its file unit, file unit)
PARAMETERS = (
    ("MPC_XY_P", "1/s", "horizontal position P", NONNEGATIVE, 0.95, ""),
    ("MPC_Z_P", "1/s", "vertical position P", NONNEGATIVE, 1.0, ""),
    ("MPC_XY_VEL_P_ACC", "1/s", "horizontal velocity P (m/s² per m/s)", POSITIVE, 1.8, ""),
    ("MPC_XY_VEL_I_ACC", "1/s²", "horizontal velocity I (m/s² per m)", NONNEGATIVE, 0.4, ""),
    ("MPC_XY_VEL_D_ACC", "1", "horizontal velocity D on the measured acceleration", NONNEGATIVE, 0.2, ""),
    ("MPC_Z_VEL_P_ACC", "1/s", "vertical velocity P", NONNEGATIVE, 4.0, ""),
    ("MPC_Z_VEL_I_ACC", "1/s²", "vertical velocity I", NONNEGATIVE, 2.0, ""),
    ("MPC_Z_VEL_D_ACC", "1", "vertical velocity D", NONNEGATIVE, 0.0, ""),
    ("MPC_XY_VEL_MAX", "m/s", "horizontal velocity setpoint limit", POSITIVE, 12.0, ""),
    ("MPC_Z_VEL_MAX_UP", "m/s", "ascent velocity limit", POSITIVE, 3.0, ""),
    ("MPC_Z_VEL_MAX_DN", "m/s", "descent velocity limit", POSITIVE, 1.5, ""),
    ("MPC_TILTMAX_AIR", "rad", "tilt limit in flight", Bounds(0.0, math.radians(89.0), low_open=True), 45.0, "deg"),
    ("MPC_THR_MIN", "1", "least collective thrust in flight (normalised)", SHARE, 0.12, ""),
    ("MPC_THR_MAX", "1", "largest collective thrust (normalised)", SHARE, 1.0, ""),
    ("MPC_THR_XY_MARG", "1", "horizontal thrust kept when the vertical saturates", Bounds(0.0, 0.5), 0.3, ""),
    ("MPC_VELD_LP", "Hz", "cut-off of the velocity derivative's low-pass", POSITIVE, 5.0, ""),
    ("MC_ROLL_P", _RATE, "roll attitude P", NONNEGATIVE, 4.0, ""),
    ("MC_PITCH_P", _RATE, "pitch attitude P", NONNEGATIVE, 4.0, ""),
    ("MC_YAW_P", _RATE, "yaw attitude P (divided by MC_YAW_WEIGHT inside)", NONNEGATIVE, 2.8, ""),
    ("MC_YAW_WEIGHT", "1", "yaw's weight in the attitude error", SHARE, 0.4, ""),
    ("MC_ROLLRATE_MAX", "rad/s", "roll rate setpoint limit", POSITIVE, 220.0, "deg/s"),
    ("MC_PITCHRATE_MAX", "rad/s", "pitch rate setpoint limit", POSITIVE, 220.0, "deg/s"),
    ("MC_YAWRATE_MAX", "rad/s", "yaw rate setpoint limit", POSITIVE, 200.0, "deg/s"),
    ("MC_ROLLRATE_P", _NORM, "roll rate P", NONNEGATIVE, 0.15, ""),
    ("MC_ROLLRATE_I", "torque per rad", "roll rate I", NONNEGATIVE, 0.2, ""),
    ("MC_ROLLRATE_D", "torque per rad/s²", "roll rate D", NONNEGATIVE, 0.003, ""),
    ("MC_ROLLRATE_FF", _NORM, "roll rate feed-forward", NONNEGATIVE, 0.0, ""),
    ("MC_ROLLRATE_K", "1", "roll rate gain factor (multiplies P, I and D)", NONNEGATIVE, 1.0, ""),
    ("MC_PITCHRATE_P", _NORM, "pitch rate P", NONNEGATIVE, 0.15, ""),
    ("MC_PITCHRATE_I", "torque per rad", "pitch rate I", NONNEGATIVE, 0.2, ""),
    ("MC_PITCHRATE_D", "torque per rad/s²", "pitch rate D", NONNEGATIVE, 0.003, ""),
    ("MC_PITCHRATE_FF", _NORM, "pitch rate feed-forward", NONNEGATIVE, 0.0, ""),
    ("MC_PITCHRATE_K", "1", "pitch rate gain factor", NONNEGATIVE, 1.0, ""),
    ("MC_YAWRATE_P", _NORM, "yaw rate P", NONNEGATIVE, 0.2, ""),
    ("MC_YAWRATE_I", "torque per rad", "yaw rate I", NONNEGATIVE, 0.1, ""),
    ("MC_YAWRATE_D", "torque per rad/s²", "yaw rate D", NONNEGATIVE, 0.0, ""),
    ("MC_YAWRATE_FF", _NORM, "yaw rate feed-forward", NONNEGATIVE, 0.0, ""),
    ("MC_YAWRATE_K", "1", "yaw rate gain factor", NONNEGATIVE, 1.0, ""),
    ("MC_RR_INT_LIM", "1", "roll rate integrator limit", NONNEGATIVE, 0.3, ""),
    ("MC_PR_INT_LIM", "1", "pitch rate integrator limit", NONNEGATIVE, 0.3, ""),
    ("MC_YR_INT_LIM", "1", "yaw rate integrator limit", NONNEGATIVE, 0.3, ""),
    ("MC_YAW_TQ_CUTOFF", "Hz", "cut-off of the yaw torque low-pass (0: off)", NONNEGATIVE, 2.0, ""),
    ("IMU_DGYRO_CUTOFF", "Hz", "cut-off of the angular acceleration's low-pass", POSITIVE, 20.0, ""),
)  # fmt: skip
KEYS = tuple(Entry(n, unit, meaning, b, f"controller.{n}", fu) for n, unit, meaning, b, _, fu in PARAMETERS)
DEFAULTS = {n: math.radians(v) if fu.startswith("deg") else v for n, _, _, _, v, fu in PARAMETERS}
GAINS = Table(
    "k",
    "gain",
    'Gains and limits of the PX4 cascade (law = "px4"), by PX4\'s parameter names',
    (
        *(Entry(n, unit, meaning, b) for n, unit, meaning, b, _, _ in PARAMETERS),
        Entry("MPC_THR_HOVER", "1", "hover thrust, normalised: from the frame's hover trim", Bounds(0.1, 0.9)),
        Entry("thrust_max", "N", "one rotor's steady thrust at u = 1, from the model", POSITIVE),
    ),
)
STATES = Table(
    "xc",
    "controller state",
    "States of the PX4 cascade",
    (
        *(Entry(f"vel_int_{a}", "m/s²", f"velocity error integral, world {a}") for a in "xyz"),
        *(Entry(f"vel_dot_{a}", "m/s²", f"low-passed velocity derivative, world {a}") for a in "xyz"),
        *(Entry(f"vel_prev_{a}", "m/s", f"last period's velocity, world {a}") for a in "xyz"),
        *(Entry(f"rate_int_{a}", "1", f"rate error integral (normalised torque), body {a}") for a in "xyz"),
        *(Entry(f"rate_dot_{a}", "rad/s²", f"low-passed angular acceleration, body {a}") for a in "xyz"),
        *(Entry(f"rate_prev_{a}", "rad/s", f"last period's body rate, {a}") for a in "xyz"),
        Entry("yaw_torque", "1", "low-passed yaw torque (normalised)"),
    ),
)


def rules(ctx: GainContext) -> dict[str, float]:
    """PX4's parameters as the scenario sets them (its defaults otherwise); the hover thrust from the trim: the
    collective that holds m·g, over the rotors' full thrust."""
    v = ctx.parameters
    hover = v["m"] * v["g"] / (ctx.n_rotors * ctx.thrust_max)
    return dict(ctx.settings) | {"MPC_THR_HOVER": min(max(hover, 0.1), 0.9), "thrust_max": ctx.thrust_max}


def _vec(d: dict[str, ca.SX], stem: str) -> ca.SX:
    import casadi as ca

    return ca.vertcat(*(d[f"{stem}{a}"] for a in "xyz"))


def _low_pass(state: ca.SX, value: ca.SX, cutoff: ca.SX, dt: ca.SX) -> ca.SX:
    """AlphaFilter: y + α·(u − y), α = dt / (dt + 1/(2π·f_c)); a cut-off of 0 passes the value through."""
    import casadi as ca

    alpha = ca.if_else(cutoff > 0, dt / (dt + 1 / (2 * math.pi * ca.fmax(cutoff, 1e-9))), 1)
    return state + alpha * (value - state)


def _constrain_xy(v0: ca.SX, v1: ca.SX, top: ca.SX) -> ca.SX:
    """ControlMath::constrainXY: v0 + v1 within |·| ≤ top, keeping v0 (the position P part) first. Its tests of
    lengths are tests of squared lengths here, so that only the normalisations take a square root."""
    import casadi as ca

    eps = 1e-9
    s0 = ca.sumsqr(v0) + eps
    v0_top = v0 * (reciprocal(ca.sqrt(s0)) * top)
    u1 = v1 * reciprocal(ca.sqrt(ca.sumsqr(v1) + eps))
    m = ca.dot(u1, v0)
    c = ca.dot(v0, v0) - top**2
    s = -m + ca.sqrt(ca.fmax(m * m - c, 0))
    return ca.if_else(
        ca.sumsqr(v0 + v1) <= top**2,
        v0 + v1,
        ca.if_else(
            s0 >= top**2,
            v0_top,
            ca.if_else(ca.sumsqr(v1 - v0) < 1e-6, v0_top, ca.if_else(s0 < 1e-6, u1 * top, v0 + s * u1)),
        ),
    )


def position_control(view: ModelView, vel_dot: ca.SX) -> tuple[ca.SX, ca.SX, ca.SX]:
    """PositionControl::_positionControl, _velocityControl and _accelerationControl: the normalised thrust vector
    (world, up), the wanted acceleration and the velocity integral's next value."""
    import casadi as ca

    s, r, k, dt = view.x, view.ref, view.k, view.dt
    pos, vel = ca.vertcat(s["x"], s["y"], s["z"]), ca.vertcat(s["vx"], s["vy"], s["vz"])
    ref = {d: ca.vertcat(r[f"{d}x_cmd"], r[f"{d}y_cmd"], r[f"{d}z_cmd"]) for d in ("", "v", "a")}
    kp = ca.vertcat(k["MPC_XY_P"], k["MPC_XY_P"], k["MPC_Z_P"])
    kv = ca.vertcat(k["MPC_XY_VEL_P_ACC"], k["MPC_XY_VEL_P_ACC"], k["MPC_Z_VEL_P_ACC"])
    ki = ca.vertcat(k["MPC_XY_VEL_I_ACC"], k["MPC_XY_VEL_I_ACC"], k["MPC_Z_VEL_I_ACC"])
    kd = ca.vertcat(k["MPC_XY_VEL_D_ACC"], k["MPC_XY_VEL_D_ACC"], k["MPC_Z_VEL_D_ACC"])
    hover, t_min, t_max = k["MPC_THR_HOVER"], k["MPC_THR_MIN"], k["MPC_THR_MAX"]
    # _positionControl: P plus the velocity feed-forward, then the velocity limits
    vp = (ref[""] - pos) * kp
    vxy = _constrain_xy(vp[:2], ref["v"][:2], k["MPC_XY_VEL_MAX"])
    vz = clip(ref["v"][2] + vp[2], -k["MPC_Z_VEL_MAX_DN"], k["MPC_Z_VEL_MAX_UP"])
    vel_sp = ca.vertcat(vxy, vz)
    # _velocityControl: the old integral (its vertical part bounded by g first) is used this period
    vel_int = _vec(view.xc, "vel_int_")
    vel_int = ca.vertcat(vel_int[0], vel_int[1], clip(vel_int[2], -G, G))
    error = vel_sp - vel
    acc = ref["a"] + error * kv + vel_int - vel_dot * kd
    # _accelerationControl: body z from (a_x, a_y, g), the tilt limit, the vertical thrust linear in a_z
    length = ca.norm_2(ca.vertcat(acc[0], acc[1], G))
    inverse = reciprocal(length)
    body_z = ca.vertcat(acc[0], acc[1], G) * inverse
    cos_max, sin_max = ca.cos(k["MPC_TILTMAX_AIR"]), ca.sin(k["MPC_TILTMAX_AIR"])
    horizontal = ca.sqrt(acc[0] ** 2 + acc[1] ** 2 + 1e-12)  # |a_xy|; the tilt limit keeps its direction
    within = body_z[2] >= cos_max
    body_z = ca.if_else(within, body_z, ca.vertcat(acc[:2] * (sin_max * reciprocal(horizontal)), cos_max))
    collective = ca.fmax((hover + acc[2] * hover / G) * ca.if_else(within, length / G, 1 / cos_max), t_min)
    thrust = body_z * collective
    # vertical anti-windup: no integration further into a thrust limit
    stuck = ca.logic_or(
        ca.logic_and(thrust[2] <= t_min, error[2] <= 0), ca.logic_and(thrust[2] >= t_max, error[2] >= 0)
    )
    error = ca.vertcat(error[0], error[1], ca.if_else(stuck, 0, error[2]))
    # saturation: vertical first, a horizontal margin kept
    xy = collective * ca.if_else(within, horizontal * inverse, sin_max)  # |thrust_xy|, from body z's
    kept = ca.fmin(xy, k["MPC_THR_XY_MARG"])
    tz = ca.fmin(thrust[2], ca.sqrt(ca.fmax(t_max**2 - kept**2, 0)))
    xy_max = ca.sqrt(ca.fmax(t_max**2 - tz**2, 0))
    scale = ca.if_else(xy > xy_max, xy_max * reciprocal(xy), 1)
    thrust = ca.vertcat(thrust[0] * scale, thrust[1] * scale, tz)
    # horizontal tracking anti-windup (Rundqwist 1990), only when less is produced than asked
    produced = thrust[:2] * (G / hover)
    shortfall = ca.sumsqr(acc[:2]) > ca.sumsqr(produced)
    arw = ca.if_else(shortfall, 2 / k["MPC_XY_VEL_P_ACC"], 0) * (acc[:2] - produced)
    error = ca.vertcat(error[:2] - arw, error[2])
    return thrust, acc, vel_int + error * ki * dt


def _qmul(p: ca.SX, q: ca.SX) -> ca.SX:
    import casadi as ca

    return ca.vertcat(p[0] * q[0] - ca.dot(p[1:], q[1:]), p[0] * q[1:] + q[0] * p[1:] + ca.cross(p[1:], q[1:]))


def _qconj(q: ca.SX) -> ca.SX:
    import casadi as ca

    return ca.vertcat(q[0], -q[1:])


def _dcm_x(q: ca.SX) -> ca.SX:
    """Body x in the world of the unit quaternion q: R(q)'s first column."""
    import casadi as ca

    w, x, y, z = q[0], q[1], q[2], q[3]
    return ca.vertcat(w * w + x * x - y * y - z * z, 2 * (x * y + w * z), 2 * (x * z - w * y))


def _dcm_z(q: ca.SX) -> ca.SX:
    """Body z in the world of the unit quaternion q: R(q)'s third column (Quatf::dcm_z)."""
    import casadi as ca

    w, x, y, z = q[0], q[1], q[2], q[3]
    return ca.vertcat(2 * (x * z + w * y), 2 * (y * z - w * x), w * w - x * x - y * y + z * z)


def attitude_control(view: ModelView, thrust: ca.SX) -> ca.SX:
    """ControlMath::bodyzToAttitude and AttitudeControl::update: the body rate setpoint (FLU)."""
    import casadi as ca

    s, r, k = view.x, view.ref, view.k
    q = normalized(ca.vertcat(s["qw"], s["qx"], s["qy"], s["qz"]))
    # bodyzToAttitude: body z along the thrust, body x from the yaw setpoint's y_C
    z_d = normalized(thrust)
    psi = r["psi_cmd"]
    x_d = normalized(ca.cross(ca.vertcat(-ca.sin(psi), ca.cos(psi), 0), z_d))
    # reduced attitude: the shortest rotation from the current thrust axis to the wanted one, then q;
    # |(1 + e·z, e × z)|² = 2·(1 + e·z) for unit e and z
    e_z = _dcm_z(q)
    cos_tilt = ca.dot(e_z, z_d)
    tilt = ca.vertcat(1 + cos_tilt, ca.cross(e_z, z_d)) * reciprocal(ca.sqrt(2 * (1 + cos_tilt)))
    q_red = _qmul(tilt, q)
    # the yaw left between the reduced and the wanted attitude, weighted by MC_YAW_WEIGHT
    x_red = _dcm_x(q_red)
    yaw = ca.atan2(ca.dot(ca.cross(x_red, x_d), z_d), ca.dot(x_red, x_d))
    w = k["MC_YAW_WEIGHT"]
    q_d = _qmul(q_red, ca.vertcat(ca.cos(w * yaw / 2), 0, 0, ca.sin(w * yaw / 2)))
    q_e = _qmul(_qconj(q), q_d)
    e_q = 2 * ca.if_else(q_e[0] < 0, -1, 1) * q_e[1:]
    yaw_gain = ca.if_else(w > 1e-4, k["MC_YAW_P"] / ca.fmax(w, 1e-4), k["MC_YAW_P"])
    rate = e_q * ca.vertcat(k["MC_ROLL_P"], k["MC_PITCH_P"], yaw_gain)
    rate = rate + _dcm_z(_qconj(q)) * r["psi_rate_cmd"]  # the world's z in the body: R(q)ᵀ's third column
    top = ca.vertcat(k["MC_ROLLRATE_MAX"], k["MC_PITCHRATE_MAX"], k["MC_YAWRATE_MAX"])
    return clip(rate, -top, top)


def torque_scale(view: ModelView) -> ca.SX:
    """N·m per unit of normalised torque about body x, y, z, as PX4 normalises its mix matrix."""
    import casadi as ca

    out = []
    for axis in range(3):
        wrench = ca.DM.zeros(4)
        wrench[1 + axis] = 1
        share = view.functions["allocation"](wrench, view.p_vector)  # rotor thrust (N) per N·m
        largest = ca.mmax(ca.fabs(share))
        if axis < 2:
            active = sum(ca.if_else(ca.fabs(share[i]) > 1e-3 * largest, 1, 0) for i in range(view.n_rotors))
            norm = ca.sqrt(ca.sumsqr(share) / (active / 2))
        else:
            norm = largest
        out.append(view.k["thrust_max"] / norm)
    return ca.vertcat(*out)


def rate_control(view: ModelView, rate_sp: ca.SX, rate_dot: ca.SX) -> tuple[ca.SX, ca.SX]:
    """RateControl::update before the integrator: the normalised torque and the rate error."""
    k = view.k
    rate = _vec(view.x, "w")
    gain = {t: _axes(k, t) for t in ("P", "I", "D", "K", "FF")}
    error = rate_sp - rate
    torque = gain["K"] * (gain["P"] * error - gain["D"] * rate_dot) + _vec(view.xc, "rate_int_") + gain["FF"] * rate_sp
    return torque, error


def _axes(k: dict[str, ca.SX], term: str) -> ca.SX:
    import casadi as ca

    return ca.vertcat(*(k[f"MC_{a}RATE_{term}"] for a in ("ROLL", "PITCH", "YAW")))


def rate_integral(view: ModelView, error: ca.SX, unallocated: ca.SX, scale: ca.SX) -> ca.SX:
    """RateControl::updateIntegral: frozen towards a saturated axis, reduced for large errors, bounded. Saturated
    as mc_rate_control reads ControlAllocator's status: the torque not achieved (the normalised unallocated torque's
    squared norm 1e-6 or more), and an axis's share of it beyond FLT_EPSILON."""
    import casadi as ca

    k = view.k
    share = unallocated / scale  # normalised, as the allocator reports it
    towards = ca.if_else(share < -FLT_EPSILON, ca.fmax(error, 0), error)
    frozen = ca.if_else(share > FLT_EPSILON, ca.fmin(error, 0), towards)
    error = ca.if_else(ca.sumsqr(share) >= 1e-6, frozen, error)
    factor = ca.fmax(0, 1 - (error / math.radians(400.0)) ** 2)
    limit = ca.vertcat(k["MC_RR_INT_LIM"], k["MC_PR_INT_LIM"], k["MC_YR_INT_LIM"])
    gain = _axes(k, "K") * _axes(k, "I")
    return clip(_vec(view.xc, "rate_int_") + factor * gain * error * view.dt, -limit, limit)


def build(view: ModelView) -> tuple[ca.SX, ca.SX]:
    import casadi as ca

    s, xc, k, dt = view.x, view.xc, view.k, view.dt
    vel, rate = ca.vertcat(s["vx"], s["vy"], s["vz"]), _vec(s, "w")
    vel_dot = _low_pass(_vec(xc, "vel_dot_"), (vel - _vec(xc, "vel_prev_")) / dt, k["MPC_VELD_LP"], dt)
    rate_dot = _low_pass(_vec(xc, "rate_dot_"), (rate - _vec(xc, "rate_prev_")) / dt, k["IMU_DGYRO_CUTOFF"], dt)
    thrust, _, vel_int = position_control(view, vel_dot)
    rate_sp = attitude_control(view, thrust)
    torque, error = rate_control(view, rate_sp, rate_dot)
    yaw = _low_pass(xc["yaw_torque"], torque[2], k["MC_YAW_TQ_CUTOFF"], dt)
    scale = torque_scale(view)
    moment = ca.vertcat(torque[0], torque[1], yaw) * scale
    top = k["thrust_max"]
    collective = ca.norm_2(thrust) * view.n_rotors * top
    thrusts = view.allocate(collective, moment[0], moment[1], moment[2], top, scale[2])
    per_square = view.functions["mixer"](view.p_vector)[0]  # wrench per Ω², the moments its last three rows
    achieved = per_square[-3:, :] @ thrusts / view.p["k_F"]
    rate_int = rate_integral(view, error, moment - achieved, scale)
    xc_next = ca.vertcat(vel_int, vel_dot, vel, rate_int, rate_dot, rate, yaw)
    return view.thrusts_to_commands(thrusts), xc_next


LAW = Law(
    name="px4",
    title="PX4's multicopter cascade (position, velocity, attitude and rate loops)",
    keys=KEYS,
    gains=GAINS,
    references=POSITION_REFERENCES,
    states=STATES,
    build=build,
    rules=rules,
    commands=POSITION_COMMANDS,
    defaults=DEFAULTS,
    source=__file__,
    auto=False,
)
