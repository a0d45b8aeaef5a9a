"""The batch engine: many runs on any ``concurrent.futures``-style executor.

:func:`run_batch` is written once against the executor interface (``submit`` returning a
:class:`concurrent.futures.Future`), so the same batch runs in this process, on a local
process pool or on a Dask cluster (``dask.distributed``'s ``Client.get_executor()`` gives
such an executor).  There is no scheduler and no wire protocol here: the executor is the
scheduler.  Results are ordered by ``run_id``: they do not depend on the executor, on the
number of workers or on the order in which runs complete.
"""

from __future__ import annotations

import concurrent.futures as cf
import math
import multiprocessing
import os
from collections.abc import Callable, Iterable, Iterator, Sequence
from typing import Any

from hydsize.batch.runs import ERROR, Run, RunResult, failed_result
from hydsize.batch.worker import init_process_worker, run_chunk
from hydsize.errors import InputError

#: Largest default chunk: 16 runs of the 10 s step are ≈ 0.7 s of work, so progress stays
#: live and Ctrl-C stops within a second, while the per-chunk cost (pickling, one round
#: trip) is spread over many runs (hydsize choice, see bench/bench_sweep.py).
MAX_DEFAULT_CHUNK = 16
#: Chunks in flight per worker: enough to keep each worker busy while results travel back.
IN_FLIGHT_PER_WORKER = 2
#: Seconds to wait for a Dask scheduler to answer.
SCHEDULER_TIMEOUT = 10.0


class BatchInterrupted(KeyboardInterrupt):
    """Ctrl-C stopped a batch; ``results`` holds every run that finished (by run_id)."""

    def __init__(self, results: list[RunResult], total: int) -> None:
        super().__init__(f"batch interrupted after {len(results)} of {total} runs")
        self.results = results
        self.total = total


class InlineExecutor(cf.Executor):
    """Runs every call in the calling process, at ``submit`` (``jobs=1``; no pool, no pickling).

    :func:`run_batch` recognises it and runs chunk by chunk, so results still stream and
    Ctrl-C stops between runs.
    """

    workers = 1

    def submit(self, fn: Callable[..., Any], /, *args: Any, **kwargs: Any) -> cf.Future:
        fut: cf.Future = cf.Future()
        try:
            fut.set_result(fn(*args, **kwargs))
        except Exception as exc:
            fut.set_exception(exc)
        return fut


