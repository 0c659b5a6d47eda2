"""ns per `dynamics` call: generated C (CasADi kernels), SymPy-printed C, CasADi, lambdified NumPy."""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time
import timeit
from pathlib import Path

import numpy as np
import sympy as sp

from benchmarks.sympy_c import sympy_dynamics_source
from quadsym.derive.codegen.backends.c.config import BUILD_FLAGS, HOST_FLAGS
from quadsym.derive.model import derive_model
from quadsym.runtime.spec.frame import FRAMES, PAPER_FRAME, bundled_frames
from quadsym.runtime.spec.manifest import Manifest
from quadsym.runtime.spec.options import Variant
from quadsym.runtime.spec.structure import GENERATED
from quadsym.runtime.vehicle.functions import load_functions
from quadsym.runtime.vehicle.library import compiler

DRIVER = Path(__file__).with_name("dynamics_driver.c")
PORTABLE = [f for f in BUILD_FLAGS if f != "-fPIC"]  # the portable build, as an executable
FLAGS = [*PORTABLE, *HOST_FLAGS]  # as the runtime builds the library: for this machine


def c_ns(
    sources: list[Path], symbol: str, defaults: str, nx: int, nu: int, n: int = 2_000_000, flags: list[str] = FLAGS
) -> float:
    with tempfile.TemporaryDirectory() as tmp:
        exe = Path(tmp) / "bench"
        subprocess.run(
            [
                compiler(),
                *flags,
                f"-DMODEL_DYNAMICS={symbol}",
                f"-DMODEL_P_DEFAULT={defaults}",
                "-o",
                str(exe),
                str(DRIVER),
                *map(str, sources),
                "-lm",
            ],
            check=True,
        )
        out = subprocess.run([str(exe), str(nx), str(nu), str(n)], check=True, capture_output=True, text=True)
    return float(out.stdout.split()[0])


def python_ns(call, number: int) -> float:
    return min(timeit.repeat(call, number=number, repeat=5)) / number * 1e9


def measure(variant: Variant) -> dict[str, float]:
    folder = GENERATED / f"paper_{variant.value}"
    prefix = f"paper_{variant.value}"
    model = derive_model(None, variant)
    nx, nu = len(model.x), len(model.u)
    row = {"C (CasADi kernels)": c_ns([folder / f"{prefix}.c"], f"{prefix}_dynamics", f"{prefix}_p_default", nx, nu)}
    with tempfile.TemporaryDirectory() as tmp:
        source = Path(tmp) / "sympy_dynamics.c"
        source.write_text(sympy_dynamics_source(model, "sympy_dynamics"))
        row["C (SymPy printer + CSE)"] = c_ns([source], "sympy_dynamics", "sympy_dynamics_p_default", nx, nu)
    f = load_functions(folder)["dynamics"]
    x = np.zeros(nx)
    x[6], x[13:17] = 1.0, 524.0
    u, d, p = np.full(nu, 0.58), np.zeros(len(model.d)), np.array(model.default_vector)
    row["CasADi Function call"] = python_ns(lambda: f(x, u, d, p), 2000)
    lam = sp.lambdify(
        [model.x.symbols, model.u.symbols, model.d.symbols, model.p.symbols], list(model.f), "numpy", cse=True
    )
    row["lambdified NumPy"] = python_ns(lambda: lam(x, u, d, p), 2000)
    return row


def generate_seconds(frame: Path) -> float:
    """Frame file to compiled library, both variants, in a fresh process and an empty cache."""
    with tempfile.TemporaryDirectory() as tmp:
        start = time.perf_counter()
        cli = [sys.executable, "-m", "quadsym.runtime.cli", "generate", str(frame), "--out", tmp]
        subprocess.run(cli, check=True, capture_output=True)
        code = "from quadsym.runtime.vehicle.library import Library;import sys;[Library(f) for f in sys.argv[1:]]"
        folders = [f"{tmp}/{frame.stem}_{v.value}" for v in Variant]
        env = {**os.environ, "QUADSYM_CACHE": f"{tmp}/cache"}
        subprocess.run([sys.executable, "-c", code, *folders], check=True, env=env)
        return time.perf_counter() - start


def frame_ns(frame: Path, flags: list[str] = FLAGS) -> tuple[int, float]:
    """Rotor count and ns per `dynamics` call of a bundled frame's committed `full` C."""
    prefix = f"{frame.stem}_full"
    manifest = Manifest.read(GENERATED / prefix)
    nx, nu = len(manifest.groups["x"]), len(manifest.groups["u"])
    source = [GENERATED / prefix / f"{prefix}.c"]
    return nu, c_ns(source, f"{prefix}_dynamics", f"{prefix}_p_default", nx, nu, flags=flags)


def report() -> list[str]:
    lines = ["dynamics call, ns (lower is better)"]
    for variant in Variant:
        row = measure(variant)
        lines.append(f"  {variant.value:5s} " + "  ".join(f"{k}: {v:,.0f}" for k, v in row.items()))
        base = row["C (CasADi kernels)"]
        lines.append("        ratios to C (CasADi): " + "  ".join(f"{k}: {v / base:,.1f}×" for k, v in row.items()))
    lines.append(f"quadsym generate + compile, both variants: {generate_seconds(PAPER_FRAME):.2f} s (goal ≤ 15 s)")
    lines.append(
        "dynamics call of each bundled frame's `full` C, ns (goal ≤ 60 ns for N = 4, ≤ 120 ns for N = 8, "
        "≤ 100 ns for N = 4 with drag, ground effect and battery: hummingbird), built as the runtime builds it"
        f" ({' '.join(HOST_FLAGS)}) and portably"
    )
    for frame in bundled_frames():
        n, ns = frame_ns(frame)
        _, portable = frame_ns(frame, PORTABLE)
        lines.append(f"  {frame.stem:18s} N = {n:2d}  {ns:6.1f} ns  (portable {portable:6.1f} ns)")
    octo = FRAMES / "octo_coax_x8.toml"
    lines.append(
        f"derive + generate + compile, coaxial X8, both variants: {generate_seconds(octo):.2f} s (goal ≤ 30 s)"
    )
    return lines
