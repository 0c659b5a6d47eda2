"""The analytical model against MuJoCo (the paper's Simscape check, section 3.2): the MJCF's mass properties, the
coupling's loads, the open loop and the paper scenario, what the check can tell apart, the CLI and bad input."""

from __future__ import annotations

import dataclasses
import json
import re
from pathlib import Path

import mujoco
import numpy as np
import pytest
import sympy as sp
from support import hand_mass_properties, one_line_failure, paper_numbers, random_states, scenario_file

from quadsym.derive.codegen import emit
from quadsym.derive.mechanics.equations_of_motion import solve_accelerations
from quadsym.derive.mechanics.kinematics import quaternion_rotation
from quadsym.derive.model import SymbolicModel, body_rows, derive_model
from quadsym.runtime.cli import main
from quadsym.runtime.flight.mujoco import MujocoPlant
from quadsym.runtime.flight.results import Flight
from quadsym.runtime.flight.simulate import replay, simulate
from quadsym.runtime.spec.frame import load_frame
from quadsym.runtime.spec.options import Variant
from quadsym.runtime.spec.scenario import PAPER_SCENARIO, Scenario, load_scenario
from quadsym.runtime.vehicle.vehicle import Vehicle
from quadsym.runtime.verify import ANGLES, max_difference, roundoff_floor, table2

AGREEMENT_DEG = 1e-4  # the bound for `full` against MuJoCo over the scenario


@pytest.fixture(scope="module")
def full() -> Vehicle:
    return Vehicle.load(None, Variant.FULL)


def on_mujoco(vehicle: Vehicle, scenario: Scenario) -> Flight:
    plant = MujocoPlant(vehicle, scenario.period, scenario.substeps)
    return simulate(vehicle, scenario, sample=scenario.period, plant=plant)


def perturbed(vehicle: Vehicle, name: str) -> Vehicle:
    """The same model with one parameter moved by one unit in the last place."""
    return vehicle.with_parameters(**{name: vehicle.parameter(name) * (1 + 2.0**-52)})


def gyroscopic_scaled(model: SymbolicModel, scale: float, folder: Path, like: Vehicle) -> Vehicle:
    """A mutant: the model's gyroscopic moments times `scale`, generated into `folder` and flown with like's p."""
    form = dataclasses.replace(model.body_rate, gyroscopic=model.body_rate.gyroscopic * scale)
    accel = solve_accelerations(form).xreplace(model.central)
    x = model.x
    rotation = quaternion_rotation(x.vector("qw", "qx", "qy", "qz"))
    v_dot, omega_dot = body_rows(accel, rotation, x.vector("wx", "wy", "wz"), model.centre)
    f = sp.Matrix(model.f)
    for k, name in enumerate(("vx", "vy", "vz")):
        f[x.group.index(name)] = v_dot[k]
    for k, name in enumerate(("wx", "wy", "wz")):
        f[x.group.index(name)] = omega_dot[k]
    for k, i in enumerate(x.group.family("omega")):
        f[i] = accel[6 + k]
    frame = dataclasses.replace(model.frame, name=f"{model.frame.name}_gyro{'m' if scale < 0 else ''}{abs(scale):g}")
    mutant = dataclasses.replace(model, frame=frame, f=f, body_rate=form)
    target = folder / frame.name
    emit.write_folder(emit.render(mutant), target)
    return Vehicle(Vehicle.from_folder(target).library, like.p.copy())


@pytest.fixture(scope="module")
def flights(full: Vehicle) -> dict[str, Flight]:
    """One MuJoCo run of the paper scenario, shared; everything sampled at each controller period."""
    scenario = load_scenario()
    return {"full": simulate(full, scenario, sample=scenario.period), "mujoco": on_mujoco(full, scenario)}


# ---- the MJCF model ------------------------------------------------------------------------------------------


