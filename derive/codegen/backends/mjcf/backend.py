"""The MuJoCo target: the vehicle as MJCF (a free carrier body, one hinged disc per rotor, welded for a first-order
rotor) whose bodies add up to the derived composite at the frame's parameters. The runtime resets the bodies from
its own parameter vector."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from quadsym.derive.codegen.backends import Backend, Files
from quadsym.derive.codegen.context import EmitContext
from quadsym.derive.codegen.templates import environment
from quadsym.runtime.spec.mass import axis_quaternion, mass_split

TEMPLATES = Path(__file__).parent / "templates"
ARM_RADIUS_SHARE = 0.06  # arm radius as a share of the body height (drawing only)
DISC_THICKNESS = 0.01  # m, rotor disc drawn (drawing only)
TIMESTEP = 1e-4  # s, MuJoCo's default step here; the runtime sets the scenario's


def _vec(values: object) -> str:
    return " ".join(repr(float(v) + 0.0) for v in np.ravel(values))


def render(ctx: EmitContext, _: Files) -> Files:
    frame, model = ctx.model.frame, ctx.model
    radius = frame.value("propeller.radius")
    split = mass_split(np.array(model.default_vector), ctx.groups["p"], radius)
    # the frame's positions are about the body centre; the model's about its origin
    centre = np.array(frame.rotors[0].position) - split.rotor_positions[0]
    size = np.array(frame.body.size)
    inertia = split.carrier_inertia
    rotors = [
        {
            "index": i + 1,
            "position": split.rotor_positions[i],
            "quat": axis_quaternion(split.rotor_axes[i]),
            "mass": split.rotor_mass,
            "axial": split.rotor_axial,
            "transverse": split.rotor_transverse,
            "radius": radius,
            "half_thickness": DISC_THICKNESS / 2,
            "rgba": "0.85 0.25 0.2 0.6" if rotor.spin < 0 else "0.2 0.45 0.85 0.6",
        }
        for i, rotor in enumerate(frame.rotors)
    ]
    arms = [
        {
            "start": np.array([centre[0], centre[1], split.rotor_positions[i][2]]),
            "end": split.rotor_positions[i],
            "radius": ARM_RADIUS_SHARE * size[2],
        }
        for i in range(len(rotors))
    ]
    env = environment(TEMPLATES)
    env.filters["vec"] = _vec
    text = env.get_template("vehicle.xml.j2").render(
        title=f"MuJoCo model of frame '{frame.name}' for the physics-engine check",
        version=ctx.generator["quadsym"],
        frame_file=ctx.frame["file"],
        frame_sha256=ctx.frame["sha256"] or "-" * 16,
        name=frame.name,
        timestep=TIMESTEP,
        g=ctx.model.defaults["g"],
        carrier={
            "mass": split.carrier_mass,
            "com": split.carrier_com,
            "inertia": [inertia[0, 0], inertia[1, 1], inertia[2, 2], inertia[0, 1], inertia[0, 2], inertia[1, 2]],
        },
        body={"centre": centre, "half_size": size / 2},
        arms=arms,
        rotors=rotors,
        battery=frame.layout.battery,
        first_order=frame.layout.first_order,
    )
    return {f"{ctx.prefix}.xml": text.encode()}


BACKEND = Backend("mjcf", TEMPLATES, render)
