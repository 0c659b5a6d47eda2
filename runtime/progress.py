"""A progress line on stderr for runs that take more than a few seconds."""

from __future__ import annotations

import sys
import time
from typing import TextIO


class Progress:
    """On a terminal: silent for the first `after` seconds, then a line updated every 5 %; closed with `done()`."""

    def __init__(self, total: int, label: str, after: float = 2.0, stream: TextIO | None = None) -> None:
        self.total, self.label, self.after = max(total, 1), label, after
        self.stream = stream or sys.stderr
        self.silent = stream is None and not sys.stderr.isatty()  # a terminal only, unless a stream is given
        self.start = time.perf_counter()
        self.shown = -1

    def update(self, done: int) -> None:
        elapsed = time.perf_counter() - self.start
        percent = 100 * done // self.total
        if self.silent or elapsed < self.after or percent < self.shown + 5:
            return
        self.shown = percent
        left = elapsed / max(done, 1) * (self.total - done)
        self.stream.write(f"\r{self.label}: {percent:3d}% ({elapsed:.0f} s, about {left:.0f} s left)")
        self.stream.flush()

    def done(self) -> None:
        if self.shown >= 0:
            self.stream.write(f"\r{self.label}: done in {time.perf_counter() - self.start:.1f} s{' ' * 20}\n")
            self.stream.flush()