def test_mjcf_composite_is_the_derived_full_inertia(full: Vehicle) -> None:
    """Carrier and rotor bodies as MuJoCo holds them add up to m, the centre of mass of the frame file and
    I + 4·I_rot·e_z·e_zᵀ about the origin (by hand from the frame file, independently of quadsym)."""
    engine = MujocoPlant(full, 1e-3, 10)
    m, d = engine.model, engine.data
    mujoco.mj_kinematics(m, d)
    mass, moment, inertia = 0.0, np.zeros(3), np.zeros((3, 3))
    for b in range(1, m.nbody):
        r, rot = d.xipos[b], d.ximat[b].reshape(3, 3)
        mass += m.body_mass[b]
        moment += m.body_mass[b] * r
        inertia += rot @ np.diag(m.body_inertia[b]) @ rot.T + m.body_mass[b] * ((r @ r) * np.eye(3) - np.outer(r, r))
    raw = paper_numbers()
    hand = hand_mass_properties(raw)
    expected = hand.tensor_body_centre + np.diag([0.0, 0.0, 4 * raw["propeller"]["I_rot"]])
    assert mass == pytest.approx(hand.mass, rel=1e-14)
    assert np.allclose(moment / mass, hand.centre, rtol=0, atol=1e-15)
    np.testing.assert_allclose(inertia, expected, rtol=0, atol=1e-14)
    assert m.opt.integrator == mujoco.mjtIntegrator.mjINT_RK4 and m.opt.timestep == 1e-4
    assert all(m.geom_contype == 0) and all(m.geom_conaffinity == 0)


def test_mujoco_accelerations_equal_f_at_random_states(full: Vehicle) -> None:
    """One mj_forward with the callbacks installed gives f's accelerations and actuator rates: MuJoCo's own
    rigid-body dynamics (gyroscopic coupling included) against the derived equations."""
    engine = MujocoPlant(full, 1e-3, 10)
    rng = np.random.default_rng(7)
    states = random_states(full.states.names, 20, rng, rate_low=50.0).T
    passive, act_dyn, _ = engine.callbacks()
    n = engine.n
    try:
        mujoco.set_mjcb_passive(passive)
        mujoco.set_mjcb_act_dyn(act_dyn)
        for x in states:
            u = rng.uniform(0, 1, n)
            engine.set_state(x)
            engine.data.ctrl[engine.esc_ctrl] = u
            mujoco.mj_forward(engine.model, engine.data)
            d = engine.data
            got = np.concatenate(
                [
                    d.qacc[0:6],
                    engine.spins * d.qacc[engine.hinge_dofs],
                    d.act_dot[engine.current_act],
                    d.act_dot[engine.voltage_act],
                ]
            )
            xdot = full.library.call("dynamics", x, u, np.zeros(3), full.p)[0]
            want = np.concatenate([xdot[3:6], xdot[10:13], xdot[13:]])
            np.testing.assert_allclose(got, want, rtol=1e-11, atol=1e-9)
    finally:
        mujoco.set_mjcb_passive(None)
        mujoco.set_mjcb_act_dyn(None)


def test_callbacks_are_reset_even_when_a_step_fails(full: Vehicle, monkeypatch: pytest.MonkeyPatch) -> None:
    engine = MujocoPlant(full, 1e-3, 10)

    def broken(*_: object) -> None:
        raise RuntimeError("the step failed")

    monkeypatch.setattr(mujoco, "mj_step", broken)
    with pytest.raises(RuntimeError, match="the step failed"):
        engine.advance(full.hover()[0], full.hover()[1], np.zeros(3))
    assert mujoco.get_mjcb_passive() is None and mujoco.get_mjcb_act_dyn() is None


# ---- open loop: the coupling alone -----------------------------------------------------------------------------


@pytest.mark.slow
def test_open_loop_from_hover_matches_replay(full: Vehicle) -> None:
    """2 s from hover with small differential inputs, no controller: a fourth-order coupling of MuJoCo's RK4
    stages with the actuator model (an earlier prototype measured 3.6e-8° at 1e-4 s)."""
    times = np.array([0.0, 0.5, 1.0, 1.5])
    inputs = full.hover()[1] + np.array(
        [
            [0.01, -0.01, 0.01, -0.01],
            [0.005, 0.005, -0.005, -0.005],
            [-0.005, 0.005, 0.005, -0.005],
            [0.0, 0.0, 0.0, 0.0],
        ]
    )
    analytical = replay(full, inputs, times, 2.0, 1e-3, 10, 1e-3)
    mj = replay(full, inputs, times, 2.0, 1e-3, 10, 1e-3, plant=MujocoPlant(full, 1e-3, 10))
    difference = max_difference(analytical, mj)
    # MuJoCo ≥ 4.0's RK4 is fourth order for free-joint orientations too (round-off, ~1e-13° here); before 4.0
    # it combined the stages' angular velocities without the Munthe-Kaas correction (second order).
    bound = 3.6e-8 if int(mujoco.__version__.split(".")[0]) >= 4 else 1e-6
    assert max(difference.values()) <= bound, difference
    assert np.abs(analytical.x - mj.x)[:, :3].max() <= 1e-10
    assert np.degrees(np.abs(analytical.euler[-1])).max() > 1.0  # the inputs did turn it


