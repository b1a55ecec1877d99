"""The chunk files of one sweep in ``OUT.parts/``, their manifest, the lock on the output, and the table.

One sweep at a time writes an output: :class:`OutputLock` holds an exclusive lock (``flock``, released by
the kernel when the process dies, so a killed sweep can always be resumed) on ``.OUT.lock`` beside it. The
parts folder is created together with its manifest (built in a temporary folder, then renamed), so a folder
without a valid manifest is never one of ours: it is refused, as is a manifest of a different sweep, a
corrupt manifest, or a chunk whose rows are not exactly its cases.
"""

from __future__ import annotations

import contextlib
import csv
import hashlib
import io
import json
import os
import secrets
import shutil
from pathlib import Path

from ..errors import HydrosleighError
from ..io.atomic import OutputPathError, atomic_write_bytes, atomic_write_text
from ..io.tables import parquet_bytes, rows_to_csv
from .spec import Sweep

try:
    import fcntl
except ImportError:  # not POSIX: no lock (the parts folder's manifest still guards against mixing sweeps)
    fcntl = None

__all__ = ["ChunkStore", "OutputLock", "SweepOutputError", "sibling"]

_NAME_MAX = 255


class SweepOutputError(HydrosleighError):
    """The output of a sweep is in use by another sweep, or its parts folder is foreign or damaged."""


def sibling(out: Path, tail: str) -> Path:
    """``out`` with ``tail`` appended to its name (``OUT.parts``), or a short name derived from it when
    that would be longer than a file name may be."""
    name = out.name + tail
    if len(os.fsencode(name)) > _NAME_MAX:
        name = ".hs-" + hashlib.sha256(os.fsencode(out.name)).hexdigest()[:16] + tail
    return out.with_name(name)


class OutputLock:
    """An exclusive lock on the output of a sweep (refused at once, not waited for, when held)."""

    def __init__(self, out: Path):
        self.out = out
        self.path = sibling(out.with_name("." + out.name), ".lock")
        self._fd = None

    def __enter__(self) -> OutputLock:
        if fcntl is None:
            return self
        while self._fd is None:
            try:
                fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o666)
            except OSError as exc:
                raise OutputPathError(f"{self.out}: cannot write ({exc.strerror})") from exc
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except BlockingIOError:
                os.close(fd)
                raise SweepOutputError(f"{self.out}: another sweep is writing this output now; wait for it to "
                                       "finish or choose another --out") from None
            try:  # the holder before us may have removed the file: then lock the one that is there now
                current = os.stat(self.path).st_ino == os.fstat(fd).st_ino
            except FileNotFoundError:
                current = False
            if current:
                self._fd = fd
            else:
                os.close(fd)
        return self

    def __exit__(self, *exc_info) -> None:
        if self._fd is not None:
            with contextlib.suppress(FileNotFoundError):
                os.unlink(self.path)
            os.close(self._fd)
            self._fd = None


def _atomic_write(path: Path, data: str | bytes) -> None:
    (atomic_write_bytes if isinstance(data, bytes) else atomic_write_text)(path, data)


