"""`quadsym generate --real float`: the C of every model and bundled law in single precision, for flight-controller
microcontrollers. The same API and header as the double build (generated/), every real a float; only the C is
written (the runtime flies the double build: its manifest, .casadi files and MJCF stay there)."""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path

from quadsym.derive.codegen.backends import Files
from quadsym.derive.codegen.backends.c.backend import render as render_c
from quadsym.derive.codegen.context import build_context
from quadsym.derive.codegen.emit import BACKENDS, install, law_settings
from quadsym.derive.codegen.law import law_context
from quadsym.derive.model import derive_model
from quadsym.runtime.control.law import DEFAULT_PERIOD
from quadsym.runtime.control.laws import BUNDLED, bundled
from quadsym.runtime.spec.frame import Frame
from quadsym.runtime.spec.options import ModelOptions
from quadsym.runtime.spec.scenario import Scenario


def render_real(
    frame: Frame,
    options: ModelOptions,
    real: str,
    scenario: Scenario | None = None,
    laws: Iterable[str] = BUNDLED,
) -> Files:
    """One model's C and, in a subfolder each, the laws' (every bundled one by default), in the real type `real`."""
    ctx = build_context(derive_model(frame, options))
    model_files: Files = {}
    for backend in BACKENDS:  # the double model's files: a law is built from its manifest and .casadi files
        model_files.update(backend.render(ctx, dict(model_files)))
    files = render_c(ctx, {}, real)
    for name in laws:
        law = law_context(bundled(name), model_files, law_settings(name, scenario), DEFAULT_PERIOD)
        files |= {f"{name}/{file}": data for file, data in render_c(law, {}, real).items()}
    return files


def generate(
    frame: Frame, options: Iterable[ModelOptions], out: Path, real: str, scenario: Scenario | None = None
) -> list[Path]:
    """Render every variant first, then put each folder in place whole (as the double build is)."""
    rendered = {o.folder_name(frame.name): render_real(frame, o, real, scenario) for o in options}
    out.mkdir(parents=True, exist_ok=True)
    return [install(files, out / name) for name, files in rendered.items()]


def check(
    frame: Frame, options: Iterable[ModelOptions], out: Path, real: str, scenario: Scenario | None = None
) -> list[str]:
    """The files of `out` that differ from a fresh generation in the real type, each with what is wrong."""
    differ: list[str] = []
    for o in options:
        folder = out / o.folder_name(frame.name)
        files = render_real(frame, o, real, scenario)
        present = {p.relative_to(folder).as_posix() for p in folder.rglob("*") if p.is_file()}  # none if missing
        for name, data in sorted(files.items()):
            path = folder / name
            if not path.is_file():
                differ.append(f"missing: {path}")
            elif path.read_bytes() != data:
                differ.append(f"out of date: {path}")
        differ += [f"not generated: {folder / extra}" for extra in sorted(present - set(files))]
    return differ
