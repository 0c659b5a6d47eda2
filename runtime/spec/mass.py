"""Mass properties of a frame (eq. 9, generalised) and the frame's parameter vector p, in NumPy.

The inertia formulas are written once, on plain arithmetic, so that they serve numbers here and SymPy symbols in
derive/mechanics/inertia.py alike: `frame_parts(frame, number)` asks `number(name, value)` for each of the frame's
numbers (the number itself here, a symbol there).
"""

from __future__ import annotations

import dataclasses
import warnings
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Generic, TypeVar

import numpy as np

from quadsym.runtime.errors import InputError
from quadsym.runtime.spec.frame import Frame
from quadsym.runtime.spec.frame import Part as FramePart
from quadsym.runtime.spec.quantities import PARAMETERS, Group

T = TypeVar("T")
Tensor = tuple[tuple[Any, Any, Any], tuple[Any, Any, Any], tuple[Any, Any, Any]]


def cuboid_tensor(mass: T, a: T, b: T, c: T) -> Tensor:
    """A solid cuboid a × b × c about its own centre."""
    return (
        (mass * (b * b + c * c) / 12, 0, 0),
        (0, mass * (a * a + c * c) / 12, 0),
        (0, 0, mass * (a * a + b * b) / 12),
    )


def cylinder_tensor(mass: T, radius: T, length: T) -> Tensor:
    """A solid cylinder along its own z about its centre."""
    across = mass * (3 * radius * radius + length * length) / 12
    return ((across, 0, 0), (0, across, 0), (0, 0, mass * radius * radius / 2))


def rod_tensor(mass: T, length: T) -> Tensor:
    """A thin rod along its own z about its centre."""
    across = mass * length * length / 12
    return ((across, 0, 0), (0, across, 0), (0, 0, 0))


def sphere_tensor(mass: T, radius: T) -> Tensor:
    """A solid sphere about its centre."""
    moment = 2 * mass * radius * radius / 5
    return ((moment, 0, 0), (0, moment, 0), (0, 0, moment))


