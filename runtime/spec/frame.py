"""Frame files: the TOML description of a multirotor, read and checked against the quantity tables."""

from __future__ import annotations

import hashlib
import math
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from quadsym.runtime.spec.quantities import FRAME, PARAMETERS, Entry, Layout
from quadsym.runtime.spec.reader import Reader, bundled_or_path, join, read_toml

FRAMES = Path(str(resources.files("quadsym.frames")))  # the bundled frames
PAPER_FRAME = FRAMES / "paper.toml"
REFERENCES = ("body_centre", "centre_of_mass")
N_ROTORS = (4, 12)  # the rotor counts the derivation accepts
COINCIDENT = 1e-9  # m: two hubs closer than this are one place
AXIS_PLAIN = (1e-150, 1e150)  # an axis whose largest component lies here is normalised as it is
LIFTLESS = 1e-9  # an axis with no more z component than this gives no lift
DISC_CLEARANCE = 0.1  # of the propeller radius: discs closer than this along their axis share a plane
SHAPES = {"box": ("size",), "cylinder": ("radius", "length"), "rod": ("length",), "sphere": ("radius",), "point": ()}
E_Z = (0.0, 0.0, 1.0)


@dataclass(frozen=True)
class Rotor:
    position: tuple[float, float, float]  # m, body axes, about the body centre
    spin: int  # +1 counter-clockwise, -1 clockwise, seen from the side its thrust points to
    mass: float  # kg, arm and motor as a point mass at the hub
    axis: tuple[float, float, float] = E_Z  # unit vector, body axes, along which it thrusts


@dataclass(frozen=True)
class Part:
    """A rigid part of a shape with its own inertia formula (runtime/spec/mass.py)."""

    name: str
    shape: str  # one of SHAPES
    mass: float  # kg
    position: tuple[float, float, float]  # m, its centre, body axes about the body centre
    orientation: tuple[float, float, float]  # rad: roll, pitch, yaw of its own axes (Z-Y-X)
    dimensions: dict[str, object]  # size (3 numbers), radius, length: as SHAPES says


@dataclass(frozen=True)
class PointMass:
    name: str
    position: tuple[float, float, float]  # m, body axes, about the body centre
    mass: float  # kg


@dataclass(frozen=True)
class Body:
    mass: float  # kg, a solid cuboid centred at the body centre
    size: tuple[float, float, float]  # a, b, c in m, along body x, y, z


@dataclass(frozen=True)
class Aerodynamics:
    k_d: float  # N·s²/m: rotor drag in the disc plane per rad/s
    k_z: float  # N·s²/m: along the axis
    c_d: tuple[float, float, float]  # N·s²/m²: body drag per body axis, ½·ρ·C_D·A


@dataclass(frozen=True)
class FirstOrderRotor:
    """[rotor_model] kind = "first_order": the speed lags ω_ref = command_scale·u + command_offset (PX4's Gazebo
    motor model), with no motor or ESC states."""

    command_scale: float  # rad/s per unit command
    command_offset: float  # rad/s at u = 0
    tau_up: float  # s, speeding up
    tau_down: float  # s, slowing down
    thrust_zero_speed: float | None = None  # m/s: thrust × clamp(1 − |v∥|/this, 0, 1); None: not scaled


@dataclass(frozen=True)
class Battery:
    """A Thevenin pack: cells in series, one RC pair, an open-circuit voltage table per cell."""

    cells: int
    capacity_ah: float
    r0: float  # Ω, whole pack
    r1: float  # Ω
    c1: float  # F
    ocv: tuple[tuple[float, float], ...]  # (state of charge, volts per cell), both increasing
    soc0: float
    aux_current: float  # A
    cutoff: float  # V per cell


@dataclass(frozen=True)
class Frame:
    name: str
    source: str
    sha256: str
    body: Body
    rotors: tuple[Rotor, ...]
    payloads: tuple[PointMass, ...]
    parts: tuple[Part, ...]
    values: dict[str, float]  # every number of the scalar sections, by dotted key ("propeller.k_F")
    reference: str  # the model origin: "body_centre" or "centre_of_mass"
    inertia_override: tuple[tuple[float, ...], ...] | None = None
    aerodynamics: Aerodynamics | None = None  # rotor and body drag ([aerodynamics])
    ground_effect: bool = False  # [ground_effect] enabled
    battery: Battery | None = None  # [battery]; without it the ESCs give k_esc·u
    first_order: FirstOrderRotor | None = None  # [rotor_model] kind = "first_order"; None: the BLDC motor and ESC

    @property
    def spins(self) -> tuple[int, ...]:
        return tuple(r.spin for r in self.rotors)

    @property
    def tilted(self) -> bool:
        return any(math.dist(r.axis, E_Z) > 1e-12 for r in self.rotors)

    @property
    def layout(self) -> Layout:
        return Layout(
            len(self.rotors),
            self.tilted,
            self.aerodynamics is not None,
            self.ground_effect,
            len(self.battery.ocv) if self.battery else 0,
            "first_order" if self.first_order else "bldc",
            bool(self.first_order and self.first_order.thrust_zero_speed is not None),
        )

    def value(self, key: str) -> float:
        return self.values[key]


