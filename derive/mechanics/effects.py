"""Modelled effects an effect study switches off (runtime.spec.options.ModelOptions): the gyroscopic moments,
and the rotors' dynamics (ideal rotors that follow their commands at once)."""

from __future__ import annotations

import dataclasses
from typing import TYPE_CHECKING

import sympy as sp

from quadsym.derive.mechanics.equations_of_motion import BodyRateForm, solve_accelerations
from quadsym.runtime.spec.options import ModelOptions

if TYPE_CHECKING:
    from quadsym.derive.model import SymbolicModel


def apply(form: BodyRateForm, options: ModelOptions) -> BodyRateForm:
    """The body-rate form with the switched-off terms removed."""
    if not options.gyroscopic:
        form = dataclasses.replace(form, gyroscopic=sp.zeros(*form.gyroscopic.shape))
    return form


def steady_rate(model: SymbolicModel, rotor: int) -> sp.Expr:
    """Ω(u): the rotor speed where rotor, motor and ESC rest for a held command u, from the model's own steady
    state (trim.steady_actuator) with the dry friction at its full value M_dry (its smoothing width → 0, which
    changes Ω by far less than 10⁻⁶ rad/s above 1 rad/s); the positive root of the quadratic, 0 below it."""
    from quadsym.derive.mechanics.first_order import steady_rate as first_order_rate
    from quadsym.derive.mechanics.trim import steady_actuator

    r = model.rotors[rotor]
    if model.layout.first_order:
        return first_order_rate(model.p, r.command)
    rate = sp.Symbol("W", positive=True)
    u_of_rate = steady_actuator(model)[r.command].subs(r.rate, rate).subs(model.p["dry_width"], 0)
    a, b, c = sp.Poly(sp.expand(u_of_rate - r.command), rate).all_coeffs()
    return sp.Max(0, (-b + sp.sqrt(sp.Max(0, b**2 - 4 * a * c))) / (2 * a))


def ideal_rotors(model: SymbolicModel) -> SymbolicModel:
    """Rotors that follow their commands at once: the body feels the thrust, drag and gyroscopic moments of the
    steady rotor speeds Ω(u) of the held commands, and no rotor-acceleration reaction (the rotors spin at a fixed
    rate relative to the body, so the composite inertia stays that of `full`). The motor, ESC and rotor states
    still integrate as in `full`, only they no longer act on the body."""
    steady = {r.rate: steady_rate(model, k) for k, r in enumerate(model.rotors)}
    form = model.body_rate
    body = slice(0, 6)
    reduced = BodyRateForm(
        form.velocities[:6],
        form.mass_matrix[body, body],
        form.rigid_body[body, 0],
        form.gyroscopic[body, 0].xreplace(steady),
        form.gravity[body, 0],
        form.forces[body, 0].xreplace(steady),
    )
    leftover = reduced.forces.free_symbols & {s for r in model.rotors for s in (r.rate, r.current)}
    if leftover:
        raise ValueError(f"the body's generalized forces still hold {sorted(map(str, leftover))}")
    from quadsym.derive.mechanics.kinematics import quaternion_rotation
    from quadsym.derive.model import body_rows

    accel = solve_accelerations(reduced).xreplace(model.central).xreplace(model.ground)
    x = model.x
    rotation = quaternion_rotation(x.vector("qw", "qx", "qy", "qz"))
    v_dot, omega_dot = body_rows(accel, rotation, x.vector("wx", "wy", "wz"), model.centre)
    f = sp.Matrix(model.f)
    for k, name in enumerate(("vx", "vy", "vz")):
        f[x.group.index(name)] = v_dot[k]
    for k, name in enumerate(("wx", "wy", "wz")):
        f[x.group.index(name)] = omega_dot[k]
    return dataclasses.replace(model, f=f)
