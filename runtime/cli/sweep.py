"""`quadsym sweep`: fly a study's runs (Monte Carlo draws and grid sweeps) in this process, on a pool of local
processes or on a Dask cluster, and write its tables, summary and report (docs/studies.md)."""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path

from quadsym.runtime.errors import InputError
from quadsym.runtime.files import check_output, check_outputs, check_path_length


def arguments(sw: argparse.ArgumentParser) -> None:
    from quadsym.runtime.spec.manifest import PRECISIONS

    sw.add_argument("study", help="study TOML file or bundled name (e.g. paper_monte_carlo)")
    sw.add_argument("--out", help="results folder (default: results/studies/<study name>); a rerun resumes in it")
    where = sw.add_mutually_exclusive_group()
    where.add_argument("--workers", type=int, default=None, help="local worker processes (default 1: this process)")
    where.add_argument(
        "--dask",
        metavar="ADDRESS",
        help="a Dask scheduler (tcp://host:8786), or `local` for a LocalCluster of --dask-workers processes here",
    )
    sw.add_argument("--dask-workers", type=int, default=None, help="workers of `--dask local` (default 2)")
    sw.add_argument(
        "--precision", choices=PRECISIONS, default=None,
        help="the batch kernel's real type (default: the study's `precision`, else double); float flies twice the"
        " lanes per vector, to about 3e-3° on the paper scenario; mixed evaluates the dynamics and controller in"
        " float and keeps the state in double, to about 6e-6° (docs/studies.md)",
    )  # fmt: skip
    sw.add_argument(
        "--html", metavar="PAGE.html",
        help="also write a 3D replay of the kept runs: the first flown, the others (up to 64) as a fan beside it",
    )  # fmt: skip


def run(args: argparse.Namespace) -> int:
    from quadsym.runtime.spec.study import check_precision, load_study

    study = load_study(args.study)  # a broken study, frame or scenario fails here, before anything is written
    if args.precision is not None:
        study = dataclasses.replace(study, precision=args.precision)  # in its digest: results never mix the two
        check_precision(study)
    out = Path(args.out) if args.out else Path("results") / "studies" / study.name
    check_path_length(out, f"argument --out {out}", "--out")
    if out.exists() and not out.is_dir():
        raise InputError(f"argument --out {out}", "--out", "is a file, not a folder")
    if args.dask_workers is not None and args.dask != "local":  # it would be ignored: say so
        raise InputError(
            f"argument --dask-workers {args.dask_workers}",
            "--dask-workers",
            "counts the workers of --dask local only"
            + (" (a cluster has its own)" if args.dask else "; without --dask, use --workers N"),
        )
    page = check_output(args.html, "--html", (".html", ".htm")) if args.html else None
    if page is not None:
        if not study.keep.runs:
            why = f"study {study.name} keeps no trajectories to replay: set keep.runs"
            raise InputError(f"argument --html {page}", "--html", why)
        check_outputs({"--html": page}, {"the study": study.source, "the frame": study.frame.source})
    flag = "--dask-workers" if args.dask == "local" else "--workers"
    if args.dask == "local":
        workers = 2 if args.dask_workers is None else args.dask_workers
    else:
        workers = 1 if args.workers is None else args.workers

    from quadsym.runtime.study.sweep import executor_for, run_study

    with executor_for(workers, args.dask, flag) as executor:  # checks the count before the folder is claimed
        where = (
            "this process"
            if executor is None
            else (f"{workers} processes" if args.dask is None else f"Dask {args.dask}")
        )
        where += {"float": ", single precision", "mixed": ", mixed precision"}.get(study.precision, "")
        print(f"study {study.name}: {study.total_runs} runs of {study.scenario.name} on {study.frame.name}, {where}")
        summary = run_study(study, out, executor)
    flown, read = summary["flown_now"], summary["read_from_disk"]
    what = f"{flown} runs flown" if not read else f"{summary['runs']} runs ({flown} flown, {read} read from disk)"
    print(f"{what} in {summary['wall_s']:.1f} s: {summary['crashed']} crashed, {summary['nonfinite']} non-finite")
    for name in ("yaw_max_error_11_15", "roll_max_error_11_15", "pitch_max_error_11_15"):
        if name in summary["metrics"]:
            m = summary["metrics"][name]
            print(f"  {name}: median {m['p50']:.3f}°, 95th percentile {m['p95']:.3f}°, worst {m['max']:.3f}°")
    if "report_error" in summary:
        problem = summary["report_error"]
        print(f"quadsym: warning: report.png not drawn ({problem}); the runs are saved", file=sys.stderr)
        print(f"results: {out}/runs.parquet, envelopes.parquet, summary.json")
    else:
        print(f"results: {out}/runs.parquet, envelopes.parquet, summary.json, report.png")
    if page is not None:
        _fan(study, out, page)
    return 0


def _fan(study, out: Path, page: Path) -> None:  # noqa: ANN001 - a Study
    """The kept runs' replay: the first as the vehicle, the others as a fan of paths and ghosts beside it."""
    from quadsym.runtime.replay.html import MAX_OTHERS, write_replay
    from quadsym.runtime.replay.results import read_trajectory

    runs = sorted(study.keep.runs)
    flights = [(f"run {r}", read_trajectory(out / "trajectories" / f"run_{r:07d}.parquet")) for r in runs]
    (label, first), others = flights[0], flights[1 : MAX_OTHERS + 1]
    title = f"quadsym sweep {study.name}: {len(flights)} kept runs of {study.scenario.name} on {study.frame.name}"
    write_replay(first, page, study.frame, others, label=label, title=title)
    shown = f", {len(others)} of them beside it" if others else ""
    print(f"replay:  {page} ({label}{shown})")
