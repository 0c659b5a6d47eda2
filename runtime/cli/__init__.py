"""The `quadsym` command: subcommands imported only when chosen, so that `--help` stays fast."""

from __future__ import annotations

import argparse
import importlib
import sys
import warnings
from dataclasses import dataclass
from typing import NoReturn

from quadsym.runtime import __version__
from quadsym.runtime.errors import QuadsymError

DESCRIPTION = (
    "Derive a multirotor's nonlinear dynamics symbolically from a frame file, emit them as CasADi functions and "
    "dependency-free C, and fly them: the paper's scenario, open-loop inputs, and a check against MuJoCo. "
    "Conventions and file formats: docs/ in the repository."
)


@dataclass(frozen=True)
class Command:
    module: str
    arguments: str  # the function that adds the subcommand's arguments
    run: str  # the function that runs it
    help: str


COMMANDS = {
    "derive": Command(
        "quadsym.derive.cli", "derive_arguments", "run_derive", "derive the equations for a frame and print a summary"
    ),
    "generate": Command(
        "quadsym.derive.cli",
        "generate_arguments",
        "run_generate",
        "emit CasADi functions, C sources, MJCF and manifest.json for a frame",
    ),
    "simulate": Command(
        "quadsym.runtime.cli.simulate",
        "arguments",
        "run",
        "fly a scenario (default: the paper's) or replay ESC commands",
    ),
    "verify": Command(
        "quadsym.runtime.cli.verify",
        "arguments",
        "run",
        "check the analytical model against MuJoCo on a scenario (Table 2, Fig. 8)",
    ),
    "trim": Command(
        "quadsym.runtime.cli.trim",
        "arguments",
        "run",
        "find a steady flight of the full model: hover, forward flight, climb, a coordinated turn, in wind",
    ),
    "linearize": Command(
        "quadsym.runtime.cli.linearize",
        "arguments",
        "run",
        "linearise the model about a trim: A, B, E, C, D, the modes and the controllability rank",
    ),
    "fit": Command(
        "quadsym.runtime.cli.fit",
        "arguments",
        "run",
        "fit a vehicle's numbers from measurements: a thrust stand's k_F, k_m, command map and motor → a frame",
    ),
    "sweep": Command(
        "quadsym.runtime.cli.sweep",
        "arguments",
        "run",
        "fly a study: many runs with dispersed numbers and disturbances, locally or on a Dask cluster",
    ),
    "export": Command(
        "quadsym.runtime.cli.export",
        "arguments",
        "run",
        "export the generated C for other tools: an FMI 2.0 FMU (co-simulation or model exchange)",
    ),
    "replay3d": Command(
        "quadsym.runtime.cli.replay",
        "arguments",
        "run",
        "write a results CSV as one self-contained HTML page that plays the flight in 3D in a browser",
    ),
    "sitl": Command(
        "quadsym.runtime.cli.sitl",
        "arguments",
        "run",
        "let an autopilot fly the model over its simulator protocol: ArduPilot's JSON backend, Betaflight's SITL",
    ),
}


class Parser(argparse.ArgumentParser):
    """argparse's parser whose errors are one line (the command and what is wrong) and exit 2, as every other bad
    input's; --help still prints the usage."""

    def error(self, message: str) -> NoReturn:
        self.exit(2, f"{self.prog}: {' '.join(message.split())} (see {self.prog} --help)\n")


def parser(chosen: str | None = None) -> argparse.ArgumentParser:
    """The parser, with the arguments of the chosen subcommand only (the others list their help line)."""
    top = Parser(prog="quadsym", description=DESCRIPTION)
    top.add_argument("--version", action="version", version=f"quadsym {__version__}")
    sub = top.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for name, command in COMMANDS.items():
        p = sub.add_parser(name, help=command.help, description=command.help)
        if name == chosen:
            module = importlib.import_module(command.module)
            getattr(module, command.arguments)(p)
            p.set_defaults(handler=getattr(module, command.run))
    return top


def _note(message: Warning | str, category: type[Warning], *_: object, **__: object) -> None:
    """A warning as the commands print their other notes: one line, without the source file and line."""
    print(f"note: {message}")


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    chosen = next((a for a in argv if not a.startswith("-")), None)
    try:
        args = parser(chosen if chosen in COMMANDS else None).parse_args(argv)
        with warnings.catch_warnings():
            warnings.showwarning = _note
            return args.handler(args)
    except QuadsymError as exc:
        label = "error" if exc.exit_status == 2 else "the run failed"
        print(f"quadsym: {label}: {exc}", file=sys.stderr)
        return exc.exit_status
    except KeyboardInterrupt:
        print(file=sys.stderr)
        return 130