def zyx_rotation(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """R = Rz(yaw)·Ry(pitch)·Rx(roll): a part's own axes in body axes."""
    cr, sr, cp, sp_, cy, sy = (f(a) for a in (roll, pitch, yaw) for f in (np.cos, np.sin))
    return np.array(
        [
            [cy * cp, cy * sp_ * sr - sy * cr, cy * sp_ * cr + sy * sr],
            [sy * cp, sy * sp_ * sr + cy * cr, sy * sp_ * cr - cy * sr],
            [-sp_, cp * sr, cp * cr],
        ]
    )


def rotated(tensor: Tensor, rotation: np.ndarray) -> Tensor:
    """R·T·Rᵀ: a tensor given in a part's own axes, in body axes (R numeric, T numbers or symbols)."""
    return tuple(
        tuple(
            sum(
                rotation[i, k] * tensor[k][m] * rotation[j, m]
                for k in range(3)
                for m in range(3)
                if rotation[i, k] and rotation[j, m]
            )
            for j in range(3)
        )
        for i in range(3)
    )  # type: ignore[return-value]


def part_tensor(part: FramePart) -> Tensor:
    """A part's own inertia about its centre, in body axes, by its shape's textbook formula."""
    m, dims = part.mass, part.dimensions
    own: Tensor = {
        "box": lambda: cuboid_tensor(m, *dims["size"]),  # type: ignore[misc]
        "cylinder": lambda: cylinder_tensor(m, dims["radius"], dims["length"]),
        "rod": lambda: rod_tensor(m, dims["length"]),
        "sphere": lambda: sphere_tensor(m, dims["radius"]),
        "point": lambda: ((0, 0, 0), (0, 0, 0), (0, 0, 0)),
    }[part.shape]()
    return rotated(own, zyx_rotation(*part.orientation))


def point_tensor(mass: T, r: Sequence[T]) -> Tensor:
    """A point mass at r about the origin: m·(|r|²·E − r·rᵀ) (Huygens–Steiner)."""
    x, y, z = r
    return (
        (mass * (y * y + z * z), -mass * x * y, -mass * x * z),
        (-mass * x * y, mass * (x * x + z * z), -mass * y * z),
        (-mass * x * z, -mass * y * z, mass * (x * x + y * y)),
    )


@dataclass(frozen=True)
class Part(Generic[T]):
    name: str
    mass: T
    position: tuple[T, T, T]  # its own centre of mass, about the body centre
    tensor: Tensor  # about its own centre of mass, body axes


def frame_parts(
    frame: Frame, number: Callable[[str, float], Any] = lambda _, v: v, combine_payloads: bool = False
) -> list[Part]:
    """The body, the rotors' point masses, the payloads and the [[part]]s, each number passed through
    `number(name, value)`. `combine_payloads` joins payloads and parts into one part first (mass, centre, tensor
    as numbers), so that a symbolic sum stays small however many a frame has."""
    m_b = number("m_b", frame.body.mass)
    a, b, c = (number(n, v) for n, v in zip("abc", frame.body.size, strict=True))
    parts: list[Part] = [Part("body", m_b, (0, 0, 0), cuboid_tensor(m_b, a, b, c))]
    zero: Tensor = ((0, 0, 0), (0, 0, 0), (0, 0, 0))
    points = [(f"rotor{i}", r.mass, r.position, zero) for i, r in enumerate(frame.rotors, 1)]
    payloads = [Part(p.name, p.mass, p.position, zero) for p in frame.payloads]
    payloads += [Part(p.name, p.mass, p.position, part_tensor(p)) for p in frame.parts]
    if combine_payloads and len(payloads) > 1:
        mass, centre, tensor = composite(payloads, lambda rows: np.array(rows, dtype=float))
        centre = centre.ravel()
        own = tensor - np.array(point_tensor(mass, centre))
        rows = tuple(tuple(number(f"I_payload_{i}{j}", own[i, j]) for j in range(3)) for i in range(3))
        points.append(("payloads", float(mass), tuple(centre), rows))
    else:
        points += [(p.name, p.mass, p.position, p.tensor) for p in payloads]
    for k, (name, mass, position, own_tensor) in enumerate(points, 1):
        r = tuple(number(f"{axis}_{k}", v) for axis, v in zip("xyz", position, strict=True))
        parts.append(Part(name, number(f"m_{k}", mass), (r[0], r[1], r[2]), own_tensor))
    return parts


def composite(parts: Sequence[Part], matrix: Callable[[Any], Any]) -> tuple[Any, Any, Any]:
    """Total mass, centre of mass (a column) and inertia about the body centre of rigidly joined parts;
    `matrix` builds the algebra's matrices (np.array, sympy.Matrix)."""
    mass = parts[0].mass
    for part in parts[1:]:
        mass = mass + part.mass
    moment = matrix([[0], [0], [0]])
    tensor = matrix(((0, 0, 0), (0, 0, 0), (0, 0, 0)))
    for part in parts:
        moment = moment + matrix([[v] for v in part.position]) * part.mass
        tensor = tensor + matrix(part.tensor) + matrix(point_tensor(part.mass, part.position))
    return mass, moment / mass, tensor


@dataclass(frozen=True)
class MassProperties:
    mass: float
    centre: np.ndarray  # the centre of mass, about the body centre
    inertia_body_centre: np.ndarray
    inertia_centre_of_mass: np.ndarray


def mass_properties(frame: Frame) -> MassProperties:
    mass, centre, tensor = composite(frame_parts(frame), lambda rows: np.array(rows, dtype=float))
    centre = centre.ravel()
    return MassProperties(float(mass), centre, tensor, tensor - np.array(point_tensor(mass, centre)))


def origin(frame: Frame, props: MassProperties) -> np.ndarray:
    """The model origin about the body centre: the body centre itself or the centre of mass."""
    return props.centre.copy() if frame.reference == "centre_of_mass" else np.zeros(3)


def inertia_about_origin(frame: Frame, props: MassProperties) -> np.ndarray:
    if frame.inertia_override is not None:
        return np.array(frame.inertia_override, dtype=float)
    return props.inertia_centre_of_mass if frame.reference == "centre_of_mass" else props.inertia_body_centre


class FrameWarning(UserWarning):
    """A frame that can be flown but whose numbers disagree with each other."""


MEASURED_SLACK = 0.02  # of its largest principal value: how far a measured tensor may fall below the masses' bound


def central_inertia(v: Mapping[str, float]) -> np.ndarray:
    """The inertia about the centre of mass from the parameters (I about the model origin, c its offset):
    J = I − m·(|c|²·E − c·cᵀ)."""
    tensor = np.array(
        [[v["I_xx"], v["I_xy"], v["I_xz"]], [v["I_xy"], v["I_yy"], v["I_yz"]], [v["I_xz"], v["I_yz"], v["I_zz"]]]
    )
    c = np.array([v["cx"], v["cy"], v["cz"]])
    return tensor - v["m"] * ((c @ c) * np.eye(3) - np.outer(c, c))


def physical_problem(tensor: np.ndarray) -> str:
    """What keeps a tensor about a centre of mass from being a rigid body's ("" if nothing): positive definite,
    and the triangle inequality of principal moments A + B ≥ C."""
    eig = np.linalg.eigvalsh((tensor + tensor.T) / 2)
    values = [float(f"{v:.6g}") for v in eig]
    if eig.min() <= 1e-12 * max(1.0, float(np.abs(eig).max())):
        return f"is not positive definite (principal values {values} kg·m²)"
    if eig[0] + eig[1] < eig[2] * (1 - 1e-12):
        return f"violates the triangle inequality of principal moments (A + B < C: {values} kg·m²)"
    return ""


def check_measured_inertia(frame: Frame) -> None:
    """Refuse a measured [inertia] tensor that is no rigid body's about the centre of mass; warn where it is smaller
    than the frame's own masses at their positions allow (each taken as a point, the least it can add): the tensor
    was measured before parts moved or were added."""
    assert frame.inertia_override is not None
    props = mass_properties(frame)
    measured = np.array(frame.inertia_override, dtype=float)
    central = measured
    if frame.reference == "body_centre":  # moved to the centre of mass (parallel axes)
        central = measured - np.array(point_tensor(props.mass, props.centre))
    problem = physical_problem(central)
    if problem:
        where = (
            ""
            if frame.reference == "centre_of_mass"
            else (
                f" (moved from the body centre to the centre of mass {np.round(props.centre, 6).tolist()} m,"
                f" {props.mass:g} kg)"
            )
        )
        raise InputError(frame.source, "inertia.tensor", f"about the centre of mass{where} it {problem}")
    masses = [(p.name, p.mass, p.position) for p in frame_parts(frame)]
    bound = {name: np.array(point_tensor(m, np.subtract(r, props.centre))) for name, m, r in masses}
    eig, vectors = np.linalg.eigh(central - sum(bound.values()))
    if eig[0] >= -MEASURED_SLACK * float(np.linalg.eigvalsh(central).max()):
        return
    axis = vectors[:, 0] * np.sign(vectors[np.argmax(np.abs(vectors[:, 0])), 0])
    share = {name: float(axis @ t @ axis) for name, t in bound.items()}
    rotors = sum(v for k, v in share.items() if k.startswith("rotor") and k[5:].isdigit())
    named = [(v, repr(k)) for k, v in share.items() if k != "body" and not (k.startswith("rotor") and k[5:].isdigit())]
    named += [(rotors, "the rotor hubs")]
    ignored = [name for v, name in sorted(named, reverse=True) if v > 0][:4]
    warnings.warn(
        f"{frame.source}: key 'inertia.tensor': the measured tensor is {-eig[0]:.3g} kg·m² smaller, about the axis"
        f" {np.round(axis, 3).tolist()}, than the frame's masses alone give where they are: it ignores where"
        f" {', '.join(ignored)} are now (measure it again, or leave it out so that the parts' sum stands)",
        FrameWarning,
        stacklevel=3,
    )


_TENSOR = {"I_xx": (0, 0), "I_yy": (1, 1), "I_zz": (2, 2), "I_xy": (0, 1), "I_xz": (0, 2), "I_yz": (1, 2)}


def released(frame: Frame, names: Sequence[str]) -> Frame:
    """The frame without the [[payload]]s and [[part]]s of these names (a KeyError names one it lacks)."""
    held = {p.name for p in (*frame.payloads, *frame.parts)}
    for name in names:
        if name not in held:
            raise KeyError(name)
    return dataclasses.replace(
        frame,
        payloads=tuple(p for p in frame.payloads if p.name not in names),
        parts=tuple(p for p in frame.parts if p.name not in names),
    )


def _released_tensor(frame: Frame, names: Sequence[str], point: np.ndarray) -> np.ndarray:
    """What the released parts added to the inertia tensor about `point` (body axes, about the body centre)."""
    gone = [p for p in frame_parts(frame) if p.name in names]
    total = np.zeros((3, 3))
    for part in gone:
        total += np.array(part.tensor, dtype=float) + np.array(
            point_tensor(part.mass, np.subtract(part.position, point))
        )
    return total


def _check_release(frame: Frame, names: Sequence[str], kept: MassProperties, central: np.ndarray) -> None:
    """Refuse a release that leaves no rigid body: the measured tensor less what the released masses added must
    stay positive definite about the new centre of mass (a tensor too small for what it is said to hold)."""
    problem = "has no mass left" if kept.mass <= 0 else physical_problem(central)
    if problem:
        keys = {p.name: f"payload[{i}]" for i, p in enumerate(frame.payloads, 1)}
        keys |= {p.name: f"part[{i}]" for i, p in enumerate(frame.parts, 1)}
        raise InputError(
            frame.source,
            keys[names[-1]],
            f"releasing {list(names)} leaves a body whose inertia about its centre of mass {problem}: the measured"
            " inertia.tensor is smaller than what these masses add to it",
        )


def parameter_values(frame: Frame, group: Group | None = None, released_names: Sequence[str] = ()) -> dict[str, float]:
    """The frame's value of every parameter, in the order of the parameter table; with `released_names`, after
    those payloads and parts have gone, about the same model origin (a measured tensor less what they added)."""
    group = group or PARAMETERS.group(frame.layout)
    point = origin(frame, mass_properties(frame))
    kept = released(frame, released_names)
    props = mass_properties(kept)
    if frame.inertia_override is not None:
        tensor = np.array(frame.inertia_override, dtype=float) - _released_tensor(frame, released_names, point)
        if released_names:
            central = tensor - np.array(point_tensor(props.mass, props.centre - point))
            _check_release(frame, released_names, props, central)
    else:  # the parts' sum about the body centre, moved to the origin
        tensor = props.inertia_body_centre - np.array(point_tensor(props.mass, props.centre))
        tensor += np.array(point_tensor(props.mass, props.centre - point))
    hubs = np.array([r.position for r in frame.rotors]) - point
    centre = props.centre - point
    out: dict[str, float] = {}
    for q in group.quantities:
        if q.name == "m":
            out[q.name] = props.mass
        elif q.name in _TENSOR:
            out[q.name] = float(tensor[_TENSOR[q.name]])
        elif q.name in ("cx", "cy", "cz"):
            out[q.name] = float(centre["xyz".index(q.name[1])])
        elif q.family in ("rx", "ry", "rz"):
            out[q.name] = float(hubs[q.rotor - 1, "xyz".index(q.family[1])])
        elif q.family in ("ax", "ay", "az"):
            out[q.name] = float(frame.rotors[q.rotor - 1].axis["xyz".index(q.family[1])])
        elif q.name in ("cd_x", "cd_y", "cd_z") and frame.aerodynamics is not None:
            out[q.name] = frame.aerodynamics.c_d["xyz".index(q.name[-1])]
        elif q.family in ("soc", "ocv") and frame.battery is not None:
            out[q.name] = frame.battery.ocv[q.rotor - 1][0 if q.family == "soc" else 1]
        else:
            out[q.name] = frame.value(q.source)
    return out


def parameter_vector(frame: Frame, group: Group, released_names: Sequence[str] = ()) -> np.ndarray:
    values = parameter_values(frame, group, released_names)
    return np.array([values[name] for name in group.names], dtype=float)


# ---- the vehicle as rigid bodies for a physics engine --------------------------------------------------------


def axis_quaternion(axis: Sequence[float]) -> np.ndarray:
    """The shortest rotation (w, x, y, z) that takes body z onto `axis`."""
    a = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    cross = np.cross([0.0, 0.0, 1.0], a)
    sine, cosine = float(np.linalg.norm(cross)), float(a[2])
    if sine < 1e-15:
        return np.array([1.0, 0.0, 0.0, 0.0]) if cosine > 0 else np.array([0.0, 1.0, 0.0, 0.0])
    half = 0.5 * np.arctan2(sine, cosine)
    return np.concatenate([[np.cos(half)], np.sin(half) * cross / sine])


def disc_tensor(i_rot: float, axis: np.ndarray) -> np.ndarray:
    """A thin disc about its centre: I_rot about its axis, I_rot/2 across (a physics engine needs A + B ≥ C)."""
    return i_rot / 2 * (np.eye(3) + np.outer(axis, axis))


@dataclass(frozen=True)
class MassSplit:
    """How the model's composite is shared between a carrier body and one thin disc per rotor."""

    carrier_mass: float
    carrier_com: np.ndarray  # about the model origin
    carrier_inertia: np.ndarray  # about carrier_com
    rotor_mass: float  # each rotor: a thin disc with axial inertia I_rot
    rotor_axial: float
    rotor_transverse: float
    rotor_positions: np.ndarray  # N × 3, about the model origin
    rotor_axes: np.ndarray  # N × 3 unit vectors

    def composite(self) -> tuple[float, np.ndarray, np.ndarray]:
        """Mass, centre of mass and inertia about the origin of carrier and rotors together."""
        n = len(self.rotor_positions)
        mass = self.carrier_mass + n * self.rotor_mass
        com = (self.carrier_mass * self.carrier_com + self.rotor_mass * self.rotor_positions.sum(axis=0)) / mass
        inertia = self.carrier_inertia + np.array(point_tensor(self.carrier_mass, self.carrier_com))
        for r, a in zip(self.rotor_positions, self.rotor_axes, strict=True):
            inertia = inertia + disc_tensor(self.rotor_axial, a) + np.array(point_tensor(self.rotor_mass, r))
        return mass, com, inertia


def rotor_axes(p: np.ndarray, group: Group) -> np.ndarray:
    """N × 3: the axes of a tilted layout's parameters, else body z for every rotor."""
    n = len(group.family("rx"))
    if "ax_1" not in group:
        return np.tile([0.0, 0.0, 1.0], (n, 1))
    return np.column_stack([p[group.family(f)] for f in ("ax", "ay", "az")])


def mass_split(p: np.ndarray, group: Group, radius: float) -> MassSplit:
    """The carrier gets what the rotor discs do not carry, so that the composite has mass m, its centre of mass at
    c = (cx, cy, cz) and inertia I + Σ I_rot·a_i·a_iᵀ about the origin (the `full` model's).

    A disc's axial inertia I_rot = m_disc·r²/2 fixes its mass (a few grams); its transverse inertia I_rot/2 and its
    mass are taken out of the carrier, whose centre of mass moves so that the composite's stays at c."""
    v = dict(zip(group.names, p, strict=True))
    inertia = np.array(
        [[v["I_xx"], v["I_xy"], v["I_xz"]], [v["I_xy"], v["I_yy"], v["I_yz"]], [v["I_xz"], v["I_yz"], v["I_zz"]]]
    )
    i_rot, centre = v["I_rot"], np.array([v["cx"], v["cy"], v["cz"]])
    positions = np.column_stack([p[group.family(f)] for f in ("rx", "ry", "rz")])
    axes = rotor_axes(p, group)
    n = len(positions)
    rotor_mass = 2.0 * i_rot / radius**2
    carrier_mass = v["m"] - n * rotor_mass
    if carrier_mass <= 0:
        raise ValueError("the rotor discs would outweigh the vehicle")
    carrier_com = (v["m"] * centre - rotor_mass * positions.sum(axis=0)) / carrier_mass
    about_origin = inertia.copy()
    for r, a in zip(positions, axes, strict=True):
        about_origin = about_origin - i_rot / 2 * (np.eye(3) - np.outer(a, a)) - np.array(point_tensor(rotor_mass, r))
    carrier_inertia = about_origin - np.array(point_tensor(carrier_mass, carrier_com))
    eig = np.linalg.eigvalsh(carrier_inertia)
    if eig.min() <= 0 or eig[0] + eig[1] < eig[2] * (1 - 1e-12):
        raise ValueError(f"the carrier body's inertia is not physical (principal values {eig.tolist()})")
    return MassSplit(carrier_mass, carrier_com, carrier_inertia, rotor_mass, i_rot, i_rot / 2, positions, axes)