def _scalar_sections() -> dict[str, list[Entry]]:
    """[propeller], [motor], [esc], [environment], [body]: one entry per key, from the quantity tables."""
    sections: dict[str, list[Entry]] = {}
    for entry in PARAMETERS.entries + FRAME.entries:
        key = entry.source or entry.name
        section, _, name = key.partition(".")
        if (
            entry.per_rotor
            or entry.when not in ("", "bldc")
            or not name
            or section in ("rotor", "payload", "part", "inertia")
        ):
            continue
        sections.setdefault(section, []).append(Entry(name, entry.unit, entry.meaning, entry.bounds))
    return sections


SECTIONS = _scalar_sections()
_FRAME_KEY = {e.name: e for e in FRAME.entries}
OPTIONAL_SECTIONS = ("aerodynamics", "ground_effect", "battery", "rotor_model")
ROTOR_MODELS = ("bldc", "first_order")
BLDC_SECTIONS = ("motor", "esc")  # what a first-order rotor has no use for
TOP_KEYS = ("name", "rotor", "payload", "part", "inertia", *SECTIONS, *OPTIONAL_SECTIONS)
_PARAMETER_KEY = {e.source: e for e in PARAMETERS.entries if e.when}


def bundled_frames() -> list[Path]:
    return sorted(FRAMES.glob("*.toml"))


def load_frame(path: str | Path | None = None) -> Frame:
    """Read and check a frame file (or a bundled frame by name); the paper's frame when no path is given."""
    path = bundled_or_path(path, FRAMES) if path is not None else PAPER_FRAME
    data, raw = read_toml(path)
    return parse_frame(data, str(path), hashlib.sha256(raw).hexdigest())


def parse_frame(data: dict[str, Any], source: str, sha256: str = "") -> Frame:
    reader = Reader(source)
    reader.no_unknown(data, TOP_KEYS)
    name = reader.name(data, "name", Path(source).stem)
    first_order = _rotor_model(reader, data)
    values: dict[str, float] = {}
    for section, entries in SECTIONS.items():
        if first_order is not None and section in BLDC_SECTIONS:
            if section in data:
                raise reader.fail(section, 'a first-order rotor ([rotor_model] kind = "first_order") has no such table')
            continue
        table = reader.table(data, section, [e.name for e in entries])
        for e in entries:
            values[join(section, e.name)] = reader.number(table, e.name, section, e.bounds)
    rotors = _rotors(reader, data, values["propeller.radius"])
    payloads = _payloads(reader, data)
    parts = _parts(reader, data)
    _check_names(reader, payloads, parts, len(rotors))
    reference, override = _inertia(reader, data)
    body = Body(values["body.mass"], (values["body.a"], values["body.b"], values["body.c"]))
    aerodynamics = _aerodynamics(reader, data)
    ground = reader.table(data, "ground_effect", ("enabled",), required=False)
    ground_effect = reader.boolean(ground, "enabled", "ground_effect") if "ground_effect" in data else False
    battery = _battery(reader, data)
    if battery is not None and first_order is not None:
        raise reader.fail("battery", 'a first-order rotor draws no modelled current: a battery needs kind = "bldc"')
    values |= _section_values(aerodynamics, battery)
    if first_order is not None:
        values |= {f"rotor_model.{k}": getattr(first_order, k) for k in FIRST_ORDER_KEYS[1:5]}
        if first_order.thrust_zero_speed is not None:
            values["rotor_model.thrust_zero_speed"] = first_order.thrust_zero_speed
    frame = Frame(
        name,
        source,
        sha256,
        body,
        rotors,
        payloads,
        parts,
        values,
        reference,
        override,
        aerodynamics,
        ground_effect,
        battery,
        first_order,
    )
    if override is not None:
        from quadsym.runtime.spec.mass import check_measured_inertia  # mass.py reads frames: imported here

        check_measured_inertia(frame)
    return frame


