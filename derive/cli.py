"""`quadsym derive` and `quadsym generate`."""

from __future__ import annotations

import argparse

from quadsym.derive.frame import load_frame
from quadsym.derive.model import derive_model
from quadsym.derive.model_variant import Variant


def add_model_argument(parser: argparse.ArgumentParser, default: str = "full") -> None:
    parser.add_argument("--model", choices=[v.value for v in Variant], default=default,
                        help=f"model variant (conventions.md §4), default {default}")


def register(sub: argparse._SubParsersAction) -> None:
    derive = sub.add_parser("derive", help="derive the equations for a frame and print a summary")
    derive.add_argument("frame", nargs="?", help="frame TOML file (default: the paper's frame)")
    add_model_argument(derive)
    derive.set_defaults(handler=run_derive)


def run_derive(args: argparse.Namespace) -> int:
    from quadsym.derive.summary import summary

    model = derive_model(load_frame(args.frame), Variant(args.model))
    print(summary(model))
    return 0
