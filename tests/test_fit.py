"""`quadsym fit stand`: the Crazyflie 2.1 stand against its published k_F, synthetic stands of known numbers fitted
back within 3σ, the frame written in the input's own text, and bad input refused in one line with nothing written."""

from __future__ import annotations

import json
import math
import tomllib
from pathlib import Path

import numpy as np
import pytest

from quadsym.runtime.cli import main
from quadsym.runtime.errors import InputError
from quadsym.runtime.fit import fit_stand
from quadsym.runtime.fit.frame_text import significant
from quadsym.runtime.fit.stand import t_quantile
from quadsym.runtime.spec.frame import PAPER_FRAME, load_frame

DATA = Path(__file__).parent / "data" / "sysid"
CRAZYFLIE = DATA / "crazyflie21_thrust_stand.csv"
K_F_CRAZYFLIE = 2.02e-8  # N·s²/rad² per motor, data/sysid/README.md (three digits: ±0.25 % of rounding)

# The synthetic stand: one rotor of the Hummingbird's numbers (frames/hummingbird.toml) on a stand with torque, run
# by quadsym's ESC and motor model at steady state (u·V = R·i + k_e·ω, k_t·i = k_m·ω² + M₀).
TRUTH = {
    "propeller.k_F": 5.57e-6,
    "propeller.k_m": 1.36e-7,
    "motor.R": 0.3,
    "motor.k_e": 0.0085,
    "motor.k_t": 0.0085,
    "tau_up": 0.030,
    "tau_down": 0.050,
}
M0 = 5e-4  # N·m, friction
REST_CURRENT = 0.4  # A, the electronics

SYNTHETIC_MAP = """
[thrust]
column = "thrust_gf"
unit = "gf"
[torque]
column = "torque_Nmm"
unit = "N·mm"
[speed]
column = "rpm"
unit = "rpm"
[command]
column = "pwm_us"
range = [1000, 2000]
[voltage]
column = "V"
unit = "V"
[current]
column = "I_mA"
unit = "mA"
[time]
column = "t_ms"
unit = "ms"
"""


def _synthetic_stand(folder: Path, seed: int, holds: int = 40, rate: float = 1000.0) -> tuple[Path, Path]:
    """A CSV of holds of 0.6 s at random commands and supply voltages, the speed a first-order lag to each steady
    value (τ rising and falling of TRUTH), noise on every channel; and its column map (every unit a non-SI one)."""
    rng = np.random.default_rng(seed)
    k_F, k_m, r, k_e, k_t = (TRUTH[k] for k in ("propeller.k_F", "propeller.k_m", "motor.R", "motor.k_e", "motor.k_t"))
    commands = np.concatenate([[0.0], rng.uniform(0.15, 0.95, holds)])
    per_hold = int(0.6 * rate)
    u = np.repeat(commands, per_hold)
    t = np.arange(len(u)) / rate
    volts = np.repeat(rng.uniform(10.4, 12.4, holds + 1), per_hold)  # a supply that differs from hold to hold
    # steady ω of u·V = R·(k_m·ω² + M₀)/k_t + k_e·ω, the positive root (0 at rest)
    a, b, c = r * k_m / k_t, k_e, r * M0 / k_t - u * volts
    steady = np.where(u > 0, (-b + np.sqrt(b * b - 4 * a * c)) / (2 * a), 0.0)
    omega = np.empty_like(steady)
    omega[0] = steady[0]
    for n in range(1, len(u)):
        tau = TRUTH["tau_up"] if steady[n] > omega[n - 1] else TRUTH["tau_down"]
        omega[n] = steady[n] + (omega[n - 1] - steady[n]) * math.exp(-1.0 / (rate * tau))
    turning = omega > 0
    winding = np.where(turning, (k_m * omega**2 + M0) / k_t, 0.0)
    current = u * winding + REST_CURRENT
    columns = {
        "t_ms": t * 1e3,
        "pwm_us": 1000.0 + 1000.0 * u,
        "thrust_gf": (k_F * omega**2 + rng.normal(0, 0.02, len(u))) / 9.80665e-3,
        "torque_Nmm": (k_m * omega**2 * turning + rng.normal(0, 2e-4, len(u))) * 1e3,
        "rpm": (omega + rng.normal(0, 3.0, len(u))) * 60 / (2 * math.pi),
        "V": volts + rng.normal(0, 0.01, len(u)),
        "I_mA": (current + rng.normal(0, 0.02, len(u))) * 1e3,
    }
    csv = folder / "stand.csv"
    rows = np.column_stack(list(columns.values()))
    np.savetxt(csv, rows, delimiter=",", header=",".join(columns), comments="", fmt="%.10g")
    mapping = folder / "stand_columns.toml"
    mapping.write_text(SYNTHETIC_MAP)
    return csv, mapping


