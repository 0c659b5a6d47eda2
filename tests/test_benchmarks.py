"""The benchmarks say which machine they ran on (issue 20): the CPU model and the vector extensions the builds use,
read independently here from /proc/cpuinfo and the compiler's predefined macros."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from benchmarks import machine  # noqa: E402


@pytest.mark.skipif(not Path("/proc/cpuinfo").is_file(), reason="no /proc/cpuinfo")
def test_the_machine_line_names_the_cpu_and_the_extensions_used() -> None:
    text = Path("/proc/cpuinfo").read_text()
    model = next(line.split(":", 1)[1].strip() for line in text.splitlines() if line.startswith("model name"))
    flags = set(next(line.split(":", 1)[1].split() for line in text.splitlines() if line.startswith("flags")))
    first, second = machine.describe()
    assert model in first
    assert ("avx2" in first) == ("avx2" in flags) and ("avx512f" in first) == ("avx512f" in flags)
    macros = subprocess.run(
        ["cc", "-march=native", "-E", "-dM", "-x", "c", "/dev/null"], capture_output=True, text=True
    )
    assert ("avx512f" in second) == ("__AVX512F__" in macros.stdout)
    assert ("8 doubles" in second) == ("__AVX512F__" in macros.stdout)
