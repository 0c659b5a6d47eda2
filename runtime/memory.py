"""glibc's malloc in a process that flies compiled models: the memory a flight frees is kept for the next one.

By default glibc hands a freed block of a few MB back to the kernel, so each flight's arrays (the states of a
20 s flight at 1 kHz are 4 MB) are fresh pages, and each page costs a fault when it is first written: about 340
faults and 1 ms of the 20 s paper flight's simulate() in a process that does little else (8.6 against 7.5 ms on
the project's AMD EPYC; a heap grown on other work is reused either way). So the first compiled library a
process loads sets glibc's two thresholds to MALLOC's sizes, as its environment variables of those names would:
blocks under 32 MiB come from the heap, and up to 128 MiB of freed heap stays with the process. A threshold the
environment sets stands; QUADSYM_MALLOC=default leaves glibc's own; under another C library nothing is done.
"""

from __future__ import annotations

import ctypes
import os
import platform
from functools import cache

MALLOC = {"MALLOC_MMAP_THRESHOLD_": 32 * 2**20, "MALLOC_TRIM_THRESHOLD_": 128 * 2**20}
_MALLOPT = {"MALLOC_TRIM_THRESHOLD_": -1, "MALLOC_MMAP_THRESHOLD_": -3}  # malloc.h: M_TRIM_THRESHOLD, M_MMAP_THRESHOLD


def on_glibc() -> bool:
    return platform.libc_ver()[0] == "glibc"


def environment_thresholds() -> dict[str, str | None]:
    """MALLOC's variables as this process's environment sets them (None: unset); none asked off glibc, which alone
    reads them (what a Dask worker is asked: runtime/study/sweep.py)."""
    return {name: os.environ.get(name) for name in MALLOC} if on_glibc() else {}


@cache
def keep_freed_memory() -> tuple[str, ...]:
    """Sets the thresholds the environment leaves unset, once a process; → the names of those it set."""
    if os.environ.get("QUADSYM_MALLOC") == "default" or not on_glibc():
        return ()
    mallopt = ctypes.CDLL(None).mallopt
    return tuple(name for name, size in MALLOC.items() if name not in os.environ and mallopt(_MALLOPT[name], size))
