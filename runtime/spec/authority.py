"""Whether a frame's rotors can give every thrust and moment: the rank of its derived mixer, with advice."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from quadsym.runtime.errors import InputError
from quadsym.runtime.spec.quantities import WRENCH

WRENCH_NAMES = [e.name for e in WRENCH.entries]  # the rows the allocation works on


# What the controller needs at least: these fractions of the weight (thrust, roll, pitch), times the lever for a
# moment; yaw less (the drag torques give about a tenth of what the levers give on common frames).
REQUIRED = {"F_B": 0.01, "M_x": 0.01, "M_y": 0.01, "M_z": 0.001}
STOPPED = 1e-9  # of the largest Ω² at hover: a rotor with less has stopped
NOTHING = 1e-6  # of that need: a direction the rotors give less than this is missing (the mixer's rank)
AXIS_NAMES = {"F_B": "collective thrust", "M_x": "roll moment", "M_y": "pitch moment", "M_z": "yaw moment"}


def lever(mixer: np.ndarray) -> float:
    """The frame's length scale: the largest roll/pitch lever of a rotor's thrust (m per N, from the mixer)."""
    arm = float(np.hypot(mixer[1], mixer[2]).max())
    return arm if arm > 0 else 1.0


def _physical(mixer: np.ndarray) -> np.ndarray:
    """The thrust mixer B (N and N·m per N of rotor thrust) in physical units: each rotor's thrust moving by its
    share of the hover weight W/N (what it can give either way about hover), the wrench over what the controller
    needs (REQUIRED·W of thrust, REQUIRED·W·lever of a moment). W cancels out; an entry of 1 meets the need."""
    need = np.array([REQUIRED[name] * (1.0 if name == "F_B" else lever(mixer)) for name in WRENCH_NAMES])
    return mixer / mixer.shape[1] / need[:, None]


def _unreachable(scaled: np.ndarray, rank: int) -> str:
    """The wrench combination no rotor speeds give: the left null space of the physical mixer."""
    _, _, vt = np.linalg.svd(scaled.T)
    direction = vt[rank:][0]
    direction = direction / direction[np.argmax(np.abs(direction))]
    terms = [f"{c:+.2g}·{name}" for c, name in zip(direction, WRENCH_NAMES, strict=True) if abs(c) > 1e-6]
    return " ".join(terms).lstrip("+")


def _advice(spins: Sequence[int], direction: str, tilted: bool) -> str:
    if len(set(spins)) == 1 and not tilted:
        return (
            "every rotor spins the same way, so nothing balances their drag torques: mix clockwise and"
            " counter-clockwise rotors"
        )
    if tilted and "M_z" in direction:
        return "the tilts and drag torques cancel each other's yaw: tilt the axes the other way, or not at all"
    if "M_z" in direction and ("M_x" in direction or "M_y" in direction):
        return (
            "the yaw moment cannot be set apart from roll or pitch: the clockwise rotors sit on one side; put rotors"
            " of the same spin diagonally opposite (e.g. spins [-1, 1, -1, 1] around the frame)"
        )
    if "M_z" in direction:
        return "the drag torques cancel for every choice of speeds: balance clockwise and counter-clockwise rotors"
    if tilted:
        return "the rotors leave this out: spread the hubs in both x and y about the centre, or check rotor.axis"
    return "the rotors leave this moment out: spread the hubs in both x and y about the centre"


def check_authority(
    mixer: np.ndarray, spins: Sequence[int], source: str, axes: Sequence[Sequence[float]] | None = None
) -> None:
    """Refuse a frame whose thrust mixer (4 × N, eq. 20) cannot give every thrust and moment the controller needs,
    judged in physical units (see _physical), saying which it cannot give: a direction it gives nothing of (the
    mixer's rank), or an axis it gives less than REQUIRED of. `axes`, the rotors' thrust axes, only word the advice."""
    tilted = axes is not None and any(abs(a[0]) + abs(a[1]) > 1e-12 for a in axes)
    what = "positions, spins and axes" if tilted else "positions and spins"
    scaled = _physical(np.asarray(mixer, dtype=float))
    singular = np.linalg.svd(scaled, compute_uv=False)
    rank = int((singular > NOTHING).sum())
    if rank < mixer.shape[0]:
        direction = _unreachable(scaled, rank)
        raise InputError(
            source,
            "rotor",
            f"these {what} {list(spins)} cannot give every thrust and moment (mixer rank {rank} of"
            f" {mixer.shape[0]}: no speeds give {direction}): {_advice(spins, direction, tilted)}",
        )
    # Per axis: the largest share of the need that thrust changes within ±W/N give, the others held at zero.
    reach = 1.0 / np.abs(np.linalg.pinv(scaled)).max(axis=0)
    weakest = int(np.argmin(reach))
    if reach[weakest] < 1.0:
        name = WRENCH_NAMES[weakest]
        unit = "of the weight" if name == "F_B" else f"of the weight × the lever ({lever(mixer):.3g} m)"
        raise InputError(
            source,
            "rotor",
            f"these {what} {list(spins)} give almost no {AXIS_NAMES[name]} ({name}): with each rotor's thrust"
            f" moving by its share of the weight, {reach[weakest] * REQUIRED[name]:.2g} {unit}, below the"
            f" {REQUIRED[name]:g} the controller needs: {_advice(spins, name, tilted)}",
        )


def _stopped_reason(stopped: list[int], axes: Sequence[Sequence[float]] | None) -> str:
    """Why level hover leaves these rotors nothing to carry."""
    if axes is None:
        return "the other rotors carry everything it could (e.g. a tilted axis whose lateral force nothing cancels)"
    tilted = [i for i in stopped if abs(axes[i - 1][0]) + abs(axes[i - 1][1]) > 1e-12]
    if tilted:
        return (
            f"the tilted axis of rotor(s) {tilted} gives a lateral force that no other rotor cancels; tilt the rotors"
            " so that their lateral forces cancel at equal thrusts (as hexa_tilted does), or not at all"
        )
    return "the other rotors carry everything it could: check the positions and axes"


def check_hover(squares: np.ndarray, source: str, axes: Sequence[Sequence[float]] | None = None) -> None:
    """Refuse a frame whose level hover needs a rotor to pull the wrong way (Ω² < 0), e.g. an axis pointing down, or
    to stop (Ω² = 0), e.g. one tilted rotor whose lateral force nothing cancels."""
    scale = max(1.0, float(np.abs(squares).max())) if np.all(np.isfinite(squares)) else 1.0
    negative = [i + 1 for i, w in enumerate(squares) if w < -1e-9 * scale]
    if negative or not np.all(np.isfinite(squares)):
        raise InputError(
            source,
            "rotor",
            f"it cannot hover level: rotor(s) {negative} would need negative thrust (Ω² = "
            f"{[round(float(squares[i - 1]), 3) for i in negative]}); check their axes and positions",
        )
    stopped = [i + 1 for i, w in enumerate(squares) if w <= STOPPED * float(np.abs(squares).max())]
    if stopped:
        raise InputError(
            source,
            "rotor",
            f"no level hover exists with every rotor turning: rotor(s) {stopped} would have to stop (Ω² = 0):"
            f" {_stopped_reason(stopped, axes)}",
        )


def level_hover(mixer: np.ndarray, wrench: np.ndarray, source: str, axes: Sequence[Sequence[float]]) -> np.ndarray:
    """Ω_i² of level hover from the numeric mixer (4 or 6 rows × N, per Ω²) on the rank it has (least squares:
    the minimum-norm solution), refused where no speeds give the hover wrench (weight carried, no lateral force,
    no moment) or where a rotor pulls the wrong way or stops."""
    squares, *_ = np.linalg.lstsq(mixer, wrench, rcond=None)
    left = mixer @ squares - wrench
    if not np.all(np.isfinite(squares)) or np.abs(left).max() > 1e-9 * np.abs(wrench).max():
        rows = ["F_x", "F_y", "F_z", "M_x", "M_y", "M_z"][-len(wrench) :] if len(wrench) == 6 else WRENCH_NAMES
        rest = ", ".join(f"{name} = {v:.3g}" for name, v in zip(rows, left, strict=True) if abs(v) > 1e-12)
        raise InputError(
            source,
            "rotor",
            f"no level hover exists: no rotor speeds carry the weight with no lateral force and no moment (the best"
            f" leaves {rest}, in N and N·m); the rotors give a force or moment that nothing cancels",
        )
    check_hover(squares, source, axes)
    return squares


CONDITION_WARNING = 20.0  # of the balanced mixer: 1.4 for the paper's frame


def _balanced(mixer: np.ndarray) -> np.ndarray:
    """The mixer with thrust and yaw rows scaled to a largest entry of 1, and the roll and pitch rows by one
    common lever (the largest hub distance), so that a frame short of roll or pitch authority shows it."""
    out = mixer.astype(float).copy()
    lever = float(np.hypot(mixer[1], mixer[2]).max())
    for row, scale in ((0, np.abs(mixer[0]).max()), (1, lever), (2, lever), (3, np.abs(mixer[3]).max())):
        out[row] /= scale if scale > 0 else 1.0
    return out


def flight_warnings(mixer: np.ndarray, hover_commands: np.ndarray, source: str) -> list[str]:
    """What a frame that can fly in principle still does badly: hover beyond full command, a poorly conditioned
    mixer (small moments need large differences of rotor speed)."""
    notes = []
    high = [i + 1 for i, u in enumerate(hover_commands) if u > 1.0]
    if high:
        notes.append(
            f"{source}: hovering needs u = {max(hover_commands):.3g} > 1 on rotor(s) {high}: the frame is too heavy"
            " for its rotors, or k_esc too low; it cannot hover"
        )
    condition = float(np.linalg.cond(_balanced(mixer)))
    if condition > CONDITION_WARNING:
        notes.append(
            f"{source}: the mixer is nearly singular (condition number {condition:.3g}): some moments need large"
            " differences of rotor speed"
        )
    return notes
