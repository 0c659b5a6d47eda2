"""The one error taxonomy: what went wrong decides the exit status of the command line.

- InputError: a frame, scenario, inputs file, argument or setting that cannot be used (exit 2);
- BuildError: generating or compiling a model failed, or a cached build could not be trusted (exit 1);
- SimulationError: a run broke down, e.g. a state went non-finite (exit 1).
"""

from __future__ import annotations

from pathlib import Path


class QuadsymError(Exception):
    """Base of every error the command line reports as one line."""

    exit_status = 1


class InputError(QuadsymError, ValueError):
    """Names the file (or argument), the key and what is wrong with it; from the Python API, a ValueError."""

    exit_status = 2

    def __init__(self, source: str | Path, key: str, problem: str) -> None:
        self.source = str(source)
        self.key = key
        self.problem = problem
        where = f"key '{key}'" if key else "file"
        super().__init__(f"{self.source}: {where}: {problem}")

    def __reduce__(self) -> tuple[type, tuple[str, str, str]]:  # across processes (a study's pool) intact
        return (type(self), (self.source, self.key, self.problem))


class BuildError(QuadsymError):
    """Generating or compiling a model failed, or what a cache holds is not what was built."""


class CompileError(BuildError):
    """The compiler refused the code or its flags."""


class SimulationError(QuadsymError):
    """A run broke down: a state became non-finite, or the integrator failed."""
