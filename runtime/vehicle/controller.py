"""A control law compiled beside a vehicle's model: its folder (committed for the bundled frames and laws, else
generated into the cache through the generator's `law` entry point), its manifest, its C loops.

A law's cache entry is keyed by the model's manifest (what the law is emitted from), the law's own source and
the generator's source, and checked against its manifest's recorded hashes before it is loaded."""

from __future__ import annotations

import hashlib
import shutil
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from quadsym.runtime.control.law import DEFAULT_PERIOD, GainContext, Law, law_digest
from quadsym.runtime.errors import BuildError, CompileError
from quadsym.runtime.files import folder_lock, install_folder, recover_folder, staging_folder
from quadsym.runtime.progress import stage
from quadsym.runtime.spec.manifest import Manifest
from quadsym.runtime.spec.quantities import Group
from quadsym.runtime.vehicle.generator import generator
from quadsym.runtime.vehicle.library import Library, cache_root, manifest_recorded, private_folder, record_manifest

if TYPE_CHECKING:
    from quadsym.runtime.vehicle.vehicle import Vehicle


@dataclass
class Controller:
    """One law on one vehicle's model: the compiled closed loops and the law's groups; `builds(precision)` gives
    the folder of its C in another precision (generated into the cache on first use)."""

    law: Law
    library: Library
    builds: Callable[[str], Path] | None = field(default=None, repr=False)
    _batch: Library | None = field(default=None, repr=False)
    _batch_in: dict[str, Library] = field(default_factory=dict, repr=False)

    @property
    def manifest(self) -> Manifest:
        return self.library.manifest

    def group(self, symbol: str) -> Group:
        return self.manifest.groups[symbol]

    @property
    def batch(self) -> Library:
        """The loops built for the batch kernel (this machine's vectors, `omp simd` lanes, libmvec); the plain build
        where that does not compile."""
        if self._batch is None:
            self._batch = batch_build(self.library.folder, self.manifest) or self.library
        return self._batch

    def batch_in(self, precision: str) -> Library:
        """The batch build in `precision`: "double" (`batch`); "float", the law's C in single precision, twice the
        lanes per vector; or "mixed", its state and sums in double and its lanes' dynamics and controller in float
        (studies that ask for them: docs/studies.md gives their errors)."""
        if precision == "double":
            return self.batch
        if self.builds is None:
            raise BuildError(f"law {self.law.name}: no {precision} build for this controller")
        if precision not in self._batch_in:
            folder = self.builds(precision)
            manifest = Manifest.read(folder)
            self._batch_in[precision] = batch_build(folder, manifest) or Library(folder, manifest)
        return self._batch_in[precision]


def batch_build(folder: Path, manifest: Manifest) -> Library | None:
    """The folder's loops built for the batch kernel (this machine's vectors, `omp simd` lanes, libmvec); None
    where that does not compile."""
    c = manifest.c
    try:
        return Library(folder, manifest, c["batch_flags"], c["batch_libs"])
    except CompileError:
        return None


def gain_context(vehicle: Vehicle, settings: dict[str, float], period: float, source: str = "") -> GainContext:
    """What the law's rules read, from the vehicle's compiled model at its parameters."""
    d = np.zeros(vehicle.manifest.size("d"))
    nx, nu = vehicle.manifest.size("x"), vehicle.manifest.size("u")

    def jacobians(x: np.ndarray, u: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        (a,) = vehicle.library.call("jac_x", x, u, d, vehicle.p)
        (b,) = vehicle.library.call("jac_u", x, u, d, vehicle.p)
        return a.reshape((nx, nx), order="F"), b.reshape((nx, nu), order="F")

    return GainContext(
        parameters=dict(zip(vehicle.group("p").names, vehicle.p.tolist(), strict=True)),
        n_rotors=vehicle.n_rotors,
        thrust_max=vehicle.thrust_max(),
        period=period,
        settings=settings,
        hover=lambda: vehicle.hover(0.0),
        jacobians=jacobians,
        states=vehicle.states,
        source=source,
    )


def law_key(vehicle: Vehicle, law: Law) -> str:
    from quadsym.runtime.vehicle.vehicle import generator_digest

    model = (vehicle.library.folder / "manifest.json").read_bytes()
    parts = [hashlib.sha256(model).hexdigest(), law_digest(law), generator_digest()]
    return hashlib.sha256("\0".join(parts).encode()).hexdigest()[:20]


def _usable(folder: Path) -> bool:
    if not manifest_recorded(folder):
        return False
    try:
        return not Manifest.read(folder).verify_files(folder)
    except BuildError:
        return False


def cached_law(vehicle: Vehicle, law: Law, origin: str = "", real: str = "double") -> Path:
    """The law's folder beside this model in the cache, generated (and repaired) as needed; with real="float" (or
    "mixed"), the folder of its C in single (or mixed) precision."""
    root = private_folder(cache_root() / ("laws" if real == "double" else f"laws-{real}"))
    key = law_key(vehicle, law)
    name = f"{vehicle.manifest.prefix}_{law.name}"
    with folder_lock(root):
        entry = root / key
        recover_folder(entry)
        if _usable(entry / name):
            return entry / name
        staging = staging_folder(root, key)
        try:
            what = "loops" if real == "double" else f"loops in {real}"
            with stage(f"law {law.name}: generating its {what} around {vehicle.manifest.prefix} (once)"):
                generator("law")(
                    law, vehicle.library.folder, law.settings({}), DEFAULT_PERIOD, staging / name, origin, real=real
                )
            record_manifest(staging / name)
            install_folder(staging, entry)
        finally:
            shutil.rmtree(staging, ignore_errors=True)
    if not _usable(entry / name):
        raise BuildError(f"{entry / name}: the generated files do not match their manifest")
    return entry / name


def law_folder(vehicle: Vehicle, law: Law, origin: str = "") -> Path:
    """The committed folder of a bundled law beside a committed model, else the cache's."""
    from quadsym.runtime.control.laws import BUNDLED, bundled

    if law.name in BUNDLED and law.source == bundled(law.name).source:
        committed = vehicle.library.folder / law.name
        if (committed / "manifest.json").is_file():
            return committed
    return cached_law(vehicle, law, origin)
