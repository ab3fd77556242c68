"""Speed of the compiled kernels beside their NumPy paths (pytest-benchmark; ``make bench``
pins one BLAS thread): the beam residual density and the rotor's quasi-steady aerodynamic
loads.

The residual density: 72 azimuths x 24 Gauss points = 1728 points, random fields (the cost
does not depend on the values), the shapes of one periodic-response residual of the model
rotor. The aerodynamic loads: the model rotor's 36 Gauss points at the 36 Gauss instants of
the time elements.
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


@pytest.fixture(scope="module")
def rotor_state():
    """The model rotor's blade at the 36 Gauss instants of a periodic response (mu = 0.35,
    Drees inflow, a pitched and deflected blade): 1296 Gauss points of aerodynamics."""
    from rotorelastic.config import load_case_data
    from rotorelastic.inflow.drees import Drees
    from rotorelastic.rotor import Controls, Flight, expand
    from rotorelastic.study.advance import stability_rotor

    rotor = stability_rotor(load_case_data({"preset": "model_rotor"}))
    rng = np.random.default_rng(1)
    psi = np.linspace(0.0, 2 * np.pi, 36, endpoint=False)
    r, rd = (0.01 * rng.normal(size=(36, rotor.n_modes)) for _ in range(2))
    controls = Controls(0.18, 0.06, -0.14)
    flight = Flight(0.35, 0.07, Drees().distribution(0.08 * rotor.solidity, 0.35, 0.07))
    return rotor, controls, flight, expand(rotor, controls, psi, r, rd)


@pytest.mark.parametrize("path", ["numpy", "compiled"])
def test_rotor_aero_loads(benchmark, rotor_state, path, monkeypatch):
    """The quasi-steady loads of the rotor (kinematics, section loads, field loads) at 36
    instants, through the NumPy path and through the compiled point loops."""
    from rotorelastic.rotor import _aero_kernel, aero_loads

    rotor, controls, flight, state = rotor_state
    if path == "numpy":
        monkeypatch.setitem(_aero_kernel._COMPILED, "loops", None)
    elif _aero_kernel.compiled(10**6) is None:
        pytest.skip("Numba is not installed (or ROTORELASTIC_NUMBA=0)")
    out = benchmark(aero_loads, rotor, controls, flight, state)
    assert np.all(np.isfinite(out.field_loads))
