"""A control law as one object: its tables, its scenario keys, its gain rules and its CasADi law.

The generator builds `controller(x, xc, ref, p, k, dt) → (u, xc_next)` from `Law.build` and the model's CasADi
functions (allocation, thrust_to_command, attitude, dynamics); the runtime places the gains k from the frame with
`Law.rules` and makes each period's references from the scenario's commands (commands.py)."""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from quadsym.runtime.errors import InputError
from quadsym.runtime.spec.quantities import Entry, Group, Layout, Table

if TYPE_CHECKING:
    import casadi as ca

ATTITUDE_COMMANDS = frozenset({"altitude", "roll", "pitch", "yaw"})
POSITION_COMMANDS = frozenset({"x", "y", "z", "altitude", "vx", "vy", "vz", "yaw", "trajectory"})


@dataclass
class ModelView:
    """What a law's CasADi builder is given: each group's symbols by name, and the model's functions on them."""

    x: dict[str, ca.SX]
    xc: dict[str, ca.SX]
    ref: dict[str, ca.SX]
    k: dict[str, ca.SX]
    p: dict[str, ca.SX]
    dt: ca.SX  # s, the controller period
    n_rotors: int
    functions: dict[str, ca.Function]  # the model's: allocation, thrust_to_command, attitude, mixer, dynamics
    p_vector: ca.SX
    x_vector: ca.SX
    mass: ca.SX
    gravity: ca.SX

    def attitude(self) -> tuple[ca.SX, ca.SX, ca.SX]:
        """Z-Y-X Euler angles φ, θ, ψ of the state."""
        e = self.functions["attitude"](self.x_vector)
        return e[0], e[1], e[2]

    def tilt(self) -> ca.SX:
        """cos φ·cos θ of the Z-Y-X angles, as R₃₃ of the unit quaternion (as attitude() takes it): 1 − 2(x² + y²)."""
        x, y = self.x["qx"], self.x["qy"]
        return 1 - 2 * (x * x + y * y)

    def rotation(self) -> ca.SX:
        """R body → world, 3 × 3, from the state's quaternion."""
        import casadi as ca

        w, x, y, z = (self.x[n] for n in ("qw", "qx", "qy", "qz"))
        return ca.vertcat(
            ca.horzcat(1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)),
            ca.horzcat(2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)),
            ca.horzcat(2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)),
        )

    def central_inertia(self) -> ca.SX:
        """The inertia tensor about the centre of mass: J = I − m·(|c|²·E − c·cᵀ)."""
        import casadi as ca

        p = self.p
        tensor = ca.vertcat(
            ca.horzcat(p["I_xx"], p["I_xy"], p["I_xz"]),
            ca.horzcat(p["I_xy"], p["I_yy"], p["I_yz"]),
            ca.horzcat(p["I_xz"], p["I_yz"], p["I_zz"]),
        )
        c = ca.vertcat(p["cx"], p["cy"], p["cz"])
        return tensor - p["m"] * (ca.dot(c, c) * ca.SX.eye(3) - c @ c.T)

    def thrusts_to_commands(self, thrusts: ca.SX) -> ca.SX:
        """ESC commands in [0, 1] for rotor thrusts (N): the steady-state inverse of the actuators (eq. 38)."""
        import casadi as ca

        return ca.fmin(ca.fmax(self.functions["thrust_to_command"](thrusts, self.p_vector), 0), 1)

    def allocate(self, collective: ca.SX, m_x: ca.SX, m_y: ca.SX, m_z: ca.SX, top: ca.SX, yaw_limit: ca.SX) -> ca.SX:
        """Rotor thrusts for a wrench, each in [0, top], roll and pitch first, then collective, then yaw."""
        from quadsym.runtime.control.allocation import allocate

        return allocate(
            self.functions["allocation"], self.p_vector, collective, m_x, m_y, m_z, top, yaw_limit, self.n_rotors
        )


@dataclass
class GainContext:
    """What a law's gain rules may read: the vehicle's parameters, the scenario's keys of the law (SI units), and
    the model's numbers a rule needs (thrust at full command, the hover trim, a linearisation)."""

    parameters: Mapping[str, float]
    n_rotors: int
    thrust_max: float  # N, one rotor at u = 1
    period: float  # s
    settings: Mapping[str, float]  # the law's scenario keys: the file's values, the rest their defaults
    hover: Callable[[], tuple[np.ndarray, np.ndarray]]  # (x, u) of level hover at the origin
    jacobians: Callable[[np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]]  # (A, B) of dynamics at (x, u)
    states: Group
    source: str = ""  # the scenario file, for errors

    def central_inertia(self) -> np.ndarray:
        from quadsym.runtime.spec.mass import central_inertia

        return central_inertia(self.parameters)


