"""The symbolic model ẋ = f(x, u, d, p): one object holding the named symbol groups (states x, inputs u,
disturbances d, parameters p), the rotors as load carriers, and f."""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
import sympy as sp

from quadsym.derive.mechanics import actuators, battery, effects, first_order, mixer
from quadsym.derive.mechanics.air import Air, ground_factor, vehicle_loads
from quadsym.derive.mechanics.equations_of_motion import BodyRateForm, body_rate_form, solve_accelerations
from quadsym.derive.mechanics.inertia import SymbolicMass, mass_properties
from quadsym.derive.mechanics.kinematics import quaternion_rate, quaternion_rotation
from quadsym.derive.mechanics.loads import Rotor
from quadsym.runtime.spec.authority import check_authority, level_hover
from quadsym.runtime.spec.frame import Frame, load_frame
from quadsym.runtime.spec.mass import parameter_values, point_tensor
from quadsym.runtime.spec.options import ModelOptions, Variant
from quadsym.runtime.spec.quantities import POSITIVE, Group, Layout, groups

E_Z = (0, 0, 1)


@dataclass(frozen=True)
class SymbolGroup:
    """A group of the quantity tables with one SymPy symbol per quantity."""

    group: Group
    symbols: tuple[sp.Symbol, ...]

    @classmethod
    def of(cls, group: Group, assume_positive: bool = False) -> SymbolGroup:
        def symbol(q) -> sp.Symbol:  # noqa: ANN001
            positive = assume_positive and q.bounds == POSITIVE
            return sp.Symbol(q.name, real=True, positive=positive or None)

        return cls(group, tuple(symbol(q) for q in group.quantities))

    def __getitem__(self, name: str) -> sp.Symbol:
        return self.symbols[self.group.index(name)]

    def __len__(self) -> int:
        return len(self.symbols)

    def family(self, family: str) -> list[sp.Symbol]:
        return [self.symbols[k] for k in self.group.family(family)]

    def vector(self, *names: str) -> sp.Matrix:
        return sp.Matrix([self[n] for n in names])

    @property
    def matrix(self) -> sp.Matrix:
        return sp.Matrix(self.symbols)


@dataclass
class SymbolicModel:
    """Everything derived for one frame and model options, ready for code generation."""

    frame: Frame
    options: ModelOptions
    x: SymbolGroup
    u: SymbolGroup
    d: SymbolGroup
    p: SymbolGroup
    rotors: tuple[Rotor, ...]  # hubs about the point the equations are written at (see centre)
    defaults: dict[str, float]  # the frame's parameter values
    mass: SymbolicMass
    body_rate: BodyRateForm  # at the centre of mass (`full`) or the origin (`paper`): ν = (v there, ω, Ω)
    f: sp.Matrix
    centre: sp.Matrix = field(default_factory=lambda: sp.zeros(3, 1))  # that point about the origin
    inertia: sp.Matrix = field(default_factory=lambda: sp.zeros(3, 3))  # the tensor the equations use there
    central: dict[sp.Symbol, sp.Expr] = field(default_factory=dict)  # its symbols → parameters, where it has its own
    ground: dict[sp.Symbol, sp.Expr] = field(default_factory=dict)  # each rotor's ground-effect factor symbol → expr
    seconds: float = field(default=0.0)  # how long the derivation took

    @property
    def variant(self) -> Variant:
        return self.options.variant

    @property
    def n_rotors(self) -> int:
        return len(self.rotors)

    @property
    def layout(self) -> Layout:
        return self.frame.layout

    @property
    def ground_symbols(self) -> list[sp.Symbol]:
        return list(self.ground)

    @property
    def default_vector(self) -> list[float]:
        return [self.defaults[name] for name in self.p.group.names]

    def row(self, name: str) -> sp.Expr:
        """f's row of a state."""
        return self.f[self.x.group.index(name)]

    def rows(self, family: str) -> list[sp.Expr]:
        return [self.f[k] for k in self.x.group.family(family)]


def inertia_matrix(p: SymbolGroup) -> sp.Matrix:
    """The inertia tensor about the model origin, from its six parameters."""
    return sp.Matrix(
        [[p["I_xx"], p["I_xy"], p["I_xz"]], [p["I_xy"], p["I_yy"], p["I_yz"]], [p["I_xz"], p["I_yz"], p["I_zz"]]]
    )


def central_inertia(p: SymbolGroup, centre: sp.Matrix) -> sp.Matrix:
    """The tensor about the point `centre` (the centre of mass) from the one about the origin (parallel axes)."""
    return inertia_matrix(p) - sp.Matrix(point_tensor(p["m"], list(centre)))


