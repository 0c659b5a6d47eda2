"""FMI 2.0 Functional Mock-up Units from a vehicle's generated C: model exchange or co-simulation, the latter
optionally with a bundled control law closing the loop inside the FMU.

Every variable comes from the manifests' quantity tables (name, unit, meaning, bounds); modelDescription.xml and the
fmi2 wrapper are rendered from templates/, the wrapper compiled with the generated C into
binaries/<platform>/<modelIdentifier>.so, and the sources shipped under sources/ so that other systems can compile
it. No SymPy: only the generated code and its manifests.
"""

from __future__ import annotations

import hashlib
import json
import os
import platform
import shutil
import subprocess
import tempfile
import time
import uuid
import zipfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

import jinja2

from quadsym.runtime import __version__
from quadsym.runtime.errors import CompileError, InputError
from quadsym.runtime.export.units import Unit, parse_unit, per_second
from quadsym.runtime.files import atomic_write, check_output
from quadsym.runtime.spec.quantities import Group, Quantity
from quadsym.runtime.spec.scenario import MAX_SUBSTEPS, RK_METHODS
from quadsym.runtime.vehicle.library import cache_root, compiler, private_folder

if TYPE_CHECKING:
    from quadsym.runtime.vehicle.controller import Controller
    from quadsym.runtime.vehicle.vehicle import Vehicle

TEMPLATES = Path(__file__).parent / "templates"
HEADERS = Path(__file__).parent / "fmi2"  # the FMI 2.0.1 headers (Modelica Association, 2-clause BSD)
KINDS = ("cs", "me")
FLAGS = ("-std=c99", "-O2", "-fPIC")  # portable: no -march=native, so that the binary runs on any x86-64
DEFAULT_SUBSTEPS = 5  # RK4 steps per 1 ms: the paper scenario's h = 0.2 ms
STOP_TIME = 10.0  # s, the DefaultExperiment's


@dataclass
class Variable:
    """One ScalarVariable of modelDescription.xml."""

    name: str
    vr: int
    type: str  # Real, Integer, Boolean
    causality: str
    variability: str
    initial: str | None
    description: str
    unit: str | None = None
    start: str | None = None
    min: str | None = None
    max: str | None = None
    derivative: int | None = None  # the index (1-based) of the state this is the derivative of


@dataclass
class Layout:
    """The FMU's variables in order, with where each vector starts among the fmi2Reals."""

    variables: list[Variable] = field(default_factory=list)
    offsets: dict[str, int] = field(default_factory=dict)
    real_start: list[float] = field(default_factory=list)
    units: dict[str, Unit] = field(default_factory=dict)

    def real(self, q: Quantity, block: str, causality: str, variability: str, initial: str | None, start: float | None,
             derivative: int | None = None, unit: Unit | None = None) -> Variable:  # fmt: skip
        unit = unit or parse_unit(q.unit)
        if unit is not None:
            self.units.setdefault(unit.name, unit)
        description = q.meaning if unit is not None or q.unit in ("1", "") else f"{q.meaning} [{q.unit}]"
        bounds = q.bounds
        v = Variable(
            q.name,
            len(self.real_start),
            "Real",
            causality,
            variability,
            initial,
            description,
            unit.name if unit is not None and unit.name != "1" else None,
            None if start is None else _num(start),
            _num(bounds.low) if bounds.low != float("-inf") and initial != "calculated" else None,
            _num(bounds.high) if bounds.high != float("inf") and initial != "calculated" else None,
            derivative,
        )
        self.offsets.setdefault(block, v.vr)
        self.real_start.append(0.0 if start is None else float(start))
        self.variables.append(v)
        return v

    def block(self, group: Group, block: str, causality: str, variability: str, initial: str | None,
              starts: list[float] | None) -> None:  # fmt: skip
        self.offsets[block] = len(self.real_start)
        for i, q in enumerate(group.quantities):
            self.real(q, block, causality, variability, initial, None if starts is None else starts[i])

    def index(self, v: Variable) -> int:
        return self.variables.index(v) + 1


def _num(value: float) -> str:
    return repr(float(value) + 0.0)


@dataclass(frozen=True)
class Export:
    path: Path
    identifier: str
    kind: str
    build_seconds: float  # rendering, compiling and zipping
    variables: int


def _unique_names(variables: list[Variable], groups: list[str]) -> None:
    """A name two vectors share (a gain and a parameter, say) is qualified by its vector: "k.m"."""
    seen: dict[str, int] = {}
    for v in variables:
        seen[v.name] = seen.get(v.name, 0) + 1
    for v, group in zip(variables, groups, strict=True):
        if seen[v.name] > 1 and group not in ("x", ""):
            v.name = f"{group}.{v.name}"


