"""`quadsym fit flight`: a flight log → the free parameters by least squares on the derived model (equation error).

Each sample's logged state (velocity, attitude, body rates; the rotor speeds from the logged commands through the
frame's own first-order lag, or held at ω_ref(u) for a BLDC frame's steady speed) and commands go through the
generated CasADi `dynamics`; its linear acceleration, as a body specific force, and its angular acceleration are
compared with the logged ones. Gauss–Newton with CasADi's exact Jacobian in p; every channel weighted by its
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
    measured: np.ndarray | None = None  # rows × CHANNELS
    predicted: np.ndarray | None = None  # the fitted model's, rows × CHANNELS


def rotor_speeds(time: np.ndarray, command: np.ndarray, p: dict[str, float]) -> np.ndarray:
    """The first-order lag of ω_ref(u) over the log (exact for u held over each sample; its up or down constant
    chosen by the sign of the step), from ω_ref at the first sample."""
    reference = p["command_scale"] * command + p["command_offset"]
    out = np.empty_like(reference)
    out[0] = reference[0]
    for k in range(1, len(time)):
        dt = time[k] - time[k - 1]
        tau = np.where(reference[k - 1] > out[k - 1], p["tau_up"], p["tau_down"])
        out[k] = reference[k - 1] + (out[k - 1] - reference[k - 1]) * np.exp(-dt / tau)
    return out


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
    step = float(np.median(np.diff(data.time)))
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


def fit_flight(
    data: FlightData,
    vehicle,  # noqa: ANN001 - a Vehicle, unannotated to keep the vehicle out of this module's imports
    free: list[str],
    iterations: int = 20,
    offset: int | None = None,
) -> FlightFit:
    """Gauss–Newton on the equation error of the six channels over every sample, the commands shifted by `offset`
    rows against the response (None: the best within ±MAX_OFFSET, by best_offset); with no iterations, the
    vehicle's own numbers judged on the data (a check on data the fit did not see)."""
    import casadi as ca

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
    states = vehicle.states
    if "i_1" in states:
        raise InputError(str(vehicle.frame.source), "rotor_model.kind", 'fit flight needs kind = "first_order" for now')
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
    omega = rotor_speeds(data.time, data.command, values)  # the frame's lag of the whole log's commands
    if offset is None:
        offset = best_offset(data, ca.Function("predict", [xs, us, ps, r9], [channels]), p0, states, omega)
    commands = _rows(data.rows, offset)[1]
    data = shifted(data, offset)
    x, r_cols, measured = _samples(data, states, omega[commands])
    n = data.rows
    one = ca.Function("channels", [xs, us, ps, r9], [channels, ca.jacobian(channels, ps)[:, k]])
    many = one.map(n)
    p = p0.copy()
    weights, done = None, 0
    while done < iterations:
        done += 1
        pred, jac = many(x.T, data.command.T, np.tile(p, (n, 1)).T, r_cols)
        pred, jac = np.array(pred).T, np.array(jac).reshape(6, n, len(k)).transpose(1, 0, 2)
        residual = measured - pred
        if weights is None:
            weights = 1.0 / np.maximum(residual.std(axis=0), 1e-12)  # each channel by its own scatter
        a = (jac * weights[None, :, None]).reshape(-1, len(k))
        b = (residual * weights).reshape(-1)
        scale = np.maximum(np.abs(p[k]), 1e-30)
        delta = np.linalg.lstsq(a * scale, b, rcond=None)[0] * scale
        p[k] += delta
        if np.all(np.abs(delta) <= 1e-10 * scale):
            break
    pred, jac = many(x.T, data.command.T, np.tile(p, (n, 1)).T, r_cols)
    pred, jac = np.array(pred).T, np.array(jac).reshape(6, n, len(k)).transpose(1, 0, 2)
    residual = measured - pred
    if weights is None:  # no iteration: the frame's numbers as they are, weighted as a first step would be
        weights = 1.0 / np.maximum(residual.std(axis=0), 1e-12)
    a = (jac * weights[None, :, None]).reshape(-1, len(k))
    wr = residual * weights
    dof = max(wr.size - len(k), 1)
    sigma2 = float((wr**2).sum()) / dof
    # residuals at 100 Hz are correlated (the PWM interpolated from a lower rate): inflate by (1 + ρ)/(1 − ρ)
    rho = np.array([np.corrcoef(wr[:-1, c], wr[1:, c])[0, 1] for c in range(6)])
    inflation = float(np.clip(np.mean((1 + rho) / (1 - rho)), 1.0, 1e6))
    covariance = np.linalg.pinv(a.T @ a) * sigma2 * inflation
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
        estimates[name] = Estimate(value, unit, float(std[i]), effective, n, float(np.sqrt(sigma2)), "1 (weighted)",
                                   "equation error: body specific force and angular acceleration", note)  # fmt: skip
    if "k_m" in free and np.std(data.angular[:, 2]) < 0.05:
        notes.append("k_m is weakly identified: the log has little yaw excitation")
    channel_stats = {}
    for c, name in enumerate(CHANNELS):
        rmse = float(np.sqrt(np.mean(residual[:, c] ** 2)))
        var = float(np.var(measured[:, c]))
        channel_stats[name] = {"rmse": rmse, "r2": 1.0 - rmse**2 / var if var > 0 else math.nan}
    initial = {name: float(p0[k[i]]) for i, name in enumerate(free)}
    time_offset = offset * float(np.median(np.diff(data.time)))
    return FlightFit(data, estimates, initial, corr.tolist(), channel_stats, done, notes, time_offset, measured, pred)


FLIGHT_KEYS = {"k_F": "propeller.k_F", "k_m": "propeller.k_m", "I_rot": "propeller.I_rot", "g": "environment.g"}
FLIGHT_KEYS |= {n: f"rotor_model.{n}" for n in ("command_scale", "command_offset", "tau_up", "tau_down")}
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
        },
        "method": "equation error, Gauss-Newton with CasADi's exact Jacobian",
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
    parse_frame(check_rewrite(original, text, str(frame_path), values), str(out))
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
        )
    )