J_NAMES = ("J_xx", "J_yy", "J_zz", "J_xy", "J_xz", "J_yz")


def equations_inertia(p: SymbolGroup, centre: sp.Matrix) -> tuple[sp.Matrix, dict[sp.Symbol, sp.Expr]]:
    """The tensor the equations use, and what its symbols stand for. About the origin it is the parameters'
    own; about the centre of mass it gets symbols J (the equations are solved with those, which keeps the
    solution small) that stand for J = I − m·(|c|²·E − c·cᵀ)."""
    if centre == sp.zeros(3, 1):
        return inertia_matrix(p), {}
    j = dict(zip(J_NAMES, sp.symbols(" ".join(J_NAMES), real=True), strict=True))
    tensor = sp.Matrix(
        [[j["J_xx"], j["J_xy"], j["J_xz"]], [j["J_xy"], j["J_yy"], j["J_yz"]], [j["J_xz"], j["J_yz"], j["J_zz"]]]
    )
    value = central_inertia(p, centre)
    places = {"J_xx": (0, 0), "J_yy": (1, 1), "J_zz": (2, 2), "J_xy": (0, 1), "J_xz": (0, 2), "J_yz": (1, 2)}
    return tensor, {j[name]: value[r, c] for name, (r, c) in places.items()}


def equations_point(p: SymbolGroup, variant: Variant) -> sp.Matrix:
    """Where the equations are written: the true centre of mass in `full`, the origin (taken for it) in `paper`."""
    return p.vector("cx", "cy", "cz") if variant is Variant.FULL else sp.zeros(3, 1)


def rotors_of(frame: Frame, x: SymbolGroup, u: SymbolGroup, p: SymbolGroup, centre: sp.Matrix) -> tuple[Rotor, ...]:
    """Each rotor with its symbols: hub about `centre`, axis (parameters on a tilted frame), speed, current,
    voltage and command."""

    def axis(i: int) -> sp.Matrix:
        return p.vector(f"ax_{i}", f"ay_{i}", f"az_{i}") if frame.tilted else sp.Matrix(E_Z)

    bldc = frame.layout.bldc

    return tuple(
        Rotor(
            index=i,
            spin=r.spin,
            position=p.vector(f"rx_{i}", f"ry_{i}", f"rz_{i}") - centre,
            axis=axis(i),
            rate=x[f"omega_{i}"],
            current=x[f"i_{i}"] if bldc else None,
            voltage=x[f"U_{i}"] if bldc else None,
            command=u[f"u_{i}"],
        )
        for i, r in enumerate(frame.rotors, 1)
    )


def body_rows(
    accel: sp.Matrix, rotation: sp.Matrix, omega: sp.Matrix, centre: sp.Matrix
) -> tuple[sp.Matrix, sp.Matrix]:
    """The origin's acceleration (world) and ω̇ from the accelerations at `centre`: rigid-body kinematics,
    a_O = a_c − R·(ω̇ × c + ω × (ω × c))."""
    omega_dot = accel[3:6, 0]
    if centre == sp.zeros(3, 1):
        return accel[0:3, 0], omega_dot
    return accel[0:3, 0] - rotation * (omega_dot.cross(centre) + omega.cross(omega.cross(centre))), omega_dot


def ground_factors(p: SymbolGroup, rotors: tuple[Rotor, ...], air: Air) -> dict[sp.Symbol, sp.Expr]:
    """A symbol per rotor for its ground-effect factor, and the factor at its hub's height: the mixer and the
    allocation take it as 1 (the controller does not know the ground), the dynamics as it is."""
    return {sp.Symbol(f"G_{r.index}", positive=True): ground_factor(p, air.height_of(r.position)) for r in rotors}


def electrical_rows(p: SymbolGroup, x: SymbolGroup, rotors: tuple[Rotor, ...], layout: Layout) -> sp.Matrix:
    """The ESC rows (eq. 34), from k_esc·u or, with a battery, from u·V; and the battery's own two rows."""
    if not layout.battery:
        return sp.Matrix([actuators.voltage_rate(p, r.voltage, r.command) for r in rotors])
    current = battery.pack_current(p, [r.command for r in rotors], [r.current for r in rotors])
    volts = battery.terminal_voltage(p, x["soc"], x["v1"], current, layout.ocv_points)
    escs = [actuators.voltage_rate(p, r.voltage, r.command, volts) for r in rotors]
    own = [battery.charge_rate(p, current), battery.polarisation_rate(p, x["v1"], current)]
    return sp.Matrix([*escs, *own])


