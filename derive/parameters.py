"""The model's parameter vector p: symbols, units and the frame's values for them."""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from quadsym.derive.frame import Frame
from quadsym.derive.inertia import MassProperties, mass_properties


@dataclass(frozen=True)
class Quantity:
    symbol: sp.Symbol
    unit: str
    description: str

    @property
    def name(self) -> str:
        return self.symbol.name


def _q(name: str, unit: str, description: str, positive: bool = False) -> Quantity:
    return Quantity(sp.Symbol(name, real=True, positive=positive or None), unit, description)


@dataclass(frozen=True)
class Parameters:
    """Every number of a frame that enters f(x, u, p); spins and rotor count are structure."""

    quantities: list[Quantity]
    n_rotors: int

    def __getitem__(self, name: str) -> sp.Symbol:
        for q in self.quantities:
            if q.name == name:
                return q.symbol
        raise KeyError(name)

    @property
    def symbols(self) -> list[sp.Symbol]:
        return [q.symbol for q in self.quantities]

    @property
    def inertia(self) -> sp.Matrix:
        s = self.__getitem__
        return sp.Matrix(
            [[s("I_xx"), s("I_xy"), s("I_xz")], [s("I_xy"), s("I_yy"), s("I_yz")], [s("I_xz"), s("I_yz"), s("I_zz")]]
        )

    def rotor_position(self, i: int) -> sp.Matrix:
        return sp.Matrix([self[f"rx_{i}"], self[f"ry_{i}"], self[f"rz_{i}"]])


def parameters(n_rotors: int) -> Parameters:
    qs = [_q("m", "kg", "total mass", True)]
    for name in ("xx", "yy", "zz", "xy", "xz", "yz"):
        qs.append(_q(f"I_{name}", "kg·m²", f"inertia tensor element {name} about the reference point"))
    for i in range(1, n_rotors + 1):
        for axis in "xyz":
            qs.append(_q(f"r{axis}_{i}", "m", f"rotor {i} hub {axis} about the reference point"))
    qs += [
        _q("k_F", "N·s²/rad²", "thrust coefficient (eq. 15)", True),
        _q("k_m", "N·m·s²/rad²", "drag torque coefficient (eq. 31)", True),
        _q("I_rot", "kg·m²", "rotor axial inertia", True),
        _q("R", "Ω", "winding resistance", True),
        _q("L", "H", "winding inductance", True),
        _q("k_e", "V·s/rad", "back-EMF constant", True),
        _q("k_t", "N·m/A", "torque constant", True),
        _q("eta", "N·m·s/rad", "viscous bearing friction"),
        _q("M_dry", "N·m", "dry bearing friction"),
        _q("dry_width", "rad/s", "width of the smoothed sign of the dry friction", True),
        _q("k_esc", "V", "ESC voltage at u = 1", True),
        _q("tau_esc", "s", "ESC time constant", True),
        _q("g", "m/s²", "gravity", True),
    ]
    return Parameters(qs, n_rotors)


def reference_point(frame: Frame, props: MassProperties) -> sp.Matrix:
    """The model's origin about the body centre: the body centre or the true centre of mass."""
    if frame.reference == "centre_of_mass":
        return props.numeric(props.centre_of_mass)
    return sp.zeros(3, 1)


def default_values(frame: Frame, params: Parameters, props: MassProperties | None = None) -> dict[str, float]:
    """The frame's value of each parameter, in the order of params."""
    props = props or mass_properties(frame)
    origin = reference_point(frame, props)
    if frame.inertia_override is not None:
        tensor = sp.Matrix(frame.inertia_override)
    elif frame.reference == "centre_of_mass":
        tensor = props.numeric(props.inertia_centre_of_mass)
    else:
        tensor = props.numeric(props.inertia_body_centre)
    values: dict[str, float] = {"m": float(props.numeric(props.mass))}
    for name, (r, c) in {"xx": (0, 0), "yy": (1, 1), "zz": (2, 2), "xy": (0, 1), "xz": (0, 2), "yz": (1, 2)}.items():
        values[f"I_{name}"] = float(tensor[r, c])
    for i, rotor in enumerate(frame.rotors, 1):
        for k, axis in enumerate("xyz"):
            values[f"r{axis}_{i}"] = float(rotor.position[k] - origin[k])
    values.update({k: frame.propeller[k] for k in ("k_F", "k_m", "I_rot")})
    values.update(frame.motor)
    values.update(frame.esc)
    values["g"] = frame.g
    return {q.name: values[q.name] for q in params.quantities}
