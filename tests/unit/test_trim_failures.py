"""Failure paths of the trim: clear errors with the residual history and last iterate."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from rotorelastic.config import build_blade, load_case_data
from rotorelastic.config.vehicle import build_vehicle
from rotorelastic.errors import InputError, SolutionError
from rotorelastic.models import FlightCondition
from rotorelastic.rotor import build_rotor
from rotorelastic.trim import (
    PropulsiveTrim,
    TrimError,
    TrimFailure,
    TrimSettings,
    WindTunnelTrim,
    trim,
)


@pytest.fixture(scope="module")
def rotor():
    case = load_case_data({"preset": "model_rotor"})
    return build_rotor(build_blade(case), blades=4, chord=case.rotor.chord, lock_number=6.5,
                       tip_mach=0.27, reference_pitch=math.radians(8))


@pytest.mark.parametrize("mu", [-0.1, 0.55, float("nan")])
def test_advance_ratio_out_of_range(rotor, mu):
    with pytest.raises(InputError, match="advance_ratio"):
        trim(rotor, FlightCondition(mu, 0.07), WindTunnelTrim())


def test_thrust_beyond_reach_is_reported_as_stall(rotor):
    """C_T / sigma = 0.29 needs a collective beyond 25 deg at the tip Mach of the model."""
    with pytest.raises(TrimError) as info:
        trim(rotor, FlightCondition(0.0, 0.29), WindTunnelTrim(),
             settings=TrimSettings(max_step=math.radians(8)))
    err = info.value
    assert err.reason is TrimFailure.STALL
    assert isinstance(err, SolutionError)
    assert len(err.history) >= 1 and all(np.isfinite(err.history))
    assert set(err.last) == {"collective", "cosine", "sine"}
    assert "unreachable" in str(err) and "residual history" in str(err)


def test_iteration_limit_reports_history_and_last_iterate(rotor):
    with pytest.raises(TrimError) as info:
        trim(rotor, FlightCondition(0.2, 0.07), WindTunnelTrim(),
             settings=TrimSettings(max_iterations=1))
    err = info.value
    assert err.reason is TrimFailure.NOT_CONVERGED
    assert len(err.history) == 2 and err.history[-1] > 1e-7
    assert all(np.isfinite(list(err.last.values())))


def test_controls_without_effect_give_a_singular_jacobian(rotor):
    """A tail rotor of blades with a lift slope of 1e-12 per rad gives no thrust:
    the tail-rotor collective has no effect and the yaw equation cannot be met."""
    veh = build_vehicle(load_case_data({"preset": "model_rotor"}))
    dead = dataclasses.replace(veh, tail_rotor_lift_slope=1e-12)
    with pytest.raises(TrimError) as info:
        trim(rotor, FlightCondition(0.2, 0.07), PropulsiveTrim(dead))
    assert info.value.reason is TrimFailure.SINGULAR
    assert len(info.value.history) == 1
