"""One BLAS thread for the package's small dense problems.

The blade's matrices are a few hundred rows: multithreaded BLAS spends more time waking
its threads than computing (a CLI call ran 2-3x slower with OpenBLAS's default threads).
:func:`one_blas_thread` limits BLAS and OpenMP pools to one thread for the duration of a
call and restores the caller's setting afterwards, so a user's global configuration is
never changed. Nested calls cost nothing extra. Without threadpoolctl it does nothing.
"""

from __future__ import annotations

import contextlib
import functools
import threading
from collections.abc import Callable, Iterator
from typing import Any, TypeVar

F = TypeVar("F", bound=Callable[..., Any])

_DEPTH = threading.local()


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
        from threadpoolctl import threadpool_limits
    except ImportError:  # pragma: no cover - threadpoolctl is a dependency
        limiter: Any = contextlib.nullcontext()
    else:
        limiter = threadpool_limits(limits=limit)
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
