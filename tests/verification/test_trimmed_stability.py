"""Stability about the propulsively trimmed equilibrium (``stability.analyse`` of a
``trim.trim`` solution).

Checks against independent routes to the same equilibrium: the trimmed response must be
the periodic solution of the blade equations at the trimmed controls and flight condition,
so a response recomputed from rest there (``periodic_equilibrium``, another Newton
iteration) gives the same modes, in hover (the propulsive trim's limit: thrust trim, zero
hub moments, zero tilt) and in forward flight.
"""

from __future__ import annotations

import numpy as np
import pytest

from rotorelastic.config import load_case_data
from rotorelastic.config.vehicle import build_vehicle
from rotorelastic.models import FlightCondition, Models
from rotorelastic.response.equilibrium import periodic_equilibrium
from rotorelastic.stability import analyse
from rotorelastic.stability.analysis import floquet_stability
from rotorelastic.stability.linearize import linearize
from rotorelastic.study.advance import stability_rotor
from rotorelastic.trim import PropulsiveTrim, TrimKind, trim


@pytest.fixture(scope="module")
def model():
    case = load_case_data({"preset": "model_rotor"})
    return stability_rotor(case), build_vehicle(case), case.flight.ct_sigma


def test_hover_trim_is_the_periodic_response_at_its_controls(model):
    rotor, vehicle, cts = model
    ours = analyse(rotor, trim(rotor, FlightCondition(0.0, cts), PropulsiveTrim(vehicle)))
    tr = ours.trim
    assert tr.kind is TrimKind.WIND_TUNNEL and tr.shaft_tilt == 0.0
    h = tr.hub.coefficients
    weight = cts * rotor.solidity
    assert abs(h[2] - weight) <= 1e-7 * weight and np.abs(h[3:5]).max() <= 1e-7 * weight
    ref = analyse(rotor, periodic_equilibrium(rotor, tr.controls, tr.flight), Models()).result
    # the same equilibrium to the time-FE tolerance (1e-9 relative)
    assert abs(ours.lag_damping - ref.lag_damping) < 1e-6
    assert abs(ours.lag_damping - 0.0360) < 5e-4  # docs/validation.md hover value


@pytest.mark.slow
def test_forward_flight_modes_are_those_of_the_trimmed_response(model):
    rotor, vehicle, cts = model
    point = analyse(rotor, trim(rotor, FlightCondition(0.3, cts), PropulsiveTrim(vehicle)))
    tr = point.trim
    assert tr.kind is TrimKind.PROPULSIVE and tr.converged
    assert np.abs(tr.residual).max() <= 1e-7  # six vehicle equations + inflow thrust
    eq = periodic_equilibrium(rotor, tr.controls, tr.flight)  # from rest, fixed controls
    again = floquet_stability(linearize(rotor, eq.controls, eq.flight, eq.response, samples=72))
    assert abs(again.lag_damping - point.lag_damping) < 1e-6
    assert abs(again.lag_frequency - point.lag_frequency) < 1e-6
    # and the recomputed response is the trimmed one (time-FE tolerances 1e-9 and 1e-10)
    nodal = tr.response.solution.nodal
    np.testing.assert_allclose(eq.response.nodal, nodal, atol=1e-6 * np.abs(nodal).max())
