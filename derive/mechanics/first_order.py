"""A first-order rotor (PX4's Gazebo motor model): the speed lags ω_ref(u) = command_scale·u + command_offset with
one time constant while speeding up and another while slowing down; thrust k_F·Ω·|Ω|, drag torque k_m·Ω·|Ω|,
and optionally the thrust scaled by clamp(1 − |v∥|/v_thrust_zero, 0, 1) with the air speed along the axis.

The speed is prescribed, as Gazebo drives its rotor joints by velocity: no motor or ESC states, and the body
feels no reaction to the rotors' acceleration (the gyroscopic moments of their spin stay, with I_rot)."""

from __future__ import annotations

import sympy as sp

from quadsym.derive.mechanics.equations_of_motion import BodyRateForm
from quadsym.derive.mechanics.loads import Parameters


def reference_rate(p: Parameters, command: sp.Expr) -> sp.Expr:
    """ω_ref = command_scale·u + command_offset."""
    return p["command_scale"] * command + p["command_offset"]


def rate_row(p: Parameters, rate: sp.Expr, command: sp.Expr) -> sp.Expr:
    """Ω̇ = e/τ_up where e = ω_ref − Ω > 0, e/τ_down where not: one expression without branches."""
    error = reference_rate(p, command) - rate
    return sp.Max(error, 0) / p["tau_up"] + sp.Min(error, 0) / p["tau_down"]


def steady_command(p: Parameters, rate: sp.Expr) -> sp.Expr:
    """The held command at which the speed rests at `rate`."""
    return (rate - p["command_offset"]) / p["command_scale"]


def steady_rate(p: Parameters, command: sp.Expr) -> sp.Expr:
    """The speed a held command settles at (no lower than 0)."""
    return sp.Max(0, reference_rate(p, command))


def thrust_scale(p: Parameters, axis: sp.Matrix, air: sp.Matrix) -> sp.Expr:
    """clamp(1 − |a·v_hub|/v_thrust_zero, 0, 1): Gazebo's thrust loss with the air speed along the rotor axis."""
    return sp.Max(0, sp.Min(1, 1 - sp.Abs(axis.dot(air)) / p["v_thrust_zero"]))


def prescribed(form: BodyRateForm, body: int = 6) -> BodyRateForm:
    """The body's rows only: the rotor speeds are given, so their rows and their acceleration's reaction go."""
    return BodyRateForm(
        form.velocities[:body],
        form.mass_matrix[:body, :body],
        form.rigid_body[:body, 0],
        form.gyroscopic[:body, 0],
        form.gravity[:body, 0],
        form.forces[:body, 0],
    )
