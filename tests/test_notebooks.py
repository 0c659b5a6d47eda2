"""Every notebook runs top to bottom, and its key printed numbers are right."""

from __future__ import annotations

import re
from pathlib import Path

import nbformat
import pytest
from nbclient import NotebookClient

NOTEBOOKS = Path(__file__).resolve().parent.parent / "notebooks"


def run(name: str) -> str:
    book = nbformat.read(NOTEBOOKS / f"{name}.ipynb", as_version=4)
    assert all(not c.get("outputs") for c in book.cells if c.cell_type == "code"), "stored with outputs"
    NotebookClient(book, timeout=120, kernel_name="python3", resources={"metadata": {"path": str(NOTEBOOKS)}}).execute()
    texts = []
    for cell in book.cells:
        for out in cell.get("outputs", []):
            texts.append(out.get("text", "") or out.get("data", {}).get("text/plain", ""))
    return "\n".join(texts)


def number(text: str, pattern: str) -> float:
    found = re.search(pattern, text)
    assert found, f"{pattern!r} not in the notebook's output"
    return float(found.group(1))


@pytest.mark.slow
def test_derivation_notebook() -> None:
    out = run("01_derivation")
    assert "Ixx, Iyy, Izz = [0.493, 0.5665, 0.9065]" in out
    assert "eq. 9 reproduced: True" in out
    assert "paper's eq. 17 with eq. 5 agree: False" in out and "derived (R, B) agree: True" in out
    assert "Lagrange form ≡ body-rate form: True" in out
    assert number(out, r"hover: Omega = ([\d.]+)") == pytest.approx(524.10, abs=0.005)
    assert number(out, r"u = ([\d.]+)") == pytest.approx(0.5874, abs=5e-5)
    assert "ERRATUM eq. 37" in out


@pytest.mark.slow
def test_frame_change_notebook() -> None:
    out = run("03_frame_change")
    fit = re.search(r"Ixx\(h\) fit: \[\s*([-\d.e]+)\s+([-\d.e]+)\s+([-\d.e]+)\]", out)
    assert fit and float(fit.group(1)) == pytest.approx(3.2, rel=1e-6) and abs(float(fit.group(2))) < 1e-9
    assert float(fit.group(3)) == pytest.approx(0.029 + 0.8 * 0.49, rel=1e-6)
    assert "Izz independent of h: True" in out
    rows = re.findall(r"Ixx = ([\d.]+) kg·m², roll 0.3 s after the command ([\d.]+)°", out)
    assert len(rows) == 3
    ixx, early = ([float(row[k]) for row in rows] for k in (0, 1))
    assert ixx[0] < ixx[1] < ixx[2]
    assert early[0] > early[1] > early[2]  # more inertia: a slower start for the same moment


@pytest.mark.slow
def test_export_c_notebook() -> None:
    out = run("04_export_c")
    assert number(out, r"hover rotor speed ([\d.]+)") == pytest.approx(524.10, abs=0.005)
    c_program = re.search(r"after 1 s: z = ([-\d.]+) m, wz = ([-\d.]+)", out)
    python = re.findall(r"after 1 s: z = ([-\d.]+) m, wz = ([-\d.]+)", out)[-1]
    assert c_program and c_program.groups() == python  # the C program and Python ran the same library
    assert abs(number(out, r"roll after 2 s: ([-\d.]+)") - 10.0) < 0.5


@pytest.mark.slow
def test_paper_reproduction_notebook() -> None:
    out = run("02_paper_reproduction")
    assert number(out, r"before the yaw command: ([\d.]+) rad/s") == pytest.approx(524.1, abs=0.5)
    assert number(out, r"altitude at 6 s: ([\d.]+) m") == pytest.approx(5.0, abs=0.25)
    assert number(out, r"yaw at 8 s: ([\d.]+)°") == pytest.approx(90.0, abs=1.0)
    differences = re.search(r"full − MuJoCo: yaw ([\d.e+-]+)°, roll ([\d.e+-]+)°, pitch ([\d.e+-]+)°", out)
    assert differences and max(float(v) for v in differences.groups()) <= 1e-4
    assert "Table 2 over [11, 15] s" in out
    table = re.findall(
        r"^(?:yaw|roll|pitch|\s+)\s*(deviation|max\. error)\s+([\d.e+-]+)\s+([\d.e+-]+)\s+([\d.e+-]+)", out, flags=re.M
    )
    assert len(table) == 6
    for _, analytical, engine, difference in table:  # two correct models: their Table 2 columns coincide
        assert abs(float(analytical) - float(engine)) <= 1e-4 and float(difference) <= 1e-4
    rotor = re.search(r"rotor_coupling\s+yaw ([\d.e+-]+)°", out)
    assert rotor and float(rotor.group(1)) > 0.1  # `paper` against `full`: the rotors' share of the yaw inertia


