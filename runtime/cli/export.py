"""`quadsym export fmu`: a vehicle's generated C as an FMI 2.0 FMU (co-simulation or model exchange)."""

from __future__ import annotations

import argparse

from quadsym.runtime.spec.options import Variant


def arguments(parser: argparse.ArgumentParser) -> None:
    targets = parser.add_subparsers(dest="target", required=True, metavar="TARGET")
    fmu = targets.add_parser(
        "fmu",
        help="an FMI 2.0 Functional Mock-up Unit (binaries/linux64 and sources/)",
        description="an FMI 2.0 Functional Mock-up Unit from the frame's generated C: model exchange (the dynamics"
        " for the importer's integrator) or co-simulation (fixed-step Runge-Kutta inside doStep, optionally with a"
        " bundled control law closing the loop at its period)",
    )
    fmu.add_argument("frame", nargs="?", help="frame TOML file, or a bundled frame by name (default: paper)")
    fmu.add_argument("--model", choices=[v.value for v in Variant], default="full", help="model variant, default full")
    fmu.add_argument("--kind", default="cs", help="cs (co-simulation, default) or me (model exchange)")
    fmu.add_argument(
        "--law", default=None, help="co-simulation only: a bundled control law inside the FMU (paper, ...)"
    )
    fmu.add_argument("--out", default=None, metavar="VEHICLE.fmu", help="default: <model>[_<law>]_<kind>.fmu here")


def run(args: argparse.Namespace) -> int:
    from quadsym.runtime.errors import InputError
    from quadsym.runtime.export.fmu import KINDS, check_fmu_path, default_name, export_fmu
    from quadsym.runtime.vehicle.vehicle import Vehicle

    if args.kind not in KINDS:  # before loading anything
        raise InputError(f"argument --kind {args.kind}", "--kind", "must be cs (co-simulation) or me (model exchange)")
    if args.out is not None:
        check_fmu_path(args.out)
    vehicle = Vehicle.load(args.frame, Variant(args.model))
    result = export_fmu(vehicle, args.kind, args.law, args.out or default_name(vehicle, args.kind, args.law))
    what = "model exchange" if result.kind == "me" else "co-simulation"
    print(
        f"wrote {result.path}: {result.identifier}, FMI 2.0 {what}, {result.variables} variables,"
        f" built in {result.build_seconds:.2f} s"
    )
    return 0
