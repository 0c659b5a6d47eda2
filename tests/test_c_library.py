"""The generated C: strict compilation, sanitizers, Jacobians against finite differences, the RK4 step,
and its API called by the names in manifest.json."""

from __future__ import annotations

import ctypes
import json
import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from support import random_states, rows_agree

from quadsym.runtime.control.laws import BUNDLED
from quadsym.runtime.vehicle.library import Library, build, cache_root

STRICT = ["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic"]
COMPILERS = [c for c in ("gcc", "clang") if shutil.which(c)]
DOUBLE_P = ctypes.POINTER(ctypes.c_double)


def _folder(generated_root: Path, variant: str) -> Path:
    return generated_root / f"paper_{variant}"


def _names(g: Library) -> list[str]:
    return g.manifest.groups["x"].names


def _p(g: Library) -> np.ndarray:
    return np.array(g.manifest.defaults["p"])


D0 = np.zeros(3)  # no wind


def _step(g: Library, x: np.ndarray, u: np.ndarray, dt: float) -> np.ndarray:
    return g.call("step", x, u, D0, _p(g), dt)[0]


def _dynamics(g: Library, x: np.ndarray, u: np.ndarray) -> np.ndarray:
    return g.call("dynamics", x, u, D0, _p(g))[0]


# ---- compilation ------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("cc", COMPILERS)
def test_c_compiles_strictly(cc: str, generated_root: Path, variant: str, tmp_path: Path) -> None:
    source = _folder(generated_root, variant) / f"paper_{variant}.c"
    result = subprocess.run(
        [cc, *STRICT, "-O2", "-c", str(source), "-o", str(tmp_path / "model.o")], capture_output=True, text=True
    )
    assert result.returncode == 0, result.stderr
    assert result.stderr == ""


@pytest.mark.parametrize("law", BUNDLED)
def test_each_laws_c_compiles_strictly(law: str, generated_root: Path, variant: str, tmp_path: Path) -> None:
    """Without a warning: no two macros of its header the same name (the names of a group differ in more than
    case)."""
    source = _folder(generated_root, variant) / law / f"paper_{variant}_{law}.c"
    result = subprocess.run(
        [COMPILERS[0], *STRICT, "-O1", "-c", str(source), "-o", str(tmp_path / "law.o")], capture_output=True, text=True
    )
    assert result.returncode == 0 and result.stderr == "", result.stderr


@pytest.mark.skipif(shutil.which("gcc") is None, reason="no gcc: its vectoriser's report is what this reads")
@pytest.mark.parametrize("law", BUNDLED)
def test_the_batch_build_vectorises_every_lane_loop(law: str, generated_root: Path, tmp_path: Path) -> None:
    """Built as the runtime builds the batch loop (the manifest's flags), gcc reports each lane function's loop over
    the vehicles (dynamics, controller, the controller's stage of its references, ground) vectorised: one scalar
    call in a controller (floor, before -fno-trapping-math) leaves its lanes running one after another."""
    import re

    folder = _folder(generated_root, "full") / law
    source = folder / f"paper_full_{law}.c"
    c = json.loads((folder / "manifest.json").read_text())["c"]
    flags = [*c["flags"], *c["host_flags"], *c["batch_flags"], "-fopt-info-vec-optimized"]
    result = subprocess.run(["gcc", *flags, "-c", str(source), "-o", str(tmp_path / "law.o")], capture_output=True,
                            text=True)  # fmt: skip
    assert result.returncode == 0, result.stderr
    lines = source.read_text().splitlines()
    spans = {}  # each lane function's lines: from its signature to its closing brace
    for i, line in enumerate(lines):
        if m := re.match(rf"static void paper_full_{law}_(\w+)_lanes\(const", line):
            spans[m[1]] = (i + 1, next(j + 1 for j in range(i, len(lines)) if lines[j] == "}"))
    vectorised = {int(n) for n in re.findall(rf"{re.escape(str(source))}:(\d+):\d+: optimized: loop vectorized",
                                             result.stderr)}  # fmt: skip
    loops = {name: [n for n in vectorised if first < n < last] for name, (first, last) in spans.items()}
    assert set(loops) == {"dynamics", "controller", "controller_held", "ground"}
    # a law without subexpressions of its references alone holds one constant zero: a store, no loop to vectorise
    placeholder = {name for name, (first, last) in spans.items() if "in0[" not in "\n".join(lines[first:last])}
    assert placeholder <= {"controller_held"}
    scalar = [name for name, hit in loops.items() if not hit and name not in placeholder]
    assert not scalar, f"lane loops gcc left scalar: {scalar}"


