"""Speed of the beam residual density: the compiled kernel beside the NumPy path
(pytest-benchmark; ``make bench`` pins one BLAS thread).

72 azimuths x 24 Gauss points = 1728 points, random fields (the cost does not depend on
the values), the shapes of one periodic-response residual of the model rotor.
"""

from __future__ import annotations

import numpy as np
import pytest

from rotorelastic.beam import _generated, kernels


@pytest.fixture(scope="module")
def args():
    rng = np.random.default_rng(0)
    return [rng.normal(size=(1728, n)) for n in (14, 14, 14, 21, 6, 5)]


def test_residual_density_numpy(benchmark, args):
    benchmark(_generated.residual_density, *args)


def test_residual_density_compiled(benchmark, args):
    if kernels.compiled_residual() is None:
        pytest.skip("Numba is not installed (or ROTORELASTIC_NUMBA=0)")
    out = benchmark(kernels.residual_density, *args)
    np.testing.assert_allclose(out, _generated.residual_density(*args), rtol=1e-13,
                               atol=1e-13 * np.abs(out).max())
