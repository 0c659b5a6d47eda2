"""Loads as objects attached to points and rotors, as in sympy.physics.mechanics: each rotor's thrust at its hub
along its axis (eq. 15, with the rotor's drag and the ground effect where the frame has them), the air's drag
torque on the propeller (eq. 31), the motor and bearing torques between body and rotor (eqs. 30, 32), and the
body's drag at the centre of mass."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import sympy as sp


class Parameters(Protocol):
    def __getitem__(self, name: str) -> sp.Symbol: ...


@dataclass(frozen=True)
class Rotor:
    """Rotor i with its symbols: it spins at s_i·Ω_i about its axis a_i relative to the body."""

    index: int
    spin: int  # +1 counter-clockwise, -1 clockwise, seen from the side its thrust points to
    position: sp.Matrix  # hub about the model origin, body axes
    axis: sp.Matrix  # unit vector, body axes, along which it thrusts
    rate: sp.Symbol  # Ω_i ≥ 0
    current: sp.Symbol | None  # None for a first-order rotor (derive/mechanics/first_order.py): no motor states
    voltage: sp.Symbol | None
    command: sp.Symbol

    @property
    def first_order(self) -> bool:
        return self.current is None


@dataclass(frozen=True)
class PointForce:
    """A force on the vehicle at a body point; both in body axes."""

    point: sp.Matrix
    vector: sp.Matrix


@dataclass(frozen=True)
class RotorTorque:
    """A torque (body axes) on rotor `rotor`, which turns at ω + s·Ω·a."""

    rotor: Rotor
    vector: sp.Matrix


@dataclass(frozen=True)
class ShaftTorque:
    """A torque between the body and rotor `rotor` about its axis, driving the rotor's spin s·Ω·a:
    the pair does work only at the relative rate Ω."""

    rotor: Rotor
    magnitude: sp.Expr


Load = PointForce | RotorTorque | ShaftTorque


def smooth_sign(x: sp.Expr, width: sp.Expr) -> sp.Expr:
    """sign(x), smoothed over |x| ≲ width (erratum 4: dry friction opposes the motion)."""
    return x / sp.sqrt(x**2 + width**2)


def bearing_friction(p: Parameters, rate: sp.Expr) -> sp.Expr:
    """M_st = M_dry·sign(Ω) + η·Ω (eq. 32 with erratum 4)."""
    return p["M_dry"] * smooth_sign(rate, p["dry_width"]) + p["eta"] * rate


def _square(rotor: Rotor) -> sp.Expr:
    """Ω² (eq. 15), or Ω·|Ω| for a first-order rotor (Gazebo's, whose speed may pass through 0)."""
    return rotor.rate * sp.Abs(rotor.rate) if rotor.first_order else rotor.rate**2


def thrust_magnitude(p: Parameters, rotor: Rotor) -> sp.Expr:
    return p["k_F"] * _square(rotor)  # eq. 15


def drag_magnitude(p: Parameters, rotor: Rotor) -> sp.Expr:
    return p["k_m"] * _square(rotor)  # eq. 31


def hub_force(p: Parameters, rotor: Rotor, drag: sp.Matrix | None = None, ground: sp.Expr = sp.S.One) -> sp.Matrix:
    """The force at the hub, body axes: k_F·Ω²·(ground-effect factor)·a (eq. 15), plus the rotor's drag
    (air.rotor_drag) where the frame has it."""
    force = ground * thrust_magnitude(p, rotor) * rotor.axis
    return force if drag is None else force + drag


def thrust(p: Parameters, rotor: Rotor, drag: sp.Matrix | None = None, ground: sp.Expr = sp.S.One) -> PointForce:
    return PointForce(rotor.position, hub_force(p, rotor, drag, ground))


def propeller_drag(p: Parameters, rotor: Rotor) -> RotorTorque:
    return RotorTorque(rotor, -rotor.spin * drag_magnitude(p, rotor) * rotor.axis)  # against the spin


def shaft(p: Parameters, rotor: Rotor) -> ShaftTorque:
    return ShaftTorque(rotor, p["k_t"] * rotor.current - bearing_friction(p, rotor.rate))  # eqs. 30, 32


def rotor_loads(p: Parameters, rotor: Rotor, drag: sp.Matrix | None = None, ground: sp.Expr = sp.S.One) -> list[Load]:
    own = [thrust(p, rotor, drag, ground), propeller_drag(p, rotor)]
    return own if rotor.first_order else [*own, shaft(p, rotor)]  # a first-order rotor's speed is given