@pytest.fixture(scope="module")
def crazyflie(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict]:
    folder = tmp_path_factory.mktemp("crazyflie")
    out, report = folder / "cf.toml", folder / "cf.json"
    argv = ["fit", "stand", str(CRAZYFLIE), "--format", "crazyflie21", "--out", str(out), "--report", str(report)]
    assert main(argv) == 0
    return out, json.loads(report.read_text())


def test_crazyflie_k_F_matches_the_published_value(crazyflie: tuple[Path, dict]) -> None:
    _, report = crazyflie
    k_F = report["parameters"]["propeller.k_F"]
    assert abs(k_F["value"] / K_F_CRAZYFLIE - 1) < 0.03  # issue 21's bound
    lo, hi = k_F["ci95"]  # and the published value, to its rounding, lies inside the 95 % interval
    assert lo < K_F_CRAZYFLIE * (1 + 0.0025) and K_F_CRAZYFLIE * (1 - 0.0025) < hi
    assert 0 < k_F["std"] < 0.01 * k_F["value"] and k_F["unit"] == "N·s²/rad²"
    assert k_F["points"] >= 200 and k_F["rms_residual"] / 0.49 == pytest.approx(0.03, abs=0.01)  # README: ≈ 3 %
    assert set(report["not_fitted"]) >= {"propeller.k_m", "tau_up", "tau_down"}  # no torque, no time
    assert "torque" in report["not_fitted"]["propeller.k_m"] and "time" in report["not_fitted"]["tau_up"]


def test_crazyflie_frame_keeps_the_papers_text_and_loads(crazyflie: tuple[Path, dict]) -> None:
    out, report = crazyflie
    frame, paper = load_frame(out), load_frame(PAPER_FRAME)
    assert frame.value("propeller.k_F") == pytest.approx(report["parameters"]["propeller.k_F"]["value"], rel=1e-4)
    changed = {k for k in paper.values if frame.values[k] != paper.values[k]}
    assert changed == set(report["frame"]["written"]) == {"propeller.k_F", "motor.R", "motor.k_e", "motor.k_t"}
    text, original = out.read_text().splitlines(), PAPER_FRAME.read_text().splitlines()
    assert text[0].startswith("# Fitted by `quadsym fit stand` from crazyflie21_thrust_stand.csv")
    assert len(text) == len(original) + 3  # three header lines, then the paper's lines
    changed = [(a, b) for a, b in zip(text[3:], original) if a != b]
    assert [b.split("=")[0] for _, b in changed] == ["k_F ", "R ", "k_e ", "k_t "]
    line = changed[0][0]
    assert line.startswith("k_F = 2.0185e-08       # N·s²/rad², thrust F = k_F·Ω² (eq. 15) [fit ±7.7e-11")
    assert line.endswith("240 points of crazyflie21_thrust_stand.csv]")  # the comment's column kept, the fit noted
    assert changed[3][0].endswith("# N·m/A, torque constant [taken as k_e: no torque measured]")


