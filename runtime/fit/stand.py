"""Fits of a thrust-stand file: k_F, k_m, the command → speed map, the rotor time constants, the motor's k_e, R, k_t.

Every fit is ordinary least squares on steady points (the later half of each hold of the command; every sample
when there is no command column), with the standard error from the residual scatter and a Student-t 95 %
interval. What the data cannot give is listed with the reason instead."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from quadsym.runtime.errors import InputError
from quadsym.runtime.fit.columns import StandData

MIN_POINTS = 5  # points with the rotors turning: fewer, and k_F is refused
MIN_HOLD = 3  # samples: a shorter hold of the command is a transient, not a steady point
MIN_COMMAND = 0.05  # below this u the winding current i = I/(N·u) is too uncertain to use
REST = 0.02  # of the largest speed: a rotor slower than this is at rest (the noise of a stopped tachometer)
STEP_MIN = 0.05  # of the largest speed: a smaller change of the command is not a step to time


@dataclass
class Estimate:
    """One fitted number."""

    value: float
    unit: str
    std: float  # 1σ standard error
    dof: int  # points − parameters: the Student-t degrees of freedom of the interval
    points: int
    rms: float  # residual RMS of the fitted equation
    rms_unit: str
    model: str  # the equation fitted
    note: str = ""

    @property
    def ci95(self) -> tuple[float, float]:
        half = t_quantile(0.975, max(self.dof, 1)) * self.std
        return self.value - half, self.value + half


def t_quantile(p: float, dof: int) -> float:
    """Student's t quantile for p in (0.5, 1): Newton on the CDF, integrated by Simpson's rule (scipy.stats would
    cost two seconds of import, twice the whole fit)."""
    nu = float(dof)
    scale = math.exp(math.lgamma((nu + 1) / 2) - math.lgamma(nu / 2)) / math.sqrt(nu * math.pi)

    def pdf(s: np.ndarray | float) -> np.ndarray | float:
        return scale * (1.0 + np.square(s) / nu) ** (-(nu + 1) / 2)

    x = 1.959963984540054  # the normal quantile of 0.975: the t quantile lies above it, Newton rises to it
    for _ in range(60):
        grid = np.linspace(0.0, x, 801)
        weights = np.ones(801)
        weights[1:-1:2], weights[2:-1:2] = 4.0, 2.0
        cdf = 0.5 + float(weights @ pdf(grid)) * x / 2400.0
        step = (p - cdf) / float(pdf(x))
        x += step
        if abs(step) < 1e-12 * x:
            break
    return x


@dataclass
class StandFit:
    data: StandData
    points: int  # steady points
    dropped: int  # holds shorter than MIN_HOLD samples
    parameters: dict[str, Estimate] = field(default_factory=dict)
    not_fitted: dict[str, str] = field(default_factory=dict)  # name → why
    notes: list[str] = field(default_factory=list)


@dataclass
class Points:
    """Steady points: one per hold of the command (or one per sample), every quantity averaged."""

    thrust: np.ndarray
    speeds: np.ndarray
    squares: np.ndarray  # Σ ω² over the rotors, averaged as it is (the mean of squares, not the square of means)
    torque: np.ndarray | None
    command: np.ndarray | None
    voltage: np.ndarray | None
    current: np.ndarray | None
    dropped: int

    @property
    def turning(self) -> np.ndarray:
        largest = float(np.max(np.abs(self.speeds))) if self.speeds.size else 0.0
        return np.any(np.abs(self.speeds) > REST * largest, axis=1) if largest > 0 else np.zeros(len(self.speeds), bool)


def holds(command: np.ndarray) -> list[tuple[int, int]]:
    """[start, end) of each run of equal commands."""
    edges = np.flatnonzero(np.diff(command) != 0) + 1
    starts = np.concatenate([[0], edges])
    ends = np.concatenate([edges, [len(command)]])
    return list(zip(starts.tolist(), ends.tolist()))


def steady_points(data: StandData) -> Points:
    arrays = {
        "thrust": data.thrust,
        "speeds": data.speeds,
        "squares": np.sum(data.speeds**2, axis=1),
        "torque": data.torque,
        "command": data.command,
        "voltage": data.voltage,
        "current": data.current,
    }
    if data.command is None:
        return Points(**arrays, dropped=0)  # type: ignore[arg-type]
    kept = [(a, b) for a, b in holds(data.command) if b - a >= MIN_HOLD]
    dropped = len(holds(data.command)) - len(kept)
    means = {
        key: None if value is None else np.array([value[a + (b - a) // 2 : b].mean(axis=0) for a, b in kept])
        for key, value in arrays.items()
    }
    if not kept:
        means = {k: None if v is None else v[:0] for k, v in arrays.items()}
    return Points(**means, dropped=dropped)  # type: ignore[arg-type]


def least_squares(a: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray, float, int]:
    """Coefficients, their standard errors, the residual RMS and the degrees of freedom of y ≈ a·x."""
    x, *_ = np.linalg.lstsq(a, y, rcond=None)
    residual = y - a @ x
    dof = len(y) - a.shape[1]
    s2 = float(residual @ residual) / max(dof, 1)
    cov = s2 * np.linalg.pinv(a.T @ a)
    return x, np.sqrt(np.diag(cov)), float(np.sqrt(np.mean(residual**2))), dof


def fit_stand(data: StandData) -> StandFit:
    points = steady_points(data)
    turning = points.turning
    result = StandFit(data, len(points.thrust), points.dropped)
    if int(turning.sum()) < MIN_POINTS:
        where = "steady points (holds of at least 3 samples)" if data.command is not None else "rows"
        raise InputError(
            data.source,
            data.map.columns("thrust")[0],
            f"too few points: {int(turning.sum())} {where} with the rotors turning, at least {MIN_POINTS} needed",
        )
    squares = points.squares[turning]
    n = int(turning.sum())
    _propeller(result, points, turning, squares, n)
    _command_map(result, points)
    _time_constants(result, data)
    _motor(result, points)
    return result


def _propeller(result: StandFit, points: Points, turning: np.ndarray, squares: np.ndarray, n: int) -> None:
    rotors = result.data.rotors
    k, se, rms, dof = least_squares(squares[:, None], points.thrust[turning])
    peak = float(np.max(np.abs(points.thrust[turning])))
    note = f"RMS residual {100 * rms / peak:.1f} % of the largest thrust ({peak:.4g} N)"
    model = "thrust = k_F·Σω²" if rotors > 1 else "thrust = k_F·ω²"
    result.parameters["propeller.k_F"] = Estimate(float(k[0]), "N·s²/rad²", float(se[0]), dof, n, rms, "N", model, note)
    if np.any(~turning):
        rest = float(np.mean(points.thrust[~turning]))
        result.notes.append(f"the thrust reads {rest:.4g} N with the rotors at rest (kept: k_F·ω² has no offset)")
    if points.torque is None:
        result.not_fitted["propeller.k_m"] = "no torque column in the data"
        return
    c, se, rms, dof = least_squares(squares[:, None], points.torque[turning])
    model = "|torque| = k_m·Σω²" if rotors > 1 else "|torque| = k_m·ω²"
    k_m = Estimate(abs(float(c[0])), "N·m·s²/rad²", float(se[0]), dof, n, rms, "N·m", model)
    result.parameters["propeller.k_m"] = k_m
    if rotors > 1:
        result.notes.append("k_m from the stand's whole torque: right only when every rotor on it turns the same way")


def _command_map(result: StandFit, points: Points) -> None:
    """ω = scale·u + offset over the steady points with the rotors turning (PX4's and Gazebo's rotor map); with the
    supply voltage measured, u is taken at the reference voltage: u·V/V_ref."""
    names = ("command_scale", "command_offset")
    if points.command is None:
        for name in names:
            result.not_fitted[name] = "no command column in the data"
        return
    speed = points.speeds.mean(axis=1)
    use = (points.command > 0) & (speed > 0)
    if int(use.sum()) < MIN_POINTS:
        for name in names:
            result.not_fitted[name] = f"{int(use.sum())} steady points with command and speed > 0 (need {MIN_POINTS})"
        return
    u = points.command[use]
    plain = least_squares(np.column_stack([u, np.ones_like(u)]), speed[use])
    model = "ω = command_scale·u + command_offset"
    x, se, rms, dof = plain
    if points.voltage is not None:
        v_ref = float(np.median(points.voltage[use]))
        x, se, rms, dof = least_squares(np.column_stack([u * points.voltage[use] / v_ref, np.ones_like(u)]), speed[use])
        model = f"ω = command_scale·u·V/V_ref + command_offset, V_ref = {v_ref:.4g} V (the median supply voltage)"
        result.notes.append(
            f"command map: RMS residual {rms:.4g} rad/s with u corrected for the supply voltage, {plain[2]:.4g} without"
        )
    n = int(use.sum())
    result.parameters["command_scale"] = Estimate(float(x[0]), "rad/s", float(se[0]), dof, n, rms, "rad/s", model)
    result.parameters["command_offset"] = Estimate(float(x[1]), "rad/s", float(se[1]), dof, n, rms, "rad/s", model)


def _time_constants(result: StandFit, data: StandData) -> None:
    """A first-order response ω(t) = ω₁ + A·exp(−(t − t₀)/τ) fitted to each step of the command, t₀ the first
    sample at the new command; τ rising and falling from the steps up and down, 1σ from their scatter."""
    names = {"tau_up": "rising", "tau_down": "falling"}
    if data.time is None or data.command is None:
        missing = "time" if data.time is None else "command"
        for name in names:
            result.not_fitted[name] = f"no {missing} column in the data: steps cannot be timed"
        return
    from scipy.optimize import least_squares as solve

    speed = data.speeds.mean(axis=1)
    spans = holds(data.command)
    largest = float(np.max(np.abs(speed))) or 1.0
    taus: dict[str, list[float]] = {name: [] for name in names}
    residuals: dict[str, list[float]] = {name: [] for name in names}
    dt = float(np.median(np.diff(data.time)))
    for (a0, b0), (a1, b1) in zip(spans, spans[1:]):
        if b0 - a0 < MIN_HOLD or b1 - a1 < MIN_HOLD:
            continue
        w0 = float(speed[a0 + (b0 - a0) // 2 : b0].mean())
        w1 = float(speed[a1 + (b1 - a1) // 2 : b1].mean())
        if abs(w1 - w0) < STEP_MIN * largest:
            continue
        t = data.time[a1:b1] - data.time[a1]
        w = speed[a1:b1]

        def residual(p: np.ndarray, t: np.ndarray = t, w: np.ndarray = w) -> np.ndarray:
            return p[1] + p[2] * np.exp(-t / p[0]) - w  # the amplitude free: τ does not hang on when t₀ was

        span = float(t[-1]) or dt
        guess = np.array([max(span / 10, dt), w1, w0 - w1])
        fit = solve(residual, guess, bounds=([dt * 1e-3, -np.inf, -np.inf], [10 * span, np.inf, np.inf]))
        tau = float(fit.x[0])
        if not fit.success or tau > span / 3:
            continue  # the hold is too short to see it settle
        name = "tau_up" if w1 > w0 else "tau_down"
        taus[name].append(tau)
        residuals[name].append(float(np.sqrt(np.mean(fit.fun**2))))
    for name, direction in names.items():
        values = np.array(taus[name])
        if len(values) < 2:
            result.not_fitted[name] = f"{len(values)} {direction} steps that settle within their hold (need 2)"
            continue
        fast = values < 2 * dt
        note = f"{int(fast.sum())} of the steps faster than two samples: weakly resolved" if fast.any() else ""
        std = float(np.std(values, ddof=1) / math.sqrt(len(values)))
        rms = float(np.sqrt(np.mean(np.square(residuals[name]))))
        model = "ω(t) = ω₁ + A·exp(−(t − t₀)/τ) per step, τ their mean"
        result.parameters[name] = Estimate(
            float(values.mean()), "s", std, len(values) - 1, len(values), rms, "rad/s", model, note
        )


def _ratio(a: np.ndarray, x: np.ndarray, rms: float, dof: int) -> tuple[float, float]:
    """x[1]/x[0] and its 1σ by the delta method on the least-squares covariance of y ≈ a·x."""
    s2 = rms**2 * len(a) / max(dof, 1)
    cov = s2 * np.linalg.pinv(a.T @ a)
    ratio = float(x[1] / x[0])
    grad = np.array([-x[1] / x[0] ** 2, 1.0 / x[0]])
    return ratio, float(np.sqrt(grad @ cov[:2, :2] @ grad))


def _motor(result: StandFit, points: Points) -> None:
    """The steady motor equation of quadsym's ESC and BLDC model (docs/conventions.md): the ESC puts u·V on the
    winding, whose current i = (I − I_rest)/(N·u) by power balance, and u·V = R·i + k_e·ω; with torque measured,
    the torque per rotor = k_t·i − M₀ (friction). The electronics' current I_rest is fitted with them: taken from
    the points at rest, its error would be shared by every point and bias R, k_e and k_t beyond their 1σ."""
    names = ("motor.R", "motor.k_e", "motor.k_t")
    if points.voltage is None or points.current is None or points.command is None:
        missing = [q for q in ("voltage", "current", "command") if getattr(points, q) is None]
        for name in names:
            result.not_fitted[name] = f"no {' or '.join(missing)} column in the data"
        return
    speed = points.speeds.mean(axis=1)
    rotors = result.data.rotors
    use = (points.command >= MIN_COMMAND) & points.turning
    n = int(use.sum())
    if n < MIN_POINTS + 1:
        for name in names:
            result.not_fitted[name] = (
                f"{n} steady points with u ≥ {MIN_COMMAND} and rotors turning (need {MIN_POINTS + 1})"
            )
        return
    nu = rotors * points.command[use]
    current = points.current[use]
    a = np.column_stack([current / nu, -1.0 / nu, speed[use]])
    x, se, rms, dof = least_squares(a, points.command[use] * points.voltage[use])
    model = "u·V = R·i + k_e·ω, i = (I − I_rest)/(N·u)"
    r, k_e = float(x[0]), float(x[2])
    rest = ~points.turning
    measured = f"; {float(np.mean(points.current[rest])):.4g} A measured at rest" if rest.any() else ""
    if r <= 0 or k_e <= 0:
        why = (
            f"the fit gives R = {r:.3g} Ω, k_e = {k_e:.3g} V·s/rad: the data do not follow the ESC model"
            " u·V = R·i + k_e·ω (a command the firmware scales by the battery voltage, or a current not the motors')"
        )
        for name in names:
            result.not_fitted[name] = why
        return
    i_rest, i_rest_std = _ratio(a, x, rms, dof)
    note = f"I_rest = {i_rest:.4g} ± {i_rest_std:.2g} A fitted with them{measured}"
    if rest.any() and abs(i_rest - float(np.mean(points.current[rest]))) > 3 * i_rest_std:
        result.notes.append(
            f"the motor fit's I_rest ({i_rest:.3g} ± {i_rest_std:.2g} A) disagrees with the current measured at rest"
            f"{measured.removeprefix(';')}: the ESC model explains this motor loosely, take R and k_e with care"
        )
    result.parameters["motor.R"] = Estimate(r, "Ω", float(se[0]), dof, n, rms, "V", model, note)
    result.parameters["motor.k_e"] = Estimate(k_e, "V·s/rad", float(se[2]), dof, n, rms, "V", model, note)
    if points.torque is None:
        result.not_fitted["motor.k_t"] = "no torque column in the data: written as k_e (an ideal motor in SI units)"
        return
    a = np.column_stack([current / nu, -1.0 / nu, -np.ones(n)])
    x, se, rms, dof = least_squares(a, np.abs(points.torque[use]) / rotors)
    note = f"friction M₀ = {x[2]:.3g} ± {se[2]:.2g} N·m, I_rest = {x[1] / x[0]:.4g} A"
    model = "torque/N = k_t·i − M₀, i = (I − I_rest)/(N·u)"
    result.parameters["motor.k_t"] = Estimate(float(x[0]), "N·m/A", float(se[0]), dof, n, rms, "N·m", model, note)