class DaskExecutor(cf.Executor):
    """A ``dask.distributed`` cluster as a ``concurrent.futures`` executor.

    A thin holder of ``Client.get_executor(pure=False)`` (dask's own implementation of the
    executor interface) that also closes the client it opened on :meth:`shutdown`.
    """

    def __init__(self, client: Any, *, owns_client: bool = False) -> None:
        self.client = client
        self._executor = client.get_executor(pure=False)
        self._owns = owns_client

    @classmethod
    def connect(cls, address: str, timeout: float | None = None, *, security: Any = None,
                key: str = "scheduler") -> DaskExecutor:
        """Connect to the scheduler at ``address`` (``tcp://HOST:PORT`` or ``tls://HOST:PORT``).

        **Trust.**  The scheduler and its workers receive hydsize's code and the runs' data
        (pickled), run them and send pickled results back, which this process unpickles: a
        scheduler can run anything here.  Connect only to a cluster you trust, over
        ``tls://`` where the network is not yours (docs/sweep.md §5).

        ``security`` is a ``distributed.Security`` (certificates); None takes Dask's own
        configuration (``distributed.comm.tls.*`` in ``~/.config/dask/*.yaml`` or the
        ``DASK_DISTRIBUTED__COMM__TLS__…`` environment variables), as ``dask worker`` does.
        ``key`` names where the address came from in messages.

        Raises
        ------
        InputError
            When ``dask.distributed`` is not installed; when no Dask scheduler answers within
            ``timeout`` [s] (default :data:`SCHEDULER_TIMEOUT`), e.g. nothing listens there,
            or the address is another kind of server (a web server, a silent socket), or a
            ``tls://`` handshake fails; or when it has no worker within another ``timeout``.
        """
        if timeout is None:
            timeout = SCHEDULER_TIMEOUT
        try:
            from distributed import Client
        except ImportError:
            raise InputError("a Dask scheduler needs the dask extra", key=key,
                             value=address, hint="Install it: pip install 'hydsize[dask]'"
                             ) from None
        hint = ("Start one with `dask scheduler` and workers with `dask worker ADDRESS`; is "
                "the address a Dask scheduler's (not a web server's or another service's)? "
                "For tls:// give Dask's TLS configuration (docs/sweep.md §5)")
        expected = (f"a running Dask scheduler answering within {timeout:g} s, "
                    "tcp://HOST:PORT or tls://HOST:PORT")
        try:
            client = _connect_within(Client, address, timeout, security)
        except TimeoutError:
            raise InputError(f"no Dask scheduler answered within {timeout:g} s", key=key,
                             value=address, expected=expected, hint=hint) from None
        except Exception as exc:
            why = " ".join(str(exc).split()) or type(exc).__name__
            raise InputError(f"cannot reach the Dask scheduler ({why})", key=key,
                             value=address, expected=expected, hint=hint) from None
        try:  # a scheduler without workers would take the runs and never run them
            client.wait_for_workers(1, timeout=timeout)
        except Exception:
            client.close()
            raise InputError("the Dask scheduler has no workers", key=key,
                             value=address, hint="Start workers with `dask worker "
                                                 f"{address} --nthreads 1`") from None
        return cls(client, owns_client=True)

    @property
    def workers(self) -> int:
        """Worker threads the cluster has now (at least 1)."""
        info = self.client.scheduler_info()
        return max(1, sum(int(w.get("nthreads", 1)) for w in info.get("workers", {}).values()))

    def submit(self, fn: Callable[..., Any], /, *args: Any, **kwargs: Any) -> cf.Future:
        return self._executor.submit(fn, *args, **kwargs)

    def map(self, fn: Callable[..., Any], *iterables: Iterable[Any], timeout: float | None = None,
            chunksize: int = 1) -> Iterator[Any]:
        return self._executor.map(fn, *iterables, timeout=timeout)

    def shutdown(self, wait: bool = True, *, cancel_futures: bool = False) -> None:
        self._executor.shutdown(wait=wait and not cancel_futures)
        if self._owns:
            self.client.close()


#: Grace beyond the connection timeout before a connection attempt is abandoned [s]: Dask's
#: own timeout covers reaching the address, not a peer that accepts and never answers.
CONNECT_GRACE = 2.0


def _connect_within(client_cls: Any, address: str, timeout: float, security: Any) -> Any:
    """``Client(address)`` within ``timeout`` + :data:`CONNECT_GRACE` seconds, or
    :class:`TimeoutError`.

    ``distributed.Client`` can wait without end on a peer that accepts the connection and
    never sends Dask's handshake (a silent socket, an HTTP server); the attempt runs in a
    daemon thread, and a client that connects after it was abandoned is closed.
    """
    import threading

    box: dict[str, Any] = {}
    gave_up = threading.Event()

    def attempt() -> None:
        try:
            client = client_cls(address, timeout=f"{timeout}s", set_as_default=False,
                                security=security)
        except BaseException as exc:  # handed to the caller
            box["error"] = exc
            return
        if gave_up.is_set():
            client.close()
        else:
            box["client"] = client

    thread = threading.Thread(target=attempt, name="hydsize-dask-connect", daemon=True)
    thread.start()
    thread.join(timeout + CONNECT_GRACE)
    if thread.is_alive():
        gave_up.set()
        raise TimeoutError(f"no answer from {address} within {timeout:g} s")
    if "error" in box:
        exc = box["error"]
        if isinstance(exc, TimeoutError):
            raise TimeoutError(str(exc))
        raise exc
    return box["client"]


