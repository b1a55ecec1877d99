"""Where the chunks run: in this process, a local process pool, or a Dask cluster.

An executor is a context manager: entering it does everything that can fail before any work (connecting to
the Dask scheduler), so a sweep that cannot run leaves nothing behind; leaving it (normally, on an error,
on Ctrl-C or SIGTERM) stops the work. Local worker processes also exit by themselves at once when the main
process dies, even by SIGKILL: each watches the end of a pipe that only the main process holds open.
"""

from __future__ import annotations

import contextlib
import itertools
import logging
import multiprocessing
import os
import threading
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait

from .._optional import import_optional
from ..errors import HydrosleighError
from .measures import evaluate_chunk
from .spec import Sweep

__all__ = ["executor", "InProcess", "LocalPool", "DaskCluster", "IN_FLIGHT_PER_WORKER"]

IN_FLIGHT_PER_WORKER = 2  # chunks queued per worker: bounded memory for any sweep size


def executor(sweep: Sweep, workers: int | None = None, scheduler: str | None = None,
             connect_timeout: float = 15.0):
    """The executor for these options: a Dask cluster, a local pool, or this process (one worker)."""
    if scheduler is not None:
        return DaskCluster(sweep, scheduler, connect_timeout)
    workers = workers or os.cpu_count() or 1
    return InProcess(sweep) if workers == 1 else LocalPool(sweep, workers)


class _Executor:
    """An executor that needs nothing set up before the work."""

    def __enter__(self):
        return self

    def __exit__(self, *exc_info):
        return None


class InProcess(_Executor):
    """Chunks computed one after the other in this process."""

    def __init__(self, sweep: Sweep):
        self.sweep = sweep

    def run(self, pending: list[int]):
        """Yield ``(chunk index, rows)`` as chunks finish."""
        for k in pending:
            yield k, evaluate_chunk(self.sweep.task(k))


def _context():
    """``forkserver`` where it exists: no fork of a process that runs threads (progress bar, Dask)."""
    methods = multiprocessing.get_all_start_methods()
    return multiprocessing.get_context("forkserver" if "forkserver" in methods else methods[0])


def _watch(lifeline) -> None:
    """A worker's initializer: a daemon thread ends the worker when ``lifeline`` (the reading end of a pipe
    whose only writing end the main process holds) reaches its end, that is when the main process closes it
    to stop the work or dies in any way, even by SIGKILL, so that no worker outlives its sweep."""

    def watch():
        with contextlib.suppress(EOFError, OSError):
            while True:
                lifeline.recv_bytes()
        os._exit(1)

    threading.Thread(target=watch, name="hydrosleigh-lifeline", daemon=True).start()


class LocalPool(_Executor):
    """Chunks computed by local worker processes (``forkserver``), a few chunks in flight per worker."""

    def __init__(self, sweep: Sweep, workers: int):
        self.sweep = sweep
        self.workers = workers

    def run(self, pending: list[int]):
        if not pending:
            return
        workers = min(self.workers, len(pending))
        context = _context()
        lifeline, keep_alive = context.Pipe(duplex=False)
        queue = iter(pending)
        pool = ProcessPoolExecutor(max_workers=workers, mp_context=context, initializer=_watch,
                                   initargs=(lifeline,))
        running = {}
        finished_normally = False
        try:
            for k in itertools.islice(queue, IN_FLIGHT_PER_WORKER * workers):
                running[pool.submit(evaluate_chunk, self.sweep.task(k))] = k
            while running:
                finished, _ = wait(running, return_when=FIRST_COMPLETED)
                for future in finished:
                    k = running.pop(future)
                    for nxt in itertools.islice(queue, 1):
                        running[pool.submit(evaluate_chunk, self.sweep.task(nxt))] = nxt
                    yield k, future.result()
            finished_normally = True
        finally:
            if not finished_normally:  # an error, Ctrl-C or SIGTERM: the workers stop now, not after their chunk
                keep_alive.close()
            pool.shutdown(wait=True, cancel_futures=True)
            keep_alive.close()
            lifeline.close()


@contextlib.contextmanager
def _quiet(*prefixes: str):
    """Silence the loggers of a library (Dask logs whole tracebacks on stderr; the CLI's error is one
    line), including its child loggers that have levels of their own; the levels are restored afterwards."""
    manager = logging.getLogger().manager
    names = [name for name in (*prefixes, *list(manager.loggerDict))
             if any(name == p or name.startswith(p + ".") for p in prefixes)]
    loggers = [logging.getLogger(name) for name in dict.fromkeys(names)]
    levels = [logger.level for logger in loggers]
    for logger in loggers:
        logger.setLevel(logging.CRITICAL + 1)
    try:
        yield
    finally:
        for logger, level in zip(loggers, levels, strict=True):
            logger.setLevel(level)


class DaskCluster:
    """Chunks computed on a running Dask cluster; entering connects (or fails, before any work)."""

    def __init__(self, sweep: Sweep, scheduler: str, connect_timeout: float = 15.0):
        self.sweep = sweep
        self.scheduler = scheduler
        self.timeout = connect_timeout
        self.client = None
        self._stack = contextlib.ExitStack()

    def __enter__(self):
        distributed = import_optional("dask.distributed", extra="distributed", purpose="--scheduler")
        with contextlib.ExitStack() as stack:
            stack.enter_context(_quiet("distributed", "tornado", "asyncio"))
            try:
                self.client = distributed.Client(self.scheduler, timeout=self.timeout)
            except Exception as exc:  # noqa: BLE001 - an unreachable or malformed address, in Dask's words
                reason = " ".join(str(exc).split()) or type(exc).__name__
                raise HydrosleighError(f"--scheduler {self.scheduler}: cannot connect to a Dask scheduler "
                                       f"({reason})") from None
            stack.callback(self.client.close)
            self._stack = stack.pop_all()
        return self

    def __exit__(self, *exc_info):
        self._stack.close()

    def run(self, pending: list[int]):
        if not pending:
            return
        as_completed = import_optional("dask.distributed", extra="distributed").as_completed
        threads = max(sum(self.client.nthreads().values()), 1)
        queue = iter(pending)
        index, futures = {}, []

        def submit(k):
            future = self.client.submit(evaluate_chunk, self.sweep.task(k), pure=False)
            index[future.key] = k
            futures.append(future)
            return future

        try:
            stream = as_completed([submit(k) for k in itertools.islice(queue, IN_FLIGHT_PER_WORKER * threads)])
            for future in stream:
                for k in itertools.islice(queue, 1):
                    stream.add(submit(k))
                yield index.pop(future.key), future.result()
        finally:
            self.client.cancel([f for f in futures if not f.done()])
