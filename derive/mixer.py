"""The mixer (eq. 20) from the generalized forces, and the allocation as its inverse (eq. 37)."""

from __future__ import annotations

import sympy as sp

from quadsym.derive.model import SymbolicModel

WRENCH = ("F_B", "M_x", "M_y", "M_z")


def _wrench_at_rest(model: SymbolicModel) -> sp.Matrix:
    """[F_B, M_x, M_y, M_z] in body axes, level attitude: the body rows of Q."""
    level = {model.state("qw")[0]: 1, **{s: 0 for s in model.state("qx") + model.state("qy") + model.state("qz")}}
    q = model.body_rate.forces
    return sp.Matrix([q[2], q[3], q[4], q[5]]).subs(level)


def mixer(model: SymbolicModel) -> sp.Matrix:
    """∂(F_B, M)/∂(Ω_i²): eq. 20 for the paper's frame."""
    squares = sp.symbols(f"w1:{model.n_rotors + 1}", positive=True)
    rates = model.state("omega_")
    wrench = _wrench_at_rest(model).subs({r: sp.sqrt(w) for r, w in zip(rates, squares)})
    return wrench.jacobian(squares)


def thrust_mixer(model: SymbolicModel) -> sp.Matrix:
    """∂(F_B, M)/∂F_i with F_i = k_F·Ω_i²."""
    return mixer(model) / model.params["k_F"]


def allocation(model: SymbolicModel, values: dict[sp.Symbol, sp.Expr] | None = None) -> sp.Matrix:
    """Rotor thrusts from a wanted (F_B, M): the inverse of the thrust mixer (erratum 3).

    `values` substitutes positions or numbers first; the general symbolic inverse is large, so
    generated code solves the mixer at run time instead.
    """
    a = thrust_mixer(model)
    if values is not None:
        a = a.subs(values)
    inverse = a.inv() if a.shape[0] == a.shape[1] else a.pinv()
    return inverse.applyfunc(sp.simplify)


def paper_positions(model: SymbolicModel, d: sp.Expr, h: sp.Expr) -> dict[sp.Symbol, sp.Expr]:
    """The rotor positions of conventions.md §2 in terms of arm length d and height h."""
    corners = [(-1, 1), (1, 1), (1, -1), (-1, -1)]
    out: dict[sp.Symbol, sp.Expr] = {}
    for i, (sx, sy) in enumerate(corners, 1):
        out[model.params[f"rx_{i}"]] = sx * d / 2
        out[model.params[f"ry_{i}"]] = sy * d / 2
        out[model.params[f"rz_{i}"]] = h
    return out


def paper_eq20(d: sp.Expr, k_f: sp.Expr, k_m: sp.Expr) -> sp.Matrix:
    """Eq. 20 as printed, with the total thrust row of eq. 13."""
    return sp.Matrix(
        [
            [k_f, k_f, k_f, k_f],
            [d / 2 * k_f, d / 2 * k_f, -d / 2 * k_f, -d / 2 * k_f],
            [d / 2 * k_f, -d / 2 * k_f, -d / 2 * k_f, d / 2 * k_f],
            [k_m, -k_m, k_m, -k_m],
        ]
    )


def paper_eq37(d: sp.Expr, k_m: sp.Expr) -> sp.Matrix:
    """Eq. 37 as printed."""
    q = sp.Rational(1, 4)
    return sp.Matrix(
        [
            [q, 1 / d, 1 / d, 1 / (4 * k_m)],
            [q, 1 / d, -1 / d, -1 / (4 * k_m)],
            [q, -1 / d, -1 / d, 1 / (4 * k_m)],
            [q, -1 / d, 1 / d, -1 / (4 * k_m)],
        ]
    )