@pytest.mark.skipif(shutil.which("g++") is None, reason="no C++ compiler")
def test_header_is_usable_from_cpp(generated_root: Path, variant: str, tmp_path: Path) -> None:
    prefix = f"paper_{variant}"
    driver = tmp_path / "use.cpp"
    driver.write_text(
        f'#include "{prefix}.h"\n'
        f"int main() {{ double A[16], B[16]; return {prefix}_mixer({prefix}_p_default, A, B); }}\n"
    )
    result = subprocess.run(
        [
            "g++",
            "-std=c++11",
            "-Wall",
            "-Wextra",
            "-Werror",
            "-pedantic",
            f"-I{_folder(generated_root, variant)}",
            "-c",
            str(driver),
            "-o",
            str(tmp_path / "use.o"),
        ],
        capture_output=True,
        text=True,
    )
    assert result.returncode == 0, result.stderr


DRIVER = r"""
#include <math.h>
#include <stdio.h>
#include "PREFIX.h"

static unsigned long long state = 88172645463325252ULL;
static double uniform(double a, double b) {
  state ^= state << 13; state ^= state >> 7; state ^= state << 17;
  return a + (b - a) * ((double)(state >> 11) / 9007199254740992.0);
}
static void print(const double *v, int n) {
  int i;
  for (i = 0; i < n; ++i) printf(" %.17g", v[i]);
}

int main(void) {
  double x[MACRO_NX], u[MACRO_NU], d[MACRO_ND] = {0}, xdot[MACRO_NX], next[MACRO_NX], norm;
  int k, i;
  for (k = 0; k < SAMPLES; ++k) {
    for (i = 0; i < 3; ++i) x[MACRO_X_X + i] = uniform(-10, 10);
    for (i = 0; i < 3; ++i) x[MACRO_X_VX + i] = uniform(-5, 5);
    for (norm = 0, i = 0; i < 4; ++i) {
      x[MACRO_X_QW + i] = uniform(-1, 1);
      norm += x[MACRO_X_QW + i] * x[MACRO_X_QW + i];
    }
    for (i = 0; i < 4; ++i) x[MACRO_X_QW + i] /= sqrt(norm);
    for (i = 0; i < 3; ++i) x[MACRO_X_WX + i] = uniform(-2, 2);
    for (i = 0; i < 4; ++i) x[MACRO_X_OMEGA_1 + i] = uniform(0, 800);
    for (i = 0; i < 4; ++i) x[MACRO_X_I_1 + i] = uniform(-10, 100);
    for (i = 0; i < 4; ++i) x[MACRO_X_U_1 + i] = uniform(0, 22);
    for (i = 0; i < MACRO_NU; ++i) u[i] = uniform(0, 1);
    if (PREFIX_dynamics(x, u, d, PREFIX_p_default, xdot)) return 3;
    for (i = 0; i < MACRO_NX; ++i) next[i] = x[i];
    if (PREFIX_step(next, u, d, PREFIX_p_default, 1e-4)) return 4;
    print(x, MACRO_NX); print(u, MACRO_NU); print(xdot, MACRO_NX); print(next, MACRO_NX);
    printf("\n");
  }
  return 0;
}
"""


@pytest.mark.slow
def test_c_is_clean_under_address_and_undefined_behaviour_sanitizers(
    generated_root: Path, variant: str, tmp_path: Path, c_models: dict[str, Library]
) -> None:
    prefix, samples = f"paper_{variant}", 300
    folder = _folder(generated_root, variant)
    driver = tmp_path / "driver.c"
    driver.write_text(
        DRIVER.replace("PREFIX", prefix).replace("MACRO", prefix.upper()).replace("SAMPLES", str(samples))
    )
    exe = tmp_path / "driver"
    build = subprocess.run(
        [
            "gcc",
            *STRICT,
            "-O1",
            "-g",
            "-fsanitize=address,undefined",
            "-fno-omit-frame-pointer",
            "-fno-sanitize-recover=all",
            f"-I{folder}",
            str(driver),
            str(folder / f"{prefix}.c"),
            "-o",
            str(exe),
            "-lm",
        ],
        capture_output=True,
        text=True,
    )
    assert build.returncode == 0, build.stderr
    env = dict(os.environ, ASAN_OPTIONS="detect_leaks=1", UBSAN_OPTIONS="print_stacktrace=1")
    run = subprocess.run([str(exe)], capture_output=True, text=True, env=env, timeout=120)
    assert run.returncode == 0, run.stderr[-2000:]
    assert "runtime error" not in run.stderr and "AddressSanitizer" not in run.stderr
    rows = np.array([[float(v) for v in line.split()] for line in run.stdout.splitlines()])
    assert rows.shape == (samples, 25 + 4 + 25 + 25)
    x, u, xdot, after = rows[:, :25], rows[:, 25:29], rows[:, 29:54], rows[:, 54:]
    g = c_models[variant]
    by_python = np.array([_dynamics(g, xk, uk) for xk, uk in zip(x, u)])
    stepped = np.array([_step(g, xk, uk, 1e-4) for xk, uk in zip(x, u)])
    assert rows_agree(by_python.T, xdot.T, 1e-12)[0]
    assert rows_agree(stepped.T, after.T, 1e-12)[0]


