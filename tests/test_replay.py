"""`quadsym replay3d`: the page holds the CSV's flight (parsed back), is self-contained, is written whole, refuses
bad input in one line, and, where a chromium is installed, renders in a headless browser with the vehicle where
the CSV puts it at a scrubbed time."""

from __future__ import annotations

import csv
import json
import math
import os
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from support import one_line_failure

from quadsym.runtime.cli import main
from quadsym.runtime.replay import html
from quadsym.runtime.replay.results import kept_rows

ROTORS = 4
RATE = 100.0  # rows per second of the test flight: more than the page's 60 fps, so it must be thinned


def _flight(duration: float = 3.0) -> dict[str, np.ndarray]:
    """A climb with a roll wobble and a slow yaw, as the results columns (quaternion from Z-Y-X angles)."""
    t = np.arange(0.0, duration + 1e-9, 1 / RATE)
    phi, theta, psi = 0.2 * np.sin(3 * t), 0.1 * np.sin(2 * t), 0.4 * t
    cr, sr, cp, sp, cy, sy = (f(a / 2) for a in (phi, theta, psi) for f in (np.cos, np.sin))
    cols = {
        "t": t,
        "x": 0.5 * t,
        "y": np.sin(t),
        "z": 2 * (1 - np.exp(-t)),
        "vx": np.full_like(t, 0.5),
        "vy": np.cos(t),
        "vz": 2 * np.exp(-t),
        "qw": cr * cp * cy + sr * sp * sy,
        "qx": sr * cp * cy - cr * sp * sy,
        "qy": cr * sp * cy + sr * cp * sy,
        "qz": cr * cp * sy - sr * sp * cy,
        "phi": phi,
        "theta": theta,
        "psi": psi,
    }
    for i in range(1, ROTORS + 1):
        cols[f"omega_{i}"] = 300 + 20 * i + 10 * np.sin(t * i)
    for i in range(1, ROTORS + 1):
        cols[f"u_{i}"] = np.full_like(t, 0.6)
    return cols


def _write(path: Path, cols: dict[str, np.ndarray], frame: str | None = "paper") -> Path:
    with open(path, "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(cols)
        writer.writerows([[f"{v:.12g}" for v in row] for row in np.column_stack(list(cols.values()))])
    if frame is not None:
        path.with_suffix(".json").write_text(json.dumps({"frame": frame, "scenario": "test", "model": "full"}))
    return path


def _embedded(page: str, element: str) -> dict:
    match = re.search(rf'<script type="application/json" id="{element}">(.*?)</script>', page, re.S)
    assert match, element
    return json.loads(match.group(1))


@pytest.fixture
def results(tmp_path: Path) -> Path:
    return _write(tmp_path / "flight.csv", _flight())


def test_the_page_holds_the_csv_flight_at_most_60_fps(results: Path, tmp_path: Path) -> None:
    out = tmp_path / "flight.html"
    assert main(["replay3d", str(results), "--out", str(out)]) == 0
    data = _embedded(out.read_text(encoding="utf-8"), "flight-data")
    cols = _flight()
    rows = data["rows"]
    page_t = np.array(data["columns"]["t"])
    assert rows[0] == 0 and rows[-1] == len(cols["t"]) - 1
    assert np.diff(page_t).min() >= 1 / 60 - 1e-9  # at most 60 samples per second of flight time
    assert len(rows) >= 0.5 * 60 * cols["t"][-1]  # and not thinned further than it must be (100 → 50 fps)
    for name in ("t", "x", "y", "z", "qw", "qx", "qy", "qz", "phi", "theta", "psi", "omega_1", "omega_4", "u_2"):
        np.testing.assert_allclose(data["columns"][name], cols[name][rows], rtol=1e-7, atol=1e-12, err_msg=name)
    assert data["meta"]["rows"] == len(cols["t"]) and data["meta"]["frame"] == "paper"
    frame = _embedded(out.read_text(encoding="utf-8"), "frame-data")
    assert len(frame["rotors"]) == ROTORS and frame["radius"] > 0


def test_kept_rows_keep_the_ends_and_respect_the_rate() -> None:
    t = np.arange(0, 1.0 + 1e-12, 0.001)
    rows = kept_rows(t, 60)
    assert rows[0] == 0 and rows[-1] == len(t) - 1
    assert np.diff(t[rows]).min() >= 1 / 60 - 1e-9
    slow = np.arange(0, 2.0, 0.05)  # 20 fps: every row kept
    assert kept_rows(slow, 60).tolist() == list(range(len(slow)))


def test_the_page_is_self_contained(results: Path, tmp_path: Path) -> None:
    out = tmp_path / "flight.html"
    assert main(["replay3d", str(results), "--out", str(out)]) == 0
    page = out.read_text(encoding="utf-8")
    assert not re.search(r"<script[^>]*\bsrc\s*=", page, re.I)  # every script inline
    assert not re.search(r"<link\b", page, re.I)  # no style sheets or icons fetched
    assert not re.search(r"""\b(src|href)\s*=\s*["']?(https?:)?//""", page, re.I)
    assert not re.search(r"""url\(\s*["']?https?://""", page, re.I)
    assert "var THREE=" in page and "Permission is hereby granted" in page  # three.js and its MIT notice
    assert page.count("</script>") == page.count("<script")  # the bundle and the data end no script early


def test_the_page_is_written_whole(results: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    out = tmp_path / "flight.html"
    out.write_text("the old page")

    def broken(*_: object, **__: object) -> str:
        raise RuntimeError("rendering failed")

    monkeypatch.setattr(html, "render", broken)
    with pytest.raises(RuntimeError):
        html.write_replay(results, out)
    assert out.read_text() == "the old page"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["flight.csv", "flight.html", "flight.json"]  # no .part


def test_the_default_name_and_frame_come_from_the_csv(results: Path) -> None:
    assert main(["replay3d", str(results)]) == 0
    assert results.with_suffix(".html").is_file()


def _drop(cols: dict[str, np.ndarray], name: str) -> dict[str, np.ndarray]:
    return {k: v for k, v in cols.items() if k != name}


@pytest.mark.parametrize(
    "case, key",
    [
        ("no_attitude", "qw"),
        ("no_position", "z"),
        ("rotor_count", "omega_4"),
        ("no_sidecar", "frame"),
        ("text", "x"),
        ("time_backwards", "t"),
    ],
)
def test_bad_input_is_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str], case: str, key: str) -> None:
    cols, frame, args = _flight(), "paper", []
    if case == "no_attitude":
        cols = _drop(cols, "qw")
    elif case == "no_position":
        cols = _drop(cols, "z")
    elif case == "rotor_count":
        args = ["--frame", "hexa_x"]
    elif case == "no_sidecar":
        frame = None
    elif case == "time_backwards":
        cols["t"] = cols["t"].copy()
        cols["t"][5] = cols["t"][3]
    path = _write(tmp_path / "bad.csv", cols, frame)
    if case == "text":
        lines = path.read_text().splitlines()
        fields = lines[3].split(",")
        fields[1] = "oops"
        lines[3] = ",".join(fields)
        path.write_text("\n".join(lines) + "\n")
    out = tmp_path / "bad.html"
    err = one_line_failure(capsys, ["replay3d", str(path), "--out", str(out), *args], [out])
    assert f"'{key}'" in err and str(path.with_suffix(".json") if case == "no_sidecar" else path) in err


