"""Kinetic and potential energy and the Lagrangian (eqs. 7-12), rotor spin included."""

from __future__ import annotations

import sympy as sp

from quadsym.derive.model_variant import Variant

E_Z = sp.Matrix([0, 0, 1])


def translational_energy(mass: sp.Expr, v: sp.Matrix) -> sp.Expr:
    return mass * (v.T * v)[0] / 2  # eq. 7


def rotational_energy(inertia: sp.Matrix, omega: sp.Matrix) -> sp.Expr:
    return (omega.T * inertia * omega)[0] / 2  # eq. 8


def spin_energy(
    i_rot: sp.Expr, omega: sp.Matrix, spins: tuple[int, ...], rates: list[sp.Expr], variant: Variant
) -> sp.Expr:
    """Rotors as axial spinners: rotor i turns at ω_z + s_i·Ω_i about body z.

    `paper` keeps the rotors' own energy and their momentum coupling with the body (which gives
    the gyroscopic moments, eq. 24) but not the rotors' share of the body's yaw inertia.
    """
    total = sp.Integer(0)
    for s, rate in zip(spins, rates):
        absolute = omega[2] + s * rate
        total += i_rot * absolute**2 / 2
        if variant is Variant.PAPER:
            total -= i_rot * omega[2] ** 2 / 2
    return total


def kinetic_energy(
    mass: sp.Expr,
    inertia: sp.Matrix,
    i_rot: sp.Expr,
    v: sp.Matrix,
    omega: sp.Matrix,
    spins: tuple[int, ...],
    rates: list[sp.Expr],
    variant: Variant,
) -> sp.Expr:
    """T = T_t + T_r (eq. 10) plus the rotors' spin energy."""
    return (
        translational_energy(mass, v)
        + rotational_energy(inertia, omega)
        + spin_energy(i_rot, omega, spins, rates, variant)
    )


def potential_energy(mass: sp.Expr, g: sp.Expr, z: sp.Expr) -> sp.Expr:
    return mass * g * z  # eq. 11