def rotor_rows(
    p: SymbolGroup, x: SymbolGroup, rotors: tuple[Rotor, ...], layout: Layout, accel: sp.Matrix
) -> sp.Matrix:
    """Every row after the body's: the rotor speeds, motor currents and ESC voltages (and the battery's) of the BLDC
    model, or a first-order rotor's speed lag alone."""
    if layout.first_order:
        return sp.Matrix([first_order.rate_row(p, r.rate, r.command) for r in rotors])
    return sp.Matrix.vstack(
        accel[6:, 0],
        sp.Matrix([actuators.current_rate(p, r.voltage, r.current, r.rate) for r in rotors]),
        electrical_rows(p, x, rotors, layout),
    )


def thrust_factors(
    p: SymbolGroup, rotors: tuple[Rotor, ...], air: Air, layout: Layout, ground: list[sp.Symbol]
) -> list[sp.Expr]:
    """Each rotor's thrust factor: its ground effect's symbol, times a first-order rotor's axial-speed scaling."""
    factors: list[sp.Expr] = list(ground)
    if layout.thrust_scaling:
        scale = [first_order.thrust_scale(p, r.axis, air.velocity_at(r.position)) for r in rotors]
        factors = [f * s for f, s in zip(factors or [sp.Integer(1)] * len(rotors), scale, strict=True)]
    return factors


def _numeric(matrix: sp.Matrix, numbers: dict[sp.Symbol, sp.Float]) -> np.ndarray:
    """A matrix of the model at the frame's numbers (xreplace: exact symbol replacement, much faster than subs)."""
    return np.array(matrix.xreplace(numbers).evalf(), dtype=float)


def derive_model(frame: Frame | None = None, options: ModelOptions | Variant | None = None) -> SymbolicModel:
    start = time.perf_counter()
    frame = frame or load_frame()
    options = options if isinstance(options, ModelOptions) else ModelOptions(options or Variant.FULL)
    g = groups(frame.layout)
    x, u, d = SymbolGroup.of(g["x"]), SymbolGroup.of(g["u"]), SymbolGroup.of(g["d"])
    p = SymbolGroup.of(g["p"], assume_positive=True)
    centre = equations_point(p, options.variant)
    rotors = rotors_of(frame, x, u, p, centre)
    v, omega = x.vector("vx", "vy", "vz"), x.vector("wx", "wy", "wz")
    quat = x.vector("qw", "qx", "qy", "qz")
    rotation = quaternion_rotation(quat)
    v_centre = sp.Matrix(sp.symbols("vcx vcy vcz", real=True))  # the velocity of the equations' point, world
    inertia, central = equations_inertia(p, centre)
    air = Air(rotation, x["z"], v, omega, d.matrix, centre)
    ground = ground_factors(p, rotors, air) if frame.layout.ground_effect else {}
    factors = thrust_factors(p, rotors, air, frame.layout, list(ground))
    loads = vehicle_loads(p, rotors, air, frame.layout.aerodynamics, factors)
    form = body_rate_form(p, inertia, rotors, rotation, v_centre, omega, options.variant, loads)
    form = effects.apply(form, options)
    if frame.layout.first_order:
        form = first_order.prescribed(form)
    accel = solve_accelerations(form).xreplace(central).xreplace(ground)
    v_dot, omega_dot = body_rows(accel, rotation, omega, centre)
    f = sp.Matrix.vstack(
        v,
        v_dot,
        quaternion_rate(quat, omega),
        omega_dot,
        rotor_rows(p, x, rotors, frame.layout, accel),
    )
    defaults = parameter_values(frame, g["p"])
    model = SymbolicModel(
        frame, options, x, u, d, p, rotors, defaults, mass_properties(frame), form, f, centre, inertia, central, ground
    )
    numbers = {p[k]: sp.Float(v) for k, v in defaults.items()}
    axes = [r.axis for r in frame.rotors]
    check_authority(_numeric(mixer.thrust_mixer(model), numbers), frame.spins, frame.source, axes)
    # On the rank the mixer has: a singular one (one tilted rotor) is refused with the reason, not a SymPy error.
    level_hover(
        _numeric(mixer.mixer(model), numbers), _numeric(mixer.hover_wrench(model), numbers).ravel(), frame.source, axes
    )
    if options.ideal_rotors:
        model = effects.ideal_rotors(model)
    model.seconds = time.perf_counter() - start
    return model