def test_the_page_may_not_replace_the_csv(results: Path, capsys: pytest.CaptureFixture[str]) -> None:
    before = results.read_bytes()
    assert main(["replay3d", str(results), "--out", str(results)]) == 2  # not an .html name
    assert results.read_bytes() == before and "--out" in capsys.readouterr().err


def _chromium() -> str | None:
    for name in ("chromium", "chromium-browser", "google-chrome"):
        if found := shutil.which(name):
            return found
    return None


def test_the_page_renders_in_a_headless_browser(results: Path, tmp_path: Path) -> None:
    browser = _chromium()
    if browser is None:
        pytest.skip("no chromium here: `apt-get install -y chromium` to run the browser check")
    out = tmp_path / "flight.html"
    assert main(["replay3d", str(results), "--out", str(out)]) == 0
    times = [1.0, 2.345]  # a sample time and one between samples (the page interpolates linearly)
    command = [
        browser,
        "--headless=new",
        "--no-sandbox",
        "--use-angle=swiftshader",
        "--enable-unsafe-swiftshader",
        "--window-size=900,700",
        "--host-resolver-rules=MAP * ~NOTFOUND",  # the network blocked: a fetch would fail and show as an error
        "--enable-logging=stderr",
        "--virtual-time-budget=3000",
        f"--user-data-dir={tmp_path / 'profile'}",
        "--dump-dom",
        out.as_uri() + "#probe=" + ",".join(map(str, times)),
    ]
    done = subprocess.run(
        command, capture_output=True, text=True, timeout=120, env=os.environ | {"HOME": str(tmp_path)}
    )
    match = re.search(r'<pre id="quadsym-probe"[^>]*>(.*?)</pre>', done.stdout, re.S)
    assert match and match.group(1), f"the page wrote no probe (exit {done.returncode}): {done.stderr[-2000:]}"
    probe = json.loads(match.group(1).replace("&quot;", '"').replace("&amp;", "&"))
    assert probe["errors"] == [], probe["errors"]
    assert "Uncaught" not in done.stderr, done.stderr[-2000:]
    assert probe["drawn"] > 0.002 and probe["colours"] > 20, probe  # the canvas is not blank
    rows = _embedded(out.read_text(encoding="utf-8"), "flight-data")["rows"]
    cols = {k: v[rows] for k, v in _flight().items()}  # the CSV's rows the page holds, between which it interpolates
    assert 1.0 in cols["t"] and 2.345 not in cols["t"]
    for state, t in zip(probe["states"], times, strict=True):
        assert state["t"] == pytest.approx(t)
        expected = [float(np.interp(t, cols["t"], cols[k])) for k in ("x", "y", "z")]
        np.testing.assert_allclose(state["position"], expected, atol=1e-6)
        q = [float(np.interp(t, cols["t"], cols[k])) for k in ("qx", "qy", "qz", "qw")]
        q = np.array(q) / math.sqrt(sum(v * v for v in q))
        assert abs(float(np.dot(q, state["quaternion"]))) == pytest.approx(1.0, abs=1e-6)


