"""The `quadsym` command."""

from __future__ import annotations

import argparse
import sys

from quadsym.derive import cli as derive_cli
from quadsym.derive.errors import InputError
from quadsym.runtime import cli_simulate, cli_verify
from quadsym.runtime.errors import SimulationError


def parser() -> argparse.ArgumentParser:
    top = argparse.ArgumentParser(prog="quadsym", description=__doc__)
    sub = top.add_subparsers(dest="command", required=True)
    derive_cli.register(sub)
    cli_simulate.register(sub)
    cli_verify.register(sub)
    return top


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    try:
        return args.handler(args)
    except InputError as exc:
        print(f"quadsym: error: {exc}", file=sys.stderr)
        return 2
    except SimulationError as exc:
        print(f"quadsym: the run failed: {exc}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
