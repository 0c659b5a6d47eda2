"""The paper's flight (Fig. 5 behaviour), open-loop integrator agreement, ground contact, bad input."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest
from support import one_line_failure

from quadsym.runtime.cli import main
from quadsym.runtime.errors import SimulationError
from quadsym.runtime.flight.plan import gains
from quadsym.runtime.flight.results import Flight
from quadsym.runtime.flight.simulate import replay, simulate
from quadsym.runtime.spec.frame import PAPER_FRAME
from quadsym.runtime.spec.options import Variant
from quadsym.runtime.spec.scenario import PAPER_SCENARIO, load_scenario
from quadsym.runtime.vehicle.functions import load_functions
from quadsym.runtime.vehicle.vehicle import Vehicle


@pytest.fixture(scope="module")
def paper_flight() -> Flight:
    return simulate(Vehicle.load(None, Variant.FULL), load_scenario())


def deg(flight: Flight, t: float, name: str) -> float:
    return float(np.degrees(flight.at(t, name)))


def test_hover_speed_before_the_yaw_command(paper_flight: Flight) -> None:
    for i in range(1, 5):
        assert paper_flight.at(4.95, f"omega_{i}") == pytest.approx(524.1, abs=0.5)


def test_climb_reaches_5_m_without_overshoot(paper_flight: Flight) -> None:
    assert abs(paper_flight.at(6.0, "z") - 5.0) <= 0.25
    assert paper_flight["z"][paper_flight.t < 10].max() <= 5.5


def test_yaw_turn_takes_about_3_s(paper_flight: Flight) -> None:
    assert abs(deg(paper_flight, 8.0, "psi") - 90.0) <= 1.0
    assert abs(deg(paper_flight, 6.0, "psi") - 90.0) > 10.0  # not instantaneous: the moment is limited


def test_roll_and_pitch_settle(paper_flight: Flight) -> None:
    assert abs(deg(paper_flight, 14.0, "phi") - 30.0) <= 0.5
    assert abs(deg(paper_flight, 15.0, "theta") - 15.0) <= 0.5  # nose down: the paper's -15°


def test_every_angle_on_command_at_the_end(paper_flight: Flight) -> None:
    for name, command in (("phi", 30.0), ("theta", 15.0), ("psi", 90.0)):
        assert abs(deg(paper_flight, 20.0, name) - command) <= 0.1


def test_rotors_within_the_command_limit(paper_flight: Flight) -> None:
    vehicle = Vehicle.load(None, Variant.FULL)
    # the rotor speed of u = 1 held: the steady rotor speed of the largest thrust
    top = np.sqrt(vehicle.thrust_max() / vehicle.parameter("k_F"))
    speeds = paper_flight.x[:, [paper_flight.state_names.index(f"omega_{i}") for i in range(1, 5)]]
    assert speeds.max() <= top + 1e-6
    assert paper_flight.u.min() >= 0.0 and paper_flight.u.max() <= 1.0
    assert 700 < top < 715  # docs/conventions.md: u = 1 settles near 708 rad/s


def test_never_below_ground_and_lifts_off_when_thrust_beats_weight(paper_flight: Flight) -> None:
    assert paper_flight["z"].min() >= 0.0
    vehicle = Vehicle.load(None, Variant.FULL)
    k_f, m, g = (vehicle.parameter(k) for k in ("k_F", "m", "g"))
    thrust = k_f * sum(paper_flight[f"omega_{i}"] ** 2 for i in range(1, 5))
    lift = int(np.argmax(paper_flight["z"] > 0.0))  # first row in the air
    assert 0 < lift < 100
    assert np.all(paper_flight["z"][:lift] == 0.0)
    assert thrust[: lift - 1].min() < 0.5 * m * g  # sat on the ground while the thrust was below the weight
    assert thrust[lift] > m * g


@pytest.mark.parametrize("variant", list(Variant))
def test_open_loop_rk4_matches_cvodes(variant: Variant) -> None:
    vehicle = Vehicle.load(None, variant)
    _, hover_u = vehicle.hover()
    times = np.array([0.0, 0.5, 1.0, 1.5])
    delta = np.array(
        [[0.01, -0.01, 0.01, -0.01], [0.005, 0.005, -0.005, -0.005], [-0.004, 0.004, 0.004, -0.004], [0, 0, 0, 0]]
    )
    fixed = replay(vehicle, hover_u + delta, times, 2.0, 0.001, 10, 0.01)
    adaptive = replay(vehicle, hover_u + delta, times, 2.0, 0.001, 10, 0.01, method="cvodes", rtol=1e-12, atol=1e-12)
    assert np.abs(fixed.x[:, :3] - adaptive.x[:, :3]).max() <= 1e-7
    assert np.degrees(np.abs(fixed.euler - adaptive.euler)).max() <= 1e-6
    assert np.degrees(np.abs(fixed.euler[-1])).max() > 1.0  # the inputs did move it


def test_c_controller_equals_casadi_controller() -> None:
    vehicle = Vehicle.load(None, Variant.FULL)
    scenario = load_scenario()
    controller = vehicle.controller("paper")
    k = gains(vehicle, scenario, controller)
    casadi = load_functions(controller.library.folder, controller.manifest)["controller"]  # paper/controller.casadi
    dt = scenario.period
    rng = np.random.default_rng(3)
    x, _ = vehicle.hover()
    for _ in range(50):
        state = x + rng.normal(scale=0.1, size=x.size)
        ref = rng.uniform([0, -0.5, -0.5, -3], [10, 0.5, 0.5, 3])
        xc = rng.normal(size=1)
        u_c, xc_c = controller.library.call("controller", state, xc, ref, vehicle.p, k, dt)
        u_ca, xc_ca = (np.array(v).ravel() for v in casadi(state, xc, ref, vehicle.p, k, dt))
        np.testing.assert_allclose(u_c, u_ca, rtol=1e-12, atol=1e-14)
        np.testing.assert_allclose(xc_c, xc_ca, rtol=1e-12, atol=1e-14)


def test_non_finite_state_names_time_and_state() -> None:
    vehicle = Vehicle.load(None, Variant.FULL).with_parameters(L=0.0)  # di/dt = (…)/0
    with pytest.raises(SimulationError, match=r"t = 0\.0010 s: .*i_1"):
        simulate(vehicle, load_scenario(), t_final=0.1)


def test_cli_writes_csv_and_plot(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "flight.csv"
    assert main(["simulate", "--t-final", "1", "--out", str(out)]) == 0
    header = out.read_text().splitlines()[0].split(",")
    expected = (
        "t x y z vx vy vz qw qx qy qz phi theta psi wx wy wz omega_1 omega_2 omega_3 omega_4 "
        "i_1 i_2 i_3 i_4 U_1 U_2 U_3 U_4 u_1 u_2 u_3 u_4"
    ).split()
    assert header[: len(expected)] == expected
    assert len(out.read_text().splitlines()) == 1 + 101
    assert (tmp_path / "flight.png").stat().st_size > 10_000
    assert "results:" in capsys.readouterr().out


def test_cli_open_loop_replay(tmp_path: Path) -> None:
    inputs = tmp_path / "u.csv"
    inputs.write_text("t,u_1,u_2,u_3,u_4\n0,0.5874,0.5874,0.5874,0.5874\n0.5,0.6,0.6,0.6,0.6\n")
    out = tmp_path / "r.csv"
    assert main(["simulate", "--inputs", str(inputs), "--t-final", "1", "--out", str(out)]) == 0
    rows = np.loadtxt(out, delimiter=",", skiprows=1)
    z = rows[:, 3]
    assert abs(z[40]) < 1e-4 and z[-1] > 0.01  # hover, then climbs on more thrust


def _run(tmp_path: Path, capsys: pytest.CaptureFixture[str], args: list[str]) -> str:
    out = tmp_path / "never.csv"
    return one_line_failure(capsys, ["simulate", *args, "--out", str(out)], [out])


@pytest.mark.parametrize(
    "change, key",
    [
        (("duration = 20.0", "duration = -1.0"), "duration"),
        (("kp_h = 35.0", "kp_h = 'fast'"), "controller.kp_h"),
        (("substeps = 5 ", "substeps = 0 "), "integration.substeps"),
        (('name = "paper"', 'bogus = 1\nname = "paper"'), "bogus"),
        (("t = 5.0", "t = -5.0"), "command[2].t"),
    ],
)
def test_broken_scenario(tmp_path: Path, capsys: pytest.CaptureFixture[str], change: tuple[str, str], key: str) -> None:
    text = PAPER_SCENARIO.read_text()
    assert change[0] in text
    bad = tmp_path / "bad.toml"
    bad.write_text(text.replace(change[0], change[1], 1))
    err = _run(tmp_path, capsys, ["--scenario", str(bad)])
    assert str(bad) in err and f"'{key}'" in err


@pytest.mark.parametrize(
    "content, key",
    [
        ("t,u_1,u_2,u_3\n0,0.5,0.5,0.5\n", "header"),
        ("t,u_1,u_2,u_3,u_4\n0,0.5,0.5,x,0.5\n", "row 2, u_3"),
        ("t,u_1,u_2,u_3,u_4\n0,0.5,0.5,1.5,0.5\n", "row 2, u_3"),
        ("t,u_1,u_2,u_3,u_4\n0,0.5,0.5,0.5,0.5\n0,0.5,0.5,0.5,0.5\n", "row 3, t"),
    ],
)
def test_broken_inputs(tmp_path: Path, capsys: pytest.CaptureFixture[str], content: str, key: str) -> None:
    bad = tmp_path / "u.csv"
    bad.write_text(content)
    err = _run(tmp_path, capsys, ["--inputs", str(bad)])
    assert str(bad) in err and f"'{key}'" in err


def test_bad_argument(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    err = _run(tmp_path, capsys, ["--t-final", "-3"])
    assert "--t-final" in err


def test_command_beyond_a_limit_is_clipped(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "steep.toml"
    bad.write_text(PAPER_SCENARIO.read_text().replace("roll = 30.0", "roll = 60.0"))
    scenario = load_scenario(bad)
    assert scenario.commands[2].values["roll"] == pytest.approx(np.radians(45.0))
    assert main(["simulate", "--scenario", str(bad), "--t-final", "0.5", "--out", str(tmp_path / "a.csv")]) == 0
    assert "clipped to 45°" in capsys.readouterr().out
    flight = simulate(Vehicle.load(), dataclasses.replace(scenario), t_final=14.0)
    assert abs(np.degrees(flight.at(14.0, "phi")) - 45.0) < 1.0


def test_frames_that_differ_in_numbers_share_one_generation(tmp_path: Path) -> None:
    text = PAPER_FRAME.read_text().replace('name = "paper"', 'name = "mine"')
    light, heavy = tmp_path / "light.toml", tmp_path / "heavy.toml"
    light.write_text(text)
    heavy.write_text(text.replace("mass = 2.4 ", "mass = 3.4 "))
    a, b = Vehicle.load(light), Vehicle.load(heavy)
    assert a.library.path == b.library.path  # one library: the numbers are parameters
    assert a.parameter("m") == pytest.approx(5.6) and b.parameter("m") == pytest.approx(6.6)
    omega_1 = a.states.index("omega_1")
    assert b.hover()[0][omega_1] > a.hover()[0][omega_1]


@pytest.mark.parametrize("variant", list(Variant))
def test_the_compiled_loop_is_the_python_loop_over_the_compiled_plant(variant: Variant) -> None:
    """One loop in C, one in Python over the compiled plant: the same controller, steps and ground. Closed loop to
    round-off (2e-13 relative measured: the C loop multiplies by reciprocals of every constant of the flight that
    divides, the API functions only of those that divide more than once; a step or hold out of place differs by
    many orders more), open loop bit for bit."""
    from quadsym.runtime.flight.plants import CompiledPlant

    vehicle, scenario = Vehicle.load(None, variant), load_scenario()
    plant = CompiledPlant(vehicle, scenario.period, scenario.substeps)
    fast = simulate(vehicle, scenario, t_final=3.0)
    slow = simulate(vehicle, scenario, t_final=3.0, plant=plant)
    np.testing.assert_allclose(fast.x, slow.x, rtol=1e-11, atol=1e-11)
    np.testing.assert_allclose(fast.u, slow.u, rtol=1e-11, atol=1e-11)
    hover_u = vehicle.hover()[1]
    inputs = np.vstack([hover_u, hover_u + [0.01, -0.01, 0.01, -0.01]])
    open_fast = replay(vehicle, inputs, np.array([0.0, 0.5]), 1.0, 1e-3, 10, 0.01)
    open_slow = replay(
        vehicle, inputs, np.array([0.0, 0.5]), 1.0, 1e-3, 10, 0.01, plant=CompiledPlant(vehicle, 1e-3, 10)
    )
    np.testing.assert_array_equal(open_fast.x, open_slow.x)
