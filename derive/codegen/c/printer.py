"""C kernels from CasADi's code generator, made static and prefixed for one translation unit."""

from __future__ import annotations

import re
from dataclasses import dataclass

import casadi as ca

from quadsym.derive.codegen.c.config import CConfig


@dataclass(frozen=True)
class Kernel:
    name: str  # API name without prefix
    kernel: str  # the static CasADi function implementing it
    inputs: list[tuple[str, int]]  # (name, number of elements)
    outputs: list[tuple[str, int]]
    sz_arg: int
    sz_res: int
    sz_iw: int
    sz_w: int
    doc: str


def kernels(functions: dict[str, tuple[ca.Function, str]], config: CConfig) -> tuple[str, list[Kernel]]:
    """The kernels' C code (no exported symbols, no version stamp) and what the API needs of each."""
    gen = ca.CodeGenerator(
        f"{config.prefix}_kernels.c",
        {"with_header": False, "with_mem": False, "casadi_real": "double", "casadi_int": "int"},
    )
    out: list[Kernel] = []
    for name, (function, doc) in functions.items():
        inputs = function.sx_in()
        gen.add(
            ca.Function(
                f"{config.prefix}_kernel_{name}", inputs, function.call(inputs), function.name_in(), function.name_out()
            )
        )
        sizes = function.sz_arg(), function.sz_res(), function.sz_iw(), function.sz_w()
        out.append(
            Kernel(
                name,
                f"{config.prefix}_kernel_{name}",
                [(function.name_in(i), function.nnz_in(i)) for i in range(function.n_in())],
                [(function.name_out(i), function.nnz_out(i)) for i in range(function.n_out())],
                *sizes,
                doc,
            )
        )
    return _static_only(gen.dump(), config), out


def _sub(pattern: str, replacement: str, code: str, flags: int = 0, at_least: int = 1) -> str:
    """re.sub that fails loudly when CasADi's output no longer looks as expected."""
    out, count = re.subn(pattern, replacement, code, flags=flags)
    if count < at_least:
        raise RuntimeError(f"CasADi's generated C changed shape: {pattern[:40]!r} matched {count} times")
    return out


def _static_only(code: str, config: CConfig) -> str:
    """Keep the math: drop CasADi's exported boilerplate, make every function static (one translation unit)."""
    code = _sub(r"/\* How to prefix internal symbols \*/.*?#endif\n", "", code, re.S)
    code = _sub(r"/\* Symbol visibility in DLLs \*/.*?#endif\n#endif\n", "", code, re.S)
    code = _sub(r"/\* Configuration this file was compiled with \*/.*?(?=\nstatic )", "", code, re.S)
    code = _sub(r"^#define (casadi_\w+) CASADI_PREFIX\((\w+)\)$", rf"#define \1 {config.prefix}_\2", code, re.M)
    code = _sub(r"CASADI_SYMBOL_EXPORT ", "static ", code)
    # keep only the kernels' entry points: drop CasADi's query and bookkeeping functions
    code = _sub(
        r"\nstatic [^\n]*\w+_kernel_\w+_(checkout|release|incref|decref|n_in|n_out|default_in|name_in|"
        r"name_out|sparsity_in|sparsity_out|work|work_bytes)\([^)]*\)\s*\{.*?\n\}\n",
        "\n",
        code,
        re.S,
    )
    code = _sub(
        r"(static int \w+\(const casadi_real\*\* arg, casadi_real\*\* res, casadi_int\* iw, "
        r"casadi_real\* w, int mem\) ?\{\n)",
        r"\1  (void)arg; (void)res; (void)iw; (void)w; (void)mem;\n",
        code,
    )
    code = re.sub(r"^casadi_real casadi_", "static casadi_real casadi_", code, flags=re.M)
    code = _drop_unused_sparsities(code)
    code = re.sub(r"\n{3,}", "\n\n", code)
    return code.strip() + "\n"


def _drop_unused_sparsities(code: str) -> str:
    """The sparsity patterns only served CasADi's query functions, which are gone."""
    for name in re.findall(r"^static const casadi_int (casadi_s\d+)\[", code, flags=re.M):
        if len(re.findall(rf"\b{name}\b", code)) <= 2:  # its #define and its definition
            code = re.sub(rf"^(#define {name} .*|static const casadi_int {name}\[.*)\n", "", code, flags=re.M)
    return code
