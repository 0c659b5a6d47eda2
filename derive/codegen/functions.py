"""Every function quadsym emits for a model, built once as CasADi SX (as acados collects its functions).

Each takes and returns the quantity tables' groups by their symbols: x, u, d, p, so a new group is a new argument
here and nowhere else. Control laws are emitted beside the model from these functions (law.py)."""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import sympy as sp

from quadsym.derive.codegen.context import Emitted
from quadsym.derive.codegen.sympy_to_casadi import CasadiPrinter, sx_symbols
from quadsym.derive.mechanics import actuators, battery, first_order, loads, mixer, trim
from quadsym.derive.mechanics.air import body_drag, ground_factor, rotor_drag
from quadsym.derive.model import SymbolicModel
from quadsym.runtime.spec.quantities import Group


@dataclass
class ModelSymbols:
    x: ca.SX
    u: ca.SX
    d: ca.SX
    p: ca.SX
    base: dict[sp.Symbol, ca.SX]  # each SymPy symbol's SX element

    def printer(self, extra: dict[sp.Symbol, ca.SX] | None = None) -> CasadiPrinter:
        """A printer where the model's symbols (and some others) stand for SX expressions."""
        return CasadiPrinter({**self.base, **(extra or {})})


def model_symbols(model: SymbolicModel) -> ModelSymbols:
    parts = {name: sx_symbols(name, getattr(model, name).symbols) for name in ("x", "u", "d", "p")}
    base = {s: e for _, mapping in parts.values() for s, e in mapping.items()}
    return ModelSymbols(*(parts[name][0] for name in ("x", "u", "d", "p")), base)


def rk4(f: ca.Function, x: ca.SX, u: ca.SX, d: ca.SX, p: ca.SX, dt: ca.SX) -> ca.SX:
    """One classical Runge–Kutta step with u and d held."""
    k1 = f(x, u, d, p)
    k2 = f(x + dt / 2 * k1, u, d, p)
    k3 = f(x + dt / 2 * k2, u, d, p)
    k4 = f(x + dt * k3, u, d, p)
    return x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)


def attitude_function(states: Group) -> ca.Function:
    """φ, θ, ψ of R = Rz·Ry·Rx from the state's unit quaternion (qw, qx, qy, qz)."""
    x = ca.SX.sym("x", len(states))
    w, qx, qy, qz = (x[states.index(n)] for n in ("qw", "qx", "qy", "qz"))
    phi = ca.atan2(2 * (qy * qz + w * qx), 1 - 2 * (qx * qx + qy * qy))
    theta = ca.asin(ca.fmin(ca.fmax(2 * (w * qy - qx * qz), -1), 1))
    psi = ca.atan2(2 * (qx * qy + w * qz), 1 - 2 * (qy * qy + qz * qz))
    return ca.Function("attitude", [x], [ca.vertcat(phi, theta, psi)], ["x"], ["euler"])


def ground_function(states: Group) -> ca.Function:
    """The ground: the vehicle cannot sink below z = 0; there it stops sinking and sliding."""
    x = ca.SX.sym("x", len(states))
    z, vx, vy, vz = (states.index(n) for n in ("z", "vx", "vy", "vz"))
    below = x[z] < 0
    out = [x[i] for i in range(len(states))]
    out[z] = ca.if_else(below, 0, x[z])
    out[vz] = ca.if_else(below, ca.fmax(x[vz], 0), x[vz])
    out[vx] = ca.if_else(below, 0, x[vx])
    out[vy] = ca.if_else(below, 0, x[vy])
    return ca.Function("ground", [x], [ca.vertcat(*out)], ["x"], ["x_ground"])


