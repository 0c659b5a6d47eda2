"""The generated C of a model folder, compiled once into the cache and called with checked NumPy arrays.

The cache (`$QUADSYM_CACHE`, else ~/.cache/quadsym) must belong to this user and be writable by nobody else;
each library is named by a hash of the compiler, flags and sources (and, for a build for this machine's
`-march=native`, of the instruction set that resolves to, so a cache shared by different machines keeps one build
for each), and loaded only after its bytes match the hash recorded when it was built. A library that does not is
rebuilt; one owned by someone else is refused.
"""

from __future__ import annotations

import ctypes
import hashlib
import json
import os
import shutil
import stat
import subprocess
import tempfile
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import cache
from pathlib import Path

import numpy as np

from quadsym.runtime.errors import BuildError, CompileError, InputError, SimulationError
from quadsym.runtime.files import atomic_write_text
from quadsym.runtime.memory import keep_freed_memory
from quadsym.runtime.progress import stage
from quadsym.runtime.spec.manifest import Arg, FunctionSpec, Manifest

_ADDRESS = ctypes.c_void_p  # an array's data pointer, passed as its address (half the cost of a typed pointer)
_CTYPES = {"in": _ADDRESS, "out": _ADDRESS, "inout": _ADDRESS, "int": ctypes.c_int64, "real": ctypes.c_double}
REALS = {"double": (np.float64, ctypes.c_double), "float": (np.float32, ctypes.c_float)}  # the C's real: NumPy's, C's


def cache_root() -> Path:
    """The cache folder, made private if new; refused if another user owns it or others may write it."""
    setting = os.environ.get("QUADSYM_CACHE")
    root = Path(setting) if setting else Path.home() / ".cache" / "quadsym"
    source = f"QUADSYM_CACHE={root}" if setting else str(root)
    try:
        root.mkdir(parents=True, exist_ok=True, mode=0o700)
        info = root.stat()
    except OSError as exc:
        raise InputError(source, "", f"cannot use the cache folder ({exc.strerror})") from None
    if info.st_uid != os.getuid():
        raise InputError(source, "", "the cache folder belongs to another user: point QUADSYM_CACHE at your own")
    if info.st_mode & (stat.S_IWGRP | stat.S_IWOTH):
        raise InputError(source, "", "the cache folder is writable by others: chmod go-w it or choose another")
    return root


def private_folder(folder: Path) -> Path:
    """A folder of the cache: made 0700 if new; refused if another user owns it or others may write it."""
    folder.mkdir(exist_ok=True, mode=0o700)
    info = folder.stat()
    if info.st_uid != os.getuid() or info.st_mode & (stat.S_IWGRP | stat.S_IWOTH):
        raise BuildError(f"{folder}: owned by another user or writable by others; remove it or fix its mode")
    return folder


def trusted(path: Path) -> bool:
    """A file this user owns and nobody else may write."""
    info = path.lstat()
    return (
        stat.S_ISREG(info.st_mode) and info.st_uid == os.getuid() and not info.st_mode & (stat.S_IWGRP | stat.S_IWOTH)
    )


def record_manifest(folder: Path) -> None:
    """Beside a generated folder, before it is installed: the sha256 of its manifest.json, which names every
    other file with its digest (so that sizes and C sources are read only from what was generated)."""
    record = folder.with_name(folder.name + ".manifest.sha256")
    record.write_text(_sha256(folder / "manifest.json") + "\n")
    os.chmod(record, 0o600)


def manifest_recorded(folder: Path) -> bool:
    """The folder's manifest.json is the one recorded when it was generated (record and manifest ours alone)."""
    record = folder.with_name(folder.name + ".manifest.sha256")
    manifest = folder / "manifest.json"
    try:
        if not (trusted(record) and trusted(manifest)):
            return False
        return record.read_text().strip() == _sha256(manifest)
    except OSError:
        return False


def compiler() -> str:
    found = os.environ.get("CC") or shutil.which("cc") or shutil.which("gcc") or shutil.which("clang")
    if not found:
        raise BuildError("no C compiler found: install gcc or clang, or set CC")
    return found


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


@cache
def target_macros(cc: str, flags: tuple[str, ...]) -> bytes:
    """What the compiler predefines under these flags (__AVX512F__, __FMA__, ...): the instruction set that
    `-march=native` stands for on this machine."""
    result = subprocess.run([cc, *flags, "-E", "-dM", "-x", "c", os.devnull], capture_output=True)
    return b"".join(sorted(result.stdout.splitlines(keepends=True))) + result.stderr


