"""The analytical model against a physics engine (the paper's section 3.2, Table 2, Fig. 8), and the size of each
modelled effect, found by switching it off in the analytical model.

Angles are the paper's: yaw ψ, roll φ and pitch nose-up positive (−θ, docs/conventions.md); all in degrees here.
"""

from __future__ import annotations

import json
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from quadsym.runtime.errors import BuildError
from quadsym.runtime.files import atomic_write_text
from quadsym.runtime.flight.results import Flight
from quadsym.runtime.flight.simulate import simulate
from quadsym.runtime.progress import progress
from quadsym.runtime.spec.frame import Frame, load_frame
from quadsym.runtime.spec.options import ModelOptions, Variant
from quadsym.runtime.spec.scenario import Scenario
from quadsym.runtime.vehicle.vehicle import Vehicle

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


def paper_order(angles: np.ndarray) -> np.ndarray:
    """Rows of (φ, θ, ψ) in radians as rows of (yaw ψ, roll φ, pitch −θ) in degrees."""
    euler = np.degrees(angles)
    return np.column_stack([euler[:, 2], euler[:, 0], -euler[:, 1]])


def paper_angles(flight: Flight) -> np.ndarray:
    """Rows of (yaw ψ, roll φ, pitch −θ) in degrees."""
    return paper_order(flight.angles)


def paper_commands(flight: Flight) -> np.ndarray:
    if flight.refs is None:
        raise ValueError("the flight has no references (an open-loop run)")
    return paper_order(np.column_stack([flight["phi_cmd"], flight["theta_cmd"], flight["psi_cmd"]]))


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


SETTLED = 0.02  # share of a step within which an angle has reached its command


def reached_from(t: np.ndarray, error: np.ndarray, command: np.ndarray, window: tuple[float, float]) -> int:
    """The first sample of the window after the angle has first reached its command: after the command's last
    change before the window's end, the first sample where the error changes sign or comes within SETTLED of
    the step; the window's start if that came before it, or never."""
    start = int(np.searchsorted(t, window[0] - 1e-9))
    end = int(np.searchsorted(t, window[1] + 1e-9))
    changes = np.flatnonzero(np.abs(np.diff(command[:end])) > 1e-12)
    if not len(changes):
        return start
    change = int(changes[-1]) + 1
    band = SETTLED * abs(command[change] - command[change - 1])
    after = error[change:end]
    reached = np.flatnonzero((np.sign(after) != np.sign(after[0])) | (np.abs(after) <= band))
    return start if not len(reached) else max(start, change + int(reached[0]))


def table2(a: Flight, b: Flight, window: tuple[float, float] = WINDOW) -> dict[str, dict[str, dict[str, float]]]:
    """Table 2 of the paper for models a (analytical) and b (engine), per angle, in degrees:

    - deviation: |angle − command| at the end of the window;
    - max. error: the largest |angle − command| over the window after the angle has first reached its command
      (crossed it, or come within 2 % of the step: the overshoot and ripple of a stepped axis; for an axis that
      reached its command before the window, the whole window);
    - the difference column: the difference of the two models' deviations, and the largest |angle_a − angle_b|
      over the window."""
    _check_same_times(a, b)
    rows = _mask(a, window)
    end = int(np.argmin(np.abs(a.t - window[1])))
    angles = {"analytical": paper_angles(a), "engine": paper_angles(b)}
    commands = {"analytical": paper_commands(a), "engine": paper_commands(b)}
    out: dict[str, dict[str, dict[str, float]]] = {}
    for k, name in enumerate(ANGLES):
        row: dict[str, dict[str, float]] = {}
        for model in ("analytical", "engine"):
            error = angles[model][:, k] - commands[model][:, k]
            first = reached_from(a.t, error, commands[model][:, k], window)
            row[model] = {"deviation": float(abs(error[end])), "max_error": float(np.abs(error[first : end + 1]).max())}
        between = np.abs(angles["analytical"][:, k] - angles["engine"][:, k])
        row["difference"] = {
            "deviation": abs(row["analytical"]["deviation"] - row["engine"]["deviation"]),
            "max_error": float(between[rows].max()),
        }
        out[name] = row
    return out


