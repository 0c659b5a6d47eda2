"""Frame files: the TOML description of a multirotor, read and checked."""

from __future__ import annotations

import hashlib
import math
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from quadsym.derive.errors import InputError

PAPER_FRAME = Path(__file__).with_name("paper_frame.toml")
REFERENCES = ("body_centre", "centre_of_mass")


@dataclass(frozen=True)
class Rotor:
    position: tuple[float, float, float]  # m, body frame
    spin: int  # -1 clockwise, +1 counter-clockwise seen from above
    mass: float  # kg, arm + motor point mass


@dataclass(frozen=True)
class PointMass:
    name: str
    position: tuple[float, float, float]  # m
    mass: float  # kg


@dataclass(frozen=True)
class Frame:
    name: str
    source: str
    sha256: str
    body_mass: float
    body_size: tuple[float, float, float]  # a, b, c in m
    rotors: tuple[Rotor, ...]
    payloads: tuple[PointMass, ...]
    propeller: dict[str, float]
    motor: dict[str, float]
    esc: dict[str, float]
    g: float
    reference: str
    inertia_override: tuple[tuple[float, ...], ...] | None = None

    @property
    def spins(self) -> tuple[int, ...]:
        return tuple(r.spin for r in self.rotors)


_SCHEMA: dict[str, dict[str, str]] = {
    "body": {"mass": "kg", "a": "m", "b": "m", "c": "m"},
    "propeller": {"k_F": "N·s²/rad²", "k_m": "N·m·s²/rad²", "I_rot": "kg·m²", "radius": "m"},
    "motor": {
        "R": "Ω",
        "L": "H",
        "k_e": "V·s/rad",
        "k_t": "N·m/A",
        "eta": "N·m·s/rad",
        "M_dry": "N·m",
        "dry_width": "rad/s",
    },
    "esc": {"k_esc": "V", "tau_esc": "s"},
    "environment": {"g": "m/s²"},
}
_NONNEGATIVE = {("motor", "eta"), ("motor", "M_dry")}
_TOP_KEYS = {"name", "rotor", "payload", "inertia", *_SCHEMA}


class _Reader:
    """Checks values of one frame file, naming the file and the key in every error."""

    def __init__(self, source: str) -> None:
        self.source = source

    def fail(self, key: str, problem: str) -> InputError:
        return InputError(self.source, key, problem)

    def table(self, data: dict[str, Any], key: str, allowed: set[str]) -> dict[str, Any]:
        value = data.get(key)
        if value is None:
            raise self.fail(key, "missing table")
        if not isinstance(value, dict):
            raise self.fail(key, "must be a table")
        self.no_unknown(value, allowed, key)
        return value

    def no_unknown(self, data: dict[str, Any], allowed: set[str], prefix: str) -> None:
        for name in data:
            if name not in allowed:
                raise self.fail(_join(prefix, name), f"unknown key (allowed: {', '.join(sorted(allowed))})")

    def number(self, data: dict[str, Any], key: str, prefix: str, positive: bool = True) -> float:
        full = _join(prefix, key)
        if key not in data:
            raise self.fail(full, "missing key")
        value = data[key]
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise self.fail(full, f"must be a number (got {value!r})")
        value = float(value)
        if not math.isfinite(value):
            raise self.fail(full, f"must be finite (got {value})")
        if positive and value <= 0:
            raise self.fail(full, f"must be positive (got {value})")
        if value < 0:
            raise self.fail(full, f"must not be negative (got {value})")
        return value

    def vector(self, data: dict[str, Any], key: str, prefix: str) -> tuple[float, float, float]:
        full = _join(prefix, key)
        value = data.get(key)
        if value is None:
            raise self.fail(full, "missing key")
        if not isinstance(value, list) or len(value) != 3:
            raise self.fail(full, f"must be a list of 3 numbers (got {value!r})")
        out = []
        for item in value:
            if isinstance(item, bool) or not isinstance(item, (int, float)) or not math.isfinite(item):
                raise self.fail(full, f"must hold 3 finite numbers (got {value!r})")
            out.append(float(item))
        return (out[0], out[1], out[2])


def _join(prefix: str, key: str) -> str:
    return f"{prefix}.{key}" if prefix else key


def load_frame(path: str | Path | None = None) -> Frame:
    """Read and check a frame file; the paper's frame when no path is given."""
    path = Path(path) if path is not None else PAPER_FRAME
    source = str(path)
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise InputError(source, "", f"cannot read the file ({exc.strerror})") from None
    try:
        data = tomllib.loads(raw.decode("utf-8"))
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise InputError(source, "", f"not a valid TOML file ({exc})") from None
    return parse_frame(data, source, hashlib.sha256(raw).hexdigest())


