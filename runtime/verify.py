"""The analytical model against a physics engine (the paper's section 3.2, Table 2, Fig. 8), and the size of each
modelled effect, found by switching it off in the analytical model.

Angles are the paper's: yaw ψ, roll φ and pitch nose-up positive (−θ, conventions.md §1); all in degrees here.
"""

from __future__ import annotations

import dataclasses
import json
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

import mujoco
import numpy as np
import sympy as sp

from quadsym.derive.codegen import emit
from quadsym.derive.equations_of_motion import BodyRateForm, solve_accelerations
from quadsym.derive.files import atomic_write_text
from quadsym.derive.frame import Frame, load_frame
from quadsym.derive.model import SymbolicModel, derive_model
from quadsym.derive.model_variant import Variant
from quadsym.derive.trim import steady_actuator
from quadsym.runtime.c_library import GeneratedModel
from quadsym.runtime.casadi_functions import load_functions
from quadsym.runtime.flight import Flight
from quadsym.runtime.physics_engine import PhysicsEngine
from quadsym.runtime.scenario import Scenario
from quadsym.runtime.simulate import (
    Vehicle,
    held_inputs,
    initial_state,
    references,
    sampled_flight,
    simulate,
    whole_periods,
)

ANGLES = ("yaw", "roll", "pitch")
WINDOW = (11.0, 15.0)  # s, the paper's Table 2 interval
SNAPSHOT_TIMES = (5.0, 10.0, 11.0, 15.0)  # s, the paper's Fig. 7
# The paper's Table 2 (degrees): its Fig. 2 (analytical) and Fig. 6 (Simscape) models and their difference.
PAPER_TABLE2 = {
    "yaw": {
        "analytical": {"deviation": 0.1, "max_error": 2.4},
        "engine": {"deviation": 1.0, "max_error": 3.0},
        "difference": {"deviation": 0.9, "max_error": 4.2},
    },
    "roll": {
        "analytical": {"deviation": 0.1, "max_error": 0.1},
        "engine": {"deviation": 0.9, "max_error": 0.9},
        "difference": {"deviation": 0.8, "max_error": 0.8},
    },
    "pitch": {
        "analytical": {"deviation": 0.12, "max_error": 0.15},
        "engine": {"deviation": 1.3, "max_error": 1.3},
        "difference": {"deviation": 1.2, "max_error": 1.23},
    },
}


# ---- angles ------------------------------------------------------------------------------------------------


def paper_angles(flight: Flight) -> np.ndarray:
    """Rows of (yaw ψ, roll φ, pitch −θ) in degrees."""
    euler = np.degrees(flight.euler)
    return np.column_stack([euler[:, 2], euler[:, 0], -euler[:, 1]])


def paper_commands(flight: Flight) -> np.ndarray:
    if flight.refs is None:
        raise ValueError("the flight has no references (an open-loop run)")
    return np.column_stack(
        [np.degrees(flight["psi_cmd"]), np.degrees(flight["phi_cmd"]), -np.degrees(flight["theta_cmd"])]
    )


def _per_angle(values: np.ndarray) -> dict[str, float]:
    return {name: float(v) for name, v in zip(ANGLES, values, strict=True)}


def _mask(flight: Flight, window: tuple[float, float] | None) -> np.ndarray:
    if window is None:
        return np.ones(len(flight.t), dtype=bool)
    return (flight.t >= window[0] - 1e-9) & (flight.t <= window[1] + 1e-9)


def _check_same_times(a: Flight, b: Flight) -> None:
    if len(a.t) != len(b.t) or np.abs(a.t - b.t).max() > 1e-9:
        raise ValueError("the two flights are not sampled at the same times")


def max_difference(a: Flight, b: Flight, window: tuple[float, float] | None = None) -> dict[str, float]:
    """The largest |a − b| of each angle, in degrees, over the window (None: the whole run)."""
    _check_same_times(a, b)
    rows = _mask(a, window)
    return _per_angle(np.abs(paper_angles(a)[rows] - paper_angles(b)[rows]).max(axis=0))