TABLE2_DEFINITION = (
    "deviation: |angle − command| at {end:g} s; max. error: largest |angle − command| over [{start:g}, {end:g}] s after"
    " the angle first reached its command (crossed it or came within 2% of the step); difference: of the"
    " deviations, and the largest |analytical − engine|"
)


def format_table2(table: dict, window: tuple[float, float] = WINDOW, engine: str = "MuJoCo", paper: bool = True) -> str:
    """Table 2's layout, with the paper's numbers beside ours where `paper` (its frame and scenario)."""
    lines = [
        f"Table 2 over [{window[0]:g}, {window[1]:g}] s, degrees",
        "(" + TABLE2_DEFINITION.format(start=window[0], end=window[1]) + ")",
        f"{'angle':<6} {'indicator':<11} {'analytical':>12} {engine:>12} {'difference':>12}"
        + (f"   | paper: {'Fig. 2':>6} {'Fig. 6':>6} {'error':>6}" if paper else ""),
    ]
    for name in ANGLES:
        for key, label in (("deviation", "deviation"), ("max_error", "max. error")):
            row, printed = table[name], PAPER_TABLE2[name]
            line = (
                f"{name if key == 'deviation' else '':<6} {label:<11} {row['analytical'][key]:>12.4g} "
                f"{row['engine'][key]:>12.4g} {row['difference'][key]:>12.3g}"
            )
            if paper:
                line += (
                    f"   |        {printed['analytical'][key]:>6g} {printed['engine'][key]:>6g}"
                    f" {printed['difference'][key]:>6g}"
                )
            lines.append(line)
    return "\n".join(lines)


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
    frame: Frame | None = None  # what was flown, for drawings
    skipped: dict[str, str] = field(default_factory=dict)  # effects that could not be sized, and why

    def report(self) -> dict[str, object]:
        return {
            "max_difference_deg": self.max_difference,
            "max_difference_window_deg": {k: self.table[k]["difference"]["max_error"] for k in ANGLES},
            "table2_deg": {
                "window_s": list(self.window),
                "definition": TABLE2_DEFINITION.format(start=self.window[0], end=self.window[1]),
                **self.table,
            },
            "paper_table2_deg": PAPER_TABLE2,
            "roundoff_floor_deg": self.roundoff_floor,
            "effects_deg": self.effects,
            "effects_window_deg": self.effects_window,
            "effects_skipped": self.skipped,
            "wall_s": self.wall_s,
            **self.info,
        }


@dataclass(frozen=True)
class Effect:
    """One modelled effect switched off: another generated model, or the same one with some parameters zeroed."""

    meaning: str
    options: ModelOptions = ModelOptions(Variant.FULL)
    zeroed: tuple[str, ...] = ()

    def vehicle(self, frame: Frame, full: Vehicle) -> Vehicle:
        base = full if self.options == full.manifest.options else Vehicle.load(frame, self.options)
        return base.with_parameters(**dict.fromkeys(self.zeroed, 0.0))


EFFECT_LIST = {
    "gyroscopic": Effect(
        "the gyroscopic moments ω × Σ I_rot·s_i·Ω_i·a_i removed from `full`",
        ModelOptions(Variant.FULL, gyroscopic=False),
    ),
    "rotor_coupling": Effect(
        "the `paper` variant: no rotors' share of the inertia, no body–rotor acceleration coupling",
        ModelOptions(Variant.PAPER),
    ),
    "actuator_dynamics": Effect(
        "ideal rotors: the body feels the steady rotor speeds of the held commands at once",
        ModelOptions(Variant.FULL, ideal_rotors=True),
    ),
    "centre_of_mass_offset": Effect(
        "`full` with the centre of mass moved to the model origin (c = 0), the inertia about it unchanged",
        zeroed=("cx", "cy", "cz"),
    ),
}
EFFECTS = {name: effect.meaning for name, effect in EFFECT_LIST.items()}


FLOOR_PARAMETERS = ("m", "I_xx", "k_F", "k_m", "I_rot")


