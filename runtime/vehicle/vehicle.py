"""A vehicle: a frame's generated model, compiled, with the frame's own parameter vector.

The bundled frame flies from the committed generated/. Any other frame flies from a generation cached by
structure: numbers are parameters p of the generated code, so frames that differ only in numbers share one
generation, keyed by what the code depends on (rotor count, spins, tilted axes, which of the air, ground and
battery models are on, the model options, and the bytes of the code that generates it, so that an edited
quadsym never loads a generation of the old one). A structure not yet in the cache is generated through derive's
entry point it is handed (generator.py), the only place where the runtime reaches SymPy.
"""

from __future__ import annotations

import dataclasses
import functools
import hashlib
import json
import math
import shutil
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from quadsym.runtime.errors import BuildError
from quadsym.runtime.files import folder_lock, install_folder, recover_folder, staging_folder
from quadsym.runtime.progress import stage
from quadsym.runtime.spec.authority import check_authority, check_hover, flight_warnings
from quadsym.runtime.spec.frame import Frame, load_frame
from quadsym.runtime.spec.manifest import Manifest
from quadsym.runtime.spec.mass import central_inertia, parameter_vector
from quadsym.runtime.spec.options import ModelOptions, Variant
from quadsym.runtime.spec.quantities import Group
from quadsym.runtime.spec.structure import GENERATED, full_command_thrust, is_bundled, structure
from quadsym.runtime.vehicle.generator import generator
from quadsym.runtime.vehicle.library import Library, cache_root, manifest_recorded, private_folder, record_manifest

if TYPE_CHECKING:
    import casadi as ca

    from quadsym.runtime.control.law import Law
    from quadsym.runtime.vehicle.controller import Controller

# What generates a model: derive and the contract it reads (package, file or "" for all of it); not the loader.
GENERATOR_SOURCES = (
    ("quadsym.derive", ""),
    ("quadsym.runtime.spec", ""),
    ("quadsym.runtime.control", ""),
    ("quadsym.runtime", "errors.py"),
    ("quadsym.runtime", "files.py"),
)


@functools.cache
def generator_digest() -> str:
    """sha256 of the source files that generate a model: derive and the contract (spec/, errors, files)."""
    digest = hashlib.sha256()
    for package, name in GENERATOR_SOURCES:
        root = Path(str(resources.files(package)))
        files = [root / name] if name else sorted(root.rglob("*"))
        for path in (f for f in files if f.is_file() and f.suffix in (".py", ".j2", ".toml")):
            digest.update(f"{package}/{path.relative_to(root).as_posix()}".encode() + b"\0" + path.read_bytes())
    return digest.hexdigest()


def structure_key(frame: Frame, options: ModelOptions) -> str:
    """The cache entry's name: the structure and the generator's own source (edited code never meets old output)."""
    keyed = structure(frame, options) | {"generator": generator_digest()}
    return hashlib.sha256(json.dumps(keyed, sort_keys=True).encode()).hexdigest()[:20]


def _usable(folder: Path) -> Manifest | None:
    """The folder's manifest if it is the one recorded at generation and every file it lists is intact."""
    if not manifest_recorded(folder):
        return None
    try:
        manifest = Manifest.read(folder)
    except BuildError:
        return None
    return None if manifest.verify_files(folder) else manifest


def cached_model(frame: Frame, options: ModelOptions) -> Path:
    """The cached generation for this frame's structure, generated (and repaired) as needed."""
    root = private_folder(cache_root() / "structures")
    key = structure_key(frame, options)
    with folder_lock(root):
        entry = root / key
        recover_folder(entry)
        found = sorted(entry.glob("*/manifest.json"))
        if found and _usable(found[0].parent) is not None:
            return found[0].parent
        staging = staging_folder(root, key)
        try:
            what = f"frame {frame.name}: deriving its {options.describe()} model and generating its code (once)"
            with stage(what):
                _generate(frame, options, staging / options.folder_name(frame.name))
            record_manifest(staging / options.folder_name(frame.name))
            install_folder(staging, entry)
        finally:
            shutil.rmtree(staging, ignore_errors=True)
    folder = entry / options.folder_name(frame.name)
    if _usable(folder) is None:
        raise BuildError(f"{folder}: the generated files do not match their manifest")
    return folder


