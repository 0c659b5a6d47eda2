"""`quadsym fit stand`: a thrust-stand file → a frame with the fitted numbers and a JSON report (docs/fitting.md)."""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from quadsym.runtime.errors import InputError


def arguments(parser: argparse.ArgumentParser) -> None:
    kinds = parser.add_subparsers(dest="kind", required=True, metavar="KIND")
    stand = kinds.add_parser(
        "stand",
        help="k_F, k_m, the command → speed map and the motor from a thrust-stand CSV",
        description=(
            "Fit k_F (thrust = k_F·Σω²), k_m where torque is measured, the command → speed map, the rotor time "
            "constants where the file has time and steps, and the motor's k_e, R (and k_t with torque) where voltage "
            "and current are measured; write the frame with those numbers and a JSON report (docs/fitting.md)."
        ),
    )
    stand.add_argument("data", metavar="DATA.csv", help="the stand's CSV file, one header line of column names")
    which = stand.add_mutually_exclusive_group()
    which.add_argument("--format", metavar="NAME", help="a bundled column map (crazyflie21); default: detected")
    which.add_argument("--columns", metavar="MAP.toml", help="a column map: each quantity's column and unit")
    stand.add_argument("--frame", help="the frame to put the numbers in (default: paper), a file or a bundled name")
    stand.add_argument("--out", required=True, metavar="FRAME.toml", help="the fitted frame")
    stand.add_argument("--report", required=True, metavar="REPORT.json", help="every fitted number with its 1σ")
    stand.set_defaults(handler=run)
    flight = kinds.add_parser(
        "flight",
        help="the free parameters (k_F, k_m, ...) from a flight log, by least squares on the derived model",
        description=(
            "Equation error on the derived dynamics at the logged states and commands, or output error: the model "
            "flown over short windows from the log's states, compared with the logged velocity, attitude and rates "
            "(docs/fitting.md)."
        ),
    )
    flight.add_argument("log", metavar="LOG", help="the flight log: a data-driven-dynamics CSV or a PX4 ULog")
    given = flight.add_mutually_exclusive_group()
    given.add_argument("--format", metavar="NAME", help="ulog or ddd (default: ulog for a .ulg file, else ddd)")
    given.add_argument("--columns", metavar="MAP.toml", help="a flight column map: each signal's columns, unit, axes")
    flight.add_argument("--frame", required=True, help="the frame fitted: a file or a bundled name")
    flight.add_argument("--free", required=True, help="the parameters to fit, comma-separated (manifest.json's names)")
    flight.add_argument("--out", required=True, metavar="FRAME.toml", help="the fitted frame")
    flight.add_argument("--report", required=True, metavar="REPORT.json", help="every fitted number with its 1σ")
    flight.add_argument(
        "--study-out", metavar="STUDY.toml", help="a study flying the fitted frame, its numbers drawn from their 1σ"
    )
    flight.add_argument(
        "--time-offset", default="auto", metavar="auto|S", help="s the response lags the commands (default: estimated)"
    )
    flight.add_argument(
        "--method", choices=("equation", "output"), default="equation",
        help="equation error (default; fast) or output error over 0.5 s windows (a few seconds more)",
    )  # fmt: skip
    flight.add_argument(
        "--loss", choices=("l2", "huber"), default="l2", help="least squares (default) or Huber's, robust to outliers"
    )
    flight.set_defaults(handler=run_flight)


def run(args: argparse.Namespace) -> int:
    from quadsym.runtime.fit import fit_stand

    start = time.perf_counter()
    fit = fit_stand(args.data, args.out, args.report, format=args.format, columns=args.columns, frame=args.frame)
    wall = time.perf_counter() - start
    print(f"{Path(args.data).name}: {fit.data.rows} rows, {fit.points} steady points, {fit.data.rotors} rotors")
    for name, e in fit.parameters.items():
        lo, hi = e.ci95
        print(f"  {name:<16} {e.value:.5g} ± {e.std:.2g} {e.unit}  (95 %: {lo:.5g} … {hi:.5g}; {e.points} points)")
    for name, why in fit.not_fitted.items():
        print(f"  {name:<16} not fitted: {why}")
    print(f"frame:  {args.out}\nreport: {args.report}\nfitted in {wall * 1e3:.0f} ms")
    return 0


def _offset(text: str) -> float | None:
    if text == "auto":
        return None
    try:
        return float(text)
    except ValueError:
        raise InputError(f"argument --time-offset {text}", "--time-offset", "must be auto or seconds") from None


def run_flight(args: argparse.Namespace) -> int:
    from quadsym.runtime.fit import fit_flight

    start = time.perf_counter()
    free = [name.strip() for name in args.free.split(",") if name.strip()]
    fit = fit_flight(
        args.log, args.out, args.report, frame=args.frame, free=free, format=args.format, columns=args.columns,
        study_out=args.study_out, time_offset=_offset(args.time_offset), method=args.method, loss=args.loss,
    )  # fmt: skip
    print(f"{Path(args.log).name}: {fit.data.rows} rows ({fit.data.dropped} dropped), {fit.data.duration:.1f} s")
    for name, e in fit.parameters.items():
        lo, hi = e.ci95
        print(f"  {name:<16} {e.value:.5g} ± {e.std:.2g} {e.unit}  (95 %: {lo:.5g} … {hi:.5g})")
    print(f"  time offset: the response {fit.time_offset * 1e3:+.0f} ms after the commands")
    if fit.method == "equation":
        lag_f, lag_w = (1e3 * lag for lag in fit.derivative_lag)
        print(f"  the logged derivatives behind the states: specific force {lag_f:+.0f} ms, ω̇ {lag_w:+.0f} ms")
    for note in fit.notes:
        print(f"  note: {note}")
    print(f"frame:  {args.out}\nreport: {args.report} and {Path(args.report).with_suffix('.png').name}")
    if args.study_out:
        print(f"study:  {args.study_out} (quadsym sweep {args.study_out} --out RESULTS)")
    print(f"fitted in {time.perf_counter() - start:.1f} s")
    return 0