def table2(a: Flight, b: Flight, window: tuple[float, float] = WINDOW) -> dict[str, dict[str, dict[str, float]]]:
    """Table 2 of the paper for models a (analytical) and b (engine), per angle: each model's steady deviation
    (|angle − command| at the window's end) and largest error from its command over the window, and the steady and
    the largest difference between the two models."""
    _check_same_times(a, b)
    rows = _mask(a, window)
    end = int(np.argmin(np.abs(a.t - window[1])))
    angles_a, angles_b = paper_angles(a), paper_angles(b)
    error_a, error_b = np.abs(angles_a - paper_commands(a)), np.abs(angles_b - paper_commands(b))
    between = np.abs(angles_a - angles_b)
    out: dict[str, dict[str, dict[str, float]]] = {}
    for k, name in enumerate(ANGLES):
        out[name] = {
            "analytical": {"deviation": float(error_a[end, k]), "max_error": float(error_a[rows, k].max())},
            "engine": {"deviation": float(error_b[end, k]), "max_error": float(error_b[rows, k].max())},
            "difference": {"deviation": float(between[end, k]), "max_error": float(between[rows, k].max())},
        }
    return out


def format_table2(table: dict, window: tuple[float, float] = WINDOW, engine: str = "MuJoCo") -> str:
    """Table 2's layout, with the paper's numbers beside ours."""
    head = (
        f"Table 2 over [{window[0]:g}, {window[1]:g}] s, degrees "
        f"(deviation: |angle − command| at {window[1]:g} s; max. error: largest over the interval)"
    )
    lines = [
        head,
        f"{'angle':<6} {'indicator':<11} {'analytical':>12} {engine:>12} {'difference':>12}"
        f"   | paper: {'Fig. 2':>6} {'Fig. 6':>6} {'error':>6}",
    ]
    for name in ANGLES:
        for key, label in (("deviation", "deviation"), ("max_error", "max. error")):
            row = table[name]
            paper = PAPER_TABLE2[name]
            lines.append(
                f"{name if key == 'deviation' else '':<6} {label:<11} {row['analytical'][key]:>12.4g} "
                f"{row['engine'][key]:>12.4g} {row['difference'][key]:>12.3g}   |        "
                f"{paper['analytical'][key]:>6g} {paper['engine'][key]:>6g} {paper['difference'][key]:>6g}"
            )
    return "\n".join(lines)


# ---- the physics engine's flights --------------------------------------------------------------------------


def parameter_values(vehicle: Vehicle) -> dict[str, float]:
    return {name: float(v) for name, v in zip(vehicle.c.names("parameters"), vehicle.p, strict=True)}


def engine_for(vehicle: Vehicle, frame: Frame, timestep: float) -> PhysicsEngine:
    return PhysicsEngine(frame, parameter_values(vehicle), timestep, vehicle.c)


def fly_engine(
    vehicle: Vehicle,
    frame: Frame,
    scenario: Scenario,
    t_final: float | None = None,
    sample: float | None = None,
    substeps: int | None = None,
    engine: PhysicsEngine | None = None,
) -> Flight:
    """The scenario's closed loop on MuJoCo: the generated controller once per period on MuJoCo's state."""
    period = scenario.period
    substeps = substeps or scenario.substeps
    n = whole_periods(t_final or scenario.duration, period)
    refs = references(scenario, n)
    gains = vehicle.gains(scenario)
    xc = [np.zeros(len(vehicle.c.manifest["controller"]["states"]))]
    call, p = vehicle.c.call, vehicle.p

    def controller(j: int, x: np.ndarray) -> np.ndarray:
        u, xc[0] = call("controller", x, xc[0], refs[j], p, gains)
        return u

    engine = engine or engine_for(vehicle, frame, period / substeps)
    xs, us = engine.run(initial_state(vehicle, scenario), n, period, substeps, controller, scenario.on_ground)
    return sampled_flight(vehicle, xs, us, refs, period, sample or scenario.sample, "mujoco")


def replay_engine(
    vehicle: Vehicle,
    frame: Frame,
    inputs: np.ndarray,
    times: np.ndarray,
    t_final: float,
    period: float,
    substeps: int,
    sample: float,
    engine: PhysicsEngine | None = None,
) -> Flight:
    """Open loop from the hover equilibrium at the origin, as runtime.simulate.replay: inputs[i] held from times[i]."""
    n = whole_periods(t_final, period)
    hover_x, hover_u = vehicle.hover()
    us = held_inputs(inputs, times, n, period, hover_u)
    engine = engine or engine_for(vehicle, frame, period / substeps)
    xs, us = engine.run(hover_x, n, period, substeps, lambda j, x: us[j], ground=False)
    return sampled_flight(vehicle, xs, us, None, period, sample, "mujoco")


