"""The text `quadsym derive` prints: mass properties, mixer, hover trim, errata, warnings, timing."""

from __future__ import annotations

import time

import numpy as np
import sympy as sp

from quadsym.derive.mechanics import mixer, trim
from quadsym.derive.model import SymbolicModel, inertia_matrix
from quadsym.derive.paper import errata
from quadsym.runtime.spec.authority import flight_warnings
from quadsym.runtime.spec.mass import mass_properties, origin
from quadsym.runtime.spec.options import Variant
from quadsym.runtime.spec.scenario import is_papers


def _matrix(rows: np.ndarray, fmt: str = "{:>11.5g}") -> list[str]:
    return ["    [" + " ".join(fmt.format(v + 0.0) for v in row) + " ]" for row in rows]


def _vector(v: np.ndarray) -> str:
    return "[" + ", ".join(f"{x + 0.0:.4g}" for x in v) + "]"


def summary(model: SymbolicModel) -> str:
    start = time.perf_counter()
    frame, d = model.frame, model.defaults
    values = {model.p[k]: v for k, v in d.items()}
    props = mass_properties(frame)
    centre = np.array([d["cx"], d["cy"], d["cz"]])
    about_origin = np.array(inertia_matrix(model.p).subs(values), dtype=float)
    origin_name = "the centre of mass" if frame.reference == "centre_of_mass" else "the body centre"
    exact = model.variant is Variant.FULL
    lines = [
        f"quadsym derive: frame '{frame.name}' ({frame.source}), model '{model.options.describe()}'",
        f"  rotors             {model.n_rotors}" + (" (tilted axes)" if frame.tilted else ", along body z"),
        f"  mass               {d['m']:.6g} kg",
        f"  model origin       {origin_name} {_vector(origin(frame, props))} m from the body centre",
        f"  centre of mass     {_vector(centre)} m from the origin ({np.linalg.norm(centre):.4f} m off)"
        + (
            ""
            if np.linalg.norm(centre) < 1e-12
            else "; the equations are written there (exact)"
            if exact
            else "; left out, as the paper does: the origin is taken for it"
        ),
        "  inertia tensor (kg·m², eq. 9)"
        + (" — measured override from the frame file" if frame.inertia_override else f", about {origin_name}"),
        *_matrix(about_origin),
    ]
    if exact and model.central:
        central = np.array(model.inertia.xreplace(model.central).subs(values), dtype=float)
        lines += ["  inertia tensor about the centre of mass (what `full` uses)", *_matrix(central)]
    rows = mixer.rows(model)
    a = np.array(mixer.mixer(model).subs(values), dtype=float)
    lines += [f"  mixer [{', '.join(rows)}] = A · [Ω_1², …] (eq. 20)", *_matrix(a)]
    if frame.tilted:
        lines.append("    the tilted rotors give lateral force: 6 rows; the allocation works on the thrust along their")
        lines.append("    mean axis and the three moments")
    hover = trim.hover_trim(model)
    lines += [
        "  hover trim",
        "    Ω (rad/s)  " + "  ".join(f"{v:.2f}" for v in hover.rates),
        "    i (A)      " + "  ".join(f"{v:.2f}" for v in hover.currents),
        "    U (V)      " + "  ".join(f"{v:.3f}" for v in hover.voltages),
        "    u          " + "  ".join(f"{v:.4f}" for v in hover.commands),
    ]
    if is_papers(frame):  # the paper's equations are of its own frame: elsewhere they mean nothing
        lines.append("  checks against the paper's printed equations")
        for f in errata.all_findings(model):
            mark = "agrees " if f.agrees else "ERRATUM"
            lines.append(f"    {mark} {f.label}: {f.detail}")
    thrust_mixer = np.array(mixer.thrust_mixer(model).subs(values), dtype=float)
    for note in flight_warnings(thrust_mixer, np.array(hover.commands), frame.source):
        lines.append(f"  note: {note}")
    ops = sp.count_ops(model.f)
    lines.append(
        f"  derived {len(model.x)} states, {len(model.u)} inputs, {len(model.d)} disturbance inputs,"
        f" {len(model.p)} parameters; f has {ops} operations before CSE"
    )
    lines.append(f"  derivation {model.seconds:.2f} s, checks {time.perf_counter() - start:.2f} s")
    return "\n".join(lines)
