"""Each bundled law on the paper frame (full model): ns per controller call in C, built as the runtime builds the
loops (host flags), at hover with the law's default gains, on the loops' own path (the parameter-only work done once
a flight) and through the API's controller (which redoes it each call); the paper law beside the fused controller of
the round before the laws (commit fab533e, built from its committed C in the same run); the closed loop's cost per
period; and the batch kernel's drone-seconds per second with each law, on one process and on the whole machine beside
crazyflow's batched simulator in the same run (benchmarks/batch.py runs it)."""

from __future__ import annotations

import concurrent.futures as cf
import dataclasses
import os
import subprocess
import tempfile
import time
from pathlib import Path

import numpy as np

from benchmarks.batch import crazyflow_rates
from benchmarks.calls import FLAGS
from quadsym.runtime.control.laws import BUNDLED
from quadsym.runtime.flight.loop import compiled_batch
from quadsym.runtime.flight.plan import plan
from quadsym.runtime.flight.results import euler_angles
from quadsym.runtime.flight.simulate import simulate
from quadsym.runtime.spec.scenario import load_scenario, with_law
from quadsym.runtime.vehicle.library import compiler
from quadsym.runtime.vehicle.vehicle import Vehicle

HERE = Path(__file__).parent
DRIVER = HERE / "controller_driver.c"
BEFORE = "fab533e"  # the last commit with the fused paper controller
GOALS = {"paper": None, "px4": 150.0, "geometric": 150.0, "lqr": 60.0}  # ns per call


def controller_ns(
    source: Path,
    prefix: str,
    flags: list[str],
    stdin: str,
    extra: tuple[str, ...] = (),
    fast: bool = False,
    each: bool = False,
) -> float:
    """ns per call of the API's controller, or (fast) of the loops' set-up-once path through the law's C: the stage
    of the references held (as the loops run it while a scenario's commands hold), or (each) run every call, as
    along a trajectory whose references change every period."""
    with tempfile.TemporaryDirectory() as tmp:
        exe = Path(tmp) / "bench"
        names = [f"-DP_DEFAULT={prefix}_p_default", f"-DK_DEFAULT={prefix}_k_default"]
        if fast:
            names += [
                f'-DSOURCE="{source}"',
                f"-DSETUP={prefix}_controller_setup",
                f"-DFAST={prefix}_controller_fast",
                f"-DHELD={prefix}_controller_held",
                f"-DNC={prefix.upper()}_NC_CONTROLLER",
                f"-DNH={prefix.upper()}_NH_CONTROLLER",
            ] + (["-DHELD_EACH_CALL"] if each else [])
        else:
            names.append(f"-DCONTROLLER={prefix}_controller")
        sources = [str(DRIVER)] if fast else [str(DRIVER), str(source)]
        cmd = [compiler(), *flags, *extra, *names, f"-I{source.parent}", "-o", str(exe), *sources, "-lm"]
        subprocess.run(cmd, check=True)
        out = subprocess.run([str(exe), "200000"], input=stdin, check=True, capture_output=True, text=True)
        return float(out.stdout.split()[0])


def _stdin(x: np.ndarray, nxc: int, nref: int, ref: dict[int, float]) -> str:
    refs = np.zeros(nref)
    for i, v in ref.items():
        refs[i] = v
    return " ".join([str(len(x)), str(nxc), str(nref), *map(repr, x.tolist()), *map(repr, refs.tolist())])


def before_ns(x: np.ndarray) -> float | None:
    """The fused paper controller of commit BEFORE, from its committed C (None outside a git checkout)."""
    root = HERE.parent
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        for name in ("paper_full.c", "paper_full.h", "paper_full_kernels.c"):
            out = subprocess.run(["git", "show", f"{BEFORE}:generated/paper_full/{name}"], cwd=root,
                                 capture_output=True)  # fmt: skip
            if out.returncode:
                return None
            (folder / name).write_bytes(out.stdout)
        stdin = _stdin(x, 1, 4, {0: float(x[2])})
        return controller_ns(folder / "paper_full.c", "paper_full", FLAGS, stdin, ("-DPERIOD_IN_K",))


def scenario_for(law: str):
    return load_scenario() if law == "paper" else with_law(load_scenario("position_step"), law)


def loop_ns(vehicle: Vehicle, law: str) -> float:
    """The compiled closed loop's ns per 1 ms period at RK3, one step per period, 20 s (best of 3)."""
    scenario = dataclasses.replace(scenario_for(law), duration=20.0, method="rk3", substeps=1)
    simulate(vehicle, scenario)
    best = min(_timed(lambda: simulate(vehicle, scenario)) for _ in range(3))
    return best / 20_000 * 1e9


def _timed(fn) -> float:
    start = time.perf_counter()
    fn()
    return time.perf_counter() - start


