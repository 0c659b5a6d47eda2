"""Every function quadsym emits, collected in one place (as acados does), built as CasADi SX."""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import sympy as sp

from quadsym.derive import actuation, mixer, trim
from quadsym.derive.codegen.casadi_printer import CasadiPrinter, sx_symbols
from quadsym.derive.controller import ControllerParts, build_controller
from quadsym.derive.generalized_forces import rotor_loads
from quadsym.derive.model import SymbolicModel


@dataclass(frozen=True)
class Emitted:
    """One function to emit, with a line on what it computes and the units of its outputs."""

    function: ca.Function
    doc: str


@dataclass
class ModelSymbols:
    x: ca.SX
    u: ca.SX
    p: ca.SX
    base: dict[sp.Symbol, ca.SX]  # each SymPy symbol's SX element

    @property
    def printer(self) -> CasadiPrinter:
        return self._printer

    def __post_init__(self) -> None:
        self._printer = CasadiPrinter(self.base)

    def printer_with(self, extra: dict[sp.Symbol, ca.SX]) -> CasadiPrinter:
        """A fresh printer where some symbols stand for other SX expressions."""
        return CasadiPrinter({**self.base, **extra})


def model_symbols(model: SymbolicModel) -> ModelSymbols:
    x, xs = sx_symbols("x", list(model.x))
    u, us = sx_symbols("u", list(model.u))
    p, ps = sx_symbols("p", model.params.symbols)
    return ModelSymbols(x, u, p, {**xs, **us, **ps})


def rk4(f: ca.Function, x: ca.SX, u: ca.SX, p: ca.SX, dt: ca.SX) -> ca.SX:
    """One classical Runge–Kutta step with u held."""
    k1 = f(x, u, p)
    k2 = f(x + dt / 2 * k1, u, p)
    k3 = f(x + dt / 2 * k2, u, p)
    k4 = f(x + dt * k3, u, p)
    return x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)


def build_functions(model: SymbolicModel) -> dict[str, Emitted]:
    s = model_symbols(model)
    x, u, p = s.x, s.u, s.p
    xdot = s.printer.matrix(model.f)
    dynamics = ca.Function("dynamics", [x, u, p], [xdot], ["x", "u", "p"], ["xdot"])
    dt = ca.SX.sym("dt")
    out: dict[str, Emitted] = {
        "dynamics": Emitted(dynamics, "ẋ = f(x, u, p)"),
        "jac_x": Emitted(
            ca.Function("jac_x", [x, u, p], [ca.densify(ca.jacobian(xdot, x))], ["x", "u", "p"], ["df_dx"]),
            "∂f/∂x, NX × NX, column-major",
        ),
        "jac_u": Emitted(
            ca.Function("jac_u", [x, u, p], [ca.densify(ca.jacobian(xdot, u))], ["x", "u", "p"], ["df_du"]),
            "∂f/∂u, NX × NU, column-major",
        ),
        "step": Emitted(
            ca.Function("step", [x, u, p, dt], [rk4(dynamics, x, u, p, dt)], ["x", "u", "p", "dt"], ["x_next"]),
            "one RK4 step of length dt with u held",
        ),
    }
    out.update(_actuation_functions(model, s))
    out["actuators"] = _rotor_functions(model, s)
    parts = ControllerParts(
        out["allocation"].function,
        out["thrust_to_command"].function,
        s.printer.expr(model.params["m"]),
        s.printer.expr(model.params["g"]),
    )
    out["controller"] = Emitted(
        build_controller(parts, p, model.n_rotors, [q.name for q in model.states]),
        "the paper's cascaded controller (eqs. 35-38): ESC commands and next controller state",
    )
    return out


