"""The SE(3) tracking controller of Lee, Leok and McClamroch (2010, "Geometric tracking control of a quadrotor UAV
on SE(3)"), in world ENU and body FLU: a desired force from the position and velocity errors with the path's
acceleration as feed-forward, the desired attitude from that force and the yaw command, the attitude error on
SO(3), and the desired body rate from the path's jerk. An integral of the position error (bounded) takes out
steady disturbances such as wind; the rigid body is taken about the centre of mass, the rotors' gyroscopic moment
left out."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from quadsym.runtime.control.law import POSITION_COMMANDS, GainContext, Law, ModelView, clip, normalized, reciprocal
from quadsym.runtime.spec.quantities import NONNEGATIVE, POSITION_REFERENCES, POSITIVE, Bounds, Entry, Table

if TYPE_CHECKING:
    import casadi as ca

_FRACTION = Bounds(0.0, 2.0, low_open=True)
KEYS = (
    Entry("position_frequency", "rad/s", "natural frequency of the position loop", POSITIVE,
          "controller.position_frequency"),
    Entry("position_damping", "1", "damping ratio of the position loop", _FRACTION, "controller.position_damping"),
    Entry("attitude_frequency", "rad/s", "natural frequency of the roll and pitch loops", POSITIVE,
          "controller.attitude_frequency"),
    Entry("yaw_frequency", "rad/s", "natural frequency of the yaw loop", POSITIVE, "controller.yaw_frequency"),
    Entry("attitude_damping", "1", "damping ratio of the attitude loops", _FRACTION, "controller.attitude_damping"),
    Entry("integral_share", "1/s", "integral gain over the position gain", NONNEGATIVE, "controller.integral_share"),
    Entry("integral_limit", "m·s", "bound of each position error integral", POSITIVE, "controller.integral_limit"),
    Entry("tilt_max", "rad", "largest tilt of the desired thrust axis", Bounds(0.0, 1.5, low_open=True),
          "controller.tilt_max", "deg"),
)  # fmt: skip
DEFAULTS = {
    "position_frequency": 1.5,
    "position_damping": 1.0,
    "attitude_frequency": 8.0,
    "yaw_frequency": 3.0,
    "attitude_damping": 0.9,
    "integral_share": 0.05,
    "integral_limit": 5.0,
    "tilt_max": float(np.radians(45.0)),
}
GAINS = Table(
    "k",
    "gain",
    'Gains of the geometric controller (law = "geometric")',
    (
        Entry("k_x", "N/m", "position gain", NONNEGATIVE),
        Entry("k_v", "N·s/m", "velocity gain", NONNEGATIVE),
        Entry("k_i", "N/(m·s)", "position error integral gain", NONNEGATIVE),
        Entry("integral_limit", "m·s", "bound of each position error integral", POSITIVE),
        Entry("k_R_x", "N·m/rad", "attitude gain about body x", NONNEGATIVE),
        Entry("k_R_y", "N·m/rad", "attitude gain about body y", NONNEGATIVE),
        Entry("k_R_z", "N·m/rad", "attitude gain about body z", NONNEGATIVE),
        Entry("k_W_x", "N·m·s/rad", "body rate gain about x", NONNEGATIVE),
        Entry("k_W_y", "N·m·s/rad", "body rate gain about y", NONNEGATIVE),
        Entry("k_W_z", "N·m·s/rad", "body rate gain about z", NONNEGATIVE),
        Entry("tilt_max", "rad", "largest tilt of the desired thrust axis", POSITIVE),
        Entry("yaw_moment_limit", "N·m", "largest yaw moment asked of the allocation", POSITIVE),
        Entry("thrust_max", "N", "one rotor's steady thrust at u = 1, from the model", POSITIVE),
    ),
)
STATES = Table(
    "xc",
    "controller state",
    "States of the geometric controller",
    tuple(Entry(f"integral_{a}", "m·s", f"integral of the position error, world {a}") for a in "xyz"),
)
YAW_SHARE = 0.6  # yaw_moment_limit / (k_m/k_F · m·g), as the paper law's rule


def rules(ctx: GainContext) -> dict[str, float]:
    """Gains from the vehicle's mass and central inertia for the keys' frequencies and damping."""
    s, v, j = ctx.settings, ctx.parameters, ctx.central_inertia()
    m, wp, zp = v["m"], s["position_frequency"], s["position_damping"]
    out = {"k_x": m * wp**2, "k_v": 2 * zp * wp * m, "integral_limit": s["integral_limit"], "tilt_max": s["tilt_max"]}
    out["k_i"] = s["integral_share"] * out["k_x"]
    za = s["attitude_damping"]
    yaw_inertia = j[2, 2] + ctx.n_rotors * v["I_rot"]
    for axis, inertia, w in (("x", j[0, 0], s["attitude_frequency"]), ("y", j[1, 1], s["attitude_frequency"]),
                             ("z", yaw_inertia, s["yaw_frequency"])):  # fmt: skip
        out[f"k_R_{axis}"] = inertia * w**2
        out[f"k_W_{axis}"] = 2 * za * w * inertia
    out["yaw_moment_limit"] = YAW_SHARE * v["k_m"] / v["k_F"] * m * v["g"]
    return out | {"thrust_max": ctx.thrust_max}


def _vee_error(rd: ca.SX, r: ca.SX) -> ca.SX:
    """e_R = ½·vee(R_dᵀ·R − Rᵀ·R_d)."""
    import casadi as ca

    e = 0.5 * (rd.T @ r - r.T @ rd)
    return ca.vertcat(e[2, 1], e[0, 2], e[1, 0])


def build(view: ModelView) -> tuple[ca.SX, ca.SX]:
    import casadi as ca

    s, r, g = view.x, view.ref, view.k
    m = view.mass
    pos = ca.vertcat(s["x"], s["y"], s["z"])
    vel = ca.vertcat(s["vx"], s["vy"], s["vz"])
    ref = {k: ca.vertcat(r[f"{k}x_cmd"], r[f"{k}y_cmd"], r[f"{k}z_cmd"]) for k in ("", "v", "a", "j")}
    integral = ca.vertcat(view.xc["integral_x"], view.xc["integral_y"], view.xc["integral_z"])
    e_x, e_v = pos - ref[""], vel - ref["v"]
    e3 = ca.vertcat(0, 0, 1)
    force = -g["k_x"] * e_x - g["k_v"] * e_v - g["k_i"] * integral + m * view.gravity * e3 + m * ref["a"]
    lift = ca.fmax(force[2], 0.1 * m * view.gravity)
    horizontal = ca.sqrt(force[0] ** 2 + force[1] ** 2 + 1e-12)
    scale = ca.fmin(1, lift * ca.tan(g["tilt_max"]) / horizontal)  # the tilt bound keeps the lift
    force = ca.vertcat(force[0] * scale, force[1] * scale, lift)
    inverse_force = reciprocal(ca.norm_2(force))
    b3 = force * inverse_force
    psi = r["psi_cmd"]
    b1c = ca.vertcat(ca.cos(psi), ca.sin(psi), 0)
    b2 = ca.cross(b3, b1c)
    b2 = normalized(b2)
    b1 = ca.cross(b2, b3)
    rd = ca.horzcat(b1, b2, b3)
    rot = view.rotation()
    thrust = ca.dot(force, rot @ e3)
    # the desired rate from the path's jerk: ḃ3 of the feed-forward force m·j
    dforce = m * ref["j"]
    db3 = (dforce - ca.dot(b3, dforce) * b3) * inverse_force
    omega_d = ca.vertcat(-ca.dot(db3, b2), ca.dot(db3, b1), r["psi_rate_cmd"] * b3[2])
    w = ca.vertcat(s["wx"], s["wy"], s["wz"])
    e_r = _vee_error(rd, rot)
    e_w = w - rot.T @ (rd @ omega_d)
    j = view.central_inertia()
    k_r = ca.vertcat(g["k_R_x"], g["k_R_y"], g["k_R_z"])
    k_w = ca.vertcat(g["k_W_x"], g["k_W_y"], g["k_W_z"])
    moment = -k_r * e_r - k_w * e_w + ca.cross(w, j @ w)
    thrusts = view.allocate(
        clip(thrust, 0, view.n_rotors * g["thrust_max"]), moment[0], moment[1], moment[2], g["thrust_max"],
        g["yaw_moment_limit"],
    )  # fmt: skip
    integral_next = clip(integral + e_x * view.dt, -g["integral_limit"], g["integral_limit"])
    return view.thrusts_to_commands(thrusts), integral_next


LAW = Law(
    name="geometric",
    title="the geometric SE(3) tracking controller (Lee, Leok and McClamroch 2010)",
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
