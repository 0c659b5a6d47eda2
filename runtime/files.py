"""Writing outputs whole or not at all: files through a temporary file and a rename, folders through an atomic
exchange under a lock, and every output path checked before any work starts."""

from __future__ import annotations

import contextlib
import ctypes
import ctypes.util
import errno
import fcntl
import os
import shutil
import tempfile
from collections.abc import Callable, Iterable, Iterator
from pathlib import Path

from quadsym.runtime.errors import InputError

NAME_MAX = 255  # bytes in one path component on the usual file systems


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def default_mode(directory: bool = False) -> int:
    """The mode a plain open() or mkdir() would give (mkstemp and mkdtemp give 0600 and 0700)."""
    return (0o777 if directory else 0o666) & ~_umask()


def atomic_write(path: str | Path, write: Callable[[Path], None], mode: int | None = None) -> Path:
    """Call write(temporary path), then rename it onto path; on any error (or Ctrl-C) the target is untouched."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, name = tempfile.mkstemp(prefix=f".{path.name[:40]}.", suffix=".part", dir=path.parent)
    os.close(fd)
    tmp = Path(name)
    try:
        write(tmp)
        os.chmod(tmp, default_mode() if mode is None else mode)
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)
    return path


def atomic_write_all(writes: dict[Path, Callable[[Path], None]]) -> list[Path]:
    """Several files of one result: every one written to a temporary file first, then all renamed."""
    temps: dict[Path, Path] = {}
    try:
        for path, write in writes.items():
            path.parent.mkdir(parents=True, exist_ok=True)
            fd, name = tempfile.mkstemp(prefix=f".{path.name[:40]}.", suffix=".part", dir=path.parent)
            os.close(fd)
            temps[path] = Path(name)
            write(temps[path])
            os.chmod(temps[path], default_mode())
        for path, tmp in temps.items():
            os.replace(tmp, path)
    finally:
        for tmp in temps.values():
            tmp.unlink(missing_ok=True)
    return list(writes)


def atomic_write_text(path: str | Path, text: str) -> Path:
    return atomic_write(path, lambda tmp: tmp.write_text(text, encoding="utf-8"))


def atomic_write_bytes(path: str | Path, data: bytes, mode: int | None = None) -> Path:
    return atomic_write(path, lambda tmp: tmp.write_bytes(data), mode)


def check_output(path: str | Path, flag: str, suffixes: Iterable[str]) -> Path:
    """Before any work: the path has a wanted suffix, is not a folder, and its folder can be made and written."""
    path = Path(path)
    allowed = tuple(suffixes)
    source = f"argument {flag} {path}"
    if path.suffix.lower() not in allowed:
        raise InputError(source, flag, f"must end in {' or '.join(allowed)}")
    check_path_length(path, source, flag)
    if path.is_dir():
        raise InputError(source, flag, "is a folder, not a file")
    if path.is_symlink() and not path.exists():
        raise InputError(source, flag, f"is a link to {os.readlink(path)}, which does not exist")
    check_writable(path.parent, source, flag)
    return path


def check_writable(folder: Path, source: str, flag: str) -> None:
    """The folder, or the nearest of its parents that exists, is a folder this process can create a file in: tried
    (a read-only mount, /proc or a folder of another user fail here, before any work, as they would after it)."""
    for parent in (folder, *folder.parents):
        if parent.exists() or parent.is_symlink():
            if not parent.is_dir():
                raise InputError(source, flag, f"{parent} is not a folder")
            try:
                with tempfile.TemporaryFile(dir=parent):
                    pass
            except OSError as exc:
                raise InputError(source, flag, f"cannot write in {parent} ({exc.strerror})") from None
            return


def check_path_length(path: Path, source: str, key: str) -> None:
    """Each component must fit the file system (with room for the temporary file's prefix and suffix)."""
    for part in path.parts:
        if len(part.encode()) > NAME_MAX - 60:
            raise InputError(source, key, f"the name {part[:40]!r}… is too long ({len(part.encode())} bytes)")


def check_outputs(paths: dict[str, Path], inputs: dict[str, Path | str | None] | None = None) -> None:
    """Several outputs of one run: no two the same file, and none of them a file the run reads (named by what it
    is: "the inputs file", "the scenario", "the frame")."""
    read = {Path(path).resolve(): what for what, path in (inputs or {}).items() if path}
    seen: dict[Path, str] = {}
    for flag, path in paths.items():
        resolved = path.resolve()
        if resolved in read:
            raise InputError(f"argument {flag} {path}", flag, f"is {read[resolved]}: an output may not replace it")
        if resolved in seen:
            raise InputError(f"argument {flag} {path}", flag, f"is the same file as {seen[resolved]}")
        seen[resolved] = flag


# ---- folders -------------------------------------------------------------------------------------------------


@contextlib.contextmanager
def folder_lock(parent: Path) -> Iterator[None]:
    """An exclusive lock on the folder itself (no lock file), so that two runs writing into it take turns."""
    parent.mkdir(parents=True, exist_ok=True)
    fd = os.open(parent, os.O_RDONLY)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX)
        yield
    finally:
        os.close(fd)


def _exchange(a: Path, b: Path) -> bool:
    """Swap two paths in one step (Linux renameat2 RENAME_EXCHANGE); False where the system cannot."""
    libc_name = ctypes.util.find_library("c")
    if libc_name is None:
        return False
    libc = ctypes.CDLL(libc_name, use_errno=True)
    renameat2 = getattr(libc, "renameat2", None)
    if renameat2 is None:
        return False
    at_fdcwd, rename_exchange = -100, 2
    if renameat2(at_fdcwd, os.fsencode(a), at_fdcwd, os.fsencode(b), rename_exchange) == 0:
        return True
    code = ctypes.get_errno()
    if code in (errno.ENOSYS, errno.EINVAL, errno.ENOTSUP):
        return False
    raise OSError(code, os.strerror(code), str(a))


def install_folder(staging: Path, target: Path) -> None:
    """Put the complete folder `staging` at `target`, whatever a kill or a concurrent run does meanwhile.

    With a target already there, both are exchanged atomically, so `target` is always a complete folder (the
    old one or the new one); the old one is then removed. Call it under folder_lock(target.parent)."""
    if target.exists() and _exchange(staging, target):
        shutil.rmtree(staging, ignore_errors=True)
        return
    old = target.with_name(f".{target.name}.old")
    shutil.rmtree(old, ignore_errors=True)
    if target.exists():
        os.replace(target, old)  # a kill right here leaves `old`: recover_folder puts it back
    os.replace(staging, target)
    shutil.rmtree(old, ignore_errors=True)


def recover_folder(target: Path) -> None:
    """Undo a replacement that a kill interrupted where no atomic exchange exists (see install_folder)."""
    old = target.with_name(f".{target.name}.old")
    if old.is_dir() and not target.exists():
        os.replace(old, target)


def staging_folder(parent: Path, name: str) -> Path:
    parent.mkdir(parents=True, exist_ok=True)
    return Path(tempfile.mkdtemp(prefix=f".{name}.", suffix=".new", dir=parent))
