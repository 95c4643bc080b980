"""Where the trials run: a ``concurrent.futures`` executor, local or on a dask.distributed cluster.

:func:`executor` yields an executor for the ``with`` block:

- a local process pool by default (``workers`` processes; ``workers=0`` runs in this
  process, one chunk after another);
- the executor of a dask ``client`` the caller passes (``client.get_executor()``);
- or a client connected to ``scheduler`` (an address such as ``tcp://HOST:PORT``), closed
  at the end of the block.

Results never depend on which is used: every trial draws from its own seed
(:func:`softgrasp.rig.protocol.trial_rng`), chunks are reassembled in submission order.
"""

from __future__ import annotations

import os
from concurrent.futures import Executor, Future, ProcessPoolExecutor, as_completed
from contextlib import contextmanager

from softgrasp import validate


class InlineExecutor(Executor):
    """A ``concurrent.futures`` executor that runs every call at submission, in this process."""

    def submit(self, fn, /, *args, **kwargs):
        fut = Future()
        try:
            fut.set_result(fn(*args, **kwargs))
        except BaseException as exc:  # noqa: BLE001 - handed to the caller through the future
            fut.set_exception(exc)
        return fut


def check_scheduler(address: str, name: str = "scheduler") -> str:
    """A dask scheduler address ``tcp://HOST:PORT`` (or another dask protocol, ``tls://``, ``inproc://``)."""
    ok = isinstance(address, str) and "://" in address and address.split("://", 1)[1] != ""
    if ok and address.startswith(("tcp://", "tls://")):
        host, _, port = address.split("://", 1)[1].rpartition(":")
        ok = bool(host) and port.isdigit() and 0 < int(port) < 65536
    if not ok:
        raise ValueError(f"{name} must be an address such as tcp://HOST:PORT, got {address!r}")
    return address


@contextmanager
def executor(client=None, scheduler: str | None = None, workers: int | None = None, timeout: float = 10.0):
    """Yield the executor described in the module docstring."""
    if client is not None:
        yield client.get_executor()
        return
    if scheduler is not None:
        from distributed import Client

        check_scheduler(scheduler)
        try:
            c = Client(scheduler, timeout=timeout)
        except (OSError, TimeoutError) as exc:
            raise ValueError(f"scheduler must be a reachable dask scheduler, got {scheduler!r} ({exc})") from None
        try:
            yield c.get_executor()
        finally:
            c.close()
        return
    n = (os.cpu_count() or 1) if workers is None else validate.integer("workers", workers, 0)
    if n == 0:
        yield InlineExecutor()
        return
    with ProcessPoolExecutor(max_workers=n) as pool:
        yield pool


def map_ordered(pool: Executor, fn, jobs, progress: bool = False, desc: str = "trials", weights=None):
    """``[fn(*job) for job in jobs]`` on ``pool``, in order; a tqdm bar (weighted by ``weights``) when ``progress``."""
    jobs = list(jobs)
    futures = {pool.submit(fn, *job): i for i, job in enumerate(jobs)}
    out = [None] * len(jobs)
    bar = None
    if progress:
        from tqdm.auto import tqdm

        bar = tqdm(total=sum(weights) if weights else len(jobs), desc=desc, unit="trial", leave=False)
    try:
        for fut in as_completed(futures):
            i = futures[fut]
            out[i] = fut.result()
            if bar is not None:
                bar.update(weights[i] if weights else 1)
    finally:
        if bar is not None:
            bar.close()
    return out


__all__ = ["InlineExecutor", "check_scheduler", "executor", "map_ordered"]
