"""What a new user and a tester ran into: every bad frame, scenario, inputs file or argument is one line naming
the file and the key, exit status 2, no traceback, nothing written, and nothing generated first."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from support import one_line_failure, paper_frame_text, replace_once, scenario_file, write_frame

from quadsym.derive.codegen import emit
from quadsym.runtime.spec.frame import PAPER_FRAME, load_frame
from quadsym.runtime.spec.options import ModelOptions, Variant
from quadsym.runtime.spec.scenario import load_scenario

HUGE = "9" * 400  # a 400-digit integer: no float holds it
ENORMOUS = "9" * 4400  # beyond the 4300 digits Python converts from text at all


def _frame(tmp_path: Path, name: str, pattern: str, replacement: str) -> Path:
    return write_frame(tmp_path, name, replace_once(paper_frame_text(), pattern, replacement))


@pytest.mark.parametrize(
    "pattern, replacement, key",
    [
        (r"^mass = 2\.4 ", f"mass = {HUGE} ", "body.mass"),
        (r"^position = \[-0\.35, 0\.35, 0\.15\]", f"position = [{HUGE}, 0.35, 0.15]", "rotor[1].position"),
        (r"^# tensor = .*$", f"tensor = [[{HUGE}, 0, 0], [0, 0.57, 0], [0, 0, 0.9]]", "inertia.tensor"),
        (r"^k_F = 5e-5 ", f"k_F = {ENORMOUS} ", ""),
    ],
    ids=["mass", "position", "tensor", "4400_digits"],
)
def test_huge_numbers_in_a_frame(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], pattern: str, replacement: str, key: str
) -> None:
    frame = _frame(tmp_path, "huge", pattern, replacement)
    err = one_line_failure(capsys, ["derive", str(frame)], [])
    assert str(frame) in err and (f"key '{key}'" in err if key else ": file: " in err)


@pytest.mark.parametrize(
    "old, new, key",
    [
        ("kp_h = 35.0", f"kp_h = {HUGE}", "controller.kp_h"),
        ("position = [0.0, 0.0, 0.0]", f"position = [{HUGE}, 0.0, 0.0]", "initial.position"),
        ("t = 5.0", f"t = {HUGE}", "command[2].t"),
        ("substeps = 5 ", "substeps = 4294967296 ", "integration.substeps"),
        ("substeps = 5 ", "substeps = 4294967301 ", "integration.substeps"),
        ("duration = 20.0", "duration = 1e9", "duration"),
        ("controller_rate = 1000.0", "controller_rate = 1e9", "integration.controller_rate"),
    ],
    ids=["gain", "position", "time", "substeps_2_32", "substeps_2_32_plus_5", "duration", "rate"],
)
def test_bad_numbers_in_a_scenario(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], old: str, new: str, key: str
) -> None:
    scenario = scenario_file(tmp_path, "bad", [(old, new)])
    out = tmp_path / "results" / "r.csv"
    err = one_line_failure(capsys, ["simulate", "--scenario", str(scenario), "--out", str(out)], [out.parent])
    assert str(scenario) in err and f"key '{key}'" in err


def test_the_largest_run_is_said(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "r.csv"
    err = one_line_failure(capsys, ["simulate", "--t-final", "1e9", "--out", str(out)], [out])
    assert "the largest run" in err and "GiB" in err


@pytest.mark.parametrize("name", ["é", "ﬁx", "_x", "__x", "a__b", "ends_", "x" * 300])
def test_names_that_cannot_name_generated_code(tmp_path: Path, capsys: pytest.CaptureFixture[str], name: str) -> None:
    frame = _frame(tmp_path, "named", r'^name = "paper"$', f'name = "{name}"')
    out = tmp_path / "gen"
    err = one_line_failure(capsys, ["generate", str(frame), "--out", str(out)], [out])
    assert "key 'name'" in err


def test_a_file_stem_that_cannot_stand_in_for_the_name(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    frame = write_frame(tmp_path, "my__frame", replace_once(paper_frame_text(), r'^name = "paper"\n', ""))
    err = one_line_failure(capsys, ["derive", str(frame)], [])
    assert "key 'name'" in err and "my__frame" in err


def test_a_very_long_output_name_writes_no_folder(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "results" / ("r" * 300 + ".csv")
    err = one_line_failure(capsys, ["simulate", "--t-final", "0.1", "--out", str(out)], [out.parent])
    assert "--out" in err and "too long" in err


def test_an_inputs_cell_over_128_kib(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    inputs = tmp_path / "u.csv"
    inputs.write_text("t,u_1,u_2,u_3,u_4\n0," + "5" * (200 << 10) + ",0.5,0.5,0.5\n")
    out = tmp_path / "r.csv"
    err = one_line_failure(capsys, ["simulate", "--inputs", str(inputs), "--out", str(out)], [out])
    assert str(inputs) in err


def test_a_folder_where_the_path_plot_goes_stops_everything_first(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "flight.csv"
    (tmp_path / "flight_path.png").mkdir()
    err = one_line_failure(capsys, ["simulate", "--t-final", "0.1", "--out", str(out)], [out, out.with_suffix(".png")])
    assert "is a folder" in err


def test_bad_inputs_are_refused_before_a_new_frame_is_generated(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    cache = tmp_path / "cache"
    monkeypatch.setenv("QUADSYM_CACHE", str(cache))
    frame = _frame(tmp_path, "fresh", r'^name = "paper"$', 'name = "fresh"')
    inputs = tmp_path / "u.csv"
    inputs.write_text("t,u_1,u_2,u_3,u_4\n0,0.5,0.5,x,0.5\n")
    err = one_line_failure(capsys, ["simulate", "--frame", str(frame), "--inputs", str(inputs)], [])
    assert "'row 2, u_3'" in err
    assert not (cache / "structures").exists()  # nothing was generated


def test_mixed_spins_paired_on_one_side_get_advice_for_that_case(tmp_path: Path) -> None:
    from quadsym.derive.model import derive_model
    from quadsym.runtime.errors import InputError

    text = paper_frame_text()
    spins = iter(["1", "1", "-1", "-1"])
    import re

    text = re.sub(r"^spin = -?1$", lambda _: f"spin = {next(spins)}", text, flags=re.M)
    with pytest.raises(InputError) as caught:
        derive_model(load_frame(write_frame(tmp_path, "paired", text)))
    assert caught.value.key == "rotor" and "[1, 1, -1, -1]" in caught.value.problem
    assert "diagonally opposite" in caught.value.problem and "mix clockwise" not in caught.value.problem


# ---- warnings for frames that fly badly ------------------------------------------------------------------------


def test_a_frame_too_heavy_to_hover_is_warned_about(tmp_path: Path) -> None:
    from quadsym.runtime.vehicle.vehicle import Vehicle

    heavy = _frame(tmp_path, "heavy", r"^mass = 2\.4 ", "mass = 12.4 ")
    notes = Vehicle.load(heavy).warnings()
    assert any("cannot hover" in n and "u = " in n for n in notes), notes


def test_a_nearly_singular_mixer_is_warned_about(tmp_path: Path) -> None:
    from quadsym.runtime.vehicle.vehicle import Vehicle

    text = paper_frame_text()  # every rotor almost on the centre line: hardly any roll authority
    for old, new in (("0.35, 0.15]", "0.01, 0.15]"), ("-0.35, 0.15]", "-0.01, 0.15]")):
        text = text.replace(old, new)
    text = replace_once(text, r"^radius = 0\.19 ", "radius = 0.005 ")  # small propellers, so that the discs fit
    notes = Vehicle.load(write_frame(tmp_path, "narrow", text)).warnings()
    assert any("nearly singular" in n for n in notes), notes
    assert Vehicle.load().warnings() == []  # the paper's frame flies fine


def test_many_payloads_cost_the_symbolic_mass_properties_nothing(tmp_path: Path) -> None:
    """Payloads are combined before the symbolic sum: its size does not grow with their number."""
    import sympy as sp

    from quadsym.derive.mechanics.inertia import mass_properties

    sizes = []
    for n in (2, 300):
        extra = "".join(
            f"\n[[payload]]\nposition = [{0.001 * k}, {-0.002 * k}, -0.05]\nmass = 0.001\n" for k in range(n)
        )
        frame = load_frame(write_frame(tmp_path, f"payloads{n}", paper_frame_text() + extra))
        props = mass_properties(frame)
        sizes.append(sp.count_ops(props.inertia_centre_of_mass))
        numbers = np.array(props.numeric(props.inertia_body_centre), dtype=float)
        from quadsym.runtime.spec.mass import mass_properties as numeric

        assert np.allclose(numbers, numeric(frame).inertia_body_centre, rtol=1e-13, atol=1e-15)
    assert sizes[0] == sizes[1]


# ---- generated folders are replaced whole ----------------------------------------------------------------------


@pytest.mark.slow
def test_two_generations_into_one_folder_at_once_both_succeed(tmp_path: Path) -> None:
    quadsym = Path(sys.executable).with_name("quadsym")
    out = tmp_path / "gen"
    env = dict(os.environ)
    runs = [
        subprocess.Popen(
            [quadsym, "generate", str(PAPER_FRAME), "--model", "paper", "--out", str(out)],
            env=env,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        for _ in range(2)
    ]
    for run in runs:
        _, err = run.communicate(timeout=120)
        assert run.returncode == 0, err
    # quadsym generate flies the laws' default gains from the frame's default scenario, the paper's
    assert emit.check(load_frame(), [ModelOptions(Variant.PAPER)], out, load_scenario()) == []
    assert sorted(p.name for p in out.iterdir()) == ["paper_paper"]  # nothing staged is left over


def test_a_replacement_cut_short_is_recovered(tmp_path: Path) -> None:
    """Where no atomic exchange exists, a kill between the two renames leaves the old folder aside: the next
    generation puts it back before it starts."""
    from quadsym.runtime.files import recover_folder

    target = tmp_path / "paper_paper"
    old = tmp_path / ".paper_paper.old"
    old.mkdir()
    (old / "manifest.json").write_text("{}")
    recover_folder(target)
    assert (target / "manifest.json").read_text() == "{}" and not old.exists()


def test_the_c_loops_index_with_64_bits(generated_root: Path) -> None:
    """A 1 kHz run longer than 23.9 h overflows an int index of xs: the loops count in int64_t."""
    from quadsym.runtime.spec.manifest import Manifest

    model = generated_root / "paper_full"
    law = model / "paper"  # the paper law's closed loop beside the model's open-loop replay
    for folder, name in ((law, "simulate"), (model, "replay")):
        spec = Manifest.read(folder).functions[name]
        counts = [a for a in spec.args if a.kind == "int"]
        assert counts and all(a.c_type == "int64_t" for a in counts) and spec.returns == "int64_t"
        assert next(a for a in counts if a.name == "n_periods").high >= 2**40
    for source in ((model / "paper_full.c").read_text(), (law / "paper_full_paper.c").read_text()):
        assert "int64_t j;" in source and "int j" not in source


def test_an_unknown_bare_name_lists_the_bundled_frames(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    out = tmp_path / "r.csv"
    err = one_line_failure(capsys, ["simulate", "--frame", "hexa_y", "--out", str(out)], [out])
    assert (
        err.startswith("quadsym: error: hexa_y:")
        and "no such file" in err
        and "hexa_x, hummingbird, iris_gazebo, octo_coax_x8" in err
    )


@pytest.mark.parametrize(
    "text, key",
    [
        ("[[gust]]\nstart = 1.0\nduration = 0.0\npeak = [1, 0, 0]", "gust[1].duration"),
        ("[[gust]]\nstart = 1.0\nduration = 1.0\npeak = [1, 0]", "gust[1].peak"),
        ('[turbulence]\nintensity = "moderate"', "turbulence.seed"),
        ('[turbulence]\nseed = 1\nintensity = "stormy"', "turbulence.intensity"),
        ("[turbulence]\nseed = -1\nwind_6m = 5.0", "turbulence.seed"),
        ("[wind]\nmean = [1, 2]", "wind.mean"),
        ('[[event]]\nt = 2.0\ndrop = "camera"', "event[1].drop"),
    ],
    ids=["gust_zero_duration", "gust_peak_of_two", "turbulence_without_seed", "intensity", "seed", "wind", "event"],
)
def test_bad_weather_and_events_in_a_scenario(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], text: str, key: str
) -> None:
    """The paper's frame has no payload called camera: refused when the scenario meets the frame, before any run."""
    scenario = scenario_file(tmp_path, "bad", [("[limits]", f"{text}\n\n[limits]")])
    out = tmp_path / "results" / "r.csv"
    err = one_line_failure(capsys, ["simulate", "--scenario", str(scenario), "--out", str(out)], [out.parent])
    assert str(scenario) in err and f"key '{key}'" in err


def test_bad_wind_columns_in_an_inputs_file(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    inputs = tmp_path / "u.csv"
    inputs.write_text("t,u_1,u_2,u_3,u_4,wind_x,wind_y\n0,0.5,0.5,0.5,0.5,1,2\n")
    out = tmp_path / "r.csv"
    err = one_line_failure(capsys, ["simulate", "--inputs", str(inputs), "--out", str(out)], [out])
    assert "key 'header'" in err and "wind_x,wind_y,wind_z" in err
