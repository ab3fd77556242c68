"""One BLAS thread inside the package's entry points, the caller's setting restored."""

from __future__ import annotations

import pytest

threadpoolctl = pytest.importorskip("threadpoolctl")

from rotorelastic.threads import blas_threads, one_blas_thread  # noqa: E402


def _blas_threads() -> list[int]:
    return [p["num_threads"] for p in threadpoolctl.threadpool_info()
            if p["user_api"] == "blas"]


def test_inside_one_thread_and_the_setting_restored_after():
    before = _blas_threads()
    seen = []

    @one_blas_thread
    def work():
        seen.append(_blas_threads())
        with blas_threads(1):  # nested: no second limiter
            seen.append(_blas_threads())

    work()
    assert all(n == 1 for row in seen for n in row)
    assert _blas_threads() == before


def test_the_rotating_modes_run_on_one_thread(monkeypatch):
    from rotorelastic.config import build_blade, load_case_data
    from rotorelastic.modes import vibration

    seen = []
    real = vibration._eigen

    def spy(*args, **kwargs):
        seen.append(_blas_threads())
        return real(*args, **kwargs)

    monkeypatch.setattr(vibration, "_eigen", spy)
    vibration.rotating_modes(build_blade(load_case_data({"preset": "model_rotor"})),
                             n_modes=4)
    assert seen and all(n == 1 for row in seen for n in row)


def test_the_pools_are_found_once_for_each_set_of_imported_modules(monkeypatch):
    import sys
    import types

    from rotorelastic import threads

    made = []
    real = threadpoolctl.ThreadpoolController

    def counted():
        made.append(1)
        return real()

    threads._controller.cache_clear()
    monkeypatch.setattr(threadpoolctl, "ThreadpoolController", counted)
    work = one_blas_thread(lambda: None)
    work()
    work()
    assert len(made) == 1
    monkeypatch.setitem(sys.modules, "_an_import_that_may_bring_a_pool",
                        types.ModuleType("_an_import_that_may_bring_a_pool"))
    work()
    assert len(made) == 2
    threads._controller.cache_clear()
