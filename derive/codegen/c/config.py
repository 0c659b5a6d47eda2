"""What the C target needs to know besides the functions: names and compiler flags."""

from __future__ import annotations

from dataclasses import dataclass

STRICT_FLAGS = ("-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic")  # what the code is checked with
BUILD_FLAGS = ("-std=c99", "-O3", "-fPIC", "-fno-math-errno")  # what the runtime builds it with


@dataclass(frozen=True)
class CConfig:
    prefix: str  # C identifier prefix, e.g. "paper_full"

    @property
    def macro(self) -> str:
        return self.prefix.upper()

    @property
    def header(self) -> str:
        return f"{self.prefix}.h"

    @property
    def source(self) -> str:
        return f"{self.prefix}.c"
