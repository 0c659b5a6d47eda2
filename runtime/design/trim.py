"""Steady flight of the full nonlinear model: level or climbing flight, a steady coordinated turn, in wind.

Conventions (world ENU, body FLU, Z-Y-X Euler angles, θ > 0 nose down, docs/conventions.md):

- the velocity over the ground, world axes, is (speed·cos ψ, speed·sin ψ, climb): the vehicle flies along its
  heading ψ = `yaw`, which is given; the wind d (world, m/s) is given too;
- a turn at rate R (rad/s, > 0 counter-clockwise seen from above) turns everything about world z: the body rates
  are ω = Rᵀ·(0, 0, R) (R the attitude), and the velocity turns with it, v̇ = (0, 0, R) × v. With a wind the
  air-relative velocity does not turn with the vehicle, so a turn in wind holds at the instant it is trimmed for;
- the conditions: v̇ = (0, 0, R) × v, ω̇ = 0 and every actuator row (rotor speeds, currents, ESC voltages, the
  battery's RC voltage where there is one) zero. The position and quaternion rows are not conditions (they move
  along the path), nor is the state of charge (the battery discharges: it is held at the vehicle's own, soc0);
- the unknowns: roll φ and pitch θ (the quaternion of (φ, θ, ψ), unit by construction), the actuator states and
  the commands u. With 4 rotors that is square; with more, Newton takes minimum-norm steps (in unknowns scaled by
  their hover values), so the rotors share the load as the allocation's minimum-norm solution does at hover.

Newton's method with the exact Jacobian (CasADi, built once per model folder) from the hover trim, its steps
limited (0.5 rad, half a hover value) and backtracked until the equilibrated residual falls; where that does not
converge, a continuation from hover to the flight asked for. Converged when the largest condition is at most 1e-10
(in its own units: m/s², rad/s², A/s, V/s). A flight without a solution, or one that needs a command outside
[0, 1] or a rotor turning backwards, raises TrimError (an InputError: exit 2 on the command line) naming the best
point reached and its residual.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from quadsym.runtime.errors import InputError, SimulationError
from quadsym.runtime.spec.quantities import Group

if TYPE_CHECKING:
    import casadi as ca

    from quadsym.runtime.vehicle.vehicle import Vehicle

TOLERANCE = 1e-10  # the largest condition at a trim, in its own units
MAX_ITERATIONS = 30  # Newton iterations straight from hover (and at the end of a continuation that stopped)
STAGE_ITERATIONS = 12  # per stage of a continuation
MAX_CONTINUATION = 400  # iterations in all
MIN_STRIDE = 1.0 / 512  # the smallest continuation step (a share of the flight condition)
MAX_STEP = 0.5  # the largest Newton step, in scaled unknowns (radians; hover values)
DEFAULT_ALTITUDE = 10.0  # m: above the ground effect (a 0.1 m propeller: thrust × (1 + 6e-6))

POSITION = ("x", "y", "z")
VELOCITY = ("vx", "vy", "vz")
QUATERNION = ("qw", "qx", "qy", "qz")
RATES = ("wx", "wy", "wz")
NOT_UNKNOWN = (*POSITION, *VELOCITY, *QUATERNION, *RATES, "soc")  # set by the flight condition
NOT_CONDITION = (*POSITION, *QUATERNION, "soc")  # rows that move along the path
SETTINGS = ("vx", "vy", "vz", "yaw", "turn_rate", "altitude", "soc")  # the flight condition, one vector


class TrimError(InputError):
    """No steady flight (or one beyond the commands' range): `best` is the best point reached."""

    def __init__(self, source: str, key: str, problem: str, best: Trim) -> None:
        super().__init__(source, key, problem)
        self.best = best


@dataclass(frozen=True, eq=False)
class Trim:
    """A steady flight: state x, commands u and wind d, and what they mean."""

    x: np.ndarray
    u: np.ndarray
    d: np.ndarray
    residual: float  # the largest |condition| at x, u, d
    conditions: np.ndarray  # every condition, in the order of condition_names
    condition_names: tuple[str, ...]  # the state whose row each condition is ("vx" is v̇x − (R × v)x)
    iterations: int
    speed: float  # m/s, over the ground along the heading
    climb: float  # m/s
    turn_rate: float  # rad/s
    yaw: float  # rad, the heading
    altitude: float  # m
    roll: float  # rad
    pitch: float  # rad, > 0 nose down
    label: str  # frame and model, e.g. "hummingbird (full model)"
    states: Group = field(repr=False)
    inputs: Group = field(repr=False)
    pack: np.ndarray | None = None  # battery terminal voltage and current (V, A), where there is a battery

    def state(self, name: str) -> float:
        return float(self.x[self.states.index(name)])

    def _family(self, family: str) -> np.ndarray:
        """A per-rotor family's values; empty where the model has none (a first-order rotor's currents)."""
        present = any(q.family == family for q in self.states.quantities)
        return self.x[self.states.family(family)] if present else np.empty(0)

    @property
    def rotor_speeds(self) -> np.ndarray:
        return self._family("omega")

    @property
    def currents(self) -> np.ndarray:
        return self._family("i")

    @property
    def voltages(self) -> np.ndarray:
        return self._family("U")

    @property
    def commands(self) -> np.ndarray:
        return self.u

    @property
    def velocity(self) -> np.ndarray:
        return self.x[self.states.indices(VELOCITY)]

    @property
    def body_rates(self) -> np.ndarray:
        return self.x[self.states.indices(RATES)]

    @property
    def wind(self) -> np.ndarray:
        return self.d

    @property
    def converged(self) -> bool:
        return self.residual <= TOLERANCE

    def as_dict(self) -> dict[str, Any]:
        """Everything as plain numbers and lists (JSON-ready); angles in radians, rates in rad/s."""
        out: dict[str, Any] = {
            "label": self.label,
            "speed": self.speed,
            "climb": self.climb,
            "turn_rate": self.turn_rate,
            "yaw": self.yaw,
            "altitude": self.altitude,
            "wind": self.d.tolist(),
            "roll": self.roll,
            "pitch": self.pitch,
            "body_rates": self.body_rates.tolist(),
            "rotor_speeds": self.rotor_speeds.tolist(),
            "currents": self.currents.tolist(),
            "voltages": self.voltages.tolist(),
            "commands": self.u.tolist(),
            "residual": self.residual,
            "iterations": self.iterations,
            "x": dict(zip(self.states.names, self.x.tolist())),
            "u": dict(zip(self.inputs.names, self.u.tolist())),
        }
        if self.pack is not None:
            out["battery"] = {"V_batt": float(self.pack[0]), "I_batt": float(self.pack[1])}
        return out

    def describe(self) -> str:
        """The flight condition in one line."""
        wind = ", ".join(f"{w:g}" for w in self.d)
        return (
            f"{self.label}: speed {self.speed:g} m/s at heading {math.degrees(self.yaw):g}°, climb {self.climb:g} m/s,"
            f" turn rate {math.degrees(self.turn_rate):g}°/s, wind ({wind}) m/s, altitude {self.altitude:g} m"
        )

    def table(self) -> str:
        """The equilibrium as text: attitude, body rates, per rotor speed, current, voltage and command."""
        lines = [
            f"trim of {self.describe()}",
            f"attitude: roll {math.degrees(self.roll):.4f}°, pitch {math.degrees(self.pitch):.4f}° (> 0 nose down),"
            f" yaw {math.degrees(self.yaw):.4f}°",
        ]
        if self.turn_rate:
            lines.append("body rates: " + ", ".join(f"{w:.6g}" for w in self.body_rates) + " rad/s (wx, wy, wz)")
        lines.append(f"{'rotor':>5}  {'speed rad/s':>12}  {'current A':>10}  {'voltage V':>10}  {'command':>8}")
        n = len(self.rotor_speeds)
        missing = [math.nan] * n  # a first-order rotor has no current and voltage: shown as nan
        currents = self.currents if len(self.currents) else missing
        voltages = self.voltages if len(self.voltages) else missing
        for k, (w, i, v, c) in enumerate(zip(self.rotor_speeds, currents, voltages, self.u), start=1):
            lines.append(f"{k:>5}  {w:>12.3f}  {i:>10.4f}  {v:>10.4f}  {c:>8.5f}")
        if self.pack is not None:
            lines.append(f"battery: {self.pack[0]:.4f} V, {self.pack[1]:.4f} A")
        lines.append(
            f"residual: {self.residual:.3g} (largest |condition|, tolerance {TOLERANCE:g}) after"
            f" {self.iterations} Newton iteration{'s' * (self.iterations != 1)}"
        )
        return "\n".join(lines)


# ---- the residual and its Jacobian, once per model folder -------------------------------------------------------


@dataclass(frozen=True)
class _Problem:
    """The conditions r(z; s, d, p), their Jacobian and the state and commands of z, as one CasADi function."""

    function: ca.Function  # (z, s, d, p) -> (r, dr/dz, x, u)
    unknowns: tuple[str, ...]  # phi, theta, the actuator states, the commands
    conditions: tuple[str, ...]
    actuator: tuple[int, ...]  # the state indices of the unknown actuator states, in z's order after phi, theta


_PROBLEMS: dict[tuple[str, int], _Problem] = {}


def model_key(vehicle: Vehicle) -> tuple[str, int]:
    """The cache key: the model folder, and when its dynamics were written (a regeneration is a new model)."""
    folder = Path(vehicle.library.folder).resolve()
    dynamics = folder / (vehicle.manifest.functions["dynamics"].casadi or "dynamics.casadi")
    return str(folder), dynamics.stat().st_mtime_ns if dynamics.exists() else 0


def quaternion_zyx(phi: Any, theta: Any, psi: Any) -> list[Any]:
    """The body→world quaternion (scalar first) of R = Rz(ψ)·Ry(θ)·Rx(φ); works on CasADi symbols and floats."""
    import casadi as ca

    cf, sf = ca.cos(phi / 2), ca.sin(phi / 2)
    ct, st = ca.cos(theta / 2), ca.sin(theta / 2)
    cp, sp = ca.cos(psi / 2), ca.sin(psi / 2)
    return [
        cp * ct * cf + sp * st * sf,
        cp * ct * sf - sp * st * cf,
        cp * st * cf + sp * ct * sf,
        sp * ct * cf - cp * st * sf,
    ]


def _problem(vehicle: Vehicle) -> _Problem:
    key = model_key(vehicle)
    if key not in _PROBLEMS:
        _PROBLEMS[key] = _build(vehicle.casadi["dynamics"], vehicle.states, vehicle.group("u"))
    return _PROBLEMS[key]


def _build(dynamics: ca.Function, states: Group, inputs: Group) -> _Problem:
    import casadi as ca

    names = states.names
    actuator = tuple(k for k, n in enumerate(names) if n not in NOT_UNKNOWN)
    conditions = tuple(k for k, n in enumerate(names) if n not in NOT_CONDITION)
    nz = 2 + len(actuator) + len(inputs)
    z = ca.SX.sym("z", nz)
    s = ca.SX.sym("s", len(SETTINGS))
    d = ca.SX.sym("d", dynamics.size1_in(2))
    p = ca.SX.sym("p", dynamics.size1_in(3))
    phi, theta = z[0], z[1]
    vx, vy, vz, psi, rate, altitude, soc = (s[k] for k in range(len(SETTINGS)))
    # ω = Rᵀ·(0, 0, R): the third row of R = Rz(ψ)·Ry(θ)·Rx(φ), times R
    rates = [-rate * ca.sin(theta), rate * ca.sin(phi) * ca.cos(theta), rate * ca.cos(phi) * ca.cos(theta)]
    given: dict[str, Any] = {"x": 0, "y": 0, "z": altitude, "vx": vx, "vy": vy, "vz": vz, "soc": soc}
    given |= dict(zip(QUATERNION, quaternion_zyx(phi, theta, psi)))
    given |= dict(zip(RATES, rates))
    entries = [given[n] if n in given else 0 for n in names]
    for j, k in enumerate(actuator):
        entries[k] = z[2 + j]
    x = ca.vertcat(*entries)
    u = z[2 + len(actuator) :]
    f = dynamics(x, u, d, p)
    turning = ca.vertcat(-rate * vy, rate * vx, 0)  # (0, 0, R) × v
    r = ca.vertcat(*(f[k] - (turning[VELOCITY.index(names[k])] if names[k] in VELOCITY else 0) for k in conditions))
    function = ca.Function("trim_conditions", [z, s, d, p], [r, ca.jacobian(r, z), x, u])
    unknowns = ("phi", "theta", *(names[k] for k in actuator), *inputs.names)
    return _Problem(function, unknowns, tuple(names[k] for k in conditions), actuator)


# ---- Newton -------------------------------------------------------------------------------------------------


def _evaluate(problem: _Problem, z: np.ndarray, args: tuple[np.ndarray, ...]) -> tuple[np.ndarray, np.ndarray]:
    r, jac, _, _ = problem.function(z, *args)
    return np.asarray(r).ravel(), np.asarray(jac)


def _newton(
    problem: _Problem, z0: np.ndarray, args: tuple[np.ndarray, ...], scale: np.ndarray, iterations: int
) -> tuple[np.ndarray, np.ndarray, int]:
    """The best z reached from z0 (the trim where it converged), its conditions and the iterations taken."""
    z = z0.copy()
    r, jac = _evaluate(problem, z, args)
    best, taken = (float(np.abs(r).max()), z, r), 0
    while best[0] > TOLERANCE and taken < iterations:
        taken += 1
        scaled = jac * scale  # unknowns in units of their hover values: the minimum-norm step's metric
        rows = np.abs(scaled).max(axis=1)
        rows = 1.0 / np.where(rows > 0, rows, 1.0)  # each condition equilibrated
        step = np.linalg.lstsq(scaled * rows[:, None], -r * rows, rcond=None)[0]
        merit = np.linalg.norm(r * rows)
        t = min(1.0, MAX_STEP / max(np.abs(step).max(), 1e-300))  # a trust region: ≤ 0.5 rad or half a hover value
        while t > 1e-6:  # backtracking: the longest of t, t/2, t/4, ... that lowers the equilibrated norm
            trial = z + t * scale * step
            r_t, jac_t = _evaluate(problem, trial, args)
            if np.all(np.isfinite(r_t)) and np.linalg.norm(r_t * rows) < (1 - 1e-4 * t) * merit:
                break
            t *= 0.5
        else:
            break  # no step lowers it: stuck (round-off, or no solution near)
        z, r, jac = trial, r_t, jac_t
        if np.abs(r).max() < best[0]:
            best = (float(np.abs(r).max()), z, r)
    return best[1], best[2], taken


def _solve(
    problem: _Problem,
    z0: np.ndarray,
    hover: np.ndarray,
    settings: np.ndarray,
    d: np.ndarray,
    p: np.ndarray,
    scale: np.ndarray,
) -> tuple[np.ndarray, np.ndarray, int]:
    """Newton from hover; where that fails, continuation: the flight condition stepped from hover's to the one
    asked for (steps halved where Newton fails, doubled where it converges), each stage started at the last."""
    z, r, taken = _newton(problem, z0, (settings, d, p), scale, MAX_ITERATIONS)
    if np.abs(r).max() <= TOLERANCE:
        return z, r, taken
    done, stride, at = 0.0, 0.25, z0
    while done < 1.0 and stride >= MIN_STRIDE and taken < MAX_CONTINUATION:
        share = min(1.0, done + stride)
        stage = (hover + share * (settings - hover), share * d, p)
        z, r, k = _newton(problem, at, stage, scale, STAGE_ITERATIONS)
        taken += k
        if np.abs(r).max() <= TOLERANCE:
            done, at, stride = share, z, 2 * stride
        else:
            stride /= 2
    if done < 1.0:  # the best point at the flight asked for, from the furthest stage reached
        z, r, k = _newton(problem, at, (settings, d, p), scale, MAX_ITERATIONS)
        taken += k
    return z, r, taken


def _as_array(value: Sequence[float] | np.ndarray, size: int, key: str) -> np.ndarray:
    out = np.asarray(value, dtype=float).ravel()
    if out.shape != (size,) or not np.all(np.isfinite(out)):
        raise InputError("trim", key, f"must be {size} finite numbers (got {value!r})")
    return out


def _finite(value: float, key: str) -> float:
    value = float(value)
    if not math.isfinite(value):
        raise InputError("trim", key, f"must be a finite number (got {value})")
    return value


def _label(vehicle: Vehicle) -> str:
    name = vehicle.frame.name if vehicle.frame is not None else Path(vehicle.library.folder).name
    return f"{name} ({vehicle.label} model)"


def trim(
    vehicle: Vehicle,
    speed: float = 0.0,
    climb: float = 0.0,
    turn_rate: float = 0.0,
    wind: Sequence[float] | np.ndarray = (0.0, 0.0, 0.0),
    yaw: float = 0.0,
    altitude: float = DEFAULT_ALTITUDE,
) -> Trim:
    """The steady flight at `speed` (m/s, over the ground along the heading `yaw`, rad), `climb` (m/s, up),
    `turn_rate` (rad/s about world z) in `wind` (world m/s), the origin at `altitude` (m): see the module's doc.

    Raises TrimError (an InputError) where Newton finds no solution or the solution needs a command outside
    [0, 1] or a rotor turning backwards."""
    speed, climb, turn_rate = _finite(speed, "speed"), _finite(climb, "climb"), _finite(turn_rate, "turn_rate")
    yaw, altitude = _finite(yaw, "yaw"), _finite(altitude, "altitude")
    d = _as_array(wind, len(vehicle.group("d")), "wind")
    problem = _problem(vehicle)
    x0, u0 = vehicle.hover(altitude)
    states = vehicle.states
    soc = x0[states.index("soc")] if "soc" in states else 0.0
    settings = np.array([speed * math.cos(yaw), speed * math.sin(yaw), climb, yaw, turn_rate, altitude, soc])
    z0 = np.concatenate([[0.0, 0.0], x0[list(problem.actuator)], u0])
    scale = np.maximum(np.abs(z0), 0.1)
    scale[:2] = 1.0  # the angles in radians
    hover = settings.copy()
    hover[[0, 1, 2, 4]] = 0.0  # at rest, not turning: vx, vy, vz, turn rate
    z, r, iterations = _solve(problem, z0, hover, settings, d, vehicle.p, scale)
    _, _, x, u = problem.function(z, settings, d, vehicle.p)
    x, u = np.asarray(x).ravel(), np.asarray(u).ravel()
    pack = None
    if "battery" in vehicle.manifest.functions:
        try:
            pack = vehicle.library.call("battery", x, u, vehicle.p)[0]
        except SimulationError:  # not finite at a point far from any trim
            pack = None
    wrap = lambda a: math.atan2(math.sin(a), math.cos(a))  # noqa: E731
    result = Trim(
        x=x,
        u=u,
        d=d,
        residual=float(np.abs(r).max()),
        conditions=r,
        condition_names=problem.conditions,
        iterations=iterations,
        speed=speed,
        climb=climb,
        turn_rate=turn_rate,
        yaw=yaw,
        altitude=altitude,
        roll=wrap(float(z[0])),
        pitch=wrap(float(z[1])),
        label=_label(vehicle),
        states=states,
        inputs=vehicle.group("u"),
        pack=pack,
    )
    problem_text = _refusal(result)
    if problem_text:
        raise TrimError(f"trim of {result.label}", "trim", problem_text, result)
    return result


def _refusal(t: Trim) -> str:
    """Why the trim cannot be used ("" where it can): not converged, a command beyond [0, 1], a rotor backwards."""
    best = (
        f"best point reached: roll {math.degrees(t.roll):.3g}°, pitch {math.degrees(t.pitch):.3g}°, commands "
        + ", ".join(f"{c:.4g}" for c in t.u)
    )
    where = (
        f"speed {t.speed:g} m/s, climb {t.climb:g} m/s, turn rate {math.degrees(t.turn_rate):g}°/s,"
        f" wind ({', '.join(f'{w:g}' for w in t.d)}) m/s"
    )
    if not t.converged:
        worst = t.condition_names[int(np.argmax(np.abs(t.conditions)))]
        return (
            f"no steady flight found at {where}: Newton stopped at residual {t.residual:.3g} (worst: the {worst} row)"
            f" after {t.iterations} iterations; {best}"
        )
    outside = [(n, c) for n, c in zip(t.inputs.names, t.u) if not 0.0 <= c <= 1.0]
    if outside:
        name, value = max(outside, key=lambda nc: abs(nc[1] - 0.5))
        return (
            f"the steady flight at {where} needs {name} = {value:.4g}, outside [0, 1]"
            f" (residual {t.residual:.3g}); {best}"
        )
    backwards = [(n, w) for n, w in zip(t.states.family("omega"), t.rotor_speeds) if w < 0]
    if backwards:
        k, w = backwards[0]
        return (
            f"the steady flight at {where} needs {t.states.names[k]} = {w:.4g} rad/s, a rotor turning backwards"
            f" (residual {t.residual:.3g}); {best}"
        )
    return ""
