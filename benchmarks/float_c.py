"""Single-precision C (`quadsym generate --real float`) against the double build, side by side in one run: the
relative error of `dynamics` at hover and at random states, and the largest attitude and position difference over
the paper scenario at 1 kHz, each period the float controller and the float RK4 `step` called through ctypes (the
double build flown by the same loop). Also what the float C costs on a Cortex-M4F where arm-none-eabi-gcc is
installed. python -m benchmarks.float_c"""

from __future__ import annotations

import ctypes
import shutil
import subprocess
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import casadi as ca
import numpy as np

from quadsym.derive.codegen.backends.c.config import FLOAT_FLAGS, STRICT_FLAGS
from quadsym.derive.codegen.backends.c.single import render_real
from quadsym.runtime.spec.frame import load_frame
from quadsym.runtime.spec.options import ModelOptions, Variant
from quadsym.runtime.spec.scenario import default_scenario, load_scenario
from quadsym.runtime.spec.structure import GENERATED

PREFIX = "paper_full"
LAW = "paper"
M4F_FLAGS = ("-mcpu=cortex-m4", "-mthumb", "-mfloat-abi=hard", "-mfpu=fpv4-sp-d16", "-Os")
ARM_CC, ARM_SIZE = "arm-none-eabi-gcc", "arm-none-eabi-size"


def write_float_c(folder: Path, laws: tuple[str, ...] = (LAW,)) -> Path:
    """The paper frame's full model (and `laws`) as `quadsym generate --real float` writes them: folder/paper_full."""
    frame = load_frame("paper")
    files = render_real(frame, ModelOptions(Variant.FULL), "float", load_scenario(default_scenario(frame)), laws)
    out = folder / PREFIX
    for name, data in files.items():
        (out / name).parent.mkdir(parents=True, exist_ok=True)
        (out / name).write_bytes(data)
    return out


def sources(model: Path, law: str | None = LAW) -> list[Path]:
    return [model / f"{PREFIX}.c"] + ([model / law / f"{PREFIX}_{law}.c"] if law else [])


def compile_strict(model: Path, law: str | None = LAW, extra: tuple[str, ...] = ()) -> subprocess.CompletedProcess:
    """gcc with the project's strict flags and single precision's -Wdouble-promotion -Wfloat-conversion."""
    flags = [*STRICT_FLAGS, *FLOAT_FLAGS, *extra]
    out = model / "strict.o"
    for source in sources(model, law):
        done = subprocess.run(
            ["gcc", *flags, "-I", str(source.parent), "-c", str(source), "-o", str(out)], capture_output=True, text=True
        )
        if done.returncode:
            return done
    return done


def shared_library(model: Path, target: Path, law: str | None = LAW) -> Path:
    """One .so of the model and the law (portable -O2, no contraction: round-off as the C says)."""
    includes = [f"-I{s.parent}" for s in sources(model, law)]
    cmd = ["gcc", "-std=c99", "-O2", "-ffp-contract=off", "-fPIC", "-shared", *includes]
    subprocess.run([*cmd, *map(str, sources(model, law)), "-o", str(target), "-lm"], check=True)
    return target


@dataclass
class Build:
    """The C API through ctypes in one real type: arrays are NumPy arrays of `dtype`."""

    lib: ctypes.CDLL
    dtype: type

    def _ptr(self, a: np.ndarray) -> ctypes.c_void_p:
        assert a.dtype == self.dtype and a.flags.c_contiguous
        return ctypes.c_void_p(a.ctypes.data)

    def call(self, name: str, *args: np.ndarray | float) -> int:
        real = ctypes.c_float if self.dtype == np.float32 else ctypes.c_double
        values = [self._ptr(a) if isinstance(a, np.ndarray) else real(a) for a in args]
        return int(getattr(self.lib, name)(*values))

    def array(self, values: np.ndarray) -> np.ndarray:
        return np.ascontiguousarray(values, dtype=self.dtype)


def load(so: Path, dtype: type) -> Build:
    return Build(ctypes.CDLL(str(so)), dtype)