# ---- the paper scenario ------------------------------------------------------------------------------------------


@pytest.mark.slow
def test_full_matches_mujoco_over_the_scenario(flights: dict[str, Flight]) -> None:
    difference = max_difference(flights["full"], flights["mujoco"])
    assert all(difference[k] <= AGREEMENT_DEG for k in ANGLES), difference
    a, b = flights["full"], flights["mujoco"]
    assert np.abs(a.x[:, :3] - b.x[:, :3]).max() <= 1e-6  # m
    rotors = [a.state_names.index(f"omega_{i}") for i in range(1, 5)]
    assert np.abs(a.x[:, rotors] - b.x[:, rotors]).max() <= 1e-6  # rad/s
    assert b["z"].min() >= 0.0 and abs(b.at(20.0, "z") - 5.0) < 0.5  # the ground held, it flew


@pytest.mark.slow
def test_table2_of_the_scenario(flights: dict[str, Flight]) -> None:
    table = table2(flights["full"], flights["mujoco"])
    for name in ANGLES:
        row = table[name]
        assert row["difference"]["deviation"] <= AGREEMENT_DEG and row["difference"]["max_error"] <= AGREEMENT_DEG
        assert row["analytical"]["deviation"] == pytest.approx(row["engine"]["deviation"], abs=AGREEMENT_DEG)
        assert row["analytical"]["deviation"] < 0.5  # settled by 15 s
    assert 1.0 < table["yaw"]["analytical"]["max_error"] < 6.0  # the Z-Y-X coupling moves yaw (paper: 2.4°)


@pytest.mark.slow
def test_paper_variant_differs_from_mujoco_as_the_effect_study_says(flights: dict[str, Flight]) -> None:
    scenario = load_scenario()
    paper = simulate(Vehicle.load(None, Variant.PAPER), scenario, sample=scenario.period)
    effect = max_difference(flights["full"], paper)  # the effect study's full against paper
    against_engine = max_difference(paper, flights["mujoco"])
    for name in ANGLES:
        assert against_engine[name] == pytest.approx(effect[name], rel=1e-3, abs=10 * AGREEMENT_DEG)
    assert against_engine["yaw"] > 0.1  # the rotors' share of Izz and their reaction show in the yaw turn


@pytest.mark.slow
def test_flipped_gyroscopic_term_is_caught(full: Vehicle, flights: dict[str, Flight], tmp_path: Path) -> None:
    """A mutation of the analytical model: the gyroscopic moments with the wrong sign."""
    model = derive_model(load_frame(), Variant.FULL)
    mutant = gyroscopic_scaled(model, -1, tmp_path, full)
    scenario = load_scenario()
    wrong = simulate(mutant, scenario, sample=scenario.period)
    difference = max_difference(wrong, flights["mujoco"])
    assert max(difference.values()) >= 50 * AGREEMENT_DEG, difference
    right = gyroscopic_scaled(model, 1, tmp_path, full)  # the rebuild itself is exact
    assert (
        max(max_difference(simulate(right, scenario, sample=scenario.period), flights["mujoco"]).values())
        <= AGREEMENT_DEG
    )


# ---- the command line ---------------------------------------------------------------------------------------------


def _short_scenario(folder: Path) -> Path:
    """From hover at 5 m, smaller yaw, roll and pitch steps within 3 s, so that the CLI test runs in seconds.
    (The paper's steps squeezed into 3 s would drive rotors to zero thrust, where the controller's u ∝ √F makes
    the closed loop amplify round-off: see test_agreement_is_limited_by_the_closed_loop_at_zero_thrust.)"""
    changes = [
        ("duration = 20.0", "duration = 3.0"),
        ("on_ground = true", "on_ground = false"),
        ("position = [0.0, 0.0, 0.0]", "position = [0.0, 0.0, 5.0]"),
        ("t = 5.0", "t = 0.2"),
        ("yaw = 90.0", "yaw = 20.0"),
        ("t = 10.0", "t = 1.0"),
        ("roll = 30.0", "roll = 10.0"),
        ("t = 11.0", "t = 1.5"),
        ("pitch = 15.0", "pitch = 10.0"),
    ]
    return scenario_file(folder, "short", changes)