def _actuation_functions(model: SymbolicModel, s: ModelSymbols) -> dict[str, Emitted]:
    p, n = s.p, model.n_rotors
    a = s.printer.matrix(mixer.mixer(model)).reshape((n, 4)).T  # row-major SymPy → 4 × n
    wrench = ca.SX.sym("wrench", 4)
    thrusts = ca.solve(a / s.printer.expr(model.params["k_F"]), wrench)
    squares = ca.solve(a, ca.vertcat(s.printer.expr(model.params["m"] * model.params["g"]), 0, 0, 0))
    rates = ca.sqrt(squares)
    actuator = trim.steady_actuator(model)
    rate_symbols = model.state("omega_")
    on_rates = s.printer_with(dict(zip(rate_symbols, ca.vertsplit(rates), strict=True)))
    steady = {k: on_rates.expr(v) for k, v in actuator.items()}
    values = {q.name: ca.SX(0) for q in model.states}
    values["qw"] = ca.SX(1)
    for i in range(n):
        values[f"omega_{i + 1}"] = rates[i]
        values[f"i_{i + 1}"] = steady[model.state("i_")[i]]
        values[f"U_{i + 1}"] = steady[model.state("U_")[i]]
    x_trim = ca.vertcat(*[values[q.name] for q in model.states])
    u_trim = ca.vertcat(*[steady[q.symbol] for q in model.inputs])
    force, command = trim.thrust_to_command(model)
    f_sx = ca.SX.sym("F", n)
    per_rotor = [s.printer_with({force: ca.fmax(f_sx[i], 0)}).expr(command) for i in range(n)]
    return {
        "mixer": Emitted(
            ca.Function("mixer", [p], [a], ["p"], ["A"]),
            "A with [F_B, M_x, M_y, M_z] = A·[Ω_i²] (eq. 20), 4 × NU column-major",
        ),
        "allocation": Emitted(
            ca.Function("allocation", [wrench, p], [thrusts], ["wrench", "p"], ["F"]),
            "rotor thrusts (N) for a wanted [F_B, M_x, M_y, M_z]: the mixer inverted",
        ),
        "hover_trim": Emitted(
            ca.Function("hover_trim", [p], [x_trim, u_trim], ["p"], ["x", "u"]),
            "hover equilibrium at the origin: state and ESC commands",
        ),
        "thrust_to_command": Emitted(
            ca.Function("thrust_to_command", [f_sx, p], [ca.vertcat(*per_rotor)], ["F", "p"], ["u"]),
            "steady-state ESC command for each rotor's wanted thrust (N)",
        ),
    }


def _rotor_functions(model: SymbolicModel, s: ModelSymbols) -> Emitted:
    """Each rotor's loads and its motor and ESC rates, from rotor speeds, currents, voltages and commands:
    what a physics engine that moves the rigid bodies itself needs of the model (eqs. 15, 27, 30-34)."""
    n = model.n_rotors
    rates, currents, voltages = model.state("omega_"), model.state("i_"), model.state("U_")
    commands = [q.symbol for q in model.inputs]
    vectors = {name: ca.SX.sym(name, n) for name in ("omega", "i", "U", "u")}
    printer = s.printer_with(
        {
            sym: vectors[name][k]
            for name, group in (("omega", rates), ("i", currents), ("U", voltages), ("u", commands))
            for k, sym in enumerate(group)
        }
    )
    loads = [rotor_loads(model.params, w, i) for w, i in zip(rates, currents, strict=True)]
    rows = {
        "thrust": [load.thrust for load in loads],
        "drag": [load.drag for load in loads],
        "shaft": [load.motor - load.friction for load in loads],
        "di_dt": [
            actuation.current_rate(model.params, U, i, w) for U, i, w in zip(voltages, currents, rates, strict=True)
        ],
        "dU_dt": [actuation.voltage_rate(model.params, U, u) for U, u in zip(voltages, commands, strict=True)],
    }
    outputs = [printer.matrix(exprs) for exprs in rows.values()]
    function = ca.Function("actuators", [*vectors.values(), s.p], outputs, [*vectors, "p"], list(rows))
    return Emitted(function, "per rotor: thrust (N), drag torque (N·m), shaft torque k_t·i − M_st (N·m), di/dt, dU/dt")
