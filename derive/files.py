"""Writing output files whole or not at all: a temporary file beside the target, then a rename."""

from __future__ import annotations

import os
import tempfile
from collections.abc import Callable, Iterable
from pathlib import Path

from quadsym.derive.errors import InputError


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def default_mode(directory: bool = False) -> int:
    """The mode a plain open() or mkdir() would give (mkstemp and mkdtemp give 0600 and 0700)."""
    return (0o777 if directory else 0o666) & ~_umask()


def atomic_write(path: str | Path, write: Callable[[Path], None]) -> Path:
    """Call write(temporary path), then rename it onto path; on any error the target is untouched."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, name = tempfile.mkstemp(prefix=f".{path.stem}.", suffix=path.suffix, dir=path.parent)
    os.close(fd)
    tmp = Path(name)
    try:
        write(tmp)
        os.chmod(tmp, default_mode())
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)
    return path


def atomic_write_text(path: str | Path, text: str) -> Path:
    return atomic_write(path, lambda tmp: tmp.write_text(text, encoding="utf-8"))


def check_output(path: str | Path, flag: str, suffixes: Iterable[str]) -> Path:
    """Before any work: the path has a wanted suffix and its folder can exist."""
    path = Path(path)
    allowed = tuple(suffixes)
    if path.suffix.lower() not in allowed:
        raise InputError(f"argument {flag} {path}", flag, f"must end in {' or '.join(allowed)}")
    if path.is_dir():
        raise InputError(f"argument {flag} {path}", flag, "is a folder, not a file")
    for parent in path.parents:
        if parent.exists():
            if not parent.is_dir():
                raise InputError(f"argument {flag} {path}", flag, f"{parent} is a file, not a folder")
            if not os.access(parent, os.W_OK):
                raise InputError(f"argument {flag} {path}", flag, f"{parent} is not writable")
            break
    return path
