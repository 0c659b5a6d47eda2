"""Steady states solved from the model: the hover trim and the thrust → ESC command inverse."""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from quadsym.derive.mixer import mixer
from quadsym.derive.model import SymbolicModel


def _rows(model: SymbolicModel, prefix: str) -> list[sp.Expr]:
    names = [q.name for q in model.states]
    return [model.f[names.index(s.name)] for s in model.state(prefix)]


def steady_actuator(model: SymbolicModel) -> dict[sp.Symbol, sp.Expr]:
    """i_i, U_i, u_i in terms of Ω_i where Ω̇_i = i̇_i = U̇_i = 0 (eqs. 33-34) and the body is at rest."""
    currents, voltages, commands = model.state("i_"), model.state("U_"), [q.symbol for q in model.inputs]
    # The rotor rows of M·ν̇ = Q − c at ν̇ = 0: in `full` f's rotor rows also hold the body's ω̇.
    form = model.body_rate
    rotor_rows = list(form.residual(sp.zeros(len(form.velocities), 1))[6:, 0])
    solution: dict[sp.Symbol, sp.Expr] = {}
    for rows, unknowns in (
        (rotor_rows, currents),
        (_rows(model, "i_"), voltages),
        (_rows(model, "U_"), commands),
    ):
        a, b = sp.linear_eq_to_matrix([r.subs(solution) for r in rows], unknowns)
        solution.update({k: sp.factor_terms(sp.expand(v)) for k, v in zip(unknowns, a.LUsolve(b))})
    return solution


def thrust_to_command(model: SymbolicModel) -> tuple[sp.Symbol, sp.Expr]:
    """u(F): the steady ESC command that makes one rotor give thrust F (rotor 1's row)."""
    thrust = sp.Symbol("F", nonnegative=True)
    rate = model.state("omega_")[0]
    command = steady_actuator(model)[model.inputs[0].symbol]
    return thrust, command.subs(rate, sp.sqrt(thrust / model.params["k_F"]))


@dataclass(frozen=True)
class Trim:
    rates: list[float]  # rad/s
    currents: list[float]  # A
    voltages: list[float]  # V
    commands: list[float]  # 1

    def state(self, model: SymbolicModel) -> list[float]:
        """The full hover state vector at the origin, level."""
        values = {q.name: 0.0 for q in model.states}
        values["qw"] = 1.0
        for i in range(model.n_rotors):
            values[f"omega_{i + 1}"] = self.rates[i]
            values[f"i_{i + 1}"] = self.currents[i]
            values[f"U_{i + 1}"] = self.voltages[i]
        return [values[q.name] for q in model.states]


def hover_squares(model: SymbolicModel, values: dict[sp.Symbol, float] | None = None) -> sp.Matrix:
    """Ω_i² of hover: the weight balanced and no moment, the mixer solved (with numbers if given)."""
    a = mixer(model)
    wrench = sp.Matrix([model.params["m"] * model.params["g"], 0, 0, 0])
    if values is not None:
        a, wrench = a.subs(values), wrench.subs(values)
    return (a.inv() if a.shape[0] == a.shape[1] else a.pinv()) * wrench


def hover_trim(model: SymbolicModel, values: dict[str, float] | None = None) -> Trim:
    numbers = {model.params[k]: v for k, v in (values or model.defaults).items()}
    rates = {r: sp.sqrt(w) for r, w in zip(model.state("omega_"), hover_squares(model, numbers))}
    actuator = steady_actuator(model)

    def pick(symbols: list[sp.Symbol]) -> list[float]:
        return [float(actuator[s].subs(rates).subs(numbers)) for s in symbols]

    return Trim(
        [float(r) for r in rates.values()],
        pick(model.state("i_")),
        pick(model.state("U_")),
        pick([q.symbol for q in model.inputs]),
    )
