"""A printer of CasADi's SX algorithm for the loops: the body of one function, as CasADi's virtual machine would run
it. For the batch loop it is printed once inside a loop over LANES vehicles whose arrays are laid out
structure-of-arrays (element i of lane v at [i·LANES + v]), so that the compiler vectorises across vehicles
(`#pragma omp simd`); for the single-vehicle loops, once, reading and writing plain arrays.

CasADi's own C is used, as it writes it, for every function of the API. The loops' kernels are printed here
because CasADi's reads every input as `arg[i] ? arg[i][j] : 0` and writes every output behind a test, through
pointers that may alias: straight-line code over `restrict` arrays lets the compiler schedule freely (on this
project's AVX2 machine, 4-9 % less time a period for the controllers, about 12 % for the dynamics)."""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass

import casadi as ca

from quadsym.derive.codegen.backends.c.config import SUFFIX, float_literal

UNARY = {  # {s}: the real type's literal suffix, {m}: its math functions' suffix ("f" in single precision)
    ca.OP_NEG: "(-{0})",
    ca.OP_SQ: "({0} * {0})",
    ca.OP_TWICE: "(2.0{s} * {0})",
    ca.OP_INV: "(1.0{s} / {0})",
    ca.OP_SQRT: "sqrt{m}({0})",
    ca.OP_EXP: "exp{m}({0})",
    ca.OP_LOG: "log{m}({0})",
    ca.OP_SIN: "sin{m}({0})",
    ca.OP_COS: "cos{m}({0})",
    ca.OP_TAN: "tan{m}({0})",
    ca.OP_ASIN: "asin{m}({0})",
    ca.OP_ACOS: "acos{m}({0})",
    ca.OP_ATAN: "atan{m}({0})",
    ca.OP_TANH: "tanh{m}({0})",
    ca.OP_FABS: "fabs{m}({0})",
    ca.OP_FLOOR: "floor{m}({0})",
    ca.OP_CEIL: "ceil{m}({0})",
    ca.OP_NOT: "({0} == 0.0{s} ? 1.0{s} : 0.0{s})",
    ca.OP_SIGN: "({0} > 0.0{s} ? 1.0{s} : ({0} < 0.0{s} ? -1.0{s} : {0}))",  # sign(0) = 0, sign(NaN) = NaN
    ca.OP_ASSIGN: "{0}",
}
BINARY = {
    ca.OP_ADD: "({0} + {1})",
    ca.OP_SUB: "({0} - {1})",
    ca.OP_MUL: "({0} * {1})",
    ca.OP_DIV: "({0} / {1})",
    ca.OP_POW: "pow{m}({0}, {1})",
    ca.OP_CONSTPOW: "pow{m}({0}, {1})",
    ca.OP_ATAN2: "atan2{m}({0}, {1})",
    # truth values as selections of reals, not ints: one vector width for the whole loop
    ca.OP_LT: "({0} < {1} ? 1.0{s} : 0.0{s})",
    ca.OP_LE: "({0} <= {1} ? 1.0{s} : 0.0{s})",
    ca.OP_EQ: "({0} == {1} ? 1.0{s} : 0.0{s})",
    ca.OP_NE: "({0} != {1} ? 1.0{s} : 0.0{s})",
    ca.OP_AND: "({0} != 0.0{s} && {1} != 0.0{s} ? 1.0{s} : 0.0{s})",
    ca.OP_OR: "({0} != 0.0{s} || {1} != 0.0{s} ? 1.0{s} : 0.0{s})",
    # as selections, which vectorise; they differ from fmin, fmax and CasADi's if_else_zero only where an
    # argument is NaN, and a NaN anywhere stops the run as non-finite all the same
    ca.OP_FMIN: "({0} <= {1} ? {0} : {1})",
    ca.OP_FMAX: "({0} >= {1} ? {0} : {1})",
    ca.OP_IF_ELSE_ZERO: "({0} != 0.0{s} ? {1} : 0.0{s})",
    ca.OP_COPYSIGN: "copysign{m}({0}, {1})",
    ca.OP_FMOD: "fmod{m}({0}, {1})",
}
MATH = ("sin", "cos", "tan", "asin", "acos", "atan", "atan2", "exp", "log", "pow", "tanh")  # from libmvec
BINARY_MATH = ("atan2", "pow")


def _constant(value: float, real: str) -> str:
    if real == "float":
        return float_literal(value)
    text = repr(float(value))
    return text if any(c in text for c in ".en") else text + ".0"


def _index(i: int, lanes: str | None) -> str:
    return str(i) if lanes is None else f"{i} * {lanes} + v"


def body(
    f: ca.Function,
    lanes: str | None,
    real: str = "double",
    inputs: Sequence[str] | None = None,
    outputs: Sequence[str] | None = None,
) -> list[str]:
    """The statements of f: for lane v of SoA arrays of `lanes` lanes, or (lanes None) of one vehicle's arrays;
    its inputs and outputs named `inputs` and `outputs` (in0.., out0.. by default)."""
    names_in = inputs or [f"in{i}" for i in range(f.n_in())]
    names_out = outputs or [f"out{i}" for i in range(f.n_out())]
    lines = []
    suffix = {"s": SUFFIX[real], "m": SUFFIX[real]}
    for k in range(f.n_instructions()):
        op, ins, outs = f.instruction_id(k), f.instruction_input(k), f.instruction_output(k)
        if op == ca.OP_INPUT:
            lines.append(f"w{outs[0]} = {names_in[ins[0]]}[{_index(ins[1], lanes)}];")
        elif op == ca.OP_OUTPUT:
            lines.append(f"{names_out[outs[0]]}[{_index(outs[1], lanes)}] = w{ins[0]};")
        elif op == ca.OP_CONST:
            lines.append(f"w{outs[0]} = {_constant(f.instruction_constant(k), real)};")
        elif op in UNARY:
            lines.append(f"w{outs[0]} = {UNARY[op].format(f'w{ins[0]}', **suffix)};")
        elif op in BINARY:
            lines.append(f"w{outs[0]} = {BINARY[op].format(f'w{ins[0]}', f'w{ins[1]}', **suffix)};")
        else:
            raise ValueError(f"{f.name()}: no lane printing for CasADi operation {op}")
    return lines


def used_math(functions: Sequence[ca.Function], real: str = "double") -> list[str]:
    """The libm functions the lanes call: each is declared SIMD-callable for libmvec."""
    text = " ".join(" ".join(body(f, "L", real)) for f in functions)
    names = [name + SUFFIX[real] for name in MATH]
    return [name for name in names if re.search(rf"\b{name}\(", text)]


@dataclass(frozen=True)
class LanesFunction:
    """What the template needs to write one function across lanes."""

    name: str
    n_in: int
    n_out: int
    work: tuple[str, ...]  # the work variables the statements use
    statements: tuple[str, ...]
    real: str = "double"  # the type of its arrays and work variables


def lanes_function(
    f: ca.Function,
    name: str,
    lanes: str | None,
    real: str = "double",
    inputs: Sequence[str] | None = None,
    outputs: Sequence[str] | None = None,
) -> LanesFunction:
    lines = body(f, lanes, real, inputs, outputs)
    used = sorted({int(w) for line in lines for w in re.findall(r"\bw(\d+)\b", line)})
    return LanesFunction(name, f.n_in(), f.n_out(), tuple(f"w{i}" for i in used), tuple(lines), real)
