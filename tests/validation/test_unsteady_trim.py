"""Trims with the Leishman–Beddoes loads (``trim.trim`` with unsteady ``Models``).

Sources: in steady flow the indicial response settles to the quasi-steady value
(Leishman & Nguyen 1990, AIAA J. 28(5); Leishman 2006, Ch. 8), so in hover the unsteady
trim must be the quasi-steady one exactly; in forward flight the load-correction
iteration must reach its fixed point (the correction of the final response is the one
the final trim carried) and shift the controls by a bounded amount (docs/validation.md
records the shifts: about 0.2-0.4 deg at mu = 0.2, 0.3-0.9 deg at mu = 0.35).
"""

from __future__ import annotations

import numpy as np
import pytest

from rotorelastic.config import load_case_data
from rotorelastic.config.vehicle import build_vehicle
from rotorelastic.models import FlightCondition, Models
from rotorelastic.response.unsteady import correction_values, unsteady_option
from rotorelastic.study.advance import stability_rotor
from rotorelastic.trim import PropulsiveTrim, WindTunnelTrim, drag_shaft_tilt, trim

UNSTEADY = Models(aero="unsteady")


@pytest.fixture(scope="module")
def model():
    case = load_case_data({"preset": "model_rotor"})
    rotor = stability_rotor(case)
    return rotor, build_vehicle(case), unsteady_option(rotor)


def test_hover_is_the_quasi_steady_trim(model):
    rotor, _, _ = model
    sol = trim(rotor, FlightCondition(0.0, 0.08), WindTunnelTrim(0.0), UNSTEADY)
    ut = sol.outer
    assert ut.iterations == 1
    # the hover states are steady: LB loads equal the quasi-steady ones (round-off)
    assert np.abs(ut.correction.hub).max() < 1e-12
    np.testing.assert_allclose(sol.variable_history[-1],
                               ut.start.variable_history[-1], atol=1e-10)


@pytest.mark.slow
def test_forward_flight_reaches_the_fixed_point_with_bounded_shifts(model):
    rotor, vehicle, lb = model
    sol = trim(rotor, FlightCondition(0.2, 0.08), PropulsiveTrim(vehicle), UNSTEADY)
    ut = sol.outer
    assert sol.converged and ut.change_history[-1] <= 1e-6
    # fixed point: the correction of the final response is the one the trim carried
    used = np.concatenate([ut.correction.modal(np.arange(lb.grid) * 2 * np.pi / lb.grid)
                           .ravel(), ut.correction.hub])
    own = correction_values(rotor, lb, sol.controls, sol.flight, sol.response.solution)
    assert np.abs(own - used).max() <= 1e-4 * np.abs(own).max()
    shift = np.degrees(sol.variable_history[-1][:3] - ut.start.variable_history[-1][:3])
    assert np.all(np.abs(shift) < 1.0) and np.abs(shift).max() > 0.05  # bounded, not nil
    # the LB thrust deficit at the quasi-steady controls is a few per cent of C_T
    assert 0 < -ut.correction.hub[2] < 0.1 * 0.08 * rotor.solidity


@pytest.mark.slow
def test_full_scale_fig14_high_thrust():
    """Full-scale rotor, negative pitch-lag, mu = 0.35, C_T/sigma = 0.10 (Fig. 14). A trim
    per correction solved the corrected blade equations to convergence and met the
    analytic airfoil's lift jump at alpha = +-90 deg in reversed flow (time-FE Newton
    two-cycles at a residual of 8e-6); the chord steps of ``trim.unsteady`` do not, and
    the trim that settles them converges (measured: 21 corrections, the correction of
    the final response the carried one to 4.3e-6 of its largest value)."""
    case = load_case_data({"preset": "fullscale_rotor",
                           "section": {"layup": "fullscale_negative_pitch_lag"}})
    rotor = stability_rotor(case)
    lb = unsteady_option(rotor)
    tilt = drag_shaft_tilt(0.35, 0.10 * rotor.solidity, case.vehicle.flat_plate_area)
    sol = trim(rotor, FlightCondition(0.35, 0.10), WindTunnelTrim(tilt), UNSTEADY)
    ut = sol.outer
    assert sol.converged and ut.change_history[-1] <= 1e-6
    used = np.concatenate([ut.correction.modal(np.arange(lb.grid) * 2 * np.pi / lb.grid)
                           .ravel(), ut.correction.hub])
    own = correction_values(rotor, lb, sol.controls, sol.flight, sol.response.solution)
    assert np.abs(own - used).max() <= 1e-4 * np.abs(own).max()


@pytest.mark.slow
def test_a_start_at_its_own_trim_reaches_the_same_fixed_point(model):
    """Started at its own quasi-steady trim the first trim takes no Newton step and keeps
    no Jacobian for the chord steps (``trim.unsteady``): a corrected trim forms it first,
    and the iteration reaches the fixed point of the cold start."""
    rotor, vehicle, _ = model
    condition, target = FlightCondition(0.2, 0.08), PropulsiveTrim(vehicle)
    cold = trim(rotor, condition, target, UNSTEADY)
    warm = trim(rotor, condition, target, UNSTEADY,
                initial=cold.outer.start.variable_history[-1])
    assert warm.outer.start.iterations == 0 and warm.outer.start.restart.jacobian is None
    assert warm.converged and warm.outer.iterations > 1
    # each stops within about 1e-6 rad of the fixed point (the iteration's tol)
    np.testing.assert_allclose(warm.variable_history[-1], cold.variable_history[-1],
                               atol=2e-6)
