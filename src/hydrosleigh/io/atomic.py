"""Atomic file output: write to a temporary file beside the target, then rename it over the target.

Readers see the old file or the new one, never a part of either; on an error the target is untouched, and
the error (:class:`OutputPathError`, exit 2 on the command line) names the target, never the temporary
file. Temporary names are short (``.hs-XXXXXXXX`` plus the target's suffix), so any target name the file
system accepts can be written.
"""

from __future__ import annotations

import contextlib
import os
import tempfile
from collections.abc import Mapping
from pathlib import Path

from ..errors import HydrosleighError

__all__ = ["OutputPathError", "atomic_path", "atomic_write_bytes", "atomic_write_text", "atomic_write_files",
           "check_output_file", "check_output_directory"]

_PREFIX = ".hs-"
_MAX_SUFFIX = 16


class OutputPathError(HydrosleighError, OSError):
    """An output path cannot be written: a directory in the way, a parent that is a file, a name too long,
    no permission, a full disk. The message names the target."""


def _reason(exc: OSError) -> str:
    return exc.strerror or str(exc)


def _name_max(directory: Path) -> int:
    try:
        return os.pathconf(directory if directory.exists() else ".", "PC_NAME_MAX")
    except (OSError, ValueError):
        return 255


def check_output_file(path: str | Path, what: str = "output") -> Path:
    """Refuse, before any work is done, a file target that cannot be written: an existing directory, a
    parent that is not a directory, or a name longer than the file system allows."""
    target = Path(path)
    _check_names(target, what)
    _check_parents(target, what)
    if target.is_dir():
        raise OutputPathError(f"{what} {target}: is a directory, expected a file name")
    return target


def _check_names(path: Path, what: str) -> None:
    for part in (path, *path.parents):
        if len(os.fsencode(part.name)) > _name_max(part.parent):
            raise OutputPathError(f"{what} {path}: file name too long ({part.name[:24]}...)")


def _check_parents(path: Path, what: str) -> None:
    """The nearest existing ancestor of ``path`` must be a directory."""
    for parent in path.parents:
        if parent.exists():
            if not parent.is_dir():
                raise OutputPathError(f"{what} {path}: {parent} is a file, not a directory")
            return


def check_output_directory(path: str | Path, what: str = "output directory") -> Path:
    """Refuse an output directory that is an existing file or lies under one."""
    directory = Path(path)
    _check_names(directory, what)
    if directory.exists() and not directory.is_dir():
        raise OutputPathError(f"{what} {directory}: exists and is not a directory")
    _check_parents(directory, what)
    return directory


def _temporary(target: Path) -> str:
    """A new empty file beside ``target`` with a short name keeping its suffix (writers choose formats by it)."""
    suffix = target.suffix if len(target.suffix) <= _MAX_SUFFIX else ""
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
        handle, temporary = tempfile.mkstemp(dir=target.parent, prefix=_PREFIX, suffix=suffix)
    except OSError as exc:
        raise OutputPathError(f"{target}: cannot write ({_reason(exc)})") from exc
    os.close(handle)
    return temporary


@contextlib.contextmanager
def atomic_path(path: str | Path):
    """Yield a temporary path beside ``path``; when the block succeeds, rename it onto ``path``.

    For writers that need a file name (the animation writers): the temporary name keeps the target's
    suffix, by which writers choose their format. Missing parent directories are created.
    """
    target = Path(path)
    if target.is_dir():
        raise OutputPathError(f"{target}: is a directory, expected a file name")
    temporary = _temporary(target)
    try:
        yield Path(temporary)
        os.chmod(temporary, 0o666 & ~_umask())  # mkstemp creates 0600; give the usual permissions
        os.replace(temporary, target)
    except OSError as exc:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(temporary)
        if isinstance(exc, OutputPathError):
            raise
        raise OutputPathError(f"{target}: cannot write ({_reason(exc)})") from exc
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(temporary)
        raise


def _write_flushed(path: str, data: bytes) -> None:
    with open(path, "wb") as stream:
        stream.write(data)
        stream.flush()
        os.fsync(stream.fileno())


def atomic_write_bytes(path: str | Path, data: bytes) -> Path:
    """Write ``data`` to ``path`` atomically (flushed to disk before the rename)."""
    with atomic_path(path) as temporary:
        _write_flushed(temporary, data)
    return Path(path)


def atomic_write_text(path: str | Path, text: str) -> Path:
    """UTF-8, newlines as given (no translation)."""
    return atomic_write_bytes(path, text.encode("utf-8"))


def atomic_write_files(directory: str | Path, files: Mapping[str, bytes]) -> list[Path]:
    """Write several files into ``directory``: all of them or none.

    Every file is first written and flushed under a temporary name; only when all are on disk are they
    renamed onto their targets, so a failure while writing (a full disk, say) leaves every target as it was.
    """
    directory = check_output_directory(directory)
    targets = [directory / name for name in files]
    for target in targets:
        if target.is_dir():
            raise OutputPathError(f"{target}: is a directory, expected a file name")
    staged: list[str] = []
    try:
        for target, data in zip(targets, files.values(), strict=True):
            staged.append(_temporary(target))
            _write_flushed(staged[-1], data)
            os.chmod(staged[-1], 0o666 & ~_umask())
        for temporary, target in zip(staged, targets, strict=True):
            os.replace(temporary, target)
    except OSError as exc:
        _remove(staged)
        if isinstance(exc, OutputPathError):
            raise
        raise OutputPathError(f"{directory}: cannot write {', '.join(files)} ({_reason(exc)})") from exc
    except BaseException:
        _remove(staged)
        raise
    return targets


def _remove(paths) -> None:
    for path in paths:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(path)


def _umask() -> int:
    current = os.umask(0)
    os.umask(current)
    return current