@pytest.mark.slow
def test_monte_carlo_notebook() -> None:
    out = run("05_monte_carlo")
    assert "300 runs in" in out and "0 crashed, 0 non-finite" in out
    top = re.search(r"top driver: (\w+) \(by rank correlation\); by regression: (\w+)", out)
    assert top and top.group(1) == top.group(2)  # the two estimates name the same number
    assert number(out, r"linear fit R² = ([\d.]+)") > 0.5
    # varied alone, the top driver gives most of the spread that all of them give together
    assert number(out, r"with all dispersed: ([\d.]+)") > 0.5


@pytest.mark.slow
def test_control_design_notebook() -> None:
    out = run("06_control_design")
    residuals = [float(v) for v in re.findall(r"residual ([\d.e+-]+),", out)]
    assert len(residuals) == 3 and max(residuals) <= 1e-10
    assert number(out, r"hummingbird 5 m/s: residual [\d.e+-]+, roll [-\d.]+°, pitch ([-\d.]+)°") > 0.5  # into drag
    assert "controllable: 24 of 25 states" in out  # all but the quaternion's norm
    assert number(out, r"LQR gain vs python-control: ([\d.e+-]+)") <= 1e-8
    assert number(out, r"closed-loop eigenvalues vs python-control: ([\d.e+-]+)") <= 1e-8
    assert number(out, r"largest closed-loop \|z\| = ([\d.]+)") < 1.0
    rows = re.findall(
        r"^(\w+)\s+(altitude step|position step|figure-eight)\s+([\d.]+)\s+([\d.]+)\s+([\d.]+)$", out, re.M
    )
    assert len(rows) == 7  # the paper law's altitude step, then each position law on both
    eight = {law: float(err) for law, scenario, err, _, _ in rows if scenario == "figure-eight"}
    # feed-forward of jerk and acceleration, of acceleration, of velocity only
    assert eight["geometric"] < eight["px4"] < eight["lqr"] < 1.0
    for law, _, err, peak, saturated in rows:
        assert float(err) < 1.0 and 0.0 <= float(saturated) < 0.1 and 600 < float(peak) < 800, law
    assert 45.0 <= number(out, r"phase margin ([\d.]+)°") < 180.0  # an LQR loop keeps a wide phase margin


@pytest.mark.slow
def test_identification_notebook() -> None:
    out = run("07_identification")
    assert abs(number(out, r"stand: k_F = ([\d.e-]+)") / 2.02e-8 - 1) < 0.03  # the published per-motor value
    assert abs(number(out, r"k_F: ([\d.e-]+) ±") / 5.84e-6 - 1) < 0.03  # the SDF's, from 40 s of flight
    assert abs(number(out, r"k_m: ([\d.e-]+) ±") / 3.504e-7 - 1) < 0.08  # +6.5 %: docs/fitting.md says why
    for channel in ("f_x", "f_z", "dw_z"):  # on the 15 s the fit never saw, no worse than twice its own
        fitted = number(out, channel + r"\s+RMSE fitted ([\d.]+)")
        assert number(out, channel + r"\s+RMSE fitted [\d.]+\s+held out ([\d.]+)") < 2 * fitted + 0.05
    for name, truth in (("tau_up", 0.0125), ("tau_down", 0.025)):  # issue 21: within 30 % or said to be weak
        value = number(out, name + r": ([\d.]+) ±")
        line = next(line for line in out.splitlines() if line.startswith(name + ":"))
        assert abs(value / truth - 1) < 0.3 or "weakly identified" in line, line
    assert "16 runs flown, 0 crashed" in out
