"""The first-order rotor model ([rotor_model] kind = "first_order", PX4's Gazebo motor model) and the bundled
iris_gazebo frame that uses it, against the Gazebo iris' truth (tests/data/sysid/README.md)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from quadsym.runtime import Vehicle, load_scenario, simulate
from quadsym.runtime.errors import InputError
from quadsym.runtime.spec.frame import FRAMES, load_frame
from quadsym.runtime.spec.scenario import with_law

IRIS = FRAMES / "iris_gazebo.toml"
HOVER_RATE = float(np.sqrt(1.55 * 9.8 / (4 * 5.84e-6)))  # rad/s, the README's m, k_F and Gazebo's g: 806.4


@pytest.fixture(scope="module")
def iris() -> Vehicle:
    return Vehicle.load(IRIS)


def test_a_first_order_rotor_has_no_motor_or_esc_states(iris: Vehicle) -> None:
    names = iris.states.names
    assert [n for n in names if n[:2] in ("i_", "U_")] == []
    assert names[-4:] == ["omega_1", "omega_2", "omega_3", "omega_4"]
    assert {"command_scale", "command_offset", "tau_up", "tau_down", "v_thrust_zero"} <= set(iris.group("p").names)
    assert "k_esc" not in iris.group("p").names


def test_the_iris_hovers_at_the_truths_rotor_speed(iris: Vehicle) -> None:
    x, u = iris.hover()
    rates = x[iris.states.family("omega")]
    assert rates == pytest.approx(HOVER_RATE, rel=1e-9)
    assert u == pytest.approx((HOVER_RATE - 100.0) / 1000.0, rel=1e-9)  # ω_ref = 1000·u + 100
    (xdot,) = iris.library.call("dynamics", x, u, np.zeros(3), iris.p)
    assert np.abs(xdot).max() < 1e-9


def test_the_speed_rises_with_tau_up_and_falls_with_tau_down(iris: Vehicle) -> None:
    x, u = iris.hover()
    k = iris.states.family("omega")
    for step, tau in ((0.1, 0.0125), (-0.1, 0.025)):
        (xdot,) = iris.library.call("dynamics", x, u + step, np.zeros(3), iris.p)
        assert xdot[k] == pytest.approx(1000.0 * step / tau, rel=1e-12)


def test_thrust_falls_with_the_axial_air_speed(iris: Vehicle) -> None:
    """Gazebo's clamp(1 − |v∥|/25, 0, 1): climbing at 5 m/s the thrust is 0.8 of the hover's, at 30 m/s none."""
    x, u = iris.hover()
    vz = iris.states.index("vz")  # level: the rotor drag (in the disc plane only) plays no part
    for speed, share in ((5.0, 0.8), (-5.0, 0.8), (30.0, 0.0)):
        x1 = x.copy()
        x1[vz] = speed
        (xdot,) = iris.library.call("dynamics", x1, u, np.zeros(3), iris.p)
        assert xdot[iris.states.index("vz")] + 9.8 == pytest.approx(9.8 * share, abs=1e-9)


def test_the_iris_flies_a_position_step_with_the_geometric_law(iris: Vehicle) -> None:
    f = simulate(iris, with_law(load_scenario("position_step"), "geometric"))
    end = np.array([f.at(10.0, n) for n in ("x", "y", "z")])
    assert np.abs(end - [1.0, 1.0, 3.0]).max() < 0.1, end
    assert abs(np.degrees(f.at(10.0, "psi")) - 90.0) < 8.0
    assert 0.0 <= f.u.min() and f.u.max() <= 1.0


@pytest.mark.parametrize(
    ("edit", "key", "problem"),
    [
        ('kind = "first_order"', "rotor_model.kind", "must be one of bldc, first_order"),
        ("tau_up = 0.0125", "rotor_model.tau_up", "must be > 0"),
        ("command_scale = 1000.0", "rotor_model.command_scale", "missing key"),
    ],
)
def test_a_bad_rotor_model_is_refused_in_one_line(tmp_path: Path, edit: str, key: str, problem: str) -> None:
    text = IRIS.read_text(encoding="utf-8")
    replacement = {"kind": 'kind = "jet"', "tau_up": "tau_up = -1.0", "command_scale": ""}[key.split(".")[1]]
    path = tmp_path / "bad.toml"
    path.write_text(text.replace(edit, replacement, 1), encoding="utf-8")
    with pytest.raises(InputError) as caught:
        load_frame(path)
    message = str(caught.value)
    assert "\n" not in message and key in message and problem in message and "bad.toml" in message


def test_a_first_order_frame_refuses_motor_and_battery_tables(tmp_path: Path) -> None:
    text = IRIS.read_text(encoding="utf-8")
    for extra, key in (("\n[esc]\nk_esc = 12.0\ntau_esc = 0.02\n", "esc"), ("\n[motor]\nR = 0.1\n", "motor")):
        path = tmp_path / f"{key}.toml"
        path.write_text(text + extra, encoding="utf-8")
        with pytest.raises(InputError, match=f"{key}.*first-order"):
            load_frame(path)


def test_a_bldc_frame_refuses_first_order_keys(tmp_path: Path) -> None:
    path = tmp_path / "paper_plus.toml"
    path.write_text((FRAMES / "paper.toml").read_text(encoding="utf-8") + "\n[rotor_model]\ntau_up = 0.01\n")
    with pytest.raises(InputError, match="rotor_model.tau_up"):
        load_frame(path)


def test_mujoco_accelerations_of_a_first_order_rotor_equal_f(iris: Vehicle) -> None:
    """MuJoCo's own rigid body with the first-order rotors welded, their speeds its activations, their spin a
    gyroscopic load, at random states in the air (tilted, moving, spinning, thrust scaled by the axial air speed):
    one mj_forward gives f's accelerations and the speeds' lag to round-off (measured 3e-13)."""
    import mujoco

    from quadsym.runtime.flight.mujoco import MujocoPlant

    engine = MujocoPlant(iris, 1e-3, 2)
    rng = np.random.default_rng(7)
    s = iris.states
    passive, act_dyn, _ = engine.callbacks()
    try:
        mujoco.set_mjcb_passive(passive)
        mujoco.set_mjcb_act_dyn(act_dyn)
        for _ in range(10):
            x = iris.at_rest()
            q = rng.normal(size=4)
            x[s.indices(["qw", "qx", "qy", "qz"])] = q / np.linalg.norm(q)
            x[s.indices(["vx", "vy", "vz"])] = rng.uniform(-5, 5, 3)
            x[s.indices(["wx", "wy", "wz"])] = rng.uniform(-3, 3, 3)
            x[s.family("omega")] = rng.uniform(300, 900, iris.n_rotors)
            x[s.index("z")] = 20.0
            u = rng.uniform(0, 1, iris.n_rotors)
            engine.set_state(x)
            engine.data.ctrl[engine.esc_ctrl] = u
            mujoco.mj_forward(engine.model, engine.data)
            got = np.concatenate([engine.data.qacc[0:6], engine.data.act_dot[engine.rotor_act]])
            xdot = iris.library.call("dynamics", x, u, np.zeros(3), iris.p)[0]
            want = np.concatenate([xdot[s.indices(["vx", "vy", "vz", "wx", "wy", "wz"])], xdot[s.family("omega")]])
            np.testing.assert_allclose(got, want, rtol=1e-11, atol=1e-9)
    finally:
        mujoco.set_mjcb_passive(None)
        mujoco.set_mjcb_act_dyn(None)
