"""The laws a scenario may name: the bundled ones by name, a user's as "file.py:function"."""

from __future__ import annotations

import importlib
from pathlib import Path

from quadsym.runtime.control.law import Law
from quadsym.runtime.errors import InputError

BUNDLED = ("paper", "px4", "geometric", "lqr")


def bundled(name: str) -> Law:
    return importlib.import_module(f"quadsym.runtime.control.{name}").LAW


def load_law(spec: str, source: str = "", key: str = "controller.law") -> Law:
    """A bundled law by name, or a user's law file (relative to the scenario's folder)."""
    if not isinstance(spec, str) or not spec:
        raise InputError(source, key, f'must name a law ({", ".join(BUNDLED)}) or a file, "my_law.py:build"')
    if spec in BUNDLED:
        return bundled(spec)
    if ":" not in spec:
        raise InputError(
            source, key, f'unknown law {spec!r} (bundled: {", ".join(BUNDLED)}; or "file.py:function")'[:300]
        )
    from quadsym.runtime.control.user import load_user_law

    return load_user_law(spec, Path(source).parent if source else Path("."), source, key)
