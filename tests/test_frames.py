"""Any multirotor: every bundled frame hovers, flies the paper scenario with gains placed from it and agrees with
MuJoCo; and independent checks of what the general derivation must get right: a symmetric hexarotor's hover,
energy with the centre of mass off the origin, momentum in free fall, the inertia of each part shape."""

from __future__ import annotations

import dataclasses
import tomllib
from pathlib import Path

import numpy as np
import pytest
from support import hand_mass_properties, rotate, textbook_tensor

from quadsym.runtime.cli import main
from quadsym.runtime.flight.mujoco import MujocoPlant
from quadsym.runtime.flight.plan import stable_substeps
from quadsym.runtime.flight.simulate import replay, simulate
from quadsym.runtime.spec.frame import bundled_frames, load_frame
from quadsym.runtime.spec.mass import mass_properties, part_tensor
from quadsym.runtime.spec.scenario import default_scenario, load_scenario
from quadsym.runtime.vehicle.vehicle import Vehicle
from quadsym.runtime.verify import max_difference

FRAMES = {path.stem: path for path in bundled_frames()}
UNPOWERED = {name: 0.0 for name in ("k_F", "k_m", "k_t", "k_e", "eta", "M_dry")}


@pytest.fixture(scope="module", params=sorted(FRAMES))
def vehicle(request: pytest.FixtureRequest) -> Vehicle:
    return Vehicle.load(FRAMES[request.param])


def _raw(name: str) -> dict:
    return tomllib.loads(FRAMES[name].read_text(encoding="utf-8"))


def test_the_bundled_frames_are_these() -> None:
    assert sorted(FRAMES) == [
        "hexa_tilted",
        "hexa_x",
        "hummingbird",
        "iris_gazebo",
        "octo_coax_x8",
        "paper",
        "quad_x450",
        "quad_x450_camera",
    ]
    counts = {name: len(load_frame(path).rotors) for name, path in FRAMES.items()}
    assert counts["octo_coax_x8"] == 8 and counts["hexa_x"] == counts["hexa_tilted"] == 6
    assert load_frame(FRAMES["hexa_tilted"]).tilted and not load_frame(FRAMES["hexa_x"]).tilted


def test_each_frame_hovers_at_its_trim(vehicle: Vehicle) -> None:
    """Everything at rest but a battery's charge, which runs down at I/(3600·capacity) with I = Σ u_i·i_i + aux."""
    x, u = vehicle.hover()
    (xdot,) = vehicle.library.call("dynamics", x, u, np.zeros(3), vehicle.p)
    states = vehicle.states
    if "soc" in states:
        currents = x[states.family("i")]
        pack = float(u @ currents) + vehicle.parameter("aux_current")
        assert xdot[states.index("soc")] == pytest.approx(-pack / (3600 * vehicle.parameter("capacity_ah")), rel=1e-12)
        xdot[states.index("soc")] = 0.0
    bldc = "i" in {q.family for q in states.quantities}  # else a first-order rotor's (iris_gazebo)
    rate = ("k_esc", "tau_esc") if bldc else ("command_scale", "tau_up")
    assert np.abs(xdot).max() < 1e-8 * vehicle.parameter(rate[0]) / vehicle.parameter(rate[1])
    assert np.all((0 < u) & (u < 1)) and vehicle.warnings() == []


def test_each_frame_flies_the_paper_scenario_with_its_own_gains(vehicle: Vehicle) -> None:
    """Fig. 5's behaviour on vehicles of 1.4 to 5.6 kg with 4, 6 or 8 rotors, tilted or not, no hand tuning."""
    frame = vehicle.frame
    scenario = load_scenario(default_scenario(frame))
    assert scenario.gains_auto == (frame.name != "paper")
    if frame.name == "iris_gazebo":  # the paper law has no integral: Gazebo's rotor drag at the 3 m/s the roll step
        vehicle = vehicle.with_parameters(k_d=0.0)  # drives (hubs 2.3 cm above the centre of mass) holds φ 17° short
    flight = simulate(vehicle, scenario)

    def degrees(t: float, name: str) -> float:
        return float(np.degrees(flight.at(t, name)))

    assert abs(flight.at(6.0, "z") - 5.0) < 0.25
    assert abs(degrees(8.0, "psi") - 90.0) < 1.5
    assert abs(degrees(14.0, "phi") - 30.0) < 0.5
    assert abs(degrees(15.0, "theta") - 15.0) < 0.5
    assert flight["z"].min() >= 0.0 and 0.0 <= flight.u.min() and flight.u.max() <= 1.0


