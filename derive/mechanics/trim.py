"""Steady states solved from the model: the hover trim and the thrust → ESC command inverse."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import sympy as sp

from quadsym.derive.mechanics import actuators, battery, first_order
from quadsym.derive.mechanics.mixer import ground_at, hover_wrench, mixer
from quadsym.runtime.spec.quantities import Group

if TYPE_CHECKING:
    from quadsym.derive.model import SymbolicModel


def steady_actuator(model: SymbolicModel) -> dict[sp.Symbol, sp.Expr]:
    """i_i, U_i, u_i in terms of Ω_i where Ω̇_i = i̇_i = U̇_i = 0 (eqs. 33-34) and the body is at rest; u_i for
    the ESC's nominal k_esc·u (what the controller's eq. 38 assumes; battery_trim gives u on a battery)."""
    rotors = model.rotors
    if model.layout.first_order:  # the speed rests where ω_ref(u) = Ω
        return {r.command: first_order.steady_command(model.p, r.rate) for r in rotors}
    # The rotor rows of M·ν̇ = Q − c at ν̇ = 0: in `full` f's rotor rows also hold the body's ω̇.
    form = model.body_rate
    rotor_rows = list(form.residual(sp.zeros(len(form.velocities), 1))[6:, 0])
    solution: dict[sp.Symbol, sp.Expr] = {}
    for rows, unknowns in (
        (rotor_rows, [r.current for r in rotors]),
        (model.rows("i"), [r.voltage for r in rotors]),
        ([actuators.voltage_rate(model.p, r.voltage, r.command) for r in rotors], [r.command for r in rotors]),
    ):
        a, b = sp.linear_eq_to_matrix([row.subs(solution) for row in rows], unknowns)
        solution.update({k: sp.factor_terms(sp.expand(v)) for k, v in zip(unknowns, a.LUsolve(b), strict=True)})
    return solution


def thrust_to_command(model: SymbolicModel) -> tuple[sp.Symbol, sp.Expr]:
    """u(F): the steady ESC command that makes one rotor give thrust F (rotor 1's row)."""
    thrust = sp.Symbol("F", nonnegative=True)
    rotor = model.rotors[0]
    command = steady_actuator(model)[rotor.command]
    return thrust, command.subs(rotor.rate, sp.sqrt(thrust / model.p["k_F"]))


def battery_trim(model: SymbolicModel) -> tuple[list[sp.Expr], dict[str, sp.Expr]]:
    """On a battery at its initial charge, the ESC commands u_i = U_i/V that hold the voltages U_i at the currents
    i_i (their symbols), and the pack's steady states: V from V = E − (r0 + r1)·(Σ U_i·i_i/V + aux), its larger
    root; v1 = r1·I, the RC pair at rest (the charge itself runs down slowly)."""
    p, rotors = model.p, model.rotors
    e = p["cells"] * battery.open_circuit_voltage(p, p["soc0"], model.layout.ocv_points)
    power = sum((r.voltage * r.current for r in rotors), sp.Integer(0))
    resistance = p["r0"] + p["r1"]
    drop = e - resistance * p["aux_current"]
    volts = (drop + sp.sqrt(drop**2 - 4 * resistance * power)) / 2
    current = power / volts + p["aux_current"]
    return [r.voltage / volts for r in rotors], {"soc": p["soc0"], "v1": p["r1"] * current}


def hover_state(
    states: Group,
    rates: Sequence[Any],
    currents: Sequence[Any],
    voltages: Sequence[Any],
    others: dict[str, Any] | None = None,
) -> list[Any]:
    """The hover state vector above the origin, level, for any algebra's numbers: every state 0 but the
    quaternion's scalar part, the rotors' and `others` (the battery's, the altitude z) by name; no currents and
    voltages for a first-order rotor."""
    values: list[Any] = [0] * len(states)
    values[states.index("qw")] = 1
    for family, numbers in (("omega", rates), ("i", currents), ("U", voltages)):
        if family != "omega" and not len(numbers):
            continue
        for k, value in zip(states.family(family), numbers, strict=True):
            values[k] = value
    for name, value in (others or {}).items():
        values[states.index(name)] = value
    return values


@dataclass(frozen=True)
class Trim:
    rates: list[float]  # rad/s
    currents: list[float]  # A
    voltages: list[float]  # V
    commands: list[float]  # 1
    others: dict[str, float] = field(default_factory=dict)  # the battery's states, by name

    def state(self, states: Group) -> list[float]:
        return [float(v) for v in hover_state(states, self.rates, self.currents, self.voltages, self.others)]


def hover_squares(
    model: SymbolicModel, values: dict[sp.Symbol, float] | None = None, altitude: sp.Expr = sp.S.Zero
) -> sp.Matrix:
    """Ω_i² of level hover with the origin at `altitude` (in ground effect where the frame has it): the weight
    carried, no lateral force and no moment; the mixer solved (its minimum-norm solution for more rotors than
    rows), with numbers if given."""
    a = mixer(model, ground_at(model, altitude))
    wrench = hover_wrench(model)
    if values is not None:
        a, wrench = a.subs(values), wrench.subs(values)
    return (a.inv() if a.shape[0] == a.shape[1] else a.pinv()) * wrench


def hover_trim(model: SymbolicModel, values: dict[str, float] | None = None, altitude: float = 0.0) -> Trim:
    numbers = {model.p[k]: v for k, v in (values or model.defaults).items()}
    squares = hover_squares(model, numbers, sp.Float(altitude))
    rates = {r.rate: sp.sqrt(w) for r, w in zip(model.rotors, squares, strict=True)}
    actuator = steady_actuator(model)
    rotors = model.rotors
    bldc = model.layout.bldc
    steady = {s: actuator[s].subs(rates).subs(numbers) for r in rotors for s in (r.current, r.voltage) if bldc}

    def number(e: sp.Expr) -> float:
        return float(e.subs(steady).subs(rates).subs(numbers))

    commands = [actuator[r.command] for r in rotors]
    others: dict[str, sp.Expr] = {}
    if model.layout.battery:
        commands, others = battery_trim(model)
    return Trim(
        [float(r) for r in rates.values()],
        [number(steady[r.current]) for r in rotors if bldc],
        [number(steady[r.voltage]) for r in rotors if bldc],
        [number(c) for c in commands],
        {k: number(v) for k, v in others.items()},
    )
