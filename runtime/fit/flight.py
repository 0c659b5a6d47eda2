"""`quadsym fit flight`: a flight log → the free parameters by least squares on the derived model: equation error
(below) or output error over short windows (output_error.py), with least squares or Huber's loss.

Each sample's logged state (velocity, attitude, body rates; the rotor speeds from the logged commands through the
frame's own first-order lag, or held at ω_ref(u) for a BLDC frame's steady speed) and commands go through the
generated CasADi `dynamics`; its linear acceleration, as a body specific force, and its angular acceleration are
compared with the logged ones. Gauss–Newton with CasADi's exact Jacobian in p (the lag's own numbers reach the
channels through the rotor speeds alone: ∂/∂Ω times the lag's central differences); every channel weighted by its
residual scatter; the standard errors from (JᵀWJ)⁻¹ inflated for the residuals' autocorrelation (docs/fitting.md).
Conventions: the log's NED world and FRD body are turned into quadsym's ENU and FLU."""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from quadsym.runtime.errors import InputError
from quadsym.runtime.fit.output import ROTOR_MODEL_KEYS
from quadsym.runtime.fit.stand import Estimate
from quadsym.runtime.spec import axes
from quadsym.runtime.spec.quantities import Group

CHANNELS = ("f_x", "f_y", "f_z", "dw_x", "dw_y", "dw_z")  # body specific force (m/s²) and ω̇ (rad/s²), FLU
MIN_ROWS = 50
SEPARABLE = 0.995  # |correlation| above this: the data cannot tell the two apart
WEAK = 0.3  # relative standard error above this: weakly identified


@dataclass
class FlightData:
    source: str
    sha256: str
    rows: int  # kept
    dropped: int  # rows with a NaN, dropped
    time: np.ndarray  # s, from 0
    command: np.ndarray  # rows × rotors, u in [0, 1]
    velocity: np.ndarray  # m/s, world ENU
    quaternion: np.ndarray  # body FLU → world ENU, scalar first
    rates: np.ndarray  # rad/s, body FLU
    force: np.ndarray  # specific force, m/s², body FLU
    angular: np.ndarray  # rad/s², body FLU

    @property
    def duration(self) -> float:
        return float(self.time[-1] - self.time[0]) if self.rows else 0.0

    @property
    def step(self) -> float:
        """s: the rows' usual spacing (the median of their steps)."""
        return float(np.median(np.diff(self.time)))


@dataclass
class FlightFit:
    data: FlightData
    parameters: dict[str, Estimate]
    initial: dict[str, float]
    correlation: list[list[float]]
    channels: dict[str, dict[str, float]]
    iterations: int
    notes: list[str] = field(default_factory=list)
    time_offset: float = 0.0  # s: the commands paired with the response this much later
    measured: np.ndarray | None = None  # rows × channel_names
    predicted: np.ndarray | None = None  # the fitted model's, rows × channel_names
    method: str = "equation"  # a key of METHODS
    loss: str = "l2"  # a member of LOSSES
    channel_names: tuple[str, ...] = CHANNELS
    sample_time: np.ndarray | None = None  # s, of each row of measured
    derivative_lag: tuple[float, float] = (0.0, 0.0)  # s: the specific force's and ω̇'s behind the logged states


def rotor_speeds(time: np.ndarray, command: np.ndarray, p: dict[str, Any]) -> np.ndarray:
    """The first-order lag of ω_ref(u) over the log (exact for u held over each sample; its up or down constant
    chosen by the sign of the step), from ω_ref at the first sample: rows × rotors, or with each of p's numbers
    an array of m sets, m × rows × rotors in one pass."""
    lag = {n: np.asarray(p[n], dtype=float)[..., None] for n in ROTOR_MODEL_KEYS}
    reference = np.moveaxis(lag["command_scale"][..., None] * command + lag["command_offset"][..., None], -2, 0)
    out = np.empty_like(reference)
    out[0] = reference[0]
    for k in range(1, len(time)):
        tau = np.where(reference[k - 1] > out[k - 1], lag["tau_up"], lag["tau_down"])
        out[k] = reference[k - 1] + (out[k - 1] - reference[k - 1]) * np.exp((time[k - 1] - time[k]) / tau)
    return np.moveaxis(out, 0, -2)


