"""Studies: the tester's bugs, each held by a test that failed before its fix (a report of a metric constant to
round-off, a refused study's leftovers, the distributions' edges, the sweep's arguments, a resumed study's count
and progress, a corrupted chunk)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq
import pytest
from support import one_line_failure
from test_study import SHORT_SCENARIO

from quadsym.runtime.cli import main
from quadsym.runtime.plots import plt
from quadsym.runtime.plots import study as report
from quadsym.runtime.spec.study import load_study
from quadsym.runtime.study import runs as study_runs
from quadsym.runtime.study import sampling

# 4 s, no turbulence: a run takes a few tens of milliseconds
QUIET = (
    SHORT_SCENARIO.replace("duration = 12.0", "duration = 4.0")
    .replace("t = 6.0", "t = 2.0")
    .replace('[turbulence]\nseed = 3\nintensity = "light"\n', "")
)

SMALL = """
scenario = "short.toml"
runs = {runs}
seed = 5
[[vary]]
key = "body.mass"
dist = "normal"
std = {std}
[metrics]
windows = [[2.0, 4.0]]
"""


def _study(tmp_path: Path, runs: int = 4, std: float = 0.05, scenario: str = QUIET, extra: str = "") -> Path:
    (tmp_path / "short.toml").write_text(scenario)
    path = tmp_path / "study.toml"
    path.write_text(SMALL.format(runs=runs, std=std) + extra)
    return path


def _mtimes(folder: Path) -> dict[Path, int]:
    return {p: p.stat().st_mtime_ns for p in folder.rglob("*") if p.is_file()}


# ---- 1: a report of a metric constant to round-off -----------------------------------------------------------------


def test_report_of_a_metric_constant_to_round_off_draws_one_bar(tmp_path: Path) -> None:
    """Values an ulp apart: numpy cannot cut them into 5 bins ("too many bins"); the report draws one bar."""
    study = load_study(_study(tmp_path))
    value = 707.9906545276789
    values = np.array([value, np.nextafter(value, 1e4)] * 3)
    with pytest.raises(ValueError, match="[Tt]oo many bins"):
        np.histogram(values, bins=5)  # what the report called
    runs = pa.table({"run": np.arange(6), "omega_max": values, "roll_max_error_2_4": np.linspace(0.1, 0.2, 6)})
    times = np.linspace(0.0, 4.0, 41)
    channels = ["yaw_deg", "roll_deg", "pitch_deg", "z", "omega_1", "omega_2", "omega_3", "omega_4"]
    bands = np.zeros((7, len(times), len(channels)))
    fig = report.figure(study, runs, times, bands, np.zeros((len(times), len(channels))), channels)
    try:
        omega_ax = next(ax for ax in fig.axes if ax.get_title() == "largest rotor speed")
        heights = [bar.get_height() for bar in omega_ax.patches]
        assert heights == [6.0]  # one bar of all six runs
        assert any("all 6 runs: 707.991" in t.get_text() for t in omega_ax.texts)
        roll_ax = next(ax for ax in fig.axes if ax.get_title() == "roll φ max. error, 2–4 s")
        assert sum(bar.get_height() for bar in roll_ax.patches) == 6.0 and len(roll_ax.patches) == 5
    finally:
        plt.close(fig)


def test_sweep_with_a_metric_constant_to_round_off_finishes_with_its_report(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The whole sweep, each run's omega_max set an ulp apart (as lanes of the batch kernel can give)."""
    real = study_runs.run_metrics

    def ulps(trace, windows, which):  # noqa: ANN001, ANN202 - a chunk's metrics, one value per run
        row = real(trace, windows, which)
        row["omega_max"] = np.where(trace.z[:, -1] > 1.99, np.nextafter(700.0, 800.0), 700.0)
        return row

    monkeypatch.setattr(study_runs, "run_metrics", ulps)
    out = tmp_path / "out"
    assert main(["sweep", str(_study(tmp_path, runs=6)), "--out", str(out)]) == 0
    assert (out / "report.png").stat().st_size > 10_000
    assert pq.read_table(out / "runs.parquet").num_rows == 6
    assert "report_error" not in json.loads((out / "summary.json").read_text())


