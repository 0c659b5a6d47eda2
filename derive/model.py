"""The symbolic model ẋ = f(x, u, p): named states, inputs and parameters with units."""

from __future__ import annotations

import time
from dataclasses import dataclass

import sympy as sp

from quadsym.derive import actuation
from quadsym.derive.equations_of_motion import BodyRateForm, body_rate_form, solve_accelerations
from quadsym.derive.frame import Frame, load_frame
from quadsym.derive.inertia import MassProperties, mass_properties
from quadsym.derive.kinematics import quaternion_rate, quaternion_rotation
from quadsym.derive.model_variant import Variant
from quadsym.derive.parameters import Parameters, Quantity, default_values, parameters


def _quantity(name: str, unit: str, description: str) -> Quantity:
    return Quantity(sp.Symbol(name, real=True), unit, description)


def state_quantities(n: int) -> list[Quantity]:
    qs = [_quantity(a, "m", f"position {a}, world ENU") for a in "xyz"]
    qs += [_quantity(f"v{a}", "m/s", f"velocity {a}, world") for a in "xyz"]
    qs += [_quantity(f"q{a}", "1", f"attitude quaternion {a}, body→world") for a in "wxyz"]
    qs += [_quantity(f"w{a}", "rad/s", f"angular velocity {a}, body FLU") for a in "xyz"]
    qs += [_quantity(f"omega_{i}", "rad/s", f"rotor {i} speed") for i in range(1, n + 1)]
    qs += [_quantity(f"i_{i}", "A", f"motor {i} current") for i in range(1, n + 1)]
    qs += [_quantity(f"U_{i}", "V", f"ESC {i} voltage") for i in range(1, n + 1)]
    return qs


def input_quantities(n: int) -> list[Quantity]:
    return [_quantity(f"u_{i}", "1", f"ESC {i} command in [0, 1]") for i in range(1, n + 1)]


@dataclass
class SymbolicModel:
    """Everything derived for one frame and variant, ready for code generation."""

    frame: Frame
    variant: Variant
    states: list[Quantity]
    inputs: list[Quantity]
    params: Parameters
    defaults: dict[str, float]
    mass: MassProperties
    body_rate: BodyRateForm
    f: sp.Matrix
    seconds: float = 0.0  # how long the derivation took

    @property
    def n_rotors(self) -> int:
        return len(self.frame.rotors)

    @property
    def x(self) -> sp.Matrix:
        return sp.Matrix([q.symbol for q in self.states])

    @property
    def u(self) -> sp.Matrix:
        return sp.Matrix([q.symbol for q in self.inputs])

    @property
    def p(self) -> sp.Matrix:
        return sp.Matrix(self.params.symbols)

    def state(self, prefix: str) -> list[sp.Symbol]:
        """States whose names start with prefix, e.g. 'omega_' or 'q'."""
        return [q.symbol for q in self.states if q.name.startswith(prefix)]

    @property
    def default_vector(self) -> list[float]:
        return [self.defaults[q.name] for q in self.params.quantities]


def derive_model(frame: Frame | None = None, variant: Variant = Variant.FULL) -> SymbolicModel:
    start = time.perf_counter()
    frame = frame or load_frame()
    n = len(frame.rotors)
    params = parameters(n)
    states, inputs = state_quantities(n), input_quantities(n)
    sym = {q.name: q.symbol for q in states + inputs}
    v = sp.Matrix([sym[f"v{a}"] for a in "xyz"])
    quat = sp.Matrix([sym[f"q{a}"] for a in "wxyz"])
    omega = sp.Matrix([sym[f"w{a}"] for a in "xyz"])
    rates = [sym[f"omega_{i}"] for i in range(1, n + 1)]
    currents = [sym[f"i_{i}"] for i in range(1, n + 1)]
    voltages = [sym[f"U_{i}"] for i in range(1, n + 1)]
    commands = [sym[f"u_{i}"] for i in range(1, n + 1)]
    form = body_rate_form(params, frame.spins, quaternion_rotation(quat), v, omega, rates, currents, variant)
    accel = solve_accelerations(form)
    f = sp.Matrix.vstack(
        v,
        accel[0:3, 0],
        quaternion_rate(quat, omega),
        accel[3:6, 0],
        accel[6:, 0],
        sp.Matrix([actuation.current_rate(params, U, i, w) for U, i, w in zip(voltages, currents, rates)]),
        sp.Matrix([actuation.voltage_rate(params, U, u) for U, u in zip(voltages, commands)]),
    )
    props = mass_properties(frame)
    model = SymbolicModel(frame, variant, states, inputs, params, default_values(frame, params, props), props, form, f)
    model.seconds = time.perf_counter() - start
    return model
