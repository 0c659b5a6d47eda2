"""LQR about the hover trim, from the derived model's exact Jacobians, with integral action on position and yaw.

Design (when the flight is planned): the model linearised at hover (jac_x, jac_u), written in reduced coordinates
(position, velocity, attitude as twice the quaternion's vector part, body rates, the rotors' speeds, currents and
ESC voltages; the quaternion's scalar part and the battery's states left out), discretised with the commands held
over the controller period (zero-order hold), the integrators of the position and yaw errors appended as the loop
runs them (forward Euler), and the discrete Riccati equation solved with Bryson's rule weights: each coordinate's
weight 1/(its largest wanted deviation)², each command's 1/(its largest wanted change)².

Law: u = u* − K·δ, δ the deviation in those coordinates, position and velocity errors and the attitude error taken
in the commanded heading's frame (the dynamics do not depend on yaw), clipped to [0, 1]."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from quadsym.runtime.control.law import POSITION_COMMANDS, GainContext, Law, ModelView, clip, tree_sum
from quadsym.runtime.spec.quantities import POSITION_REFERENCES, POSITIVE, Entry, Layout, Table

if TYPE_CHECKING:
    import casadi as ca

RIGID = ("x", "y", "z", "vx", "vy", "vz", "ax", "ay", "az", "wx", "wy", "wz")  # ax..az: attitude, 2·(qx, qy, qz)
ROTOR = ("omega", "i", "U")
ROTOR_UNITS = {"omega": "rad/s", "i": "A", "U": "V"}
INTEGRALS = ("int_x", "int_y", "int_z", "int_psi")
KEYS = (
    Entry("max_position", "m", "largest wanted position error (Bryson's rule)", POSITIVE, "controller.max_position"),
    Entry("max_velocity", "m/s", "largest wanted velocity error", POSITIVE, "controller.max_velocity"),
    Entry("max_angle", "rad", "largest wanted attitude error", POSITIVE, "controller.max_angle", "deg"),
    Entry("max_rate", "rad/s", "largest wanted body rate", POSITIVE, "controller.max_rate", "deg/s"),
    Entry("max_rotor", "1", "largest wanted rotor state deviation, a share of its hover value", POSITIVE,
          "controller.max_rotor"),
    Entry("max_integral", "m·s", "largest wanted position error integral", POSITIVE, "controller.max_integral"),
    Entry("max_yaw_integral", "rad·s", "largest wanted yaw error integral", POSITIVE, "controller.max_yaw_integral"),
    Entry("max_command", "1", "largest wanted ESC command change", POSITIVE, "controller.max_command"),
    Entry("integral_limit", "m·s", "bound of each error integral in the loop", POSITIVE, "controller.integral_limit"),
    Entry("integral_band", "m", "the position error integrated at most this much (anti-windup)", POSITIVE,
          "controller.integral_band"),
    Entry("yaw_band", "rad", "the yaw error integrated at most this much (anti-windup)", POSITIVE,
          "controller.yaw_band", "deg"),
)  # fmt: skip
DEFAULTS = {
    "max_position": 0.3,
    "max_velocity": 1.0,
    "max_angle": float(np.radians(10.0)),
    "max_rate": float(np.radians(60.0)),
    "max_rotor": 0.5,
    "max_integral": 0.5,
    "max_yaw_integral": 0.5,
    "max_command": 0.1,
    "integral_limit": 5.0,
    "integral_band": 0.2,
    "yaw_band": float(np.radians(5.0)),
}


def families(names: Iterable[str]) -> tuple[str, ...]:
    """The rotor families among a state vector's names: speed, current and voltage, or a first-order rotor's
    speed alone."""
    present = set(names)
    return tuple(f for f in ROTOR if f"{f}_1" in present)


def coordinates(n_rotors: int, rotor: tuple[str, ...] = ROTOR) -> list[str]:
    """The reduced coordinates' names, then the integrators'."""
    return [*RIGID, *(f"{s}_{i}" for s in rotor for i in range(1, n_rotors + 1)), *INTEGRALS]


def gain_table(layout: Layout) -> Table:
    n = layout.n_rotors
    rotor = ROTOR if layout.bldc else ("omega",)
    entries = [
        Entry(f"K_{i}_{c}", "1/(unit)", f"feedback of coordinate {c} on ESC {i}")
        for i in range(1, n + 1)
        for c in coordinates(n, rotor)
    ]
    entries += [Entry(f"esc0_{i}", "1", f"ESC {i} command at the trim") for i in range(1, n + 1)]
    entries += [Entry(f"{s}0_{i}", ROTOR_UNITS[s], f"rotor {i} {s} at the trim") for s in rotor
                for i in range(1, n + 1)]  # fmt: skip
    entries.append(Entry("integral_limit", "m·s", "bound of each error integral", POSITIVE))
    entries.append(Entry("integral_band", "m", "largest position error integrated", POSITIVE))
    entries.append(Entry("yaw_band", "rad", "largest yaw error integrated", POSITIVE))
    return Table("k", "gain", 'Gains of the LQR law (law = "lqr"): K row-major, then the trim', tuple(entries))


STATES = Table(
    "xc",
    "controller state",
    "States of the LQR law",
    (
        *(Entry(f"int_{a}", "m·s", f"integral of the position error, heading frame {a}") for a in "xyz"),
        Entry("int_psi", "rad·s", "integral of the yaw error"),
    ),
)


@dataclass(frozen=True)
class Design:
    """The discrete design: x_{k+1} = F·x_k + G·u_k in the coordinates, with weights Q, R and the gain K."""

    F: np.ndarray
    G: np.ndarray
    Q: np.ndarray
    R: np.ndarray
    K: np.ndarray
    names: list[str]
    x_trim: np.ndarray
    u_trim: np.ndarray

    def closed_loop_eigenvalues(self) -> np.ndarray:
        return np.linalg.eigvals(self.F - self.G @ self.K)


def _reduction(ctx: GainContext) -> tuple[np.ndarray, np.ndarray]:
    """T (coordinates × states) and its right inverse at the trim (the quaternion's scalar part held)."""
    s, n = ctx.states, ctx.n_rotors
    names = coordinates(n, families(s.names))[: -len(INTEGRALS)]
    t = np.zeros((len(names), len(s)))
    for row, name in enumerate(names):
        if name in ("ax", "ay", "az"):
            t[row, s.index("q" + name[1])] = 2.0
        else:
            t[row, s.index(name)] = 1.0
    return t, np.linalg.pinv(t)


def _zoh(a: np.ndarray, b: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray]:
    from scipy.linalg import expm

    n, m = b.shape
    block = np.zeros((n + m, n + m))
    block[:n, :n], block[:n, n:] = a * dt, b * dt
    e = expm(block)
    return e[:n, :n], e[:n, n:]


def design(ctx: GainContext) -> Design:
    from scipy.linalg import solve_discrete_are

    s, n, dt = ctx.settings, ctx.n_rotors, ctx.period
    x0, u0 = ctx.hover()
    a, b = ctx.jacobians(x0, u0)
    t, t_inv = _reduction(ctx)
    phi, gamma = _zoh(t @ a @ t_inv, t @ b, dt)
    nr = len(phi)
    pick = np.zeros((4, nr))
    pick[[0, 1, 2], [0, 1, 2]] = 1.0
    pick[3, RIGID.index("az")] = 1.0
    f = np.block([[phi, np.zeros((nr, 4))], [dt * pick, np.eye(4)]])
    g = np.vstack([gamma, np.zeros((4, n))])
    rotor = families(ctx.states.names)
    hover_rotor = np.abs(x0[[ctx.states.index(f"{r}_{i}") for r in rotor for i in range(1, n + 1)]])
    deviation = np.concatenate([
        np.full(3, s["max_position"]), np.full(3, s["max_velocity"]), np.full(3, s["max_angle"]),
        np.full(3, s["max_rate"]), np.maximum(s["max_rotor"] * hover_rotor, 1e-3),
        np.full(3, s["max_integral"]), [s["max_yaw_integral"]],
    ])  # fmt: skip
    q = np.diag(1.0 / deviation**2)
    r = np.eye(n) / s["max_command"] ** 2
    p = solve_discrete_are(f, g, q, r)
    k = np.linalg.solve(r + g.T @ p @ g, g.T @ p @ f)
    return Design(f, g, q, r, k, coordinates(n, rotor), x0, u0)


def rules(ctx: GainContext) -> dict[str, float]:
    d, n = design(ctx), ctx.n_rotors
    out = {f"K_{i + 1}_{c}": float(d.K[i, j]) for i in range(n) for j, c in enumerate(d.names)}
    out |= {f"esc0_{i + 1}": float(d.u_trim[i]) for i in range(n)}
    for r in families(ctx.states.names):
        out |= {f"{r}0_{i}": float(d.x_trim[ctx.states.index(f"{r}_{i}")]) for i in range(1, n + 1)}
    return out | {k: ctx.settings[k] for k in ("integral_limit", "integral_band", "yaw_band")}


def _heading_error(view: ModelView) -> tuple[ca.SX, ca.SX]:
    """The attitude error 2·vec(q_ψᵀ ⊗ q) (q_ψ the commanded heading), and R_ψᵀ."""
    import casadi as ca

    s, psi = view.x, view.ref["psi_cmd"]
    c, sn = ca.cos(psi / 2), ca.sin(psi / 2)
    w, x, y, z = s["qw"], s["qx"], s["qy"], s["qz"]
    e = ca.vertcat(c * w + sn * z, c * x + sn * y, c * y - sn * x, c * z - sn * w)  # conj(q_ψ) ⊗ q
    sign = ca.if_else(e[0] < 0, -1, 1)
    cos_psi, sin_psi = c * c - sn * sn, 2 * c * sn  # of the half angle's: one sine and cosine a period
    rot = ca.vertcat(ca.horzcat(cos_psi, sin_psi, 0), ca.horzcat(-sin_psi, cos_psi, 0), ca.horzcat(0, 0, 1))
    return 2 * sign * e[1:], rot


def build(view: ModelView) -> tuple[ca.SX, ca.SX]:
    import casadi as ca

    s, r, g, n = view.x, view.ref, view.k, view.n_rotors
    attitude, heading = _heading_error(view)
    e_p = heading @ ca.vertcat(s["x"] - r["x_cmd"], s["y"] - r["y_cmd"], s["z"] - r["z_cmd"])
    e_v = heading @ ca.vertcat(s["vx"] - r["vx_cmd"], s["vy"] - r["vy_cmd"], s["vz"] - r["vz_cmd"])
    rates = ca.vertcat(s["wx"], s["wy"], s["wz"])
    rotor_families = families(s)
    rotor = [s[f"{q}_{i}"] - g[f"{q}0_{i}"] for q in rotor_families for i in range(1, n + 1)]
    xc = ca.vertcat(*(view.xc[name] for name in INTEGRALS))
    delta = ca.vertcat(e_p, e_v, attitude, rates, *rotor, xc)
    names = coordinates(n, rotor_families)
    u = [g[f"esc0_{i}"] - tree_sum([g[f"K_{i}_{c}"] * delta[j] for j, c in enumerate(names)]) for i in range(1, n + 1)]
    grow = ca.vertcat(clip(e_p, -g["integral_band"], g["integral_band"]), clip(attitude[2], -g["yaw_band"],
                      g["yaw_band"])) * view.dt  # fmt: skip
    return clip(ca.vertcat(*u), 0, 1), clip(xc + grow, -g["integral_limit"], g["integral_limit"])


LAW = Law(
    name="lqr",
    title="LQR about hover with integral action on position and yaw",
    keys=KEYS,
    gains=gain_table,
    references=POSITION_REFERENCES,
    states=STATES,
    build=build,
    rules=rules,
    commands=POSITION_COMMANDS,
    defaults=DEFAULTS,
    source=__file__,
    auto=False,
)