def _generate(frame: Frame, options: ModelOptions, folder: Path) -> None:
    try:
        generator("model")(frame, options, folder)
    except BuildError as exc:
        raise BuildError(
            f"frame {frame.source}: its structure ({len(frame.rotors)} rotors, {options.describe()} model) is not"
            f" generated yet: {exc}"
        ) from None


def model_folder(frame: Frame, options: ModelOptions) -> Path:
    """The committed folder for the bundled frame's model variants, else the structure cache."""
    committed = GENERATED / options.folder_name(frame.name)
    if is_bundled(frame) and (committed / "manifest.json").is_file():
        return committed
    return cached_model(frame, options)


@dataclass
class Vehicle:
    """A generated model loaded: its manifest, its compiled C, and a parameter vector p."""

    library: Library
    p: np.ndarray
    frame: Frame | None = None
    _casadi: dict[str, ca.Function] | None = field(default=None, repr=False)
    _controllers: dict[str, Controller] = field(default_factory=dict, repr=False)
    _poles: dict[bytes, np.ndarray] = field(default_factory=dict, repr=False)

    @classmethod
    def load(cls, frame: str | Path | Frame | None = None, options: ModelOptions | Variant | None = None) -> Vehicle:
        """The vehicle of a frame file (the bundled paper frame by default) and model (`full` by default)."""
        frame = frame if isinstance(frame, Frame) else load_frame(frame)
        if isinstance(options, Variant) or options is None:
            options = ModelOptions(options or Variant.FULL)
        folder = model_folder(frame, options)
        library = Library(folder)
        vehicle = cls(library, parameter_vector(frame, library.manifest.groups["p"]), frame)
        if not is_bundled(frame):
            axes = [r.axis for r in frame.rotors]
            check_authority(vehicle.allocation_mixer(), frame.spins, frame.source, axes)
            check_hover(vehicle.hover_squares(), frame.source, axes)
        return vehicle

    @classmethod
    def from_folder(cls, folder: str | Path) -> Vehicle:
        """A generated model folder as it is, flown with its default parameters."""
        library = Library(folder)
        return cls(library, np.array(library.manifest.defaults["p"], dtype=float))

    # ---- what the model is ------------------------------------------------------------------------------------

    @property
    def manifest(self) -> Manifest:
        return self.library.manifest

    def group(self, symbol: str) -> Group:
        return self.manifest.groups[symbol]

    @property
    def states(self) -> Group:
        return self.group("x")

    @property
    def n_rotors(self) -> int:
        return len(self.group("u"))

    @property
    def label(self) -> str:
        return self.manifest.options.describe()

    @property
    def casadi(self) -> dict[str, ca.Function]:
        """The CasADi functions of the model folder, loaded on first use."""
        if self._casadi is None:
            from quadsym.runtime.vehicle.functions import load_functions

            self._casadi = load_functions(self.library.folder, self.manifest)
        return self._casadi

    def controller(self, law: Law | str = "paper", origin: str = "") -> Controller:
        """A control law's closed loops around this model (bundled by name, or a Law), compiled on first use."""
        if isinstance(law, str):
            from quadsym.runtime.control.laws import load_law

            law = load_law(law, origin)
        key = law.source or law.name
        if key not in self._controllers:
            from quadsym.runtime.vehicle.controller import Controller, cached_law, law_folder

            builds = functools.partial(cached_law, self, law, origin)
            self._controllers[key] = Controller(law, Library(law_folder(self, law, origin)), builds)
        return self._controllers[key]

    def parameter(self, name: str) -> float:
        return float(self.p[self.group("p").index(name)])

    def with_parameters(self, **values: float) -> Vehicle:
        """The same compiled model with some parameters changed: each a finite number, and the rigid body still a
        body (its mass and moments within their bounds, its inertia about the centre of mass positive definite);
        a ValueError names the parameter otherwise."""
        group, p = self.group("p"), self.p.copy()
        for name, value in values.items():
            if name not in group:
                raise ValueError(f"with_parameters: {name} is not a parameter of this model ({', '.join(group.names)})")
            if not isinstance(value, (int, float, np.floating, np.integer)) or not math.isfinite(value):
                raise ValueError(f"with_parameters: {name} must be a finite number (got {value!r})")
            q = group.quantities[group.index(name)]
            problem = q.bounds.problem(float(value)) if name in RIGID_BODY else None
            if problem:
                raise ValueError(f"with_parameters: {name} {problem}")
            p[group.index(name)] = value
        if RIGID_BODY.intersection(values) or {"cx", "cy", "cz"}.intersection(values):
            _check_central_inertia(dict(zip(group.names, p.tolist(), strict=True)), sorted(values))
        return dataclasses.replace(self, p=p)

    # ---- derived numbers ---------------------------------------------------------------------------------------

    def at_rest(self) -> np.ndarray:
        """The state at rest at the origin, motors stopped: zeros but the quaternion's scalar part and, on a
        battery, its initial charge."""
        x = np.zeros(len(self.states))
        x[self.states.index("qw")] = 1.0
        if "soc" in self.states:
            x[self.states.index("soc")] = self.parameter("soc0")
        return x

    def mixer(self) -> np.ndarray:
        """A with [(F_x, F_y,) F_z, M_x, M_y, M_z] = A·[Ω_i²] (eq. 20), at this vehicle's parameters: 4 rows, or
        6 where tilted rotors give lateral force."""
        a, _ = self.library.call("mixer", self.p)
        return a.reshape((-1, self.n_rotors), order="F")

    def allocation_mixer(self) -> np.ndarray:
        """B with [F_B, M_x, M_y, M_z] = B·[F_i] (thrusts in N, F_B along the rotors' mean axis): what the
        allocation inverts."""
        _, b = self.library.call("mixer", self.p)
        return b.reshape((len(self.group("wrench")), self.n_rotors), order="F")

    def warnings(self) -> list[str]:
        """What this vehicle does badly though it can fly: hover beyond full command, a near-singular mixer."""
        source = self.frame.source if self.frame is not None else str(self.library.folder)
        return flight_warnings(self.allocation_mixer(), self.hover()[1], source)

    def hover_squares(self) -> np.ndarray:
        """Ω_i² of level hover, by the mixer's (minimum-norm) solution: negative where a rotor would have to pull
        the wrong way."""
        a = self.mixer()
        weight = self.parameter("m") * self.parameter("g")
        wrench = np.zeros(a.shape[0])
        wrench[a.shape[0] - 4] = weight  # the F_z row: the first of 4, the third of 6
        return np.linalg.lstsq(a, wrench, rcond=None)[0]

    def hover(self, altitude: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
        """The hover equilibrium, level, with the origin at `altitude` (m) above (0, 0): state and ESC commands
        (in ground effect where the frame has it)."""
        x, u = self.library.call("hover_trim", np.array([float(altitude)]), self.p)
        return x, u

    def poles(self) -> np.ndarray:
        """The eigenvalues of ∂f/∂x at hover, 1/s (cached for these parameters): what bounds an explicit step."""
        key = self.p.tobytes()
        if key not in self._poles:
            x, u = self.hover(2.0)
            (a,) = self.library.call("jac_x", x, u, np.zeros(self.manifest.size("d")), self.p)
            n = len(x)
            self._poles[key] = np.linalg.eigvals(a.reshape((n, n), order="F"))
        return self._poles[key]

    def thrust_max(self) -> float:
        """One rotor's steady thrust at u = 1 (eq. 38): where the steady-state command reaches 1."""
        return _thrust_max(self.library, self.p.tobytes())


@functools.lru_cache(maxsize=64)
def _thrust_max(library: Library, p_bytes: bytes) -> float:
    """By the library and the parameters' bytes: a bisection of some 60 calls, once per parameter vector."""
    p = np.frombuffer(p_bytes)
    n = len(library.manifest.groups["u"])
    return full_command_thrust(lambda f: float(library.call("thrust_to_command", np.full(n, f), p)[0][0]))


RIGID_BODY = frozenset({"m", "I_xx", "I_yy", "I_zz", "I_xy", "I_xz", "I_yz"})


def _check_central_inertia(v: dict[str, float], changed: list[str]) -> None:
    """The inertia about the centre of mass must be positive definite."""
    smallest = float(np.linalg.eigvalsh(central_inertia(v)).min())
    if smallest <= 0:
        raise ValueError(
            f"with_parameters: {', '.join(changed)} leave an inertia about the centre of mass that is not positive"
            f" definite (smallest principal moment {smallest:.3g} kg·m²)"
        )
