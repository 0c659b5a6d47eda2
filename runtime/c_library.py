"""Build generated C into a shared library (cached by a hash of the sources) and call it."""

from __future__ import annotations

import ctypes
import hashlib
import json
import os
import shutil
import subprocess
import tempfile
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

CACHE = Path(os.environ.get("QUADSYM_CACHE", Path.home() / ".cache" / "quadsym"))
_DOUBLE_P = ctypes.POINTER(ctypes.c_double)


def compiler() -> str:
    found = os.environ.get("CC") or shutil.which("cc") or shutil.which("gcc") or shutil.which("clang")
    if not found:
        raise RuntimeError("no C compiler found: install gcc or clang, or set CC")
    return found


def build(sources: list[Path], flags: list[str], extra: list[str] | None = None) -> Path:
    """Compile sources into a shared library once per content, flags and compiler."""
    extra = extra or []
    digest = hashlib.sha256()
    for part in [compiler(), *flags, *extra]:
        digest.update(part.encode())
    for source in sorted(sources):
        digest.update(source.read_bytes())
        for header in sorted(source.parent.glob("*.h")):
            digest.update(header.read_bytes())
    target = CACHE / f"{sources[0].stem}-{digest.hexdigest()[:16]}.so"
    if target.exists():
        return target
    CACHE.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=CACHE) as tmp:
        partial = Path(tmp) / target.name
        cmd = [compiler(), *flags, *extra, "-shared", "-o", str(partial), *map(str, sources), "-lm"]
        result = subprocess.run(cmd, capture_output=True, text=True)
        if result.returncode != 0:
            raise RuntimeError(f"compiling {sources[0].name} failed:\n{result.stderr}")
        os.replace(partial, target)
    return target


@dataclass
class Signature:
    inputs: list[tuple[str, int]]
    outputs: list[tuple[str, int]]


@dataclass
class BoundCall:
    inputs: list[np.ndarray]
    outputs: list[np.ndarray]
    call: Callable[[], int]


class GeneratedModel:
    """The C API of one generated model folder, called with NumPy arrays."""

    def __init__(self, folder: str | Path, extra_flags: list[str] | None = None) -> None:
        self.folder = Path(folder)
        self.manifest = json.loads((self.folder / "manifest.json").read_text())
        c = self.manifest["c"]
        self.prefix = self.manifest["prefix"]
        self.path = build([self.folder / c["source"]], c["flags"], extra_flags)
        self.lib = ctypes.CDLL(str(self.path))
        self.nx, self.nu, self.np = (self.manifest["sizes"][k] for k in ("nx", "nu", "np"))
        self.p_default = np.array([q["default"] for q in self.manifest["parameters"]])
        self.signatures = {
            f["name"]: Signature(
                [(i["name"], _size(i["shape"])) for i in f["inputs"]],
                [(o["name"], _size(o["shape"])) for o in f["outputs"]],
            )
            for f in self.manifest["functions"]
        }
        step = self.lib[f"{self.prefix}_step"]
        step.argtypes = [_DOUBLE_P, _DOUBLE_P, _DOUBLE_P, ctypes.c_double]
        step.restype = ctypes.c_int
        self._step = step

    def names(self, kind: str) -> list[str]:
        return [s["name"] for s in self.manifest[kind]]

    def call(self, name: str, *args: np.ndarray) -> list[np.ndarray]:
        """Call `{prefix}_{name}`; matrices come back column-major as the shapes in the manifest."""
        if name == "step":  # in place in C: x is overwritten, dt is a number
            x, u, p, dt = args
            return [self.step(x, u, p, float(np.asarray(dt).ravel()[0]))]
        sig = self.signatures[name]
        ins = [np.ascontiguousarray(a, dtype=float).ravel() for a in args]
        for (arg_name, n), value in zip(sig.inputs, ins, strict=True):
            if value.size != n:
                raise ValueError(f"{name}: input {arg_name} needs {n} values, got {value.size}")
        outs = [np.zeros(n) for _, n in sig.outputs]
        fn = self.lib[f"{self.prefix}_{name}"]
        status = fn(*[a.ctypes.data_as(_DOUBLE_P) for a in ins + outs])
        if status != 0:
            raise RuntimeError(f"{self.prefix}_{name} returned {status}")
        shapes = {f["name"]: f for f in self.manifest["functions"]}[name]["outputs"]
        return [o.reshape(s["shape"], order="F") if s["shape"][1] > 1 else o for o, s in zip(outs, shapes, strict=True)]

    def bind(self, name: str) -> BoundCall:
        """`{prefix}_{name}` with its arrays allocated once: fill .inputs, call, read .outputs (hot loops)."""
        sig = self.signatures[name]
        fn = self.lib[f"{self.prefix}_{name}"]
        fn.restype = ctypes.c_int
        inputs = [np.zeros(n) for _, n in sig.inputs]
        outputs = [np.zeros(n) for _, n in sig.outputs]
        pointers = [a.ctypes.data_as(_DOUBLE_P) for a in inputs + outputs]
        return BoundCall(inputs, outputs, lambda: fn(*pointers))

    def step(self, x: np.ndarray, u: np.ndarray, p: np.ndarray, dt: float) -> np.ndarray:
        out = np.array(x, dtype=float)
        u, p = np.ascontiguousarray(u, dtype=float), np.ascontiguousarray(p, dtype=float)
        self._step(out.ctypes.data_as(_DOUBLE_P), u.ctypes.data_as(_DOUBLE_P), p.ctypes.data_as(_DOUBLE_P), dt)
        return out


def _size(shape: list[int]) -> int:
    return int(np.prod(shape))