def build(sources: Sequence[Path], flags: Sequence[str], extra: Sequence[str] = (), libs: Sequence[str] = ()) -> Path:
    """Compile sources (with the headers and included files beside them) into a shared library, once."""
    digest = hashlib.sha256()
    for part in [compiler(), *flags, *extra, *libs]:
        digest.update(part.encode() + b"\0")
    if any("native" in flag for flag in [*flags, *extra]):
        digest.update(target_macros(compiler(), (*flags, *extra)))
    folders = sorted({s.parent for s in sources})
    for path in sorted({p for f in folders for p in f.iterdir() if p.suffix in (".c", ".h")}):
        digest.update(path.name.encode() + b"\0" + path.read_bytes())
    key = digest.hexdigest()
    lib = private_folder(cache_root() / "lib")
    target = lib / f"{sources[0].stem}-{key[:24]}.so"
    record = target.with_suffix(".json")
    if target.exists() or record.exists():
        if _verified(target, record, key):
            return target
    return _compile(sources, flags, extra, libs, target, record, key)


def _verified(target: Path, record: Path, key: str) -> bool:
    """Whether the cached library is the one built for `key`; False means: build it again."""
    try:
        if not (trusted(target) and trusted(record)):
            raise BuildError(f"{target}: owned by another user or writable by others; remove it to rebuild")
        meta = json.loads(record.read_text())
        return meta.get("key") == key and meta.get("sha256") == _sha256(target)
    except (OSError, ValueError):
        return False


def _compile(
    sources: Sequence[Path],
    flags: Sequence[str],
    extra: Sequence[str],
    libs: Sequence[str],
    target: Path,
    record: Path,
    key: str,
) -> Path:
    with tempfile.TemporaryDirectory(dir=target.parent) as tmp:
        partial = Path(tmp) / target.name
        cmd = [compiler(), *flags, *extra, "-shared", "-o", str(partial), *map(str, sources), *libs, "-lm"]
        with stage(f"compiling {sources[0].name} (once for this machine)"):
            result = subprocess.run(cmd, capture_output=True, text=True)
        if result.returncode != 0:
            raise CompileError(f"compiling {sources[0].name} failed: {result.stderr.strip()[:2000]}")
        os.chmod(partial, 0o700)
        digest = _sha256(partial)
        os.replace(partial, target)
    atomic_write_text(record, json.dumps({"key": key, "sha256": digest, "sources": [str(s) for s in sources]}))
    os.chmod(record, 0o600)
    return target


# ---- calling it ----------------------------------------------------------------------------------------------


class BoundFunction:
    """One C function with its argument types set from the manifest; every call checks every argument."""

    def __init__(self, lib: ctypes.CDLL, spec: FunctionSpec, prefix: str, real: str = "double") -> None:
        self.spec = spec
        self.name = spec.name
        self.dtype, scalar = REALS[real]
        self._fn = lib[spec.c_name(prefix)]
        self._fn.argtypes = [scalar if a.kind == "real" else _CTYPES[a.kind] for a in spec.args]
        self._fn.restype = ctypes.c_int64 if spec.returns == "int64_t" else ctypes.c_int

    def __call__(self, *args: object) -> int:
        """C's status (0: success); arrays are checked for length, dtype and layout first."""
        spec = self.spec
        if len(args) != len(spec.args):
            raise TypeError(f"{self.name} takes {len(spec.args)} arguments ({', '.join(a.name for a in spec.args)})")
        scalars = {a.name: self._scalar(a, v) for a, v in zip(spec.args, args, strict=True) if not a.is_array}
        converted, arrays = [], []  # the arrays held until C returns: their addresses alone keep nothing alive
        for arg, value in zip(spec.args, args, strict=True):
            if arg.is_array:
                arrays.append(self._array(arg, value, arg.length(scalars)))
                converted.append(arrays[-1].ctypes.data)
            else:
                converted.append(scalars[arg.name])
        return int(self._fn(*converted))

    def _scalar(self, arg: Arg, value: object) -> int | float:
        if arg.kind == "int":
            if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
                raise TypeError(f"{self.name}: {arg.name} must be an integer (got {value!r})")
            number: int | float = int(value)
        else:
            number = float(value)  # type: ignore[arg-type]
            if not np.isfinite(number):
                raise ValueError(f"{self.name}: {arg.name} must be finite (got {number})")
        low = arg.low if arg.low is not None else -np.inf
        high = arg.high if arg.high is not None else np.inf
        if not low <= number <= high:
            raise ValueError(f"{self.name}: {arg.name} must lie in [{low:g}, {high:g}] (got {number})")
        return number

    def _array(self, arg: Arg, value: object, length: int) -> np.ndarray:
        if arg.kind == "in":
            array = np.ascontiguousarray(value, dtype=self.dtype)
        else:
            if not isinstance(value, np.ndarray) or value.dtype != self.dtype or not value.flags.c_contiguous:
                raise ValueError(f"{self.name}: {arg.name} must be a C-contiguous {np.dtype(self.dtype)} NumPy array")
            if not value.flags.writeable:
                raise ValueError(f"{self.name}: {arg.name} must be writable")
            array = value
        if array.size != length:
            raise ValueError(f"{self.name}: {arg.name} needs {length} values, got {array.size}")
        return array


