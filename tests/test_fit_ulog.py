"""`quadsym fit flight --format ulog`: PX4's ULog through pyulog (a jMAVSim SITL log from pyulog's own tests,
tests/data/sysid), its conventions checked against physics and against pyulog's raw topics."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("pyulog")
from pyulog import ULog  # noqa: E402

from quadsym.runtime.cli import main  # noqa: E402
from quadsym.runtime.fit.ulog import RATE, read_ulog  # noqa: E402
from quadsym.runtime.spec.axes import rotation  # noqa: E402

LOG = Path(__file__).parent / "data" / "sysid" / "sample_px4_events.ulg"


@pytest.fixture(scope="module")
def data():  # noqa: ANN201
    return read_ulog(LOG, 4)


def test_the_airborne_rows_are_the_land_detectors(data) -> None:  # noqa: ANN001
    """Rows on a 100 Hz grid, those on the ground (vehicle_land_detected.landed) dropped and counted."""
    land = ULog(str(LOG), message_name_filter_list=["vehicle_land_detected"]).get_dataset("vehicle_land_detected")
    changes = land.data["timestamp"][np.flatnonzero(np.diff(land.data["landed"].astype(int))) + 1]
    airborne = (changes[1] - changes[0]) * 1e-6  # the take-off and the landing
    assert abs(data.duration - airborne) <= 2 / RATE
    assert data.rows == pytest.approx(airborne * RATE, abs=2) and data.dropped > 1000
    assert np.all(np.diff(data.time) > 0)


def test_gravity_is_what_the_attitude_force_and_velocity_leave(data) -> None:  # noqa: ANN001
    """R_ENU←FLU·f_FLU − v̇_ENU = g·e_z (up) when the attitude, specific force and velocity are converted alike: a
    wrong axis or sign in any of the three moves it by metres per second squared."""
    world = np.einsum("nij,nj->ni", rotation(data.quaternion), data.force)
    gravity = world - np.gradient(data.velocity, data.time, axis=0)
    assert np.abs(gravity.mean(axis=0) - [0.0, 0.0, 9.81]).max() < 0.06  # measured (−0.003, 0.004, 9.772)
    assert np.median(data.force[:, 2]) > 9.0  # hovering: the specific force points up the body's z (FLU)


def test_the_commands_are_actuator_motors(data) -> None:  # noqa: ANN001
    motors = ULog(str(LOG), message_name_filter_list=["actuator_motors"]).get_dataset("actuator_motors").data
    raw = np.column_stack([motors[f"control[{i}]"] for i in range(4)])
    assert data.command.max() <= raw.max() + 1e-12 and data.command.min() >= 0.0
    assert 0.35 < data.command.mean() < 0.5  # jMAVSim's hover


def test_the_cli_reads_a_ulg_and_writes_the_report(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out, report = tmp_path / "f.toml", tmp_path / "r.json"
    args = ["fit", "flight", str(LOG), "--frame", "iris_gazebo", "--free", "k_F", "--out", str(out)]
    assert main([*args, "--report", str(report)]) == 0  # the format from the .ulg suffix
    data = json.loads(report.read_text())["data"]
    late = abs(data["time_offset"])  # the rows paired after the estimated offset
    lag = max(data["derivative_lag"].values())  # ≥ 0: the first rows' delayed state would precede the log
    reached = math.ceil(lag / 0.01 - 1e-9)  # of its 10 ms rows
    assert (
        lag >= 0 and data["rows"] > 1000 and data["duration"] == pytest.approx(11.38 - late - 0.01 * reached, abs=0.02)
    )
    assert "weakly identified" in capsys.readouterr().out  # a hover-only jMAVSim log: k_F of another vehicle


def test_a_truncated_ulog_is_one_line_exit_2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    cut = tmp_path / "cut.ulg"
    cut.write_bytes(LOG.read_bytes()[:60_000])
    args = ["fit", "flight", str(cut), "--frame", "iris_gazebo", "--free", "k_F"]
    assert main([*args, "--out", str(tmp_path / "f.toml"), "--report", str(tmp_path / "r.json")]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "cut.ulg" in err and "Traceback" not in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["cut.ulg"]  # nothing written


def test_quaternion_signs_are_made_continuous_before_interpolation() -> None:
    """A log may give q or −q from one row to the next: halfway between them must still be the same attitude."""
    from quadsym.runtime.fit.ulog import continuous

    angle = np.linspace(0.0, 1.0, 6)
    q = np.column_stack([np.cos(angle / 2), np.zeros(6), np.zeros(6), np.sin(angle / 2)])
    flipped = q * np.array([1, -1, -1, 1, -1, 1])[:, None]
    fixed = continuous(flipped)
    assert np.allclose(fixed, q) or np.allclose(fixed, -q)
    halfway = (fixed[:-1] + fixed[1:]) / 2
    assert np.all(np.linalg.norm(halfway, axis=1) > 0.99)  # without it, some halfway points are near zero
