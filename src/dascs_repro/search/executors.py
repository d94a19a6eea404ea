"""Where a search's evaluations run: this machine's processes, or a Dask cluster.

Every executor has ``map(fn, jobs)``, which yields ``fn(job)`` for each job **in the order
of the jobs**, whatever order they finish in: a search is then the same record whatever
the executor and the number of workers (:mod:`dascs_repro.search.harness`).

* ``local`` (:class:`LocalPool`, the default): ``workers`` processes of this machine.
* ``dask``: a Dask ``distributed`` cluster of ``workers`` processes on this machine
  (one thread each: Exudyn runs one simulation per process), the same engine a cluster
  uses, without one.
* ``slurm``: a Dask cluster of ``workers`` SLURM jobs, one worker process each
  (``dask_jobqueue.SLURMCluster``). Its partition, account, cores, memory and wall time
  are the user's, from Dask's own configuration (``~/.config/dask/jobqueue.yaml`` or
  ``DASK_JOBQUEUE__SLURM__*`` variables; docs/cluster.md), never from the repository.
* ``tcp://host:port``: the workers of a Dask scheduler that is already running.

A Dask worker that dies mid-search (a node lost, a job ended by the queue) loses no
result: Dask's scheduler gives its evaluations to the other workers (``dask``: its nanny
restarts it; ``slurm``: the cluster is adaptive with minimum = maximum = ``workers``,
which may submit a job in its place, but does not always: seen in one run of two). An
evaluation whose workers die ``distributed.scheduler.allowed-failures`` times (Dask's
default 3) fails the search with ``KilledWorker``; every evaluation finished before it is
in the checkpoint, and the search rerun with it goes on from there.
"""

from __future__ import annotations

import contextlib
import importlib.util
import signal
from collections.abc import Callable, Iterator
from concurrent.futures import ProcessPoolExecutor

__all__ = ["EXECUTORS", "LocalPool", "DaskPool", "check_executor", "open_executor"]

#: The executors by name (besides a scheduler's address, ``tcp://host:port``).
EXECUTORS = ("local", "dask", "slurm")
#: What to install for the Dask executors (pyproject's extras).
DASK_INSTALL = "pip install -c requirements.lock -e '.[dask]' (slurm: '.[slurm]')"


class LocalPool:
    """Evaluations in ``workers`` processes of this machine (each a fresh interpreter
    state for Exudyn), results in submission order. Use as a context manager."""

    def __init__(self, workers: int = 2):
        if workers < 1:
            raise ValueError(f"workers = {workers}: must be >= 1")
        self.workers = workers
        self._pool: ProcessPoolExecutor | None = None

    def __enter__(self) -> LocalPool:
        self._pool = ProcessPoolExecutor(max_workers=self.workers)
        return self

    def __exit__(self, *exc) -> None:
        self._pool.shutdown()
        self._pool = None

    def map(self, fn: Callable, jobs: list) -> Iterator:
        """``fn(job)`` for each job, yielded in the order of ``jobs``."""
        if self._pool is None:
            raise RuntimeError("LocalPool.map outside its `with` block")
        return self._pool.map(fn, jobs)


class DaskPool:
    """Evaluations on the workers of a Dask ``distributed.Client``, results in
    submission order. ``workers`` is how many the cluster was asked for."""

    def __init__(self, client, workers: int):
        self.client, self.workers = client, workers

    def map(self, fn: Callable, jobs: list) -> Iterator:
        """``fn(job)`` for each job, yielded in the order of ``jobs``; every job is
        submitted at once (``pure=False``: a job is never merged with an equal one)."""
        futures = self.client.map(fn, jobs, pure=False)
        return (future.result() for future in futures)


def check_executor(name: str, workers: int) -> None:
    """Refuse an executor name or worker count before anything runs (ValueError naming
    the option and what it allows); the Dask executors also need ``distributed``
    (``slurm``: ``dask_jobqueue``) to be installed."""
    if not isinstance(workers, int) or workers < 1:
        raise ValueError(f"--workers = {workers!r}: must be an integer >= 1")
    if name not in EXECUTORS and not name.startswith("tcp://"):
        raise ValueError(f"--executor = {name!r}: must be one of {', '.join(EXECUTORS)} or a "
                         "Dask scheduler's address tcp://host:port")
    needed = {"local": (), "slurm": ("distributed", "dask_jobqueue")}.get(name, ("distributed",))
    for module in needed:
        if importlib.util.find_spec(module) is None:   # found, not imported (see below)
            raise ValueError(f"--executor = {name!r} needs the Python package `{module}`: "
                             f"{DASK_INSTALL}")


@contextlib.contextmanager
def open_executor(name: str = "local", workers: int = 2):
    """The executor ``name`` (:data:`EXECUTORS` or ``tcp://host:port``) with ``workers``
    workers, for a ``with`` block; its cluster, if it started one, ends with the block."""
    check_executor(name, workers)
    if name == "local":
        with LocalPool(workers) as pool:
            yield pool
        return
    from distributed import Client

    if name.startswith("tcp://"):
        with Client(name) as client:
            yield DaskPool(client, workers)
        return
    with _dask_cluster(name, workers) as cluster, Client(cluster) as client:
        client.wait_for_workers(1)
        yield DaskPool(client, workers)


def _dask_cluster(name: str, workers: int):
    if name == "dask":
        from distributed import LocalCluster

        return LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                            dashboard_address=None)
    # dask_jobqueue 0.9.0 sets SIGINT to sys.exit() when imported (its runner module):
    # Ctrl-C would end the search with exit status 0. Keep Python's KeyboardInterrupt.
    handler = signal.getsignal(signal.SIGINT)
    from dask_jobqueue import SLURMCluster
    signal.signal(signal.SIGINT, handler)

    cluster = SLURMCluster(processes=1)   # the rest from the user's Dask configuration
    # adaptive with minimum = maximum: a worker job that ends (cancelled, out of wall
    # time, its node lost) may be replaced by a new one (not guaranteed: module docstring)
    cluster.adapt(minimum_jobs=workers, maximum_jobs=workers)
    return cluster
