"""Mass, centre of mass and inertia tensor of a frame (eq. 9), by the parallel-axis theorem."""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from quadsym.derive.frame import Frame


def cuboid_inertia(mass: sp.Expr, a: sp.Expr, b: sp.Expr, c: sp.Expr) -> sp.Matrix:
    """Solid cuboid a × b × c about its own centre."""
    return sp.diag(b**2 + c**2, a**2 + c**2, a**2 + b**2) * mass / 12


def point_inertia(mass: sp.Expr, position: sp.Matrix) -> sp.Matrix:
    """A point mass about the origin: m·(|r|²·1 − r·rᵀ) (Huygens–Steiner)."""
    return mass * ((position.T * position)[0] * sp.eye(3) - position * position.T)


@dataclass(frozen=True)
class Component:
    name: str
    mass: sp.Expr
    position: sp.Matrix  # of its own centre of mass, about the body centre
    inertia: sp.Matrix  # about its own centre of mass


@dataclass(frozen=True)
class MassProperties:
    """Symbolic mass properties; `values` gives the frame's numbers for every symbol."""

    mass: sp.Expr
    centre_of_mass: sp.Matrix  # about the body centre
    inertia_body_centre: sp.Matrix
    inertia_centre_of_mass: sp.Matrix
    values: dict[sp.Symbol, float]

    def numeric(self, expr: sp.Expr | sp.Matrix) -> sp.Expr | sp.Matrix:
        return expr.subs(self.values)


def composite(components: list[Component]) -> tuple[sp.Expr, sp.Matrix, sp.Matrix]:
    """Total mass, centre of mass and inertia about the origin of rigidly joined parts."""
    mass = sp.Add(*(c.mass for c in components))
    moment = sum((c.mass * c.position for c in components), sp.zeros(3, 1))
    inertia = sum((c.inertia + point_inertia(c.mass, c.position) for c in components), sp.zeros(3, 3))
    return mass, moment / mass, inertia


def frame_components(frame: Frame) -> tuple[list[Component], dict[sp.Symbol, float]]:
    """The frame's parts with symbolic masses and positions, and the frame's numbers for them."""
    m_b, a, b, c = sp.symbols("m_b a b c", positive=True)
    values: dict[sp.Symbol, float] = {m_b: frame.body_mass}
    values.update(zip((a, b, c), frame.body_size))
    parts = [Component("body", m_b, sp.zeros(3, 1), cuboid_inertia(m_b, a, b, c))]
    point_masses = [(f"rotor{i}", r.mass, r.position) for i, r in enumerate(frame.rotors, 1)]
    point_masses += [(p.name, p.mass, p.position) for p in frame.payloads]
    for index, (name, mass, position) in enumerate(point_masses, 1):
        m_i = sp.Symbol(f"m_{index}", positive=True)
        r_i = sp.Matrix(sp.symbols(f"x_{index} y_{index} z_{index}", real=True))
        values[m_i] = mass
        values.update(zip(r_i, position))
        parts.append(Component(name, m_i, r_i, sp.zeros(3, 3)))
    return parts, values


def mass_properties(frame: Frame) -> MassProperties:
    """Eq. 9 generalised: the full tensor, products of inertia included, about both points."""
    parts, values = frame_components(frame)
    mass, com, inertia = composite(parts)
    at_com = inertia - point_inertia(mass, com)
    return MassProperties(mass, com, inertia, at_com, values)


def paper_eq9(m_b: sp.Expr, m_i: sp.Expr, a: sp.Expr, b: sp.Expr, c: sp.Expr, d: sp.Expr, h: sp.Expr) -> sp.Matrix:
    """Eq. 9 as printed (diagonal only)."""
    return sp.diag(
        m_b / 12 * (b**2 + c**2) + m_i * (d**2 + 4 * h**2),
        m_b / 12 * (a**2 + c**2) + m_i * (d**2 + 4 * h**2),
        m_b / 12 * (a**2 + b**2) + 2 * m_i * d**2,
    )
