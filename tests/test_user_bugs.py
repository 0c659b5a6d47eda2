"""What a new user and a tester ran into with `simulate`, its inputs and outputs and the Python API (issue 19):
each case failed before its fix."""

from __future__ import annotations

import dataclasses
import math
import os
from pathlib import Path

import numpy as np
import pytest

from quadsym.runtime import Vehicle, load_scenario, simulate
from quadsym.runtime.cli import main
from quadsym.runtime.errors import InputError
from quadsym.runtime.flight.simulate import replay
from quadsym.runtime.spec.frame import FRAMES, load_frame
from quadsym.runtime.spec.scenario import frame_and_scenario

HOVER_INPUTS = "t,u_1,u_2,u_3,u_4\n0,0.5874,0.5874,0.5874,0.5874\n"


@pytest.fixture(scope="module")
def vehicle() -> Vehicle:
    return Vehicle.load()


def _one_line_exit_2(capsys: pytest.CaptureFixture[str], argv: list[str], *words: str) -> str:
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "Traceback" not in err, err
    for word in words:
        assert word in err, err
    return err


# ---- simulate's arguments and files ------------------------------------------------------------------------------


@pytest.mark.parametrize("method", ["rk3", "rk2"])
def test_simulate_takes_every_documented_method(method: str, tmp_path: Path) -> None:
    out = tmp_path / "r.csv"
    assert main(["simulate", "--method", method, "--t-final", "0.5", "--out", str(out)]) == 0
    assert out.exists()


