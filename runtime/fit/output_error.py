"""Output error over short windows (multiple shooting, each window's initial state taken from the log rather than
estimated): each window of the log starts from the log's own state at its first row, and the derived model flies
the logged commands across it (RK4, each command held over its sample); the velocity, attitude and body rates it
predicts are compared with the logged ones. Short windows keep the prediction's drift (an unmodelled gust, an
attitude estimate's error) from dominating; the whole window is one CasADi function whose exact Jacobian in the
free parameters Gauss–Newton uses (docs/fitting.md)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

CHANNELS = ("v_x", "v_y", "v_z", "att_x", "att_y", "att_z", "w_x", "w_y", "w_z")  # m/s ENU, rad body, rad/s FLU
WINDOW = 0.5  # s: each window's length


@dataclass
class Windows:
    """The log cut into windows of `length` evenly spaced rows: their first rows, and what they are flown with."""

    starts: np.ndarray  # the first row of each window
    length: int  # rows per window, its first included
    step: float  # s between rows

    def rows(self) -> np.ndarray:
        """windows × length: the log's rows of each window."""
        return self.starts[:, None] + np.arange(self.length)[None, :]


def windows(time: np.ndarray, seconds: float = WINDOW) -> Windows:
    """Consecutive windows of `seconds`, none across a gap of the log (rows dropped on the ground, a pause)."""
    step = float(np.median(np.diff(time)))
    length = max(int(round(seconds / step)) + 1, 3)
    even = np.abs(np.diff(time) - step) <= 0.5 * step
    starts, k = [], 0
    while k + length <= len(time):
        bad = np.flatnonzero(~even[k : k + length - 1])
        if bad.size:
            k += int(bad[-1]) + 1
            continue
        starts.append(k)
        k += length - 1  # the next window starts where this one ends
    return Windows(np.array(starts, dtype=int), length, step)


def window_function(vehicle: Any, w: Windows, free: list[int]) -> Any:
    """window(x0, U, Qm, p, pf) → (Y, dY/dpf, Qp): the model flown from x0 through the window's commands U, with
    the free entries of p replaced by pf; Y stacks, for each row after the first, the predicted velocity, the
    attitude error 2·vec(q_m* ⊗ q_p) against the measured Qm (body axes, rad) and the predicted body rates."""
    import casadi as ca

    s, f = vehicle.states, vehicle.casadi["dynamics"]
    nx, nu, n_p, nd = len(s), len(vehicle.group("u")), len(vehicle.p), len(vehicle.group("d"))
    x, u, p = ca.MX.sym("x", nx), ca.MX.sym("u", nu), ca.MX.sym("p", n_p)
    substeps = substeps_of(vehicle, w.step)
    h = w.step / substeps
    y, d = x, ca.DM.zeros(nd)
    for _ in range(substeps):
        k1 = f(y, u, d, p)
        k2 = f(y + h / 2 * k1, u, d, p)
        k3 = f(y + h / 2 * k2, u, d, p)
        k4 = f(y + h * k3, u, d, p)
        y = y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)  # RK4
    flown = ca.Function("step", [x, u, p], [y]).expand().mapaccum("flown", w.length - 1)  # SX: a fast VM
    x0, controls = ca.MX.sym("x0", nx), ca.MX.sym("U", nu, w.length - 1)
    measured_q, fixed, pf = ca.MX.sym("Qm", 4, w.length - 1), ca.MX.sym("p", n_p), ca.MX.sym("pf", len(free))
    used = ca.vertcat(*[pf[free.index(i)] if i in free else fixed[i] for i in range(n_p)])
    states = flown(x0, controls, ca.repmat(used, 1, w.length - 1))
    v, q, rate = (states[s.indices(names), :] for names in (("vx", "vy", "vz"), ("qw", "qx", "qy", "qz"),
                                                          ("wx", "wy", "wz")))  # fmt: skip
    qm = measured_q
    error = ca.vertcat(  # vector part of q_m* ⊗ q_p, doubled: the small rotation from measured to predicted
        qm[0, :] * q[1, :] - qm[1, :] * q[0, :] - qm[2, :] * q[3, :] + qm[3, :] * q[2, :],
        qm[0, :] * q[2, :] + qm[1, :] * q[3, :] - qm[2, :] * q[0, :] - qm[3, :] * q[1, :],
        qm[0, :] * q[3, :] - qm[1, :] * q[2, :] + qm[2, :] * q[1, :] - qm[3, :] * q[0, :],
    )
    sign = ca.sign(qm[0, :] * q[0, :] + ca.sum1(qm[1:, :] * q[1:, :]))  # the shorter way round
    error = 2 * error * ca.repmat(sign, 3, 1)
    out = ca.vertcat(v, error, rate)
    inputs = [x0, controls, measured_q, fixed, pf]
    window = ca.Function("window", inputs, [out, ca.jacobian(ca.vec(out), pf), q])
    return ca.Function("window", inputs, window.call(inputs), _jit())  # compiled: 12× CasADi's virtual machine