def batch_rate(
    vehicle: Vehicle, law: str, n_runs: int = 1024, seconds: float = 2.0, precision: str = "double"
) -> float:
    """Drone-seconds per wall second of the batch kernel with the law, on one process, in calls of 64 runs."""
    scenario = dataclasses.replace(scenario_for(law), duration=seconds, sample=0.1, method="rk3", substeps=1)
    p_plan = plan(vehicle, scenario)
    library = p_plan.controller.batch_in(precision)
    ps = np.tile(vehicle.p, (64, 1))
    x0s = np.tile(p_plan.x0, (64, 1))
    compiled_batch(vehicle, p_plan, x0s, p_plan.winds[None], ps, library)
    start = time.perf_counter()
    for _ in range(n_runs // 64):
        compiled_batch(vehicle, p_plan, x0s, p_plan.winds[None], ps, library)
    return n_runs * seconds / (time.perf_counter() - start)


def mixed_difference(vehicle: Vehicle, law: str) -> float:
    """The largest attitude difference (°) of the mixed-precision batch from the double one over the law's whole
    scenario at RK3, one step per period."""
    scenario = dataclasses.replace(scenario_for(law), method="rk3", substeps=1)
    p_plan = plan(vehicle, scenario)
    angles = []
    for precision in ("double", "mixed"):
        library = p_plan.controller.batch_in(precision)
        xs, _, _ = compiled_batch(vehicle, p_plan, p_plan.x0[None], p_plan.winds[None], vehicle.p[None], library)
        angles.append(euler_angles(vehicle, xs[0]))
    return float(np.degrees(np.abs(angles[1] - angles[0])).max())


def _law_rate(law: str, n_runs: int, seconds: float, precision: str = "double") -> float:
    return batch_rate(Vehicle.load(), law, n_runs, seconds, precision)


def machine_rate(law: str, workers: int, n_runs: int = 4096, seconds: float = 2.0, precision: str = "double") -> float:
    """Drone-seconds per wall second of the batch kernel with the law on `workers` processes at once, each flying
    n_runs (the workers warmed up first)."""
    with cf.ProcessPoolExecutor(workers) as pool:
        list(pool.map(_law_rate, [law] * workers, [64] * workers, [0.1] * workers, [precision] * workers))
        start = time.perf_counter()
        list(pool.map(_law_rate, [law] * workers, [n_runs] * workers, [seconds] * workers, [precision] * workers))
        return workers * n_runs * seconds / (time.perf_counter() - start)


def report() -> list[str]:
    vehicle = Vehicle.load()
    x, _ = vehicle.hover(2.0)
    lines = ["control laws on the paper frame (full model), default gains, at hover"]
    results = {}
    for law in BUNDLED:
        controller = vehicle.controller(law)
        m = controller.manifest
        ref_names = controller.group("ref").names
        altitude = next(n for n in ("altitude_cmd", "z_cmd") if n in ref_names)
        stdin = _stdin(x, m.size("xc"), m.size("ref"), {ref_names.index(altitude): float(x[2])})
        source = controller.library.folder / m.c["source"]
        results[law] = (
            controller_ns(source, m.prefix, FLAGS, stdin, fast=True),
            controller_ns(source, m.prefix, FLAGS, stdin, fast=True, each=True),
            controller_ns(source, m.prefix, FLAGS, stdin),
        )
    before = before_ns(x)
    lines.append(
        "  ns per period in the loops (set-up once a flight, the references' stage when they change)"
        " | the same with that stage every period (a trajectory) | the C API's controller call, which redoes both"
    )
    for law, (fast, each, api) in results.items():
        goal = GOALS.get(law)
        note = f" (goal ≤ {goal:.0f} ns: {'met' if fast <= goal else 'not met'})" if goal else ""
        if law == "paper" and before:
            note = f"; the fused controller before the laws ({BEFORE}): {before:.1f} ns → {api / before:.2f}×"
        lines.append(f"  {law:10} {fast:7.1f} ns | {each:7.1f} ns | {api:7.1f} ns{note}")
    for law in BUNDLED:
        lines.append(
            f"  {law:10} closed loop {loop_ns(vehicle, law):7.0f} ns per period (RK3, 1 ms), batch"
            f" {batch_rate(vehicle, law):,.0f} drone-s/s on one process"
        )
    workers = os.cpu_count() or 1
    rates = {law: machine_rate(law, workers) for law in BUNDLED}
    mixed = {law: machine_rate(law, workers, precision="mixed") for law in BUNDLED}
    peer = crazyflow_rates()
    best = max(peer.values()) if peer else None
    for law, rate in rates.items():
        ratio = f" → {rate / best:.2f}× crazyflow 0.4.0's fastest setting in this run (goal ≥ 2×)" if best else ""
        lines.append(f"  {law:10} batch on the whole machine ({workers} processes): {rate:,.0f} drone-s/s{ratio}")
    for law, rate in mixed.items():
        ratio = f" → {rate / best:.2f}×" if best else ""
        lines.append(
            f"  {law:10} the same in mixed precision: {rate:,.0f} drone-s/s{ratio}; its flight"
            f" {mixed_difference(vehicle, law):.1e}° from the double one's"
        )
    if best is None:
        lines.append("  crazyflow: not installed (QUADSYM_CRAZYFLOW_PYTHON names an interpreter with crazyflow 0.4.0)")
    else:
        setting = max(peer, key=lambda k: peer[k])
        lines.append(f"  crazyflow 0.4.0's fastest here: {setting} worlds, float32, Euler 500 Hz: {best:,.0f}")
    return lines
