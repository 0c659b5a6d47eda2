"""manifest.json: the model folder described as data (runtime/spec/manifest.py), with the sha256 of every file
the other backends wrote, so that a cache can check what it holds."""

from __future__ import annotations

import hashlib

from quadsym.derive.codegen.backends import Backend, Files
from quadsym.derive.codegen.backends.c.config import (
    BATCH_FLAGS,
    BATCH_LIBS,
    BUILD_FLAGS,
    HOST_FLAGS,
    STRICT_FLAGS,
    CConfig,
)
from quadsym.derive.codegen.context import EmitContext
from quadsym.runtime.spec.manifest import Manifest

MJCF_SUFFIX = ".xml"


def manifest(ctx: EmitContext, files: Files, real: str = "double") -> Manifest:
    """`real`: one of PRECISIONS."""
    config = CConfig.of(ctx.prefix, real)
    return Manifest(
        prefix=ctx.prefix,
        options=ctx.options,
        frame=ctx.frame,
        structure=ctx.structure,
        groups=ctx.groups,
        defaults=ctx.defaults,
        functions=ctx.api,
        c={
            "header": config.header,
            "source": config.source,
            "kernels": config.kernels,
            "flags": list(BUILD_FLAGS),
            "host_flags": list(HOST_FLAGS),
            "strict_flags": list(STRICT_FLAGS),
            "batch_flags": list(BATCH_FLAGS),
            "batch_libs": list(BATCH_LIBS),
        }
        | config.manifest_entries,  # the C's real types, where not double
        mjcf=next((name for name in files if name.endswith(MJCF_SUFFIX)), ""),
        files={name: hashlib.sha256(data).hexdigest() for name, data in sorted(files.items())},
        generator=ctx.generator,
        notes=ctx.notes,
    )


def render(ctx: EmitContext, files: Files, real: str = "double") -> Files:
    return {"manifest.json": manifest(ctx, files, real).dumps().encode()}


BACKEND = Backend("manifest", None, render)
