"""`quadsym fit` end to end, as a user runs it (the command line in a fresh process: start-up, the model's load,
reading the data, the fit, the frame, the report and its figure written), on the bundled data of
tests/data/sysid, beside a plain least-squares fit of the same data written in NumPy (the README's: thrust
against Σω² on the stand; on the flight, k_F from the body's vertical specific force with the mass given and k_m
from the yaw acceleration with I_zz given, ω = ω_ref(u) with no lag and no rotor drag), each against the truth."""

from __future__ import annotations

import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

DATA = Path(__file__).parent.parent / "tests" / "data" / "sysid"
STAND, LOG = DATA / "crazyflie21_thrust_stand.csv", DATA / "iris_sitl_flight.csv"
STAND_K_F = 2.02e-8  # N·s²/rad² per motor, the data's published value
IRIS = {"k_F": 5.84e-6, "k_m": 3.504e-7}  # the SDF's motorConstant and 0.06 × it
GOALS = {"stand": 1.0, "flight": 10.0}  # s end to end (issue 21)
REPEATS = 3  # runs of each command: its best counts


def run_fit(args: list[str]) -> tuple[float, dict[str, float]]:
    """(the best wall time of `quadsym ARGS` in a fresh interpreter, its outputs in a new folder each run; the
    fitted values its report gives)."""
    import json

    best, values = np.inf, {}
    for _ in range(REPEATS):
        with tempfile.TemporaryDirectory() as tmp:
            report = Path(tmp) / "fit.json"
            outputs = ["--out", str(Path(tmp) / "fit.toml"), "--report", str(report)]
            start = time.perf_counter()
            subprocess.run([sys.executable, "-m", "quadsym.runtime.cli", *args, *outputs], check=True,
                           capture_output=True)  # fmt: skip
            best = min(best, time.perf_counter() - start)
            values = {name: float(e["value"]) for name, e in json.loads(report.read_text())["parameters"].items()}
    return best, values


def plain_stand() -> tuple[float, float]:
    """(k_F, seconds): thrust (the cell's grams-force of all four motors) against Σω² by least squares."""
    start = time.perf_counter()
    table = np.genfromtxt(STAND, delimiter=",", names=True)
    omega = np.column_stack([table[f"rpm{i}"] for i in range(1, 5)]) * (2 * np.pi / 60)
    thrust = table["weightg"] * 9.81e-3
    squares = (omega**2).sum(axis=1)
    k_f = float(squares @ thrust / (squares @ squares))
    return k_f, time.perf_counter() - start


def plain_flight() -> tuple[dict[str, float], float]:
    """({k_F, k_m}, seconds): the iris log's vertical specific force and yaw acceleration regressed on Σω² and
    −Σ s_i·ω_i², ω_i = 1000·u_i + 100 (the SDF's map, no lag), m = 1.55 kg and the frame's inertia given."""
    from quadsym.runtime.fit.flight_map import read_ddd
    from quadsym.runtime.spec.frame import load_frame

    start = time.perf_counter()
    data, frame = read_ddd(LOG), load_frame("iris_gazebo")
    spin = np.array([r.spin for r in frame.rotors])
    (i_xx, _, _), (_, i_yy, _), (_, _, i_zz) = frame.inertia_override
    omega = 1000.0 * data.command + 100.0
    squares = (omega**2).sum(axis=1)
    k_f = 1.55 * float(squares @ data.force[:, 2] / (squares @ squares))
    w = data.rates
    torque = i_zz * data.angular[:, 2] - (i_xx - i_yy) * w[:, 0] * w[:, 1]
    drive = -(spin * omega**2).sum(axis=1)
    k_m = float(drive @ torque / (drive @ drive))
    return {"k_F": k_f, "k_m": k_m}, time.perf_counter() - start


def _error(value: float, truth: float) -> str:
    return f"{value / truth - 1:+.1%}"


def report() -> list[str]:
    lines = ["quadsym fit end to end (the command line in a fresh process, best of 3), beside a plain least squares"]
    stand_args = ["fit", "stand", str(STAND), "--format", "crazyflie21"]
    seconds, values = run_fit(stand_args)
    k_f = next(v for k, v in values.items() if k.endswith("k_F"))
    plain, plain_s = plain_stand()
    lines.append(
        f"  stand (Crazyflie 2.1, 2,573 rows): {seconds:.2f} s (goal ≤ {GOALS['stand']:g} s:"
        f" {'met' if seconds <= GOALS['stand'] else 'not met'}), k_F {_error(k_f, STAND_K_F)} of 2.02e-8;"
        f" plain least squares {plain_s * 1e3:.0f} ms, k_F {_error(plain, STAND_K_F)}"
    )
    plain, plain_s = plain_flight()
    lines.append(
        f"  plain least squares on the iris log: {plain_s * 1e3:.0f} ms, k_F {_error(plain['k_F'], IRIS['k_F'])},"
        f" k_m {_error(plain['k_m'], IRIS['k_m'])} (ω without the rotor lag; no rotor drag)"
    )
    flight = ["fit", "flight", str(LOG), "--frame", "iris_gazebo"]
    for free, extra in (("k_F,k_m", []), ("k_F,k_m", ["--method", "output"]), ("k_F,k_m,tau_up,tau_down", [])):
        args = [*flight, "--free", free, *extra]
        seconds, values = run_fit(args)
        errors = ", ".join(f"{n} {_error(v, IRIS[n])}" for n, v in values.items() if n in IRIS)
        lags = ", ".join(f"{n} {_error(values[n], t)}" for n, t in (("tau_up", 0.0125), ("tau_down", 0.025))
                         if n in values)  # fmt: skip
        method = "output error" if extra else "equation error"
        goal = f"goal ≤ {GOALS['flight']:g} s: {'met' if seconds <= GOALS['flight'] else 'not met'}"
        lines.append(
            f"  iris SITL log (55.6 s), {method}, --free {free}: {seconds:.2f} s ({goal}), {errors}"
            + (f", {lags}" if lags else "")
        )
    return lines
