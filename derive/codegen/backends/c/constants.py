"""A function's numeric constants as an input of their own, for the single-precision C.

CasADi's code generator prints every constant as a double literal (`1.0000000000000001e-01`, `2.`, and the `2.*x`
and `1./x` of its twice and inverse operations); with `casadi_real` float those literals would make the float C
compute in double (a software routine on a Cortex-M4F). So the function is rebuilt from its SX algorithm with each
distinct constant replaced by an element of a new input `constants` (twice and inverse as products and quotients
by it), CasADi writes the kernel as it writes any other, and the template emits the table with `f` literals. The
double build does not use this: its C stays CasADi's with the constants inline."""

from __future__ import annotations

import struct
from dataclasses import dataclass

import casadi as ca

from quadsym.derive.codegen.backends.c.lanes import BINARY, UNARY


@dataclass(frozen=True)
class Lifted:
    function: ca.Function  # f's inputs, then `constants`
    values: tuple[float, ...]  # the table, in the order of `constants`


def lift_constants(f: ca.Function) -> Lifted:
    """f rebuilt with its constants as the elements of one more input, named `constants`."""
    inputs = f.sx_in()
    keys: dict[bytes, int] = {}  # a constant's bits → its index in the table
    values: list[float] = []

    def constant(value: float) -> int:
        key = struct.pack("<d", value)
        if key not in keys:
            keys[key] = len(values)
            values.append(value)
        return keys[key]

    # the table's size is known only at the end: take symbols from a generous vector, cut it afterwards
    n_ops = f.n_instructions()
    table = ca.SX.sym("constants", n_ops + 2)
    outputs = [ca.SX.zeros(f.sparsity_out(j)) for j in range(f.n_out())]
    work: dict[int, ca.SX] = {}
    for k in range(n_ops):
        op, ins, outs = f.instruction_id(k), f.instruction_input(k), f.instruction_output(k)
        if op == ca.OP_OUTPUT:
            outputs[outs[0]].nz[outs[1]] = work[ins[0]]
            continue
        if op == ca.OP_INPUT:
            value = inputs[ins[0]].nz[ins[1]]
        elif op == ca.OP_CONST:
            value = table[constant(float(f.instruction_constant(k)))]
        elif op == ca.OP_TWICE:
            value = table[constant(2.0)] * work[ins[0]]
        elif op == ca.OP_INV:
            value = table[constant(1.0)] / work[ins[0]]
        elif op in UNARY:
            value = ca.SX.unary(op, work[ins[0]])
        elif op in BINARY:
            value = ca.SX.binary(op, work[ins[0]], work[ins[1]])
        else:
            raise ValueError(f"{f.name()}: no single-precision rebuild for CasADi operation {op}")
        work[outs[0]] = value
    used = table[: max(len(values), 1)]  # a table of one unused element where f has no constants
    lifted = ca.Function(f.name(), [*inputs, used], outputs, [*f.name_in(), "constants"], f.name_out())
    return Lifted(lifted, tuple(values) or (0.0,))
