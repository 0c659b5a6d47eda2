"""One context collects everything a model's backends emit: the groups, every function, the defaults and where
they came from. Backends read it; none computes anything of its own about the model."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import casadi as ca

from quadsym.derive.codegen.backends.c.loops import model_loop_specs
from quadsym.runtime import __version__
from quadsym.runtime.spec.manifest import Arg, FunctionSpec
from quadsym.runtime.spec.options import ModelOptions
from quadsym.runtime.spec.quantities import Group, groups
from quadsym.runtime.spec.structure import structure

if TYPE_CHECKING:
    from quadsym.derive.model import SymbolicModel

CASADI_ONLY = {"step"}  # the C step is the template's RK4 over the dynamics kernel


@dataclass(frozen=True)
class Emitted:
    """A function to emit, a line on what it computes, and the group each output holds."""

    function: ca.Function
    doc: str
    outputs: dict[str, str] = field(default_factory=dict)  # output name → group symbol


@dataclass(frozen=True)
class EmitContext:
    """A model's, or a control law's beside it (`law` set: its closed loops around the model's dynamics)."""

    options: ModelOptions
    prefix: str
    title: str
    groups: dict[str, Group]
    functions: dict[str, Emitted]  # the CasADi functions
    api: dict[str, FunctionSpec]  # every function of the C API, in the header's order
    defaults: dict[str, list[float]]  # p (and a law's k)
    frame: dict[str, str]
    structure: dict[str, Any]
    generator: dict[str, str]
    notes: dict[str, str]
    model: SymbolicModel | None = None  # None for a law, which is emitted from the model's CasADi functions
    law: str = ""
    split: tuple[str, ...] = ("dynamics",)  # functions the loops take in two parts (per flight, per call)


def _matrix(f: ca.Function, i: int) -> tuple[int, ...]:
    """(rows, columns) of a dense matrix output; () for a vector."""
    rows, cols = f.size1_out(i), f.size2_out(i)
    return (rows, cols) if cols > 1 and rows > 1 and f.nnz_out(i) == rows * cols else ()


def spec_of(name: str, emitted: Emitted, known: dict[str, Group]) -> FunctionSpec:
    """The C API entry of a CasADi function: its inputs, then its outputs, by name and size."""
    f = emitted.function
    args = [
        Arg(f.name_in(i), "in", f.nnz_in(i), f.name_in(i) if f.name_in(i) in known else "") for i in range(f.n_in())
    ]
    args += [
        Arg(f.name_out(i), "out", f.nnz_out(i), emitted.outputs.get(f.name_out(i), ""), shape=_matrix(f, i))
        for i in range(f.n_out())
    ]
    return FunctionSpec(name, emitted.doc, tuple(args), f"{name}.casadi")


def build_context(model: SymbolicModel) -> EmitContext:
    import sympy as sp

    from quadsym.derive.codegen.functions import build_functions

    prefix = model.options.folder_name(model.frame.name)
    g = groups(model.frame.layout)
    functions = build_functions(model, g)
    api = {name: spec_of(name, e, g) for name, e in functions.items() if name not in CASADI_ONLY}
    api.update(model_loop_specs(g))
    defaults = {"p": [float(v) for v in model.default_vector]}
    frame = {"name": model.frame.name, "file": Path(model.frame.source).name, "sha256": model.frame.sha256}
    return EmitContext(
        model=model,
        options=model.options,
        prefix=prefix,
        title=f"{model.options.describe()} model of frame '{model.frame.name}'",
        groups=g,
        functions=functions,
        api=api,
        defaults=defaults,
        frame=frame,
        structure=structure(model.frame, model.options),
        generator={"quadsym": __version__, "casadi": ca.__version__, "sympy": sp.__version__},
        notes={},
    )