MAX_OFFSET = 10  # samples: the commands may lead or lag the measured response by up to this many rows


def _rows(n: int, samples: int) -> tuple[slice, slice]:
    """The measured rows and the command rows paired when the commands are `samples` rows earlier."""
    k = abs(samples)
    return (slice(k, n), slice(0, n - k)) if samples >= 0 else (slice(0, n - k), slice(k, n))


def shifted(data: FlightData, samples: int) -> FlightData:
    """The log with its commands `samples` rows earlier than the measured signals they are paired with (> 0: the
    vehicle answers a logged command that many rows late); the rows left without a partner are dropped."""
    measured, commands = _rows(data.rows, samples)
    return dataclasses.replace(data, rows=data.rows - abs(samples), time=data.time[measured] - data.time[measured][0],
                               command=data.command[commands], velocity=data.velocity[measured],
                               quaternion=data.quaternion[measured], rates=data.rates[measured],
                               force=data.force[measured], angular=data.angular[measured])  # fmt: skip


MAX_LAG = 0.05  # s: the longest filter lag looked for between the logged states and their logged derivatives
LAG_GAIN = 0.9  # a lag is taken only where it leaves at most this share of the mismatch at none (iris log: 0.12)


def derivative_lags(data: FlightData, g: float) -> tuple[float, float]:
    """How much later (s) the logged specific force and angular acceleration come than the logged velocity,
    attitude and rates they belong to (PX4 low-passes the angular acceleration it takes from the gyro): the delay of
    the states' own central-difference derivative that matches each best, within ±MAX_LAG."""
    step = data.step
    reach = max(1, round(MAX_LAG / step))
    even = np.abs(np.diff(data.time) - step) < 0.01 * step
    keep = np.r_[False, even[:-1] & even[1:], False]  # no gap on either side of the row
    keep[: reach + 1] = keep[-reach - 1 :] = False
    v_dot = np.gradient(data.velocity, data.time, axis=0) + np.array([0.0, 0.0, g])
    force = np.einsum("nji,nj->ni", axes.rotation(data.quaternion), v_dot)
    w_dot = np.gradient(data.rates, data.time, axis=0)
    return _lag(data.force, force, keep, step, reach), _lag(data.angular, w_dot, keep, step, reach)


def _lag(logged: np.ndarray, derivative: np.ndarray, keep: np.ndarray, step: float, reach: int) -> float:
    """The delay in whole rows that fits best, refined by the parabola through its neighbours' costs (whole rows
    only: an interpolated derivative has less noise, which would bias a finer search towards half rows); none
    unless it explains a tenth of the mismatch (a noisy gyro's derivative at 1 kHz moves the best by rows)."""

    def cost(rows: int) -> float:
        delayed = np.roll(derivative, rows, axis=0)
        return float(np.sum((logged - delayed)[keep] ** 2))

    costs = {k: cost(k) for k in range(-reach, reach + 1)}
    whole = min(costs, key=costs.__getitem__)
    if costs[whole] > LAG_GAIN * costs[0]:
        return 0.0
    if abs(whole) == reach:
        return whole * step
    before, at, after = costs[whole - 1], costs[whole], costs[whole + 1]
    curvature = before - 2 * at + after
    return step * (whole + (0.5 * (before - after) / curvature if curvature > 0 else 0.0))