def _jit() -> dict[str, object]:
    """CasADi's options to compile a function with the C compiler the runtime builds with (a few seconds)."""
    from quadsym.runtime.vehicle.library import compiler

    return {"jit": True, "compiler": "shell", "jit_temp_suffix": True,
            "jit_options": {"compiler": compiler(), "flags": ["-O1"], "verbose": False}}  # fmt: skip


def substeps_of(vehicle: Any, step: float) -> int:
    """RK4 steps per row of the log: none longer than the rotors' fastest time constant (|λ·h| ≤ 1, well inside
    RK4's stability), at least one."""
    taus = [vehicle.parameter(n) for n in ("tau_up", "tau_down") if n in vehicle.group("p").names]
    return max(1, math.ceil(step / min(taus))) if taus else 1


@dataclass
class Problem:
    """One Gauss–Newton model of the log: the windows, their measured channels and how to predict them."""

    w: Windows
    measured: np.ndarray  # windows × (length − 1) × 9; the attitude entries 0 (the error is predicted)
    attitude: np.ndarray  # windows × (length − 1) × 4: measured quaternions
    evaluate: Any  # p → (residual windows×rows×9, Jacobian (windows×rows×9) × free, predicted quaternions)


def problem(data: Any, vehicle: Any, free: list[int], omega: Any, seconds: float = WINDOW) -> Problem:
    """The log's windows and the function that flies them; `omega(p)` gives the rotor speeds at every row."""
    s = vehicle.states
    w = windows(data.time, seconds)
    if len(w.starts) == 0:
        from quadsym.runtime.errors import InputError

        why = f"output error needs {seconds:g} s of evenly spaced rows; the log has none"
        raise InputError(data.source, "--method", why)
    rows = w.rows()
    after = rows[:, 1:]
    n = len(w.starts)
    measured = np.zeros((n, w.length - 1, 9))
    measured[..., 0:3] = data.velocity[after]
    measured[..., 6:9] = data.rates[after]
    window = window_function(vehicle, w, free).map(n, "thread", 2)
    u = data.command[rows[:, :-1]].transpose(2, 1, 0).reshape(data.command.shape[1], -1, order="F")
    q_cols = data.quaternion[after].transpose(2, 1, 0).reshape(4, -1, order="F")

    first = w.starts
    x0 = np.zeros((n, len(s)))  # each window's start; only the rotor speeds depend on p
    x0[:, s.indices(("vx", "vy", "vz"))] = data.velocity[first]
    x0[:, s.indices(("qw", "qx", "qy", "qz"))] = data.quaternion[first]
    x0[:, s.indices(("wx", "wy", "wz"))] = data.rates[first]
    x0[:, s.index("z")] = 100.0  # out of any ground effect
    rotors = s.family("omega")

    def evaluate(p: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        x0[:, rotors] = omega(p)[first]
        out, jac, q = window(x0.T, u, q_cols, np.tile(p, (n, 1)).T, np.tile(p[free], (n, 1)).T)
        out = np.array(out).T.reshape(n, w.length - 1, 9)
        jac = np.array(jac).reshape(-1, len(free), n, order="F").transpose(2, 0, 1).reshape(-1, len(free))
        q = np.array(q).reshape(4, -1, n, order="F").transpose(2, 1, 0)
        # the measured attitude entries are 0: their residual is the predicted error's negative
        return measured - out, jac, q  # the Jacobian of the prediction, as Gauss–Newton takes it

    return Problem(w, measured, data.quaternion[after], evaluate)


def channels_of(problem: Problem, residual: np.ndarray, q_predicted: np.ndarray, vehicle: Any) -> tuple[Any, Any]:
    """Measured and predicted rows × 9 for the report: velocity and rates as flown, the attitude as the model's
    Z-Y-X Euler angles (rad, its `attitude` function) of the logged and the predicted quaternions."""
    measured = problem.measured.copy()
    predicted = measured - residual
    s = vehicle.states
    angles = vehicle.casadi["attitude"].map(residual.shape[0] * residual.shape[1])
    for out, q in ((measured, problem.attitude), (predicted, q_predicted)):
        x = np.zeros((q.shape[0] * q.shape[1], len(s)))
        x[:, s.indices(("qw", "qx", "qy", "qz"))] = q.reshape(-1, 4)
        out[..., 3:6] = np.unwrap(np.array(angles(x.T)).T.reshape(*q.shape[:2], 3), axis=1)
    return measured.reshape(-1, 9), predicted.reshape(-1, 9)


def sample_rows(problem: Problem) -> np.ndarray:
    """The log's row of every residual row, for plotting against time."""
    return problem.w.rows()[:, 1:].reshape(-1)