def _process_pool(jobs: int) -> cf.ProcessPoolExecutor:
    # forkserver (spawn where there is none): no fork of a parent that runs threads (rich's
    # progress bar, dask's event loop); the server preloads the worker module once, so each
    # worker starts with hydsize imported and only loads the compiled model (numba cache).
    methods = multiprocessing.get_all_start_methods()
    ctx: Any
    if "forkserver" in methods:
        ctx = multiprocessing.get_context("forkserver")
        ctx.set_forkserver_preload(["hydsize.batch.worker"])
    else:  # pragma: no cover - Windows
        ctx = multiprocessing.get_context("spawn")
    return cf.ProcessPoolExecutor(max_workers=jobs, mp_context=ctx,
                                  initializer=init_process_worker)


def make_executor(jobs: int | None = None, scheduler: str | None = None) -> cf.Executor:
    """The executor a batch runs on.

    Parameters
    ----------
    jobs : int, optional
        Local worker processes (default ``os.cpu_count()``); ``1`` runs in this process.
        Ignored when ``scheduler`` is given (the cluster has its own workers).
    scheduler : str, optional
        ``tcp://HOST:PORT`` or ``tls://HOST:PORT`` of a Dask scheduler: the batch runs on its
        workers (needs the optional extra ``hydsize[dask]``).  The scheduler must be
        trusted: it runs hydsize's code and returns pickled results
        (:meth:`DaskExecutor.connect`).

    Raises
    ------
    InputError
        For ``jobs < 1``, a missing dask extra or a scheduler that cannot be reached (the
        address named).
    """
    if scheduler is not None:
        return DaskExecutor.connect(scheduler)
    n = _jobs(jobs)
    if n == 1:
        return InlineExecutor()
    return _process_pool(n)


def _jobs(jobs: int | None) -> int:
    if jobs is None:
        return os.cpu_count() or 1
    if isinstance(jobs, bool) or not isinstance(jobs, int) or jobs < 1:
        raise InputError("the number of jobs must be a whole number ≥ 1", key="jobs",
                         value=jobs)
    return jobs


def executor_workers(executor: Any) -> int:
    """How many runs ``executor`` can work on at once (best knowledge; at least 1)."""
    n = getattr(executor, "workers", None)
    if n is None:
        n = getattr(executor, "_max_workers", None)  # ProcessPool/ThreadPoolExecutor
    if n is None and hasattr(executor, "scheduler_info"):  # a dask Client passed directly
        n = DaskExecutor(executor).workers
    return max(1, int(n or os.cpu_count() or 1))


def default_chunksize(n_runs: int, workers: int) -> int:
    """About four chunks per worker, at most :data:`MAX_DEFAULT_CHUNK` runs each."""
    return max(1, min(MAX_DEFAULT_CHUNK, math.ceil(n_runs / (4 * max(1, workers)))))


def _chunks(runs: Sequence[Run], size: int) -> list[list[Run]]:
    return [list(runs[i:i + size]) for i in range(0, len(runs), size)]


def stop_executor(executor: Any) -> None:
    """Stop an executor now (after Ctrl-C): pending chunks cancelled, busy local workers
    ended, a Dask client closed."""
    try:
        executor.shutdown(wait=False, cancel_futures=True)
    except TypeError:  # pragma: no cover - an executor without cancel_futures
        executor.shutdown(wait=False)
    if isinstance(executor, cf.ProcessPoolExecutor):
        terminate = getattr(executor, "terminate_workers", None)  # Python ≥ 3.14
        if terminate is not None:  # pragma: no cover - version dependent
            terminate()
        else:
            for proc in list((getattr(executor, "_processes", None) or {}).values()):
                proc.terminate()


