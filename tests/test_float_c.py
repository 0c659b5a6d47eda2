"""Single-precision C (`quadsym generate --real float`): no double arithmetic left, dynamics that agree with the
double build to float's round-off, a closed loop that flies the paper scenario as the double one does, and a
Cortex-M4F build that calls no double-precision routine."""

from __future__ import annotations

import shutil
import sys
from pathlib import Path

import pytest
from support import one_line_failure

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from benchmarks import float_c  # noqa: E402

# float's unit round-off is 6e-8; the dynamics' few dozen operations a rate, with cancellations no worse than the
# thrust against g, measured 7e-7 at most (benchmarks/float_c.py): 1e-5 leaves a factor of ten
DYNAMICS_RTOL = 1e-5


@pytest.fixture(scope="module")
def model_c(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The paper frame's full model in float C, without a law (the quick part)."""
    return float_c.write_float_c(tmp_path_factory.mktemp("float"), laws=())


@pytest.fixture(scope="module")
def law_c(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return float_c.write_float_c(tmp_path_factory.mktemp("float_law"))


def test_bad_real_is_one_line(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    out = tmp_path / "out"
    err = one_line_failure(capsys, ["generate", "paper", "--real", "half", "--out", str(out)], [out])
    assert "--real" in err and "half" in err


def test_float_c_is_float_only(model_c: Path) -> None:
    header = (model_c / "paper_full.h").read_text()
    assert "double" not in header and "const float *x" in header
    source = (model_c / "paper_full.c").read_text() + (model_c / "paper_full_kernels.c").read_text()
    assert "#include <tgmath.h>" in source and "#define casadi_real float" in source
    done = float_c.compile_strict(model_c, law=None)
    assert done.returncode == 0, done.stderr[-3000:]


def test_dynamics_agree_with_double(model_c: Path, tmp_path: Path) -> None:
    single = float_c.load(float_c.shared_library(model_c, tmp_path / "float.so", law=None), float_c.np.float32)
    double = float_c.double_library(tmp_path, law=None)
    at_hover, at_random, _ = float_c.dynamics_errors(single, double, n=100)
    print(f"float dynamics: relative error {at_hover:.2e} at hover, {at_random:.2e} at 100 random states")
    assert at_hover < DYNAMICS_RTOL and at_random < DYNAMICS_RTOL


@pytest.mark.slow
def test_law_c_is_float_only(law_c: Path) -> None:
    done = float_c.compile_strict(law_c)
    assert done.returncode == 0, done.stderr[-3000:]


@pytest.mark.slow
def test_closed_loop_flies_as_double(law_c: Path, tmp_path: Path) -> None:
    single = float_c.load(float_c.shared_library(law_c, tmp_path / "float.so"), float_c.np.float32)
    double = float_c.double_library(tmp_path)
    attitude, position, n = float_c.closed_loop_difference(single, double, t_final=10.0)
    print(f"float closed loop over {n} periods: {attitude:.2e} deg, {position:.2e} m from double")
    assert attitude < 0.05 and position < 0.2  # measured over the whole 20 s: 6e-3 deg, 5e-2 m


@pytest.mark.slow
def test_cortex_m4f(law_c: Path) -> None:
    if shutil.which(float_c.ARM_CC) is None:
        pytest.skip(f"{float_c.ARM_CC} not installed (apt-get install gcc-arm-none-eabi)")
    lines = float_c.cortex_m4f(law_c)
    assert lines is not None
    print("\n".join(lines))
    assert all("called: none" in line for line in lines if "called:" in line), lines
    assert any("deepest stack" in line and line.endswith("met)") for line in lines), lines  # 264 B and 928 B


@pytest.mark.slow
def test_the_m4f_build_runs_on_an_emulated_arm_core(law_c: Path, tmp_path: Path) -> None:
    """The Cortex-M4F objects, linked into a harness with no C library start-up, run on qemu-arm and give the host
    float build's dynamics and flight to within the float round-off the accuracy study measures."""
    missing = float_c.emulation_missing()
    if missing:
        pytest.skip(missing)
    single = float_c.float_library(tmp_path)
    relative, attitude, position = float_c.emulated_difference(law_c, single, tmp_path)
    print(f"qemu-arm against host float: dynamics {relative:.2e}, 2 s flight {attitude:.2e} deg, {position:.2e} m")
    assert relative <= DYNAMICS_RTOL  # measured 2.8e-7: other libm, other contraction, same float arithmetic
    assert attitude <= 1e-2 and position <= 1e-3  # measured 2e-4 deg, 1.3e-5 m; float against double 6e-3 deg
