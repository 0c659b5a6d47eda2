"""Studies: the batch kernel against the single-flight loop, the seeding rule, the metrics against hand-made
traces and Table 2, resuming, one worker against two and against a Dask LocalCluster, and bad study files."""

from __future__ import annotations

import dataclasses
import json
import re
from pathlib import Path

import numpy as np
import pyarrow.parquet as pq
import pytest

from quadsym.runtime.cli import main
from quadsym.runtime.flight import loop
from quadsym.runtime.flight.plan import plan
from quadsym.runtime.flight.results import euler_angles
from quadsym.runtime.flight.simulate import simulate
from quadsym.runtime.spec.frame import FRAMES
from quadsym.runtime.spec.scenario import load_scenario, with_law
from quadsym.runtime.spec.study import load_study
from quadsym.runtime.study import metrics, sampling
from quadsym.runtime.study.runs import fly
from quadsym.runtime.study.sweep import run_study
from quadsym.runtime.vehicle.controller import Controller
from quadsym.runtime.vehicle.library import Library
from quadsym.runtime.vehicle.vehicle import Vehicle
from quadsym.runtime.verify import table2

SHORT_SCENARIO = """
name = "short"
duration = 12.0
sample = 0.01
[initial]
on_ground = true
[[command]]
t = 0.0
altitude = 2.0
[[command]]
t = 6.0
roll = 10.0
[limits]
altitude_max = 50.0
roll_max = 45.0
pitch_max = 45.0
yaw_rate_max = 90.0
[integration]
controller_rate = 1000.0
substeps = 1
method = "rk3"
[controller]
gains = "auto"
[turbulence]
seed = 3
intensity = "light"
"""

STUDY = """
name = "small"
frame = "paper"
scenario = "short.toml"
runs = {runs}
seed = 11

[[vary]]
key = "body.mass"
dist = "normal"
std = 0.1

[[vary]]
key = "motor.R"
dist = "uniform"
low = 0.14
high = 0.16

[metrics]
windows = [[7.0, 12.0]]

[keep]
runs = [1]
"""


@pytest.fixture
def study_file(tmp_path: Path) -> Path:
    (tmp_path / "short.toml").write_text(SHORT_SCENARIO)
    path = tmp_path / "small.toml"
    path.write_text(STUDY.format(runs=60))
    return path


# ---- the batch kernel ------------------------------------------------------------------------------------------


def _batch(vehicle: Vehicle, library, ps: np.ndarray, p_plan) -> tuple[np.ndarray, np.ndarray]:
    n = len(ps)
    xs, _, status = loop.compiled_batch(
        vehicle, p_plan, np.tile(p_plan.x0, (n, 1)), np.tile(p_plan.winds, (n, 1, 1)), ps, library
    )
    return xs, status


@pytest.mark.parametrize(
    ("method", "name", "law_name"),
    [("rk4", "paper", "paper"), ("rk3", "paper", "paper"), ("rk2", "paper", "paper"), ("rk3", "position_step", "lqr")],
)
def test_batch_kernel_flies_each_run_as_the_single_loop(method: str, name: str, law_name: str) -> None:
    """11 runs (one full block of 8 and a short one), each its own mass: the lanes printed from CasADi's
    algorithm give simulate's states exactly in the portable build (no fused multiply-add, whose placement the
    compiler chooses apart for the scalar and the lane code), and to round-off with SIMD and libmvec. lqr across
    position_step's commands and its yaw step at 6 s: the stage of the references is rerun as they change."""
    host = Vehicle.load()
    vehicle = dataclasses.replace(host, library=Library(host.library.folder, host.manifest, host=False))
    scenario = dataclasses.replace(with_law(load_scenario(name), law_name), duration=6.5, method=method, substeps=1)
    p_plan = plan(vehicle, scenario)
    law = p_plan.controller  # the law's loops: simulate and simulate_batch are its C, built portably here
    portable = Library(law.library.folder, law.manifest, host=False)
    p_plan = dataclasses.replace(p_plan, controller=Controller(law.law, portable))
    ps = np.tile(vehicle.p, (11, 1))
    ps[:, vehicle.group("p").index("m")] *= np.linspace(0.9, 1.1, 11)
    single = []
    for p in ps:
        xs = np.zeros((p_plan.n_samples + 1, vehicle.manifest.size("x")))
        us = np.zeros((p_plan.n_samples + 1, vehicle.manifest.size("u")))
        assert (
            loop._simulate(vehicle, p_plan, p_plan.x0, p_plan.xc0.copy(), 0, p_plan.n_periods, p_plan.stride, p, xs, us)
            == 0
        )
        single.append(xs)
    plain, status = _batch(vehicle, portable, ps, p_plan)
    assert not status.any()
    np.testing.assert_array_equal(plain, np.array(single))
    for build in (law.library, law.batch):
        vector, status = _batch(host, build, ps, p_plan)
        assert not status.any()
        assert np.abs(vector - plain).max() <= 1e-9 * np.abs(plain).max()
    assert np.ptp(plain[:, -1, vehicle.states.index("z")]) > 1e-3  # the masses do fly differently


