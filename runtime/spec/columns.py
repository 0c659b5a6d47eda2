"""The results' columns: their order and names, from the quantity tables' entries or a model's groups alike (the
results CSV and docs/reference.md read the same list)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Protocol

DEGREES = "_deg"


class Named(Protocol):
    name: str
    unit: str
    meaning: str


@dataclass(frozen=True)
class Column:
    name: str
    unit: str
    meaning: str


def csv_columns(
    states: Sequence[Named],
    angles: Sequence[Named],
    inputs: Sequence[Named],
    refs: Sequence[Named],
    winds: Sequence[Named],
    pack: Sequence[Named] = (),
) -> list[Column]:
    """The results' columns in order: t, position, velocity, quaternion, the Euler angles, body rates, rotor and
    battery states, commands, the battery's voltage and current, then the references and the wind where the run
    has them, and last the Euler angles in degrees. Works on the quantity tables' entries (for docs/reference.md)
    and on a model's groups alike."""
    column = lambda q: Column(q.name, q.unit, q.meaning)  # noqa: E731
    cut = next(k for k, q in enumerate(states) if q.name == "wx")  # the angles stand after the quaternion
    degrees = [Column(q.name + DEGREES, "deg", f"{q.meaning}, in degrees") for q in angles]
    out = [Column("t", "s", "time since the start"), *map(column, states[:cut]), *map(column, angles)]
    return out + [column(q) for q in (*states[cut:], *inputs, *pack, *refs, *winds)] + degrees
