"""Generalized forces from the virtual power of thrusts, drag and motor torques (eqs. 13-20)."""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from quadsym.derive.parameters import Parameters

E_Z = sp.Matrix([0, 0, 1])


def smooth_sign(x: sp.Expr, width: sp.Expr) -> sp.Expr:
    """sign(x), smoothed over |x| ≲ width (erratum 4: dry friction opposes the motion)."""
    return x / sp.sqrt(x**2 + width**2)


def bearing_friction(p: Parameters, rate: sp.Expr) -> sp.Expr:
    """M_st = M_dry·sign(Ω) + η·Ω (eq. 32 with erratum 4)."""
    return p["M_dry"] * smooth_sign(rate, p["dry_width"]) + p["eta"] * rate


@dataclass(frozen=True)
class RotorLoads:
    """What rotor i does, from the state: thrust along body z and the torques about its axis."""

    thrust: sp.Expr  # eq. 15
    drag: sp.Expr  # eq. 31, opposing the rotor's spin
    motor: sp.Expr  # eq. 30, between body and rotor
    friction: sp.Expr  # eq. 32, between body and rotor


def rotor_loads(p: Parameters, rate: sp.Expr, current: sp.Expr) -> RotorLoads:
    return RotorLoads(
        thrust=p["k_F"] * rate**2,
        drag=p["k_m"] * rate**2,
        motor=p["k_t"] * current,
        friction=bearing_friction(p, rate),
    )


def virtual_power(
    p: Parameters,
    spins: tuple[int, ...],
    rotation: sp.Matrix,
    loads: list[RotorLoads],
    v: sp.Matrix,
    omega: sp.Matrix,
    rotor_rates: list[sp.Expr],
) -> sp.Expr:
    """Power of every non-conservative load for virtual velocities v (world), ω (body), Ω_i.

    Rotor hub i moves at v + R·(ω × r_i); rotor i turns at ω + s_i·Ω_i·e_z. The motor and the
    bearing act between body and rotor, so only the relative rate Ω_i does work against them.
    """
    total = sp.Integer(0)
    for i, (s, load, rate) in enumerate(zip(spins, loads, rotor_rates), 1):
        force = load.thrust * E_Z
        total += (rotation * force).dot(v) + force.dot(omega.cross(p.rotor_position(i)))
        axis = s * E_Z
        total += (-load.drag * axis).dot(omega + rate * axis)
        total += (load.motor - load.friction) * rate
    return total


def generalized_forces(power: sp.Expr, velocities: list[sp.Expr]) -> sp.Matrix:
    """Q_j = ∂P/∂ν_j: the power is linear in the virtual velocities."""
    return sp.Matrix([power.diff(nu) for nu in velocities])
