"""Run a study: its chunks of runs on any `concurrent.futures`-style executor (none: in this process; a
ProcessPoolExecutor; Dask's `Client.get_executor()`), each chunk written as it arrives, then the tables, the
summary and the report."""

from __future__ import annotations

import concurrent.futures as cf
import contextlib
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pyarrow as pa

from quadsym.runtime.errors import InputError
from quadsym.runtime.flight.results import Flight
from quadsym.runtime.flight.simulate import simulate
from quadsym.runtime.memory import MALLOC, environment_thresholds
from quadsym.runtime.progress import progress
from quadsym.runtime.spec.study import Study
from quadsym.runtime.study.runs import Batch, channel_names, envelope_step, fly, nominal
from quadsym.runtime.study.store import Store
from quadsym.runtime.verify import paper_angles

MAX_WORKERS = 1024


class RunInputError(InputError):
    """An InputError of a worker's run, rebuilt whole in the caller's process (InputError's own pickling passes
    its message as the one argument of a constructor that takes three)."""

    def __reduce__(self) -> tuple[type, tuple[str, str, str]]:
        return (RunInputError, (self.source, self.key, self.problem))


def fly_chunk(study: Study, runs: list[int]) -> Batch:
    """One task: a chunk of runs through the compiled batch loop (what a worker runs)."""
    try:
        return fly(study, runs)
    except InputError as exc:
        raise RunInputError(exc.source, exc.key, exc.problem) from None


def trajectory_columns(study: Study) -> list[str]:
    vehicle, _, _ = nominal(study)
    return ["t", *vehicle.states.names, *vehicle.group("u").names, "yaw_deg", "roll_deg", "pitch_deg"]


def run_study(
    study: Study, out: str | Path, executor: cf.Executor | None = None, label: str = "runs"
) -> dict[str, Any]:
    """Fly every run not yet on disk in `out`, then write runs.parquet, envelopes.parquet, summary.json and
    report.png; returns the summary."""
    start = time.perf_counter()
    vehicle, scenario, base = nominal(study)  # builds the model here first: a broken frame fails before any run
    every = envelope_step(study, base)
    times = base.times[::every]
    store = Store(out, study.digest, study.source, study.total_runs, len(times), len(channel_names(vehicle)))
    store.claim({"name": study.name, "runs": study.total_runs, "source": study.source})
    todo = [c for c in store.chunks() if not store.done(c)]
    columns = trajectory_columns(study)
    bar = progress(study.total_runs, label, unit="run", delay=0.5)
    bar.update(study.total_runs - sum(len(c) for c in todo))
    try:
        for flown_runs, chunk in _chunks(study, todo, executor):
            if chunk is not None:
                store.write(chunk, columns)
            bar.update(flown_runs)
    except InputError:  # a run drew numbers out of bounds: refused, and nothing of it left in the folder
        store.discard()
        raise
    finally:
        bar.close()
    flown = time.perf_counter()
    runs = store.runs_table()
    envelopes = store.envelopes()
    flight = simulate(vehicle, scenario)
    nominal_channels = _channels(flight)[::every]
    qs = tuple(sorted({*FAN, *study.keep.percentiles}))
    quantiles = dict(zip(qs, percentiles(envelopes, qs), strict=True))
    bands = np.array([quantiles[q] for q in FAN])
    env_table = envelope_table(times, quantiles, nominal_channels, channel_names(vehicle), study.keep.percentiles)
    store.write_tables(runs, env_table)  # the flown runs are saved before the report can fail
    try:
        image: bytes | None = report_png(study, runs, times, bands, nominal_channels, channel_names(vehicle))
        problem = None
    except Exception as exc:  # a report that cannot be drawn must not cost the runs: say so and keep the rest
        image, problem = None, (f"{type(exc).__name__}: {exc}".splitlines() or ["?"])[0]
    summary = summarize(study, runs, time.perf_counter() - start)
    summary["timings_s"] = {"runs": flown - start, "tables_and_report": time.perf_counter() - flown}
    summary["flown_now"] = sum(len(c) for c in todo)
    summary["read_from_disk"] = study.total_runs - summary["flown_now"]
    if problem is not None:
        summary["report_error"] = problem
    store.finish(summary, image)
    return summary


def report_png(
    study: Study, runs: pa.Table, times: np.ndarray, bands: np.ndarray, nominal: np.ndarray, names: list[str]
) -> bytes:
    """report.png's bytes: the figure drawn and closed."""
    from quadsym.runtime.plots import png_bytes
    from quadsym.runtime.plots import study as report

    return png_bytes(report.figure(study, runs, times, bands, nominal, names))


