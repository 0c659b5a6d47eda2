"""Mass, centre of mass and inertia tensor of a frame (eq. 9) as symbols: the formulas of
runtime/spec/mass.py, applied to one SymPy symbol per number of the frame."""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from quadsym.runtime.spec.frame import Frame
from quadsym.runtime.spec.mass import composite, frame_parts, point_tensor


@dataclass(frozen=True)
class SymbolicMass:
    """Symbolic mass properties about the body centre; `values` gives the frame's number for every symbol."""

    mass: sp.Expr
    centre_of_mass: sp.Matrix
    inertia_body_centre: sp.Matrix
    inertia_centre_of_mass: sp.Matrix
    values: dict[sp.Symbol, float]

    def numeric(self, expr: sp.Expr | sp.Matrix) -> sp.Expr | sp.Matrix:
        return expr.subs(self.values)

    def symbol(self, name: str) -> sp.Symbol:
        (found,) = [s for s in self.values if s.name == name]
        return found


def mass_properties(frame: Frame) -> SymbolicMass:
    """Eq. 9 generalised: the full tensor, products of inertia included, about both points. The payloads enter
    as one part (their joint mass, centre and tensor), so that many of them cost no more than one."""
    values: dict[sp.Symbol, float] = {}

    def number(name: str, value: float) -> sp.Symbol:
        symbol = sp.Symbol(name, real=True) if name[0] in "xyzI" else sp.Symbol(name, positive=True)
        values[symbol] = float(value)
        return symbol

    mass, com, inertia = composite(frame_parts(frame, number, combine_payloads=True), sp.Matrix)
    return SymbolicMass(mass, com, inertia, inertia - sp.Matrix(point_tensor(mass, list(com))), values)