def _check_names(reader: Reader, payloads: tuple[PointMass, ...], parts: tuple[Part, ...], n_rotors: int) -> None:
    """A release drops every mass of its name: payload and part names must be unique and not those the mass
    properties give the body and the rotors (runtime/spec/mass.py frame_parts)."""
    reserved = {"body": "the body", "payloads": "the payloads joined"}
    reserved |= {f"rotor{i}": f"rotor[{i}]" for i in range(1, n_rotors + 1)}
    seen: dict[str, str] = {}
    keyed = [(f"payload[{i}]", p.name) for i, p in enumerate(payloads, 1)]
    keyed += [(f"part[{i}]", p.name) for i, p in enumerate(parts, 1)]
    for prefix, name in keyed:
        if name in reserved:
            raise reader.fail(f"{prefix}.name", f"{name!r} is the name of {reserved[name]}: choose another")
        if name in seen:
            raise reader.fail(f"{prefix}.name", f"{name!r} is already {seen[name]}'s name: names must be unique")
        seen[name] = prefix


def _number(reader: Reader, table: dict[str, Any], key: str, default: float | None = None) -> float:
    """A key of an optional section, checked against its parameter's bounds."""
    section = key.partition(".")[0]
    name = key.partition(".")[2]
    return reader.number(table, name, section, _PARAMETER_KEY[key].bounds, default)


def _aerodynamics(reader: Reader, data: dict[str, Any]) -> Aerodynamics | None:
    if "aerodynamics" not in data:
        return None
    table = reader.table(data, "aerodynamics", ("k_d", "k_z", "c_d"))
    c_d = reader.vector(table, "c_d", "aerodynamics")
    if min(c_d) < 0:
        raise reader.fail("aerodynamics.c_d", f"must not be negative (got {list(c_d)})")
    k_d, k_z = _number(reader, table, "aerodynamics.k_d"), _number(reader, table, "aerodynamics.k_z")
    return Aerodynamics(k_d, k_z, (c_d[0], c_d[1], c_d[2]))


FIRST_ORDER_KEYS = ("kind", "command_scale", "command_offset", "tau_up", "tau_down", "thrust_zero_speed")


def _rotor_model(reader: Reader, data: dict[str, Any]) -> FirstOrderRotor | None:
    """[rotor_model]: absent or kind = "bldc" is the BLDC motor and ESC ([motor], [esc]); "first_order" takes its
    four numbers and, optionally, the axial speed at which its thrust vanishes."""
    table = reader.table(data, "rotor_model", FIRST_ORDER_KEYS, required=False)
    kind = reader.choice(table, "kind", "rotor_model", ROTOR_MODELS, "bldc")
    if kind == "bldc":
        extra = sorted(set(table) - {"kind"})
        if extra:
            raise reader.fail(f"rotor_model.{extra[0]}", 'only a kind = "first_order" rotor takes this key')
        return None
    numbers = {k: _number(reader, table, f"rotor_model.{k}") for k in FIRST_ORDER_KEYS[1:5]}
    zero = _number(reader, table, "rotor_model.thrust_zero_speed") if "thrust_zero_speed" in table else None
    return FirstOrderRotor(**numbers, thrust_zero_speed=zero)


BATTERY_KEYS = ("cells", "capacity_ah", "r0", "r1", "c1", "ocv", "soc0", "aux_current", "cutoff")
MAX_OCV_POINTS = 64


def _battery(reader: Reader, data: dict[str, Any]) -> Battery | None:
    if "battery" not in data:
        return None
    table = reader.table(data, "battery", BATTERY_KEYS)
    cells = reader.integer(table, "cells", "battery", 1, 100)
    numbers = {
        key: _number(reader, table, f"battery.{key}", default)
        for key, default in (("capacity_ah", None), ("r0", None), ("r1", None), ("c1", None), ("soc0", 1.0))
    }
    aux = _number(reader, table, "battery.aux_current", 0.0)
    cutoff = _number(reader, table, "battery.cutoff", 3.3)
    return Battery(
        cells,
        numbers["capacity_ah"],
        numbers["r0"],
        numbers["r1"],
        numbers["c1"],
        _ocv(reader, table),
        numbers["soc0"],
        aux,
        cutoff,
    )


