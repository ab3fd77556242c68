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
