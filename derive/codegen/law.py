"""A control law emitted beside a model: its controller built in CasADi from the model's own functions (read
from the model's files, so that no SymPy is needed), its gains placed by the law's rules for the frame's numbers,
and its closed loops written by the C backend around the model's dynamics.

A law's folder holds `<prefix>_<law>.{c,h}`, its kernels, `controller.casadi` and a manifest of its own; the C is
one translation unit that carries the dynamics kernels again, so that the loops inline them."""

from __future__ import annotations

import json
import tempfile
from pathlib import Path

import casadi as ca
import numpy as np

from quadsym.derive.codegen.backends import Files
from quadsym.derive.codegen.backends.c.backend import BACKEND as C
from quadsym.derive.codegen.backends.c.backend import render as render_c
from quadsym.derive.codegen.backends.c.loops import law_loop_specs
from quadsym.derive.codegen.backends.casadi.backend import BACKEND as CASADI
from quadsym.derive.codegen.backends.manifest.backend import BACKEND as MANIFEST
from quadsym.derive.codegen.backends.manifest.backend import render as render_manifest
from quadsym.derive.codegen.context import EmitContext, Emitted, spec_of
from quadsym.runtime.control.law import GainContext, Law, ModelView, gain_vector, law_digest, named
from quadsym.runtime.errors import InputError
from quadsym.runtime.spec.manifest import Manifest
from quadsym.runtime.spec.quantities import Group, Layout
from quadsym.runtime.spec.structure import full_command_thrust

MODEL_FUNCTIONS = ("dynamics", "ground", "attitude", "allocation", "thrust_to_command", "mixer", "hover_trim")
MODEL_GROUPS = ("x", "u", "d", "p", "euler", "wrench", "pack")


def layout_of(manifest: Manifest) -> Layout:
    s = manifest.structure
    rotor = (s.get("rotor_model", "bldc"), bool(s.get("thrust_scaling", False)))  # absent for a BLDC frame
    return Layout(s["n_rotors"], s["tilted"], s["aerodynamics"], s["ground_effect"], s["ocv_points"], *rotor)


def model_functions(files: Files) -> dict[str, ca.Function]:
    """The model's CasADi functions, from the bytes of its .casadi files."""
    out = {}
    with tempfile.TemporaryDirectory() as tmp:
        for name in (*MODEL_FUNCTIONS, "jac_x", "jac_u"):
            path = Path(tmp) / f"{name}.casadi"
            path.write_bytes(files[path.name])
            out[name] = ca.Function.load(str(path))
    return out


def _fail(law: Law, origin: str, problem: str) -> InputError:
    one_line = " ".join(problem.split())
    return InputError(origin or law.source.split(":")[0], "controller.law", f"law {law.name}: {one_line}"[:400])


def build_controller(law: Law, f: dict[str, ca.Function], groups: dict[str, Group], origin: str = "") -> ca.Function:
    """controller(x, xc, ref, p, k, dt) → (u, xc_next) of the law on this model."""
    sym = {s: ca.SX.sym(s, len(groups[s])) for s in ("x", "xc", "ref", "p", "k")}
    dt = ca.SX.sym("dt")
    p_names = groups["p"].names
    view = ModelView(
        **{s: named(sym[s], groups[s]) for s in ("x", "xc", "ref", "k", "p")},
        dt=dt,
        n_rotors=len(groups["u"]),
        functions=f,
        p_vector=sym["p"],
        x_vector=sym["x"],
        mass=sym["p"][p_names.index("m")],
        gravity=sym["p"][p_names.index("g")],
    )
    try:
        result = law.build(view)
    except InputError:
        raise
    except Exception as exc:  # noqa: BLE001 - a user's builder: any failure is reported as one line
        raise _fail(law, origin, f"its builder raised {type(exc).__name__}: {exc}") from None
    u, xc_next = result if isinstance(result, tuple) else (result, ca.SX(0, 1))
    u, xc_next = ca.SX(u), ca.SX(xc_next)
    if u.numel() != len(groups["u"]) or xc_next.numel() != len(groups["xc"]):
        raise _fail(
            law,
            origin,
            f"its builder returned {u.numel()} commands and {xc_next.numel()} next states; this vehicle needs"
            f" {len(groups['u'])} and {len(groups['xc'])}",
        )
    inputs = [sym["x"], sym["xc"], sym["ref"], sym["p"], sym["k"], dt]
    try:
        return ca.Function(
            "controller",
            inputs,
            [ca.vec(u), ca.vec(xc_next)],
            ["x", "xc", "ref", "p", "k", "dt"],
            ["u", "xc_next"],
            {"cse": True},  # one evaluation of what the model's functions share (the allocation's inverse: 3 calls)
        )
    except RuntimeError as exc:
        text = " ".join(str(exc).split())
        free = text.split("free variables:")[-1].strip()[:120] if "free variables" in text else text[-120:]
        raise _fail(law, origin, f"its builder uses a symbol it was not given ({free})") from None