def test_the_single_precision_batch_flies_the_paper_scenario_to_its_stated_error() -> None:
    """The law's C in float (generated into the cache on first use): the whole 20 s paper flight within 0.01° of a
    fine reference (docs/studies.md states 3e-3°), where the double batch is within 1e-5°; float32 in the C, float64
    back, and not the double numbers (it is another build)."""
    vehicle = Vehicle.load()
    scenario = dataclasses.replace(load_scenario("paper"), method="rk3", substeps=1)
    p_plan = plan(vehicle, scenario)
    fine = simulate(vehicle, dataclasses.replace(load_scenario("paper"), method="rk4", substeps=50))
    single = p_plan.controller.batch_in("float")
    assert single.real == "float" and single.dtype == np.float32 and single.path != p_plan.controller.batch.path
    errors = {}
    for name, library in (("float", single), ("double", p_plan.controller.batch)):
        xs, _, status = loop.compiled_batch(vehicle, p_plan, p_plan.x0[None], p_plan.winds[None], vehicle.p[None],
                                            library)  # fmt: skip
        assert xs.dtype == np.float64 and not status.any()
        errors[name] = float(np.degrees(np.abs(euler_angles(vehicle, xs[0]) - fine.angles)).max())
    assert errors["double"] < 1e-5 and 1e-5 < errors["float"] < 0.01


def test_the_mixed_precision_batch_flies_within_1e_5_degrees() -> None:
    """The law's C with its batch lanes' dynamics and controller in float and the state in double (cached on first
    use): the whole 20 s paper flight within 1e-5° of a fine reference (measured 6.1e-6°; float 3.2e-3°), not the
    double numbers (it is another build, double in its arrays), and its C declares float lanes beside double ones."""
    vehicle = Vehicle.load()
    scenario = dataclasses.replace(load_scenario("paper"), method="rk3", substeps=1)
    p_plan = plan(vehicle, scenario)
    fine = simulate(vehicle, dataclasses.replace(load_scenario("paper"), method="rk4", substeps=50))
    mixed = p_plan.controller.batch_in("mixed")
    assert mixed.real == "double" and mixed.manifest.c["batch_real"] == "float"
    source = (mixed.folder / mixed.manifest.c["source"]).read_text()
    prefix = mixed.manifest.prefix
    assert f"static void {prefix}_dynamics_lanes(const double *restrict in0, const float *restrict in1" in source
    assert f"static void {prefix}_ground_lanes(const double *restrict in0, double *restrict out0)" in source
    errors, flights = {}, {}
    for name, library in (("mixed", mixed), ("double", p_plan.controller.batch)):
        xs, _, status = loop.compiled_batch(vehicle, p_plan, p_plan.x0[None], p_plan.winds[None], vehicle.p[None],
                                            library)  # fmt: skip
        assert xs.dtype == np.float64 and not status.any()
        flights[name] = xs[0]
        errors[name] = float(np.degrees(np.abs(euler_angles(vehicle, xs[0]) - fine.angles)).max())
    assert errors["double"] < 2e-6 < errors["mixed"] < 1e-5, errors
    assert not np.array_equal(flights["mixed"], flights["double"])


def test_a_study_in_mixed_precision_is_its_own_study(study_file: Path, tmp_path: Path) -> None:
    """`precision = "mixed"`: its own digest, the summary says so, Table 2's metrics within 1e-4° of the double
    study's (float's within 0.01°)."""
    double, mixed = tmp_path / "double", tmp_path / "mixed"
    assert main(["sweep", str(study_file), "--out", str(double)]) == 0
    assert main(["sweep", str(study_file), "--out", str(mixed), "--precision", "mixed"]) == 0
    summary = json.loads((mixed / "summary.json").read_text())
    assert summary["precision"] == "mixed" and summary["digest"] != load_study(study_file).digest
    a, b = pq.read_table(double / "runs.parquet"), pq.read_table(mixed / "runs.parquet")
    columns = [c for c in a.column_names if c.endswith("_max_error_7_12")]
    assert columns
    for c in columns:
        difference = np.abs(a.column(c).to_numpy() - b.column(c).to_numpy()).max()
        assert 0 < difference < 1e-4, (c, difference)


