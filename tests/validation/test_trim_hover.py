"""Hover trim of the model rotor (the seed's Table 1) against momentum theory.

Sources: Glauert momentum theory, hover induced inflow lambda = sqrt(C_T / 2) and ideal
induced power C_Pi = kappa C_T^(3/2) / sqrt(2) with kappa = 1 for uniform inflow
(Leishman, Principles of Helicopter Aerodynamics, 2nd ed., 2006, Secs. 2.3 and 3.3;
Johnson, Helicopter Theory, Sec. 2.4). In hover the Drees distribution is uniform
(k_x = k_y = 0), so kappa = 1 for the inflow this model uses.

The comparison: a zero-drag airfoil (c_d = 0, so profile power vanishes), wind-tunnel
trim at zero shaft tilt to C_T / sigma = 0.08, shaft power C_P = -C_Mz from the force
summation of the elastic blade, against C_T^(3/2) / sqrt(2) with the rotor's own C_T.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from rotorelastic.aero import AnalyticAirfoil, QuasiSteady
from rotorelastic.config import build_blade, load_case_data
from rotorelastic.models import FlightCondition, Models
from rotorelastic.rotor import aero_loads, build_rotor
from rotorelastic.trim import TrimSettings, WindTunnelTrim, trim


@pytest.fixture(scope="module")
def hover():
    case = load_case_data({"preset": "model_rotor"})
    aero = QuasiSteady(AnalyticAirfoil(lift_slope_incompressible=5.73, cd0=0.0))
    rotor = build_rotor(build_blade(case), blades=4, chord=case.rotor.chord, lock_number=6.5,
                        tip_mach=0.27, reference_pitch=math.radians(8), aero=aero)
    return trim(rotor, FlightCondition(0.0, 0.08), WindTunnelTrim(), Models(), TrimSettings())


def test_thrust_reaches_the_target_and_cyclics_vanish(hover):
    rotor = hover.response.rotor
    assert hover.converged
    assert hover.hub.coefficients[2] / rotor.solidity == pytest.approx(0.08, rel=1e-6)
    # axisymmetric hover: no cyclic pitch is needed (to the trim tolerance)
    assert abs(hover.controls.cosine) < 1e-7 and abs(hover.controls.sine) < 1e-7


def test_inflow_is_the_momentum_value_for_the_rotors_thrust(hover):
    ct = hover.hub.coefficients[2]
    assert hover.inflow.induced == pytest.approx(math.sqrt(ct / 2), rel=1e-6)


def test_integrated_blade_lift_equals_the_hub_thrust(hover):
    rotor = hover.response.rotor
    psi = np.linspace(0, 2 * np.pi, 8, endpoint=False)
    loads = aero_loads(rotor, hover.controls, hover.flight, hover.response.state(psi))
    lift = np.sum(loads.section.force_rotating[..., 2] * rotor.beam.weights, axis=(1, 2))
    thrust = rotor.blades * np.mean(lift) / (rotor.air_density * np.pi)
    assert thrust == pytest.approx(hover.hub.coefficients[2], rel=1e-6)


def test_induced_power_is_ideal_for_uniform_inflow(hover):
    ct = hover.hub.coefficients[2]
    # 1 %: small-angle (phi = lambda / r) and coning (cos beta) terms are of order 0.1 %
    assert hover.power == pytest.approx(ct**1.5 / math.sqrt(2), rel=0.01)
