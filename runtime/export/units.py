"""The quantity tables' units as FMI 2.0 UnitDefinitions: a Modelica-syntax name and SI base-unit exponents.

A unit string of the tables ("kg·m²", "N/(m·s)", "V·s/rad") is parsed into the exponents of kg, m, s, A, K, mol,
cd and rad and a factor (A·h is 3600 A·s); one the parser does not know ("torque per rad/s") gets no unit
attribute, its text staying in the variable's description.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

BASE = ("kg", "m", "s", "A", "K", "mol", "cd", "rad")

# each symbol: (factor, exponents in BASE order)
SYMBOLS: dict[str, tuple[float, tuple[int, ...]]] = {
    "1": (1.0, (0, 0, 0, 0, 0, 0, 0, 0)),
    "kg": (1.0, (1, 0, 0, 0, 0, 0, 0, 0)),
    "m": (1.0, (0, 1, 0, 0, 0, 0, 0, 0)),
    "s": (1.0, (0, 0, 1, 0, 0, 0, 0, 0)),
    "A": (1.0, (0, 0, 0, 1, 0, 0, 0, 0)),
    "K": (1.0, (0, 0, 0, 0, 1, 0, 0, 0)),
    "rad": (1.0, (0, 0, 0, 0, 0, 0, 0, 1)),
    "h": (3600.0, (0, 0, 1, 0, 0, 0, 0, 0)),
    "Hz": (1.0, (0, 0, -1, 0, 0, 0, 0, 0)),
    "N": (1.0, (1, 1, -2, 0, 0, 0, 0, 0)),
    "J": (1.0, (1, 2, -2, 0, 0, 0, 0, 0)),
    "W": (1.0, (1, 2, -3, 0, 0, 0, 0, 0)),
    "Pa": (1.0, (1, -1, -2, 0, 0, 0, 0, 0)),
    "V": (1.0, (1, 2, -3, -1, 0, 0, 0, 0)),
    "Ω": (1.0, (1, 2, -3, -2, 0, 0, 0, 0)),
    "H": (1.0, (1, 2, -2, -2, 0, 0, 0, 0)),
    "F": (1.0, (-1, -2, 4, 2, 0, 0, 0, 0)),
    "C": (1.0, (0, 0, 1, 1, 0, 0, 0, 0)),
}
SUPERSCRIPTS = str.maketrans("⁰¹²³⁴⁵⁶⁷⁸⁹⁻", "0123456789-")
MODELICA = {"Ω": "Ohm"}
_FACTOR = re.compile(r"^([A-Za-zΩ]+|1)([⁻]?[⁰¹²³⁴⁵⁶⁷⁸⁹]+)?$")


@dataclass(frozen=True)
class Unit:
    name: str  # Modelica syntax: "kg.m2", "N/(m.s)"
    factor: float
    exponents: dict[str, int]  # only the non-zero ones


def _product(text: str) -> tuple[float, list[int], str] | None:
    """A product "a·b²·c" (or "1"): factor, exponents and its Modelica spelling; None if not understood."""
    factor, total, names = 1.0, [0] * len(BASE), []
    for part in text.split("·"):
        match = _FACTOR.match(part.strip())
        if not match or match.group(1) not in SYMBOLS:
            return None
        symbol, power = match.group(1), int((match.group(2) or "1").translate(SUPERSCRIPTS))
        f, exps = SYMBOLS[symbol]
        factor *= f**power
        total = [t + power * e for t, e in zip(total, exps, strict=True)]
        names.append(MODELICA.get(symbol, symbol) + (str(power) if power != 1 else ""))
    return factor, total, ".".join(names)


def parse_unit(text: str) -> Unit | None:
    """The unit of a quantity table's string, or None where it is not a product, optionally over a product."""
    numerator, _, denominator = text.strip().partition("/")
    top = _product(numerator)
    if top is None:
        return None
    factor, exps, name = top
    if denominator:
        inner = denominator[1:-1] if denominator.startswith("(") and denominator.endswith(")") else denominator
        if "(" in inner or "/" in inner:
            return None
        bottom = _product(inner)
        if bottom is None:
            return None
        factor /= bottom[0]
        exps = [a - b for a, b in zip(exps, bottom[1], strict=True)]
        name += "/" + (f"({bottom[2]})" if "." in bottom[2] else bottom[2])
    return Unit(name, factor, {b: e for b, e in zip(BASE, exps, strict=True) if e})


def per_second(unit: Unit) -> Unit | None:
    """The unit of a quantity's time derivative ("m" → "m/s", "m/s" → "m/s2", "1" → "1/s"); None where the name
    would need more than a product over a product."""
    exps = dict(unit.exponents)
    exps["s"] = exps.get("s", 0) - 1
    exps = {b: exps[b] for b in BASE if exps.get(b)}
    numerator, slash, denominator = unit.name.partition("/")
    if not slash:
        return Unit(f"{numerator}/s", unit.factor, exps)
    match = re.fullmatch(r"s(\d*)", denominator)
    if match:
        return Unit(f"{numerator}/s{int(match.group(1) or 1) + 1}", unit.factor, exps)
    return None
