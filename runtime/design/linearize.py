"""The linear model about a trim: δẋ = A·δx + B·δu + E·δd, δy = C·δx + D·δu.

A, B and E (the wind input matrix) are the exact Jacobians of the generated dynamics(x, u, d, p) at the trim,
from one CasADi function built once per model folder; the outputs are named states and the Z-Y-X Euler angles
phi, theta, psi (the generated `attitude`, linearised). The full state is kept: the position and the four
quaternion components. So A has zero eigenvalues for the position (and yaw), and at a trim that does not turn the
quaternion's norm is a direction no input reaches (the controllability rank is NX − 1 there). At a trim that
moves (forward flight, a turn) f(x*, u*, d*) is not zero in the position, quaternion and charge rows: `xdot0`
keeps it, so ẋ ≈ xdot0 + A·δx + B·δu + E·δd holds to first order about the trim's instant.

The modes name the three states with the largest right-eigenvector entries, each entry divided by its state's size
at the trim (at least 1 in its unit: m, m/s, rad/s, A, V, ...), so that a rotor speed of 500 rad/s and a position
compare.
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from quadsym.runtime.errors import InputError
from quadsym.runtime.files import atomic_write

if TYPE_CHECKING:
    import casadi as ca
    import control

    from quadsym.runtime.design.trim import Trim
    from quadsym.runtime.vehicle.vehicle import Vehicle

EULER = ("phi", "theta", "psi")
SUFFIXES = (".npz", ".mat", ".json")
CONTROLLABILITY_TOL = 1e-10  # relative: a direction coupled more weakly than this counts as not reached
ROUND_OFF = 1e-12  # parts of an eigenvalue below this times ‖A‖₁ are shown as 0


@dataclass(frozen=True)
class Mode:
    """One real eigenvalue or one complex pair (listed once, with its positive imaginary part)."""

    eigenvalue: complex
    damping: float  # ζ = −Re λ / |λ|; nan for λ = 0
    frequency: float  # ω_n = |λ|, rad/s
    time_constant: float  # τ = −1 / Re λ, s; inf where Re λ = 0, negative where the mode grows
    states: tuple[str, ...]  # the three states with the largest scaled eigenvector entries, largest first

    @property
    def pair(self) -> bool:
        return self.eigenvalue.imag > 0

    @property
    def eigenvalues(self) -> list[complex]:
        return [self.eigenvalue, self.eigenvalue.conjugate()] if self.pair else [self.eigenvalue]

    def describe(self) -> str:
        lam = self.eigenvalue
        text = f"{lam.real:.6g} ± {lam.imag:.6g}j" if self.pair else f"{lam.real:.6g}"
        zeta = "—" if math.isnan(self.damping) else f"{self.damping:.4f}"
        tau = "—" if math.isinf(self.time_constant) else f"{self.time_constant:.4g}"
        return f"{text:>26}  {zeta:>8}  {self.frequency:>11.5g}  {tau:>11}  {', '.join(self.states)}"


@dataclass(frozen=True, eq=False)
class Linearization:
    """A, B, E, C, D about a trim, with the names of every row and column."""

    A: np.ndarray  # NX × NX
    B: np.ndarray  # NX × NU
    E: np.ndarray  # NX × ND: the wind, world m/s
    C: np.ndarray  # NY × NX
    D: np.ndarray  # NY × NU (zero: no output is fed through from the commands)
    state_names: tuple[str, ...]
    input_names: tuple[str, ...]
    disturbance_names: tuple[str, ...]
    output_names: tuple[str, ...]
    x0: np.ndarray  # the trim
    u0: np.ndarray
    d0: np.ndarray
    xdot0: np.ndarray  # f(x0, u0, d0): zero but for the rows that move along the path
    label: str = ""

    # ---- modes and controllability ------------------------------------------------------------------------

    def state_scales(self) -> np.ndarray:
        """Each state's size at the trim, at least 1 in its unit: what makes entries of different units compare."""
        return np.maximum(np.abs(self.x0), 1.0)

    def eigenvalues(self) -> np.ndarray:
        return np.linalg.eigvals(self.A)

    def modes(self) -> list[Mode]:
        """Every real eigenvalue and complex pair of A, slowest (smallest |λ|) first; a real or imaginary part below
        ROUND_OFF·‖A‖₁ is taken as 0 (the position and yaw integrators come out of LAPACK as ±1e-13 or so)."""
        values, vectors = np.linalg.eig(self.A)
        scales = self.state_scales()
        floor = ROUND_OFF * max(float(np.abs(self.A).sum(axis=0).max()), 1.0)  # zero to round-off: zero
        modes = []
        for k, value in enumerate(values):
            lam = complex(
                value.real if abs(value.real) > floor else 0.0, value.imag if abs(value.imag) > floor else 0.0
            )
            if lam.imag < 0:
                continue  # the pair is listed by its member with Im λ > 0
            weight = np.abs(vectors[:, k]) / scales
            top = tuple(self.state_names[j] for j in np.argsort(-weight, kind="stable")[:3])
            size = abs(lam)
            damping = -lam.real / size if size > 0 else math.nan
            tau = -1.0 / lam.real if lam.real != 0 else math.inf
            modes.append(Mode(lam, damping, size, tau, top))
        return sorted(modes, key=lambda m: (m.frequency, m.eigenvalue.real))

    def modes_table(self) -> str:
        header = f"{'eigenvalue 1/s':>26}  {'damping':>8}  {'ω_n rad/s':>11}  {'τ s':>11}  dominant states"
        return "\n".join([header, *(m.describe() for m in self.modes())])

    def controllability(self, wind: bool = False, tol: float = CONTROLLABILITY_TOL) -> tuple[int, np.ndarray]:
        """The dimension of the subspace the commands (and the wind, with wind=True) reach, and an orthonormal
        basis (columns, in states scaled by state_scales()) of the directions they do not.

        The staircase form (orthogonal similarity transformations, as SLICOT's AB01ND), in the scaled states; a
        direction counts as reached where its coupling exceeds tol·max(‖A‖₁, ‖B‖₁). Never reached: the
        quaternion's norm at a trim that does not turn (no input changes it). Weaker than the tolerance on a
        frame with a battery: its state of charge in forward flight (coupled at about 1e-12)."""
        scales = self.state_scales()
        a = self.A * scales[None, :] / scales[:, None]
        b = (np.hstack([self.B, self.E]) if wind else self.B) / scales[:, None]
        floor = tol * max(np.abs(a).sum(axis=0).max(), np.abs(b).sum(axis=0).max(), 1e-300)
        n = len(a)
        basis, reached = np.eye(n), 0
        while reached < n and b.shape[1]:
            u, sv, _ = np.linalg.svd(b, full_matrices=True)
            rank = int(np.sum(sv > floor))
            if rank == 0:
                break
            basis[:, reached:] = basis[:, reached:] @ u
            reached += rank
            moved = u.T @ a @ u
            a, b = moved[rank:, rank:], moved[rank:, :rank]  # what is not reached yet, driven by what just was
        return reached, basis[:, reached:]

    def controllability_rank(self, wind: bool = False, tol: float = CONTROLLABILITY_TOL) -> int:
        """The dimension of the subspace reached from the commands (see controllability)."""
        return self.controllability(wind, tol)[0]

    def unreached(self, wind: bool = False, tol: float = CONTROLLABILITY_TOL) -> list[tuple[str, ...]]:
        """For each direction not reached: the states that make it up (entries above a tenth of the largest)."""
        _, rest = self.controllability(wind, tol)
        out = []
        for column in rest.T:
            size = np.abs(column)
            order = np.argsort(-size, kind="stable")
            out.append(tuple(self.state_names[j] for j in order if size[j] > 0.1 * size[order[0]]))
        return out

    # ---- other forms --------------------------------------------------------------------------------------

    def to_statespace(self, wind: bool = False) -> control.StateSpace:
        """python-control's StateSpace: inputs the commands (then the wind, with wind=True), outputs C's rows."""
        import control

        b = np.hstack([self.B, self.E]) if wind else self.B
        d = np.hstack([self.D, np.zeros((len(self.C), len(self.d0)))]) if wind else self.D
        inputs = [*self.input_names, *(self.disturbance_names if wind else ())]
        return control.StateSpace(
            self.A,
            b,
            self.C,
            d,
            states=list(self.state_names),
            inputs=inputs,
            outputs=list(self.output_names),
            name=self.label or None,
        )

    def arrays(self) -> dict[str, np.ndarray]:
        return {
            "A": self.A,
            "B": self.B,
            "E": self.E,
            "C": self.C,
            "D": self.D,
            "x0": self.x0,
            "u0": self.u0,
            "d0": self.d0,
            "xdot0": self.xdot0,
        }

    def names(self) -> dict[str, list[str]]:
        return {
            "state_names": list(self.state_names),
            "input_names": list(self.input_names),
            "disturbance_names": list(self.disturbance_names),
            "output_names": list(self.output_names),
        }

    def save(self, path: str | Path) -> Path:
        """Write .npz (NumPy), .mat (MATLAB, names as cell arrays) or .json, whole or not at all."""
        path = Path(path)
        suffix = path.suffix.lower()
        if suffix not in SUFFIXES:
            raise InputError(str(path), "suffix", f"must end in {' or '.join(SUFFIXES)}")
        arrays, names = self.arrays(), self.names()
        if suffix == ".npz":

            def write(tmp: Path) -> None:
                with open(tmp, "wb") as fh:  # a file object: np.savez would add .npz to a name
                    np.savez(fh, **arrays, **{k: np.array(v) for k, v in names.items()}, label=np.array(self.label))

        elif suffix == ".mat":

            def write(tmp: Path) -> None:
                from scipy.io import savemat

                cells = {k: np.array(v, dtype=object) for k, v in names.items()}
                with open(tmp, "wb") as fh:
                    savemat(fh, {**arrays, **cells, "label": self.label}, oned_as="column")

        else:

            def write(tmp: Path) -> None:
                data = {"label": self.label, **names, **{k: v.tolist() for k, v in arrays.items()}}
                tmp.write_text(json.dumps(data, indent=1) + "\n", encoding="utf-8")

        return atomic_write(path, write)

    @classmethod
    def load(cls, path: str | Path) -> Linearization:
        """Read back what save() wrote (.npz, .mat or .json)."""
        path = Path(path)
        suffix = path.suffix.lower()
        if suffix == ".json":
            data: dict[str, Any] = json.loads(path.read_text(encoding="utf-8"))
        elif suffix == ".npz":
            with np.load(path) as npz:
                data = {k: npz[k] for k in npz.files}
        elif suffix == ".mat":
            from scipy.io import loadmat

            raw = loadmat(path, squeeze_me=False)
            data = {k: v for k, v in raw.items() if not k.startswith("__")}
            for k in ("state_names", "input_names", "disturbance_names", "output_names"):
                data[k] = [str(np.asarray(s).ravel()[0]) for s in np.asarray(data[k]).ravel()]
            data["label"] = str(np.asarray(data["label"]).ravel()[0]) if np.asarray(data["label"]).size else ""
        else:
            raise InputError(str(path), "suffix", f"must end in {' or '.join(SUFFIXES)}")
        nx, nu, nd = len(data["state_names"]), len(data["input_names"]), len(data["disturbance_names"])
        shapes = {"A": (nx, nx), "B": (nx, nu), "E": (nx, nd), "C": (-1, nx), "D": (-1, nu)}
        matrices = {k: np.asarray(data[k], dtype=float).reshape(s) for k, s in shapes.items()}
        vectors = {k: np.asarray(data[k], dtype=float).ravel() for k in ("x0", "u0", "d0", "xdot0")}
        return cls(
            **matrices,
            state_names=tuple(str(n) for n in data["state_names"]),
            input_names=tuple(str(n) for n in data["input_names"]),
            disturbance_names=tuple(str(n) for n in data["disturbance_names"]),
            output_names=tuple(str(n) for n in data["output_names"]),
            **vectors,
            label=str(data.get("label", "")),
        )


