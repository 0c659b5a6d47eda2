"""The layers: the runtime flies from the committed generated/ with SymPy impossible to import, the command line
imports no heavy library until a subcommand needs it, the C API refuses bad arrays before they reach C, and
Ctrl-C leaves nothing half-written."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from quadsym.runtime.errors import SimulationError
from quadsym.runtime.vehicle.vehicle import Vehicle

HEAVY = ("sympy", "scipy", "matplotlib", "mujoco", "casadi")
BLOCK_SYMPY = (
    "import sys; sys.modules['sympy'] = None; from quadsym.runtime.cli import main; sys.exit(main(sys.argv[1:]))"
)


def _run(
    code: str, *args: str, env: dict[str, str] | None = None, cwd: Path | None = None
) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-c", code, *args], capture_output=True, text=True, timeout=300, env=env, cwd=cwd
    )


def test_sympy_is_blocked_by_the_harness() -> None:
    result = _run("import sys; sys.modules['sympy'] = None; import sympy")
    assert result.returncode == 1 and "import of sympy halted" in result.stderr


@pytest.mark.slow
def test_runtime_flies_the_bundled_frame_without_sympy(tmp_path: Path) -> None:
    env = dict(os.environ, QUADSYM_CACHE=str(tmp_path / "cache"))  # nothing cached: only generated/ to fly from
    out = tmp_path / "closed.csv"
    closed = _run(BLOCK_SYMPY, "simulate", "--t-final", "2", "--out", str(out), env=env)
    assert closed.returncode == 0, closed.stderr
    rows = np.loadtxt(out, delimiter=",", skiprows=1)
    assert rows[-1, 3] > 0.5  # it took off
    inputs = tmp_path / "u.csv"
    inputs.write_text("t,u_1,u_2,u_3,u_4\n0,0.5874,0.5874,0.5874,0.5874\n0.5,0.6,0.6,0.6,0.6\n")
    opened = _run(
        BLOCK_SYMPY, "simulate", "--inputs", str(inputs), "--t-final", "1", "--out", str(tmp_path / "o.csv"), env=env
    )
    assert opened.returncode == 0, opened.stderr
    assert "Traceback" not in closed.stderr + opened.stderr


@pytest.mark.slow
def test_verify_runs_without_sympy_and_says_what_it_skipped(tmp_path: Path) -> None:
    from test_verify import _short_scenario

    env = dict(os.environ, QUADSYM_CACHE=str(tmp_path / "cache"))
    report = tmp_path / "report.json"
    scenario = _short_scenario(tmp_path)
    result = _run(
        BLOCK_SYMPY, "verify", "--scenario", str(scenario), "--window", "1.5", "3", "--out", str(report), env=env
    )
    assert result.returncode == 0, result.stderr
    data = json.loads(report.read_text())
    assert max(data["max_difference_deg"].values()) <= 1e-4
    assert data["effects_deg"]["rotor_coupling"]["yaw"] > 0  # `paper` is committed: sized without SymPy
    assert "SymPy" in data["effects_skipped"]["gyroscopic"]  # its model would have to be derived
    assert "not sized" in result.stdout


def test_derive_without_sympy_is_a_one_line_error(tmp_path: Path) -> None:
    result = _run(BLOCK_SYMPY, "derive")
    assert result.returncode == 1
    assert result.stderr.strip().splitlines() == [result.stderr.strip()] and "SymPy" in result.stderr


@pytest.mark.parametrize(
    "argv", [[], ["--help"], ["simulate", "--help"], ["verify", "--help"], ["derive", "--help"], ["generate", "--help"]]
)
def test_the_command_line_imports_no_heavy_library(argv: list[str]) -> None:
    code = (
        "import sys\nfrom quadsym.runtime.cli import main\ntry:\n    main(sys.argv[1:])\nexcept SystemExit:\n    pass\n"
        f"print('HEAVY:' + ' '.join(m for m in {HEAVY!r} if m in sys.modules))"
    )
    result = _run(code, *argv)
    assert result.stdout.splitlines()[-1] == "HEAVY:", result.stdout[-300:]


def test_version() -> None:
    from quadsym.runtime import __version__

    result = subprocess.run([Path(sys.executable).with_name("quadsym"), "--version"], capture_output=True, text=True)
    assert result.stdout.strip() == f"quadsym {__version__}"


# ---- the C API checks every argument ----------------------------------------------------------------------------


@pytest.fixture(scope="module")
def vehicle() -> Vehicle:
    return Vehicle.load()


@pytest.mark.parametrize(
    "change, message",
    [
        (lambda a: {**a, "x": a["x"][:24]}, "x needs 25 values, got 24"),
        (lambda a: {**a, "p": a["p"][:4]}, "p needs"),
        (lambda a: {**a, "u": a["u"][::2]}, "u needs 4 values, got 2"),
    ],
)
def test_a_wrong_sized_array_never_reaches_c(vehicle: Vehicle, change, message: str) -> None:  # noqa: ANN001
    x, u = vehicle.hover()
    args = change({"x": x.copy(), "u": u, "d": np.zeros(3), "p": vehicle.p, "dt": 1e-4})
    with pytest.raises(ValueError, match=message):
        vehicle.library["step"](args["x"], args["u"], args["d"], args["p"], args["dt"])


def test_an_output_must_be_a_writable_float64_array(vehicle: Vehicle) -> None:
    x, u = vehicle.hover()
    step = vehicle.library["step"]
    for bad in (x.astype(np.float32), np.repeat(x, 2)[::2], list(x)):
        with pytest.raises(ValueError, match="C-contiguous float64"):
            step(bad, u, np.zeros(3), vehicle.p, 1e-4)
    frozen = x.copy()
    frozen.flags.writeable = False
    with pytest.raises(ValueError, match="writable"):
        step(frozen, u, np.zeros(3), vehicle.p, 1e-4)


def test_integers_are_bounded_before_c(vehicle: Vehicle) -> None:
    x, u = vehicle.hover()
    advance = vehicle.library["advance"]
    for substeps in (0, 2**31, 2**32 + 5, -1):
        with pytest.raises(ValueError, match="substeps must lie in"):
            advance(x.copy(), u, np.zeros(3), vehicle.p, 1e-3, substeps, 0)
    with pytest.raises(TypeError, match="integer"):
        advance(x.copy(), u, np.zeros(3), vehicle.p, 1e-3, 2.0, 0)
    for method in (-1, 3, 2**40):  # the Runge–Kutta method indexes a table of three
        with pytest.raises(ValueError, match="method must lie in"):
            advance(x.copy(), u, np.zeros(3), vehicle.p, 1e-3, 1, method)
    batch = vehicle.controller("paper").library["simulate_batch"]
    with pytest.raises(ValueError, match="n_runs must lie in"):
        batch(0, *([np.zeros(1)] * 3), 1, np.zeros(1), 1, 1, 0, 1, 1e-3, *([np.zeros(1)] * 3), 0, *([np.zeros(1)] * 3))
    with pytest.raises(ValueError, match="n_winds must lie in"):
        batch(1, *([np.zeros(1)] * 3), 0, np.zeros(1), 1, 1, 0, 1, 1e-3, *([np.zeros(1)] * 3), 0, *([np.zeros(1)] * 3))
    with pytest.raises(ValueError, match="period must lie in"):  # the controller period: an argument of its own
        batch(1, *([np.zeros(1)] * 3), 1, np.zeros(1), 1, 1, 0, 1, 0.0, *([np.zeros(1)] * 3), 0, *([np.zeros(1)] * 3))


def test_non_finite_output_is_a_status(vehicle: Vehicle) -> None:
    x, u = vehicle.hover()
    bad = vehicle.with_parameters(L=0.0)  # di/dt = (…)/0
    x[bad.states.index("i_1")] += 1.0
    assert bad.library["dynamics"](x, u, np.zeros(3), bad.p, np.zeros(len(x))) == 1
    with pytest.raises(SimulationError, match="not finite"):
        bad.library.call("dynamics", x, u, np.zeros(3), bad.p)
    with pytest.raises(KeyError, match="no function 'dynamic'"):
        vehicle.library["dynamic"]


# ---- Ctrl-C -------------------------------------------------------------------------------------------------------


def _as_from_a_terminal() -> None:
    """Ctrl-C reaches the child as it would from a terminal, whatever this test runner ignores or blocks."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)
    signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})


def test_ctrl_c_exits_130_quietly_and_writes_nothing(tmp_path: Path) -> None:
    out = tmp_path / "results" / "flight.csv"
    run = subprocess.Popen(
        [
            Path(sys.executable).with_name("quadsym"),
            "simulate",
            "--method",
            "cvodes",
            "--t-final",
            "100",
            "--out",
            str(out),
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        preexec_fn=lambda: signal.signal(
            signal.SIGINT, signal.SIG_DFL
        ),  # as from a terminal, even under a background job
    )
    time.sleep(4.0)  # well inside the CVODES run of 100 s of flight, which takes about 20 s
    run.send_signal(signal.SIGINT)
    _, err = run.communicate(timeout=60)
    assert run.returncode == 130, err
    assert "Traceback" not in err
    assert not out.parent.exists() or list(out.parent.iterdir()) == []