def _ocv(reader: Reader, table: dict[str, Any]) -> tuple[tuple[float, float], ...]:
    """[[state of charge, volts per cell], ...]: 2 to 64 points, both columns increasing, charge in [0, 1]."""
    key = "battery.ocv"
    rows = table.get("ocv")
    if not isinstance(rows, list) or not 2 <= len(rows) <= MAX_OCV_POINTS:
        raise reader.fail(key, f"must be a list of 2 to {MAX_OCV_POINTS} [state of charge, volts per cell] pairs")
    points = []
    for row in rows:
        if not isinstance(row, list) or len(row) != 2:
            raise reader.fail(key, f"each point must be [state of charge, volts per cell] (got {row!r})"[:200])
        points.append((reader.real(row[0], key), reader.real(row[1], key)))
    charge, volts = np.array(points).T
    if charge.min() < 0 or charge.max() > 1:
        raise reader.fail(key, f"states of charge must lie in [0, 1] (got {charge.min():g} to {charge.max():g})")
    if np.any(np.diff(charge) <= 0) or np.any(np.diff(volts) <= 0):
        raise reader.fail(key, "must increase: each point's charge and voltage above the one before")
    if volts.min() <= 0:
        raise reader.fail(key, f"voltages must be positive (got {volts.min():g})")
    return tuple(points)


def _section_values(aerodynamics: Aerodynamics | None, battery: Battery | None) -> dict[str, float]:
    """The optional sections' scalars by dotted key, as frame.value reads them."""
    out: dict[str, float] = {}
    if aerodynamics is not None:
        out |= {"aerodynamics.k_d": aerodynamics.k_d, "aerodynamics.k_z": aerodynamics.k_z}
    if battery is not None:
        for key in ("cells", "capacity_ah", "r0", "r1", "c1", "soc0", "aux_current", "cutoff"):
            out[f"battery.{key}"] = float(getattr(battery, key))
    return out


def _axis(reader: Reader, table: dict[str, Any], prefix: str) -> tuple[float, float, float]:
    if "axis" not in table:
        return E_Z
    vector = np.array(reader.vector(table, "axis", prefix))
    largest = float(np.abs(vector).max())
    if not largest > 0:
        raise reader.fail(f"{prefix}.axis", f"must not be zero (got {vector.tolist()})")
    if not AXIS_PLAIN[0] < largest < AXIS_PLAIN[1]:  # the squares would overflow or underflow: scale first
        vector = vector / largest
    unit = vector / float(np.linalg.norm(vector))  # unscaled where it can be: the bundled frames' axes to the bit
    return (float(unit[0]), float(unit[1]), float(unit[2]))


def _discs_overlap(a: Rotor, b: Rotor, radius: float) -> bool:
    """Two propeller discs that cut each other: in (nearly) one plane, closer than a diameter."""
    offset = np.subtract(b.position, a.position)
    along = abs(float(offset @ np.array(a.axis)))
    across = float(np.linalg.norm(offset - (offset @ np.array(a.axis)) * np.array(a.axis)))
    return along < DISC_CLEARANCE * radius and across < 2 * radius


def _rotors(reader: Reader, data: dict[str, Any], radius: float) -> tuple[Rotor, ...]:
    if "rotor" not in data:
        raise reader.fail("rotor", "missing: list each rotor as a [[rotor]] table")
    tables = reader.tables(data, "rotor", ("position", "spin", "mass", "axis"))
    low, high = N_ROTORS
    if not low <= len(tables) <= high:
        raise reader.fail("rotor", f"quadsym derives multirotors of {low} to {high} rotors (got {len(tables)})")
    rotors: list[Rotor] = []
    for index, table in enumerate(tables, start=1):
        prefix = f"rotor[{index}]"
        position = reader.vector(table, "position", prefix)
        spin = table.get("spin")
        if spin is None:
            raise reader.fail(f"{prefix}.spin", "missing key")
        if isinstance(spin, bool) or spin not in (-1, 1):
            raise reader.fail(f"{prefix}.spin", f"must be -1 (clockwise) or +1 (counter-clockwise), got {spin!r}"[:200])
        mass = reader.number(table, "mass", prefix, _FRAME_KEY["rotor.mass"].bounds)
        rotor = Rotor((position[0], position[1], position[2]), int(spin), mass, _axis(reader, table, prefix))
        for other_index, other in enumerate(rotors, start=1):
            if math.dist(other.position, position) < COINCIDENT:
                raise reader.fail(f"{prefix}.position", f"same place as rotor[{other_index}] {list(position)}")
            if _discs_overlap(other, rotor, radius):
                raise reader.fail(
                    f"{prefix}.position",
                    f"its propeller disc (radius {radius:g} m) cuts rotor[{other_index}]'s: move it at least a diameter"
                    " away, or along the axis for a coaxial pair",
                )
        rotors.append(rotor)
    if all(r.axis[2] <= LIFTLESS for r in rotors):
        raise reader.fail(
            "rotor[1].axis",
            f"no rotor's axis points up (their z components {[round(r.axis[2], 6) for r in rotors]}): nothing carries"
            " the weight; give each rotor.axis a positive z component (body z is up)",
        )
    return tuple(rotors)


