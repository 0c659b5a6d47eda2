"""`quadsym derive` and `quadsym generate`. Importing this module imports no SymPy: the handlers do."""

from __future__ import annotations

import argparse
import time
from pathlib import Path
from typing import TYPE_CHECKING

from quadsym.derive import require_sympy
from quadsym.runtime.errors import InputError
from quadsym.runtime.files import check_output, check_writable
from quadsym.runtime.spec.options import ModelOptions, Variant

if TYPE_CHECKING:
    from quadsym.runtime.spec.frame import Frame
    from quadsym.runtime.spec.scenario import Scenario

VARIANTS = [v.value for v in Variant]


def add_model_argument(parser: argparse.ArgumentParser, default: str | None = "full") -> None:
    help_text = f"model variant (docs/conventions.md, 'Model variants'), default {default or 'both'}"
    parser.add_argument("--model", choices=VARIANTS, default=default, help=help_text)


def derive_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("frame", nargs="?", help="frame TOML file, or a bundled frame by name (default: paper)")
    add_model_argument(parser)
    parser.add_argument("--doc", help="also write the model's equations to FILE.md or FILE.tex")


def run_derive(args: argparse.Namespace) -> int:
    from quadsym.derive.codegen.backends.doc import TEMPLATES_BY_SUFFIX
    from quadsym.runtime.spec.frame import load_frame

    doc = check_output(args.doc, "--doc", TEMPLATES_BY_SUFFIX) if args.doc else None
    frame = load_frame(args.frame)
    require_sympy()
    from quadsym.derive.model import derive_model
    from quadsym.derive.summary import summary

    model = derive_model(frame, Variant(args.model))
    print(summary(model))
    if doc is not None:
        from quadsym.derive.codegen.backends.doc.backend import render
        from quadsym.runtime.files import atomic_write_text

        atomic_write_text(doc, render(model, doc.suffix.lower()))
        print(f"equations: {doc}")
    return 0


def generate_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "frame", nargs="?", help="frame TOML file or bundled name (default: every bundled frame, into generated/)"
    )
    add_model_argument(parser, default=None)
    parser.add_argument(
        "--out",
        default=None,
        help="output folder (default: the package's generated/ for the bundled frame, else ./generated)",
    )
    parser.add_argument("--scenario", help="scenario whose gains become the C defaults (default: the paper's)")
    parser.add_argument(
        "--check",
        action="store_true",
        help="write nothing; exit 1 naming the files that differ from a fresh generation",
    )
    parser.add_argument(
        "--real",
        default="double",
        help="the C's real type: double (default, generated/) or float, single-precision C for microcontrollers"
        " (only the C, into --out, default ./generated_float; docs/float_c.md)",
    )


def _out(args: argparse.Namespace, bundled: bool) -> Path:
    from quadsym.runtime.spec.structure import GENERATED

    single = args.real != "double"
    default = Path("generated_float") if single else GENERATED if bundled else Path("generated")
    out = Path(args.out) if args.out else default
    source = f"argument --out {out}"
    if single and out.resolve() == GENERATED.resolve():
        raise InputError(source, "--out", "is the double build's generated/: choose another folder for --real float")
    if out.exists() and not out.is_dir():
        raise InputError(source, "--out", "is a file, not a folder")
    if not args.check:
        check_writable(out, source, "--out")
    if not bundled and out.resolve() == GENERATED.resolve():
        raise InputError(source, "--out", "is the bundled frame's generated/: choose another folder")
    return out


def _hint(args: argparse.Namespace) -> str:
    words = ["quadsym", "generate"]
    words += [args.frame] if args.frame else []
    words += ["--out", args.out] if args.out else []
    words += ["--model", args.model] if args.model else []
    words += ["--scenario", args.scenario] if args.scenario else []
    words += ["--real", args.real] if args.real != "double" else []
    return " ".join(words)


def run_generate(args: argparse.Namespace) -> int:
    from quadsym.runtime.spec.frame import bundled_frames, load_frame
    from quadsym.runtime.spec.scenario import default_scenario, load_scenario
    from quadsym.runtime.spec.structure import is_bundled

    if args.real not in ("double", "float"):
        raise InputError(f"argument --real {args.real}", "--real", "must be double or float")
    frames = [load_frame(args.frame)] if args.frame else [load_frame(path) for path in bundled_frames()]
    scenarios = {f.name: load_scenario(args.scenario or default_scenario(f)) for f in frames}
    bundled = all(is_bundled(f) for f in frames) and not args.out
    out = _out(args, all(is_bundled(f) for f in frames))
    options = [ModelOptions(Variant(args.model))] if args.model else [ModelOptions(v) for v in Variant]
    require_sympy()
    from quadsym.derive.codegen import emit

    if args.real != "double":
        return _generate_real(args, frames, options, out, scenarios)
    if args.check:
        differ = [line for f in frames for line in emit.check(f, options, out, scenarios[f.name])]
        differ += emit.check_documents() if bundled else []
        for line in differ:
            print(line)
        if differ:
            print(f"regenerate with: {_hint(args)}")
            return 1
        print(f"{out}: in sync")
        return 0
    start = time.perf_counter()
    try:
        written = [path for f in frames for path in emit.generate(f, options, out, scenarios[f.name])]
    except (NotADirectoryError, FileExistsError, PermissionError) as exc:
        raise InputError(f"argument --out {out}", "--out", f"cannot write there ({exc.strerror})") from None
    written += emit.write_documents() if bundled else []
    for folder in written:
        print(f"wrote {folder}")
    print(f"generated in {time.perf_counter() - start:.2f} s")
    return 0


def _generate_real(
    args: argparse.Namespace,
    frames: list[Frame],
    options: list[ModelOptions],
    out: Path,
    scenarios: dict[str, Scenario],
) -> int:
    """--real float: only the C of each model and law, in single precision (derive/codegen/backends/c/single.py)."""
    from quadsym.derive.codegen.backends.c import single

    if args.check:
        differ = [line for f in frames for line in single.check(f, options, out, args.real, scenarios[f.name])]
        for line in differ:
            print(line)
        if differ:
            print(f"regenerate with: {_hint(args)}")
            return 1
        print(f"{out}: in sync")
        return 0
    start = time.perf_counter()
    try:
        written = [path for f in frames for path in single.generate(f, options, out, args.real, scenarios[f.name])]
    except (NotADirectoryError, FileExistsError, PermissionError) as exc:
        raise InputError(f"argument --out {out}", "--out", f"cannot write there ({exc.strerror})") from None
    for folder in written:
        print(f"wrote {folder} ({args.real})")
    print(f"generated in {time.perf_counter() - start:.2f} s")
    return 0