def roundoff_floor(vehicle: Vehicle, scenario: Scenario, flight: Flight) -> dict[str, float]:
    """How far the closed loop itself carries a round-off difference: the largest angle difference between the
    flight and the same flight with one parameter moved by one unit in its last place, over a few parameters (the
    floor of any comparison between two implementations of the same model)."""
    worst = dict.fromkeys(ANGLES, 0.0)
    for name in FLOOR_PARAMETERS:
        moved = vehicle.with_parameters(**{name: vehicle.parameter(name) * (1 + 2.0**-52)})
        difference = max_difference(flight, simulate(moved, scenario, sample=scenario.period))
        worst = {k: max(worst[k], difference[k]) for k in ANGLES}
    return worst


def _timed(wall: dict[str, float], key: str, run: Callable[[], object]) -> object:
    start = time.perf_counter()
    out = run()
    wall[key] = time.perf_counter() - start
    return out


def effect_sizes(
    frame: Frame,
    full: Vehicle,
    scenario: Scenario,
    analytical: Flight,
    window: tuple[float, float],
    wall: dict[str, float],
    done: Callable[[int], object] = lambda _: None,
) -> tuple[dict[str, dict[str, float]], dict[str, dict[str, float]], dict[str, str]]:
    """Each effect's size: the largest angle difference from `full` with it switched off (whole run, window).
    An effect whose model is not generated yet and cannot be (no SymPy) is skipped, with the reason."""
    sizes: dict[str, dict[str, float]] = {}
    sizes_window: dict[str, dict[str, float]] = {}
    skipped: dict[str, str] = {}
    for name, effect in EFFECT_LIST.items():
        if effect.zeroed and all(full.parameter(n) == 0.0 for n in effect.zeroed):
            skipped[name] = f"{', '.join(effect.zeroed)} are already 0 on this frame: the effect is not there"
            done(1)
            continue
        try:
            other = effect.vehicle(frame, full)
        except BuildError as exc:
            skipped[name] = str(exc)
            done(1)
            continue
        flown = _timed(wall, f"effect_{name}", lambda v=other: simulate(v, scenario, sample=scenario.period))
        sizes[name] = max_difference(analytical, flown)
        sizes_window[name] = max_difference(analytical, flown, window)
        done(1)
    return sizes, sizes_window, skipped


def verify(
    frame_path: str | Path | Frame | None,
    scenario: Scenario,
    window: tuple[float, float] = WINDOW,
    effects: bool = True,
) -> Verification:
    import mujoco

    from quadsym.runtime.flight.mujoco import MujocoPlant

    frame = frame_path if isinstance(frame_path, Frame) else load_frame(frame_path)
    stages = progress(4 + (len(EFFECT_LIST) if effects else 0), "verify", unit="stage")
    wall: dict[str, float] = {}
    start = time.perf_counter()
    full = Vehicle.load(frame, Variant.FULL)
    wall["load_full"] = time.perf_counter() - start
    period = scenario.period
    analytical = _timed(wall, "analytical_full", lambda: simulate(full, scenario, sample=period))
    stages.update(2)
    engine = MujocoPlant(full, period, scenario.substeps)
    mj = _timed(wall, "mujoco", lambda: simulate(full, scenario, sample=period, plant=engine))
    stages.update(1)
    floor = _timed(wall, "roundoff_floor", lambda: roundoff_floor(full, scenario, analytical))
    stages.update(1)
    sizes, sizes_window, skipped = (
        effect_sizes(frame, full, scenario, analytical, window, wall, stages.update) if effects else ({}, {}, {})
    )
    stages.close()
    info = {
        "frame": str(frame.source),
        "scenario": scenario.source,
        "mujoco_version": mujoco.__version__,
        "timestep_s": period / scenario.substeps,
        "controller_period_s": period,
        "coupling": "fourth order: loads in mjcb_passive at every RK4 stage, currents and voltages as "
        "mjcb_act_dyn activations",
        "effects": {k: EFFECTS[k] for k in sizes},
        "roundoff_floor": "the analytical run against itself with one of "
        + ", ".join(FLOOR_PARAMETERS)
        + " moved by one unit in the last place (the largest)",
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
        frame,
        skipped,
    )


def write_json_atomically(data: dict, path: str | Path) -> Path:
    return atomic_write_text(path, json.dumps(data, indent=2, ensure_ascii=False) + "\n")