def test_an_output_never_replaces_an_input(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    inputs = tmp_path / "u.csv"
    inputs.write_text(HOVER_INPUTS)
    argv = ["simulate", "--inputs", str(inputs), "--t-final", "0.1", "--out", str(inputs)]
    _one_line_exit_2(capsys, argv, "--out", "is the inputs file")
    assert inputs.read_text() == HOVER_INPUTS
    sidecar_named = tmp_path / "r.json"  # an inputs file where the results' column sidecar would go
    sidecar_named.write_text(HOVER_INPUTS)
    argv = ["simulate", "--inputs", str(sidecar_named), "--t-final", "0.1", "--out", str(tmp_path / "r.csv")]
    _one_line_exit_2(capsys, argv, "is the inputs file")
    assert sidecar_named.read_text() == HOVER_INPUTS and not (tmp_path / "r.csv").exists()


def test_an_inputs_file_with_a_byte_order_mark_is_read(tmp_path: Path) -> None:
    inputs = tmp_path / "u.csv"
    inputs.write_bytes(b"\xef\xbb\xbf" + HOVER_INPUTS.encode())
    assert main(["simulate", "--inputs", str(inputs), "--t-final", "0.1", "--out", str(tmp_path / "r.csv")]) == 0


def test_inputs_with_a_windy_scenario_are_refused_naming_what_would_be_dropped(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    inputs = tmp_path / "u.csv"
    inputs.write_text(HOVER_INPUTS.replace("u_4\n", "u_4\n").replace("0.5874\n", "0.5874\n"))
    argv = [
        "simulate",
        "--scenario",
        "gust",
        "--frame",
        "paper",
        "--inputs",
        str(inputs),
        "--out",
        str(tmp_path / "r.csv"),
    ]
    _one_line_exit_2(capsys, argv, "--inputs", "[wind]", "[[gust]]", "[turbulence]")
    assert not (tmp_path / "r.csv").exists()


@pytest.mark.skipif(os.geteuid() == 0 and not Path("/proc/self").exists(), reason="needs /proc")
def test_outputs_that_cannot_be_written_are_refused_before_the_work(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    a_file = tmp_path / "file"
    a_file.write_text("x")
    dangling = tmp_path / "dangling.csv"
    dangling.symlink_to(tmp_path / "nowhere" / "r.csv")
    for out in (a_file / "r.csv", Path("/proc/quadsym/r.csv"), dangling):
        _one_line_exit_2(capsys, ["simulate", "--t-final", "0.1", "--out", str(out)], "--out")


def test_generate_into_a_folder_that_cannot_be_written_is_refused_first(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    a_file = tmp_path / "file"
    a_file.write_text("x")
    for out in (a_file / "gen", Path("/proc/quadsym_gen")):  # under a file; a file system nobody writes
        _one_line_exit_2(capsys, ["generate", "paper", "--model", "paper", "--out", str(out)], "--out")


def test_simulate_help_names_the_default_output(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit):
        main(["simulate", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert "results/<frame>_<scenario>_<model>.csv" in text


def test_the_real_time_factor_is_the_flights_and_the_set_up_is_reported_apart(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["simulate", "--t-final", "2", "--out", str(tmp_path / "r.csv")]) == 0
    out = capsys.readouterr().out
    assert "set-up" in out
    flew = float(out.split(" in ")[1].split(" ms")[0])
    assert flew < 200.0  # 2 s of the compiled loop, not the imports and loads around it


# ---- the frame's content, not its name -----------------------------------------------------------------------------


def test_a_users_frame_named_paper_gets_gains_placed_from_it(tmp_path: Path) -> None:
    text = (FRAMES / "paper.toml").read_text()
    mine = tmp_path / "paper.toml"
    mine.write_text(_heavier(text))
    frame, scenario = frame_and_scenario(str(mine), None)
    assert frame.name == "paper" and scenario.gains_auto  # another paper: its own gains
    bundled = frame_and_scenario(str(FRAMES / "paper.toml"), None)[1]
    assert not bundled.gains_auto  # the paper's own frame keeps the paper's gains
    copy = tmp_path / "copy" / "paper.toml"
    copy.parent.mkdir()
    copy.write_text(text)
    assert not frame_and_scenario(str(copy), None)[1].gains_auto  # the same content


def _heavier(text: str) -> str:
    frame = load_frame(FRAMES / "paper.toml")
    assert frame.name == "paper"
    lines = text.splitlines()
    for k, line in enumerate(lines):
        if line.strip().startswith("mass") and "=" in line:
            key, value = line.split("=", 1)
            number = float(value.split("#")[0])
            lines[k] = f"{key}= {number * 1.2!r}"
            break
    else:
        raise AssertionError("no mass line in the paper frame")
    return "\n".join(lines) + "\n"


# ---- the Python API -------------------------------------------------------------------------------------------------


@pytest.mark.parametrize(("name", "value"), [("m", -1.0), ("I_xx", math.nan), ("m", math.inf), ("nope", 1.0)])
def test_with_parameters_refuses_unphysical_values(vehicle: Vehicle, name: str, value: float) -> None:
    with pytest.raises(ValueError, match=name):
        vehicle.with_parameters(**{name: value})


def test_simulate_refuses_a_zero_t_final(vehicle: Vehicle) -> None:
    with pytest.raises(ValueError, match="t_final"):
        simulate(vehicle, load_scenario(), t_final=0.0)


def test_replay_checks_its_arrays(vehicle: Vehicle) -> None:
    u = np.full((2, 4), 0.5874)
    t = np.array([0.0, 0.5])
    good = replay(vehicle, u, t, 1.0, 1e-3, 2, 0.01)
    assert good.t[-1] == pytest.approx(1.0)
    bad = {
        "inputs": (np.full((2, 4), 1.5), t, 1e-3),
        "times": (u, np.array([0.5, 0.0]), 1e-3),
        "times ": (u, np.array([0.0, 0.5, 0.7]), 1e-3),
        "period": (u, t, 0.0),
        "inputs ": (np.full((2, 3), 0.5), t, 1e-3),
    }
    for name, (inputs, times, period) in bad.items():
        with pytest.raises(ValueError, match=name.strip()):
            replay(vehicle, inputs, times, 1.0, period, 2, 0.01)


def test_a_step_beyond_the_methods_stability_is_refused_with_the_substeps_that_do(tmp_path: Path) -> None:
    x450 = Vehicle.load(FRAMES / "quad_x450.toml")
    scenario = dataclasses.replace(load_scenario("paper_auto"), method="rk3", substeps=1)
    fastest = x450.poles().real.min()
    assert abs(fastest) * 1e-3 > 2.51  # the motor's electrical pole, beyond RK3's real interval at h = 1 ms
    with pytest.raises(InputError, match=r"integration.substeps.*substeps ≥ 2"):
        simulate(x450, scenario, t_final=0.1)
    flight = simulate(x450, dataclasses.replace(scenario, substeps=2), t_final=0.1)
    assert np.isfinite(flight.x).all()
    paper = Vehicle.load()
    assert abs(paper.poles().real.min()) * 1e-3 < 2.51  # the paper's motor: one RK3 step per period holds
    assert np.isfinite(simulate(paper, dataclasses.replace(load_scenario(), method="rk3", substeps=1), 0.1).x).all()


def test_the_command_lines_methods_are_the_runtimes() -> None:
    from quadsym.runtime.cli.simulate import METHODS as CLI
    from quadsym.runtime.flight.simulate import METHODS

    assert CLI == METHODS


# ---- air and positions at the edges ------------------------------------------------------------------------------

TURBULENT = """
duration = 1.0
[initial]
on_ground = false
position = {position}
[[command]]
t = 0.0
altitude = 0.0
[limits]
altitude_max = 50.0
roll_max = 45.0
pitch_max = 45.0
yaw_rate_max = 90.0
[integration]
controller_rate = 1000.0
substeps = 5
[controller]
gains = "auto"
[wind]
mean = {wind}
[turbulence]
seed = 1
wind_6m = {wind_6m}
airspeed = {airspeed}
"""


@pytest.mark.parametrize(
    ("values", "key"),
    [
        ({"airspeed": 1e-300}, "turbulence.airspeed"),
        ({"airspeed": 1e300}, "turbulence.airspeed"),
        ({"wind_6m": 1e300}, "turbulence.wind_6m"),
        ({"wind": "[1e300, 0.0, 0.0]"}, "wind.mean"),
        ({"position": "[0.0, 0.0, 1.7e308]"}, "initial.position"),
    ],
)
def test_air_and_positions_beyond_the_physics_are_refused(
    values: dict[str, object], key: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    fields = {"position": "[0.0, 0.0, 2.0]", "wind": "[2.0, 0.0, 0.0]", "wind_6m": 10.0, "airspeed": 5.0} | values
    path = tmp_path / "air.toml"
    path.write_text(TURBULENT.format(**fields))
    _one_line_exit_2(capsys, ["simulate", "--scenario", str(path), "--out", str(tmp_path / "r.csv")], key)
    assert not list(tmp_path.glob("r.*"))


def test_air_at_the_bounds_flies_finite(tmp_path: Path) -> None:
    path = tmp_path / "air.toml"
    text = TURBULENT.format(position="[0.0, 0.0, 2.0]", wind="[2.0, 0.0, 0.0]", wind_6m=100.0, airspeed=0.1)
    path.write_text(text)
    flight = simulate(Vehicle.load(), load_scenario(path))
    assert np.isfinite(flight.winds).all() and np.abs(flight.winds).max() > 1.0


def test_matrices_come_back_shaped_row_by_column(vehicle: Vehicle) -> None:
    x, u = vehicle.hover(2.0)
    d = np.zeros(3)
    (a,) = vehicle.library.call("jac_x", x, u, d, vehicle.p)
    assert a.shape == (len(x), len(x))
    h = 1e-6 * max(1.0, abs(x[10]))
    up, down = x.copy(), x.copy()
    up[10] += h  # ωx: its column is ∂f/∂ωx
    down[10] -= h
    (f_up,), (f_down,) = (
        vehicle.library.call("dynamics", up, u, d, vehicle.p),
        vehicle.library.call("dynamics", down, u, d, vehicle.p),
    )
    np.testing.assert_allclose(a[:, 10], (f_up - f_down) / (2 * h), rtol=1e-5, atol=1e-6)
    mixer, _ = vehicle.library.call("mixer", vehicle.p)
    assert mixer.shape == (4, 4)


# ---- what a command prints for a frame that is not the paper's -------------------------------------------------


def test_a_frame_warning_prints_as_a_note(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from support import paper_frame_text, replace_once, write_frame

    text = replace_once(paper_frame_text(), r"^# tensor = .*$", "tensor = [[0.5, 0, 0], [0, 0.57, 0], [0, 0, 0.9]]")
    frame = write_frame(tmp_path, "long_arms", text.replace("0.35", "0.5"))
    assert main(["simulate", "--frame", str(frame), "--t-final", "0.1", "--out", str(tmp_path / "r.csv")]) == 0
    out = capsys.readouterr().out
    notes = [line for line in out.splitlines() if "tensor" in line]
    assert notes and all(line.startswith("note: ") for line in notes), out
    assert ".py:" not in out  # no source file and line of a raw Python warning


def test_derive_prints_the_papers_errata_for_the_papers_frame_only(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["derive", "hexa_x", "--model", "paper"]) == 0
    assert "ERRATUM" not in capsys.readouterr().out
    assert main(["derive", "paper", "--model", "paper"]) == 0
    assert "ERRATUM eq. 37" in capsys.readouterr().out


def test_table2_shows_the_papers_columns_only_beside_its_own_flight() -> None:
    from quadsym.runtime.verify import ANGLES, format_table2

    row = {"deviation": 0.1, "max_error": 0.2}
    table = {a: {"analytical": row, "engine": row, "difference": row} for a in ANGLES}
    assert "Fig. 2" in format_table2(table) and "Fig. 2" not in format_table2(table, paper=False)


def test_the_centre_of_mass_effect_is_skipped_where_the_centre_is_the_origin(monkeypatch: pytest.MonkeyPatch) -> None:
    from quadsym.runtime import verify
    from quadsym.runtime.verify import effect_sizes

    kept = "centre_of_mass_offset"  # the other effects need models generated for quad_x450 (SymPy: slow)
    monkeypatch.setattr(verify, "EFFECT_LIST", {kept: verify.EFFECT_LIST[kept]})
    for name, skipped_here in (("quad_x450", True), ("paper", False)):
        vehicle = Vehicle.load(FRAMES / f"{name}.toml")
        assert all(vehicle.parameter(n) == 0.0 for n in ("cx", "cy", "cz")) == skipped_here
        scenario = dataclasses.replace(load_scenario("paper_auto"), duration=0.1)
        flown = simulate(vehicle, scenario, sample=scenario.period)
        sizes, _, skipped = effect_sizes(vehicle.frame, vehicle, scenario, flown, (0.0, 0.1), {})
        assert (kept in skipped) == skipped_here and (kept in sizes) != skipped_here, name


def test_the_reference_page_has_every_table_and_key_the_readers_read() -> None:
    from quadsym.derive.codegen.backends.reference.backend import render
    from quadsym.runtime.spec.frame import BATTERY_KEYS, OPTIONAL_SECTIONS

    page = render()
    sections = {block.split("\n", 1)[0]: block for block in page.split("\n### ")[1:]}
    for table in ("[[part]]", *(f"[{s}] (optional)" for s in OPTIONAL_SECTIONS)):
        assert table in sections, table
    for key in BATTERY_KEYS:
        assert f"| `{key}` |" in sections["[battery] (optional)"], key
    for key in ("k_d", "k_z", "c_d"):
        assert f"| `{key}` |" in sections["[aerodynamics] (optional)"], key
    assert "| `enabled` |" in sections["[ground_effect] (optional)"]
    assert "| `name` |" in sections["[[payload]]"] and "| `shape` |" in sections["[[part]]"]
    assert "| `V_batt` |" in page and "| `I_batt` |" in page
    assert 'gains = "auto"' in page


def test_a_first_flight_says_what_it_builds(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    import subprocess
    import sys

    law = tmp_path / "hold.py"
    law.write_text(
        "import casadi as ca\nGAINS = {}\nREFERENCES = 'attitude'\n\n\n"
        "def build(m):\n    return ca.vertcat(*[0.5874] * m.n_rotors)\n"
    )
    env = dict(os.environ, QUADSYM_PROGRESS="1", QUADSYM_CACHE=str(tmp_path / "cache"))
    cmd = [sys.executable, "-m", "quadsym.runtime.cli", "simulate", "--law", f"{law}:build", "--t-final", "0.1",
           "--out", str(tmp_path / "r.csv")]  # fmt: skip
    result = subprocess.run(cmd, capture_output=True, text=True, env=env, cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert "law hold_build: generating its loops" in result.stderr and "compiling" in result.stderr
    assert "done in" in result.stderr


def test_simulate_writes_the_3d_replay_beside_the_results(tmp_path: Path) -> None:
    page = tmp_path / "flight.html"
    argv = ["simulate", "--t-final", "0.5", "--out", str(tmp_path / "r.csv"), "--replay", str(page)]
    assert main(argv) == 0
    text = page.read_text()
    assert "<html" in text.lower() and "three" in text.lower() and 'src="http' not in text
