"""`quadsym replay3d`: a results CSV as one self-contained HTML page that plays the flight in 3D."""

from __future__ import annotations

import argparse
from pathlib import Path

from quadsym.runtime.files import check_output, check_outputs


def arguments(cmd: argparse.ArgumentParser) -> None:
    cmd.add_argument("results", help="results CSV written by quadsym simulate (or sitl), with its .json beside it")
    cmd.add_argument(
        "--frame", help="frame TOML file or bundled name (default: the frame the CSV's .json sidecar names)"
    )
    cmd.add_argument("--out", help="HTML file to write (default: the CSV's name with .html)")
    cmd.add_argument(
        "--ghost", action="append", default=[], metavar="OTHER.csv",
        help="another flight of the same frame drawn beside it (its path, and a translucent vehicle); repeatable",
    )  # fmt: skip


def run(args: argparse.Namespace) -> int:
    from quadsym.runtime.replay.html import write_replay
    from quadsym.runtime.replay.results import read_results

    csv = Path(args.results)
    out = check_output(args.out or csv.with_suffix(".html"), "--out", (".html", ".htm"))
    ghosts = {f"--ghost {g}": g for g in args.ghost}
    check_outputs({"--out": out}, {"the results CSV": csv, "the frame": args.frame, **ghosts})
    others = [(Path(g).stem, read_results(g)) for g in args.ghost]
    write_replay(csv, out, args.frame, others, label=csv.stem)
    print(f"replay: {out} ({out.stat().st_size / 1e6:.2f} MB; open it in a browser, no network needed)")
    return 0
