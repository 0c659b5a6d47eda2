"""What the C target needs besides the functions: file names, CasADi's code-generator options, compiler flags."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from quadsym.runtime.spec.manifest import C_TYPES, FunctionSpec

STRICT_FLAGS = ("-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic")  # what the code is checked with
BUILD_FLAGS = ("-std=c99", "-O3", "-fPIC", "-fno-math-errno", "-fno-semantic-interposition")  # portable
# the runtime's own builds add: this machine's instruction set and its fused multiply-add (the C then differs from
# CasADi's evaluation by round-off); dropped where the compiler refuses them
HOST_FLAGS = ("-march=native", "-ffp-contract=fast")
# the batch loop's build on top: 512-bit vectors, the lanes' `omp simd` loops (no OpenMP runtime), glibc's vector
# math (libmvec) for their sin, cos, atan2, ...; no floating-point traps, without which gcc keeps floor (the yaw
# error's wrap) a scalar call and leaves the controllers' lane loops unvectorised (vectorised, they call libmvec's
# atan2 and asin: the flights move by round-off, 6e-13 at most on the bundled laws' scenarios)
BATCH_FLAGS = (
    "-mprefer-vector-width=512",
    "-fopenmp-simd",
    "-DQUADSYM_OMP_SIMD",
    "-fno-builtin-sin",
    "-fno-builtin-cos",
    "-fno-builtin-sinf",  # a sine beside a cosine would become sincos, which libmvec does not give the lanes
    "-fno-builtin-cosf",
    "-fno-trapping-math",
)
BATCH_LIBS = ("-lmvec",)
LANES = 8  # vehicles in lock step: a 512-bit vector of doubles
REALS = ("double", "float")  # the C's real type: the desktop's double, or single precision for microcontrollers
SUFFIX = {"double": "", "float": "f"}  # of a literal, and of a <math.h> function (sinf, sqrtf, ...)
# single precision's extra warnings: -Wdouble-promotion catches any arithmetic left in double
FLOAT_FLAGS = ("-Wdouble-promotion", "-Wfloat-conversion")


def double_literal(value: float) -> str:
    return repr(float(value))


def float_literal(value: float) -> str:
    """A C float literal of value rounded to single precision: the shortest digits that read back as that float."""
    if math.isnan(value):
        return "NAN"
    with np.errstate(over="ignore"):
        single = np.float32(value)
    if math.isinf(single):
        return "INFINITY" if single > 0 else "-INFINITY"
    text = str(single)  # numpy: the shortest digits that read back as this float
    return f"{text if any(c in text for c in '.e') else text + '.0'}f"


@dataclass(frozen=True)
class CConfig:
    prefix: str  # C identifier prefix, e.g. "paper_full"
    real: str = "double"  # the C's real type, one of REALS
    batch_real: str = ""  # the batch lanes' dynamics and controller where not `real` (mixed precision: float)

    @classmethod
    def of(cls, prefix: str, precision: str) -> CConfig:
        """The configuration of a precision (runtime/spec/manifest.py's PRECISIONS)."""
        return cls(prefix, "double", "float") if precision == "mixed" else cls(prefix, precision)

    @property
    def lanes_real(self) -> str:
        return self.batch_real or self.real

    @property
    def manifest_entries(self) -> dict[str, str]:
        """What manifest.json's c records of the real types, where not double throughout."""
        return ({"real": self.real} if self.real != "double" else {}) | (
            {"batch_real": self.batch_real} if self.batch_real else {}
        )

    @property
    def single(self) -> bool:
        return self.real == "float"

    @property
    def suffix(self) -> str:
        return SUFFIX[self.real]

    @property
    def math_header(self) -> str:
        """<tgmath.h> in single precision: C99's type-generic macros make CasADi's sin(x) of a float x sinf(x)."""
        return "tgmath.h" if self.single else "math.h"

    def literal(self, value: float) -> str:
        return float_literal(value) if self.single else double_literal(value)

    def signature(self, spec: FunctionSpec) -> str:
        """The C declaration of an API function, its arrays and real scalars of the real type."""
        types = {kind: t.replace("double", self.real) for kind, t in C_TYPES.items()}
        params = ", ".join(f"{types[a.kind]}{'' if types[a.kind].endswith('*') else ' '}{a.name}" for a in spec.args)
        return f"{spec.returns} {spec.c_name(self.prefix)}({params})"

    @property
    def macro(self) -> str:
        return self.prefix.upper()

    @property
    def header(self) -> str:
        return f"{self.prefix}.h"

    @property
    def source(self) -> str:
        return f"{self.prefix}.c"

    @property
    def kernels(self) -> str:
        return f"{self.prefix}_kernels.c"

    def kernel(self, name: str) -> str:
        return f"{self.prefix}_kernel_{name}"

    @property
    def codegen_options(self) -> dict[str, object]:
        """CasADi's C as CasADi writes it, configured: no header, no memory objects, no DLL export macros,
        functions that take each argument as its own pointer, every internal symbol prefixed."""
        return {
            "with_header": False,
            "with_mem": False,
            "with_export": False,
            "unroll_args": True,
            "prefix": f"{self.prefix}_casadi",
            "casadi_real": self.real,
        }
