"""manifest.json: what a generated model folder holds, as data. derive writes it; the runtime reads it through
`Manifest.read`, the one typed reader, and binds the C functions from its argument lists."""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from quadsym.runtime.errors import BuildError
from quadsym.runtime.spec.options import ModelOptions, Variant
from quadsym.runtime.spec.quantities import Group

FORMAT = 2
INT_MAX = 2**62  # every integer argument of the C API is int64_t, bounded by its `high`

# a law's builds for the batch loop: all double (generated/), all float, or mixed: the API, the state and the
# Runge-Kutta sums in double, the lanes' dynamics and controller evaluated in float (twice the lanes a vector)
PRECISIONS = ("double", "float", "mixed")
C_TYPES = {"in": "const double *", "out": "double *", "inout": "double *", "int": "int64_t", "real": "double"}


@dataclass(frozen=True)
class Arg:
    """One argument of a C function: an array (in, out, inout) of `size` doubles per row, or a scalar.

    An array of `rows` holds one row per unit of the integer argument named there, divided by the one named in
    `per` where given, plus `extra_rows`; all of that once per unit of the one named in `runs`, where given."""

    name: str
    kind: str  # in, out, inout, int, real
    size: int = 0
    group: str = ""  # the vector it holds (x, u, w, p, k, ...), "" for other arrays
    rows: str = ""
    per: str = ""
    extra_rows: int = 0
    runs: str = ""
    low: float | None = None  # bounds of a scalar
    high: float | None = None
    doc: str = ""
    shape: tuple[int, ...] = ()  # rows, columns of a matrix output (stored column-major, as CasADi's)

    @property
    def is_array(self) -> bool:
        return self.kind in ("in", "out", "inout")

    @property
    def c_type(self) -> str:
        return C_TYPES[self.kind]

    def length(self, scalars: dict[str, float]) -> int:
        if not self.rows:
            return self.size
        count = int(scalars[self.rows])
        if self.per:
            if count % int(scalars[self.per]):
                raise ValueError(f"{self.rows} = {count} is not a whole number of {self.per} = {scalars[self.per]}")
            count //= int(scalars[self.per])
        runs = int(scalars[self.runs]) if self.runs else 1
        return runs * (count + self.extra_rows) * self.size

    def to_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {"name": self.name, "kind": self.kind, "type": self.c_type}
        for key in ("size", "group", "rows", "per", "extra_rows", "runs", "low", "high", "doc"):
            value = getattr(self, key)
            if value is not None and (key in ("low", "high") or value not in (0, "")):  # a bound of 0 is a bound
                out[key] = value
        if self.shape:
            out["shape"] = list(self.shape)
        return out

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> Arg:
        keys = ("size", "group", "rows", "per", "extra_rows", "runs", "low", "high", "doc")
        shape = tuple(int(n) for n in data.get("shape", ()))
        return cls(data["name"], data["kind"], **{k: data[k] for k in keys if k in data}, shape=shape)


@dataclass(frozen=True)
class FunctionSpec:
    """A function of the generated C API; `casadi` names its .casadi file where CasADi has one."""

    name: str
    doc: str
    args: tuple[Arg, ...]
    casadi: str | None = None
    returns: str = "int"  # int, or int64_t for the loops (which return a period)

    def c_name(self, prefix: str) -> str:
        return f"{prefix}_{self.name}"

    def signature(self, prefix: str) -> str:
        params = ", ".join(f"{a.c_type}{'' if a.c_type.endswith('*') else ' '}{a.name}" for a in self.args)
        return f"{self.returns} {self.c_name(prefix)}({params})"

    @property
    def inputs(self) -> list[Arg]:
        return [a for a in self.args if a.kind != "out"]

    @property
    def outputs(self) -> list[Arg]:
        return [a for a in self.args if a.kind in ("out", "inout")]

    def to_json(self, prefix: str) -> dict[str, Any]:
        return {
            "name": self.name,
            "c": self.c_name(prefix),
            "signature": self.signature(prefix),
            "returns": self.returns,
            "casadi": self.casadi,
            "doc": self.doc,
            "args": [a.to_json() for a in self.args],
        }

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> FunctionSpec:
        args = tuple(Arg.from_json(a) for a in data["args"])
        return cls(data["name"], data["doc"], args, data.get("casadi"), data.get("returns", "int"))


@dataclass(frozen=True)
class Manifest:
    prefix: str
    options: ModelOptions
    frame: dict[str, str]  # name, file, sha256 of the frame file it was generated from
    structure: dict[str, Any]  # what the generated code depends on besides numbers
    groups: dict[str, Group]
    defaults: dict[str, list[float]]  # default vectors by group symbol: p, and k for the scenario's gains
    functions: dict[str, FunctionSpec]
    c: dict[str, Any]  # header, source, kernels, flags, strict_flags
    mjcf: str  # the MuJoCo model of the vehicle
    files: dict[str, str] = field(default_factory=dict)  # sha256 of every other file of the folder
    generator: dict[str, str] = field(default_factory=dict)
    notes: dict[str, str] = field(default_factory=dict)

    @property
    def variant(self) -> Variant:
        return self.options.variant

    def size(self, symbol: str) -> int:
        return len(self.groups[symbol])

    def to_json(self) -> dict[str, Any]:
        o = self.options
        return {
            "format": FORMAT,
            "generator": self.generator,
            "prefix": self.prefix,
            "model": {"variant": o.variant.value, "gyroscopic": o.gyroscopic, "ideal_rotors": o.ideal_rotors},
            "frame": self.frame,
            "structure": self.structure,
            "c": self.c,
            "mjcf": self.mjcf,
            "sizes": {s: len(g) for s, g in self.groups.items()},
            "groups": {s: g.to_json() for s, g in self.groups.items()},
            "defaults": self.defaults,
            "functions": [f.to_json(self.prefix) for f in self.functions.values()],
            "files": self.files,
            "notes": self.notes,
        }

    def dumps(self) -> str:
        return json.dumps(self.to_json(), indent=2, ensure_ascii=False) + "\n"

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> Manifest:
        if data.get("format") != FORMAT:
            raise ValueError(f"manifest format {data.get('format')!r}, this quadsym reads {FORMAT}")
        model = data["model"]
        options = ModelOptions(Variant(model["variant"]), model["gyroscopic"], model["ideal_rotors"])
        return cls(
            data["prefix"],
            options,
            data["frame"],
            data["structure"],
            {s: Group.from_json(s, g) for s, g in data["groups"].items()},
            data["defaults"],
            {f["name"]: FunctionSpec.from_json(f) for f in data["functions"]},
            data["c"],
            data["mjcf"],
            data.get("files", {}),
            data.get("generator", {}),
            data.get("notes", {}),
        )

    @classmethod
    def read(cls, folder: str | Path) -> Manifest:
        path = Path(folder) / "manifest.json"
        try:
            return cls.from_json(json.loads(path.read_text(encoding="utf-8")))
        except FileNotFoundError:
            raise BuildError(f"{folder}: no manifest.json: not a generated model folder") from None
        except (OSError, ValueError, KeyError, TypeError) as exc:
            raise BuildError(f"{path}: not a readable manifest ({type(exc).__name__}: {exc})"[:300]) from None

    def verify_files(self, folder: str | Path) -> list[str]:
        """The folder's files whose bytes are not those recorded at generation (missing ones too)."""
        folder = Path(folder)
        bad = []
        for name, digest in self.files.items():
            path = folder / name
            try:
                ok = hashlib.sha256(path.read_bytes()).hexdigest() == digest
            except OSError:
                ok = False
            if not ok:
                bad.append(name)
        return bad
