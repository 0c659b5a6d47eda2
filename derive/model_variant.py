"""The two model variants of conventions.md §4."""

from __future__ import annotations

from enum import Enum


class Variant(Enum):
    PAPER = "paper"  # eqs. 22, 23, 25-26, 33, 34 as written
    FULL = "full"  # rotors as spinning bodies in the Lagrangian

    @classmethod
    def parse(cls, text: str) -> Variant:
        return cls(text)