def parse_frame(data: dict[str, Any], source: str, sha256: str = "") -> Frame:
    reader = _Reader(source)
    reader.no_unknown(data, _TOP_KEYS, "")
    name = data.get("name", Path(source).stem)
    if not isinstance(name, str) or not name.isidentifier():
        raise reader.fail("name", f"must be an identifier-like string (got {name!r})")
    sections = {}
    for section, keys in _SCHEMA.items():
        table = reader.table(data, section, set(keys))
        sections[section] = {
            key: reader.number(table, key, section, positive=(section, key) not in _NONNEGATIVE) for key in keys
        }
    body = sections["body"]
    rotors = _rotors(reader, data.get("rotor"))
    _check_authority(reader, rotors, sections["propeller"])
    payloads = _payloads(reader, data.get("payload", []))
    reference, override = _inertia(reader, data.get("inertia", {}))
    return Frame(
        name=name,
        source=source,
        sha256=sha256,
        body_mass=body["mass"],
        body_size=(body["a"], body["b"], body["c"]),
        rotors=rotors,
        payloads=payloads,
        propeller=sections["propeller"],
        motor=sections["motor"],
        esc=sections["esc"],
        g=sections["environment"]["g"],
        reference=reference,
        inertia_override=override,
    )


def _rotors(reader: _Reader, raw: Any) -> tuple[Rotor, ...]:
    if raw is None:
        raise reader.fail("rotor", "missing: list each rotor as a [[rotor]] table")
    if not isinstance(raw, list) or len(raw) < 2:
        raise reader.fail("rotor", "needs at least two [[rotor]] tables")
    rotors: list[Rotor] = []
    for index, table in enumerate(raw, start=1):
        prefix = f"rotor[{index}]"
        if not isinstance(table, dict):
            raise reader.fail(prefix, "must be a table")
        reader.no_unknown(table, {"position", "spin", "mass"}, prefix)
        position = reader.vector(table, "position", prefix)
        spin = table.get("spin")
        if spin is None:
            raise reader.fail(f"{prefix}.spin", "missing key")
        if isinstance(spin, bool) or spin not in (-1, 1):
            raise reader.fail(f"{prefix}.spin", f"must be -1 (clockwise) or +1 (counter-clockwise), got {spin!r}")
        for other_index, other in enumerate(rotors, start=1):
            if math.dist(other.position, position) < 1e-9:
                raise reader.fail(f"{prefix}.position", f"same place as rotor[{other_index}] {list(position)}")
        rotors.append(Rotor(position, int(spin), reader.number(table, "mass", prefix)))
    return tuple(rotors)


def _check_authority(reader: _Reader, rotors: tuple[Rotor, ...], propeller: dict[str, float]) -> None:
    """The generated allocation inverts a square mixer: four rotors that reach every thrust and moment."""
    if len(rotors) != 4:
        raise reader.fail("rotor", f"quadsym derives quadrotors: give 4 [[rotor]] tables (got {len(rotors)})")
    lever = propeller["k_m"] / propeller["k_F"]
    mixer = np.array([[1.0, r.position[1], -r.position[0], -r.spin * lever] for r in rotors]).T
    rank = np.linalg.matrix_rank(mixer, tol=1e-9 * max(1.0, np.abs(mixer).max()))
    if rank < 4:
        spins = [r.spin for r in rotors]
        raise reader.fail(
            "rotor",
            f"these positions and spins {spins} cannot give every thrust and moment "
            f"(mixer rank {rank} of 4): mix clockwise and counter-clockwise rotors",
        )


def _payloads(reader: _Reader, raw: Any) -> tuple[PointMass, ...]:
    if not isinstance(raw, list):
        raise reader.fail("payload", "must be a list of [[payload]] tables")
    out = []
    for index, table in enumerate(raw, start=1):
        prefix = f"payload[{index}]"
        if not isinstance(table, dict):
            raise reader.fail(prefix, "must be a table")
        reader.no_unknown(table, {"name", "position", "mass"}, prefix)
        name = str(table.get("name", f"payload{index}"))
        out.append(PointMass(name, reader.vector(table, "position", prefix), reader.number(table, "mass", prefix)))
    return tuple(out)


def _inertia(reader: _Reader, raw: Any) -> tuple[str, tuple[tuple[float, ...], ...] | None]:
    if not isinstance(raw, dict):
        raise reader.fail("inertia", "must be a table")
    reader.no_unknown(raw, {"reference", "tensor"}, "inertia")
    reference = raw.get("reference", "body_centre")
    if reference not in REFERENCES:
        raise reader.fail("inertia.reference", f"must be one of {', '.join(REFERENCES)} (got {reference!r})")
    tensor = raw.get("tensor")
    if tensor is None:
        return reference, None
    rows = tensor if isinstance(tensor, list) and len(tensor) == 3 else None
    if rows is None or not all(isinstance(r, list) and len(r) == 3 for r in rows):
        raise reader.fail("inertia.tensor", "must be a 3 × 3 list of lists")
    values = [[v for v in r] for r in rows]
    flat = [v for r in values for v in r]
    if any(isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) for v in flat):
        raise reader.fail("inertia.tensor", "must hold finite numbers")
    matrix = np.array(values, dtype=float)
    if not np.allclose(matrix, matrix.T, rtol=0, atol=1e-12 * max(1.0, abs(matrix).max())):
        raise reader.fail("inertia.tensor", "must be symmetric")
    eig = np.linalg.eigvalsh(matrix)
    if eig.min() <= 0:
        raise reader.fail("inertia.tensor", f"must be positive definite (eigenvalues {eig.round(6).tolist()})")
    a, b, c = sorted(eig)
    if a + b < c * (1 - 1e-12):
        raise reader.fail("inertia.tensor", "violates the triangle inequality of principal inertias (A + B < C)")
    return reference, tuple(tuple(float(v) for v in r) for r in values)