def test_each_frame_agrees_with_mujoco_open_loop(vehicle: Vehicle) -> None:
    """2 s from the hover trim with differential inputs: ≤ 1e-9° and ≤ 1e-9 m (iris_gazebo's first-order rotors
    too: welded in MuJoCo, their speeds its activations, their spin's momentum a gyroscopic load)."""
    n = vehicle.n_rotors
    _, hover = vehicle.hover()
    delta = np.array(
        [[0.01 * (-1) ** i for i in range(n)], [0.005 * (1 if i < n // 2 else -1) for i in range(n)], [0.0] * n]
    )
    times = np.array([0.0, 0.5, 1.0])
    n = _steps(vehicle)
    analytical = replay(vehicle, hover + delta, times, 2.0, 1e-3, n, 1e-3)
    engine = replay(vehicle, hover + delta, times, 2.0, 1e-3, n, 1e-3, plant=MujocoPlant(vehicle, 1e-3, n))
    assert max(max_difference(analytical, engine).values()) <= 1e-9
    assert np.abs(analytical.x[:, :3] - engine.x[:, :3]).max() <= 1e-9
    assert np.degrees(np.abs(analytical.angles[-1])).max() > 5.0  # it did turn


MUJOCO_SECONDS = 12.0


def _steps(vehicle: Vehicle) -> int:
    """The fewest RK4 substeps per 1 ms period that keep every mode stable, at least 2: both engines integrate with
    the same steps, so their agreement does not depend on how many (and MuJoCo's Python callbacks cost per step)."""
    return max(2, stable_substeps(vehicle.poles(), "rk4", 1e-3))


@pytest.mark.slow
def test_each_frame_agrees_with_mujoco_over_the_paper_scenario(vehicle: Vehicle) -> None:
    if vehicle.frame.name == "paper":
        pytest.skip("the paper frame's whole scenario against MuJoCo is test_verify's")
    scenario = load_scenario(default_scenario(vehicle.frame))
    # to 12 s: every command of the scenario (the pitch step at 11 s) and a second after it; the paper frame's
    # whole 20 s is test_verify's
    scenario = dataclasses.replace(scenario, substeps=_steps(vehicle))
    analytical = simulate(vehicle, scenario, t_final=MUJOCO_SECONDS, sample=scenario.period)
    plant = MujocoPlant(vehicle, scenario.period, scenario.substeps)
    engine = simulate(vehicle, scenario, t_final=MUJOCO_SECONDS, sample=scenario.period, plant=plant)
    assert max(max_difference(analytical, engine).values()) <= 1e-6


# ---- independent checks ------------------------------------------------------------------------------------------


def test_a_symmetric_hexarotor_hovers_on_a_sixth_of_its_weight_per_rotor() -> None:
    raw = _raw("hexa_x")
    hand = hand_mass_properties(raw)
    vehicle = Vehicle.load(FRAMES["hexa_x"])
    x, _ = vehicle.hover()
    thrusts = raw["propeller"]["k_F"] * x[vehicle.states.family("omega")] ** 2
    assert np.allclose(thrusts, hand.mass * raw["environment"]["g"] / 6, rtol=1e-12)


def test_the_camera_frames_mass_properties_are_the_hand_sum() -> None:
    raw = _raw("quad_x450_camera")
    hand = hand_mass_properties(raw)
    props = mass_properties(load_frame(FRAMES["quad_x450_camera"]))
    assert props.mass == pytest.approx(hand.mass, rel=1e-14)
    assert np.allclose(props.centre, hand.centre, rtol=0, atol=1e-15)
    assert np.allclose(props.inertia_body_centre, hand.tensor_body_centre, rtol=0, atol=1e-14)
    assert abs(hand.tensor_body_centre[0, 2]) > 1e-4  # the tilted camera makes products of inertia


@pytest.mark.parametrize(
    "part",
    [
        {"shape": "box", "mass": 0.3, "size": [0.08, 0.09, 0.07]},
        {"shape": "cylinder", "mass": 0.5, "radius": 0.04, "length": 0.2},
        {"shape": "rod", "mass": 0.2, "length": 0.5},
        {"shape": "sphere", "mass": 0.4, "radius": 0.06},
        {"shape": "point", "mass": 0.1},
    ],
    ids=lambda p: p["shape"],
)
@pytest.mark.parametrize("orientation", [[0.0, 0.0, 0.0], [30.0, -20.0, 45.0]], ids=["level", "turned"])
def test_each_part_shape_has_its_textbook_inertia(part: dict, orientation: list[float], tmp_path: Path) -> None:
    lines = [f"{k} = {v!r}" if not isinstance(v, str) else f'{k} = "{v}"' for k, v in part.items()]
    text = (
        FRAMES["paper"].read_text() + "\n[[part]]\n" + "\n".join(lines) + f"\nposition = [0.1, 0.0, 0.0]\n"
        f"orientation = {orientation}\n"
    ).replace("'", '"')
    path = tmp_path / "with_part.toml"
    path.write_text(text)
    (loaded,) = load_frame(path).parts
    expected = textbook_tensor({**part, "orientation": orientation})
    assert np.allclose(np.array(part_tensor(loaded), dtype=float), expected, rtol=1e-14, atol=1e-16)
    if part["shape"] == "sphere":
        assert np.allclose(expected, np.eye(3) * 0.4 * 0.4 * 0.06**2)  # 2/5·m·r², however it is turned


def test_energy_is_kept_with_the_centre_of_mass_off_the_origin() -> None:
    """The camera frame (centre of mass 1.5 cm off the origin, products of inertia) with its rotors unpowered
    and no friction keeps T + U, computed here from the frame file by hand, to 1e-9."""
    raw = _raw("quad_x450_camera")
    hand = hand_mass_properties(raw)
    vehicle = Vehicle.load(FRAMES["quad_x450_camera"]).with_parameters(**UNPOWERED)
    s = vehicle.states
    x = np.zeros(len(s))
    x[s.indices(("qw", "qx", "qy", "qz"))] = [np.cos(0.2), np.sin(0.2) * 0.6, 0.0, np.sin(0.2) * 0.8]
    x[s.indices(("vx", "vy", "vz", "wx", "wy", "wz"))] = [0.3, -0.2, 1.0, 1.5, -1.0, 0.7]
    x[s.family("omega")] = [500.0, 520.0, 480.0, 510.0]
    spins = np.array([r["spin"] for r in raw["rotor"]])
    i_rot, m, g = raw["propeller"]["I_rot"], hand.mass, raw["environment"]["g"]
    c, j = hand.centre, hand.tensor_centre_of_mass

    def energy(state: np.ndarray) -> float:
        q, v, w = state[s.indices(("qw", "qx", "qy", "qz"))], state[3:6], state[10:13]
        v_c = v + rotate(q, np.cross(w, c))
        z_c = state[2] + rotate(q, c)[2]
        spin = w[2] + spins * state[s.family("omega")]
        return 0.5 * m * v_c @ v_c + 0.5 * w @ j @ w + 0.5 * i_rot * spin @ spin + m * g * z_c

    start, states = energy(x), []
    advance = vehicle.library["advance"]
    for _ in range(3000):  # 3 s of 1 ms periods, RK4 at 0.1 ms
        advance(x, np.zeros(4), np.zeros(3), vehicle.p, 1e-3, 10, 0)
        states.append(energy(x))
    assert np.abs(np.array(states) - start).max() <= 1e-9 * abs(start)
    assert x[2] < -30  # it fell: gravity took part


def test_a_free_falling_tilted_frame_keeps_its_momentum_but_for_gravity() -> None:
    """The tilted hexarotor, rotors spinning but unpowered, tumbling: m·v_c changes by −m·g·t exactly."""
    raw = _raw("hexa_tilted")
    hand = hand_mass_properties(raw)
    vehicle = Vehicle.load(FRAMES["hexa_tilted"]).with_parameters(**UNPOWERED)
    s = vehicle.states
    x = np.zeros(len(s))
    x[s.indices(("qw", "qx", "qy", "qz"))] = [np.cos(0.4), 0.0, np.sin(0.4), 0.0]
    x[s.indices(("vx", "vy", "vz", "wx", "wy", "wz"))] = [1.0, 2.0, 3.0, 2.0, -3.0, 1.0]
    x[s.family("omega")] = [600.0, 400.0, 550.0, 450.0, 500.0, 520.0]

    def centre_velocity(state: np.ndarray) -> np.ndarray:
        q, w = state[s.indices(("qw", "qx", "qy", "qz"))], state[s.indices(("wx", "wy", "wz"))]
        return state[3:6] + rotate(q, np.cross(w, hand.centre))

    start = centre_velocity(x)
    advance = vehicle.library["advance"]
    for k in range(1, 2001):
        advance(x, np.zeros(6), np.zeros(3), vehicle.p, 1e-3, 10, 0)
        expected = start - np.array([0.0, 0.0, raw["environment"]["g"]]) * k * 1e-3
        assert np.allclose(centre_velocity(x), expected, rtol=0, atol=1e-9)
    assert np.linalg.norm(x[s.indices(("wx", "wy", "wz"))] - [2.0, -3.0, 1.0]) > 0.1  # it tumbled


def test_a_bundled_frame_and_scenario_are_named_by_name(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "hexa.csv"
    argv = ["simulate", "--frame", "hexa_x", "--scenario", "paper_auto", "--t-final", "1", "--out", str(out)]
    assert main([*argv, "--plot", str(tmp_path / "hexa.png")]) == 0
    assert "frame hexa_x" in capsys.readouterr().out
    assert load_frame("hexa_x").source == str(FRAMES["hexa_x"]) and out.is_file()