def test_a_study_in_single_precision_is_another_study_with_the_same_metrics(study_file: Path, tmp_path: Path) -> None:
    """`precision = "float"` (or --precision float): its own digest (a resume never mixes the two), the summary
    says so, Table 2's metrics within 0.01° of the double study's; a precision that is neither is refused."""
    double, single = tmp_path / "double", tmp_path / "single"
    assert main(["sweep", str(study_file), "--out", str(double)]) == 0
    assert main(["sweep", str(study_file), "--out", str(single), "--precision", "float"]) == 0
    summary = json.loads((single / "summary.json").read_text())
    assert summary["precision"] == "float"
    assert json.loads((double / "summary.json").read_text())["precision"] == "double"
    floated = tmp_path / "floated.toml"
    floated.write_text(study_file.read_text().replace("seed = 11", 'seed = 11\nprecision = "float"'))
    assert load_study(floated).digest == summary["digest"] != load_study(study_file).digest
    a, b = pq.read_table(double / "runs.parquet"), pq.read_table(single / "runs.parquet")
    columns = [c for c in a.column_names if c.endswith("_max_error_7_12")]
    assert columns
    for c in columns:
        assert np.abs(a.column(c).to_numpy() - b.column(c).to_numpy()).max() < 0.01
    floated.write_text(study_file.read_text().replace("seed = 11", 'seed = 11\nprecision = "half"'))
    assert main(["sweep", str(floated), "--out", str(tmp_path / "half")]) == 2
    assert not (tmp_path / "half").exists()


def test_single_precision_refuses_flights_whose_failing_period_a_float_cannot_hold(
    study_file: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """2²⁴ periods and more (4.7 h at 1 kHz): the period a run became non-finite would come back rounded."""
    short = tmp_path / "short.toml"
    short.write_text(short.read_text().replace("duration = 12.0", "duration = 17000.0").replace("0.01", "0.1"))
    capsys.readouterr()
    assert main(["sweep", str(study_file), "--out", str(tmp_path / "long"), "--precision", "float"]) == 2
    err = capsys.readouterr().err
    assert "precision" in err and "16,777,216" in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "long").exists()


def test_one_shared_wind_series_flies_as_that_series_given_to_every_run() -> None:
    """ds with one series (n_winds = 1) against the same series copied for each run; any other count is refused
    by the bindings' caller and, called directly, by the C (-1). The hummingbird: its drag lets the wind act."""
    vehicle = Vehicle.load(FRAMES / "hummingbird.toml")
    p_plan = plan(vehicle, dataclasses.replace(load_scenario("gust"), duration=2.0))  # mean, gust, turbulence
    ps = np.tile(vehicle.p, (3, 1))
    ps[:, vehicle.group("p").index("m")] *= [0.95, 1.0, 1.05]
    x0s = np.tile(p_plan.x0, (3, 1))
    shared, _, status = loop.compiled_batch(vehicle, p_plan, x0s, p_plan.winds[None], ps)
    copied, _, _ = loop.compiled_batch(vehicle, p_plan, x0s, np.tile(p_plan.winds, (3, 1, 1)), ps)
    assert not status.any()
    np.testing.assert_array_equal(shared, copied)
    calm, _, _ = loop.compiled_batch(vehicle, p_plan, x0s, np.zeros((1, *p_plan.winds.shape)), ps)
    assert np.abs(calm - shared).max() > 1e-3  # the wind does reach the runs
    with pytest.raises(ValueError, match="2 wind series for 3 runs"):
        loop.compiled_batch(vehicle, p_plan, x0s, np.tile(p_plan.winds, (2, 1, 1)), ps)
    m, n = vehicle.manifest, p_plan.n_periods
    out = [np.zeros(3 * (p_plan.n_samples + 1) * m.size(g)) for g in ("x", "u")]
    code = p_plan.controller.batch["simulate_batch"](
        3, x0s, np.tile(p_plan.xc0, (3, 1)), p_plan.refs, 2, np.tile(p_plan.winds, (2, 1, 1)), n, p_plan.substeps,
        p_plan.method, p_plan.stride, p_plan.period, ps, ps, np.tile(p_plan.k, (3, 1)), 1, *out, np.zeros(3),
    )  # fmt: skip
    assert code == -1


def test_batch_kernel_marks_a_non_finite_run_and_flies_the_others() -> None:
    vehicle = Vehicle.load()
    scenario = dataclasses.replace(load_scenario("paper"), duration=2.0, substeps=1)
    p_plan = plan(vehicle, scenario)
    ps = np.tile(vehicle.p, (3, 1))
    ps[1, vehicle.group("p").index("L")] = 1e-9  # L/R of 7 ns: RK at 1 ms blows up
    xs, status = _batch(vehicle, p_plan.controller.batch, ps, p_plan)
    assert status[0] == status[2] == 0 and status[1] > 0
    assert np.isfinite(xs[[0, 2]]).all()


# ---- seeding and sampling ----------------------------------------------------------------------------------------


def test_each_run_draws_from_its_own_spawned_child(study_file: Path) -> None:
    study = load_study(study_file)
    children = np.random.SeedSequence(study.seed).spawn(5)
    for run in (0, 4):
        rng = np.random.default_rng(children[run])
        mass = rng.normal(study.frame.value("body.mass"), 0.1, 1)[0]
        resistance = rng.uniform(0.14, 0.16, 1)[0]
        seed = int(rng.integers(0, 2**63 - 1))
        d = sampling.draw(study, run)
        assert d.values["body.mass"] == (mass,) and d.values["motor.R"] == (resistance,) and d.turbulence_seed == seed


