"""What a user gets from `quadsym simulate`: files named for frame, scenario and model, a results CSV whose
columns are described beside it, open-loop runs that stand on the ground, plots that stay readable, and
Table 2 by the definition the report states."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from support import paper_frame_text, replace_once, write_frame

from quadsym.runtime.cli import main
from quadsym.runtime.flight.results import Flight
from quadsym.runtime.flight.simulate import replay
from quadsym.runtime.spec.scenario import load_scenario
from quadsym.runtime.vehicle.vehicle import Vehicle
from quadsym.runtime.verify import table2


def test_results_are_named_for_frame_scenario_and_model(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    frame = write_frame(tmp_path, "mine", replace_once(paper_frame_text(), r'^name = "paper"$', 'name = "mine"'))
    assert main(["simulate", "--frame", str(frame), "--t-final", "0.5"]) == 0
    out = capsys.readouterr().out
    names = sorted(p.name for p in (tmp_path / "results").iterdir())
    stem = "mine_paper_full"  # the paper's frame by content, renamed: the paper's gains (by content, not by name)
    assert names == [f"{stem}.csv", f"{stem}.json", f"{stem}.png", f"{stem}_path.png"]
    assert "frame mine" in out
    assert main(["simulate", "--t-final", "0.5", "--model", "paper"]) == 0  # the bundled frame's own names
    assert (tmp_path / "results" / "paper_paper_paper.csv").is_file()


def test_the_sidecar_describes_every_column(tmp_path: Path) -> None:
    out = tmp_path / "r.csv"
    assert main(["simulate", "--t-final", "1", "--out", str(out)]) == 0
    header = out.read_text().splitlines()[0].split(",")
    sidecar = json.loads(out.with_suffix(".json").read_text())
    assert [c["name"] for c in sidecar["columns"]] == header
    assert all(c["unit"] and c["meaning"] for c in sidecar["columns"])
    units = {c["name"]: c["unit"] for c in sidecar["columns"]}
    assert units["theta"] == "rad" and units["theta_deg"] == "deg" and units["omega_1"] == "rad/s"
    assert "nose down" in sidecar["pitch"] and sidecar["frame"] == "paper"
    rows = np.loadtxt(out, delimiter=",", skiprows=1)
    for name in ("phi", "theta", "psi"):
        assert np.allclose(rows[:, header.index(f"{name}_deg")], np.degrees(rows[:, header.index(name)]), atol=1e-9)


def test_open_loop_stands_on_the_ground_and_says_so(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Motors off from hover at the origin: the vehicle sits on the ground (it fell to −43 m before)."""
    inputs = tmp_path / "off.csv"
    inputs.write_text("t,u_1,u_2,u_3,u_4\n0.5,0,0,0,0\n5,0,0,0,0\n")
    out = tmp_path / "off_results.csv"
    assert main(["simulate", "--inputs", str(inputs), "--t-final", "3", "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "ground" in printed
    assert "first row starts at t = 0.5 s" in printed  # until then: the hover commands
    assert "1 row(s) from t = 5 s on come at or after the end" in printed
    z = np.loadtxt(out, delimiter=",", skiprows=1)[:, 3]
    assert z.min() >= 0.0 and z[-1] == 0.0


def test_the_python_replay_keeps_its_free_fall_when_asked() -> None:
    vehicle = Vehicle.load()
    off = np.zeros((1, 4))
    fell = replay(vehicle, off, np.array([0.0]), 1.0, 1e-3, 5, 0.01)  # no ground: the API's default
    held = replay(vehicle, off, np.array([0.0]), 1.0, 1e-3, 5, 0.01, ground=True)
    assert fell["z"][-1] < -4.0 and held["z"][-1] == 0.0


def test_an_open_loop_panel_is_not_zoomed_into_round_off(tmp_path: Path) -> None:
    from quadsym.runtime.plots import flight as plots

    vehicle = Vehicle.load()
    hover = vehicle.hover()[1][None, :]
    steady = replay(vehicle, hover, np.array([0.0]), 1.0, 1e-3, 5, 0.01)
    captured = {}

    def keep(fig, path):  # noqa: ANN001, ANN202
        captured["axes"] = fig.axes
        return Path(path)

    import quadsym.runtime.plots.flight as module

    original = module.save
    module.save = keep
    try:
        plots.figure5(steady, tmp_path / "steady.png")
    finally:
        module.save = original
    for ax in captured["axes"][1:]:  # altitude and angles are flat to 1e-13
        low, high = ax.get_ylim()
        assert high - low >= 0.05
    labels = [line.get_linestyle() for line in captured["axes"][0].get_lines()]
    assert len(set(labels)) == 4  # four rotors, four dashes: overlapping lines stay visible


# ---- Table 2 by its definition ---------------------------------------------------------------------------------


def _flight_with(angles_deg: np.ndarray, commands_deg: np.ndarray, t: np.ndarray) -> Flight:
    """A flight whose pitch (as the paper plots it, nose up) and its command are given; yaw and roll at 0."""
    vehicle = Vehicle.load()
    n = len(t)
    groups = {s: vehicle.group(s) for s in ("x", "u", "euler", "d")}
    groups["ref"] = vehicle.controller("paper").group("ref")  # the paper law's φ, θ, ψ and altitude commands
    euler = np.zeros((n, 3))
    euler[:, 1] = -np.radians(angles_deg)
    refs = np.zeros((n, 4))
    refs[:, 2] = -np.radians(commands_deg)
    return Flight(t, np.zeros((n, 25)), np.zeros((n, 4)), groups, euler, refs, np.zeros((n, 3)))


def test_max_error_counts_from_when_the_angle_reached_its_command() -> None:
    """A pitch step to 10° at 11 s, reached at 12 s with a 2° overshoot: the max. error is the overshoot, not the
    step (before: 10°); the deviation is the error left at 15 s."""
    t = np.round(np.arange(0, 15.001, 0.01), 10)
    command = np.where(t >= 11.0, 10.0, 0.0)
    angle = np.where(t < 11.0, 0.0, np.minimum((t - 11.0) * 10.0, 10.0))
    angle = angle + np.where((t > 12.0) & (t < 13.0), 2.0 * np.sin(np.pi * (t - 12.0)), 0.0) + np.where(t > 14, 0.1, 0)
    flight = _flight_with(angle, command, t)
    table = table2(flight, flight, (11.0, 15.0))["pitch"]
    assert table["analytical"]["max_error"] == pytest.approx(2.0, abs=1e-3)
    assert table["analytical"]["deviation"] == pytest.approx(0.1, abs=1e-9)
    assert table["difference"] == {"deviation": 0.0, "max_error": 0.0}


def test_an_axis_settled_before_the_window_counts_the_whole_window() -> None:
    t = np.round(np.arange(0, 15.001, 0.01), 10)
    command = np.where(t >= 5.0, 20.0, 0.0)
    angle = np.where(t >= 7.0, 20.0 + 1.5 * np.sin(t), 0.0)  # reached at 7 s, ripple of 1.5° after
    flight = _flight_with(angle, command, t)
    table = table2(flight, flight, (11.0, 15.0))["pitch"]
    window = (t >= 11.0) & (t <= 15.0)
    assert table["analytical"]["max_error"] == pytest.approx(np.abs(1.5 * np.sin(t[window])).max(), rel=1e-12)


def test_the_paper_scenario_flies_as_figure_5() -> None:
    """Table 2's definition on the real flight: pitch's max. error is no longer its 15° step."""
    from quadsym.runtime.flight.simulate import simulate

    vehicle = Vehicle.load()
    flight = simulate(vehicle, load_scenario(), sample=0.001)
    table = table2(flight, flight)
    assert table["pitch"]["analytical"]["max_error"] < 2.0
    assert 1.0 < table["yaw"]["analytical"]["max_error"] < 6.0  # the Z-Y-X coupling of the roll and pitch steps


def test_the_unwrap_is_numpys_to_the_bit() -> None:
    """results.unwrap skips np.unwrap's work where no step reaches π; wraps, ties at ±π and -0.0 as numpy has them."""
    from quadsym.runtime.flight.results import unwrap

    rng = np.random.default_rng(3)
    for shape in ((2001, 3), (4, 300, 3), (1, 3)):
        for scale in (1e-3, 1.0, 3.0, 8.0):
            angles = np.mod(np.cumsum(rng.normal(0.0, scale, shape), axis=-2) + np.pi, 2 * np.pi) - np.pi
            angles.flat[::5] = -0.0
            assert unwrap(angles, -2).tobytes() == np.unwrap(angles, axis=-2).tobytes()
    ties = np.array([[0.0], [np.pi], [0.0], [-np.pi], [2 * np.pi], [-3 * np.pi]])
    assert unwrap(ties, 0).tobytes() == np.unwrap(ties, axis=0).tobytes()
    assert np.abs(np.diff(unwrap(np.array([[3.1], [-3.1]]), 0)[:, 0])) < 0.1  # a wrap through ±π is undone


def test_references_and_samples_are_the_per_period_definition() -> None:
    """Each period's reference is the last command (in the file's order) that started by the period's start; the
    samples' rows are those of periods 0, stride, 2·stride, ... and the last period."""
    import dataclasses

    from quadsym.runtime.flight.commands import COMMAND, _start, references
    from quadsym.runtime.flight.plan import plan
    from quadsym.runtime.spec.scenario import Command

    vehicle = Vehicle.load()
    base = load_scenario()
    commands = (*base.commands, Command(7.0004999, {"yaw": 0.3}), Command(2.0, {"altitude": 2.0}))
    scenario = dataclasses.replace(base, commands=commands, duration=12.0)
    p = plan(vehicle, scenario)
    group = p.controller.group("ref")
    n = p.n_periods
    expected = np.zeros((n, len(group)))
    for j in range(n):
        for k, name in enumerate(group.names):
            value = _start(name, scenario)
            for c in scenario.commands:
                key = COMMAND.get(name)
                if key in c.values and j * scenario.period >= c.t - 1e-12:
                    value = c.values[key]
            expected[j, k] = value
    assert np.array_equal(references(group, scenario, n), expected)
    rows = np.minimum(np.arange(p.n_samples + 1) * p.stride, n - 1)
    assert np.array_equal(p.at_samples(p.refs), p.refs[rows])
    assert np.array_equal(p.times, np.arange(p.n_samples + 1) * p.stride * scenario.period)