@dataclass
class HotCall:
    """A function with its arrays allocated once: fill .inputs, call(), read .outputs (for callbacks)."""

    inputs: list[np.ndarray]
    outputs: list[np.ndarray]
    call: Callable[[], int]


class Library:
    """The compiled C API of one generated model folder."""

    def __init__(
        self,
        folder: str | Path,
        manifest: Manifest | None = None,
        extra_flags: Sequence[str] = (),
        libs: Sequence[str] = (),
        host: bool = True,
    ) -> None:
        """`host`: built for this machine (manifest c.host_flags; portably where the compiler refuses them);
        False: the portable build (manifest c.flags alone)."""
        self.folder = Path(folder)
        self.manifest = manifest or Manifest.read(self.folder)
        changed = self.manifest.verify_files(self.folder)
        if changed:
            raise BuildError(
                f"{self.folder}: {', '.join(changed)} not what manifest.json records (edited or damaged):"
                " regenerate the folder with quadsym generate"
            )
        c = self.manifest.c
        self.prefix = self.manifest.prefix
        host_flags = list(c.get("host_flags", [])) if host else []
        try:
            self.path = build([self.folder / c["source"]], c["flags"], [*host_flags, *extra_flags], libs)
        except CompileError:
            if not host_flags:
                raise
            self.path = build([self.folder / c["source"]], c["flags"], extra_flags, libs)
        self.lib = ctypes.CDLL(str(self.path))
        keep_freed_memory()  # the flights' arrays not fresh pages each time (runtime/memory.py)
        self.real = c.get("real", "double")  # float: a law's single-precision batch build
        self.dtype = REALS[self.real][0]
        specs = self.manifest.functions
        self.functions = {name: BoundFunction(self.lib, spec, self.prefix, self.real) for name, spec in specs.items()}

    def __getitem__(self, name: str) -> BoundFunction:
        try:
            return self.functions[name]
        except KeyError:
            raise KeyError(f"{self.prefix} has no function {name!r} (it has {', '.join(self.functions)})") from None

    def call(self, name: str, *inputs: object) -> list[np.ndarray]:
        """Call a function with its inputs; its outputs come back new, vectors flat and matrices shaped as the manifest
        records them (jac_x: NX × NX, mixer: rows × rotors), A[i, j] the entry of row i and column j."""
        fn = self[name]
        if len(inputs) != len(fn.spec.inputs):
            names = ", ".join(a.name for a in fn.spec.inputs)
            raise TypeError(f"{name} takes {len(fn.spec.inputs)} inputs ({names}), got {len(inputs)}")
        given = dict(zip((a.name for a in fn.spec.inputs), inputs, strict=True))
        scalars = {a.name: given[a.name] for a in fn.spec.args if not a.is_array}
        args, outputs = [], []
        for arg in fn.spec.args:
            if arg.kind == "out":
                args.append(np.zeros(arg.length(scalars), dtype=self.dtype))
                outputs.append(args[-1])
            elif arg.kind == "inout":
                args.append(np.array(given[arg.name], dtype=self.dtype).ravel())
                outputs.append(args[-1])
            else:
                args.append(given[arg.name])
        status = fn(*args)
        if status != 0:
            raise SimulationError(f"{fn.spec.c_name(self.prefix)} returned {status}: an output is not finite")
        shapes = [a.shape for a in fn.spec.args if a.kind in ("out", "inout")]
        return [out.reshape(shape, order="F") if shape else out for out, shape in zip(outputs, shapes, strict=True)]

    def hot(self, name: str) -> HotCall:
        fn = self[name]
        if any(not a.is_array or a.rows for a in fn.spec.args):
            raise ValueError(f"{name}: only functions of fixed-size arrays can be pre-bound")
        arrays = [np.zeros(a.size, dtype=self.dtype) for a in fn.spec.args]
        pointers = [a.ctypes.data_as(ctypes.c_void_p) for a in arrays]
        raw = fn._fn
        inputs = [arr for arr, a in zip(arrays, fn.spec.args, strict=True) if a.kind == "in"]
        outputs = [arr for arr, a in zip(arrays, fn.spec.args, strict=True) if a.kind != "in"]
        return HotCall(inputs, outputs, lambda: raw(*pointers))
