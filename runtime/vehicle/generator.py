"""The generator as the runtime is handed it: the package's `quadsym.generator` entry points (pyproject.toml), so
that the runtime never imports derive's modules. Only a frame structure or a control law not generated yet needs
them; flying from generated code does not."""

from __future__ import annotations

from collections.abc import Callable
from importlib.metadata import entry_points
from typing import Any

from quadsym.runtime.errors import BuildError


def generator(name: str) -> Callable[..., Any]:
    """The entry point `name` (model or law) of group quadsym.generator."""
    found = entry_points(group="quadsym.generator", name=name)
    if not found:
        raise BuildError(f"no quadsym.generator entry point {name!r}: reinstall quadsym (pip install -e .)")
    return next(iter(found)).load()
