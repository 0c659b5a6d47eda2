"""The C target: CasADi's code generator writes the kernels (configured by its options, used as written); the
Jinja templates write the header and the API around them: model.c.j2 for a model, law.c.j2 for a control law's
closed loops (its controller, and the model's dynamics and ground again, so that the loops inline them)."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from itertools import accumulate
from pathlib import Path

import casadi as ca

from quadsym.derive.codegen.backends import Backend, Files
from quadsym.derive.codegen.backends.c import lanes
from quadsym.derive.codegen.backends.c.config import LANES, SUFFIX, CConfig, float_literal
from quadsym.derive.codegen.backends.c.constants import lift_constants
from quadsym.derive.codegen.backends.c.reciprocals import reciprocal_divisions
from quadsym.derive.codegen.context import CASADI_ONLY, EmitContext
from quadsym.derive.codegen.templates import environment
from quadsym.runtime.spec.manifest import FunctionSpec

TEMPLATES = Path(__file__).parent / "templates"


@dataclass(frozen=True)
class Kernel:
    spec: FunctionSpec  # the API function that wraps it
    kernel: str  # CasADi's function name
    sz_arg: int
    sz_res: int
    sz_iw: int
    sz_w: int
    reciprocals: Kernel | None = None  # computes what the kernel takes last: 1/x of parameters that divide often
    n_reciprocals: int = 0
    reciprocal_args: tuple[str, ...] = ()  # the reciprocals kernel's inputs
    constants: str = ""  # single precision: the table of its constants, its input after the others
    values: tuple[float, ...] = ()  # that table

    @property
    def constants_arg(self) -> str:
        """The table where the call passes it before the outputs: "" in double precision."""
        return f"{self.constants}, " if self.constants else ""

    @property
    def and_constants(self) -> str:
        return f", {self.constants}" if self.constants else ""


@dataclass(frozen=True)
class Table:
    """A kernel's constants as the template writes them: a static array of the real type."""

    name: str
    values: tuple[float, ...]
    lines: tuple[str, ...]  # the literals, eight a line


@dataclass(frozen=True)
class Held:
    """What depends on an input that changes only now and then (the controller's references: a scenario's commands
    hold over stretches of periods) and on the flight's constants alone: recomputed when that input changes."""

    changes: str  # the input
    args: tuple[str, ...]  # the stage's inputs: that one, the parameters, then c
    n_constants: int
    function: lanes.LanesFunction
    ca_function: ca.Function
    symbols: ca.SX  # what the fast kernel reads of it, as its last input


@dataclass(frozen=True)
class Split:
    """A function in two kernels, for the loops: `setup` of what depends on the parameters alone (once a flight),
    by CasADi; `fast` of the rest given those constants c, printed by lanes.py for one vehicle."""

    name: str
    setup_args: tuple[str, ...]
    fast_args: tuple[tuple[str, str], ...]  # (C type, name)
    fast_out: tuple[str, ...]
    n_constants: int
    setup: Kernel
    fast: lanes.LanesFunction
    fast_function: ca.Function
    held: Held | None = None  # the stage run only when its `changes` input does


PARAMETERS = {"dynamics": ("p",), "controller": ("p", "k")}  # for the API: a function's parameter inputs
SPLIT = PARAMETERS | {"controller": (*PARAMETERS["controller"], "dt")}  # for the loops: its inputs constant a flight
CHANGES = {"controller": "ref"}  # for the loops: an input that changes only when the scenario's commands do


def _kernel(gen: ca.CodeGenerator, config: CConfig, spec: FunctionSpec | None, f: ca.Function) -> Kernel:
    """f as CasADi writes it; in single precision with its constants lifted into a table (constants.py)."""
    table, values = "", ()
    if config.single:
        lifted = lift_constants(f)
        f, table, values = lifted.function, f"{f.name()}_constants", lifted.values
    gen.add(f)
    sizes = (f.sz_arg(), f.sz_res(), f.sz_iw(), f.sz_w())
    return Kernel(spec, f.name(), *sizes, constants=table, values=values)  # type: ignore[arg-type]


