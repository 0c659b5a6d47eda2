"""`quadsym simulate`: the paper scenario on the bundled frame by default."""

from __future__ import annotations

import argparse
import time
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING

from quadsym.runtime.errors import InputError
from quadsym.runtime.files import check_output, check_outputs
from quadsym.runtime.spec.options import Variant

if TYPE_CHECKING:
    from quadsym.runtime.spec.scenario import Scenario

METHODS = ("rk4", "rk3", "rk2", "cvodes", "mujoco")  # flight.simulate.METHODS (not imported: --help stays fast)


def arguments(sim: argparse.ArgumentParser) -> None:
    sim.add_argument(
        "--frame", help="frame TOML file or bundled name (e.g. hexa_x; default: the scenario's frame, else paper)"
    )
    sim.add_argument(
        "--scenario",
        help="scenario TOML file or bundled name (default: paper; for another frame paper_auto, gains placed from it)",
    )
    sim.add_argument("--model", choices=[v.value for v in Variant], default="full", help="model variant, default full")
    sim.add_argument(
        "--inputs",
        help="open loop: CSV with columns t,u_1..u_N (then optionally wind_x,wind_y,wind_z), from hover at the"
        " origin; each row held until the next, the last until --t-final (default: the scenario's duration)",
    )
    sim.add_argument(
        "--law",
        help="control law: paper, px4, geometric, lqr or a file, my_law.py:build (default: the scenario's"
        " [controller] law)",
    )
    sim.add_argument("--t-final", type=float, help="seconds to simulate (default: the scenario's duration)")
    sim.add_argument("--sample", type=float, default=None, help="seconds between result rows (default 0.01)")
    sim.add_argument(
        "--method",
        choices=METHODS,
        default=None,
        help="the compiled loop with classical RK4, Kutta's RK3 or the midpoint rule (default: the scenario's"
        " [integration] method, rk4 unless it says), CasADi's CVODES for reference accuracy, or MuJoCo's rigid bodies",
    )
    sim.add_argument(
        "--out",
        help="results CSV (default: results/<frame>_<scenario>_<model>.csv, the inputs file's name for a scenario)",
    )
    sim.add_argument("--plot", help="Fig. 5-style PNG (default: beside the CSV)")
    sim.add_argument(
        "--html", "--replay", dest="replay", metavar="PAGE.html",
        help="also write the flight's 3D replay, one self-contained HTML file",
    )  # fmt: skip


def _positive(value: float | None, flag: str) -> None:
    from quadsym.runtime.flight.plan import positive

    if value is not None:
        positive(value, flag)


