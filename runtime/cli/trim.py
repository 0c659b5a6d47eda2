"""`quadsym trim`: the steady flight of the full model (level, climbing, turning, in wind) for a frame."""

from __future__ import annotations

import argparse
import math
import time
from typing import TYPE_CHECKING, Any

from quadsym.runtime.errors import InputError
from quadsym.runtime.spec.options import Variant

if TYPE_CHECKING:
    from quadsym.runtime.design.trim import Trim
    from quadsym.runtime.vehicle.vehicle import Vehicle


def trim_arguments(parser: argparse.ArgumentParser) -> None:
    """FRAME, --model and the flight condition: shared by `trim` and `linearize`."""
    parser.add_argument("frame", nargs="?", help="frame TOML file, or a bundled frame by name (default: paper)")
    parser.add_argument(
        "--model", choices=[v.value for v in Variant], default="full", help="model variant, default full"
    )
    parser.add_argument("--speed", type=float, default=0.0, help="m/s over the ground along the heading (default 0)")
    parser.add_argument("--climb", type=float, default=0.0, help="m/s, up (default 0)")
    parser.add_argument(
        "--turn-rate", type=float, default=0.0, help="deg/s about world z, > 0 counter-clockwise seen from above"
    )
    parser.add_argument(
        "--wind", default="0,0,0", metavar="WX,WY,WZ", help="world wind in m/s, east, north, up (default 0,0,0)"
    )
    parser.add_argument("--yaw", type=float, default=0.0, metavar="DEG", help="heading in degrees (default 0: east)")
    parser.add_argument("--altitude", type=float, default=None, help="m above the ground (default 10)")


def arguments(parser: argparse.ArgumentParser) -> None:
    trim_arguments(parser)


def parse_wind(text: str) -> tuple[float, float, float]:
    source = f"argument --wind {text}"
    parts = text.split(",")
    try:
        values = tuple(float(p) for p in parts)
    except ValueError:
        values = ()
    if len(values) != 3 or not all(math.isfinite(v) for v in values):
        raise InputError(source, "--wind", "must be three finite numbers WX,WY,WZ in m/s (e.g. 3,0,0)")
    return values  # type: ignore[return-value]


def trim_settings(args: argparse.Namespace) -> dict[str, Any]:
    """The keyword arguments of design.trim from the command line (angles to radians), checked."""
    from quadsym.runtime.design.trim import DEFAULT_ALTITUDE

    altitude = DEFAULT_ALTITUDE if args.altitude is None else args.altitude
    for flag, value in (
        ("--speed", args.speed),
        ("--climb", args.climb),
        ("--turn-rate", args.turn_rate),
        ("--yaw", args.yaw),
        ("--altitude", altitude),
    ):
        if not math.isfinite(value):
            raise InputError(f"argument {flag} {value}", flag, "must be a finite number")
    if altitude < 0:
        raise InputError(f"argument --altitude {altitude:g}", "--altitude", "must be ≥ 0 m (above the ground)")
    return {
        "speed": args.speed,
        "climb": args.climb,
        "turn_rate": math.radians(args.turn_rate),
        "wind": parse_wind(args.wind),
        "yaw": math.radians(args.yaw),
        "altitude": altitude,
    }


def load_vehicle(args: argparse.Namespace) -> Vehicle:
    from quadsym.runtime.vehicle.vehicle import Vehicle

    return Vehicle.load(args.frame, Variant(args.model))


def notes(vehicle: Vehicle, settings: dict[str, Any]) -> list[str]:
    """What the user may not expect: a frame without air loads flies every speed and wind as it hovers."""
    moving = settings["speed"] or settings["climb"] or any(settings["wind"])
    if moving and "k_d" not in vehicle.group("p"):
        name = vehicle.frame.name if vehicle.frame is not None else "this model"
        return [f"{name} has no [aerodynamics]: speed, climb and wind do not enter its dynamics"]
    return []


def solve(args: argparse.Namespace) -> tuple[Vehicle, Trim, float]:
    """Check the options, load the vehicle and trim it: (vehicle, trim, seconds the trim took)."""
    from quadsym.runtime.design.trim import trim

    settings = trim_settings(args)
    vehicle = load_vehicle(args)
    for note in notes(vehicle, settings):
        print(f"note: {note}")
    start = time.perf_counter()
    result = trim(vehicle, **settings)
    return vehicle, result, time.perf_counter() - start


def run(args: argparse.Namespace) -> int:
    _, result, wall = solve(args)
    print(result.table())
    print(f"trimmed in {wall * 1e3:.1f} ms")
    return 0
