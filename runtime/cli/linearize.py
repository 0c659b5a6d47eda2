"""`quadsym linearize`: the linear model about a trim (A, B, E, C, D), its modes and controllability."""

from __future__ import annotations

import argparse
import math
import time

from quadsym.runtime.cli.trim import solve, trim_arguments
from quadsym.runtime.errors import InputError
from quadsym.runtime.files import check_output

SUFFIXES = (".npz", ".mat", ".json")  # as quadsym.runtime.design.linearize.SUFFIXES (not imported: --help stays fast)


def arguments(parser: argparse.ArgumentParser) -> None:
    trim_arguments(parser)
    parser.add_argument("--out", help="write A, B, E, C, D, the trim and the names to FILE.npz, FILE.mat or FILE.json")


def run(args: argparse.Namespace) -> int:
    out = check_output(args.out, "--out", SUFFIXES) if args.out else None  # before any work
    vehicle, result, _ = solve(args)
    from quadsym.runtime.design.linearize import linearize

    start = time.perf_counter()
    lin = linearize(vehicle, result)
    wall = time.perf_counter() - start
    print(f"trim of {result.describe()}")
    print(
        f"attitude: roll {math.degrees(result.roll):.4f}°, pitch {math.degrees(result.pitch):.4f}°; commands "
        + ", ".join(f"{c:.5f}" for c in result.u)
        + f"; residual {result.residual:.3g}"
    )
    n = len(lin.state_names)
    print(
        f"linearised in {wall * 1e3:.2f} ms: {n} states, {len(lin.input_names)} inputs, {len(lin.output_names)} outputs"
    )
    print(lin.modes_table())
    rank, _ = lin.controllability()
    line = f"controllability rank: {rank} of {n} (from the commands)"
    if rank < n:
        line += "; not reached: " + "; ".join(", ".join(d[:3]) for d in lin.unreached())
    print(line)
    if out is not None:
        try:
            lin.save(out)
        except OSError as exc:
            raise InputError(f"argument --out {out}", "--out", f"cannot be written ({exc.strerror})") from None
        print(f"linearisation: {out}")
    return 0
