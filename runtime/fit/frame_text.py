"""Fitted numbers put into a frame's own TOML text: each key's value replaced where it stands, its comment kept and
a note of the fit added, every other byte of the file as it was; the result parsed back and compared before use."""

from __future__ import annotations

import math
import re
import tomllib
from typing import Any

from quadsym.runtime.errors import InputError

HEADER = re.compile(r"^\s*\[\s*([A-Za-z0-9_.\- ]+?)\s*\]\s*(#.*)?$")  # [table]
ARRAY_HEADER = re.compile(r"^\s*\[\[")  # [[rotor]] and the like: their keys are per item, never fitted here
NUMBER = r"[+-]?(?:\d[\d_]*(?:\.\d[\d_]*)?(?:[eE][+-]?\d[\d_]*)?|inf|nan)"
KEY_LINE = re.compile(rf"^(\s*)([A-Za-z0-9_\-.]+)(\s*=\s*)({NUMBER})(\s*)(#.*)?$")


def significant(value: float, std: float) -> str:
    """The value with enough digits that rounding moves it by under a tenth of its standard error."""
    if value == 0 or not math.isfinite(std) or std <= 0:
        return repr(float(value))
    digits = max(3, min(17, math.ceil(math.log10(abs(value) / std)) + 2))
    text = f"{value:.{digits}g}"
    return text if any(c in text for c in ".en") else f"{text}.0"  # a float stays a float in TOML


def replace_values(text: str, source: str, values: dict[str, str], notes: dict[str, str]) -> str:
    """`values`: dotted key ("propeller.k_F") → new TOML number; `notes`: key → comment text to add."""
    lines = text.splitlines(keepends=True)
    table: str | None = ""
    found: set[str] = set()
    for index, line in enumerate(lines):
        body = line.rstrip("\r\n")
        if ARRAY_HEADER.match(body):
            table = None
            continue
        header = HEADER.match(body)
        if header:
            table = header.group(1).replace(" ", "")
            continue
        match = KEY_LINE.match(body)
        if table is None or not match:
            continue
        indent, key, equals, old, gap, comment = match.groups()
        full = f"{table}.{key}" if table else key
        if full not in values:
            continue
        new = values[full]
        head = f"{indent}{key}{equals}{new}"
        column = len(f"{indent}{key}{equals}{old}{gap}")  # where the comment started
        note = notes.get(full, "")
        if comment:
            tail = f"{comment} [{note}]" if note else comment
            head = head + " " * max(1, column - len(head)) + tail
        elif note:
            head = f"{head}  # {note}"
        lines[index] = head + line[len(body) :]
        found.add(full)
    missing = sorted(set(values) - found)
    if missing:
        raise InputError(
            source, missing[0], "no 'key = number' line of its [table] holds this key, to put the fitted value in"
        )
    return "".join(lines)


def check_rewrite(original: str, rewritten: str, source: str, values: dict[str, str]) -> dict[str, Any]:
    """The new text parses, holds the new values at their keys and the old ones everywhere else."""
    before = tomllib.loads(original)
    try:
        after = tomllib.loads(rewritten)
    except tomllib.TOMLDecodeError as exc:  # a bug here, never the user's: say so plainly
        raise InputError(source, "", f"the frame could not be rewritten as valid TOML ({exc})") from None
    for key, value in values.items():
        section, _, name = key.rpartition(".")
        target = before
        for part in section.split(".") if section else []:
            target = target[part]
        target[name] = float(value)
    if after != before:
        raise InputError(source, "", "the rewritten frame differs from the input in more than the fitted keys")
    return after
