"""Many flights at once: quadsym's batch kernel (`simulate_batch`, SIMD lanes across vehicles) against crazyflow
0.4.0's batched simulator, in drone-seconds simulated per wall second, measured in the same run; then whole
studies: 10,000 runs end to end through `quadsym sweep`, and Dask's LocalCluster against the local pool.

crazyflow runs from the interpreter named by QUADSYM_CRAZYFLOW_PYTHON (its JAX stack need not share quadsym's
environment; `pip install crazyflow==0.4.0` there), or this one if it has crazyflow; without it that row says so.
"""

from __future__ import annotations

import concurrent.futures as cf
import dataclasses
import importlib.util
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from quadsym.runtime.flight.loop import compiled_batch
from quadsym.runtime.flight.plan import plan
from quadsym.runtime.flight.results import euler_angles
from quadsym.runtime.flight.simulate import simulate
from quadsym.runtime.spec.scenario import load_scenario
from quadsym.runtime.vehicle.vehicle import Vehicle

HERE = Path(__file__).parent
CHUNK = 64  # runs per batch call, as a study's workers fly them


def _fly(n_runs: int, seconds: float, method: str, precision: str = "double") -> tuple[float, np.ndarray]:
    """n_runs flights of the paper scenario's first `seconds`, masses spread ±5 %, in batch calls of CHUNK."""
    vehicle = Vehicle.load()
    scenario = dataclasses.replace(load_scenario(), duration=seconds, sample=0.1, method=method, substeps=1)
    p_plan = plan(vehicle, scenario)
    library = p_plan.controller.batch_in(precision)
    last = np.zeros((n_runs, vehicle.manifest.size("x")))
    start = time.perf_counter()
    for first in range(0, n_runs, CHUNK):
        n = min(CHUNK, n_runs - first)
        ps = np.tile(vehicle.p, (n, 1))
        ps[:, vehicle.group("p").index("m")] *= 1 + 0.05 * np.sin(np.arange(first, first + n))
        xs, _, _ = compiled_batch(vehicle, p_plan, np.tile(p_plan.x0, (n, 1)), p_plan.winds[None], ps, library)
        last[first : first + n] = xs[:, -1]
    return time.perf_counter() - start, last


