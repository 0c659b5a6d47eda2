"""Control laws as units: each bundled law flies, the LQR design agrees with python-control and with its own linear
model, a user's law file flies as a bundled one, trajectories carry their own derivatives, and bad laws and
commands are refused with one line."""

from __future__ import annotations

import dataclasses
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from quadsym.runtime import Vehicle, load_scenario, simulate
from quadsym.runtime.control import lqr
from quadsym.runtime.errors import InputError
from quadsym.runtime.flight.trajectory import evaluate
from quadsym.runtime.spec.frame import bundled_frames
from quadsym.runtime.spec.scenario import Trajectory, with_law
from quadsym.runtime.vehicle.controller import gain_context

PD_LAW = """
import casadi as ca

GAINS = {"kp_att": (6.0, "1/s²", "attitude stiffness"), "kd_att": (5.0, "1/s", "attitude damping"),
         "kp_z": (4.0, "1/s²", "altitude stiffness"), "kd_z": (4.0, "1/s", "altitude damping")}
REFERENCES = "attitude"


def build(m):
    phi, theta, psi = m.attitude()
    k, r, x = m.k, m.ref, m.x
    j = m.central_inertia()
    acc = k["kp_z"] * (r["altitude_cmd"] - x["z"]) - k["kd_z"] * x["vz"]
    thrust = m.mass * (m.gravity + acc) / (ca.cos(phi) * ca.cos(theta))
    err = [r["phi_cmd"] - phi, r["theta_cmd"] - theta, ca.atan2(ca.sin(r["psi_cmd"] - psi), ca.cos(r["psi_cmd"] - psi))]
    rate = [x["wx"], x["wy"], x["wz"]]
    moment = [j[a, a] * (k["kp_att"] * err[a] - k["kd_att"] * rate[a]) for a in range(3)]
    top = k["thrust_max"]
    return m.thrusts_to_commands(m.allocate(thrust, *moment, top, 1.0))
"""

ATTITUDE_SCENARIO = """
duration = 4.0
[initial]
on_ground = false
position = [0.0, 0.0, 2.0]
[[command]]
t = 0.5
roll = 10.0
[limits]
altitude_max = 50.0
roll_max = 45.0
pitch_max = 45.0
yaw_rate_max = 90.0
[integration]
controller_rate = 1000.0
substeps = 2
[controller]
law = "{law}"
"""


@pytest.fixture(scope="module")
def vehicle() -> Vehicle:
    return Vehicle.load()


def test_position_laws_hold_a_step(vehicle: Vehicle) -> None:
    scenario = load_scenario("position_step")
    for law in ("geometric", "lqr"):
        f = simulate(vehicle, with_law(scenario, law))
        end = np.array([f.at(10.0, n) for n in ("x", "y", "z")])
        assert np.abs(end - [1.0, 1.0, 3.0]).max() < 0.1, (law, end)
        assert abs(np.degrees(f.at(10.0, "psi")) - 90.0) < 8.0, law  # 4 s after the 90° yaw step


def test_geometric_law_tracks_a_circle(vehicle: Vehicle) -> None:
    f = simulate(vehicle, load_scenario("circle"))
    t = f.t[f.t >= 8.0]
    path = evaluate(load_scenario("circle").trajectory, t)[0]
    flown = np.stack([np.interp(t, f.t, f[n]) for n in ("x", "y", "z")])
    assert np.abs(flown - path).max() < 0.15  # the second lap, feed-forward of velocity, acceleration and jerk


def test_lqr_eigenvalues_equal_python_controls(vehicle: Vehicle) -> None:
    control = pytest.importorskip("control")
    ctx = gain_context(vehicle, lqr.LAW.settings({}), 1e-3)
    design = lqr.design(ctx)
    k, _, eigenvalues = control.dlqr(design.F, design.G, design.Q, design.R)
    assert np.allclose(k, design.K, rtol=1e-6, atol=1e-9)
    mine, theirs = np.sort_complex(design.closed_loop_eigenvalues()), np.sort_complex(np.asarray(eigenvalues))
    assert np.abs(mine - theirs).max() < 1e-8
    assert np.abs(mine).max() < 1.0  # stable


def test_lqr_nonlinear_loop_follows_its_linear_model_for_a_small_step(vehicle: Vehicle, tmp_path: Path) -> None:
    text = ATTITUDE_SCENARIO.format(law="lqr").replace("roll = 10.0", "x = 0.01").replace("t = 0.5", "t = 0.0")
    path = tmp_path / "step.toml"
    path.write_text(text.replace("substeps = 2", "substeps = 10"))
    f = simulate(vehicle, load_scenario(path), sample=1e-3)
    design = lqr.design(gain_context(vehicle, lqr.LAW.settings({}), 1e-3))
    z = np.zeros(len(design.F))
    z[0] = -0.01  # the position error at the step
    closed = design.F - design.G @ design.K
    linear = []
    for _ in range(len(f.t)):
        linear.append(z[0] + 0.01)
        z = closed @ z
    assert np.abs(f["x"] - np.array(linear)).max() <= 0.01 * 0.01


