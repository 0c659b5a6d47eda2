"""The CasADi target: each function serialised as CasADi writes it (`casadi.Function.load` reads it back)."""

from __future__ import annotations

import tempfile
from pathlib import Path

from quadsym.derive.codegen.backends import Backend, Files
from quadsym.derive.codegen.context import CASADI_ONLY, EmitContext


def render(ctx: EmitContext, _: Files) -> Files:
    files: Files = {}
    with tempfile.TemporaryDirectory() as tmp:
        for name, emitted in ctx.functions.items():
            if name not in ctx.api and name not in CASADI_ONLY:
                continue  # a law's copy of the model's functions: the model folder holds them
            path = Path(tmp) / f"{name}.casadi"
            emitted.function.save(str(path))
            files[path.name] = path.read_bytes()
    return files


BACKEND = Backend("casadi", None, render)
