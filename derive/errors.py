"""The one error type for bad user input: names the file, the key and what is wrong."""

from __future__ import annotations

from pathlib import Path


class InputError(Exception):
    """A frame, scenario, inputs file or argument that cannot be used; the CLI exits 2."""

    def __init__(self, source: str | Path, key: str, problem: str) -> None:
        self.source = str(source)
        self.key = key
        self.problem = problem
        where = f"key '{key}'" if key else "file"
        super().__init__(f"{self.source}: {where}: {problem}")