def _payloads(reader: Reader, data: dict[str, Any]) -> tuple[PointMass, ...]:
    out = []
    for index, table in enumerate(reader.tables(data, "payload", ("name", "position", "mass")), start=1):
        prefix = f"payload[{index}]"
        name = table.get("name", f"payload{index}")
        if not isinstance(name, str) or not name or len(name) > 64:
            raise reader.fail(f"{prefix}.name", f"must be a short string (got {name!r})"[:200])
        position = reader.vector(table, "position", prefix)
        mass = reader.number(table, "mass", prefix, _FRAME_KEY["payload.mass"].bounds)
        out.append(PointMass(name, (position[0], position[1], position[2]), mass))
    return tuple(out)


def _parts(reader: Reader, data: dict[str, Any]) -> tuple[Part, ...]:
    keys = [k.split(".", 1)[1] for k in _FRAME_KEY if k.startswith("part.")]
    out = []
    for index, table in enumerate(reader.tables(data, "part", keys), start=1):
        prefix = f"part[{index}]"
        name = table.get("name", f"part{index}")
        if not isinstance(name, str) or not name or len(name) > 64:
            raise reader.fail(f"{prefix}.name", f"must be a short string (got {name!r})"[:200])
        if "shape" not in table:
            raise reader.fail(f"{prefix}.shape", f"missing key (one of {', '.join(SHAPES)})")
        shape = reader.choice(table, "shape", prefix, SHAPES, "")
        dimensions: dict[str, object] = {}
        for key in SHAPES[shape]:
            if key == "size":
                size = reader.vector(table, "size", prefix)
                if min(size) <= 0:
                    raise reader.fail(f"{prefix}.size", f"must be positive lengths (got {list(size)})")
                dimensions[key] = size
            else:
                dimensions[key] = reader.number(table, key, prefix, _FRAME_KEY[f"part.{key}"].bounds)
        for key in set(SHAPES) - {shape}:
            for extra in set(SHAPES[key]) - set(SHAPES[shape]):
                if extra in table:
                    raise reader.fail(f"{prefix}.{extra}", f"a {shape} has no {extra} (it takes {list(SHAPES[shape])})")
        mass = reader.number(table, "mass", prefix, _FRAME_KEY["part.mass"].bounds)
        position = reader.vector(table, "position", prefix)
        angles = reader.vector(table, "orientation", prefix) if "orientation" in table else (0.0, 0.0, 0.0)
        orientation = (math.radians(angles[0]), math.radians(angles[1]), math.radians(angles[2]))
        out.append(Part(name, shape, mass, (position[0], position[1], position[2]), orientation, dimensions))
    return tuple(out)


def _inertia(reader: Reader, data: dict[str, Any]) -> tuple[str, tuple[tuple[float, ...], ...] | None]:
    raw = reader.table(data, "inertia", ("reference", "tensor"), required=False)
    reference = reader.choice(raw, "reference", "inertia", REFERENCES, "body_centre")
    tensor = raw.get("tensor")
    if tensor is None:
        return reference, None
    rows = tensor if isinstance(tensor, list) and len(tensor) == 3 else None
    if rows is None or not all(isinstance(r, list) and len(r) == 3 for r in rows):
        raise reader.fail("inertia.tensor", "must be a 3 × 3 list of lists")
    values = [[reader.real(v, "inertia.tensor") for v in r] for r in rows]
    matrix = np.array(values, dtype=float)
    if not np.allclose(matrix, matrix.T, rtol=0, atol=1e-12 * max(1.0, abs(matrix).max())):
        raise reader.fail("inertia.tensor", "must be symmetric")
    eig = np.linalg.eigvalsh(matrix)
    if eig.min() <= 0:
        raise reader.fail("inertia.tensor", f"must be positive definite (eigenvalues {eig.round(6).tolist()})")
    a, b, c = sorted(eig)
    if a + b < c * (1 - 1e-12):
        raise reader.fail("inertia.tensor", "violates the triangle inequality of principal inertias (A + B < C)")
    return reference, tuple(tuple(r) for r in values)
