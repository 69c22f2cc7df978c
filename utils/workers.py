"""Running a benchmark's independent episodes on worker processes, or in this one."""

from __future__ import annotations

import multiprocessing as mp
from contextlib import contextmanager


@contextmanager
def worker_map(workers: int, start_method: str | None = None):
    """A ``map(function, jobs) -> list`` over ``workers`` processes (a ``multiprocessing`` pool,
    one job at a time each), or over this process for one worker: no start-up cost, and the
    function need not be importable by name (a script loaded from its path)."""
    if workers < 1:
        raise ValueError(f"workers must be positive, got {workers}")
    if workers == 1:
        yield lambda function, jobs: list(map(function, jobs))
        return
    context = mp.get_context(start_method) if start_method else mp.get_context()
    with context.Pool(workers) as pool:
        yield lambda function, jobs: pool.map(function, jobs, chunksize=1)