def aligned(data: FlightData, lags: tuple[float, float]) -> tuple[FlightData, np.ndarray]:
    """The log with its velocity and attitude delayed by the specific force's lag and its rates by the angular
    acceleration's (derivative_lags), so that each row's state is the one its derivatives were measured at, and
    the mask of the rows kept: those whose delayed state lies within the log and reaches across no gap."""
    t = data.time
    kept = np.ones(data.rows, dtype=bool)
    if lags == (0.0, 0.0):
        return data, kept
    step = data.step
    index = np.arange(data.rows)
    for lag in lags:
        other = np.clip(np.searchsorted(t, t - lag, side="right" if lag > 0 else "left") - (lag > 0), 0, data.rows - 1)
        span = np.abs(t - t[other])
        kept &= (t - lag >= t[0]) & (t - lag <= t[-1]) & (np.abs(span - np.abs(index - other) * step) < 0.01 * step)

    def delayed(x: np.ndarray, lag: float) -> np.ndarray:
        return np.column_stack([np.interp(t - lag, t, c) for c in x.T])[kept]

    flips = np.einsum("ni,ni->n", data.quaternion[1:], data.quaternion[:-1]) < 0
    q = data.quaternion * np.where(np.cumsum(np.r_[False, flips]) % 2, -1.0, 1.0)[:, None]  # one hemisphere
    q = delayed(q, lags[0])
    return dataclasses.replace(
        data, rows=int(kept.sum()), time=t[kept] - t[kept][0], command=data.command[kept],
        velocity=delayed(data.velocity, lags[0]), quaternion=q / np.linalg.norm(q, axis=1)[:, None],
        rates=delayed(data.rates, lags[1]), force=data.force[kept], angular=data.angular[kept],
    ), kept  # fmt: skip