def test_a_chunk_draws_what_its_runs_draw_alone(study_file: Path) -> None:
    """draws(runs) maps every truncated normal of a chunk in one scipy call: each run's numbers are still exactly
    those it draws alone, and a truncated normal is scipy's inverse CDF of that run's own uniform number."""
    from scipy.stats import truncnorm

    text = study_file.read_text() + '[[vary]]\nkey = "motor.k_t"\ndist = "truncnormal"\nstd = 2e-4\n'
    study_file.write_text(text + "low = 0.0098\nhigh = 0.0102\n")
    study = load_study(study_file)
    runs = [0, 3, 7, 8, 41]
    chunk = sampling.draws(study, runs)
    for d in chunk:
        alone = sampling.draw(study, d.run)
        assert d.values == alone.values and d.turbulence_seed == alone.turbulence_seed
        rng = np.random.default_rng(np.random.SeedSequence(study.seed, spawn_key=(d.run,)))
        rng.normal(size=1), rng.uniform(size=1)  # body.mass, motor.R
        mean = study.frame.value("motor.k_t")
        a, b = (0.0098 - mean) / 2e-4, (0.0102 - mean) / 2e-4
        expected = truncnorm.ppf(rng.random(1)[0], a, b, loc=mean, scale=2e-4)
        assert d.values["motor.k_t"][0] == pytest.approx(expected, rel=1e-14)
    assert len({d.values["motor.k_t"] for d in chunk}) == len(runs)


def test_a_grid_sweeps_every_point_runs_times(tmp_path: Path) -> None:
    (tmp_path / "short.toml").write_text(SHORT_SCENARIO)
    path = tmp_path / "grid.toml"
    path.write_text(
        'scenario = "short.toml"\nruns = 2\nseed = 1\n'
        '[[vary]]\nkey = "body.mass"\ndist = "grid"\nvalues = [2.0, 2.4, 2.8]\n'
        '[[vary]]\nkey = "wind.mean"\ndist = "grid"\nvalues = [[0.0, 0.0, 0.0], [3.0, 0.0, 0.0]]\n'
    )
    (tmp_path / "short.toml").write_text(SHORT_SCENARIO + "[wind]\nmean = [0.0, 0.0, 0.0]\n")
    study = load_study(path)
    assert study.total_runs == 12
    points = [
        (sampling.draw(study, r).values["body.mass"], sampling.draw(study, r).values["wind.mean"]) for r in range(12)
    ]
    assert len(set(points)) == 6 and all(points.count(p) == 2 for p in points)
    winds = {run: fly(study, [run]).rows[0]["wind_mean_0"] for run in (0, 2)}
    assert winds == {0: 0.0, 2: 3.0}


# ---- metrics -------------------------------------------------------------------------------------------------------


def _trace(t: np.ndarray, z: np.ndarray, roll: np.ndarray) -> metrics.Trace:
    zeros = np.zeros_like(t)
    angles = np.column_stack([zeros, roll, zeros])
    return metrics.Trace(t, angles, zeros[:, None].repeat(3, 1), z, np.full_like(t, 2.0), np.ones((len(t), 4)),
                         np.full((len(t), 4), 0.5), None, None)  # fmt: skip


def test_crash_and_altitude_metrics_of_hand_made_traces() -> None:
    t = np.linspace(0.0, 10.0, 1001)
    z = np.where(t < 5.0, 2.0 * np.minimum(t, 1.0), 0.0)  # up to 2 m, back on the ground at 5 s
    tr = _trace(t, z, np.zeros_like(t))
    assert metrics.crash(tr) == {"crashed": 1.0, "crash_time": 5.0}
    out = metrics.altitude(tr, (2.0, 4.0))
    assert out["altitude_min_2_4"] == 2.0 and out["altitude_rms_error_2_4"] == 0.0
    tilted = _trace(t, np.full_like(t, 2.0), np.where(t >= 3.0, 95.0, 0.0))
    assert metrics.crash(tilted)["crash_time"] == 3.0
    assert metrics.crash(_trace(t, np.zeros_like(t), np.zeros_like(t)))["crashed"] == 0.0  # never took off


