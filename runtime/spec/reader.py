"""The one reader of the TOML files users write (frames, scenarios, studies): every value checked, every
problem an InputError that names the file, the key and what is wrong."""

from __future__ import annotations

import math
import re
import tomllib
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from quadsym.runtime.errors import InputError
from quadsym.runtime.spec.quantities import ANY, Bounds

# CasADi function names and C identifiers alike: a letter, then letters, digits and single underscores.
NAME_PATTERN = re.compile(r"[A-Za-z](?:_?[A-Za-z0-9])*")
NAME_MAX = 48  # characters: the name prefixes generated files and C symbols
LARGEST_FILE = 4 << 20  # bytes: no frame or scenario is anywhere near this


def bundled_or_path(path: str | Path, folder: Path) -> Path:
    """A file path as given, or a bare name (no folder, no suffix) of a bundled file in `folder` when no such
    file is here: `--frame hexa_x` is frames/hexa_x.toml."""
    path = Path(path)
    if path.parent != Path(".") or path.suffix or path.exists():
        return path
    bundled = folder / f"{path.name}.toml"
    if not bundled.is_file():
        names = ", ".join(sorted(f.stem for f in folder.glob("*.toml")))
        raise InputError(str(path), "", f"no such file, and no bundled file of that name (bundled: {names})")
    return bundled


def read_toml(path: str | Path) -> tuple[dict[str, Any], bytes]:
    """The parsed file and its bytes (for hashes)."""
    path = Path(path)
    source = str(path)
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise InputError(source, "", f"cannot read the file ({exc.strerror})") from None
    if len(raw) > LARGEST_FILE:
        raise InputError(source, "", f"the file is too large ({len(raw)} bytes)")
    try:
        return tomllib.loads(raw.decode("utf-8")), raw
    except UnicodeDecodeError:
        raise InputError(source, "", "not a UTF-8 text file") from None
    except tomllib.TOMLDecodeError as exc:
        raise InputError(source, "", f"not a valid TOML file ({exc})") from None
    except (ValueError, RecursionError) as exc:  # e.g. an integer of more than 4300 digits
        raise InputError(source, "", f"not a readable TOML file ({str(exc).splitlines()[0][:120]})") from None


def join(prefix: str, key: str) -> str:
    return f"{prefix}.{key}" if prefix else key


def valid_name(name: object) -> str | None:
    """Why `name` cannot name a model, or None."""
    if not isinstance(name, str):
        return f"must be a string (got {name!r})"
    if len(name) > NAME_MAX:
        return f"must be at most {NAME_MAX} characters (got {len(name)})"
    if not NAME_PATTERN.fullmatch(name):
        return (
            f"must start with an ASCII letter, followed by letters, digits and single underscores, not ending in one"
            f" (got {name!r})"
        )
    return None


