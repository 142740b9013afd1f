"""A process pool that leaves no worker behind when the command stops (Ctrl-C, a kill, an error).

A kill (SIGTERM) reaches only the main process, where it becomes KeyboardInterrupt
(errors.sigterm_interrupts); the workers, which would otherwise finish their tasks first, are
terminated. Each worker takes the default SIGTERM action, so terminating it ends it at once.
"""

from __future__ import annotations

import contextlib
import signal
from concurrent.futures import ProcessPoolExecutor
from typing import Iterator


def _worker_init() -> None:
    signal.signal(signal.SIGTERM, signal.SIG_DFL)


@contextlib.contextmanager
def process_pool(jobs: int) -> Iterator[ProcessPoolExecutor]:
    pool = ProcessPoolExecutor(max_workers=jobs, initializer=_worker_init)
    try:
        yield pool
    except BaseException:
        # the executor keeps its workers in a private table: there is no public way to stop them
        for process in list(getattr(pool, "_processes", {}).values()):
            process.terminate()
        pool.shutdown(wait=True, cancel_futures=True)
        raise
    pool.shutdown(wait=True)


__all__ = ["process_pool"]