class ChunkStore:
    """The chunk files of one sweep in ``OUT.parts/`` and their manifest (use it under :class:`OutputLock`)."""

    def __init__(self, out: Path, sweep: Sweep):
        self.directory = sibling(out, ".parts")
        self.manifest = self.directory / "manifest.json"
        self.sweep = sweep
        self.chunks = sweep.chunk_count
        self.expected = {"fingerprint": sweep.fingerprint, "chunks": self.chunks, "cases": sweep.size,
                         "source": sweep.source}
        if self.directory.exists() or self.directory.is_symlink():
            self._check_manifest()
        else:
            self._create()

    def _create(self) -> None:
        staging = self.directory.with_name(f".hs-{os.getpid()}-{secrets.token_hex(4)}")
        try:
            self.directory.parent.mkdir(parents=True, exist_ok=True)
            staging.mkdir()
        except OSError as exc:
            raise OutputPathError(f"{self.directory}: cannot create ({exc.strerror})") from exc
        try:
            _atomic_write(staging / self.manifest.name, json.dumps(self.expected, indent=1))
            os.rename(staging, self.directory)
        except BaseException:
            shutil.rmtree(staging, ignore_errors=True)
            raise

    def _check_manifest(self) -> None:
        remove = f"remove {self.directory} or choose another --out"
        if not self.directory.is_dir():
            raise SweepOutputError(f"{self.directory}: exists and is not a sweep's parts folder; {remove}")
        if not self.manifest.is_file():
            raise SweepOutputError(f"{self.directory}: a folder without a sweep manifest (manifest.json) is not "
                                   f"this sweep's parts folder; {remove}")
        try:
            found = json.loads(self.manifest.read_text(encoding="utf-8"))
        except (OSError, UnicodeDecodeError, ValueError) as exc:
            raise SweepOutputError(f"{self.manifest}: corrupt manifest ({exc}); {remove}") from exc
        if not isinstance(found, dict) or not {"fingerprint", "chunks", "cases"} <= set(found):
            raise SweepOutputError(f"{self.manifest}: corrupt manifest (not a sweep manifest); {remove}")
        if found["fingerprint"] != self.sweep.fingerprint:
            raise SweepOutputError(f"{self.directory}: holds the chunks of a different sweep; {remove}")
        if (found["chunks"], found["cases"]) != (self.chunks, self.sweep.size):
            raise SweepOutputError(f"{self.manifest}: corrupt manifest ({found['chunks']} chunks of "
                                   f"{found['cases']} cases, this sweep has {self.chunks} of {self.sweep.size}); "
                                   f"{remove}")

    def path(self, index: int) -> Path:
        return self.directory / f"chunk-{index:07d}.csv"

    def done(self) -> set[int]:
        """The chunks already computed, each checked to hold exactly its cases."""
        finished = {i for i in range(self.chunks) if self.path(i).exists()}
        for i in finished:
            self.read(i)
        return finished

    def write(self, index: int, rows: list[dict]) -> None:
        _atomic_write(self.path(index), rows_to_csv(rows, header=True))

    def read(self, index: int) -> tuple[list[str], list[list[str]], str]:
        """``(header, rows, text)`` of chunk ``index``, refused unless its case numbers are its cases."""
        path = self.path(index)
        text = path.read_text(encoding="utf-8")
        table = list(csv.reader(io.StringIO(text)))
        start = index * self.sweep.chunk_size
        stop = min(start + self.sweep.chunk_size, self.sweep.size)
        fix = "remove the file to compute the chunk again"
        if not table or not table[0] or table[0][0] != "case":
            raise SweepOutputError(f"{path}: not a chunk of this sweep (no header starting with 'case'); {fix}")
        header, rows = table[0], table[1:]
        cases = [row[0] if row else "" for row in rows]
        if cases != [str(i) for i in range(start, stop)] or any(len(row) != len(header) for row in rows):
            raise SweepOutputError(f"{path}: holds {len(rows)} rows, expected the {stop - start} cases "
                                   f"{start}..{stop - 1} with {len(header)} columns each; {fix}")
        return header, rows, text

    def assemble(self, out: Path) -> None:
        """Write the table from the chunks in case order (every chunk checked), then remove the parts."""
        header, rows, pieces = None, [], []
        for i in range(self.chunks):
            chunk_header, chunk_rows, text = self.read(i)
            if header is None:
                header = chunk_header
            elif chunk_header != header:
                raise SweepOutputError(f"{self.path(i)}: its columns differ from those of chunk 0; remove the "
                                       "file to compute the chunk again")
            if out.suffix.lower() == ".parquet":
                rows.extend(dict(zip(header, row, strict=True)) for row in chunk_rows)
            else:
                pieces.append(text if i == 0 else text.split("\n", 1)[1])
        _atomic_write(out, parquet_bytes(rows) if out.suffix.lower() == ".parquet" else "".join(pieces))
        shutil.rmtree(self.directory)
