"""What the equation document shows, as LaTeX strings from SymPy's printer."""

from __future__ import annotations

from pathlib import Path

import jinja2
import sympy as sp

from quadsym.derive import __version__, kinematics, mixer, trim
from quadsym.derive.model import SymbolicModel

TEMPLATES = Path(__file__).parent / "templates"


def _latex(expr: sp.Basic) -> str:
    return sp.latex(expr, mul_symbol="dot", mat_delim="(")


def context(model: SymbolicModel) -> dict[str, object]:
    form = model.body_rate
    n = model.n_rotors
    velocities = sp.Matrix(form.velocities)
    rates = sp.Matrix([sp.Symbol(rf"\dot{{{sp.latex(v)}}}") for v in velocities])
    kin = kinematics.euler_kinematics()
    names = [q.name for q in model.states]
    actuator_rows = [
        (q.name, _latex(model.f[names.index(q.name)])) for q in model.states if q.name.startswith(("i_", "U_"))
    ]
    hover = trim.hover_trim(model)
    props = model.mass
    return {
        "version": __version__,
        "frame": model.frame,
        "frame_file": Path(model.frame.source).name,
        "variant": model.variant.value,
        "states": model.states,
        "inputs": model.inputs,
        "params": model.params.quantities,
        "defaults": model.defaults,
        "inertia_symbolic": _latex(props.inertia_body_centre),
        "mass_symbolic": _latex(props.mass),
        "com_symbolic": _latex(props.centre_of_mass.T),
        "rotation": _latex(kin.rotation),
        "rate_map": _latex(kin.rate_map),
        "rate_map_inverse": _latex(kin.rate_map_inverse),
        "mass_matrix": _latex(form.mass_matrix),
        "velocities": _latex(velocities),
        "accelerations": _latex(rates),
        "rigid_body": _latex(form.rigid_body),
        "gyroscopic": _latex(form.gyroscopic),
        "gravity": _latex(form.gravity),
        "forces": _latex(form.forces),
        "mixer": _latex(mixer.mixer(model)),
        "rotor_rows": _latex(form.residual(rates)[6:, 0]),
        "n_rotors": n,
        "actuator_rows": actuator_rows,
        "hover": hover,
    }


def render(model: SymbolicModel, suffix: str) -> str:
    template = {".md": "model.md.j2", ".tex": "model.tex.j2"}[suffix]
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(TEMPLATES),
        undefined=jinja2.StrictUndefined,
        keep_trailing_newline=True,
        autoescape=False,
    )
    return env.get_template(template).render(context(model))