DEFAULT_PERIOD = 1e-3  # s: the controller period of the default gains written into a law's C


Builder = Callable[[ModelView], "tuple[ca.SX, ca.SX] | ca.SX"]  # → u (NU), or (u, xc_next)
Rules = Callable[[GainContext], dict[str, float]]  # → every gain of k by name


@dataclass(frozen=True)
class Law:
    """One control law. `gains` is k's table, or a function of the layout where k's size depends on it (lqr);
    `keys` are the scenario's [controller] keys it reads, each with its default (None: required unless the
    scenario says gains = "auto" and the law can place it)."""

    name: str
    title: str
    keys: tuple[Entry, ...]
    gains: Table | Callable[[Layout], Table]
    references: Table
    states: Table
    build: Builder
    rules: Rules
    commands: frozenset[str]
    defaults: dict[str, float] = field(default_factory=dict)  # the keys' defaults, SI
    source: str = ""  # the file that defines it (hashed into cache keys)
    auto: bool = True  # gains = "auto" places what the scenario leaves out

    def gain_table(self, layout: Layout) -> Table:
        return self.gains(layout) if callable(self.gains) else self.gains

    def groups(self, layout: Layout) -> dict[str, Group]:
        """k, ref and xc for a vehicle of this layout."""
        return {t.symbol: t.group(layout) for t in (self.gain_table(layout), self.references, self.states)}

    def key(self, name: str) -> Entry:
        return next(e for e in self.keys if e.name == name)

    def settings(self, given: Mapping[str, float]) -> dict[str, float]:
        """The law's scenario keys: the file's (SI), the rest their defaults."""
        return dict(self.defaults) | dict(given)


def to_si(value: float, file_unit: str) -> float:
    return math.radians(value) if file_unit.startswith("deg") else value


def named(vector: ca.SX, group: Group) -> dict[str, ca.SX]:
    return {name: vector[i] for i, name in enumerate(group.names)}


def wrap(angle: ca.SX) -> ca.SX:
    """The angle in [−π, π): angle − 2π·⌊(angle + π)/2π⌋, with no sine, cosine or atan2 to evaluate."""
    import casadi as ca

    return angle - 2 * math.pi * ca.floor((angle + math.pi) / (2 * math.pi))


def reciprocal(positive: ca.SX) -> ca.SX:
    """1/x of an x ≥ 0 (a norm), as a value of its own: CasADi folds y·(1/x) into y/x, a division for each y, and
    |1/x|, the same number, stops that."""
    import casadi as ca

    return ca.fabs(1 / positive)


def normalized(v: ca.SX) -> ca.SX:
    """v / |v| with one division."""
    import casadi as ca

    return v * reciprocal(ca.norm_2(v))


def tree_sum(terms: Sequence[Any]) -> Any:
    """The sum as a balanced tree of pairs: its additions log₂ n deep instead of n (C may not reassociate)."""
    if len(terms) <= 2:
        return sum(terms[1:], terms[0]) if terms else 0
    half = len(terms) // 2
    return tree_sum(terms[:half]) + tree_sum(terms[half:])


def clip(value: Any, low: Any, high: Any) -> Any:
    import casadi as ca

    return ca.fmin(ca.fmax(value, low), high)


def law_digest(law: Law) -> str:
    """What a law's emitted code depends on: the bytes of the file that defines it, and its name there."""
    import hashlib
    from pathlib import Path

    path, *rest = law.source.split(":")
    data = Path(path).read_bytes() if Path(path).is_file() else b""
    where = ":".join([Path(path).name, *rest])  # no absolute path: a checkout elsewhere gives the same digest
    return hashlib.sha256(data + where.encode()).hexdigest()


def gain_vector(law: Law, group: Group, ctx: GainContext, source: str = "") -> list[float]:
    """The law's gains k in the group's order, by its rules, each checked against its bounds: an InputError
    naming the scenario key it comes from (or controller.<gain>) where one is out of them."""
    values = law.rules(ctx)
    where = source or law.source.split(":")[0]
    missing = [name for name in group.names if name not in values]
    if missing:
        raise InputError(where, "controller.law", f"law {law.name}: its rules give no value for {', '.join(missing)}")
    out = []
    for q in group.quantities:
        value = float(values[q.name])
        problem = q.bounds.problem(value) if math.isfinite(value) else f"is not finite ({value})"
        if problem:
            key = next((e.source for e in law.keys if e.name == q.name), f"controller.{q.name}")
            raise InputError(where, key, f"law {law.name}: gain {q.name} {problem}")
        out.append(value)
    return out