def gain_context(
    f: dict[str, ca.Function], manifest: Manifest, settings: dict[str, float], period: float
) -> GainContext:
    """What the law's rules read, computed from the model's CasADi functions at the frame's parameters."""
    p = np.array(manifest.defaults["p"], dtype=float)
    n = manifest.structure["n_rotors"]

    def command(force: float) -> float:
        return float(f["thrust_to_command"](np.full(n, force), p)[0])

    def hover() -> tuple[np.ndarray, np.ndarray]:
        x, u = f["hover_trim"](0.0, p)
        return np.array(x).ravel(), np.array(u).ravel()

    def jacobians(x: np.ndarray, u: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        d = np.zeros(len(manifest.groups["d"]))
        return np.array(f["jac_x"](x, u, d, p)), np.array(f["jac_u"](x, u, d, p))

    return GainContext(
        parameters=dict(zip(manifest.groups["p"].names, p.tolist(), strict=True)),
        n_rotors=n,
        thrust_max=full_command_thrust(command),
        period=period,
        settings=settings,
        hover=hover,
        jacobians=jacobians,
        states=manifest.groups["x"],
    )


def law_context(
    law: Law, model_files: Files, settings: dict[str, float], period: float, origin: str = ""
) -> EmitContext:
    manifest = Manifest.from_json(json.loads(model_files["manifest.json"]))
    f = model_functions(model_files)
    groups = {s: manifest.groups[s] for s in MODEL_GROUPS if s in manifest.groups}
    groups |= law.groups(layout_of(manifest))
    controller = build_controller(law, f, groups, origin)
    emitted = {
        "controller": Emitted(
            controller, f"{law.title}: ESC commands and the next controller state", {"u": "u", "xc_next": "xc"}
        ),
        "dynamics": Emitted(f["dynamics"], "", {"xdot": "x"}),
        "ground": Emitted(f["ground"], "the model's ground (as in the model's C)", {"x_ground": "x"}),
    }
    api = {name: spec_of(name, emitted[name], groups) for name in ("controller", "ground")} | law_loop_specs(groups)
    k = gain_vector(law, groups["k"], gain_context(f, manifest, settings, period), origin)
    structure = dict(manifest.structure, law=law.name, law_digest=law_digest(law))
    return EmitContext(
        options=manifest.options,
        prefix=f"{manifest.prefix}_{law.name}",
        title=f"{law.title}, around the {manifest.options.describe()} model of frame '{manifest.frame['name']}'",
        groups=groups,
        functions=emitted,
        api=api,
        defaults={"p": list(manifest.defaults["p"]), "k": k},
        frame=manifest.frame,
        structure=structure,
        generator=manifest.generator,
        notes={"k_default": f"the gains law {law.name}'s rules place for the frame's numbers", "law": law.title},
        law=law.name,
        split=("dynamics", "controller"),
    )


def render_law(
    law: Law, model_files: Files, settings: dict[str, float], period: float, origin: str = "", real: str = "double"
) -> Files:
    """Every file of the law's folder, by name; with real="float" (or "mixed"), the folder of its C in single (or
    mixed) precision (for the batch loop of studies that ask for it): that C and its manifest alone."""
    ctx = law_context(law, model_files, settings, period, origin)
    if real != "double":
        files = render_c(ctx, {}, real)
        return files | render_manifest(ctx, files, real)
    files: Files = {}
    for backend in (CASADI, C, MANIFEST):
        files.update(backend.render(ctx, dict(files)))
    return files