def test_a_report_that_fails_keeps_the_runs_and_a_rerun_flies_none(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    def broken(*args: object) -> None:
        raise ValueError("the report broke")

    monkeypatch.setattr(report, "figure", broken)
    path, out = _study(tmp_path), tmp_path / "out"
    assert main(["sweep", str(path), "--out", str(out)]) == 0
    err = capsys.readouterr().err
    assert "report.png not drawn (ValueError: the report broke)" in err and "Traceback" not in err
    assert pq.read_table(out / "runs.parquet").column("run").to_pylist() == [0, 1, 2, 3]
    assert (out / "envelopes.parquet").exists() and not (out / "report.png").exists()
    summary = json.loads((out / "summary.json").read_text())
    assert summary["runs"] == 4 and summary["report_error"] == "ValueError: the report broke"
    chunks = _mtimes(out / "chunks")
    assert main(["sweep", str(path), "--out", str(out)]) == 0
    assert _mtimes(out / "chunks") == chunks  # nothing flown again
    assert json.loads((out / "summary.json").read_text())["flown_now"] == 0


# ---- 2: a study refused for a bad draw leaves nothing behind -------------------------------------------------------


@pytest.mark.parametrize("workers", ["1", "2"])
def test_a_study_refused_for_a_bad_draw_leaves_nothing_and_the_corrected_one_runs(
    workers: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """Seed 5, std 1 kg: run 75 draws a negative mass, after chunk 0 (runs 0-49) could be written."""
    out = tmp_path / "out"
    argv = ["sweep", str(_study(tmp_path, runs=100, std=1.0)), "--out", str(out), "--workers", workers]
    err = one_line_failure(capsys, argv, [out])
    assert "key 'vary': run 75 drew a frame that does not hold: body.mass" in err
    assert main(["sweep", str(_study(tmp_path, runs=4, std=0.05)), "--out", str(out), "--workers", workers]) == 0
    assert pq.read_table(out / "runs.parquet").num_rows == 4


def test_a_refused_study_keeps_a_folder_it_did_not_make(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "out"
    out.mkdir()
    assert main(["sweep", str(_study(tmp_path, runs=100, std=1.0)), "--out", str(out)]) == 2
    assert out.is_dir() and not list(out.iterdir())


# ---- 3: the distributions' edges --------------------------------------------------------------------------------


def test_truncnormal_far_from_its_mean_draws_the_truncated_normal(tmp_path: Path) -> None:
    """motor.R: mean 0.15 Ω (the file's), std 1 mΩ, on [0.16, 0.17]: 10 to 20 σ away, where 1 − Φ(10) is below
    double precision and the old inverse CDF put every draw at a bound. Each draw is checked against the
    inverse CDF in 50 digits (mpmath) at the run's own uniform number."""
    import mpmath

    mpmath.mp.dps = 50
    vary = '[[vary]]\nkey = "motor.R"\ndist = "truncnormal"\nstd = 0.001\nlow = 0.16\nhigh = 0.17\n'
    path = tmp_path / "tn.toml"
    (tmp_path / "short.toml").write_text(QUIET)
    path.write_text('scenario = "short.toml"\nruns = 40\nseed = 9\n' + vary)
    study = load_study(path)
    a, b = mpmath.ncdf(10), mpmath.ncdf(20)  # (low - mean) / std, (high - mean) / std
    drawn = []
    for run in range(40):
        u = np.random.default_rng(np.random.SeedSequence(9, spawn_key=(run,))).random(1)[0]
        z = mpmath.sqrt(2) * mpmath.erfinv(2 * (a + mpmath.mpf(float(u)) * (b - a)) - 1)
        expected = 0.15 + 0.001 * float(z)
        value = sampling.draw(study, run).values["motor.R"][0]
        assert value == pytest.approx(expected, rel=1e-9, abs=1e-12)
        drawn.append(value)
    assert 0.16 < min(drawn) and max(drawn) < 0.1605 and len(set(drawn)) == 40  # inside, near low, all different


def test_lognormal_whose_median_defaults_to_a_negative_value_is_refused(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """rotor[0].position is [-0.35, 0.35, 0.15]: median·exp(…) of -0.35 is negative, never a lognormal draw."""
    path = tmp_path / "ln.toml"
    path.write_text('runs = 3\nseed = 1\n[[vary]]\nkey = "rotor[0].position"\ndist = "lognormal"\nsigma = 0.1\n')
    out = tmp_path / "out"
    err = one_line_failure(capsys, ["sweep", str(path), "--out", str(out)], [out])
    assert "key 'vary[1].median'" in err and "rotor[0].position" in err and "-0.35" in err and str(path) in err
    # a positive median given in the file is drawn from as before
    path.write_text(path.read_text() + "median = [0.35, 0.35, 0.15]\n")
    study = load_study(path)
    assert all(x > 0 for x in sampling.draw(study, 0).values["rotor[0].position"])


def test_varying_the_turbulence_seed_is_refused(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Each run's own turbulence seed would silently replace the varied one."""
    (tmp_path / "short.toml").write_text(SHORT_SCENARIO)
    path = tmp_path / "seed.toml"
    path.write_text(
        'scenario = "short.toml"\nruns = 2\nseed = 1\n'
        '[[vary]]\nkey = "turbulence.seed"\ndist = "choice"\nvalues = [1, 2]\n'
    )
    out = tmp_path / "out"
    err = one_line_failure(capsys, ["sweep", str(path), "--out", str(out)], [out])
    assert "key 'vary[1].key'" in err and "own turbulence seed" in err and "vary the study's seed" in err


# ---- 4: the sweep's arguments ------------------------------------------------------------------------------------


@pytest.mark.parametrize("where", [[], ["--workers", "2"], ["--dask", "tcp://127.0.0.1:8786"]])
def test_dask_workers_without_dask_local_is_refused(
    where: list[str], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "out"
    argv = ["sweep", str(_study(tmp_path)), "--out", str(out), "--dask-workers", "3", *where]
    err = one_line_failure(capsys, argv, [out])
    assert "argument --dask-workers 3: key '--dask-workers': counts the workers of --dask local only" in err


@pytest.mark.parametrize("address", ["foo", "tcp://", "tcp://host:port", "bogus://x:1"])
def test_a_malformed_dask_address_is_refused(address: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    pytest.importorskip("dask.distributed")
    out = tmp_path / "out"
    err = one_line_failure(capsys, ["sweep", str(_study(tmp_path)), "--out", str(out), "--dask", address], [out])
    assert f"argument --dask {address}: key '--dask': not a scheduler address such as tcp://host:8786" in err


def test_a_scheduler_that_never_answers_is_refused_in_bounded_time(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    """A server that accepts the connection and says nothing: Client(timeout=...) alone waits for ever."""
    import socket
    import threading
    import time

    pytest.importorskip("dask.distributed")
    from quadsym.runtime.study import sweep

    monkeypatch.setattr(sweep, "DASK_TIMEOUT", 1.0, raising=False)
    server = socket.socket()
    server.bind(("127.0.0.1", 0))
    server.listen(4)
    accepted: list[socket.socket] = []
    threading.Thread(target=lambda: accepted.append(server.accept()[0]), daemon=True).start()
    out = tmp_path / "out"
    argv = ["sweep", str(_study(tmp_path)), "--out", str(out), "--dask", f"tcp://127.0.0.1:{server.getsockname()[1]}"]
    status: list[int] = []
    start = time.monotonic()
    caller = threading.Thread(target=lambda: status.append(main(argv)), daemon=True)
    caller.start()
    caller.join(20.0)
    try:
        assert not caller.is_alive() and status == [2]
        assert time.monotonic() - start < 10.0 and not out.exists()
        err = capsys.readouterr().err
        assert "key '--dask': no answer from a Dask scheduler there within 1 s" in err and err.count("\n") == 1
    finally:
        server.close()
        for conn in accepted:
            conn.close()


# ---- 5: what a resumed study says, and its progress -----------------------------------------------------------


def test_a_resumed_study_says_how_many_runs_it_flew(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    from quadsym.runtime.study import store

    monkeypatch.setattr(store, "CHUNK", 4)  # chunks of runs 0-3 and 4-5
    path, out = _study(tmp_path, runs=6), tmp_path / "out"
    assert main(["sweep", str(path), "--out", str(out)]) == 0
    assert "\n6 runs flown in " in capsys.readouterr().out
    (out / "chunks" / "runs_0000004.parquet").unlink()  # the second chunk
    assert main(["sweep", str(path), "--out", str(out)]) == 0
    assert "\n6 runs (2 flown, 4 read from disk) in " in capsys.readouterr().out
    assert main(["sweep", str(path), "--out", str(out)]) == 0
    assert "\n6 runs (0 flown, 6 read from disk) in " in capsys.readouterr().out
    summary = json.loads((out / "summary.json").read_text())
    assert (summary["flown_now"], summary["read_from_disk"]) == (0, 6)


class _Bar:
    def __init__(self, *args: object, **kwargs: object) -> None:
        self.updates: list[int] = []
        _Bar.last = self

    def update(self, n: int) -> None:
        self.updates.append(n)

    def close(self) -> None:
        pass


def test_the_progress_bar_moves_every_task_not_every_chunk(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """A chunk of 20 runs flies as tasks of 8, 8 and 4 (here tasks of 8: the batch kernel's block of lanes),
    written as one chunk."""
    from quadsym.runtime.study import sweep

    monkeypatch.setattr(sweep, "progress", _Bar)
    monkeypatch.setattr(sweep, "PIECE", 8)
    path, out = _study(tmp_path, runs=20), tmp_path / "out"
    assert main(["sweep", str(path), "--out", str(out)]) == 0
    assert _Bar.last.updates == [0, 8, 8, 4]
    assert pq.read_table(out / "chunks" / "runs_0000000.parquet").column("run").to_pylist() == list(range(20))
    assert np.load(out / "chunks" / "runs_0000000.npy").shape[0] == 20
    assert main(["sweep", str(path), "--out", str(out), "--workers", "2"]) == 0  # resumed: all read at once
    assert _Bar.last.updates == [20]


def test_a_chunk_is_whole_tasks() -> None:
    """Every task but a study's last fills whole blocks of the kernel's lanes, and a chunk is whole tasks."""
    from quadsym.runtime.study import store, sweep

    assert store.CHUNK % sweep.PIECE == 0 and sweep.PIECE % 8 == 0


# ---- 6: resuming: a chunk whose data were damaged, a `chunks` that is a file ------------------------------------


@pytest.mark.parametrize("name", ["runs_0000000.parquet", "runs_0000000.npy", "run_0000001.parquet"])
def test_resume_flies_again_a_chunk_whose_data_were_damaged(name: str, tmp_path: Path) -> None:
    """One byte of the data (not the Parquet footer or the .npy header) changed: the sha256 recorded when the
    chunk was written no longer matches, so the chunk is flown again and the results are the first ones."""
    path, out = _study(tmp_path, runs=4, extra="[keep]\nruns = [1]\n"), tmp_path / "out"
    assert main(["sweep", str(path), "--out", str(out)]) == 0
    first = {f: (out / f).read_bytes() for f in ("runs.parquet", "envelopes.parquet")}
    damaged = out / ("trajectories" if name.startswith("run_") else "chunks") / name
    data = bytearray(damaged.read_bytes())
    k = 200 if name.endswith(".npy") else len(data) // 3  # past the .npy header; the table's data pages
    data[k] ^= 0x5A
    damaged.write_bytes(bytes(data))
    assert main(["sweep", str(path), "--out", str(out)]) == 0
    assert json.loads((out / "summary.json").read_text())["flown_now"] == 4  # flown again
    assert damaged.read_bytes() != bytes(data)
    assert {f: (out / f).read_bytes() for f in first} == first


@pytest.mark.parametrize("sub", ["chunks", "trajectories"])
def test_resume_into_a_folder_whose_chunks_is_a_file_is_refused(
    sub: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path, out = _study(tmp_path), tmp_path / "out"
    assert main(["sweep", str(path), "--out", str(out)]) == 0
    capsys.readouterr()
    import shutil

    shutil.rmtree(out / sub, ignore_errors=True)
    (out / sub).write_text("not a folder")
    before = _mtimes(out)
    err = one_line_failure(capsys, ["sweep", str(path), "--out", str(out)], [])
    assert f"key '--out': {out / sub} is a file, not a folder" in err
    assert _mtimes(out) == before