@pytest.mark.slow
def test_the_fitted_frame_flies(crazyflie: tuple[Path, dict], tmp_path: Path) -> None:
    out, _ = crazyflie
    assert main(["simulate", "--frame", str(out), "--t-final", "2", "--out", str(tmp_path / "r.csv")]) == 0


@pytest.mark.parametrize("seed", [0, 1, 2, 3])
def test_synthetic_stand_is_fitted_back_within_three_sigma(tmp_path: Path, seed: int) -> None:
    csv, mapping = _synthetic_stand(tmp_path, seed)
    out, report = tmp_path / "fit.toml", tmp_path / "fit.json"
    fit = fit_stand(csv, out, report, columns=mapping, frame="hummingbird")
    for name, truth in TRUTH.items():
        e = fit.parameters[name]
        assert abs(e.value - truth) < 3 * e.std, (name, e.value, truth, e.std)
        assert e.std < 0.05 * truth, name  # and the data say something: each within 5 %
    data = json.loads(report.read_text())
    assert data["data"]["steady_points"] == 41 and data["data"]["rotors"] == 1
    frame = load_frame(out)
    for key in ("propeller.k_F", "propeller.k_m", "motor.R", "motor.k_e", "motor.k_t"):
        assert frame.value(key) == pytest.approx(fit.parameters[key].value, rel=1e-3)
    assert data["parameters"]["tau_up"]["written"] is None  # the BLDC frame has no first-order rotor keys
    assert frame.value("propeller.I_rot") == load_frame("hummingbird").value("propeller.I_rot")


def test_a_linear_command_map_is_fitted_back(tmp_path: Path) -> None:
    rng = np.random.default_rng(3)
    u = np.repeat(rng.uniform(0.1, 1.0, 30), 20)
    omega = 800.0 * u + 100.0 + rng.normal(0, 4.0, len(u))
    thrust = 5.84e-6 * omega**2
    csv = tmp_path / "map.csv"
    np.savetxt(csv, np.column_stack([u, omega, thrust]), delimiter=",", header="u,w,F", comments="")
    mapping = tmp_path / "map.toml"
    mapping.write_text(
        '[thrust]\ncolumn = "F"\nunit = "N"\n[speed]\ncolumn = "w"\nunit = "rad/s"\n'
        '[command]\ncolumn = "u"\nunit = "1"\n'
    )
    fit = fit_stand(csv, tmp_path / "o.toml", tmp_path / "o.json", columns=mapping)
    for name, truth in (("command_scale", 800.0), ("command_offset", 100.0)):
        assert abs(fit.parameters[name].value - truth) < 3 * fit.parameters[name].std
    assert "motor.k_e" in fit.not_fitted and "voltage" in fit.not_fitted["motor.k_e"]


def test_student_t_quantile_matches_scipy() -> None:
    from scipy.stats import t

    for dof in (1, 2, 5, 30, 1000):
        assert t_quantile(0.975, dof) == pytest.approx(t.ppf(0.975, dof), rel=1e-9)


def test_significant_digits_follow_the_standard_error() -> None:
    assert significant(2.018481642e-8, 7.7e-11) == "2.0185e-08"
    assert significant(1234.5678, 0.5) == "1234.57"  # rounding by at most a tenth of 0.5
    assert significant(3.0, 1e-20) == repr(float(significant(3.0, 1e-20)))


# ---- bad input: one line naming the file and the key, exit 2, nothing written ---------------------------------


def _refused(capsys: pytest.CaptureFixture[str], tmp_path: Path, *argv: str) -> str:
    out, report = tmp_path / "out.toml", tmp_path / "out.json"
    args = ["fit", "stand", *argv]
    args += [] if "--out" in argv else ["--out", str(out)]
    args += [] if "--report" in argv else ["--report", str(report)]
    assert main(args) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "Traceback" not in err, err
    assert not out.exists() and not report.exists()
    assert not list(tmp_path.glob(".*.part"))
    return err