def test_the_metrics_of_a_chunk_are_each_runs_own() -> None:
    """run_metrics over runs × samples (one call for a chunk) gives each run what it gives that run alone: runs
    that settle, overshoot, never settle, saturate, crash on the ground or tilt over, side by side."""
    rng = np.random.default_rng(5)
    t = np.linspace(0.0, 10.0, 1001)
    commands = np.column_stack([np.where(t >= 2.0, 30.0, 0.0), np.where(t >= 6.0, 10.0, 0.0), np.zeros_like(t)])
    z_cmd = np.where(t >= 1.0, 2.0, 0.0)
    singles = []
    for k in range(6):
        lag = 0.2 + 0.3 * k
        angles = commands * (1 - np.exp(-np.maximum(t - 2.0, 0) / lag))[:, None] + rng.normal(0, 0.05, (len(t), 3))
        z = z_cmd * (1 - np.exp(-t / lag)) * (1 + 0.1 * np.sin(k * t))
        if k == 4:
            z = np.where(t > 7.0, 0.0, z)  # back on the ground
        if k == 5:
            angles[t > 8.0, 1] = 120.0  # rolled over
        u = np.clip(0.5 + rng.normal(0, 0.3, (len(t), 4)), 0, 1)
        omega = 500 + 100 * rng.random((len(t), 4))
        singles.append(metrics.Trace(t, angles, commands, z, z_cmd, omega, u, None, None))
    stack = lambda name: np.stack([getattr(s, name) for s in singles])  # noqa: E731
    chunk = metrics.Trace(t, stack("angles"), commands, stack("z"), z_cmd, stack("omega"), stack("u"), None, None)
    chosen = ("table2", "altitude", "settling", "rotors", "battery", "crash")
    together = metrics.run_metrics(chunk, ((2.0, 6.0), (6.0, 10.0)), chosen)
    for k, single in enumerate(singles):
        alone = metrics.run_metrics(single, ((2.0, 6.0), (6.0, 10.0)), chosen)
        assert alone.keys() == together.keys()
        for name, value in alone.items():
            assert value == together[name][k] or (np.isnan(value) and np.isnan(together[name][k])), (k, name)
    assert together["crashed"].tolist() == [0, 0, 0, 0, 1, 1] and together["crash_time"][4] == pytest.approx(7.01)
    assert np.isfinite(together["yaw_settling_time"]).sum() >= 3  # some settle, and not all the same


def test_study_table2_matches_verify_table2_of_the_same_flight(tmp_path: Path) -> None:
    """One undispersed run: the study's Table 2 numbers are verify's for the flight that simulate gives."""
    (tmp_path / "short.toml").write_text(SHORT_SCENARIO.replace('[turbulence]\nseed = 3\nintensity = "light"\n', ""))
    path = tmp_path / "one.toml"
    path.write_text('scenario = "short.toml"\nruns = 1\nseed = 0\n[metrics]\nwindows = [[6.0, 10.0]]\n')
    study = load_study(path)
    row = fly(study, [0]).rows[0]
    flight = simulate(Vehicle.load(), study.scenario)
    expected = table2(flight, flight, (6.0, 10.0))
    for angle in ("yaw", "roll", "pitch"):
        for kind in ("deviation", "max_error"):
            assert row[f"{angle}_{kind}_6_10"] == pytest.approx(expected[angle]["analytical"][kind], abs=1e-9)
    assert row["roll_settling_time"] > 0 and row["crashed"] == 0.0


# ---- the sweep -----------------------------------------------------------------------------------------------------


def _files(folder: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in [folder / "runs.parquet", folder / "envelopes.parquet"]}