@pytest.mark.slow
def test_cli_writes_report_and_figures(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "out" / "report.json"
    scenario = _short_scenario(tmp_path)
    page = tmp_path / "out" / "both.html"
    args = ["verify", "--scenario", str(scenario), "--window", "1.5", "3", "--out", str(out), "--html", str(page)]
    assert main(args) == 0
    report = json.loads(out.read_text())
    # the replay: the full model's flight, MuJoCo's beside it as the ghost, apart by no more than they disagree
    data = json.loads(re.search(r'id="flight-data">(.*?)</script>', page.read_text(encoding="utf-8"), re.S)[1])
    (ghost,) = data["others"]
    assert ghost["label"] == "MuJoCo" and data["label"] == "the full model" and report["figures"]["replay"]
    assert len(ghost["columns"]["t"]) == len(data["columns"]["t"])
    apart = max(np.abs(np.subtract(ghost["columns"][k], data["columns"][k])).max() for k in ("x", "y", "z"))
    assert apart < 1e-3, apart  # the two models agree (to 1e-8 m here, below the page's 8 digits)
    assert set(report["max_difference_deg"]) == set(ANGLES)
    assert all(0 <= report["max_difference_deg"][k] <= AGREEMENT_DEG for k in ANGLES)
    assert set(report["effects_deg"]) == {"gyroscopic", "rotor_coupling", "actuator_dynamics", "centre_of_mass_offset"}
    assert report["table2_deg"]["window_s"] == [1.5, 3.0]
    for png in (out.with_suffix(".png"), out.with_name("report_snapshots.png")):
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000
    printed = capsys.readouterr().out
    assert "Table 2" in printed and re.search(r"^yaw\s+deviation", printed, re.M)


def _fails(tmp_path: Path, capsys: pytest.CaptureFixture[str], args: list[str]) -> str:
    out = tmp_path / "never.json"
    return one_line_failure(capsys, ["verify", *args, "--out", str(out)], [out, out.with_suffix(".png")])


@pytest.mark.parametrize(
    "change, key",
    [
        (("duration = 20.0", "duration = -1.0"), "duration"),
        (("substeps = 5 ", "substeps = 0 "), "integration.substeps"),
        (("kp_h = 35.0", "kp_h = 'fast'"), "controller.kp_h"),
    ],
)
def test_broken_scenario_exits_2(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], change: tuple[str, str], key: str
) -> None:
    bad = tmp_path / "bad.toml"
    bad.write_text(PAPER_SCENARIO.read_text().replace(change[0], change[1], 1))
    err = _fails(tmp_path, capsys, ["--scenario", str(bad)])
    assert str(bad) in err and f"'{key}'" in err


def test_broken_frame_exits_2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from support import paper_frame_text

    bad = tmp_path / "frame.toml"
    bad.write_text(paper_frame_text().replace("k_t = 6.4e-3", "k_t = -6.4e-3", 1))
    err = _fails(tmp_path, capsys, ["--frame", str(bad)])
    assert str(bad) in err and "'motor.k_t'" in err


def test_window_past_the_end_exits_2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    err = _fails(tmp_path, capsys, ["--window", "11", "25"])
    assert "'--window'" in err


@pytest.mark.slow
def test_agreement_is_limited_by_the_closed_loop_at_zero_thrust(full: Vehicle, tmp_path: Path) -> None:
    """The paper's steps squeezed into 3 s put rotors at zero thrust, where the controller's u ∝ √F amplifies
    round-off by ~10¹³: one ulp of a parameter then moves the analytical run itself far above the 20 s
    scenario's agreement, and MuJoCo differs by no more than that (by as much, or by far less: which rounding
    reaches the √ depends on how the compiler fuses the arithmetic)."""
    changes = [
        ("duration = 20.0", "duration = 3.0"),
        ("t = 5.0", "t = 0.5"),
        ("t = 10.0", "t = 1.0"),
        ("t = 11.0", "t = 1.5"),
    ]
    path = scenario_file(tmp_path, "squeezed", changes)
    scenario = load_scenario(path)
    analytical = simulate(full, scenario, sample=scenario.period)
    assert analytical.u.min() == 0.0  # some rotor is switched off
    floor = max(roundoff_floor(full, scenario, analytical).values())
    against_engine = max(max_difference(analytical, on_mujoco(full, scenario)).values())
    assert floor > 1e-4 and against_engine < floor * 30