def _documented_law() -> str:
    """The PD law of docs/control.md, as a user copies it from there."""
    text = (Path(__file__).resolve().parents[1] / "docs" / "control.md").read_text()
    return text.split("```python\n", 1)[1].split("```", 1)[0]


@pytest.mark.parametrize("source", ["test", "docs/control.md"])
def test_a_user_law_file_flies_as_a_bundled_law(vehicle: Vehicle, tmp_path: Path, source: str) -> None:
    (tmp_path / "pd.py").write_text(PD_LAW if source == "test" else _documented_law())
    path = tmp_path / "roll.toml"
    path.write_text(ATTITUDE_SCENARIO.format(law="pd.py:build"))
    f = simulate(vehicle, load_scenario(path))
    assert abs(np.degrees(f.at(4.0, "phi")) - 10.0) < 0.5
    assert abs(f.at(4.0, "z") - 2.0) < 0.3


@pytest.mark.parametrize(
    ("body", "law", "problem"),
    [
        (None, "missing.py:build", "no such law file"),
        ("def other(m):\n    return 0\n", "pd.py:build", "defines no function 'build'"),
        ("def build(m):\n    return [0.5]\n", "pd.py:build", "returned 1 commands"),
        ("import casadi as ca\ndef build(m):\n    return ca.vertcat(*[ca.SX.sym('q')] * 4)\n", "pd.py:build",
         "uses a symbol it was not given"),
        ("def build(m):\n    raise ValueError('oops')\n", "pd.py:build", "raised ValueError: oops"),
        ("raise RuntimeError('at import')\n", "pd.py:build", "raised RuntimeError on import"),
        (None, "nosuchlaw", "unknown law 'nosuchlaw'"),
    ],
)  # fmt: skip
def test_a_bad_law_is_one_line_exit_2(tmp_path: Path, body: str | None, law: str, problem: str) -> None:
    if body is not None:
        (tmp_path / "pd.py").write_text(body)
    path = tmp_path / "roll.toml"
    path.write_text(ATTITUDE_SCENARIO.format(law=law))
    out = tmp_path / "r.csv"
    result = subprocess.run(
        [sys.executable, "-m", "quadsym.runtime.cli", "simulate", "--scenario", str(path), "--out", str(out)],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert result.returncode == 2, result.stderr
    assert len(result.stderr.strip().splitlines()) == 1 and problem in result.stderr, result.stderr
    assert "Traceback" not in result.stderr and not out.exists()


def test_a_command_the_law_cannot_follow_is_refused(tmp_path: Path) -> None:
    path = tmp_path / "s.toml"
    path.write_text(ATTITUDE_SCENARIO.format(law="geometric"))
    with pytest.raises(InputError, match=r"command\[1\]\.roll.*law 'geometric' cannot follow a roll command"):
        load_scenario(path)
    path.write_text(ATTITUDE_SCENARIO.format(law="paper").replace("roll = 10.0", "x = 1.0") + 'gains = "auto"\n')
    with pytest.raises(InputError, match="law 'paper' cannot follow a x command"):
        load_scenario(path)
    with pytest.raises(InputError, match="--law"):
        with_law(load_scenario("paper"), "lqr")  # the paper's roll and pitch steps


def test_gains_out_of_bounds_and_non_positive_weights_are_refused(tmp_path: Path) -> None:
    path = tmp_path / "s.toml"
    path.write_text(ATTITUDE_SCENARIO.format(law="lqr").replace("roll = 10.0", "x = 1.0") + "max_position = -1.0\n")
    with pytest.raises(InputError, match="controller.max_position.*must be > 0"):
        load_scenario(path)


@pytest.mark.parametrize(
    "trajectory",
    [
        Trajectory("circle", 1.0, centre=(1.0, 2.0, 3.0), radius=2.0, period=5.0),
        Trajectory("lissajous", 0.0, centre=(0, 0, 2), amplitude=(2.0, 1.0, 0.5), frequency=(0.2, 0.4, 0.1),
                   phase=(0.0, 0.5, 0.0)),
        Trajectory("waypoints", 0.0, points=((0.0, 0, 0, 1), (2.0, 1, 2, 3), (5.0, -1, 0, 2))),
    ],
)  # fmt: skip
def test_trajectory_derivatives_are_those_of_its_path(trajectory: Trajectory) -> None:
    t = np.linspace(1.3, 4.7, 50)
    h = 1e-5
    values = evaluate(trajectory, t)
    for order in range(1, 4):
        central = (evaluate(trajectory, t + h)[order - 1] - evaluate(trajectory, t - h)[order - 1]) / (2 * h)
        assert np.allclose(values[order], central, atol=1e-4 * max(1.0, np.abs(values[order]).max()))


POSITION_LAWS = ("px4", "geometric", "lqr")
FRAMES = {path.stem: path for path in bundled_frames()}


@pytest.mark.slow
@pytest.mark.parametrize("frame", sorted(FRAMES))
def test_every_position_law_flies_every_bundled_frame(frame: str) -> None:
    """The position step (within 0.15 m of its 1.7 m and 10° of its 90° after 4 s or more) and the 2 m circle (within
    0.6 m: the lqr law, designed about hover, lags it most) with each position law; the paper law flies every frame
    in test_frames."""
    vehicle = Vehicle.load(FRAMES[frame])
    step, circle = load_scenario("position_step"), load_scenario("circle")
    path = evaluate(circle.trajectory, np.arange(8.0, 16.0 + 1e-9, 0.01))[0]
    for law in POSITION_LAWS:
        f = simulate(vehicle, with_law(step, law))
        end = np.array([f.at(10.0, n) for n in ("x", "y", "z")])
        assert np.abs(end - [1.0, 1.0, 3.0]).max() < 0.15, (law, end)
        assert abs(np.degrees(f.at(10.0, "psi")) - 90.0) < 10.0, law
        g = simulate(vehicle, with_law(circle, law))
        flown = np.array([[g.at(t, n) for n in ("x", "y", "z")] for t in np.arange(8.0, 16.0 + 1e-9, 0.01)])
        assert np.linalg.norm(flown - path.T, axis=1).max() < 0.6, (law, frame)


REFERENCE = Path(__file__).parent / "data" / "paper_scenario_reference.npz"


def test_the_paper_law_flies_the_committed_paper_scenario() -> None:
    """The paper scenario on the paper law as committed (tests/data, written at commit 9abed21, before the
    controller's common subexpressions were merged): the same to 1e-10° and 1e-12 m (issues 18 and 20)."""
    saved = np.load(REFERENCE)
    f = simulate(Vehicle.load(), load_scenario())
    assert np.array_equal(f.t, saved["t"])
    assert np.degrees(np.abs(f.euler - saved["euler"])).max() <= 1e-10
    assert np.abs(f.x[:, :3] - saved["x"][:, :3]).max() <= 1e-12
    assert np.abs(f.u - saved["u"]).max() <= 1e-12


def test_the_paper_controller_evaluates_three_transcendentals_a_period() -> None:
    """φ, θ, ψ from the quaternion (atan2, asin, atan2); the tilt is R₃₃ and the yaw error's wrap a floor (issue 20:
    eight before)."""
    import casadi as ca

    f = ca.Function.load(str(Vehicle.load().controller("paper").library.folder / "controller.casadi"))
    ops = [f.instruction_id(i) for i in range(f.n_instructions())]
    transcendental = {ca.OP_SIN, ca.OP_COS, ca.OP_TAN, ca.OP_ATAN2, ca.OP_ASIN, ca.OP_ACOS, ca.OP_EXP, ca.OP_LOG}
    assert sorted(op for op in ops if op in transcendental) == sorted([ca.OP_ATAN2, ca.OP_ATAN2, ca.OP_ASIN])


@pytest.mark.parametrize(("law", "name", "t_final"), [("lqr", "position_step", 6.3), ("px4", "position_step", 6.3),
                                                      ("geometric", "circle", 0.6)])  # fmt: skip
def test_the_loops_stage_of_the_references_follows_every_change(vehicle: Vehicle, law: str, name: str,
                                                               t_final: float) -> None:  # fmt: skip
    """The loops run what depends on the references alone (the commanded yaw's sine and cosine) only when they
    change: across position_step's commands (1 s) and yaw step (6 s), and along a circle (every period), the
    compiled loop is the Python loop over the compiled plant, whose API controller evaluates everything each call.
    Held a period too long, the yaw step alone would move the commands by far more than round-off."""
    from quadsym.runtime.flight.plants import CompiledPlant

    scenario = dataclasses.replace(with_law(load_scenario(name), law), method="rk4", substeps=1)
    plant = CompiledPlant(vehicle, scenario.period, scenario.substeps)
    fast = simulate(vehicle, scenario, t_final=t_final)
    slow = simulate(vehicle, scenario, t_final=t_final, plant=plant)
    np.testing.assert_allclose(fast.x, slow.x, rtol=1e-10, atol=1e-11)
    np.testing.assert_allclose(fast.u, slow.u, rtol=1e-10, atol=1e-11)
    if name == "position_step":  # the yaw step reached the commands
        after = fast.t > 6.0
        assert np.abs(np.diff(fast.u[after], axis=0)).max() > 1e-4