def _map_with(tmp_path: Path, old: str, new: str) -> Path:
    mapping = tmp_path / "bad_columns.toml"
    text = (Path(__file__).parents[1] / "runtime" / "fit" / "formats" / "crazyflie21.toml").read_text()
    assert old in text
    mapping.write_text(text.replace(old, new))
    return mapping


def test_missing_column_is_named(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    mapping = _map_with(tmp_path, '"rpm4"', '"rpm5"')
    err = _refused(capsys, tmp_path, str(CRAZYFLIE), "--columns", str(mapping))
    assert str(CRAZYFLIE) in err and "'rpm5'" in err and "missing column" in err


def test_a_unit_that_does_not_match_is_named(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    mapping = _map_with(tmp_path, 'unit = "gf"', 'unit = "rpm"')
    err = _refused(capsys, tmp_path, str(CRAZYFLIE), "--columns", str(mapping))
    assert str(mapping) in err and "thrust.unit" in err and "a rotation rate, not a force" in err
    mapping = _map_with(tmp_path, 'unit = "gf"', 'unit = "g"')
    assert "for grams-force write 'gf'" in _refused(capsys, tmp_path, str(CRAZYFLIE), "--columns", str(mapping))


def test_too_few_points(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    short = tmp_path / "short.csv"
    lines = CRAZYFLIE.read_text().splitlines()
    short.write_text("\n".join([lines[0], *lines[1000:1025]]) + "\n")  # 25 rows: 2 holds of the command
    err = _refused(capsys, tmp_path, str(short), "--format", "crazyflie21")
    assert str(short) in err and "'weight[g]'" in err and "too few points" in err


def test_non_finite_values_are_named(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    bad = tmp_path / "nan.csv"
    lines = CRAZYFLIE.read_text().splitlines()
    cells = lines[500].split(",")
    cells[3] = "nan"  # rpm1
    bad.write_text("\n".join([*lines[:500], ",".join(cells), *lines[501:]]) + "\n")
    err = _refused(capsys, tmp_path, str(bad), "--format", "crazyflie21")
    assert str(bad) in err and "'rpm1'" in err and "line 501" in err and "not a finite number" in err


def test_an_output_may_not_replace_an_input(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    frame = tmp_path / "mine.toml"
    frame.write_text(PAPER_FRAME.read_text())
    err = _refused(capsys, tmp_path, str(CRAZYFLIE), "--frame", str(frame), "--out", str(frame))
    assert "--out" in err and "is the frame" in err
    assert frame.read_text() == PAPER_FRAME.read_text()
    mapping = _map_with(tmp_path, "rpm4", "rpm4")
    err = _refused(capsys, tmp_path, str(CRAZYFLIE), "--columns", str(mapping), "--out", str(mapping))
    assert "is the column map" in err


def test_unknown_format_and_no_map(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    assert "crazyflie21" in _refused(capsys, tmp_path, str(CRAZYFLIE), "--format", "nope")
    other = tmp_path / "other.csv"
    other.write_text("a,b\n1,2\n")
    assert "--columns MAP.toml or --format NAME" in _refused(capsys, tmp_path, str(other))


def test_python_api_raises_input_error(tmp_path: Path) -> None:
    with pytest.raises(InputError) as caught:
        fit_stand(CRAZYFLIE, tmp_path / "o.toml", tmp_path / "o.json", format="crazyflie21", frame="no_such_frame")
    assert caught.value.source == "no_such_frame"


def test_the_bundled_format_is_detected(tmp_path: Path) -> None:
    fit = fit_stand(CRAZYFLIE, tmp_path / "o.toml", tmp_path / "o.json")
    assert fit.data.map.source == "--format crazyflie21"
    assert tomllib.loads((tmp_path / "o.toml").read_text())["propeller"]["k_F"] == pytest.approx(2.0185e-8, rel=1e-4)