def _split(gen: ca.CodeGenerator, config: CConfig, name: str, f: ca.Function) -> Split:
    """CasADi's extract_parametric: the subexpressions of f's outputs that depend on its parameters alone, and the
    reciprocals of those that divide."""
    inputs = f.sx_in()
    names = f.name_in()
    params = [inputs[names.index(n)] for n in SPLIT[name]]
    outputs, symbols, values = ca.extract_parametric(ca.vertcat(*f.call(inputs)), ca.vertcat(*params))
    c, values = ca.vertcat(*symbols), ca.vertcat(*values)
    sizes = [f.size1_out(k) for k in range(f.n_out())]
    split = ca.vertsplit(outputs, [0, *list(accumulate(sizes))])
    if c.nnz() == 0:  # nothing to take out: one unused constant
        c, values = ca.SX.sym("c", 1), ca.SX.zeros(1)
    fast_inputs = [*inputs, c]
    constant = {names.index(n) for n in SPLIT[name]} | {len(inputs)}
    rebuilt = reciprocal_divisions(ca.Function("f", fast_inputs, split), fast_inputs, constant)
    denominators = [ca.substitute(d, c, values) for d in rebuilt.denominators]  # in the parameters
    c, values = ca.vertcat(c, rebuilt.r), ca.vertcat(values, *[1 / d for d in denominators])
    setup = ca.Function(config.kernel(f"{name}_setup"), params, [values])
    fast_inputs, fast_names, outputs = [*inputs, c], [*names, "c"], rebuilt.outputs
    held = None
    if name in CHANGES:
        held, outputs = _held(config, name, inputs, names, c, outputs)
        fast_inputs, fast_names = [*fast_inputs, held.symbols], [*fast_names, "ch"]
    fast = ca.Function(config.kernel(f"{name}_fast"), fast_inputs, outputs, fast_names, f.name_out())
    printed = lanes.lanes_function(fast, f"{name}_fast", None, config.real, fast_names, f.name_out())
    return Split(
        name,
        tuple(SPLIT[name]),
        tuple((f"const {config.real} *restrict ", n) for n in names),
        tuple(f.name_out()),
        c.nnz(),
        _kernel(gen, config, None, setup),
        printed,
        fast,
        held,
    )


def _held(
    config: CConfig, name: str, inputs: list[ca.SX], names: list[str], c: ca.SX, outputs: list[ca.SX]
) -> tuple[Held, list[ca.SX]]:
    """extract_parametric again, in the changing input and the flight's constants: the subexpressions of the fast
    kernel's outputs that depend on those alone (the sines and cosines of a commanded yaw), as a stage of their own;
    → that stage, and the outputs rewritten to read its results."""
    args = (CHANGES[name], *SPLIT[name])
    fixed = ca.vertcat(*[inputs[names.index(n)] for n in args], c)
    sizes = [o.size1() for o in outputs]
    rest, symbols, values = ca.extract_parametric(ca.vertcat(*outputs), fixed)
    ch, values = ca.vertcat(*symbols), ca.vertcat(*values)
    if ch.nnz() == 0:  # nothing to hold: one unused number
        ch, values = ca.SX.sym("ch", 1), ca.SX.zeros(1)
    stage = ca.Function(
        config.kernel(f"{name}_held"), [*(inputs[names.index(n)] for n in args), c], [values], [*args, "c"], ["ch"]
    )
    printed = lanes.lanes_function(stage, f"{name}_held", None, config.real, [*args, "c"], ["ch"])
    held = Held(CHANGES[name], (*args, "c"), ch.nnz(), printed, stage, ch)
    return held, ca.vertsplit(rest, [0, *list(accumulate(sizes))])


def _plain_kernel(gen: ca.CodeGenerator, config: CConfig, spec: FunctionSpec, name: str, f: ca.Function) -> Kernel:
    inputs = f.sx_in()
    plain = ca.Function(config.kernel(name), inputs, f.call(inputs), f.name_in(), f.name_out())
    return _kernel(gen, config, spec, plain)


def _api_kernel(gen: ca.CodeGenerator, config: CConfig, spec: FunctionSpec, name: str, f: ca.Function) -> Kernel:
    """An API function whose parameters' quantities divide more than once: their reciprocals first (one division
    each), then the function with products by them."""
    inputs, names = f.sx_in(), f.name_in()
    constant = [names.index(n) for n in PARAMETERS[name]]
    rebuilt = reciprocal_divisions(f, inputs, constant, min_uses=2)
    if rebuilt.r.nnz() == 0:
        return _plain_kernel(gen, config, spec, name, f)
    params = [inputs[i] for i in constant]
    setup = ca.Function(
        config.kernel(f"{name}_reciprocals"), params, [ca.vertcat(*[1 / d for d in rebuilt.denominators])]
    )
    kernel = ca.Function(config.kernel(name), [*inputs, rebuilt.r], rebuilt.outputs)
    main = _kernel(gen, config, spec, kernel)
    reciprocals = _kernel(gen, config, None, setup)
    return dataclasses.replace(
        main, reciprocals=reciprocals, n_reciprocals=rebuilt.r.nnz(), reciprocal_args=PARAMETERS[name]
    )


