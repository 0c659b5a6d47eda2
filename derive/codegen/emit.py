"""Write every emitted file for a frame in one pass, atomically; compare a folder with a fresh run."""

from __future__ import annotations

import os
import shutil
import tempfile
from collections.abc import Iterable
from pathlib import Path

import casadi as ca
import jinja2
import sympy as sp

from quadsym.derive import __version__, controller
from quadsym.derive.codegen.c import printer as c_printer
from quadsym.derive.codegen.c.config import BUILD_FLAGS, STRICT_FLAGS, CConfig
from quadsym.derive.codegen.functions import build_functions
from quadsym.derive.files import default_mode
from quadsym.derive.frame import Frame, load_frame
from quadsym.derive.model import SymbolicModel, derive_model
from quadsym.derive.model_variant import Variant

HERE = Path(__file__).parent
C_ONLY_IN_TEMPLATE = {"step"}  # the C step is the template's RK4 over `dynamics`


def _environment(folder: Path) -> jinja2.Environment:
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(folder),
        keep_trailing_newline=True,
        undefined=jinja2.StrictUndefined,
        trim_blocks=False,
        autoescape=False,
    )
    env.filters["c_double"] = lambda v: repr(float(v))
    return env


def folder_name(frame: Frame, variant: Variant) -> str:
    return f"{frame.name}_{variant.value}"


def render(model: SymbolicModel) -> dict[str, bytes]:
    """Every file of one model, by name."""
    config = CConfig(folder_name(model.frame, model.variant))
    functions = build_functions(model)
    kernel_code, kernels = c_printer.kernels(
        {k: (v.function, v.doc) for k, v in functions.items() if k not in C_ONLY_IN_TEMPLATE}, config
    )
    context = {
        "version": __version__,
        "casadi_version": ca.__version__,
        "sympy_version": sp.__version__,
        "title": f"{model.variant.value} model of frame '{model.frame.name}'",
        "frame_name": model.frame.name,
        "frame_file": Path(model.frame.source).name,
        "frame_sha256": model.frame.sha256,
        "variant": model.variant.value,
        "prefix": config.prefix,
        "macro": config.macro,
        "header": config.header,
        "source": config.source,
        "flags": list(BUILD_FLAGS),
        "strict_flags": list(STRICT_FLAGS),
        "nx": len(model.states),
        "nu": len(model.inputs),
        "np": len(model.params.quantities),
        "states": model.states,
        "inputs": model.inputs,
        "params": model.params.quantities,
        "defaults": model.defaults,
        "kernels": kernels,
        "kernel_code": kernel_code,
        "gains": controller.GAINS,
        "nxc": len(controller.CONTROLLER_STATES),
        "nref": len(controller.REFERENCES),
        "nk": len(controller.GAINS),
        "controller_states": controller.CONTROLLER_STATES,
        "references": controller.REFERENCES,
        "functions": [_describe(name, e.function, e.doc) for name, e in functions.items()],
    }
    c_env = _environment(HERE / "c" / "templates")
    files = {
        config.header: c_env.get_template("model.h.j2").render(context).encode(),
        config.source: c_env.get_template("model.c.j2").render(context).encode(),
        "manifest.json": _environment(HERE / "templates").get_template("manifest.json.j2").render(context).encode(),
    }
    with tempfile.TemporaryDirectory() as tmp:
        for name, emitted in functions.items():
            path = Path(tmp) / f"{name}.casadi"
            emitted.function.save(str(path))  # the format casadi.Function.load reads
            files[path.name] = path.read_bytes()
    return files


def _describe(name: str, function: ca.Function, doc: str) -> dict[str, object]:
    def io(names: list[str], sizes: list[tuple[int, int]]) -> list[dict[str, object]]:
        return [{"name": n, "shape": list(s)} for n, s in zip(names, sizes, strict=True)]

    return {
        "name": name,
        "doc": doc,
        "inputs": io(function.name_in(), [function.size_in(i) for i in range(function.n_in())]),
        "outputs": io(function.name_out(), [function.size_out(i) for i in range(function.n_out())]),
    }


def render_frame(frame: Frame, variants: Iterable[Variant]) -> dict[str, dict[str, bytes]]:
    return {folder_name(frame, v): render(derive_model(frame, v)) for v in variants}


def _write_folder(files: dict[str, bytes], folder: Path) -> None:
    folder.mkdir(parents=True, mode=default_mode(directory=True))
    for name, content in sorted(files.items()):
        (folder / name).write_bytes(content)


def generate(frame_path: str | Path | None, variants: Iterable[Variant], out: Path) -> list[Path]:
    """Render everything first; only then swap each model's folder in with renames."""
    rendered = render_frame(load_frame(frame_path), variants)
    out.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(prefix=".quadsym-", dir=out))
    written = []
    try:
        for name, files in rendered.items():
            _write_folder(files, staging / name)
        for name in rendered:
            target, old = out / name, staging / f"{name}.old"
            if target.exists():
                os.replace(target, old)
            os.replace(staging / name, target)
            written.append(target)
    finally:
        shutil.rmtree(staging, ignore_errors=True)
    return written


def check(frame_path: str | Path | None, variants: Iterable[Variant], out: Path) -> list[str]:
    """Files of `out` that differ from a fresh generation (missing and extra ones too)."""
    differ: list[str] = []
    for name, files in render_frame(load_frame(frame_path), variants).items():
        folder = out / name
        present = {p.name for p in folder.iterdir()} if folder.is_dir() else set()
        for file, content in sorted(files.items()):
            path = folder / file
            if not path.is_file() or path.read_bytes() != content:
                differ.append(str(path))
        differ += [str(folder / extra) for extra in sorted(present - set(files))]
    return differ
