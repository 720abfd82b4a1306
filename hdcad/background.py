"""Jobs of a build that run in a second process while the build goes on.

OCCT holds Python's GIL in its long calls (hidden-line removal, STEP translation), so threads do
not run two kernel jobs at once; a second process does. :class:`BackgroundJobs` runs the jobs it
is given in one spawned worker process (spawned, not forked: a fork would copy OCCT's thread pool
without its threads), one after the other in the order given, while the caller goes on with its
own stages. Its arguments and results cross by pickle (solids by
:mod:`hdcad.cad.transport`, exactly).

With ``enabled=False`` each job runs at once in the calling process, with the same results and
the same errors; that is the choice on a one-core machine, inside a daemon process (which may not
start children: a Dask worker) and when ``HDCAD_BACKGROUND=0``.

The worker never runs the caller's script: a spawned process normally imports the parent's
``__main__`` again, which would run a script without an ``if __name__ == "__main__":`` guard a
second time; the worker is started with ``__main__`` hidden, so it imports only what its jobs need.
"""

from __future__ import annotations

import contextlib
import multiprocessing
import os
import sys
import types
from collections.abc import Callable, Iterator
from concurrent.futures import Future, ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from typing import Any

from .errors import KernelError

ENVIRONMENT_SWITCH = "HDCAD_BACKGROUND"
"""``HDCAD_BACKGROUND=0`` runs every job of a build in its own process."""


def background_default() -> bool:
    """A second process when the machine has a second core, this process may start one, and
    ``HDCAD_BACKGROUND`` is not ``0``."""
    if os.environ.get(ENVIRONMENT_SWITCH, "1").strip() in ("0", "false", "no", "off"):
        return False
    if multiprocessing.current_process().daemon:
        return False
    return (os.cpu_count() or 1) >= 2


@contextlib.contextmanager
def _main_hidden() -> Iterator[None]:
    """``sys.modules["__main__"]`` replaced by an empty module while a worker is spawned (the spawn
    reads it to tell the worker what to import as its main)."""
    main = sys.modules.get("__main__")
    sys.modules["__main__"] = types.ModuleType("__main__")
    try:
        yield
    finally:
        if main is not None:
            sys.modules["__main__"] = main


class BackgroundJobs:
    """A context manager: ``submit`` jobs, ``result`` their values (in any order).

    On leaving the block with an error, jobs not yet started are cancelled and the one running is
    waited for (it may be writing into a folder the caller is about to remove).
    """

    def __init__(self, enabled: bool | None = None):
        self.enabled = background_default() if enabled is None else bool(enabled)
        self._pool: ProcessPoolExecutor | None = None
        self._what: dict[Future, str] = {}  # each job submitted to the worker: what it does

    def __enter__(self) -> BackgroundJobs:
        if self.enabled:
            self._pool = ProcessPoolExecutor(max_workers=1, mp_context=multiprocessing.get_context("spawn"))
        return self

    def __exit__(self, kind, error, trace) -> None:
        if self._pool is not None:
            self._pool.shutdown(wait=True, cancel_futures=kind is not None)
            self._pool = None

    def submit(self, what: str, fn: Callable[..., Any], /, *args: Any) -> Future:
        """Run ``fn(*args)`` (a module-level function: it is pickled by name); ``what`` says what it
        does, for the error if the worker process dies."""
        if self._pool is None:  # in this process, now: errors are raised here, as without jobs
            done: Future = Future()
            done.set_result(fn(*args))
            return done
        with _main_hidden():  # the worker is spawned by the first submit
            future = self._pool.submit(fn, *args)
        self._what[future] = what
        return future

    def raise_failed(self) -> None:
        """Raise the error of a job that has failed already (so that the caller stops now, not
        when it asks for that job's result)."""
        for future in self._what:
            if future.done() and not future.cancelled() and future.exception() is not None:
                self.result(future)

    def result(self, future: Future) -> Any:
        """The job's value; its error re-raised here (hdcad's errors keep their message)."""
        try:
            return future.result()
        except BrokenProcessPool as err:
            what = self._what.get(future, "a background job")
            raise KernelError(
                f"{what} in the background process",
                f"the process ended without an answer (out of memory?); run again with {ENVIRONMENT_SWITCH}=0",
                str(err),
            ) from None
