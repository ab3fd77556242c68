"""One BLAS thread for the package's small dense problems.

The blade's matrices are a few hundred rows: multithreaded BLAS spends more time waking
its threads than computing (a CLI call ran 2-3x slower with OpenBLAS's default threads).
:func:`one_blas_thread` limits BLAS and OpenMP pools to one thread for the duration of a
call and restores the caller's setting afterwards, so a user's global configuration is
never changed. Nested calls cost nothing extra. Without threadpoolctl it does nothing.
The pools are found once for each set of imported modules (a new import may bring a
pool with it): threadpoolctl's scan of the loaded libraries made each call cost 1-1.5 ms
(measured 0.95-1.47 ms against 22-36 us with the pools kept), 2-3 % of a 13-element fan
plot.
"""

from __future__ import annotations

import contextlib
import functools
import sys
import threading
from collections.abc import Callable, Iterator
from typing import Any, TypeVar

F = TypeVar("F", bound=Callable[..., Any])

_DEPTH = threading.local()


@functools.lru_cache(maxsize=1)
def _controller(modules: int) -> Any:
    """threadpoolctl's controller of the pools loaded while ``modules`` modules are
    imported (``len(sys.modules)``)."""
    from threadpoolctl import ThreadpoolController

    return ThreadpoolController()


@contextlib.contextmanager
def blas_threads(limit: int = 1) -> Iterator[None]:
    """BLAS/OpenMP pools limited to ``limit`` threads inside the block (outermost wins)."""
    depth = getattr(_DEPTH, "value", 0)
    if depth:
        _DEPTH.value = depth + 1
        try:
            yield
        finally:
            _DEPTH.value = depth
        return
    try:
        limiter: Any = _controller(len(sys.modules)).limit(limits=limit)
    except ImportError:  # pragma: no cover - threadpoolctl is a dependency
        limiter = contextlib.nullcontext()
    _DEPTH.value = 1
    try:
        with limiter:
            yield
    finally:
        _DEPTH.value = 0


def one_blas_thread(func: F) -> F:
    """Run ``func`` with one BLAS thread (see the module docstring)."""

    @functools.wraps(func)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        with blas_threads(1):
            return func(*args, **kwargs)

    return wrapper  # type: ignore[return-value]