# runs per task: four blocks of the batch kernel's lanes, about 0.1 s of a worker's time, so the bar still moves
# often; tasks of one block (8) paid their per-call set-up and the futures' traffic often enough that the
# 10,000-run study took 24.7 s instead of 22.7 s on 2 workers
PIECE = 32


def _chunks(study: Study, todo: list[list[int]], executor: cf.Executor | None) -> Iterator[tuple[int, Batch | None]]:
    """Per task of PIECE runs: how many runs it flew, and its chunk where that chunk is now whole (else None)."""
    tasks = [(i, chunk[k : k + PIECE]) for i, chunk in enumerate(todo) for k in range(0, len(chunk), PIECE)]
    parts: dict[int, list[Batch]] = {}
    for i, piece in _results(study, tasks, executor):
        parts.setdefault(i, []).append(piece)
        whole = sum(len(b.runs) for b in parts[i]) == len(todo[i])
        yield len(piece.runs), (merge(parts.pop(i)) if whole else None)


def merge(pieces: list[Batch]) -> Batch:
    """One chunk's batch from its pieces, in run order."""
    pieces = sorted(pieces, key=lambda b: b.runs[0])
    return Batch(
        [r for b in pieces for r in b.runs],
        [row for b in pieces for row in b.rows],
        np.concatenate([b.envelopes for b in pieces]),
        {run: kept for b in pieces for run, kept in b.kept.items()},
    )


def _results(
    study: Study, tasks: list[tuple[int, list[int]]], executor: cf.Executor | None
) -> Iterator[tuple[int, Batch]]:
    if executor is None:
        for i, runs in tasks:
            yield i, fly_chunk(study, runs)
        return
    futures = {executor.submit(fly_chunk, study, runs): i for i, runs in tasks}
    try:
        for future in cf.as_completed(futures):
            yield futures[future], future.result()
    finally:
        for future in futures:
            future.cancel()


def _channels(flight: Flight) -> np.ndarray:
    """The envelope channels (runs.channel_names) of a flight."""
    return np.column_stack([paper_angles(flight), flight["z"], flight.family("omega")])


FAN = (0.0, 5.0, 25.0, 50.0, 75.0, 95.0, 100.0)  # the report's bands


def percentiles(envelopes: np.ndarray, qs: tuple[float, ...]) -> np.ndarray:
    """qs × samples × channels over the runs that stayed finite."""
    n, samples, channels = envelopes.shape
    finite = np.isfinite(envelopes).all(axis=(1, 2))
    if not finite.any():
        return np.full((len(qs), samples, channels), np.nan)
    rows = np.ascontiguousarray(envelopes[finite].reshape(int(finite.sum()), -1).T, dtype=np.float64)
    return np.percentile(rows, qs, axis=1).reshape(len(qs), samples, channels)  # runs contiguous: one fast pass


def envelope_table(
    times: np.ndarray, quantiles: dict[float, np.ndarray], nominal: np.ndarray, names: list[str], qs: tuple[float, ...]
) -> pa.Table:
    """Per sample time and channel: the percentiles over all finite runs, and the nominal flight."""
    data: dict[str, Any] = {"t": times}
    for k, name in enumerate(names):
        for q in qs:
            data[f"{name}_p{q:g}"] = quantiles[q][:, k]
        data[f"{name}_nominal"] = nominal[: len(times), k]
    return pa.table(data)


def summarize(study: Study, runs: pa.Table, wall: float) -> dict[str, Any]:
    """Counts, and per column the mean, std and percentiles over the finite runs."""
    columns = {name: runs.column(name).to_numpy(zero_copy_only=False).astype(float) for name in runs.column_names}
    stats = {}
    for name, values in columns.items():
        finite = values[np.isfinite(values)]
        if name in ("run", "turbulence_seed") or not len(finite):
            continue
        p5, p50, p95 = np.percentile(finite, [5, 50, 95])
        stats[name] = {
            "mean": float(finite.mean()), "std": float(finite.std()), "min": float(finite.min()), "p5": float(p5),
            "p50": float(p50), "p95": float(p95), "max": float(finite.max()), "count": int(len(finite)),
        }  # fmt: skip
    failed = int(np.isfinite(columns["nonfinite_time"]).sum())
    crashed = int(np.nansum(columns.get("crashed", np.zeros(1))))
    return {
        "study": study.name,
        "digest": study.digest,
        "precision": study.precision,
        "runs": runs.num_rows,
        "nonfinite": failed,
        "crashed": crashed,
        "wall_s": wall,
        "metrics": stats,
    }