def run(args: argparse.Namespace) -> int:
    from quadsym.runtime.spec.inputs import load_inputs
    from quadsym.runtime.spec.scenario import frame_and_scenario, whole_multiple

    _positive(args.t_final, "--t-final")
    _positive(args.sample, "--sample")
    frame, scenario = frame_and_scenario(args.frame, args.scenario)
    if args.law:
        from quadsym.runtime.spec.scenario import with_law

        scenario = with_law(scenario, args.law)
    sample = args.sample or scenario.sample
    whole_multiple(sample, scenario.period, "argument --sample", "--sample", "controller periods")
    t_final = args.t_final or scenario.duration
    whole_multiple(t_final, sample, "argument --t-final", "--t-final", "samples")
    inputs = load_inputs(args.inputs, len(frame.rotors)) if args.inputs else None  # before any generation
    label = Path(args.inputs).stem if args.inputs else scenario.name
    stem = f"{frame.name}_{label}_{args.model}"
    out = check_output(args.out or Path("results") / f"{stem}.csv", "--out", (".csv",))
    plot = check_output(args.plot or out.with_suffix(".png"), "--plot", (".png", ".pdf", ".svg"))
    path_png = check_output(plot.with_name(plot.stem + "_path.png"), "--plot", (".png",))
    sidecar = check_output(out.with_suffix(".json"), "--out", (".json",))
    read = {"the inputs file": args.inputs, "the scenario": scenario.source, "the frame": frame.source}
    page = check_output(args.replay, "--replay", (".html",)) if args.replay else None
    outputs = {"--out": out, "--out (columns)": sidecar, "--plot": plot, "--plot (path)": path_png}
    check_outputs(outputs | ({"--replay": page} if page else {}), read)
    if inputs is not None:
        _open_loop_drops_nothing(scenario, args.inputs)

    from quadsym.runtime.flight.results import battery_notes
    from quadsym.runtime.flight.simulate import replay, simulate
    from quadsym.runtime.plots import flight as plots
    from quadsym.runtime.vehicle.vehicle import Vehicle

    set_up = time.perf_counter()
    vehicle = Vehicle.load(frame, Variant(args.model))
    if inputs is None:
        vehicle.controller(scenario.control, scenario.source)  # generated and compiled before the clock starts
    notes = vehicle.warnings() + (scenario.notes if inputs is None else inputs.check_horizon(t_final))
    for note in notes:
        print(f"note: {note}")
    method = args.method or scenario.method
    start = time.perf_counter()
    set_up = start - set_up
    if inputs is None:
        flight = simulate(vehicle, scenario, t_final, sample, method=method)
    else:
        print(
            "note: open loop from the hover equilibrium at the origin; the ground holds the vehicle up as in a flight"
        )
        flight = replay(
            vehicle,
            inputs.values,
            inputs.times,
            t_final,
            scenario.period,
            scenario.substeps,
            sample,
            method,
            ground=True,
            winds=inputs.winds,
        )
    wall = time.perf_counter() - start
    for note in battery_notes(vehicle, flight):
        print(f"note: {note}")
    title = f"frame {frame.name}: {label}, {args.model} model, {method}"
    _write_all(
        [
            (
                plot,
                lambda: plots.figure5(flight, plot, title, scenario=scenario if inputs is None else None, frame=frame),
            ),
            (path_png, lambda: plots.path3d(flight, path_png, title)),
            (out, lambda: flight.to_csv(out)),
        ]
    )
    if page is not None:
        from quadsym.runtime.replay.html import write_replay

        write_replay(out, page, frame)
    t_end = flight.t[-1]
    print(
        f"frame {frame.name}: simulated {t_end:g} s of {label} ({args.model} model, {method}) in"
        f" {wall * 1e3:.1f} ms ({t_end / wall:.0f}× real time; set-up {set_up:.2f} s: loading or generating and"
        " compiling the model and law)"
    )
    print(f"results: {out} (columns and units: {sidecar})\nplot:    {plot}\npath:    {path_png}")
    if page is not None:
        print(f"replay:  {page}")
    return 0


def _open_loop_drops_nothing(scenario: Scenario, inputs: str) -> None:
    """An open-loop flight has the inputs file's commands and winds only: a scenario that adds air or events to
    them is refused, naming what would be dropped."""
    parts = {
        "[wind]": any(scenario.wind),
        "[[gust]]": bool(scenario.gusts),
        "[turbulence]": scenario.turbulence is not None,
        "[[event]]": bool(scenario.events),
    }
    dropped = [name for name, present in parts.items() if present]
    if dropped:
        raise InputError(
            f"argument --inputs {inputs}",
            "--inputs",
            f"{scenario.source} has {', '.join(dropped)}, which an open-loop flight does not fly: put the wind in the"
            " inputs' wind_x, wind_y, wind_z columns, or use a scenario without them",
        )


def _write_all(outputs: list[tuple[Path, Callable[[], object]]]) -> None:
    """Each output in turn (the plots before the results, which never fail to draw); all or none: those written
    are removed again where a later one fails."""
    done: list[Path] = []
    try:
        for path, write in outputs:
            write()
            done.append(path)
    except BaseException:
        for path in done:
            path.unlink(missing_ok=True)
        raise
