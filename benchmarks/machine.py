"""The machine a benchmark ran on, printed first so that figures from different runs compare: the CPU model, its
vector extensions, and the ones the builds use (what `-march=native` turns on, and the batch kernel's lanes)."""

from __future__ import annotations

import os
import platform
import subprocess
from pathlib import Path

from quadsym.derive.codegen.backends.c.config import HOST_FLAGS
from quadsym.runtime.vehicle.library import compiler, target_macros

EXTENSIONS = ("sse4_2", "avx", "avx2", "fma", "avx512f", "avx512dq", "avx512vl")
MACROS = {"__AVX512F__": "avx512f", "__AVX2__": "avx2", "__FMA__": "fma", "__AVX__": "avx", "__SSE4_2__": "sse4_2"}


def cpu_model() -> tuple[str, set[str]]:
    model, flags = platform.processor() or platform.machine(), set()
    cpuinfo = Path("/proc/cpuinfo")
    if cpuinfo.is_file():
        for line in cpuinfo.read_text().splitlines():
            key, _, value = line.partition(":")
            if key.strip() == "model name":
                model = value.strip()
            elif key.strip() == "flags":
                flags = set(value.split())
            if model and flags:
                break
    return model, flags


def build_extensions() -> list[str]:
    macros = target_macros(compiler(), ("-O3", *HOST_FLAGS)).decode(errors="replace")
    return [name for macro, name in MACROS.items() if f"#define {macro} " in macros]


def describe() -> list[str]:
    model, flags = cpu_model()
    has = [e for e in EXTENSIONS if e in flags]
    cc = subprocess.run([compiler(), "--version"], capture_output=True, text=True).stdout.splitlines()[0]
    used = build_extensions()
    lanes = 8 if "avx512f" in used else 4 if "avx2" in used or "avx" in used else 2
    return [
        f"machine: {model}, {os.cpu_count()} cores; CPU has {', '.join(has) or 'none of ' + '/'.join(EXTENSIONS)}",
        f"  builds ({cc}, {' '.join(HOST_FLAGS)}) use {', '.join(used) or 'baseline x86-64'}: {lanes} doubles per"
        " vector in the batch kernel",
    ]
