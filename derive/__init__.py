"""Frame file → symbolic model → emitted code. SymPy lives here and nowhere else.

`generate_model` and `generate_law` are the entry points the runtime is handed (to generate a frame structure or
a control law it has not cached); importing this package imports no SymPy, and a law needs none."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from quadsym.runtime.control.law import Law
    from quadsym.runtime.spec.frame import Frame
    from quadsym.runtime.spec.options import ModelOptions


def require_sympy() -> None:
    """A BuildError that says so where SymPy cannot be imported."""
    from quadsym.runtime.errors import BuildError

    try:
        import sympy  # noqa: F401
    except ImportError as exc:
        raise BuildError(f"deriving a model needs SymPy ({exc}): pip install sympy") from None


def generate_model(frame: Frame, options: ModelOptions, folder: Path) -> Path:
    """Derive the model of `frame` with `options` and write every emitted file into `folder` (new)."""
    require_sympy()
    from quadsym.derive.codegen import emit
    from quadsym.derive.model import derive_model

    emit.write_folder(emit.render_model(derive_model(frame, options)), folder)
    return folder


def generate_law(
    law: Law,
    model_folder: Path,
    settings: dict[str, float],
    period: float,
    folder: Path,
    origin: str = "",
    real: str = "double",
) -> Path:
    """Emit a control law beside the model in `model_folder` (its CasADi functions; no SymPy) into `folder`
    (new); with real="float" (or "mixed"), its C in single (or mixed) precision alone."""
    from quadsym.derive.codegen import emit
    from quadsym.derive.codegen.law import render_law

    files = {p.name: p.read_bytes() for p in Path(model_folder).iterdir() if p.is_file()}
    emit.write_folder(render_law(law, files, settings, period, origin, real), folder)
    return folder
