"""Running a sweep: chunks computed where the executor says, stored as they finish, assembled at the end."""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path

from ..errors import HydrosleighError
from ..io.atomic import check_output_file
from ..io.tables import require_pyarrow
from .executors import executor
from .progress import progress_bar
from .spec import Sweep
from .store import ChunkStore, OutputLock

__all__ = ["SweepSummary", "run_sweep"]


@dataclass(frozen=True)
class SweepSummary:
    out: Path
    cases: int
    chunks: int
    resumed_chunks: int
    seconds: float


def run_sweep(sweep: Sweep, out, *, workers: int | None = None, scheduler: str | None = None,
              progress: bool = True, on_chunk=None, connect_timeout: float = 15.0) -> SweepSummary:
    """Run ``sweep`` and write its table to ``out`` (``.csv`` or ``.parquet``), resuming a run cut short.

    Everything that can be refused is refused before any case is computed and before the parts folder is
    made: the output path, the options, the connection to a Dask scheduler, another sweep writing the same
    output (:class:`~hydrosleigh.sweep.store.OutputLock`), and a parts folder that is not this sweep's.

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
    connect_timeout : float
        Seconds to wait for the Dask scheduler.
    """
    started = time.perf_counter()
    out = check_output_file(out, "--out")
    if out.suffix.lower() not in (".csv", ".parquet"):
        raise HydrosleighError(f"--out {out}: the table's file must end in .csv or .parquet")
    if out.suffix.lower() == ".parquet":
        require_pyarrow()
    if workers is not None and (isinstance(workers, bool) or not isinstance(workers, int) or workers < 1):
        raise HydrosleighError(f"--workers must be a positive integer, got {workers!r}")
    with executor(sweep, workers, scheduler, connect_timeout) as engine, OutputLock(out):
        store = ChunkStore(out, sweep)
        done = store.done()
        pending = [k for k in range(sweep.chunk_count) if k not in done]
        resumed_cases = sum(min(sweep.chunk_size, sweep.size - k * sweep.chunk_size) for k in done)
        bar = progress_bar(progress, sweep.size, resumed_cases)
        try:
            for index, rows in engine.run(pending):
                store.write(index, rows)
                bar.update(len(rows))
                if on_chunk is not None:
                    on_chunk(index)
        finally:
            bar.close()
        store.assemble(out)
    return SweepSummary(out=out, cases=sweep.size, chunks=sweep.chunk_count, resumed_chunks=len(done),
                        seconds=time.perf_counter() - started)