def build_functions(model: SymbolicModel, groups: dict[str, Group]) -> dict[str, Emitted]:
    s = model_symbols(model)
    x, u, d, p = s.x, s.u, s.d, s.p
    xdot = s.printer().matrix(model.f)
    args, names = [x, u, d, p], ["x", "u", "d", "p"]
    dynamics = ca.Function("dynamics", args, [xdot], names, ["xdot"])
    dt = ca.SX.sym("dt")
    out: dict[str, Emitted] = {
        "dynamics": Emitted(dynamics, "ẋ = f(x, u, d, p); returns 1 where an output is not finite", {"xdot": "x"}),
        "jac_x": Emitted(
            ca.Function("jac_x", args, [ca.densify(ca.jacobian(xdot, x))], names, ["df_dx"]),
            "∂f/∂x, NX × NX, column-major",
        ),
        "jac_u": Emitted(
            ca.Function("jac_u", args, [ca.densify(ca.jacobian(xdot, u))], names, ["df_du"]),
            "∂f/∂u, NX × NU, column-major",
        ),
        "dynamics_jvp": Emitted(
            _jvp(dynamics, args, names, 3),
            "ẋ's directional derivative (∂f/∂x)·dx + (∂f/∂u)·du + (∂f/∂d)·dd, by CasADi's forward mode",
            {"dxdot": "x"},
        ),  # fmt: skip
        "step": Emitted(
            ca.Function("step", [*args, dt], [rk4(dynamics, x, u, d, p, dt)], [*names, "dt"], ["x_next"]),
            "one RK4 step of length dt with u and d held",
            {"x_next": "x"},
        ),
        "attitude": Emitted(
            attitude_function(groups["x"]),
            "Z-Y-X Euler angles φ, θ, ψ (rad) of the state's quaternion",
            {"euler": "euler"},
        ),
        "attitude_jvp": Emitted(
            _jvp(attitude_function(groups["x"]), [x], ["x"], 1),
            "the Euler angles' directional derivative (∂(φ, θ, ψ)/∂x)·dx",
            {"deuler": "euler"},
        ),
        "ground": Emitted(
            ground_function(groups["x"]),
            "the ground: below z = 0 the vehicle is put back on it, at rest horizontally and not sinking",
            {"x_ground": "x"},
        ),
    }
    out.update(_actuation_functions(model, s))
    if model.layout.battery:
        out["battery"] = _battery_function(model, s)
    # MuJoCo's rotor kernel (runtime/flight/mujoco.py)
    out["actuators"] = _rotor_functions(model, s) if model.layout.bldc else _first_order_functions(model, s)
    return out


def _jvp(f: ca.Function, args: list[ca.SX], names: list[str], n_seeded: int) -> ca.Function:
    """f's output times a direction in its first n_seeded inputs (seeds d<name>, outputs d<output>)."""
    seeds = [ca.SX.sym(f"d{n}", a.shape[0]) for a, n in zip(args[:n_seeded], names[:n_seeded], strict=True)]
    (out,) = f.call(args)
    tangent = ca.jtimes(out, ca.vertcat(*args[:n_seeded]), ca.vertcat(*seeds))
    return ca.Function(
        f"{f.name()}_jvp", [*args, *seeds], [tangent], [*names, *(f"d{n}" for n in names[:n_seeded])],
        [f"d{f.name_out(0)}"],
    )  # fmt: skip


def solve_least_norm(a: ca.SX, b: ca.SX) -> ca.SX:
    """x with a·x = b: the solution for a square a, the minimum-norm one (aᵀ·(a·aᵀ)⁻¹·b) for a wide one."""
    if a.shape[0] == a.shape[1]:
        return ca.solve(a, b)
    return a.T @ ca.solve(a @ a.T, b)


def _actuation_functions(model: SymbolicModel, s: ModelSymbols) -> dict[str, Emitted]:
    p, n = s.p, model.n_rotors
    printer = s.printer()
    rows = mixer.rows(model)
    a = printer.matrix(mixer.mixer(model)).reshape((n, len(rows))).T  # row-major SymPy → rows × n
    b = printer.matrix(mixer.thrust_mixer(model)).reshape((n, 4)).T
    wrench = ca.SX.sym("wrench", 4)
    thrusts = solve_least_norm(b, wrench)
    altitude = ca.SX.sym("z")
    x_trim, u_trim = _hover_trim(model, s, a, altitude)
    force, command = trim.thrust_to_command(model)
    f_sx = ca.SX.sym("F", n)
    per_rotor = [s.printer({force: ca.fmax(f_sx[i], 0)}).expr(command) for i in range(n)]
    return {
        "mixer": Emitted(
            ca.Function("mixer", [p], [a, b], ["p"], ["A", "B"]),
            f"A with [{', '.join(rows)}] = A·[Ω_i²] (eq. 20), {len(rows)} × NU; B with [F_B, M_x, M_y, M_z] = B·[F_i],"
            " F_B along the rotors' mean axis, 4 × NU (what the allocation inverts); both column-major",
        ),
        "allocation": Emitted(
            ca.Function("allocation", [wrench, p], [thrusts], ["wrench", "p"], ["F"]),
            "rotor thrusts (N) for a wanted [F_B, M_x, M_y, M_z]: B inverted (its minimum-norm inverse for more"
            " than four rotors)",
        ),
        "hover_trim": Emitted(
            ca.Function("hover_trim", [altitude, p], [x_trim, u_trim], ["z", "p"], ["x", "u"]),
            "the hover equilibrium, level, with the origin at altitude z above (0, 0) (in ground effect where the"
            " frame has it): state and ESC commands",
            {"x": "x", "u": "u"},
        ),
        "thrust_to_command": Emitted(
            ca.Function("thrust_to_command", [f_sx, p], [ca.vertcat(*per_rotor)], ["F", "p"], ["u"]),
            "the steady-state ESC command for each rotor's wanted thrust (N)",
            {"u": "u"},
        ),
    }


