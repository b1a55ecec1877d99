"""Where the chunks run: in this process, a local process pool, or a Dask cluster."""

from __future__ import annotations

import itertools
import multiprocessing
import os
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait

from .._optional import import_optional
from ..errors import HydrosleighError
from .measures import evaluate_chunk
from .spec import Sweep

__all__ = ["execute", "IN_FLIGHT_PER_WORKER"]

IN_FLIGHT_PER_WORKER = 2  # chunks queued per worker: bounded memory for any sweep size


def execute(sweep: Sweep, pending: list[int], workers: int | None, scheduler: str | None):
    """Yield ``(chunk index, rows)`` as chunks finish; at most a few chunks per worker are in flight."""
    if not pending:
        return
    if scheduler is not None:
        yield from _execute_dask(sweep, pending, scheduler)
        return
    workers = min(workers or os.cpu_count() or 1, len(pending))
    if workers == 1:
        for k in pending:
            yield k, evaluate_chunk(sweep.task(k))
        return
    queue = iter(pending)
    with ProcessPoolExecutor(max_workers=workers, mp_context=_context()) as pool:
        running = {}
        try:
            for k in itertools.islice(queue, IN_FLIGHT_PER_WORKER * workers):
                running[pool.submit(evaluate_chunk, sweep.task(k))] = k
            while running:
                finished, _ = wait(running, return_when=FIRST_COMPLETED)
                for future in finished:
                    k = running.pop(future)
                    for nxt in itertools.islice(queue, 1):
                        running[pool.submit(evaluate_chunk, sweep.task(nxt))] = nxt
                    yield k, future.result()
        finally:
            for future in running:
                future.cancel()


def _context():
    """``forkserver`` where it exists: no fork of a process that runs threads (progress bar, Dask)."""
    methods = multiprocessing.get_all_start_methods()
    return multiprocessing.get_context("forkserver" if "forkserver" in methods else methods[0])


def _execute_dask(sweep: Sweep, pending: list[int], scheduler: str):
    distributed = import_optional("dask.distributed", extra="distributed", purpose="--scheduler")
    Client, dask_completed = distributed.Client, distributed.as_completed
    try:
        client = Client(scheduler, timeout=15)
    except (OSError, TimeoutError) as exc:
        raise HydrosleighError(f"--scheduler {scheduler}: cannot connect to a Dask scheduler ({exc})") from exc
    try:
        threads = max(sum(client.nthreads().values()), 1)
        queue = iter(pending)
        index = {}

        def submit(k):
            future = client.submit(evaluate_chunk, sweep.task(k), pure=False)
            index[future.key] = k
            return future

        stream = dask_completed([submit(k) for k in itertools.islice(queue, IN_FLIGHT_PER_WORKER * threads)])
        for future in stream:
            for k in itertools.islice(queue, 1):
                stream.add(submit(k))
            yield index.pop(future.key), future.result()
    finally:
        client.close()

