"""The trim with the steady Peters–He inflow of its own lift (``trim.finite_state``).

Exact properties:

* Steady states of a pure thrust load (tau_1^0 = (sqrt 3 / 2) C_T, everything else zero)
  in hover: lambda_0 = sqrt(3) alpha_1^0 with alpha_1^0 = Gamma_11^00 tau / (2 V_T),
  Gamma_11^00 = 9/16 in the normalized shapes and V_T = lambda_0, so
  lambda_0 = (3/4) sqrt(C_T) (Pitt–Peters/Glauert: sqrt(C_T / 2); the two models' constants
  differ, docs/validation.md).
* At the iteration's fixed point the inflow is that of the trim's own loads: the
  generalized loads of the final trim give back its states (to the iteration tolerance),
  and the hover trim meets its thrust target.
* The distribution the rotor reads has the disk mean and first moments of its states.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from rotorelastic.config import load_case_data
from rotorelastic.config.vehicle import build_vehicle
from rotorelastic.errors import InputError
from rotorelastic.inflow import InducedInflow, SteadyInflow
from rotorelastic.inflow.dynamic import (
    PetersHeDistribution,
    disk_mean,
    peters_he_states,
    peters_he_steady_state,
)
from rotorelastic.study.advance import stability_rotor
from rotorelastic.trim.finite_state import generalized_loads, peters_he_trim
from rotorelastic.trim.solver import PropulsiveTarget, WindTunnelTarget


@pytest.mark.parametrize("ct", [0.002, 0.006, 0.01])
def test_pure_thrust_in_hover_has_the_closed_form_mean(ct):
    states = peters_he_states(1)
    tc = np.zeros(len(states.cosine))
    tc[0] = math.sqrt(3) / 2 * ct
    inflow = peters_he_steady_state(states, tc, np.zeros(len(states.sine)), 0.0)
    assert disk_mean(inflow) == pytest.approx(0.75 * math.sqrt(ct), rel=1e-12)
    dist = PetersHeDistribution(inflow, 0.0)
    assert isinstance(dist, InducedInflow)
    assert dist.k_x == pytest.approx(0.0, abs=1e-14)
    np.testing.assert_allclose(dist.induced_at(np.array([0.2, 0.7]), np.array([0.0, 1.0])),
                               math.sqrt(3) * inflow.cosine[0], rtol=1e-14)


def test_the_steady_choice_is_not_a_distribution():
    with pytest.raises(InputError, match="peters-he"):
        SteadyInflow("peters-he").model()


@pytest.fixture(scope="module")
def model():
    case = load_case_data({"preset": "model_rotor"})
    return stability_rotor(case), build_vehicle(case)


@pytest.mark.slow
@pytest.mark.parametrize("mu", [0.0, 0.2])
def test_fixed_point_is_the_inflow_of_its_own_loads(model, mu):
    rotor, vehicle = model
    target = WindTunnelTarget(0.08, 0.0) if mu == 0.0 else PropulsiveTarget(vehicle, 0.08)
    sol = peters_he_trim(rotor, mu, target, harmonics=4, tol=1e-9)
    ft = sol.outer
    assert sol.converged
    states = ft.inflow.states
    tc, ts = generalized_loads(rotor, sol, states)
    again = peters_he_steady_state(states, tc, ts, sol.flight.advance_ratio,
                                   sol.flight.shaft_tilt)
    scale = abs(float(ft.inflow.cosine[0]))
    np.testing.assert_allclose(again.cosine, ft.inflow.cosine, atol=1e-7 * scale)
    np.testing.assert_allclose(again.sine, ft.inflow.sine, atol=1e-7 * scale)
    # the change history falls to the tolerance
    assert ft.change_history[-1] <= 1e-9 * scale
    if mu == 0.0:  # the thrust target; axisymmetric: no harmonic states
        assert sol.hub.coefficients[2] == pytest.approx(0.08 * rotor.solidity, rel=1e-6)
        assert np.abs(ft.inflow.sine).max() < 1e-9 * scale
        lam = sol.flight.inflow.induced
        assert lam == pytest.approx(math.sqrt(0.08 * rotor.solidity / 2), rel=0.05)