def thrust_quantities(vehicle: Vehicle) -> tuple[list[Quantity], list[int], int]:
    """Each rotor's thrust k_F·Ω_i² where that is the whole thrust (no air loads, no ground effect): the
    quantities, the Ω_i state indices and k_F's index in p; none otherwise."""
    s = vehicle.manifest.structure
    p, x = vehicle.group("p"), vehicle.states
    if s.get("aerodynamics") or s.get("ground_effect") or "k_F" not in p:
        return [], [], -1
    try:
        omega = x.family("omega")
    except KeyError:
        return [], [], -1
    quantities = [
        Quantity(f"F_{i + 1}", "N", f"rotor {i + 1} thrust along its axis, k_F·Ω²") for i in range(len(omega))
    ]
    return quantities, omega, p.index("k_F")


def _law_gains(vehicle: Vehicle, controller: Controller) -> list[float]:
    """The law's gains for this vehicle's numbers at the default period (what its C's k_default holds for the
    frame it was generated from)."""
    from quadsym.runtime.control.law import DEFAULT_PERIOD, gain_vector
    from quadsym.runtime.vehicle.controller import gain_context

    ctx = gain_context(vehicle, controller.law.settings({}), DEFAULT_PERIOD)
    return gain_vector(controller.law, controller.group("k"), ctx)


def _default_substeps(vehicle: Vehicle, period: float) -> int:
    from quadsym.runtime.flight.plan import stable_substeps

    try:
        need = stable_substeps(vehicle.poles(), "rk4", period)
    except Exception:  # no finite linearisation: the flight itself will say
        need = 1
    return max(DEFAULT_SUBSTEPS, min(need, MAX_SUBSTEPS))


def layout(vehicle: Vehicle, kind: str, controller: Controller | None) -> tuple[Layout, dict[str, object]]:
    """The variables of the FMU and what the wrapper needs besides them."""
    from quadsym.runtime.control.law import DEFAULT_PERIOD

    me = kind == "me"
    lay, groups = Layout(), []
    x0, u0 = vehicle.hover()
    states = vehicle.states
    lay.block(states, "X", "output", "continuous", "exact", x0.tolist())
    groups += ["x"] * len(states)
    if me:
        lay.offsets["DX"] = len(lay.real_start)
        for i, q in enumerate(states.quantities):
            unit = parse_unit(q.unit)
            rate = per_second(unit) if unit is not None else None
            d = Quantity(f"der({q.name})", "", f"time derivative of {q.name}")
            lay.real(d, "DX", "local", "continuous", "calculated", None, derivative=i + 1, unit=rate)
            groups.append("")
    lay.block(vehicle.group("euler"), "EULER", "output", "continuous", "calculated", None)
    groups += ["euler"] * len(vehicle.group("euler"))
    thrusts, omega, k_f = thrust_quantities(vehicle)
    lay.offsets["F"] = len(lay.real_start)
    for q in thrusts:
        lay.real(q, "F", "output", "continuous", "calculated", None)
        groups.append("F")
    if controller is None:
        lay.block(vehicle.group("u"), "U", "input", "continuous", None, u0.tolist())
    else:
        lay.block(vehicle.group("u"), "U", "output", "continuous", "calculated", None)
    groups += ["u"] * len(vehicle.group("u"))
    d = vehicle.group("d")
    lay.block(d, "D", "input", "continuous", None, [0.0] * len(d))
    groups += ["d"] * len(d)
    if controller is not None:
        ref, xc, kg = controller.group("ref"), controller.group("xc"), controller.group("k")
        lay.block(ref, "REF", "input", "continuous", None, [0.0] * len(ref))
        lay.block(xc, "XC", "output", "continuous", "exact", [0.0] * len(xc))
        groups += ["ref"] * len(ref) + ["xc"] * len(xc)
    p = vehicle.group("p")
    lay.block(p, "P", "parameter", "tunable", "exact", vehicle.p.tolist())
    groups += ["p"] * len(p)
    extra: dict[str, object] = {}
    if controller is not None:
        lay.block(kg, "K", "parameter", "tunable", "exact", _law_gains(vehicle, controller))
        groups += ["k"] * len(kg)
        period = Quantity("period", "s", "the control law's period (its gains' defaults are for 1 ms)")
        lay.real(period, "PERIOD", "parameter", "fixed", "exact", DEFAULT_PERIOD)
        groups.append("")
        extra |= {"nref": len(ref), "nxc": len(xc), "nk": len(kg)}
    _unique_names(lay.variables, groups)
    substeps = _default_substeps(vehicle, DEFAULT_PERIOD)
    if not me:
        methods = ", ".join(f"{i} {m}" for i, m in enumerate(RK_METHODS))
        what = "per controller period" if controller is not None else "per communication step"
        lay.variables += [
            Variable("substeps", 0, "Integer", "parameter", "fixed", "exact",
                     f"Runge-Kutta steps {what}", None, str(substeps), "1", str(MAX_SUBSTEPS)),
            Variable("method", 1, "Integer", "parameter", "fixed", "exact",
                     f"the fixed-step Runge-Kutta method: {methods}", None, "0", "0", str(len(RK_METHODS) - 1)),
            Variable("ground", 0, "Boolean", "parameter", "fixed", "exact",
                     "the ground at z = 0 after each step: below it the vehicle is put back on it at rest", None,
                     "false"),
        ]  # fmt: skip
    extra |= {
        "nx": len(states),
        "nu": len(vehicle.group("u")),
        "nd": len(d),
        "np": len(p),
        "nf": len(thrusts),
        "omega_index": omega,
        "k_f_index": k_f,
        "substeps": substeps,
        "method": 0,
        "ground": False,
        "max_substeps": MAX_SUBSTEPS,
        "n_methods": len(RK_METHODS),
        "methods_text": " or ".join(f"{i} ({m})" for i, m in enumerate(RK_METHODS)),
    }
    return lay, extra