def _battery_function(model: SymbolicModel, s: ModelSymbols) -> Emitted:
    """The pack's terminal voltage and current at a state and commands."""
    p, rotors, x = model.p, model.rotors, model.x
    current = battery.pack_current(p, [r.command for r in rotors], [r.current for r in rotors])
    volts = battery.terminal_voltage(p, x["soc"], x["v1"], current, model.layout.ocv_points)
    pack = s.printer().matrix(sp.Matrix([volts, current]))
    return Emitted(
        ca.Function("battery", [s.x, s.u, s.p], [pack], ["x", "u", "p"], ["pack"]),
        "the battery's terminal voltage V_batt and current I_batt",
        {"pack": "pack"},
    )


def _hover_trim(model: SymbolicModel, s: ModelSymbols, a: ca.SX, altitude: ca.SX) -> tuple[ca.SX, ca.SX]:
    """The hover state and commands level above the origin at `altitude`: the mixer there (in ground effect where
    the frame has it) solved for the weight, the actuators' steady state, and on a battery its commands and
    states."""
    n, rotors = model.n_rotors, model.rotors
    if model.ground:
        height = sp.Symbol("altitude", real=True)
        at = s.printer({height: altitude}).matrix(mixer.mixer(model, mixer.ground_at(model, height)))
        a = at.reshape((n, a.shape[0])).T
    rates = ca.vertsplit(ca.sqrt(solve_least_norm(a, s.printer().matrix(mixer.hover_wrench(model)))))
    actuator = trim.steady_actuator(model)
    on_rates = s.printer(dict(zip([r.rate for r in rotors], rates, strict=True)))
    steady = {k: on_rates.expr(v) for k, v in actuator.items()}
    bldc = model.layout.bldc
    currents = [steady[r.current] for r in rotors if bldc]
    voltages = [steady[r.voltage] for r in rotors if bldc]
    commands, others = [steady[r.command] for r in rotors], {}
    if model.layout.battery:
        symbolic, pack = trim.battery_trim(model)
        known = s.printer({r.current: c for r, c in zip(rotors, currents, strict=True)})
        known.memo.update({r.voltage: v for r, v in zip(rotors, voltages, strict=True)})
        commands = [known.expr(c) for c in symbolic]
        others = {name: known.expr(e) for name, e in pack.items()}
    others["z"] = altitude
    x_trim = ca.vertcat(*trim.hover_state(model.x.group, rates, currents, voltages, others))
    return x_trim, ca.vertcat(*commands)


def _engine_air(model: SymbolicModel) -> tuple[list[sp.Matrix], list[sp.Symbol], sp.Matrix]:
    """The symbols of what an engine measures itself: the air velocity at each hub and at the centre of mass (body
    axes) and each hub's height."""
    air = [sp.Matrix(sp.symbols(f"air_{r.index}_0:3", real=True)) for r in model.rotors]
    heights = [sp.Symbol(f"height_{r.index}", real=True) for r in model.rotors]
    return air, heights, sp.Matrix(sp.symbols("air_c0:3", real=True))


def _hub_forces(model: SymbolicModel, air: list[sp.Matrix], heights: list[sp.Symbol]) -> list[sp.Expr]:
    """Each hub's force from the engine's air and heights: thrust with the ground effect (and a first-order rotor's
    axial-speed scaling), plus the rotor's drag (eq. 15)."""
    p, layout, out = model.p, model.layout, []
    for r, a, h in zip(model.rotors, air, heights, strict=True):
        drag = rotor_drag(p, r.axis, r.rate, a) if layout.aerodynamics else None
        factor = ground_factor(p, h) if layout.ground_effect else sp.Integer(1)
        if layout.thrust_scaling:
            factor = factor * first_order.thrust_scale(p, r.axis, a)
        out += list(loads.hub_force(p, r, drag, factor))
    return out


