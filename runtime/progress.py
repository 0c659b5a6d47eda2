"""Progress with an ETA for runs longer than a couple of seconds, by tqdm: on a terminal or in a notebook, and
silent in logs and pipes (QUADSYM_PROGRESS=1 or 0 overrides)."""

from __future__ import annotations

import contextlib
import os
import sys
import time
from collections.abc import Iterator
from typing import TextIO

from tqdm import tqdm

DELAY = 2.0  # s before a bar appears: short runs stay quiet


def wanted(stream: TextIO | None = None) -> bool:
    setting = os.environ.get("QUADSYM_PROGRESS")
    if setting in ("0", "1"):
        return setting == "1"
    stream = stream or sys.stderr
    return bool(getattr(stream, "isatty", lambda: False)()) or "ipykernel" in sys.modules


def progress(total: int, label: str, unit: str = "period", delay: float = DELAY, stream: TextIO | None = None) -> tqdm:
    """A bar over `total` steps, shown after `delay` seconds; update(n) as steps complete, close() at the end."""
    return tqdm(
        total=total,
        desc=label,
        unit=unit,
        delay=delay,
        disable=not wanted(stream),
        file=stream,
        mininterval=0.5,
        leave=False,
        dynamic_ncols=True,
    )


@contextlib.contextmanager
def stage(message: str, stream: TextIO | None = None) -> Iterator[None]:
    """One line as a long step starts (deriving, generating, compiling: seconds, once) and one when it ends, where
    progress is shown at all."""
    if not wanted(stream):
        yield
        return
    out = stream or sys.stderr
    print(f"quadsym: {message} …", file=out, flush=True)
    start = time.perf_counter()
    yield
    print(f"quadsym: {message}: done in {time.perf_counter() - start:.1f} s", file=out, flush=True)