def _environment() -> jinja2.Environment:
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(TEMPLATES),
        keep_trailing_newline=True,
        trim_blocks=True,
        lstrip_blocks=True,
        undefined=jinja2.StrictUndefined,
        autoescape=False,
    )
    env.filters["num"] = _num
    env.filters["xml"] = lambda s: (
        str(s).replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;").replace('"', "&quot;")
    )
    return env


def _platform() -> tuple[str, str]:
    """The FMI 2.0 binaries folder and library suffix of this machine."""
    system, machine = platform.system(), platform.machine().lower()
    bits = "64" if machine in ("x86_64", "amd64", "aarch64", "arm64") else "32"
    folder = {"Linux": "linux", "Darwin": "darwin", "Windows": "win"}.get(system, system.lower()) + bits
    return folder, {"Darwin": ".dylib", "Windows": ".dll"}.get(system, ".so")


def check_arguments(vehicle: Vehicle, kind: str, law: str | None) -> Controller | None:
    """The kind and the law, before any work: an InputError naming the argument."""
    if kind not in KINDS:
        raise InputError(f"argument --kind {kind}", "--kind", "must be cs (co-simulation) or me (model exchange)")
    if law is None:
        return None
    if kind == "me":
        raise InputError(
            f"argument --law {law}", "--law", "a model-exchange FMU has no control law: use --kind cs with --law"
        )
    if ":" in law:
        raise InputError(f"argument --law {law}", "--law", "only a bundled law can be exported (paper, px4, ...)")
    from quadsym.runtime.control.laws import load_law

    return vehicle.controller(load_law(law, f"argument --law {law}", "--law"))


def check_fmu_path(out: str | Path) -> Path:
    """Before any work: a .fmu in an existing folder this process can write in."""
    path = Path(out)
    if not path.parent.is_dir():
        raise InputError(f"argument --out {path}", "--out", f"the folder {path.parent} does not exist")
    return check_output(path, "--out", (".fmu",))


def default_name(vehicle: Vehicle, kind: str, law: str | None) -> str:
    return f"{vehicle.manifest.prefix}{'_' + law if law else ''}_{kind}.fmu"


def export_fmu(vehicle: Vehicle, kind: str = "cs", law: str | None = None, out: str | Path | None = None) -> Export:
    """Build the FMU and write it atomically to `out` (default: <model>[_<law>]_<kind>.fmu here)."""
    controller = check_arguments(vehicle, kind, law)
    path = check_fmu_path(out if out is not None else default_name(vehicle, kind, law))
    start = time.perf_counter()
    model_folder = vehicle.library.folder
    law_folder = controller.library.folder if controller is not None else None
    model_prefix = vehicle.manifest.prefix
    law_prefix = controller.manifest.prefix if controller is not None else None
    identifier = law_prefix or model_prefix
    lay, extra = layout(vehicle, kind, controller)
    guid = _guid(model_folder, law_folder, kind, lay)
    frame = vehicle.frame.name if vehicle.frame is not None else vehicle.manifest.frame["name"]
    title = f"frame {frame}, {vehicle.manifest.options.variant.value} model" + (
        f", {law} law inside at its period" if law else ""
    )
    sources = [f"{identifier}_fmi2.c", f"{model_prefix}.c"] + ([f"{law_prefix}.c"] if law_prefix else [])
    context = {
        "version": __version__,
        "identifier": identifier,
        "guid": guid,
        "me": kind == "me",
        "title": title,
        "model_name": identifier,
        "description": f"quadsym {'model exchange' if kind == 'me' else 'co-simulation'}: {title}",
        "model_prefix": model_prefix,
        "law_prefix": law_prefix,
        "sources": sources,
        "units": sorted(lay.units.values(), key=lambda u: u.name),
        "variables": lay.variables,
        "offsets": sorted(lay.offsets.items(), key=lambda kv: kv[1]),
        "nr": len(lay.real_start),
        "real_start": [_num(v) for v in lay.real_start],
        "stop_time": STOP_TIME,
        "step_size": 1e-3 if kind == "cs" else None,
        **extra,
    }
    context.update(_structure(lay, kind))
    env = _environment()
    xml = env.get_template("modelDescription.xml.j2").render(context)
    wrapper = env.get_template("fmu.c.j2").render(context)
    with tempfile.TemporaryDirectory(prefix="quadsym-fmu-") as tmp:
        root = Path(tmp)
        src = root / "sources"
        src.mkdir()
        for folder in (model_folder, law_folder):
            if folder is not None:
                for f in sorted(folder.iterdir()):
                    if f.suffix in (".c", ".h"):
                        shutil.copyfile(f, src / f.name)
        for f in sorted(HEADERS.glob("*.h")):
            shutil.copyfile(f, src / f.name)
        (src / sources[0]).write_text(wrapper, encoding="utf-8")
        binaries, suffix = _platform()
        library = root / "binaries" / binaries / f"{identifier}{suffix}"
        library.parent.mkdir(parents=True)
        _compile([src / s for s in sources], src, library)
        (root / "modelDescription.xml").write_text(xml, encoding="utf-8")
        atomic_write(path, lambda tmp_path: _zip(root, tmp_path))
    return Export(path, identifier, kind, time.perf_counter() - start, len(lay.variables))


