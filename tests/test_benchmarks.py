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


def test_the_numpy_peer_controller_is_the_paper_law() -> None:
    """The benchmarks' NumPy controller (the peer a scipy user writes) gives the compiled paper law's commands and
    integral, near hover and far from it (saturated rotors, the integral frozen, large yaw errors)."""
    import numpy as np

    from benchmarks.numpy_controller import PaperController
    from quadsym.runtime import Vehicle, load_scenario
    from quadsym.runtime.flight.plan import plan

    vehicle = Vehicle.load()
    p_plan = plan(vehicle, load_scenario())
    hot = p_plan.controller.library.hot("controller")
    x_in, xc_in, ref_in, p_in, k_in, dt_in = hot.inputs
    p_in[:], k_in[:], dt_in[:] = vehicle.p, p_plan.k, 1e-3
    mine = PaperController(vehicle, list(p_plan.controller.group("k").names), p_plan.k, 1e-3)
    rng = np.random.default_rng(3)
    x0, _ = vehicle.hover(2.0)
    clipped = 0
    for _ in range(300):
        x = x0.copy()
        x[:13] += rng.normal(0.0, rng.choice([0.01, 0.3, 1.0]), 13)
        x[3:7] /= np.linalg.norm(x[3:7])
        xc = rng.normal(0.0, 1.0, 1)
        ref = np.array([rng.uniform(0.0, 4.0), *rng.normal(0.0, 0.3, 2), rng.uniform(-4.0, 4.0)])
        x_in[:], xc_in[:], ref_in[:] = x, xc, ref
        hot.call()
        u, xc_next = mine(x, xc, ref)
        theirs = hot.outputs[0]
        # to round-off in thrust (∝ u² near zero, where the command's √ turns 1e-14 N into 1e-6)
        assert np.abs(u**2 - theirs**2).max() < 1e-10 and np.abs(u - theirs).max() < 1e-5, (x, ref, u, theirs)
        assert abs(xc_next[0] - hot.outputs[1][0]) < 1e-12
        clipped += bool(np.any((u == 0.0) | (u == 1.0)))
    assert clipped > 30  # the priorities and the command bounds were exercised


def test_the_plain_least_squares_peers_of_the_fit_benchmark() -> None:
    """benchmarks/fit.py's NumPy peers against the data's own truth: the stand's thrust against Σω² within 0.5 % of
    the published 2.02e-8 (measured +0.2 %); on the iris log, with the mass and inertia given and no rotor lag,
    k_F and k_m within 3 % of the SDF's (measured −2.1 % and −2.0 %, the README's plain least squares −2 %)."""
    from benchmarks import fit

    k_f, _ = fit.plain_stand()
    assert abs(k_f / fit.STAND_K_F - 1) < 0.005
    plain, _ = fit.plain_flight()
    for name, truth in fit.IRIS.items():
        assert abs(plain[name] / truth - 1) < 0.03, (name, plain[name])