def quadsym_rate(n_runs: int, seconds: float, workers: int, method: str = "rk3", precision: str = "double") -> float:
    """Drone-seconds per wall second over `workers` processes, each flying its share."""
    _fly(CHUNK, 0.1, method, precision)  # build and load first
    if workers == 1:
        wall, _ = _fly(n_runs, seconds, method, precision)
        return n_runs * seconds / wall
    with cf.ProcessPoolExecutor(workers) as pool:
        args = [[method] * workers, [precision] * workers]
        list(pool.map(_fly, [CHUNK] * workers, [0.1] * workers, *args))  # warm each worker
        start = time.perf_counter()
        list(pool.map(_fly, [n_runs // workers] * workers, [seconds] * workers, *args))
        wall = time.perf_counter() - start
    return n_runs * seconds / wall


def batch_error(method: str = "rk3", precision: str = "double") -> float:
    """The batch kernel's attitude error on the whole paper scenario against RK4 at h = 2e-5 s."""
    vehicle = Vehicle.load()
    reference = simulate(vehicle, dataclasses.replace(load_scenario(), substeps=50, method="rk4"))
    scenario = dataclasses.replace(load_scenario(), method=method, substeps=1)
    p_plan = plan(vehicle, scenario)
    library = p_plan.controller.batch_in(precision)
    xs, _, _ = compiled_batch(vehicle, p_plan, p_plan.x0[None], p_plan.winds[None], vehicle.p[None], library)
    return float(np.degrees(np.abs(euler_angles(vehicle, xs[0]) - reference.angles)).max())


def crazyflow_python() -> str | None:
    named = os.environ.get("QUADSYM_CRAZYFLOW_PYTHON")
    if named:
        return named
    return sys.executable if importlib.util.find_spec("crazyflow") else None


def crazyflow_rates() -> dict[str, float]:
    """Its best drone-seconds per second at each world count, over its dynamics models, from its own run."""
    python = crazyflow_python()
    if python is None:
        return {}
    with tempfile.TemporaryDirectory() as tmp:  # MuJoCo, under crazyflow, leaves a log in its working folder
        cmd = [python, str(HERE / "crazyflow_peer.py")]
        out = subprocess.run(cmd, capture_output=True, text=True, timeout=1200, cwd=tmp)
    rates: dict[str, float] = {}
    for line in out.stdout.splitlines():
        match = re.match(r"(\S+)\s+\S+\s+n_worlds=\s*(\d+).*drone-s/s: ([\d,]+), ([\d,]+)", line)
        if match:
            key = f"{match[1]} {match[2]}"
            rates[key] = max(float(match[3].replace(",", "")), float(match[4].replace(",", "")))
    return rates


def study_seconds(study: Path, extra: list[str]) -> float:
    with tempfile.TemporaryDirectory() as tmp:
        start = time.perf_counter()
        cmd = [sys.executable, "-m", "quadsym.runtime.cli", "sweep", str(study), "--out", f"{tmp}/out", *extra]
        subprocess.run(cmd, check=True, capture_output=True)
        return time.perf_counter() - start


def warm_dask_seconds(study_path: Path, repeats: int = 3) -> tuple[float, float]:
    """The same study on a local pool and on a LocalCluster that has flown it once (workers warm), in this
    process, as a study submitted to a cluster that is already up: the best of `repeats` each, taken in turn. The
    cluster is the one `--dask local` starts (its workers' malloc set as docs/studies.md sets a cluster's own)."""
    from dask.distributed import Client

    from quadsym.runtime.spec.study import load_study
    from quadsym.runtime.study.sweep import local_cluster, run_study

    study = load_study(study_path)
    local, dask = [], []
    with tempfile.TemporaryDirectory() as tmp:
        with cf.ProcessPoolExecutor(2) as pool:
            with local_cluster(2) as cluster:
                with Client(cluster) as client:
                    run_study(study, f"{tmp}/warm-up-pool", pool)
                    run_study(study, f"{tmp}/warm-up-dask", client.get_executor())
                    for k in range(repeats):
                        for executor, times, name in ((pool, local, "pool"), (client.get_executor(), dask, "dask")):
                            start = time.perf_counter()
                            run_study(study, f"{tmp}/{name}-{k}", executor)
                            times.append(time.perf_counter() - start)
    return min(local), min(dask)


def report() -> list[str]:
    lines = ["batch throughput, paper scenario, drone-seconds per wall second (higher is better)"]
    error = batch_error()
    rates = {workers: quadsym_rate(4096, 2.0, workers) for workers in (1, 2)}
    lines.append(
        f"  quadsym simulate_batch, RK3 h = 1 ms (attitude error {error:.1e}° on the 20 s scenario; goal ≤ 1e-5°),"
        f" motor electrics, ESC and controller at 1 kHz: {rates[1]:,.0f} on 1 process, {rates[2]:,.0f} on 2"
    )
    single_error = batch_error(precision="float")
    single = {workers: quadsym_rate(4096, 2.0, workers, precision="float") for workers in (1, 2)}
    lines.append(
        f'  the same in single precision (a study\'s precision = "float"; attitude error {single_error:.1e}°, so not'
        f" the default): {single[1]:,.0f} on 1 process, {single[2]:,.0f} on 2"
    )
    mixed_error = batch_error(precision="mixed")
    mixed = {workers: quadsym_rate(4096, 2.0, workers, precision="mixed") for workers in (1, 2)}
    within = "within" if mixed_error <= 1e-5 else "not within"
    lines.append(
        f'  in mixed precision (precision = "mixed": dynamics and controller in float, the state in double; attitude'
        f" error {mixed_error:.1e}°, {within} 1e-5°): {mixed[1]:,.0f} on 1 process, {mixed[2]:,.0f} on 2"
    )
    peer = crazyflow_rates()
    if not peer:
        lines.append("  crazyflow: not installed (QUADSYM_CRAZYFLOW_PYTHON names an interpreter with crazyflow 0.4.0)")
    for key, rate in peer.items():
        lines.append(
            f"  crazyflow 0.4.0 {key} worlds, float32, Euler 500 Hz: {rate:,.0f} → quadsym {rates[2] / rate:.2f}×"
        )
    if peer:
        ratio = rates[2] / max(peer.values())
        lines.append(f"  against crazyflow's fastest setting, the whole machine each: {ratio:.2f}× (goal ≥ 3×)")
        lines.append(f"  single precision against it: {single[2] / max(peer.values()):.2f}× (not within 1e-5°)")
        lines.append(f"  mixed precision against it: {mixed[2] / max(peer.values()):.2f}× ({within} 1e-5°)")
    ten_k = study_seconds(HERE / "studies" / "paper_10k.toml", ["--workers", "2"])
    ten_k_float = study_seconds(HERE / "studies" / "paper_10k.toml", ["--workers", "2", "--precision", "float"])
    ten_k_mixed = study_seconds(HERE / "studies" / "paper_10k.toml", ["--workers", "2", "--precision", "mixed"])
    turbulent = study_seconds(HERE / "studies" / "paper_10k_turbulence.toml", ["--workers", "2"])
    lines.append(
        f"10,000-run study of the paper scenario end to end (quadsym sweep, 2 workers): {ten_k:.1f} s (goal ≤ 25 s);"
        f" in single precision {ten_k_float:.1f} s, in mixed {ten_k_mixed:.1f} s; the same in Dryden turbulence"
        f" {turbulent:.1f} s (goal ≤ 35 s)"
    )
    thousand = HERE / "studies" / "paper_1k.toml"
    local = study_seconds(thousand, ["--workers", "2"])
    cold = study_seconds(thousand, ["--dask", "local", "--dask-workers", "2"])
    pool, warm = warm_dask_seconds(thousand)
    lines.append(
        f"1,000-run study: local pool of 2 {local:.1f} s; Dask LocalCluster of 2 started for it {cold:.1f} s"
        f" ({(cold / local - 1) * 100:+.0f} %: starting the cluster and loading the model in its workers)"
    )
    lines.append(
        f"  on a running cluster whose workers have loaded the model once (best of 3 in turn): local pool {pool:.2f} s,"
        f" Dask {warm:.2f} s"
        f" ({(warm / pool - 1) * 100:+.0f} %; goal within 15 %)"
    )
    return lines