# ---- the Jacobians, once per model folder -------------------------------------------------------------------

_FUNCTIONS: dict[tuple[str, int], ca.Function] = {}


def _jacobians(vehicle: Vehicle) -> ca.Function:
    """(x, u, d, p) -> (f, ∂f/∂x, ∂f/∂u, ∂f/∂d, ∂euler/∂x), cached by the model folder and its dynamics' mtime."""
    from quadsym.runtime.design.trim import model_key

    key = model_key(vehicle)
    if key not in _FUNCTIONS:
        import casadi as ca

        dynamics, attitude = vehicle.casadi["dynamics"], vehicle.casadi["attitude"]
        x, u, d, p = (ca.SX.sym(n, dynamics.size1_in(k)) for k, n in enumerate("xudp"))
        f = dynamics(x, u, d, p)
        euler = attitude(x)
        outputs = [f, ca.jacobian(f, x), ca.jacobian(f, u), ca.jacobian(f, d), ca.jacobian(euler, x)]
        _FUNCTIONS[key] = ca.Function("linearization", [x, u, d, p], outputs)
    return _FUNCTIONS[key]


def linearize(vehicle: Vehicle, trim: Trim, outputs: Sequence[str] | None = None) -> Linearization:
    """The linear model of `vehicle` about `trim`; outputs: state names and phi, theta, psi (default: every state,
    then the three Euler angles)."""
    states = vehicle.states
    names = tuple(states.names)
    chosen = tuple(outputs) if outputs is not None else (*names, *EULER)
    unknown = [o for o in chosen if o not in states and o not in EULER]
    if unknown or not chosen:
        raise InputError(
            "linearize",
            "outputs",
            f"unknown output {unknown[0]!r}: a state ({', '.join(names)}) or {', '.join(EULER)}"
            if unknown
            else "needs at least one output",
        )
    x0, u0, d0 = (np.asarray(v, dtype=float).ravel() for v in (trim.x, trim.u, trim.d))
    f, a, b, e, g = (np.asarray(m) for m in _jacobians(vehicle)(x0, u0, d0, vehicle.p))
    c = np.zeros((len(chosen), len(names)))
    for row, name in enumerate(chosen):
        if name in EULER:
            c[row] = g[EULER.index(name)]
        else:
            c[row, states.index(name)] = 1.0
    return Linearization(
        A=a,
        B=b,
        E=e,
        C=c,
        D=np.zeros((len(chosen), len(u0))),
        state_names=names,
        input_names=tuple(vehicle.group("u").names),
        disturbance_names=tuple(vehicle.group("d").names),
        output_names=chosen,
        x0=x0,
        u0=u0,
        d0=d0,
        xdot0=f.ravel(),
        label=trim.label,
    )
