"""How close each numerical assertion comes to its bound.

A test's tolerance is only safe if the quantity's own rounding scatter (a BLAS thread
count, a library version, NumPy's or the compiled kernel path) is small beside the room
left under the bound. With ``ROTORELASTIC_MARGINS=FILE`` in the environment this plugin
records, for every ``numpy.testing.assert_allclose``, every ``pytest.approx`` comparison
and every :func:`within` of the suite, the used fraction of the bound,

    ratio = max |actual - expected| / (atol + rtol |expected|)      (<= 1 passes),

one JSON line per assertion (test id, assertion site, ratio, passed), appended to FILE.
``tests/tolerance_margins.py`` runs tests under several thread counts and kernel paths
and reports, per assertion, the worst ratio and how much it moved between the runs.
Without the variable nothing is wrapped and the assertions are pytest's and NumPy's own.

Assertions written as a plain ``assert abs(x - y) < tol`` are not seen; the report says
how many assertions it saw.
"""

from __future__ import annotations

import json
import os
import sys
from pathlib import Path

import numpy as np
import pytest

ENV = "ROTORELASTIC_MARGINS"


def within(error, bound, what: str = "") -> None:
    """Assert ``error <= bound`` elementwise (both non-negative arrays or scalars), and
    record the used fraction of the bound where margins are being recorded."""
    error = np.asarray(error, float)
    bound = np.asarray(bound, float)
    ok = bool(np.all(error <= bound))
    _record(_ratio(error, bound), ok)
    assert ok, f"{what}: error {error} > allowed {bound}"


def _ratio(error: np.ndarray, bound: np.ndarray) -> float:
    error, bound = np.broadcast_arrays(np.abs(error), np.abs(bound))
    if error.size == 0:
        return 0.0
    with np.errstate(divide="ignore", invalid="ignore"):
        r = np.where(error == 0.0, 0.0, error / bound)
    r = np.where(np.isnan(r), np.inf, r)
    return float(np.max(r))


_OUT: Path | None = None


def _site() -> str:
    """The test file and line of the assertion: the innermost frame in tests/."""
    frame = sys._getframe(1)
    while frame is not None:
        name = frame.f_code.co_filename.replace("\\", "/")
        if "/tests/" in name and not name.endswith("/tests/margins.py"):
            return f"{name.rsplit('/tests/', 1)[1]}:{frame.f_lineno}"
        frame = frame.f_back
    return "?"


def _record(ratio: float, ok: bool) -> None:
    if _OUT is None:
        return
    test = os.environ.get("PYTEST_CURRENT_TEST", "?").rsplit(" (", 1)[0]
    row = {"test": test, "site": _site(), "ratio": ratio, "passed": ok}
    with _OUT.open("a") as f:
        f.write(json.dumps(row) + "\n")


def _recording_assert_allclose(original):
    def assert_allclose(actual, desired, rtol=1e-7, atol=0, equal_nan=True, err_msg="",
                        verbose=True, **kwargs):
        ok = True
        try:
            original(actual, desired, rtol=rtol, atol=atol, equal_nan=equal_nan,
                     err_msg=err_msg, verbose=verbose, **kwargs)
        except AssertionError:
            ok = False
            raise
        finally:
            try:
                a = np.asarray(actual, dtype=complex)
                d = np.asarray(desired, dtype=complex)
                both_nan = np.isnan(a) & np.isnan(d) if equal_nan else False
                err = np.where(both_nan, 0.0, np.abs(a - d))
                _record(_ratio(err, atol + rtol * np.abs(d)), ok)
            except (TypeError, ValueError):
                pass
    return assert_allclose


class _RecordedApprox:
    """``pytest.approx``'s comparison, recording the used fraction of its tolerance."""

    __array_ufunc__ = None  # let NumPy hand ``array == approx`` to __eq__ below
    __array_priority__ = 100

    def __init__(self, inner):
        self._inner = inner

    def __eq__(self, actual):
        ok = self._inner == actual
        try:
            _record(self._ratio(actual), bool(ok))
        except Exception:  # a comparison pytest supports that the ratio cannot read
            pass
        return ok

    def __ne__(self, actual):
        return not self == actual

    __hash__ = None  # type: ignore[assignment]

    def __repr__(self):
        return repr(self._inner)

    def _ratio(self, actual) -> float:
        inner = self._inner
        if hasattr(inner, "tolerance"):  # a scalar
            pairs = [(actual, inner)]
        else:
            pairs = [(a, inner._approx_scalar(e)) for a, e in inner._yield_comparisons(actual)]
        worst = 0.0
        for a, scalar in pairs:
            if scalar.expected == a:
                continue
            tol = scalar.tolerance
            err = abs(a - scalar.expected)
            worst = max(worst, float(err / tol) if tol > 0 else float("inf"))
        return worst


def _recording_approx(original):
    def approx(expected, rel=None, abs=None, nan_ok=False):
        return _RecordedApprox(original(expected, rel=rel, abs=abs, nan_ok=nan_ok))
    return approx


def install() -> None:
    """Wrap the assertions when ``ROTORELASTIC_MARGINS`` names a file (from conftest,
    before the test modules import them)."""
    global _OUT
    path = os.environ.get(ENV)
    if not path:
        return
    _OUT = Path(path)
    np.testing.assert_allclose = _recording_assert_allclose(np.testing.assert_allclose)
    pytest.approx = _recording_approx(pytest.approx)