def _ghost(tmp_path: Path) -> Path:
    """The test flight one metre further east and turned 0.3 rad more in yaw."""
    cols = _flight()
    cols["x"] = cols["x"] + 1.0
    half = 0.15
    w, x, y, z = cols["qw"], cols["qx"], cols["qy"], cols["qz"]  # q ⊗ (cos h, 0, 0, sin h): a yaw about body z
    cols["qw"], cols["qx"], cols["qy"], cols["qz"] = (
        w * math.cos(half) - z * math.sin(half), x * math.cos(half) + y * math.sin(half),
        y * math.cos(half) - x * math.sin(half), z * math.cos(half) + w * math.sin(half),
    )  # fmt: skip
    return _write(tmp_path / "ghost.csv", cols)


def test_a_ghost_flight_is_held_beside_the_main_one(results: Path, tmp_path: Path) -> None:
    """--ghost: the page holds the other flight's rows (thinned as the main one's) with its label."""
    out = tmp_path / "both.html"
    ghost = _ghost(tmp_path)
    assert main(["replay3d", str(results), "--ghost", str(ghost), "--out", str(out)]) == 0
    data = _embedded(out.read_text(encoding="utf-8"), "flight-data")
    (other,) = data["others"]
    assert other["label"] == "ghost" and data["label"] == "flight"
    rows = kept_rows(_flight()["t"], html.FPS)
    np.testing.assert_allclose(other["columns"]["x"], _flight()["x"][rows] + 1.0, rtol=1e-7)


def test_a_ghost_of_another_frame_is_one_line(results: Path, tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    cols = _flight()
    cols |= {f"omega_{i}": cols["omega_1"] for i in range(5, 7)}  # six rotors: not the paper frame's four
    ghost = _write(tmp_path / "hexa.csv", cols)
    out = tmp_path / "both.html"
    one_line_failure(capsys, ["replay3d", str(results), "--ghost", str(ghost), "--out", str(out)], [out])


def test_the_ghost_rides_beside_the_vehicle_in_a_headless_browser(results: Path, tmp_path: Path) -> None:
    """In chromium: at a scrubbed time the ghost is where its CSV puts it, 1 m east of the vehicle and turned
    0.3 rad (17.19°) from it, as the readout says."""
    browser = _chromium()
    if browser is None:
        pytest.skip("no chromium here: `apt-get install -y chromium` to run the browser check")
    out = tmp_path / "both.html"
    assert main(["replay3d", str(results), "--ghost", str(_ghost(tmp_path)), "--out", str(out)]) == 0
    command = [
        browser, "--headless=new", "--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
        "--window-size=900,700", "--host-resolver-rules=MAP * ~NOTFOUND", "--virtual-time-budget=3000",
        f"--user-data-dir={tmp_path / 'profile'}", "--dump-dom", out.as_uri() + "#probe=1.0",
    ]  # fmt: skip
    env = os.environ | {"HOME": str(tmp_path)}
    done = subprocess.run(command, capture_output=True, text=True, timeout=120, env=env)
    match = re.search(r'<pre id="quadsym-probe"[^>]*>(.*?)</pre>', done.stdout, re.S)
    assert match and match.group(1), f"the page wrote no probe (exit {done.returncode}): {done.stderr[-2000:]}"
    probe = json.loads(match.group(1).replace("&quot;", '"').replace("&amp;", "&"))
    assert probe["errors"] == [], probe["errors"]
    (state,) = probe["states"]
    (other,) = state["others"]
    assert other["ghost"] and other["label"] == "ghost"
    np.testing.assert_allclose(other["position"], np.add(state["position"], [1.0, 0.0, 0.0]), atol=1e-6)
    turn = 2 * math.acos(min(1.0, abs(float(np.dot(other["quaternion"], state["quaternion"])))))
    assert turn == pytest.approx(0.3, abs=1e-6)
    assert re.search(r"ghost:\s+1\.000 m,\s+17\.189° away", done.stdout), done.stdout[-3000:]