class Reader:
    """Checks the values of one file."""

    def __init__(self, source: str | Path) -> None:
        self.source = str(source)

    def fail(self, key: str, problem: str) -> InputError:
        return InputError(self.source, key, problem)

    def no_unknown(self, data: dict[str, Any], allowed: Iterable[str], prefix: str = "") -> None:
        allowed = set(allowed)
        for name in data:
            if name not in allowed:
                raise self.fail(join(prefix, name), f"unknown key (allowed: {', '.join(sorted(allowed))})")

    def table(
        self, data: dict[str, Any], key: str, allowed: Iterable[str], prefix: str = "", required: bool = True
    ) -> dict[str, Any]:
        full = join(prefix, key)
        if key not in data:
            if required:
                raise self.fail(full, "missing table")
            return {}
        value = data[key]
        if not isinstance(value, dict):
            raise self.fail(full, "must be a table")
        self.no_unknown(value, allowed, full)
        return value

    def tables(self, data: dict[str, Any], key: str, allowed: Iterable[str]) -> list[dict[str, Any]]:
        """An array of tables ([[key]]), each checked for unknown keys; [] when absent."""
        value = data.get(key, [])
        if not isinstance(value, list):
            raise self.fail(key, f"must be a list of [[{key}]] tables")
        allowed = set(allowed)
        for index, item in enumerate(value, 1):
            if not isinstance(item, dict):
                raise self.fail(f"{key}[{index}]", "must be a table")
            self.no_unknown(item, allowed, f"{key}[{index}]")
        return value

    def real(self, value: Any, full: str) -> float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise self.fail(full, f"must be a number (got {value!r})"[:200])
        try:
            number = float(value)
        except OverflowError:
            raise self.fail(full, f"is too large ({len(str(value))} digits)") from None
        if not math.isfinite(number):
            raise self.fail(full, f"must be finite (got {value})")
        return number

    def _given(self, data: dict[str, Any], key: str, full: str, default: Any) -> bool:
        """Whether the key is there; absent, it must have a default."""
        if key in data:
            return True
        if default is None:
            raise self.fail(full, "missing key")
        return False

    def number(
        self,
        data: dict[str, Any],
        key: str,
        prefix: str = "",
        bounds: Bounds = ANY,
        default: float | None = None,
    ) -> float:
        full = join(prefix, key)
        if not self._given(data, key, full, default):
            return default  # type: ignore[return-value]
        value = self.real(data[key], full)
        problem = bounds.problem(value)
        if problem:
            raise self.fail(full, problem)
        return value

    def integer(
        self, data: dict[str, Any], key: str, prefix: str, low: int, high: int, default: int | None = None
    ) -> int:
        """A whole number in [low, high]: the bounds every integer that reaches C is held to."""
        full = join(prefix, key)
        if not self._given(data, key, full, default):
            return default  # type: ignore[return-value]
        value = data[key]
        if isinstance(value, bool) or not isinstance(value, int):
            raise self.fail(full, f"must be a whole number (got {value!r})"[:200])
        if not low <= value <= high:
            shown = f"{value}" if abs(value) < 10**15 else f"a {len(str(abs(value)))}-digit number"
            raise self.fail(full, f"must lie in [{low}, {high}] (got {shown})")
        return value

    def boolean(self, data: dict[str, Any], key: str, prefix: str = "", default: bool | None = None) -> bool:
        full = join(prefix, key)
        if not self._given(data, key, full, default):
            return default  # type: ignore[return-value]
        value = data[key]
        if not isinstance(value, bool):
            raise self.fail(full, f"must be true or false (got {value!r})"[:200])
        return value

    def choice(self, data: dict[str, Any], key: str, prefix: str, options: Iterable[str], default: str) -> str:
        options = tuple(options)
        value = data.get(key, default)
        if value not in options:
            raise self.fail(join(prefix, key), f"must be one of {', '.join(options)} (got {value!r})"[:200])
        return value

    def vector(
        self, data: dict[str, Any], key: str, prefix: str = "", size: int = 3, bounds: Bounds | None = None
    ) -> tuple[float, ...]:
        full = join(prefix, key)
        if key not in data:
            raise self.fail(full, "missing key")
        value = data[key]
        if not isinstance(value, list) or len(value) != size:
            raise self.fail(full, f"must be a list of {size} numbers (got {value!r})"[:200])
        out = tuple(self.real(v, full) for v in value)
        for v in out if bounds is not None else ():
            problem = bounds.problem(v)
            if problem:
                raise self.fail(full, f"each number {problem} (got {v:g})")
        return out

    def name(self, data: dict[str, Any], key: str, fallback: str) -> str:
        """A model or scenario name: it prefixes file names and C symbols. Absent, the file's stem stands in."""
        value = data.get(key, fallback)
        problem = valid_name(value)
        if problem:
            if key not in data:
                raise self.fail(key, f'the file name {fallback!r} cannot stand in for it: give {key} = "..."')
            raise self.fail(key, problem)
        return value