def run_batch(runs: Sequence[Run], *, executor: Any = None, jobs: int | None = None,
              chunksize: int | None = None,
              on_result: Callable[[RunResult], None] | None = None) -> list[RunResult]:
    """Run every run; results ordered by ``run_id``, independent of executor and order.

    Parameters
    ----------
    runs : sequence of Run
        ``run_id`` unique.
    executor : concurrent.futures.Executor or dask.distributed.Client, optional
        Where to run (left open: the caller owns it).  Default: a local process pool of
        ``jobs`` workers made and shut down here (``jobs=1``: this process).
    jobs : int, optional
        Workers of the default pool (default ``os.cpu_count()``).
    chunksize : int, optional
        Runs sent to a worker at a time (default :func:`default_chunksize`).
    on_result : callable, optional
        Called in this process with each result as its chunk completes (completion order).

    Returns
    -------
    list of RunResult
        One per run, sorted by ``run_id``.  A run that fails is a row with its status and
        message; a chunk whose worker failed gives ``"error"`` rows naming the cause.

    Raises
    ------
    BatchInterrupted
        On Ctrl-C: pending runs are cancelled, and the exception's ``results`` holds every
        run that finished.
    ValueError
        For duplicate ``run_id`` or ``chunksize < 1``.
    """
    ids = [r.run_id for r in runs]
    if len(set(ids)) != len(ids):
        dup = sorted({i for i in ids if ids.count(i) > 1})[:5]
        raise ValueError(f"run_id must be unique within a batch; repeated: {dup}")
    if chunksize is not None and chunksize < 1:
        raise ValueError(f"chunksize must be ≥ 1, got {chunksize}")
    owned = executor is None
    if owned:
        executor = make_executor(jobs)
    elif hasattr(executor, "get_executor") and not isinstance(executor, DaskExecutor):
        executor = DaskExecutor(executor)  # a dask Client given directly
    workers = executor_workers(executor)
    size = chunksize or default_chunksize(len(runs), workers)
    chunks = _chunks(runs, size)
    done: list[RunResult] = []

    def deliver(results: list[RunResult]) -> None:
        for r in results:
            done.append(r)
            if on_result is not None:
                on_result(r)

    try:
        if isinstance(executor, InlineExecutor):
            for chunk in chunks:
                for run in chunk:
                    deliver(run_chunk([run]))
        else:
            _run_on(executor, chunks, workers, deliver)
    except KeyboardInterrupt:
        if owned:
            stop_executor(executor)
            owned = False
        raise BatchInterrupted(sorted(done, key=lambda r: r.run_id), len(runs)) from None
    finally:
        if owned:
            executor.shutdown(wait=True)
    return sorted(done, key=lambda r: r.run_id)


def _run_on(executor: Any, chunks: list[list[Run]], workers: int,
            deliver: Callable[[list[RunResult]], None]) -> None:
    """Keep a few chunks per worker in flight; deliver each chunk's rows as it completes."""
    pending: dict[cf.Future, list[Run]] = {}
    todo = iter(chunks)
    limit = IN_FLIGHT_PER_WORKER * workers + 1
    try:
        while True:
            while len(pending) < limit:
                chunk = next(todo, None)
                if chunk is None:
                    break
                try:
                    pending[executor.submit(run_chunk, chunk)] = chunk
                except Exception as exc:  # a broken pool, a shut-down executor
                    deliver(_chunk_failed(chunk, exc))
            if not pending:
                return
            finished, _ = cf.wait(list(pending), return_when=cf.FIRST_COMPLETED)
            for fut in finished:
                chunk = pending.pop(fut)
                try:
                    results = fut.result()
                except Exception as exc:  # the worker died, or the chunk did not pickle
                    results = _chunk_failed(chunk, exc)
                deliver(results)
    except BaseException:
        for fut in pending:
            fut.cancel()
        raise


def _chunk_failed(chunk: list[Run], exc: BaseException) -> list[RunResult]:
    why = " ".join(str(exc).split())
    return [failed_result(r, ERROR, f"worker failed: {type(exc).__name__}: {why}")
            for r in chunk]
