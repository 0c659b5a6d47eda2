"""Write every target of a model in one pass, atomically; compare a folder with a fresh generation."""

from __future__ import annotations

import shutil
from collections.abc import Iterable
from pathlib import Path

from quadsym.derive.codegen.backends import Backend, Files
from quadsym.derive.codegen.backends.c.backend import BACKEND as C
from quadsym.derive.codegen.backends.casadi.backend import BACKEND as CASADI
from quadsym.derive.codegen.backends.manifest.backend import BACKEND as MANIFEST
from quadsym.derive.codegen.backends.mjcf.backend import BACKEND as MJCF
from quadsym.derive.codegen.backends.reference import backend as reference
from quadsym.derive.codegen.backends.reference.backend import FILE as REFERENCE_FILE
from quadsym.derive.codegen.backends.reference.backend import REPOSITORY_DOCS
from quadsym.derive.codegen.context import build_context
from quadsym.derive.model import SymbolicModel, derive_model
from quadsym.runtime.control.law import DEFAULT_PERIOD
from quadsym.runtime.control.laws import BUNDLED, bundled
from quadsym.runtime.files import (
    atomic_write_bytes,
    default_mode,
    folder_lock,
    install_folder,
    recover_folder,
    staging_folder,
)
from quadsym.runtime.spec.frame import Frame
from quadsym.runtime.spec.options import ModelOptions
from quadsym.runtime.spec.scenario import Scenario

BACKENDS: tuple[Backend, ...] = (CASADI, C, MJCF, MANIFEST)  # the manifest last: it records the others' hashes


def render_model(model: SymbolicModel) -> Files:
    """Every file of one model's own folder, by name."""
    ctx = build_context(model)
    files: Files = {}
    for backend in BACKENDS:
        files.update(backend.render(ctx, dict(files)))
    return files


def law_settings(name: str, scenario: Scenario | None) -> dict[str, float]:
    """A bundled law's scenario keys for its default gains: the scenario's where it flies that law."""
    law = bundled(name)
    given = scenario.gains if scenario is not None and scenario.control.name == name else {}
    return law.settings(given)


def render(model: SymbolicModel, scenario: Scenario | None = None) -> Files:
    """A model's files and, in a subfolder each, those of every bundled law beside it."""
    from quadsym.derive.codegen.law import render_law

    files = render_model(model)
    for name in BUNDLED:
        law_files = render_law(bundled(name), files, law_settings(name, scenario), DEFAULT_PERIOD)
        files |= {f"{name}/{file}": data for file, data in law_files.items()}
    return files


def render_frame(frame: Frame, options: Iterable[ModelOptions], scenario: Scenario | None = None) -> dict[str, Files]:
    return {o.folder_name(frame.name): render(derive_model(frame, o), scenario) for o in options}


def write_folder(files: Files, folder: Path) -> None:
    folder.mkdir(parents=True, mode=default_mode(directory=True))
    for name, content in sorted(files.items()):
        path = folder / name
        if not path.parent.is_dir():
            path.parent.mkdir(parents=True, mode=default_mode(directory=True))
        path.write_bytes(content)
        path.chmod(default_mode())


def install(files: Files, target: Path) -> Path:
    """Put one model's files at `target` whole: staged beside it, then swapped in under a lock."""
    with folder_lock(target.parent):
        recover_folder(target)
        staging = staging_folder(target.parent, target.name)
        try:
            write_folder(files, staging / "model")
            staging.chmod(default_mode(directory=True))
            install_folder(staging / "model", target)
        finally:
            shutil.rmtree(staging, ignore_errors=True)
    return target


def generate(frame: Frame, options: Iterable[ModelOptions], out: Path, scenario: Scenario | None = None) -> list[Path]:
    """Render everything first; only then swap each model's folder in."""
    rendered = render_frame(frame, options, scenario)
    out.mkdir(parents=True, exist_ok=True)
    return [install(files, out / name) for name, files in rendered.items()]


def documents() -> dict[Path, bytes]:
    """What the bundled frame's generation also writes: the reference page, in the checkout's docs/."""
    if not REPOSITORY_DOCS.is_dir():
        return {}
    return {REPOSITORY_DOCS / REFERENCE_FILE: reference.render().encode()}


def write_documents() -> list[Path]:
    return [atomic_write_bytes(path, data) for path, data in documents().items()]


def check_documents() -> list[str]:
    return [
        f"out of date: {path}" for path, data in documents().items() if not path.is_file() or path.read_bytes() != data
    ]


def check(frame: Frame, options: Iterable[ModelOptions], out: Path, scenario: Scenario | None = None) -> list[str]:
    """Files of `out` that differ from a fresh generation, each with what is wrong (missing, differs, extra)."""
    differ: list[str] = []
    for name, files in render_frame(frame, options, scenario).items():
        folder = out / name
        present = (
            {
                p.relative_to(folder).as_posix()
                for p in folder.rglob("*")
                if p.is_file() and "__pycache__" not in p.parts
            }
            if folder.is_dir()
            else set()
        )
        for file, content in sorted(files.items()):
            path = folder / file
            if not path.is_file():
                differ.append(f"missing: {path}")
            elif path.read_bytes() != content:
                differ.append(f"out of date: {path}")
        differ += [f"not generated: {folder / extra}" for extra in sorted(present - set(files))]
    return differ