def kernels(ctx: EmitContext, config: CConfig) -> tuple[str, list[Kernel], list[Split]]:
    """CasADi's C for every function that has a kernel, and what the wrappers need of each; the loops' split
    dynamics and controller."""
    gen = ca.CodeGenerator(config.kernels, config.codegen_options)
    out = []
    for name, emitted in ctx.functions.items():
        if name in CASADI_ONLY or name not in ctx.api:
            continue
        make = _api_kernel if name in PARAMETERS else _plain_kernel
        out.append(make(gen, config, ctx.api[name], name, emitted.function))
    splits = [_split(gen, config, name, ctx.functions[name].function) for name in ctx.split]
    return gen.dump(), out, splits


def batch_lanes(ctx: EmitContext, config: CConfig, splits: list[Split]) -> dict[str, object]:
    """The batch loop's functions across lanes: the split dynamics and controller in the lanes' real type, and
    the ground in the state's; in mixed precision the dynamics and the controller read the state as it is kept
    (double, each element rounded as it is loaded) and the dynamics write its rates so, widened as stored. The
    libmvec functions each calls."""
    functions = {s.name: (s.fast_function, config.lanes_real) for s in splits}
    functions |= {f"{s.name}_held": (s.held.ca_function, config.lanes_real) for s in splits if s.held}
    functions["ground"] = (ctx.functions["ground"].function, config.real)
    macro = f"{config.macro}_LANES"
    math, out = [], []
    for real in dict.fromkeys(r for _, r in functions.values()):
        called = lanes.used_math([f for f, r in functions.values() if r == real], real)
        binary = {name + SUFFIX[real] for name in lanes.BINARY_MATH}
        math += [{"name": name, "real": real, "binary": name in binary} for name in called]
    for name, (f, real) in functions.items():
        # the state and its rate keep the state's type
        ins = [config.real if n == "x" else real for n in f.name_in()]
        outs = [config.real if n == "xdot" else real for n in f.name_out()]
        printed = lanes.lanes_function(f, f"{ctx.prefix}_{name}_lanes", macro, real)
        out.append({"f": printed, "ins": ins, "outs": outs})
    return {"size": LANES, "real": config.lanes_real, "math": math, "functions": out}


def tables(kernels: list[Kernel], splits: list[Split]) -> list[Table]:
    """Every kernel's table of constants (none in double precision), in the order the kernels were written."""
    every = [k for kernel in kernels for k in (kernel.reciprocals, kernel) if k is not None]
    every += [s.setup for s in splits]
    out = []
    for k in every:
        if not k.constants:
            continue
        literals = [f"{literal}," for literal in map(float_literal, k.values)]
        lines = tuple(" ".join(literals[i : i + 8]) for i in range(0, len(literals), 8))
        out.append(Table(k.constants, k.values, lines))
    return out


def render(ctx: EmitContext, _: Files, real: str = "double") -> Files:
    """The C of a model or a law: in double precision (what generated/ holds), in single with real="float", or a
    law's with its batch lanes' dynamics and controller in float (real="mixed", PRECISIONS)."""
    config = CConfig.of(ctx.prefix, real)
    code, kernel_list, splits = kernels(ctx, config)
    env = environment(TEMPLATES)
    values = {
        "prefix": ctx.prefix,
        "macro": config.macro,
        "title": ctx.title,
        "version": ctx.generator["quadsym"],
        "frame_file": ctx.frame["file"],
        "frame_sha256": ctx.frame["sha256"] or "-" * 16,
        "header": config.header,
        "kernels_file": config.kernels,
        "groups": list(ctx.groups.values()),
        "p": ctx.groups["p"],
        "k": ctx.groups.get("k"),
        "defaults": ctx.defaults,
        "api": ctx.api,
        "kernels": kernel_list,
        "split": splits,
        "real": config.real,
        "sfx": config.suffix,
        "math_header": config.math_header,
        "literal": config.literal,
        "signature": config.signature,
        "tables": tables(kernel_list, splits),
    }
    ground = ctx.functions["ground"].function
    values["ground_fast"] = lanes.lanes_function(ground, "ground_fast", None, config.real, ["x"], ground.name_out())
    values["ground_fast_out"] = ground.name_out(0)
    if ctx.law:
        values["lanes"] = batch_lanes(ctx, config, splits)
    return {
        config.kernels: code.encode(),
        config.header: env.get_template("model.h.j2").render(values).encode(),
        config.source: env.get_template("law.c.j2" if ctx.law else "model.c.j2").render(values).encode(),
    }


BACKEND = Backend("c", TEMPLATES, render)
