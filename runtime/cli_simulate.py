"""`quadsym simulate`: the paper scenario by default (conventions.md §7)."""

from __future__ import annotations

import argparse
import math
import time
from pathlib import Path

from quadsym.derive.cli import add_model_argument
from quadsym.derive.errors import InputError
from quadsym.derive.files import check_output
from quadsym.derive.model_variant import Variant


def register(sub: argparse._SubParsersAction) -> None:
    sim = sub.add_parser("simulate", help="fly a scenario (default: the paper's) or replay ESC commands")
    sim.add_argument("--frame", help="frame TOML file (default: the paper's frame)")
    sim.add_argument("--scenario", help="scenario TOML file (default: the paper's scenario)")
    add_model_argument(sim)
    sim.add_argument(
        "--inputs",
        help="open loop: CSV with columns t,u_1,..,u_4, from hover at the origin;"
        " each row held until the next, the last until --t-final (default: the scenario's duration)",
    )
    sim.add_argument("--t-final", type=float, help="seconds to simulate (default: the scenario's duration)")
    sim.add_argument("--sample", type=float, default=None, help="seconds between result rows (default 0.01)")
    sim.add_argument(
        "--method",
        choices=["rk4", "cvodes"],
        default="rk4",
        help="compiled fixed-step RK4 (default) or CasADi's CVODES for reference accuracy",
    )
    sim.add_argument("--out", help="results CSV (default: results/<scenario>_<model>.csv)")
    sim.add_argument("--plot", help="Fig. 5-style PNG (default: beside the CSV)")
    sim.set_defaults(handler=run_simulate)


def _positive(value: float | None, flag: str) -> None:
    if value is not None and (not math.isfinite(value) or value <= 0):
        raise InputError(f"argument {flag}", flag, f"must be a positive number of seconds (got {value})")


def run_simulate(args: argparse.Namespace) -> int:
    from quadsym.runtime import plots
    from quadsym.runtime.inputs import load_inputs
    from quadsym.runtime.scenario import load_scenario, whole_multiple
    from quadsym.runtime.simulate import Vehicle, replay, simulate

    _positive(args.t_final, "--t-final")
    _positive(args.sample, "--sample")
    scenario = load_scenario(args.scenario)
    sample = args.sample or scenario.sample
    whole_multiple(sample, scenario.period, "argument --sample", "--sample", "controller periods")
    t_final = args.t_final or scenario.duration
    whole_multiple(t_final, sample, "argument --t-final", "--t-final", "samples")
    label = Path(args.inputs).stem if args.inputs else scenario.name
    out = check_output(args.out or Path("results") / f"{label}_{args.model}.csv", "--out", (".csv",))
    plot = check_output(args.plot or out.with_suffix(".png"), "--plot", (".png", ".pdf", ".svg"))
    vehicle = Vehicle.load(args.frame, Variant(args.model))
    inputs = load_inputs(args.inputs, vehicle.c.nu) if args.inputs else None
    for note in scenario.notes if inputs is None else []:
        print(f"note: {note}")
    start = time.perf_counter()
    if inputs is None:
        flight = simulate(vehicle, scenario, t_final, sample, method=args.method)
    else:
        times, values = inputs  # each row held until the next; the last until t_final
        flight = replay(vehicle, values, times, t_final, scenario.period, scenario.substeps, sample, args.method)
    wall = time.perf_counter() - start
    flight.to_csv(out)
    plots.figure5(flight, plot, f"{label}: {args.model} model, {args.method}")
    path_png = plots.path3d(flight, plot.with_name(plot.stem + "_path.png"))
    t_end = flight.t[-1]
    print(
        f"simulated {t_end:g} s ({args.model} model, {args.method}) in {wall * 1e3:.1f} ms"
        f" ({t_end / wall:.0f}× real time)"
    )
    print(f"results: {out}\nplot:    {plot}\npath:    {path_png}")
    return 0
