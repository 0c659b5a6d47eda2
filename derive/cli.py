"""`quadsym derive` and `quadsym generate`."""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from quadsym.derive.errors import InputError
from quadsym.derive.files import atomic_write_text, check_output
from quadsym.derive.frame import PAPER_FRAME, load_frame
from quadsym.derive.model import derive_model
from quadsym.derive.model_variant import Variant

GENERATED = Path(__file__).resolve().parent.parent / "generated"


def add_model_argument(parser: argparse.ArgumentParser, default: str = "full") -> None:
    parser.add_argument(
        "--model",
        choices=[v.value for v in Variant],
        default=default,
        help=f"model variant (conventions.md §4), default {default}",
    )


def register(sub: argparse._SubParsersAction) -> None:
    derive = sub.add_parser("derive", help="derive the equations for a frame and print a summary")
    derive.add_argument("frame", nargs="?", help="frame TOML file (default: the paper's frame)")
    add_model_argument(derive)
    derive.add_argument("--doc", help="also write the model's equations to FILE.md or FILE.tex")
    derive.set_defaults(handler=run_derive)
    register_generate(sub)


def run_derive(args: argparse.Namespace) -> int:
    from quadsym.derive.summary import summary

    doc = check_output(args.doc, "--doc", (".md", ".tex")) if args.doc else None
    model = derive_model(load_frame(args.frame), Variant(args.model))
    print(summary(model))
    if doc is not None:
        from quadsym.derive.codegen.doc.printer import render

        atomic_write_text(doc, render(model, doc.suffix.lower()))
        print(f"equations: {doc}")
    return 0


def register_generate(sub: argparse._SubParsersAction) -> None:
    gen = sub.add_parser("generate", help="emit CasADi functions, C sources and manifest.json for a frame")
    gen.add_argument("frame", nargs="?", help="frame TOML file (default: the paper's frame)")
    gen.add_argument("--model", choices=[v.value for v in Variant], help="one variant (default: both)")
    gen.add_argument(
        "--out",
        default=None,
        help="output folder (default: the package's generated/ for the paper frame, else ./generated)",
    )
    gen.add_argument(
        "--check",
        action="store_true",
        help="write nothing; exit 1 naming the files that differ from a fresh generation",
    )
    gen.set_defaults(handler=run_generate)


def run_generate(args: argparse.Namespace) -> int:
    from quadsym.derive.codegen import emit

    variants = [Variant(args.model)] if args.model else list(Variant)
    bundled = args.frame is None or Path(args.frame).resolve() == PAPER_FRAME.resolve()
    out = Path(args.out) if args.out else (GENERATED if bundled else Path("generated"))
    if out.exists() and not out.is_dir():
        raise InputError(f"argument --out {out}", "--out", "is a file, not a folder")
    if not bundled and out.resolve() == GENERATED.resolve():
        raise InputError(f"argument --out {out}", "--out", "is the bundled frame's generated/: choose another folder")
    if args.check:
        differ = emit.check(args.frame, variants, out)
        for path in differ:
            print(f"out of date: {path}")
        if differ:
            print("regenerate with: quadsym generate" + (f" {args.frame}" if args.frame else ""))
            return 1
        print(f"{out}: in sync")
        return 0
    start = time.perf_counter()
    try:
        written = emit.generate(args.frame, variants, out)
    except (NotADirectoryError, FileExistsError, PermissionError) as exc:
        raise InputError(f"argument --out {out}", "--out", f"cannot write there ({exc.strerror})") from None
    for folder in written:
        print(f"wrote {folder}")
    print(f"generated in {time.perf_counter() - start:.2f} s")
    return 0