def _samples(data: FlightData, states: Group, omega: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The model's state at every row (its rotor speeds given), the attitude as CasADi's column-major 3 × 3, and
    the measured channels."""
    n = data.rows
    x = np.zeros((n, len(states)))
    x[:, states.indices(("vx", "vy", "vz"))] = data.velocity
    x[:, states.indices(("qw", "qx", "qy", "qz"))] = data.quaternion
    x[:, states.indices(("wx", "wy", "wz"))] = data.rates
    x[:, states.family("omega")] = omega
    x[:, states.index("z")] = 100.0  # out of any ground effect
    r_cols = axes.rotation(data.quaternion).transpose(0, 2, 1).reshape(n, 9).T
    return x, r_cols, np.column_stack([data.force, data.angular])


def offset_rows(data: FlightData, seconds: float | None) -> int | None:
    """A given time offset in rows of the log (None: to be estimated), within ±MAX_OFFSET rows."""
    if seconds is None:
        return None
    step = data.step
    rows = round(seconds / step)
    if not math.isfinite(seconds) or abs(rows) > MAX_OFFSET:
        raise InputError(
            f"argument --time-offset {seconds:g}", "--time-offset",
            f"must be within ±{MAX_OFFSET * step:.3g} s ({MAX_OFFSET} rows of {step:.3g} s), or auto",
        )  # fmt: skip
    return rows


def best_offset(data: FlightData, predict: Any, p0: np.ndarray, states: Group, omega: np.ndarray) -> int:
    """The shift of the commands (rows) within ±MAX_OFFSET at which the frame's own numbers predict the six
    channels best (each weighted by its scatter at no shift)."""
    costs, weights = {}, None
    every = 4  # of the rows: enough to tell the shifts apart, a quarter of the work
    for s in [0, *(k for k in range(-MAX_OFFSET, MAX_OFFSET + 1) if k)]:
        d = shifted(data, s)
        x, r_cols, measured = _samples(d, states, omega[_rows(data.rows, s)[1]])
        x, r_cols, measured, u = x[::every], r_cols[:, ::every], measured[::every], d.command[::every]
        residual = measured - np.array(predict.map(len(x))(x.T, u.T, np.tile(p0, (len(x), 1)).T, r_cols)).T
        weights = 1.0 / np.maximum(residual.std(axis=0), 1e-12) if weights is None else weights
        costs[s] = float(np.mean((residual * weights) ** 2))
    return min(costs, key=costs.__getitem__)


METHODS = {
    "equation": "equation error: body specific force and angular acceleration",
    "output": "output error over 0.5 s windows: velocity, attitude and body rates flown from each window's start",
}
LOSSES = ("l2", "huber")
TOLERANCE = 1e-7  # relative step of every free number at which Gauss–Newton stops
HUBER = 1.345  # × the residuals' robust scatter: Huber's threshold (95 % efficiency for Gaussian residuals)


def fit_flight(
    data: FlightData,
    vehicle,  # noqa: ANN001 - a Vehicle, unannotated to keep the vehicle out of this module's imports
    free: list[str],
    iterations: int = 20,
    offset: int | None = None,
    method: str = "equation",
    loss: str = "l2",
) -> FlightFit:
    """Gauss–Newton on the equation error of the six channels over every sample (`method="output"`: on the output
    error of short windows, output_error.py), the commands shifted by `offset` rows against the response (None:
    the best within ±MAX_OFFSET, by best_offset); `loss="huber"` weighs down outliers. With no iterations, the
    vehicle's own numbers judged on the data (a check on data the fit did not see)."""
    import casadi as ca

    p_group = vehicle.group("p")
    _check_free(vehicle, free)
    states = vehicle.states
    p0 = np.array(vehicle.p, dtype=float)
    values = dict(zip(p_group.names, p0.tolist(), strict=True))
    # one symbolic sample: the six predicted channels and their Jacobian in the free parameters
    f = vehicle.casadi["dynamics"]
    xs, us, ps = ca.SX.sym("x", len(states)), ca.SX.sym("u", data.command.shape[1]), ca.SX.sym("p", len(p0))
    r9 = ca.SX.sym("R", 9)
    rs = ca.reshape(r9, 3, 3)  # column-major
    xdot = f(xs, us, ca.DM.zeros(3), ps)
    g = values["g"] if "g" not in free else ps[p_group.index("g")]
    v_dot = xdot[states.indices(("vx", "vy", "vz"))]
    channels = ca.vertcat(rs.T @ (ca.vertcat(v_dot[0], v_dot[1], v_dot[2]) + ca.vertcat(0, 0, g)),
                          xdot[states.indices(("wx", "wy", "wz"))])  # fmt: skip
    k = p_group.indices(free)
    log_time, log_command = data.time, data.command
    omega = rotor_speeds(log_time, log_command, values)  # the frame's lag of the whole log's commands
    lags = derivative_lags(data, values["g"]) if method == "equation" else (0.0, 0.0)
    data, kept = aligned(data, lags)
    omega = omega[kept]
    if offset is None:
        offset = best_offset(data, ca.Function("predict", [xs, us, ps, r9], [channels]), p0, states, omega)
    commands = _rows(data.rows, offset)[1]
    data = shifted(data, offset)
    if method == "output":
        from quadsym.runtime.fit import output_error

        def speeds(p: np.ndarray) -> np.ndarray:
            return rotor_speeds(data.time, data.command, dict(zip(p_group.names, p.tolist(), strict=True)))

        problem = output_error.problem(data, vehicle, k, speeds)
        evaluate = problem.evaluate
        names = output_error.CHANNELS

        def outcome(residual: np.ndarray, extra: object) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
            """(measured, predicted, their times) of the fitted windows."""
            shaped = residual.reshape(problem.measured.shape)
            measured, pred = output_error.channels_of(problem, shaped, extra, vehicle)
            return measured, pred, data.time[output_error.sample_rows(problem)]
    else:
        x, r_cols, measured = _samples(data, states, omega[commands])
        w_cols = states.family("omega")
        lagged = [j for j, name in enumerate(free) if name in ROTOR_MODEL_KEYS]  # reach the channels through ω alone
        outputs = [channels, ca.jacobian(channels, ps)[:, k]] + [ca.jacobian(channels, xs[w_cols])] * bool(lagged)
        many = ca.Function("channels", [xs, us, ps, r9], outputs).map(data.rows)

        def lag_speeds(p: np.ndarray) -> np.ndarray:
            """The rotor speeds of the paired rows, from the whole log's commands through the lag of p (or of
            each row of p: m × rows × rotors)."""
            speeds = rotor_speeds(log_time, log_command, dict(zip(p_group.names, np.asarray(p).T, strict=True)))
            return speeds[..., kept, :][..., commands, :]

        def evaluate(p: np.ndarray) -> tuple[np.ndarray, np.ndarray, None]:
            if lagged:
                x[:, w_cols] = lag_speeds(p)
            pred, jac, *by_speed = many(x.T, data.command.T, np.tile(p, (data.rows, 1)).T, r_cols)
            jac = np.array(jac).reshape(6, data.rows, len(k)).transpose(1, 0, 2).reshape(-1, len(k))
            if lagged:
                jac[:, lagged] = through_speeds(np.array(by_speed[0]), lag_speeds, p, [k[j] for j in lagged])
            return measured - np.array(pred).T, jac, None

        names = CHANNELS

        def outcome(residual: np.ndarray, _: object) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
            return measured, measured - residual, data.time

    p, done, residual, jac, extra, weights, robust = gauss_newton(evaluate, p0, k, iterations, loss)
    residual = residual.reshape(-1, len(names))
    measured, pred, sample_time = outcome(residual, extra)
    fit = _summary(data, vehicle, free, p0, p, residual, jac, weights, robust, method)
    fit.iterations, fit.time_offset = done, offset * data.step
    fit.measured, fit.predicted, fit.channel_names, fit.sample_time = measured, pred, names, sample_time
    fit.loss, fit.derivative_lag = loss, lags
    fit.channels = _channel_stats(names, measured, pred)
    return fit


def through_speeds(by_speed: np.ndarray, speeds: Any, p: np.ndarray, indices: list[int]) -> np.ndarray:
    """The channels' Jacobian (rows·6 × len(indices)) in parameters that reach them through the rotor speeds
    alone: ∂channels/∂Ω (CasADi's: 6 × rotors for each row, the rows side by side) times ∂Ω/∂p_i, by central
    differences of the lag over the whole log (every p_i up and down in one pass)."""
    h = 1e-6 * np.maximum(np.abs(p[indices]), 1e-3)
    steps = np.zeros((len(indices), len(p)))
    steps[np.arange(len(indices)), indices] = h
    moved = speeds(np.concatenate([p + steps, p - steps]))  # 2·len(indices) × rows × rotors
    d_speeds = (moved[: len(indices)] - moved[len(indices) :]) / (2 * h[:, None, None])
    d_channels = by_speed.reshape(6, *d_speeds.shape[1:])  # channel, row, rotor
    return np.einsum("crw,irw->rci", d_channels, d_speeds).reshape(-1, len(indices))


def _check_free(vehicle, free: list[str]) -> None:  # noqa: ANN001
    p_group = vehicle.group("p")
    unknown = [n for n in free if n not in p_group.names]
    if unknown:
        raise InputError("--free", unknown[0], f"not a parameter of this model (it has {', '.join(p_group.names)})")
    if not free:
        raise InputError("--free", "", "name at least one parameter to fit")
    if {"m", "k_F"} <= set(free):
        raise InputError(
            "--free",
            "m,k_F",
            "flight data fix only k_F/m (thrust over mass): weigh the vehicle, or measure k_F on a stand",
        )
    if "i_1" in vehicle.states:
        raise InputError(str(vehicle.frame.source), "rotor_model.kind", 'fit flight needs kind = "first_order" for now')


def huber_threshold(wr: np.ndarray) -> np.ndarray:
    """Huber's c of scaled residuals (rows × channels): HUBER × each channel's robust scatter (1.4826 × its median
    absolute deviation)."""
    mad = np.median(np.abs(wr - np.median(wr, axis=0)), axis=0)
    return HUBER * np.maximum(1.4826 * mad, 1e-12)


def huber_weights(wr: np.ndarray, c: np.ndarray) -> np.ndarray:
    """Huber's IRLS weights min(1, c/|r|)."""
    return np.minimum(1.0, c / np.maximum(np.abs(wr), 1e-300))


def _robust(wr: np.ndarray, loss: str) -> tuple[np.ndarray, np.ndarray | None]:
    """The IRLS weights of the loss at these residuals, and Huber's c (None for l2)."""
    if loss != "huber":
        return np.ones_like(wr), None
    c = huber_threshold(wr)
    return huber_weights(wr, c), c


def _objective(wr: np.ndarray, c: np.ndarray | None) -> float:
    if c is None:
        return float(np.sum(wr**2))
    a = np.abs(wr)
    return float(np.sum(np.where(a <= c, a**2, 2 * c * a - c**2)))  # Huber's ρ, doubled


def relative(p: np.ndarray, k: list[int]) -> np.ndarray:
    """The free numbers' sizes, by which the steps and the covariance take each relative to itself (k_F ~ 1e-6
    beside command_scale ~ 1e3: unscaled, JᵀWJ is singular to round-off)."""
    return np.maximum(np.abs(p[k]), 1e-30)


def gauss_newton(evaluate: Any, p0: np.ndarray, k: list[int], iterations: int, loss: str) -> tuple:
    """Iterations of Gauss–Newton (iteratively reweighted for Huber's loss), each step halved until the loss
    falls; every channel weighted by its own scatter at the first evaluation. → (p, iterations done, residual,
    Jacobian, evaluate's third output, channel weights, robust weights of the last residual)."""
    p = p0.copy()
    residual, jac, extra = evaluate(p)
    n_ch = residual.shape[-1]
    weights = 1.0 / np.maximum(residual.reshape(-1, n_ch).std(axis=0), 1e-12)  # each channel by its own scatter
    done = 0
    while done < iterations:
        done += 1
        wr = residual.reshape(-1, n_ch) * weights
        robust, c = _robust(wr, loss)
        root = np.sqrt(robust * weights**2).reshape(-1)
        a, b = jac * root[:, None], residual.reshape(-1) * root
        scale = relative(p, k)
        delta = np.linalg.lstsq(a * scale, b, rcond=None)[0] * scale
        before, step = _objective(wr, c), 1.0
        while step >= 1 / 64:
            trial = p.copy()
            trial[k] += step * delta
            t_res, t_jac, t_extra = evaluate(trial)
            if _objective(t_res.reshape(-1, n_ch) * weights, c) <= before:
                break
            step /= 2
        if step < 1 / 64:
            break  # no step lowers the loss: at its minimum to round-off
        p, residual, jac, extra = trial, t_res, t_jac, t_extra
        if np.all(np.abs(step * delta) <= TOLERANCE * scale):
            break
    robust, _ = _robust(residual.reshape(-1, n_ch) * weights, loss)
    return p, done, residual, jac, extra, weights, robust


def _summary(data: FlightData, vehicle, free: list[str], p0: np.ndarray, p: np.ndarray, residual: np.ndarray,  # noqa: ANN001
             jac: np.ndarray, weights: np.ndarray, robust: np.ndarray, method: str) -> FlightFit:  # fmt: skip
    """Each number's 1σ from (JᵀWJ)⁻¹, inflated for the residuals' autocorrelation; the identifiability checks."""
    p_group = vehicle.group("p")
    k = p_group.indices(free)
    n_ch = residual.shape[1]
    root = np.sqrt(robust * weights**2).reshape(-1)
    a = jac * root[:, None]
    wr = residual * weights * np.sqrt(robust)
    dof = max(wr.size - len(k), 1)
    sigma2 = float((wr**2).sum()) / dof
    # residuals at 100 Hz are correlated (the PWM interpolated from a lower rate): inflate by (1 + ρ)/(1 − ρ)
    rho = np.array([np.corrcoef(wr[:-1, c], wr[1:, c])[0, 1] for c in range(n_ch)])
    inflation = float(np.clip(np.mean((1 + rho) / (1 - rho)), 1.0, 1e6))
    unreached = [free[i] for i in np.flatnonzero(~np.any(a != 0, axis=0))]
    if unreached:
        raise InputError(data.source, "--free", f"{unreached[0]} does not reach the fitted channels"
                         f" ({METHODS[method]}): the data cannot fix it")  # fmt: skip
    scale = relative(p, k)
    covariance = np.linalg.pinv((a * scale).T @ (a * scale)) * np.outer(scale, scale) * sigma2 * inflation
    std = np.sqrt(np.diag(covariance))
    corr = covariance / np.outer(std, std)
    notes = [f"standard errors × {math.sqrt(inflation):.3g} for the residuals' lag-1 autocorrelation"]
    for i in range(len(k)):
        for j in range(i):
            if abs(corr[i, j]) > SEPARABLE:
                raise InputError(
                    data.source, "--free", f"the data cannot separate {free[j]} and {free[i]} (correlation"
                    f" {corr[i, j]:.4f}): fix one of them from another measurement"
                )  # fmt: skip
    effective = int(dof / inflation)
    estimates = {}
    for i, name in enumerate(free):
        value = float(p[k[i]])
        note = "weakly identified" if std[i] > WEAK * abs(value) else ""
        if note:
            notes.append(f"{name} is weakly identified (1σ {std[i] / abs(value):.0%} of it)")
        unit = p_group.quantity(name).unit
        estimates[name] = Estimate(value, unit, float(std[i]), effective, data.rows, float(np.sqrt(sigma2)),
                                   "1 (weighted)", METHODS[method], note)  # fmt: skip
    if "k_m" in free and np.std(data.angular[:, 2]) < 0.05 and np.std(data.rates[:, 2]) < 0.05:
        notes.append("k_m is weakly identified: the log has little yaw excitation")
    initial = {name: float(p0[k[i]]) for i, name in enumerate(free)}
    return FlightFit(data, estimates, initial, corr.tolist(), {}, 0, notes, method=method)


def _channel_stats(names: tuple[str, ...], measured: np.ndarray, predicted: np.ndarray) -> dict[str, dict]:
    out = {}
    for c, name in enumerate(names):
        rmse = float(np.sqrt(np.mean((measured[:, c] - predicted[:, c]) ** 2)))
        var = float(np.var(measured[:, c]))
        out[name] = {"rmse": rmse, "r2": 1.0 - rmse**2 / var if var > 0 else math.nan}
    return out


FLIGHT_KEYS = {"k_F": "propeller.k_F", "k_m": "propeller.k_m", "I_rot": "propeller.I_rot", "g": "environment.g"}
FLIGHT_KEYS |= {n: f"rotor_model.{n}" for n in ROTOR_MODEL_KEYS}
FLIGHT_KEYS |= {"k_d": "aerodynamics.k_d", "k_z": "aerodynamics.k_z"}


def report(fit: FlightFit) -> dict[str, object]:
    """REPORT.json's content (issue 21's schema, with each number's unit and 95 % interval)."""
    return {
        "parameters": {
            name: {"value": e.value, "std": e.std, "ci95": list(e.ci95), "initial": fit.initial[name], "unit": e.unit}
            | ({"note": e.note} if e.note else {})
            for name, e in fit.parameters.items()
        },
        "correlation": {"names": list(fit.parameters), "matrix": fit.correlation},
        "channels": fit.channels,
        "data": {
            "file": fit.data.source,
            "sha256": fit.data.sha256,
            "rows": fit.data.rows,
            "dropped": fit.data.dropped,
            "duration": fit.data.duration,
            "time_offset": fit.time_offset,
            "derivative_lag": {"force": fit.derivative_lag[0], "angular": fit.derivative_lag[1]},
        },
        "method": f"{METHODS[fit.method]}; Gauss-Newton with CasADi's exact Jacobian"
        + (", Huber's loss (iteratively reweighted)" if fit.loss == "huber" else ""),
        "iterations": fit.iterations,
        "notes": fit.notes,
    }


def fitted_frame_text(fit: FlightFit, frame_path: Path, out: Path) -> str:
    """The frame's own text with each fitted number where it stands and a comment of its 1σ and data."""
    from quadsym.runtime.fit.frame_text import check_rewrite, replace_values, significant
    from quadsym.runtime.spec.frame import parse_frame

    original = frame_path.read_text(encoding="utf-8")
    values, notes = {}, {}
    for name, e in fit.parameters.items():
        key = FLIGHT_KEYS.get(name)
        if key is None:
            continue  # mass properties and geometry: reported only
        values[key] = significant(e.value, e.std)
        notes[key] = f"fitted: ±{e.std:.2g} {e.unit} (1σ) from {Path(fit.data.source).name}, {fit.data.rows} rows"
    text = replace_values(original, str(frame_path), values, notes)
    try:
        parse_frame(check_rewrite(original, text, str(frame_path), values), str(out))
    except InputError as exc:
        name = next((n for n, key in FLIGHT_KEYS.items() if key == exc.key and n in fit.parameters), None)
        if name is None:
            raise
        raise InputError(fit.data.source, "--free", f"the frame refuses the fitted {name}: {exc.problem}; the data"
                         f" ask for what the model lacks: hold {name} at the frame's value") from None  # fmt: skip
    return text


DISPERSION_SIGMAS = 4.0  # the truncation of each drawn number: its value ± this many σ (and above 0)


def dispersion_text(fit: FlightFit, frame_out: Path, study_out: Path, scenario: str, runs: int = 100) -> str:
    """A study file that flies the fitted frame with each fitted number drawn about its value with its 1σ."""
    from quadsym.runtime.fit.output import environment

    varies = []
    for name, e in fit.parameters.items():
        key = FLIGHT_KEYS.get(name)
        if key is None or not (e.std > 0 and math.isfinite(e.std)):
            continue
        low = max(e.value - DISPERSION_SIGMAS * e.std, e.value * 1e-3)
        varies.append({"key": key, "name": name, "value": repr(e.value), "std": repr(e.std), "unit": e.unit,
                       "low": repr(low), "high": repr(e.value + DISPERSION_SIGMAS * e.std)})  # fmt: skip
    names = list(fit.parameters)
    correlation = [
        f"{a:>14} " + " ".join(f"{fit.correlation[i][j]:+.3f}" for j in range(len(names))) for i, a in enumerate(names)
    ]
    drawn = [names.index(v["name"]) for v in varies]  # the fitted numbers the study varies, in the fit's order
    joint = None
    if len(drawn) > 1:
        matrix = np.array(fit.correlation)[np.ix_(drawn, drawn)]
        matrix = (matrix + matrix.T) / 2
        np.fill_diagonal(matrix, 1.0)
        joint = {"names": [v["key"] for v in varies], "matrix": [[repr(float(x)) for x in row] for row in matrix]}
    return (
        environment()
        .get_template("dispersion.toml.j2")
        .render(
            data=Path(fit.data.source).name,
            rows=fit.data.rows,
            sigmas=f"{DISPERSION_SIGMAS:g}",
            correlation=[f"{'correlation':>14} " + " ".join(f"{n:>6}" for n in names), *correlation],
            self_name=study_out.name,
            out_name=f"{study_out.stem}_results",
            name=study_out.stem,
            frame=frame_out.name if frame_out.parent == study_out.parent else str(frame_out.resolve()),
            scenario=scenario,
            runs=runs,
            varies=varies,
            joint=joint,
        )
    )