def _structure(lay: Layout, kind: str) -> dict[str, list[int]]:
    """ModelStructure: the outputs, the derivatives (model exchange) and the initial unknowns, by index."""
    outputs = [lay.index(v) for v in lay.variables if v.causality == "output"]
    derivatives = [lay.index(v) for v in lay.variables if v.derivative]
    initial = [
        lay.index(v)
        for v in lay.variables
        if (v.causality == "output" and v.initial in ("approx", "calculated")) or (v.derivative and kind == "me")
    ]
    return {"outputs": outputs, "derivatives": derivatives, "initial_unknowns": sorted(initial)}


def _guid(model_folder: Path, law_folder: Path | None, kind: str, lay: Layout) -> str:
    digest = hashlib.sha256()
    for folder in (model_folder, law_folder):
        if folder is not None:
            digest.update((folder / "manifest.json").read_bytes())
    digest.update(json.dumps([kind, __version__, lay.real_start, [v.name for v in lay.variables]]).encode())
    return "{" + str(uuid.UUID(bytes=digest.digest()[:16], version=5)) + "}"


def _object_key(cc: str, source: Path, include: Path) -> str:
    """What a generated source's object depends on: the compiler, the flags, the source, its header and kernels."""
    digest = hashlib.sha256("\0".join([cc, *FLAGS, source.name]).encode())
    for name in (source.name, f"{source.stem}.h", f"{source.stem}_kernels.c"):  # what a generated .c includes
        if (include / name).is_file():
            digest.update(name.encode() + b"\0" + (include / name).read_bytes())
    return digest.hexdigest()[:24]


def _compile(sources: list[Path], include: Path, library: Path) -> None:
    """The generated C's objects from the cache where built before (the kernels take seconds each), the rest at
    once, then the shared library."""
    cc = compiler()
    cache = private_folder(private_folder(cache_root() / "lib") / "fmu")
    objects = [s.with_suffix(".o") if s.stem.endswith("_fmi2") else cache / f"{s.stem}-{_object_key(cc, s, include)}.o"
               for s in sources]  # fmt: skip
    jobs = []
    for source, obj in zip(sources, objects, strict=True):
        if not obj.exists():
            partial = obj.with_name(f".{obj.name}.{os.getpid()}.part")
            cmd = [cc, *FLAGS, f"-I{include}", "-c", "-o", str(partial), str(source)]
            jobs.append((subprocess.Popen(cmd, stderr=subprocess.PIPE, text=True), partial, obj))
    errors = []
    for job, partial, obj in jobs:
        stderr = job.communicate()[1]
        if job.returncode != 0:
            errors.append(stderr)
            partial.unlink(missing_ok=True)
        else:
            os.replace(partial, obj)
    if not errors:
        cmd = [cc, "-shared", "-o", str(library), *map(str, objects), "-lm"]
        result = subprocess.run(cmd, capture_output=True, text=True)
        errors = [result.stderr] if result.returncode != 0 else []
    objects[0].unlink(missing_ok=True)
    if errors:
        raise CompileError(f"compiling the FMU {library.name} failed: {errors[0].strip()[:2000]}")


def _zip(root: Path, target: Path) -> None:
    with zipfile.ZipFile(target, "w", zipfile.ZIP_DEFLATED) as z:
        for f in sorted(root.rglob("*")):
            if f.is_file():
                z.write(f, f.relative_to(root).as_posix())