# ---- analytical models with one effect switched off --------------------------------------------------------


def with_accelerations(
    model: SymbolicModel, accelerations: sp.Matrix, label: str, form: BodyRateForm | None = None, rotors: bool = True
) -> SymbolicModel:
    """The model with new body (and, if `rotors`, rotor) acceleration rows of f; the frame renamed `name_label`
    so that its generated code has its own prefix."""
    names = [q.name for q in model.states]
    n = model.n_rotors
    f = sp.Matrix(model.f)
    v, w, o = names.index("vx"), names.index("wx"), names.index("omega_1")
    f[v : v + 3, 0] = accelerations[0:3, 0]
    f[w : w + 3, 0] = accelerations[3:6, 0]
    if rotors:
        f[o : o + n, 0] = accelerations[6 : 6 + n, 0]
    frame = dataclasses.replace(model.frame, name=f"{model.frame.name}_{label}")
    return dataclasses.replace(model, frame=frame, f=f, body_rate=form or model.body_rate)


def scaled_gyroscopic(model: SymbolicModel, scale: float, label: str) -> SymbolicModel:
    """The gyroscopic moments ω × Σ I_rot·s_i·Ω_i·e_z (eq. 24-25) times `scale` (0: switched off), solved again."""
    form = dataclasses.replace(model.body_rate, gyroscopic=model.body_rate.gyroscopic * scale)
    return with_accelerations(model, solve_accelerations(form), label, form)


def without_gyroscopic(model: SymbolicModel) -> SymbolicModel:
    return scaled_gyroscopic(model, 0, "no_gyroscopic")


def steady_rate(model: SymbolicModel, command: sp.Symbol, rotor: int) -> sp.Expr:
    """Ω(u): the rotor speed where rotor, motor and ESC rest for a held command u, from the model's own steady
    state (trim.steady_actuator) with the dry friction at its full value M_dry (its smoothing width → 0, which
    changes Ω by far less than 10⁻⁶ rad/s above 1 rad/s); the positive root of the quadratic, 0 below it."""
    rate = sp.Symbol("W", positive=True)
    u_of_rate = steady_actuator(model)[model.inputs[rotor].symbol].subs(model.state("omega_")[rotor], rate)
    u_of_rate = u_of_rate.subs(model.params["dry_width"], 0)
    a, b, c = sp.Poly(sp.expand(u_of_rate - command), rate).all_coeffs()
    return sp.Max(0, (-b + sp.sqrt(sp.Max(0, b**2 - 4 * a * c))) / (2 * a))


def ideal_rotors(model: SymbolicModel) -> SymbolicModel:
    """Rotors that follow their commands at once: the body feels the thrust, drag and gyroscopic moments of the
    steady rotor speeds Ω(u) of the held commands, and no rotor-acceleration reaction (the rotors spin at a
    fixed rate relative to the body, so the composite inertia stays that of `full`). The motor, ESC and rotor
    states still integrate as in `full`, only they no longer act on the body."""
    n = model.n_rotors
    rates = model.state("omega_")
    steady = {rates[i]: steady_rate(model, model.inputs[i].symbol, i) for i in range(n)}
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
    leftover = reduced.forces.free_symbols & (set(model.state("i_")) | set(rates))
    if leftover:
        raise ValueError(f"the body's generalized forces still hold {sorted(map(str, leftover))}")
    return with_accelerations(model, solve_accelerations(reduced), "ideal_rotors", rotors=False)


def load_symbolic(model: SymbolicModel, like: Vehicle | None = None) -> Vehicle:
    """Render a (modified) model into a temporary folder, compile and load it; parameters from `like`."""
    with tempfile.TemporaryDirectory(prefix="quadsym-variant-") as tmp:
        folder = Path(tmp) / emit.folder_name(model.frame, model.variant)
        folder.mkdir()
        for name, content in emit.render(model).items():
            (folder / name).write_bytes(content)
        c = GeneratedModel(folder)
        functions = load_functions(folder)
    p = like.p.copy() if like is not None else c.p_default.copy()
    return Vehicle(c, functions, p)


# ---- the whole check -----------------------------------------------------------------------------------------


