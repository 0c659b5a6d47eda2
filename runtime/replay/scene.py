"""What the page draws of a frame, in body axes (FLU) about the model origin: the body, arms, rotors, payloads
and parts, from the frame file's own numbers."""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

from quadsym.runtime.spec.frame import Frame
from quadsym.runtime.spec.mass import axis_quaternion, mass_properties, origin, zyx_rotation


def _xyzw(wxyz: np.ndarray) -> list[float]:
    """three.js orders a quaternion x, y, z, w."""
    return [float(wxyz[1]), float(wxyz[2]), float(wxyz[3]), float(wxyz[0])]


def scene(frame: Frame) -> dict[str, object]:
    """JSON-ready geometry: every position is about the model origin (the body centre or the centre of mass,
    as the frame's [inertia] reference says), since that is the point the results' x, y, z follow."""
    props = mass_properties(frame)
    shift = origin(frame, props)

    def at(position: tuple[float, float, float]) -> list[float]:
        return [float(v) for v in np.asarray(position, dtype=float) - shift]

    rotors = [
        {
            "position": at(r.position),
            "axis": [float(a) for a in r.axis],
            "quaternion": _xyzw(axis_quaternion(r.axis)),
            "spin": r.spin,
        }
        for r in frame.rotors
    ]
    parts = []
    for part in frame.parts:
        rotation = Rotation.from_matrix(zyx_rotation(*part.orientation)).as_quat()  # x, y, z, w
        dims = {k: (list(v) if isinstance(v, (list, tuple)) else v) for k, v in part.dimensions.items()}
        parts.append(
            {
                "name": part.name,
                "shape": part.shape,
                "mass": part.mass,
                "position": at(part.position),
                "quaternion": [float(q) for q in rotation],
                "dimensions": dims,
            }
        )
    return {
        "name": frame.name,
        "body": {"size": list(frame.body.size), "centre": at((0.0, 0.0, 0.0))},
        "rotors": rotors,
        "radius": frame.value("propeller.radius"),
        "k_F": frame.value("propeller.k_F"),
        "weight": props.mass * frame.value("environment.g"),
        "payloads": [{"name": p.name, "mass": p.mass, "position": at(p.position)} for p in frame.payloads],
        "parts": parts,
        "centre_of_mass": at(tuple(props.centre)),
        "span": float(max(np.linalg.norm(r.position[:2]) for r in frame.rotors) + frame.value("propeller.radius")),
    }