@pytest.mark.slow
def test_sweep_is_the_same_on_one_worker_two_and_resumed(
    study_file: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from quadsym.runtime.study import store

    monkeypatch.setattr(store, "CHUNK", 32)  # two chunks of the 60 runs (the workers fly what this process lists)
    one, two = tmp_path / "one", tmp_path / "two"
    assert main(["sweep", str(study_file), "--out", str(one)]) == 0
    assert main(["sweep", str(study_file), "--out", str(two), "--workers", "2"]) == 0
    assert _files(one) == _files(two)
    runs = pq.read_table(one / "runs.parquet")
    assert runs.num_rows == 60 and runs.column("run").to_pylist() == list(range(60))
    assert (one / "trajectories" / "run_0000001.parquet").exists() and (one / "report.png").stat().st_size > 10_000
    # a lost chunk is flown again, the others are kept as they are
    chunks = sorted((one / "chunks").glob("*.parquet"))
    kept = chunks[0].stat().st_mtime_ns
    chunks[1].unlink()
    assert main(["sweep", str(study_file), "--out", str(one)]) == 0
    assert chunks[0].stat().st_mtime_ns == kept and chunks[1].exists()
    assert _files(one) == _files(two)


@pytest.mark.slow
def test_sweep_on_a_dask_local_cluster_matches_the_local_result(study_file: Path, tmp_path: Path) -> None:
    pytest.importorskip("dask.distributed")
    local, dask = tmp_path / "local", tmp_path / "dask"
    study = load_study(study_file)
    run_study(study, local)
    assert main(["sweep", str(study_file), "--out", str(dask), "--dask", "local", "--dask-workers", "2"]) == 0
    assert _files(local) == _files(dask)


@pytest.fixture
def malloc_environ(monkeypatch: pytest.MonkeyPatch) -> None:
    """Dask and glibc at hand, and MALLOC's variables absent from this process for the test and restored
    after it: a nanny writes its workers' variables into its own process's environment, where they would then
    override the configuration of every later cluster started here."""
    pytest.importorskip("dask.distributed")
    from quadsym.runtime.memory import MALLOC, on_glibc

    if not on_glibc():
        pytest.skip("the settings are glibc's malloc tunables")
    for name in MALLOC:
        monkeypatch.setenv(name, "0")  # recorded as it was, then cleared
        monkeypatch.delenv(name)


def test_the_local_clusters_workers_keep_their_freed_memory(malloc_environ: None) -> None:
    """Dask's nanny gives its workers MALLOC_TRIM_THRESHOLD_ = 65536, and each task's arrays of a few MB are then
    fresh pages every time; quadsym's local cluster sets MALLOC's instead. Counted in a worker's own task
    thread: a 1 MB array made and dropped 100 times faults its 256 pages in once, not each time (arrays of 2 MB
    and more mostly come as the kernel's huge pages, a few faults each, so a smaller one tells the two apart)."""
    from quadsym.runtime.memory import MALLOC
    from quadsym.runtime.study.sweep import executor_for

    def probe() -> tuple[dict[str, str | None], int]:
        import resource

        import numpy

        from quadsym.runtime.memory import environment_thresholds

        before = resource.getrusage(resource.RUSAGE_THREAD).ru_minflt
        for _ in range(100):
            numpy.ones(2**17)  # 1 MB, written through
        return environment_thresholds(), resource.getrusage(resource.RUSAGE_THREAD).ru_minflt - before

    with executor_for(1, "local") as executor:
        environ, faults = executor.submit(probe).result()
    assert environ == {name: str(value) for name, value in MALLOC.items()}
    assert faults < 10 * 256, faults  # with Dask's own setting 25,700 (measured)


def test_a_cluster_whose_workers_keep_dasks_malloc_setting_is_noted(
    malloc_environ: None, monkeypatch: pytest.MonkeyPatch
) -> None:
    """--dask ADDRESS: a cluster started with Dask's own setting gets a one-line note naming the docs; one started
    as docs/studies.md says (here: as --dask local starts it) none."""
    import warnings

    from dask.distributed import LocalCluster

    from quadsym.runtime.memory import MALLOC
    from quadsym.runtime.study.sweep import executor_for, local_cluster

    with LocalCluster(n_workers=1, threads_per_worker=1, dashboard_address=None) as plain:
        with pytest.warns(UserWarning, match=r"1 of the cluster's 1 workers keep less freed memory .* docs/studies.md"):
            with executor_for(1, plain.scheduler_address):
                pass
    for name in MALLOC:
        monkeypatch.delenv(name, raising=False)  # the plain cluster's nanny set Dask's value here
    with local_cluster(1) as kept, warnings.catch_warnings():
        warnings.simplefilter("error")
        with executor_for(1, kept.scheduler_address):
            pass


# ---- bad input --------------------------------------------------------------------------------------------------


BAD = {
    "unknown key": ("colour = 1\n", "colour"),
    "key names nothing": ('[[vary]]\nkey = "body.weight"\ndist = "normal"\nstd = 1.0\n', "vary[1].key"),
    "key not numeric": ('[[vary]]\nkey = "inertia.reference"\ndist = "normal"\nstd = 1.0\n', "vary[1].key"),
    "structural key": ('[[vary]]\nkey = "rotor[0].spin"\ndist = "choice"\nvalues = [1, -1]\n', "vary[1].key"),
    "negative std": ('[[vary]]\nkey = "body.mass"\ndist = "normal"\nstd = -0.1\n', "vary[1].std"),
    "low above high": ('[[vary]]\nkey = "body.mass"\ndist = "uniform"\nlow = 3.0\nhigh = 2.0\n', "vary[1].low"),
    "unknown dist": ('[[vary]]\nkey = "body.mass"\ndist = "cauchy"\n', "vary[1].dist"),
    "missing number": ('[[vary]]\nkey = "body.mass"\ndist = "uniform"\nlow = 1.0\n', "vary[1].high"),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_study_exits_2_naming_the_key_and_writes_nothing(
    case: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    text, key = BAD[case]
    path = tmp_path / "bad.toml"
    path.write_text("runs = 3\nseed = 1\n" + text)
    out = tmp_path / "out"
    assert main(["sweep", str(path), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err and f"'{key}'" in err and str(path) in err
    assert not out.exists()


@pytest.mark.parametrize("runs", ["0", "2000000", "1.5"])
def test_runs_out_of_bounds(runs: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "bad.toml"
    path.write_text(f"runs = {runs}\nseed = 1\n")
    assert main(["sweep", str(path), "--out", str(tmp_path / "out")]) == 2
    assert "'runs'" in capsys.readouterr().err


def test_broken_frame_is_reported_before_any_run(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    frame = tmp_path / "broken.toml"
    frame.write_text(
        (Path(__file__).parent.parent / "frames" / "paper.toml").read_text().replace("mass = 2.4", "mass = -2.4")
    )
    path = tmp_path / "bad.toml"
    path.write_text('frame = "broken.toml"\nruns = 3\nseed = 1\n')
    assert main(["sweep", str(path), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert "'frame'" in err and "broken.toml" in err and "body.mass" in err
    assert not (tmp_path / "out").exists()


def test_results_of_another_study_are_refused(
    study_file: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "out"
    small = study_file.read_text().replace("runs = 60", "runs = 4")
    study_file.write_text(small)
    assert main(["sweep", str(study_file), "--out", str(out)]) == 0
    before = {p: p.stat().st_mtime_ns for p in out.rglob("*") if p.is_file()}
    study_file.write_text(small.replace("seed = 11", "seed = 12"))
    assert main(["sweep", str(study_file), "--out", str(out)]) == 2
    assert "different study" in capsys.readouterr().err
    assert before == {p: p.stat().st_mtime_ns for p in out.rglob("*") if p.is_file()}


@pytest.mark.slow
def test_ctrl_c_keeps_the_chunks_written_and_a_rerun_finishes(study_file: Path, tmp_path: Path) -> None:
    import signal
    import subprocess
    import sys
    import time

    from quadsym.runtime.study.store import CHUNK

    study_file.write_text(study_file.read_text().replace("runs = 60", "runs = 600"))  # 10 chunks: time to stop it
    out = tmp_path / "out"
    cmd = [Path(sys.executable).with_name("quadsym"), "sweep", str(study_file), "--out", str(out)]
    run = subprocess.Popen(
        cmd, stderr=subprocess.PIPE, text=True, preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL)
    )
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline and len(list((out / "chunks").glob("*.parquet"))) < 2:
        time.sleep(0.05)
    run.send_signal(signal.SIGINT)
    _, err = run.communicate(timeout=60)
    assert run.returncode == 130 and "Traceback" not in err
    # a chunk is done once its sha256 record is written, after its files: one whose record the signal
    # preceded is flown again, so only the recorded ones must be kept
    recorded = [p for p in (out / "chunks").glob("*.parquet") if p.with_suffix(".sha256.json").exists()]
    written = {p: p.stat().st_mtime_ns for p in recorded}
    assert 1 <= len(written) < 10 and not list(out.rglob("*.part")) and not (out / "runs.parquet").exists()
    assert all(pq.read_metadata(p).num_rows == CHUNK for p in written)
    assert main(["sweep", str(study_file), "--out", str(out)]) == 0
    assert {p: p.stat().st_mtime_ns for p in written} == written  # kept, not flown again
    assert pq.read_table(out / "runs.parquet").column("run").to_pylist() == list(range(600))


def test_a_run_is_the_flight_its_recorded_inputs_give(study_file: Path, tmp_path: Path) -> None:
    """Run 7's row: its mass, resistance and turbulence seed, put into the frame and scenario files by hand and
    flown by simulate, give its Table 2 numbers."""
    import tomllib

    from quadsym.runtime.spec.frame import parse_frame
    from quadsym.runtime.spec.scenario import parse_scenario

    study = load_study(study_file)
    row = fly(study, [7]).rows[0]
    frame_data = tomllib.loads((Path(__file__).parent.parent / "frames" / "paper.toml").read_text())
    frame_data["body"]["mass"], frame_data["motor"]["R"] = row["body_mass"], row["motor_R"]
    scenario_data = tomllib.loads(SHORT_SCENARIO)
    scenario_data["turbulence"]["seed"] = row["turbulence_seed"]
    vehicle = Vehicle.load(parse_frame(frame_data, "by hand"))
    nominal = Vehicle.load()  # the controller keeps the nominal vehicle's numbers
    p_plan = plan(nominal, parse_scenario(scenario_data, "by hand"))
    xs = np.zeros((p_plan.n_samples + 1, nominal.manifest.size("x")))
    us = np.zeros((p_plan.n_samples + 1, nominal.manifest.size("u")))
    stride = p_plan.stride
    assert (
        loop._simulate(nominal, p_plan, p_plan.x0, p_plan.xc0.copy(), 0, p_plan.n_periods, stride, vehicle.p, xs, us)
        == 0
    )
    euler = np.degrees(np.unwrap(np.array([nominal.library.call("attitude", x)[0] for x in xs]), axis=0))
    roll_error = np.abs(euler[:, 0] - 10.0)[p_plan.times >= 12.0 - 1e-9]
    assert isinstance(row["turbulence_seed"], int)
    assert row["roll_deviation_7_12"] == pytest.approx(float(roll_error[0]), abs=1e-9)


@pytest.mark.parametrize(
    "argument", [["--workers", "0"], ["--workers", "-3"], ["--dask", "local", "--dask-workers", "0"]]
)
def test_worker_counts_out_of_bounds(
    argument: list[str], study_file: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "out"
    assert main(["sweep", str(study_file), "--out", str(out), *argument]) == 2
    err = capsys.readouterr().err
    assert f"'{argument[-2]}'" in err and "must lie in [1, 1024]" in err
    assert not out.exists()


def test_sweep_html_replays_the_kept_runs_as_a_fan(tmp_path: Path) -> None:
    """--html: the first kept run as the vehicle, the other kept runs beside it, each its own trajectory's rows."""
    from quadsym.runtime.replay.html import FPS
    from quadsym.runtime.replay.results import kept_rows

    (tmp_path / "short.toml").write_text(SHORT_SCENARIO)
    path = tmp_path / "fan.toml"
    path.write_text(STUDY.format(runs=6).replace("runs = [1]", "runs = [1, 3, 4]"))
    out, page = tmp_path / "out", tmp_path / "fan.html"
    assert main(["sweep", str(path), "--out", str(out), "--html", str(page)]) == 0
    text = page.read_text(encoding="utf-8")
    data = json.loads(re.search(r'id="flight-data">(.*?)</script>', text, re.S)[1])
    assert data["label"] == "run 1" and [o["label"] for o in data["others"]] == ["run 3", "run 4"]
    trajectory = pq.read_table(out / "trajectories" / "run_0000004.parquet")
    t, z = (trajectory.column(c).to_numpy() for c in ("t", "z"))
    np.testing.assert_allclose(data["others"][1]["columns"]["z"], z[kept_rows(t, FPS)], rtol=1e-7, atol=1e-9)


def test_sweep_html_needs_kept_runs(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (tmp_path / "short.toml").write_text(SHORT_SCENARIO)
    path = tmp_path / "none.toml"
    path.write_text(STUDY.format(runs=6).replace("[keep]\nruns = [1]\n", ""))
    page = tmp_path / "fan.html"
    assert main(["sweep", str(path), "--out", str(tmp_path / "out"), "--html", str(page)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "keep.runs" in err and not page.exists() and not (tmp_path / "out").exists()


CORRELATED = """
name = "joint"
scenario = "short.toml"
runs = 4000
seed = 3

[[vary]]
key = "body.mass"
dist = "normal"
std = 0.1

[[vary]]
key = "motor.R"
dist = "truncnormal"
std = 0.01
low = 0.13
high = 0.17

[[vary]]
key = "propeller.k_F"
dist = "normal"
std = 1e-7

[correlation]
keys = ["body.mass", "motor.R", "propeller.k_F"]
matrix = [[1.0, 0.8, -0.5], [0.8, 1.0, 0.0], [-0.5, 0.0, 1.0]]
"""


def test_a_correlation_joins_the_draws_and_keeps_each_distribution(tmp_path: Path) -> None:
    """[correlation] as a Gaussian copula over 4,000 runs: the sample correlations within 0.04 of the matrix's (the
    truncated normal's a little less than its normal score's), each key's mean and σ its own; runs keep their
    numbers whatever other runs are drawn beside them."""
    (tmp_path / "short.toml").write_text(SHORT_SCENARIO)
    path = tmp_path / "joint.toml"
    path.write_text(CORRELATED)
    study = load_study(path)
    drawn = sampling.draws(study, list(range(4000)))
    values = np.array([[d.values[v.key][0] for v in study.varies] for d in drawn])
    r = np.corrcoef(values.T)
    assert r[0, 1] == pytest.approx(0.8, abs=0.04) and r[0, 2] == pytest.approx(-0.5, abs=0.04)
    assert abs(r[1, 2]) < 0.04
    nominal = [v.nominal[0] for v in study.varies]
    assert values[:, 0].std() == pytest.approx(0.1, rel=0.05) and values[:, 0].mean() == pytest.approx(
        nominal[0], abs=0.01
    )
    assert 0.13 <= values[:, 1].min() and values[:, 1].max() <= 0.17
    assert [d.values for d in sampling.draws(study, [7, 11])] == [drawn[7].values, drawn[11].values]


@pytest.mark.parametrize(
    ("edit", "problem"),
    [
        (("[0.8, 1.0, 0.0]", "[0.7, 1.0, 0.0]"), "symmetric"),
        (
            (
                "[[1.0, 0.8, -0.5], [0.8, 1.0, 0.0], [-0.5, 0.0, 1.0]]",
                "[[1.0, 0.99, -0.99], [0.99, 1.0, 0.0], [-0.99, 0.0, 1.0]]",
            ),
            "positive definite",
        ),
        (('"propeller.k_F"]', '"propeller.k_m"]'), "is not varied"),
        (
            ('dist = "truncnormal"\nstd = 0.01\nlow = 0.13\nhigh = 0.17', 'dist = "uniform"\nlow = 0.13\nhigh = 0.17'),
            "uniform",
        ),
    ],
)
def test_a_bad_correlation_is_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str], edit, problem: str) -> None:  # noqa: ANN001
    (tmp_path / "short.toml").write_text(SHORT_SCENARIO)
    path = tmp_path / "joint.toml"
    text = CORRELATED.replace(*edit)
    assert text != CORRELATED
    path.write_text(text)
    assert main(["sweep", str(path), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "correlation." in err and problem in err, err
    assert not (tmp_path / "out").exists()