def double_library(folder: Path, law: str | None = LAW) -> Build:
    """The committed double build (generated/paper_full), compiled as the float one is."""
    return load(shared_library(GENERATED / PREFIX, folder / "double.so", law), np.float64)


def float_library(folder: Path, law: str | None = LAW) -> Build:
    return load(shared_library(write_float_c(folder, (law,) if law else ()), folder / "float.so", law), np.float32)


def hover() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """x, u at hover and the frame's parameters p, in double."""
    folder = GENERATED / PREFIX
    p = np.array(__import__("json").loads((folder / "manifest.json").read_text())["defaults"]["p"])
    x, u = ca.Function.load(str(folder / "hover_trim.casadi"))(0.0, p)
    return np.array(x).ravel(), np.array(u).ravel(), p


def random_states(n: int, seed: int = 22) -> list[tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """(x, u, d): positions ±10 m, speeds ±5 m/s, any attitude, rates ±3 rad/s, rotor speeds, currents and voltages
    within ±30 % of hover, commands 0.2-0.9, wind ±5 m/s."""
    rng = np.random.default_rng(seed)
    x_hover, _, _ = hover()
    out = []
    for _ in range(n):
        x = x_hover.copy()
        x[0:3] = rng.uniform(-10, 10, 3)
        x[3:6] = rng.uniform(-5, 5, 3)
        q = rng.normal(size=4)
        x[6:10] = q / np.linalg.norm(q)
        x[10:13] = rng.uniform(-3, 3, 3)
        x[13:] = x_hover[13:] * rng.uniform(0.7, 1.3, len(x) - 13)
        out.append((x, rng.uniform(0.2, 0.9, 4), rng.uniform(-5, 5, 3)))
    return out


def dynamics(build: Build, x: np.ndarray, u: np.ndarray, d: np.ndarray, p: np.ndarray) -> np.ndarray:
    xdot = build.array(np.zeros(len(x)))
    status = build.call(f"{PREFIX}_dynamics", build.array(x), build.array(u), build.array(d), build.array(p), xdot)
    assert status == 0, status
    return xdot.astype(np.float64)


def dynamics_errors(single: Build, double: Build, n: int = 100) -> tuple[float, float, np.ndarray]:
    """The largest relative error of float `dynamics` at hover and over n random states. Both builds take the same,
    float-representable inputs (so the difference is the float arithmetic alone); component i's error is taken
    relative to |ẋ_i| + s_i, s_i its RMS over the random states, which keeps it defined where ẋ_i is near 0
    (at hover every rate is, as differences of terms of the size of g)."""
    _, _, p = hover()
    p32 = p.astype(np.float32).astype(np.float64)
    cases = [(a.astype(np.float32).astype(np.float64) for a in case) for case in random_states(n)]
    cases = [tuple(c) for c in cases]
    reference = np.array([dynamics(double, x, u, d, p32) for x, u, d in cases])
    scale = np.sqrt(np.mean(reference**2, axis=0))
    computed = np.array([dynamics(single, x, u, d, p32) for x, u, d in cases])
    random = np.abs(computed - reference) / (np.abs(reference) + scale)
    x_h, u_h, _ = (a.astype(np.float32).astype(np.float64) for a in hover())
    d0 = np.zeros(3)
    at_hover = np.abs(dynamics(single, x_h, u_h, d0, p32) - dynamics(double, x_h, u_h, d0, p32))
    at_hover /= np.abs(dynamics(double, x_h, u_h, d0, p32)) + scale
    return float(at_hover.max()), float(random.max()), random.max(axis=0)


def closed_loop(build: Build, t_final: float | None = None) -> tuple[np.ndarray, np.ndarray]:
    """The paper scenario at its 1 kHz: each period the law's controller, then `substeps` RK4 `step`s with its
    commands held (and the ground where the scenario has it). The states and Euler angles (double `attitude`)
    of every period."""
    from quadsym.runtime.flight.plan import plan
    from quadsym.runtime.flight.results import euler_angles
    from quadsym.runtime.vehicle.vehicle import Vehicle

    vehicle = Vehicle.load()
    scenario = load_scenario()
    flight = plan(vehicle, scenario, t_final)
    a = build.array
    x, xc, p, k = a(flight.x0), a(flight.xc0), a(vehicle.p), a(flight.k)
    u, xc_next, dt = a(np.zeros(vehicle.n_rotors)), a(np.zeros(len(xc))), a(np.array([flight.period]))
    above = a(np.zeros(len(x)))
    refs, winds = a(flight.refs), a(flight.winds)
    h = flight.period / flight.substeps
    xs = np.zeros((flight.n_periods + 1, len(x)))
    xs[0] = x
    for j in range(flight.n_periods):
        ref, wind = a(refs[j]), a(winds[j])
        assert build.call(f"{PREFIX}_{LAW}_controller", x, xc, ref, p, k, dt, u, xc_next) == 0
        xc[:] = xc_next
        for _ in range(flight.substeps):
            assert build.call(f"{PREFIX}_step", x, u, wind, p, h) == 0, j
        if flight.ground:
            above[:] = x
            build.call(f"{PREFIX}_{LAW}_ground", above, x)
        xs[j + 1] = x
    return xs, euler_angles(vehicle, xs)


def closed_loop_difference(single: Build, double: Build, t_final: float | None = None) -> tuple[float, float, int]:
    """The largest attitude (degrees, any Euler angle) and position (m) difference of the float flight from the
    double one, and the number of periods."""
    xs_f, e_f = closed_loop(single, t_final)
    xs_d, e_d = closed_loop(double, t_final)
    attitude = float(np.degrees(np.abs(e_f - e_d)).max())
    position = float(np.linalg.norm(xs_f[:, 0:3] - xs_d[:, 0:3], axis=1).max())
    return attitude, position, len(xs_f) - 1


STACK_GOAL = 2048  # bytes, for dynamics and step each


def deepest_stack(callgraph: Path, root: str) -> int:
    """The largest stack a call of `root` can use: its frame and its deepest callee's, down the call graph of
    gcc's -fcallgraph-info=su (libm's own frames, outside the object, not counted)."""
    import re

    frames, calls = {}, {}
    for line in callgraph.read_text().splitlines():
        if node := re.match(r'node: \{ title: "([^"]+)" label: "[^"]*\\n(\d+) bytes', line):
            frames[node[1]] = int(node[2])
        elif edge := re.match(r'edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"', line):
            calls.setdefault(edge[1], []).append(edge[2])

    def depth(name: str, seen: frozenset[str] = frozenset()) -> int:
        below = [depth(c, seen | {name}) for c in calls.get(name, []) if c not in seen]
        return frames.get(name, 0) + max(below, default=0)

    return depth(root)


def cortex_m4f(model: Path) -> list[str] | None:
    """text, data, bss of the float objects built for a Cortex-M4F (-Os), the largest stack frames from
    -fstack-usage, and any double-precision routine (__aeabi_d*) or allocator they call; None without the
    toolchain."""
    if shutil.which(ARM_CC) is None or shutil.which(ARM_SIZE) is None:
        return None
    lines = []
    for source in sources(model):
        obj = source.with_suffix(".m4f.o")
        flags = [*STRICT_FLAGS, *FLOAT_FLAGS, *M4F_FLAGS, "-fstack-usage", "-fcallgraph-info=su"]
        subprocess.run([ARM_CC, *flags, "-I", str(source.parent), "-c", str(source), "-o", str(obj)], check=True)
        size = subprocess.run([ARM_SIZE, str(obj)], capture_output=True, text=True, check=True).stdout.splitlines()
        lines.append(f"  {source.name}: {size[1].split()[0]} B text, {size[1].split()[1]} B data (arm-none-eabi-size)")
        usage = [line.split("\t") for line in obj.with_suffix(".su").read_text().splitlines()]
        api = [(int(n), where.rsplit(":", 1)[-1]) for where, n, _ in usage if not where.endswith("_casadi_f0")]
        top = sorted(api, reverse=True)[:4]
        lines.append(f"    largest stack frames: {', '.join(f'{name} {n} B' for n, name in top)}")
        if source.name == f"{PREFIX}.c":
            deepest = {f: deepest_stack(obj.with_suffix(".ci"), f"{PREFIX}_{f}") for f in ("dynamics", "step")}
            verdict = "met" if max(deepest.values()) <= STACK_GOAL else "not met"
            lines.append(f"    deepest stack: dynamics {deepest['dynamics']} B, step {deepest['step']} B"
                         f" (goal ≤ {STACK_GOAL} B each: {verdict})")  # fmt: skip
        symbols = subprocess.run(["arm-none-eabi-nm", "-u", str(obj)], capture_output=True, text=True).stdout
        bad = sorted({s.split()[-1] for s in symbols.splitlines() if "__aeabi_d" in s or "malloc" in s})
        lines.append(f"    double routines or allocators called: {', '.join(bad) or 'none'}")
    return lines


QEMU = "qemu-arm"
HARNESS = Path(__file__).with_name("m4f_harness.c")
EMULATED_SECONDS = 2.0  # of the paper scenario: 2,000 periods, a few seconds under the emulator


def emulation_missing() -> str | None:
    """What the emulated run lacks here (a tool and its Debian package), or None."""
    if shutil.which(ARM_CC) is None:
        return f"{ARM_CC} not installed (apt-get install gcc-arm-none-eabi)"
    found = subprocess.run([ARM_CC, *M4F_FLAGS, "-print-file-name=libm.a"], capture_output=True, text=True).stdout
    if not Path(found.strip()).is_absolute():
        return "newlib for arm-none-eabi not installed (apt-get install libnewlib-arm-none-eabi)"
    return None if shutil.which(QEMU) else f"{QEMU} not installed (apt-get install qemu-user)"


def m4f_executable(model: Path, target: Path) -> Path:
    """benchmarks/m4f_harness.c with the float model and paper law, for a Cortex-M4F (its -Os build), static, with
    no C library start-up: what qemu-arm's user mode runs."""
    flags = [*M4F_FLAGS, "-nostartfiles", "--specs=nosys.specs", "-static", f"-I{model}", f"-I{model / LAW}"]
    subprocess.run([ARM_CC, *flags, str(HARNESS), *map(str, sources(model)), "-lm", "-o", str(target)], check=True)
    return target


def _f32(*arrays: np.ndarray | float) -> bytes:
    return b"".join(np.asarray(a, dtype="<f4").tobytes() for a in arrays)


def _i32(*values: int) -> bytes:
    return np.asarray(values, dtype="<i4").tobytes()


def emulated(exe: Path, cases: list[tuple[np.ndarray, np.ndarray, np.ndarray]], t_final: float) -> tuple[np.ndarray,
             np.ndarray]:  # fmt: skip
    """On qemu-arm: `dynamics` at each case (x, u, d), and the paper scenario's first t_final seconds flown as
    closed_loop flies it; the float results as doubles. Debian 12's qemu-arm cannot load an M-profile binary in
    user mode (an assertion in page_set_flags), so its default ARMv7-A core runs it: the same Thumb-2 and
    single-precision VFP instructions."""
    from quadsym.runtime.flight.plan import plan
    from quadsym.runtime.vehicle.vehicle import Vehicle

    flight = plan(Vehicle.load(), load_scenario(), t_final)
    data = _i32(len(cases)) + b"".join(_f32(*case) for case in cases)
    data += _i32(flight.n_periods, flight.substeps, int(flight.ground)) + _f32(flight.period, flight.x0, flight.xc0)
    data += _f32(flight.k) + _f32(np.hstack([flight.refs[: flight.n_periods], flight.winds[: flight.n_periods]]))
    out = subprocess.run([QEMU, str(exe)], input=data, capture_output=True, timeout=300, check=True).stdout
    values = np.frombuffer(out, dtype="<f4").astype(np.float64)
    nx = len(flight.x0)
    xdots = values[: len(cases) * nx].reshape(len(cases), nx)
    xs = np.vstack([flight.x0.astype(np.float32), values[len(cases) * nx :].reshape(flight.n_periods, nx)])
    return xdots, xs


def emulated_difference(model: Path, single: Build, folder: Path) -> tuple[float, float, float]:
    """The emulated build against the host's float build of the same C: the largest relative difference of
    `dynamics` over hover and 20 random states (as dynamics_errors measures), and of the first EMULATED_SECONDS
    of the paper scenario the largest attitude (degrees) and position (m) difference."""
    x_h, u_h, p = hover()
    cases = [(x_h, u_h, np.zeros(3)), *random_states(20)]
    cases = [tuple(a.astype(np.float32).astype(np.float64) for a in case) for case in cases]
    xdots, xs = emulated(m4f_executable(model, folder / "m4f_harness.elf"), cases, EMULATED_SECONDS)
    p32 = p.astype(np.float32).astype(np.float64)
    host = np.array([dynamics(single, x, u, d, p32) for x, u, d in cases])
    scale = np.sqrt(np.mean(host**2, axis=0))
    relative = float((np.abs(xdots - host) / (np.abs(host) + scale)).max())
    xs_host, e_host = closed_loop(single, EMULATED_SECONDS)
    from quadsym.runtime.flight.results import euler_angles
    from quadsym.runtime.vehicle.vehicle import Vehicle

    attitude = float(np.degrees(np.abs(euler_angles(Vehicle.load(), xs) - e_host)).max())
    position = float(np.linalg.norm(xs[:, 0:3] - xs_host[:, 0:3], axis=1).max())
    return relative, attitude, position


def dynamics_ns(float_model: Path) -> tuple[float, float]:
    """ns per `dynamics` call of the committed double build and of the float one, each built as the runtime builds
    the library (host flags), side by side."""
    from benchmarks.calls import FLAGS, c_ns

    nx, nu = 25, 4
    double = GENERATED / PREFIX / f"{PREFIX}.c"
    symbols = (f"{PREFIX}_dynamics", f"{PREFIX}_p_default")
    runs = [
        (c_ns([double], *symbols, nx, nu), c_ns([float_model / f"{PREFIX}.c"], *symbols, nx, nu, flags=[*FLAGS,
         "-DREAL=float"]))
        for _ in range(3)
    ]  # fmt: skip
    return min(r[0] for r in runs), min(r[1] for r in runs)


def report() -> list[str]:
    from benchmarks.machine import describe

    lines = list(describe())
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        single, double = float_library(folder), double_library(folder)
        start = time.perf_counter()
        hover_error, random_error, per_state = dynamics_errors(single, double)
        lines.append("dynamics, float against double at the same float inputs (relative to |xdot_i| + RMS_i):")
        lines.append(f"  at hover {hover_error:.2e}   at 100 random states {random_error:.2e}   (float eps 5.96e-08)")
        worst = int(np.argmax(per_state))
        lines.append(f"  worst state derivative: index {worst} ({per_state[worst]:.2e})")
        attitude, position, n = closed_loop_difference(single, double)
        lines.append(f"paper scenario, {n} periods at 1 kHz (float controller + float RK4 step against double):")
        lines.append(f"  largest attitude difference {attitude:.3e} deg   largest position difference {position:.3e} m")
        lines.append(f"  ({time.perf_counter() - start:.1f} s)")
        double_ns, float_ns = dynamics_ns(write_float_c(folder / "timed", ()))
        lines.append(
            f"dynamics on this machine (host flags): double {double_ns:.1f} ns, float {float_ns:.1f} ns per call"
            f" (float/double {float_ns / double_ns:.2f}×)"
        )
        m4f_model = write_float_c(folder / "m4f")
        m4f = cortex_m4f(m4f_model)
        lines += ["Cortex-M4F (-Os):", *m4f] if m4f is not None else [f"Cortex-M4F: {ARM_CC} not installed"]
        missing = emulation_missing()
        if missing is None:
            relative, attitude, position = emulated_difference(m4f_model, single, folder)
            lines.append(f"  on {QEMU} against the host's float build: dynamics {relative:.2e} relative; the paper"
                         f" scenario's first {EMULATED_SECONDS:g} s {attitude:.2e} deg, {position:.2e} m")  # fmt: skip
        else:
            lines.append(f"  not run on an emulated core: {missing}")
    return lines


if __name__ == "__main__":
    for line in report():
        print(line, flush=True)
