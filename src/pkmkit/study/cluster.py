"""The Dask cluster a study runs on: a local one started for the run, or a running
``dask.distributed`` scheduler named by its address.

The local cluster listens on loopback only (its status pages too) and has one
single-threaded worker process per requested worker (each design's batch is small:
processes, not threads, use the cores). It is closed when the ``with`` block ends, on
any exit.
"""

from __future__ import annotations

import contextlib
import logging
from collections.abc import Iterator

from ..errors import InvalidParameter

__all__ = ["dask_client", "on_worker"]

CONNECT_SECONDS = 20


@contextlib.contextmanager
def dask_client(scheduler: str | None = None, workers: int = 2) -> Iterator:
    """A ``dask.distributed.Client`` of a new local cluster of ``workers`` processes, or
    of the scheduler at ``scheduler`` (``tcp://host:8786``).

    Raises:
        InvalidParameter: for a bad worker count, or a scheduler that cannot be reached.
    """
    try:
        from dask.distributed import Client, LocalCluster
    except ImportError as err:  # pragma: no cover - a dependency
        raise ImportError("pkmkit studies need dask: pip install 'dask[distributed]'") from err
    if scheduler is not None:
        try:
            client = Client(scheduler, timeout=f"{CONNECT_SECONDS}s")
        except (OSError, TimeoutError, ValueError) as err:
            raise InvalidParameter("scheduler", scheduler, f"cannot connect: {err}") from err
        with client:
            yield client
        return
    if isinstance(workers, bool) or not isinstance(workers, int) or not 1 <= workers <= 512:
        raise InvalidParameter("workers", workers, "need 1 … 512 worker processes")
    cluster = LocalCluster(
        n_workers=workers,
        threads_per_worker=1,
        processes=True,
        host="127.0.0.1",
        dashboard_address="127.0.0.1:0",  # its status pages, on loopback too
        silence_logs=logging.ERROR,
    )
    try:
        with Client(cluster) as client:
            yield client
    finally:
        cluster.close()


def on_worker(function, *args):
    """``function(*args)`` with pkmkit's compiled kernels on one thread.

    On a cluster each worker thread is already a unit of parallelism, and kernels
    spreading over every core from every worker would fight for them. (numba reads its
    thread count before a worker's environment is set, so it is set here, for the calling
    thread.)
    """
    try:
        import numba

        numba.set_num_threads(1)
    except ImportError:  # pragma: no cover - numba is a dependency
        pass
    return function(*args)