@dataclass
class Verification:
    """Both models' flights (sampled at every controller period) and everything the report says."""

    analytical: Flight
    engine: Flight
    table: dict
    max_difference: dict[str, float]
    effects: dict[str, dict[str, float]]
    effects_window: dict[str, dict[str, float]]
    wall_s: dict[str, float]
    window: tuple[float, float]
    roundoff_floor: dict[str, float] = field(default_factory=dict)
    info: dict[str, object] = field(default_factory=dict)
    physics: PhysicsEngine | None = None  # the MuJoCo model that flew (for drawings)

    def report(self) -> dict[str, object]:
        return {
            "max_difference_deg": self.max_difference,
            "max_difference_window_deg": {k: self.table[k]["difference"]["max_error"] for k in ANGLES},
            "table2_deg": {"window_s": list(self.window), **self.table},
            "paper_table2_deg": PAPER_TABLE2,
            "roundoff_floor_deg": self.roundoff_floor,
            "effects_deg": self.effects,
            "effects_window_deg": self.effects_window,
            "wall_s": self.wall_s,
            **self.info,
        }


EFFECTS = {
    "gyroscopic": "the gyroscopic moments ω × Σ I_rot·s_i·Ω_i·e_z removed from `full`",
    "rotor_coupling": "the `paper` variant: no rotors' share of Izz, no body–rotor acceleration coupling",
    "actuator_dynamics": "ideal rotors: the body feels the steady rotor speeds of the held commands at once",
}


def verify(
    frame_path: str | Path | None, scenario: Scenario, window: tuple[float, float] = WINDOW, effects: bool = True
) -> Verification:
    frame = load_frame(frame_path)
    wall: dict[str, float] = {}
    start = time.perf_counter()
    full = Vehicle.load(frame_path, Variant.FULL)
    wall["load_full"] = time.perf_counter() - start
    period = scenario.period

    start = time.perf_counter()
    analytical = simulate(full, scenario, sample=period, method="rk4")
    wall["analytical_full"] = time.perf_counter() - start

    start = time.perf_counter()
    engine = engine_for(full, frame, period / scenario.substeps)
    mj = fly_engine(full, frame, scenario, sample=period, engine=engine)
    wall["mujoco"] = time.perf_counter() - start

    start = time.perf_counter()
    floor = max_difference(analytical, simulate(perturbed(full, "k_F"), scenario, sample=period, method="rk4"))
    wall["roundoff_floor"] = time.perf_counter() - start

    sizes: dict[str, dict[str, float]] = {}
    sizes_window: dict[str, dict[str, float]] = {}
    if effects:
        model = derive_model(frame, Variant.FULL)
        variants = {
            "gyroscopic": lambda: load_symbolic(without_gyroscopic(model), full),
            "rotor_coupling": lambda: Vehicle.load(frame_path, Variant.PAPER),
            "actuator_dynamics": lambda: load_symbolic(ideal_rotors(model), full),
        }
        for name, build in variants.items():
            start = time.perf_counter()
            other = simulate(build(), scenario, sample=period, method="rk4")
            wall[f"effect_{name}"] = time.perf_counter() - start
            sizes[name] = max_difference(analytical, other)
            sizes_window[name] = max_difference(analytical, other, window)
    info = {
        "frame": str(frame.source),
        "scenario": scenario.source,
        "mujoco_version": mujoco.__version__,
        "timestep_s": period / scenario.substeps,
        "controller_period_s": period,
        "coupling": "fourth order: loads in mjcb_passive at every RK4 stage, currents and voltages as "
        "mjcb_act_dyn activations",
        "effects": {k: EFFECTS[k] for k in sizes},
        "roundoff_floor": "the analytical run against itself with k_F moved by one unit in the last place",
    }
    return Verification(
        analytical,
        mj,
        table2(analytical, mj, window),
        max_difference(analytical, mj),
        sizes,
        sizes_window,
        wall,
        window,
        floor,
        info,
        engine,
    )


def perturbed(vehicle: Vehicle, name: str, ulps: int = 1) -> Vehicle:
    """The same compiled model with one parameter moved by `ulps` units in the last place: how far the closed loop
    itself carries a round-off difference (the floor of any comparison between two implementations)."""
    p = vehicle.p.copy()
    i = vehicle.c.names("parameters").index(name)
    p[i] = p[i] * (1 + ulps * 2.0**-52)
    return Vehicle(vehicle.c, vehicle.casadi, p)


def write_json_atomically(data: dict, path: str | Path) -> Path:
    return atomic_write_text(path, json.dumps(data, indent=2, ensure_ascii=False) + "\n")