# ---- Jacobians and the step ---------------------------------------------------------------------------------------


def _central_differences(g: Library, x: np.ndarray, u: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    def f(xx: np.ndarray, uu: np.ndarray) -> np.ndarray:
        return _dynamics(g, xx, uu)

    jx, ju = np.zeros((x.size, x.size)), np.zeros((x.size, u.size))
    for j in range(x.size):
        e = np.zeros(x.size)
        e[j] = 1e-6 * max(1.0, abs(x[j]))
        jx[:, j] = (f(x + e, u) - f(x - e, u)) / (2 * e[j])
    for j in range(u.size):
        e = np.zeros(u.size)
        e[j] = 1e-6
        ju[:, j] = (f(x, u + e) - f(x, u - e)) / (2 * e[j])
    return jx, ju


def _close(exact: np.ndarray, approx: np.ndarray, rtol: float) -> bool:
    """|J − J_fd| ≤ rtol·|J| + rtol/10·(largest entry of the row): finite differences lose digits to the
    row's size, not the entry's."""
    row = np.abs(exact).max(axis=1, keepdims=True)
    return bool(np.all(np.abs(exact - approx) <= rtol * np.abs(exact) + 0.1 * rtol * row + 1e-12))


def test_jacobians_match_central_differences(c_models: dict[str, Library], variant: str) -> None:
    g = c_models[variant]
    rng = np.random.default_rng(21)
    xs = random_states(_names(g), 15, rng, rate_low=5.0)
    for k in range(xs.shape[1]):
        x, u = xs[:, k], rng.uniform(0, 1, 4)
        jx_fd, ju_fd = _central_differences(g, x, u)
        jx = g.call("jac_x", x, u, D0, _p(g))[0].reshape((25, 25), order="F")
        ju = g.call("jac_u", x, u, D0, _p(g))[0].reshape((25, 4), order="F")
        assert _close(jx, jx_fd, 1e-5)
        assert _close(ju, ju_fd, 1e-5)


def test_dynamics_jvp_is_the_jacobians_times_the_direction(c_models: dict[str, Library], variant: str) -> None:
    """dynamics_jvp (forward mode) = jac_x·dx + jac_u·du + (∂f/∂d)·dd, the wind's column by central differences."""
    g = c_models[variant]
    rng = np.random.default_rng(23)
    x, u, d = random_states(_names(g), 1, rng, rate_low=5.0)[:, 0], rng.uniform(0, 1, 4), np.array([4.0, -3.0, 1.0])
    dx, du, dd = rng.normal(0, 1, x.size), rng.normal(0, 1, 4), rng.normal(0, 1, 3)
    jx = g.call("jac_x", x, u, d, _p(g))[0].reshape((25, 25), order="F")
    ju = g.call("jac_u", x, u, d, _p(g))[0].reshape((25, 4), order="F")
    h = 1e-6
    wind = (g.call("dynamics", x, u, d + h * dd, _p(g))[0] - g.call("dynamics", x, u, d - h * dd, _p(g))[0]) / (2 * h)
    expected = jx @ dx + ju @ du + wind
    (jvp,) = g.call("dynamics_jvp", x, u, d, _p(g), dx, du, dd)
    assert np.abs(jvp - expected).max() <= 1e-6 * (1 + np.abs(expected).max())
    (de,) = g.call("attitude_jvp", x, dx)
    euler = lambda y: g.call("attitude", y)[0]  # noqa: E731
    assert np.allclose(de, (euler(x + h * dx) - euler(x - h * dx)) / (2 * h), rtol=1e-6, atol=1e-8)


def test_jacobian_of_the_voltage_rows_is_exact(c_models: dict[str, Library], variant: str) -> None:
    """dU/dt = (k_esc·u − U)/τ_esc: ∂/∂U = −1/τ_esc, ∂/∂u = k_esc/τ_esc (column-major layout checked too)."""
    g = c_models[variant]
    names, params = _names(g), g.manifest.groups["p"]
    k_esc, tau = _p(g)[params.index("k_esc")], _p(g)[params.index("tau_esc")]
    x = random_states(names, 1, np.random.default_rng(22))[:, 0]
    jx = g.call("jac_x", x, np.full(4, 0.5), D0, _p(g))[0].reshape((25, 25), order="F")
    ju = g.call("jac_u", x, np.full(4, 0.5), D0, _p(g))[0].reshape((25, 4), order="F")
    rows = [names.index(f"U_{i}") for i in range(1, 5)]
    assert np.allclose(jx[np.ix_(rows, rows)], -np.eye(4) / tau, rtol=1e-15, atol=0)
    assert np.allclose(ju[rows, :], np.eye(4) * k_esc / tau, rtol=1e-15, atol=0)


def test_step_is_classical_rk4_of_the_dynamics(c_models: dict[str, Library], variant: str) -> None:
    g = c_models[variant]
    rng = np.random.default_rng(23)
    for _ in range(10):
        x, u, dt = random_states(_names(g), 1, rng)[:, 0], rng.uniform(0, 1, 4), 10.0 ** rng.uniform(-5, -3)

        def f(xx: np.ndarray, u: np.ndarray = u) -> np.ndarray:
            return _dynamics(g, xx, u)

        k1 = f(x)
        k2 = f(x + dt / 2 * k1)
        k3 = f(x + dt / 2 * k2)
        k4 = f(x + dt * k3)
        expected = x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        assert np.allclose(_step(g, x, u, dt), expected, rtol=1e-13, atol=1e-13)


def test_casadi_step_equals_the_c_step(c_models: dict[str, Library], generated_root: Path) -> None:
    """The CasADi step (RK4 in SX) and the C step (the template's RK4 over the kernel): one integrator twice."""
    from quadsym.runtime.vehicle.functions import load_functions

    g = c_models["full"]
    step = load_functions(generated_root / "paper_full")["step"]
    x = random_states(_names(g), 1, np.random.default_rng(24), rate_low=100.0)[:, 0]
    u = np.full(4, 0.6)
    by_casadi = np.array(step(x, u, D0, _p(g), 1e-4)).ravel()
    assert np.allclose(by_casadi, _step(g, x, u, 1e-4), rtol=1e-13, atol=1e-13)


# ---- the API by the manifest's names only ------------------------------------------------------------------------

POINTER_FUNCTIONS = ["dynamics", "jac_x", "jac_u", "mixer", "allocation", "hover_trim", "thrust_to_command"]


class ManifestLibrary:
    """A ctypes binding built from manifest.json alone: its `c` names, pointers in, pointers out."""

    def __init__(self, folder: Path) -> None:
        self.manifest = json.loads((folder / "manifest.json").read_text())
        c = self.manifest["c"]
        self.lib = ctypes.CDLL(str(build([folder / c["source"]], c["flags"])))
        self.functions = {f["name"]: f for f in self.manifest["functions"]}
        self.p = np.array(self.manifest["defaults"]["p"])

    def __call__(self, name: str, *inputs: np.ndarray) -> list[np.ndarray]:
        spec = self.functions[name]
        ins = [np.ascontiguousarray(a, dtype=float).ravel() for a in inputs]
        wanted_in = [a for a in spec["args"] if a["kind"] == "in"]
        assert [a.size for a in ins] == [a["size"] for a in wanted_in]
        outs = [np.full(a["size"], np.nan) for a in spec["args"] if a["kind"] == "out"]
        fn = getattr(self.lib, spec["c"])
        fn.restype = ctypes.c_int
        fn.argtypes = [DOUBLE_P] * (len(ins) + len(outs))
        assert fn(*[a.ctypes.data_as(DOUBLE_P) for a in ins + outs]) == 0
        return outs


@pytest.fixture(scope="module")
def manifest_libraries(generated_root: Path) -> dict[str, ManifestLibrary]:
    return {v: ManifestLibrary(_folder(generated_root, v)) for v in ("full", "paper")}


def test_manifest_lists_each_pointer_function_with_its_c_name(
    manifest_libraries: dict[str, ManifestLibrary], variant: str
) -> None:
    lib = manifest_libraries[variant]
    for name in POINTER_FUNCTIONS:
        assert lib.functions[name]["c"] == f"paper_{variant}_{name}"
        assert hasattr(lib.lib, lib.functions[name]["c"])


def test_manifest_api_mixer_is_eq20(manifest_libraries: dict[str, ManifestLibrary], variant: str) -> None:
    lib = manifest_libraries[variant]
    a, b = lib("mixer", lib.p)
    k_f, k_m, half_d = 5e-5, 1.5e-6, 0.35
    eq20 = np.array(
        [
            [k_f] * 4,
            [half_d * k_f, half_d * k_f, -half_d * k_f, -half_d * k_f],
            [half_d * k_f, -half_d * k_f, -half_d * k_f, half_d * k_f],
            [k_m, -k_m, k_m, -k_m],
        ]
    )
    assert np.allclose(a.reshape((4, 4), order="F"), eq20, rtol=1e-14, atol=0)
    assert np.allclose(b.reshape((4, 4), order="F"), eq20 / k_f, rtol=1e-14, atol=0)  # per newton of thrust


def test_manifest_api_allocation_inverts_the_mixer(
    manifest_libraries: dict[str, ManifestLibrary], variant: str
) -> None:
    lib = manifest_libraries[variant]
    a, _ = lib("mixer", lib.p)
    wrench = np.array([50.0, 0.3, -0.2, 0.05])
    (thrusts,) = lib("allocation", wrench, lib.p)
    assert np.allclose(a.reshape((4, 4), order="F") / 5e-5 @ thrusts, wrench, rtol=1e-12, atol=1e-12)


def test_manifest_api_hover_trim_is_the_hover_equilibrium(
    manifest_libraries: dict[str, ManifestLibrary], variant: str
) -> None:
    lib = manifest_libraries[variant]
    x, u = lib("hover_trim", np.zeros(1), lib.p)
    names = [s["name"] for s in lib.manifest["groups"]["x"]["quantities"]]
    rate = np.sqrt(5.6 * 9.81 / 4 / 5e-5)
    assert np.allclose(x[[names.index(f"omega_{i}") for i in range(1, 5)]], rate, rtol=1e-13)
    assert np.allclose(u, 0.5874, atol=5e-5)
    (xdot,) = lib("dynamics", x, u, np.zeros(3), lib.p)
    assert np.abs(xdot).max() < 1e-9 * 22.2 / 0.02


def test_manifest_api_thrust_to_command_at_hover_is_hover_command(
    manifest_libraries: dict[str, ManifestLibrary], variant: str
) -> None:
    lib = manifest_libraries[variant]
    _, u_hover = lib("hover_trim", np.zeros(1), lib.p)
    (u,) = lib("thrust_to_command", np.full(4, 5.6 * 9.81 / 4), lib.p)
    assert np.allclose(u, u_hover, rtol=1e-13)
    (zero,) = lib("thrust_to_command", np.full(4, -1.0), lib.p)  # negative thrust asked: the command of Ω = 0
    assert np.array_equal(zero, np.zeros(4))


def test_c_defaults_equal_manifest_defaults(
    generated_root: Path, manifest_libraries: dict[str, ManifestLibrary], variant: str
) -> None:
    """The model's C its parameters, the paper law's C beside it (paper/) its parameters and gains."""
    model = manifest_libraries[variant]
    law = ManifestLibrary(_folder(generated_root, variant) / "paper")
    for lib, symbols in ((model, ("p",)), (law, ("p", "k"))):
        for symbol in symbols:
            n = lib.manifest["sizes"][symbol]
            in_c = np.array((ctypes.c_double * n).in_dll(lib.lib, f"{lib.manifest['prefix']}_{symbol}_default"))
            assert np.array_equal(in_c, lib.manifest["defaults"][symbol])
    assert law.manifest["defaults"]["p"] == model.manifest["defaults"]["p"]


def test_library_is_built_once_into_the_cache(generated_root: Path, c_cache: Path) -> None:
    first = Library(_folder(generated_root, "paper")).path
    mtime = first.stat().st_mtime_ns
    second = Library(_folder(generated_root, "paper")).path
    assert first == second and first.parent == cache_root() / "lib"
    assert second.stat().st_mtime_ns == mtime