# ---- executors ------------------------------------------------------------------------------------------------


@contextlib.contextmanager
def executor_for(workers: int, dask: str | None, flag: str = "--workers") -> Iterator[cf.Executor | None]:
    """None for one worker; a process pool for more; a Dask client's executor for --dask ADDRESS or local. `flag`
    names the argument the worker count came from."""
    if not 1 <= workers <= MAX_WORKERS:
        raise InputError(f"argument {flag} {workers}", flag, f"must lie in [1, {MAX_WORKERS}]")
    if dask is None:
        if workers == 1:
            yield None
            return
        with cf.ProcessPoolExecutor(workers) as pool:
            yield pool
        return
    if dask == "local":
        from dask.distributed import Client

        with local_cluster(workers) as cluster, Client(cluster) as client:
            yield client.get_executor()
        return
    with _client(dask) as client:
        _check_malloc(client)
        yield client.get_executor()


# glibc's malloc in each worker of quadsym's local cluster: Dask's nanny starts its workers with
# MALLOC_TRIM_THRESHOLD_ = 65536, which returns freed memory to the OS at once, so that a task's arrays of a few
# MB (the batch's states, the Euler angles of every run, ...) are fresh pages each time: some 6,000 page faults
# and 15-20 % more CPU for a 32-run task than in a process pool. The runtime's own sizes instead (MALLOC of
# runtime/memory.py, which leaves a threshold the environment sets alone); docs/studies.md says how to start your
# own cluster's workers so.
def _short(setting: dict[str, str | None]) -> bool:
    return any(not (v or "").isdigit() or int(v or 0) < MALLOC[k] for k, v in setting.items())


def _check_malloc(client: Any) -> None:
    """A note where the cluster's workers run with Dask's own malloc setting (see MALLOC)."""
    import warnings

    try:
        found = client.run(environment_thresholds)
    except Exception:  # noqa: BLE001 - a worker without quadsym, say: its first task will say what is wrong
        return
    short = [w for w in found.values() if _short(w)]
    if short:
        warnings.warn(
            f"{len(short)} of the cluster's {len(found)} workers keep less freed memory than MALLOC_MMAP_THRESHOLD_"
            " and MALLOC_TRIM_THRESHOLD_ of 32 and 128 MiB (Dask's nanny sets the trim to 65536): their runs take"
            " 15-20 % longer; docs/studies.md, 'On a cluster', says how to start them",
            stacklevel=3,
        )


@contextlib.contextmanager
def local_cluster(workers: int) -> Iterator[Any]:
    """A Dask LocalCluster of `workers` processes, one thread each, their malloc set to MALLOC's sizes."""
    import dask
    from dask.distributed import LocalCluster

    environ = dask.config.get("distributed.nanny.pre-spawn-environ", {}) | MALLOC
    with dask.config.set({"distributed.nanny.pre-spawn-environ": environ}):
        with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
            yield cluster


DASK_TIMEOUT = 10.0  # s: the whole start-up of a Dask client, from the connect to the scheduler's first answer


def _client(address: str) -> Any:
    """A Client of the scheduler at `address`, or an InputError within DASK_TIMEOUT (plus a second): Client's own
    timeout bounds the connect only, and a server that accepts and never answers would hang its handshake, so the
    start-up runs in a daemon thread that is left behind if it does not finish."""
    import threading

    from dask.distributed import Client

    source = f"argument --dask {address}"
    box: dict[str, Any] = {}

    def start() -> None:
        try:
            box["client"] = Client(address, timeout=DASK_TIMEOUT)
        except Exception as exc:  # noqa: BLE001 - reported below, as one line
            box["error"] = exc

    thread = threading.Thread(target=start, name="dask-client-start", daemon=True)
    thread.start()
    thread.join(DASK_TIMEOUT + 1.0)
    if thread.is_alive():
        raise InputError(source, "--dask", f"no answer from a Dask scheduler there within {DASK_TIMEOUT:g} s")
    error = box.get("error")
    if isinstance(error, OSError):
        raise InputError(source, "--dask", f"no Dask scheduler there ({error})")
    if error is not None:  # a malformed address: dask says ValueError (no port, unknown scheme, ...)
        problem = str(error).splitlines()[0] if str(error) else type(error).__name__
        raise InputError(source, "--dask", f"not a scheduler address such as tcp://host:8786 ({problem})")
    return box["client"]
