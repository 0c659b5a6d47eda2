"""`quadsym verify`: the analytical `full` model against a physics engine (MuJoCo), as the paper does with
Simscape (section 3.2, Table 2, Figs. 7 and 8), and the size of each modelled effect."""

from __future__ import annotations

import argparse
import math
from pathlib import Path

from quadsym.runtime.errors import InputError
from quadsym.runtime.files import check_output, check_outputs


def arguments(ver: argparse.ArgumentParser) -> None:
    ver.add_argument(
        "--frame", help="frame TOML file or bundled name (e.g. hexa_x; default: the scenario's frame, else paper)"
    )
    ver.add_argument(
        "--scenario",
        help="scenario TOML file or bundled name (default: paper; for another frame paper_auto, gains placed from it)",
    )
    ver.add_argument("--out", help="JSON report (default: results/verify_<frame>_<scenario>.json)")
    ver.add_argument("--plot", help="Fig. 8-style PNG (default: beside the report)")
    ver.add_argument(
        "--snapshots", help="Fig. 7-style PNG of the attitude at 5, 10, 11 and 15 s (default: beside the report)"
    )
    ver.add_argument(
        "--html", metavar="PAGE.html",
        help="also write a 3D replay: the full model's flight, MuJoCo's beside it as a translucent ghost",
    )  # fmt: skip
    ver.add_argument(
        "--window",
        nargs=2,
        type=float,
        metavar=("START", "END"),
        default=None,
        help="Table 2's interval in seconds (default: the paper's 11 15)",
    )
    ver.add_argument(
        "--no-effects",
        action="store_true",
        help="skip sizing the gyroscopic, rotor-coupling, actuator and centre-of-mass effects",
    )


def _window(args: argparse.Namespace, duration: float) -> tuple[float, float]:
    from quadsym.runtime.verify import WINDOW

    start, end = args.window if args.window is not None else WINDOW
    if not (math.isfinite(start) and math.isfinite(end)) or start < 0 or end <= start:
        raise InputError("argument --window", "--window", f"must be 0 ≤ START < END (got {start:g} {end:g})")
    if end > duration + 1e-9:
        raise InputError(
            "argument --window", "--window", f"ends at {end:g} s, after the scenario's end ({duration:g} s)"
        )
    return start, end


def run(args: argparse.Namespace) -> int:
    from quadsym.runtime.spec.scenario import frame_and_scenario

    frame, scenario = frame_and_scenario(args.frame, args.scenario)  # bad files fail here, before any output
    window = _window(args, scenario.duration)
    out = check_output(args.out or Path("results") / f"verify_{frame.name}_{scenario.name}.json", "--out", (".json",))
    plot = check_output(args.plot or out.with_suffix(".png"), "--plot", (".png", ".pdf", ".svg"))
    pictures = check_output(
        args.snapshots or out.with_name(out.stem + "_snapshots.png"), "--snapshots", (".png", ".pdf", ".svg")
    )
    page = check_output(args.html, "--html", (".html", ".htm")) if args.html else None
    check_outputs({"--out": out, "--plot": plot, "--snapshots": pictures} | ({"--html": page} if page else {}))
    from quadsym.runtime import verify
    from quadsym.runtime.plots import verify as verify_plots

    for note in scenario.notes:
        print(f"note: {note}")
    result = verify.verify(frame, scenario, window, effects=not args.no_effects)
    from quadsym.runtime.spec.scenario import PAPER_SCENARIO, is_papers

    papers = is_papers(frame) and Path(scenario.source).resolve() == PAPER_SCENARIO.resolve()
    print(verify.format_table2(result.table, window, paper=papers))
    worst = result.max_difference
    print(
        "largest difference over the whole scenario, full − MuJoCo: "
        + ", ".join(f"{k} {worst[k]:.3g}°" for k in verify.ANGLES)
    )
    floor = result.roundoff_floor
    print(
        "round-off floor (the analytical run against itself, a parameter moved by one ulp): "
        + ", ".join(f"{k} {floor[k]:.3g}°" for k in verify.ANGLES)
    )
    for name, sizes in result.effects.items():
        print(f"effect of {name} ({verify.EFFECTS[name]}): " + ", ".join(f"{k} {sizes[k]:.3g}°" for k in verify.ANGLES))
    for name, why in result.skipped.items():
        print(f"effect of {name} not sized: {why}")
    wall = result.wall_s
    print(
        f"wall time: analytical {wall['analytical_full']:.2f} s, MuJoCo {wall['mujoco']:.1f} s "
        f"for {scenario.duration:g} s of flight"
    )
    verify_plots.figure8(
        result.analytical,
        result.engine,
        plot,
        window,
        f"frame {frame.name}, {scenario.name}: full model against MuJoCo",
    )
    verify_plots.snapshots(
        frame,
        result.engine,
        verify.SNAPSHOT_TIMES,
        pictures,
        f"frame {frame.name}, {scenario.name}: attitude of the physical model (MuJoCo)",
    )
    report = result.report()
    report["figures"] = {"figure8": str(plot), "figure7": str(pictures)}
    if page is not None:
        from quadsym.runtime.replay.html import write_replay
        from quadsym.runtime.replay.results import flight_results

        full, engine = flight_results(result.analytical, "full model"), flight_results(result.engine, "MuJoCo")
        title = f"quadsym verify: frame {frame.name}, {scenario.name}: the full model, MuJoCo as the ghost"
        write_replay(full, page, frame, [("MuJoCo", engine)], label="the full model", title=title)
        report["figures"]["replay"] = str(page)
    verify.write_json_atomically(report, out)
    print(f"report:    {out}\nplot:      {plot}\nsnapshots: {pictures}" + (f"\nreplay:    {page}" if page else ""))
    return 0
