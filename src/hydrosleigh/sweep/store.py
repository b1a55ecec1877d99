"""The chunk files of one sweep in ``OUT.parts/``, their manifest, and the assembled table."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

from ..errors import HydrosleighError
from ..io.atomic import atomic_write_bytes, atomic_write_text
from ..io.tables import parquet_bytes, read_table, rows_to_csv
from .spec import Sweep

__all__ = ["ChunkStore"]


def _atomic_write(path: Path, data: str | bytes) -> None:
    (atomic_write_bytes if isinstance(data, bytes) else atomic_write_text)(path, data)


class ChunkStore:
    """The chunk files of one sweep in ``OUT.parts/`` and their manifest."""

    def __init__(self, out: Path, sweep: Sweep, chunks: int):
        self.directory = out.with_name(out.name + ".parts")
        self.manifest = self.directory / "manifest.json"
        self.chunks = chunks
        expected = {"fingerprint": sweep.fingerprint, "chunks": chunks, "cases": sweep.size, "source": sweep.source}
        if self.manifest.exists():
            found = json.loads(self.manifest.read_text(encoding="utf-8"))
            if found.get("fingerprint") != sweep.fingerprint:
                raise HydrosleighError(f"{self.directory}: holds the chunks of a different sweep; remove it or "
                                       "choose another --out")
        else:
            self.directory.mkdir(parents=True, exist_ok=True)
            _atomic_write(self.manifest, json.dumps(expected, indent=1))

    def path(self, index: int) -> Path:
        return self.directory / f"chunk-{index:07d}.csv"

    def done(self) -> set[int]:
        return {i for i in range(self.chunks) if self.path(i).exists()}

    def write(self, index: int, rows: list[dict]) -> None:
        _atomic_write(self.path(index), rows_to_csv(rows, header=True))

    def assemble(self, out: Path) -> None:
        if out.suffix.lower() == ".parquet":
            rows = []
            for i in range(self.chunks):
                rows.extend(read_table(self.path(i)))
            _atomic_write(out, parquet_bytes(rows))
        else:
            pieces = []
            for i in range(self.chunks):
                text = self.path(i).read_text(encoding="utf-8")
                pieces.append(text if i == 0 else text.split("\n", 1)[1])
            _atomic_write(out, "".join(pieces))
        shutil.rmtree(self.directory)
