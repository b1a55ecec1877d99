"""Running a sweep: chunks computed where the executor says, stored as they finish, assembled at the end."""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path

from ..errors import HydrosleighError
from ..io.tables import require_pyarrow
from .executors import execute
from .progress import progress_bar
from .spec import Sweep
from .store import ChunkStore

__all__ = ["SweepSummary", "run_sweep"]


@dataclass(frozen=True)
class SweepSummary:
    out: Path
    cases: int
    chunks: int
    resumed_chunks: int
    seconds: float


def run_sweep(sweep: Sweep, out, *, workers: int | None = None, scheduler: str | None = None,
              progress: bool = True, on_chunk=None) -> SweepSummary:
    """Run ``sweep`` and write its table to ``out`` (``.csv`` or ``.parquet``), resuming a run cut short.

    Parameters
    ----------
    workers : int, optional
        Local worker processes (default: the machine's cores); 1 runs in this process.
    scheduler : str, optional
        Address of a running Dask scheduler; the chunks then run on that cluster.
    progress : bool
        Show a tqdm bar (when tqdm is installed).
    on_chunk : callable, optional
        Called with the chunk index after each chunk is safely written (a hook for tests and tools).
    """
    started = time.perf_counter()
    out = Path(out)
    if out.suffix.lower() not in (".csv", ".parquet"):
        raise HydrosleighError(f"--out {out}: the table's file must end in .csv or .parquet")
    if out.suffix.lower() == ".parquet":
        require_pyarrow()
    if workers is not None and (isinstance(workers, bool) or not isinstance(workers, int) or workers < 1):
        raise HydrosleighError(f"--workers must be a positive integer, got {workers!r}")
    parts = ChunkStore(out, sweep, sweep.chunk_count)
    done = parts.done()
    pending = [k for k in range(sweep.chunk_count) if k not in done]
    resumed_cases = sum(len(range(k * sweep.chunk_size, min((k + 1) * sweep.chunk_size, sweep.size))) for k in done)
    bar = progress_bar(progress, sweep.size, resumed_cases)
    try:
        for index, rows in execute(sweep, pending, workers, scheduler):
            parts.write(index, rows)
            bar.update(len(rows))
            if on_chunk is not None:
                on_chunk(index)
    finally:
        bar.close()
    parts.assemble(out)
    return SweepSummary(out=out, cases=sweep.size, chunks=sweep.chunk_count, resumed_chunks=len(done),
                        seconds=time.perf_counter() - started)