def _first_order_functions(model: SymbolicModel, s: ModelSymbols) -> Emitted:
    """A first-order rotor's kernel for an engine: from its speeds, commands and its own air and heights, each hub's
    force, each rotor's drag torque, the speeds' rates (the lag) and the body's drag."""
    n, p = model.n_rotors, model.p
    vectors = {
        name: ca.SX.sym(name, size)
        for name, size in (("omega", n), ("u", n), ("air", 3 * n), ("height", n), ("air_c", 3))
    }
    air, heights, air_c = _engine_air(model)
    symbols = {r.rate: vectors["omega"][k] for k, r in enumerate(model.rotors)}
    symbols |= {r.command: vectors["u"][k] for k, r in enumerate(model.rotors)}
    symbols |= {a[k]: vectors["air"][3 * i + k] for i, a in enumerate(air) for k in range(3)}
    symbols |= {h: vectors["height"][i] for i, h in enumerate(heights)}
    symbols |= {air_c[k]: vectors["air_c"][k] for k in range(3)}
    printer = s.printer(symbols)
    body = body_drag(p, air_c) if model.layout.aerodynamics else sp.zeros(3, 1)
    rows = {
        "force": _hub_forces(model, air, heights),
        "drag": [loads.drag_magnitude(p, r) for r in model.rotors],
        "rate": [first_order.rate_row(p, r.rate, r.command) for r in model.rotors],
        "body_force": list(body),
    }
    outputs = [printer.matrix(exprs) for exprs in rows.values()]
    function = ca.Function("actuators", [*vectors.values(), s.p], outputs, [*vectors, "p"], list(rows))
    return Emitted(
        function,
        "per first-order rotor from the engine's own speeds, commands, hub air velocities (body axes, 3 per rotor),"
        " hub heights and the air velocity at the centre of mass: the hub force (N, body axes), drag torque (N·m),"
        " the speed's rate (rad/s², its lag); the body drag (N, body axes)",
    )


def _rotor_functions(model: SymbolicModel, s: ModelSymbols) -> Emitted:
    """What a physics engine that moves the rigid bodies itself needs of the model, from its own rotor speeds,
    currents, voltages, commands, the air velocities (body axes) at the hubs and the centre of mass and the hubs'
    heights: each hub's force (thrust along the axis with the ground effect, and the rotor's drag), each rotor's
    drag and shaft torques, the body's drag, and the motor, ESC and battery rates (eqs. 15, 27, 30-34)."""
    n, layout, p = model.n_rotors, model.layout, model.p
    battery_states = [model.x[name] for name in ("soc", "v1")] if layout.battery else []
    vectors = {
        name: ca.SX.sym(name, size)
        for name, size in (("omega", n), ("i", n), ("U", n), ("u", n), ("air", 3 * n), ("height", n), ("air_c", 3))
    }
    vectors["battery"] = ca.SX.sym("battery", len(battery_states))
    rotors = model.rotors
    symbols = {
        sym: vectors[name][k]
        for k, r in enumerate(rotors)
        for name, sym in (("omega", r.rate), ("i", r.current), ("U", r.voltage), ("u", r.command))
    }
    symbols |= {sym: vectors["battery"][k] for k, sym in enumerate(battery_states)}
    air, heights, air_c = _engine_air(model)
    symbols |= {a[k]: vectors["air"][3 * i + k] for i, a in enumerate(air) for k in range(3)}
    symbols |= {h: vectors["height"][i] for i, h in enumerate(heights)}
    symbols |= {air_c[k]: vectors["air_c"][k] for k in range(3)}
    printer = s.printer(symbols)
    forces = _hub_forces(model, air, heights)
    body = body_drag(p, air_c) if layout.aerodynamics else sp.zeros(3, 1)
    esc_rows = model.rows("U")
    own = list(model.f[len(model.f) - len(battery_states) :, 0]) if battery_states else []
    rows = {
        "force": forces,
        "drag": [loads.drag_magnitude(p, r) for r in rotors],
        "shaft": [loads.shaft(p, r).magnitude for r in rotors],
        "di_dt": [actuators.current_rate(p, r.voltage, r.current, r.rate) for r in rotors],
        "dU_dt": esc_rows,
        "body_force": list(body),
        "battery_rate": own,
    }
    outputs = [printer.matrix(exprs) if exprs else ca.SX(0, 1) for exprs in rows.values()]
    function = ca.Function("actuators", [*vectors.values(), s.p], outputs, [*vectors, "p"], list(rows))
    return Emitted(
        function,
        "per rotor from the engine's own speeds, currents, voltages, commands, hub air velocities (body axes, 3 per"
        " rotor), hub heights, the air velocity at the centre of mass and the battery's states: the hub force (N,"
        " body axes), drag torque (N·m), shaft torque k_t·i − M_st (N·m), di/dt, dU/dt; the body drag (N, body"
        " axes) and the battery's rates",
    )
