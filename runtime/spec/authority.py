"""Whether a frame's rotors can give every thrust and moment: the rank of its derived mixer, with advice."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from quadsym.runtime.errors import InputError
from quadsym.runtime.spec.quantities import WRENCH

WRENCH_NAMES = [e.name for e in WRENCH.entries]  # the rows the allocation works on


def _scaled(mixer: np.ndarray) -> np.ndarray:
    """Each row of A scaled to a largest entry of 1, so that thrust and moments weigh alike."""
    scale = np.abs(mixer).max(axis=1, keepdims=True)
    return mixer / np.where(scale > 0, scale, 1.0)


def _unreachable(mixer: np.ndarray, rank: int) -> str:
    """The wrench combination no rotor speeds give: the left null space of the scaled mixer."""
    _, _, vt = np.linalg.svd(_scaled(mixer).T)
    direction = vt[rank:][0]
    direction = direction / direction[np.argmax(np.abs(direction))]
    terms = [f"{c:+.2g}·{name}" for c, name in zip(direction, WRENCH_NAMES, strict=True) if abs(c) > 1e-6]
    return " ".join(terms).lstrip("+")


def _advice(spins: Sequence[int], direction: str) -> str:
    if len(set(spins)) == 1:
        return (
            "every rotor spins the same way, so nothing balances their drag torques: mix clockwise and"
            " counter-clockwise rotors"
        )
    if "M_z" in direction and ("M_x" in direction or "M_y" in direction):
        return (
            "the yaw moment cannot be set apart from roll or pitch: the clockwise rotors sit on one side; put rotors"
            " of the same spin diagonally opposite (e.g. spins [-1, 1, -1, 1] around the frame)"
        )
    if "M_z" in direction:
        return "the drag torques cancel for every choice of speeds: balance clockwise and counter-clockwise rotors"
    return "the rotors leave this moment out: spread the hubs in both x and y about the centre"


def check_authority(mixer: np.ndarray, spins: Sequence[int], source: str) -> None:
    """Refuse a frame whose mixer (4 × N, eq. 20) has not full rank, saying which wrench it cannot give."""
    rank = int(np.linalg.matrix_rank(_scaled(mixer), tol=1e-9))
    if rank < mixer.shape[0]:
        direction = _unreachable(mixer, rank)
        raise InputError(
            source,
            "rotor",
            f"these positions and spins {list(spins)} cannot give every thrust and moment (mixer rank {rank} of"
            f" {mixer.shape[0]}: no speeds give {direction}): {_advice(spins, direction)}",
        )


def check_hover(squares: np.ndarray, source: str) -> None:
    """Refuse a frame whose level hover needs a rotor to pull the wrong way (Ω² < 0), e.g. an axis pointing down."""
    negative = [i + 1 for i, w in enumerate(squares) if w < -1e-9 * max(1.0, float(np.abs(squares).max()))]
    if negative or not np.all(np.isfinite(squares)):
        raise InputError(
            source,
            "rotor",
            f"it cannot hover level: rotor(s) {negative} would need negative thrust (Ω² = "
            f"{[round(float(squares[i - 1]), 3) for i in negative]}); check their axes and positions",
        )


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
