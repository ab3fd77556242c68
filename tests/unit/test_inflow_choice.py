"""The steady inflow choice and the tip-loss option: objects, case file, signs, inputs."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from rotorelastic.config import build_rotor_model, load_case_data
from rotorelastic.config.build import steady_inflow
from rotorelastic.errors import InputError
from rotorelastic.inflow import (
    Drees,
    InducedInflow,
    PittPetersSteady,
    SteadyInflow,
    UniformMomentum,
    pitt_peters_steady,
    prandtl_tip_loss,
)
from rotorelastic.models import Models
from rotorelastic.rotor import Flight, RootLoads, hub_loads
from rotorelastic.rotor.model import TipLoss, tip_loss_factor
from rotorelastic.trim.solver import pitt_peters_moments


def test_choices_are_objects_and_the_default_is_drees():
    assert Models().inflow.model() == Drees()
    assert SteadyInflow("drees").model() == Drees()
    assert SteadyInflow("uniform").model() == UniformMomentum()
    assert SteadyInflow("pitt-peters").model() == PittPetersSteady()
    with pytest.raises(ValueError):
        SteadyInflow("free-wake")


@pytest.mark.parametrize("model", [m for m in SteadyInflow if m is not SteadyInflow.PETERS_HE])
def test_every_distribution_is_an_induced_inflow(model):
    """(Peters–He's steady inflow is an iteration of trims, tests/verification/
    test_peters_he_trim.py; its distribution is checked there.)"""
    inflow = model.model().distribution(0.007, 0.2, math.radians(3.0))
    assert isinstance(inflow, InducedInflow)
    flight = Flight(0.2, math.radians(3.0), inflow)
    r, psi = np.array([0.5, 0.9]), np.array([0.3, 2.0])
    lam = inflow.induced * (1 + inflow.k_x * r * np.cos(psi) + inflow.k_y * r * np.sin(psi))
    np.testing.assert_allclose(flight.induced(r, psi), lam, rtol=1e-12)


def test_pitt_peters_distribution_takes_the_moments():
    pp = PittPetersSteady().distribution(0.007, 0.2, 0.05, 0.0004, -0.0002)
    ref = pitt_peters_steady(0.007, 0.0004, -0.0002, 0.2, 0.05)
    assert pp == ref


def _hub_rotor():
    blade = SimpleNamespace(hub_length=0.0, radius=1.0)
    return SimpleNamespace(beam=SimpleNamespace(blade=blade), blades=1, air_density=1.0 / np.pi)


@pytest.mark.parametrize(("psi", "roll", "pitch"), [
    (0.5 * math.pi, -1.0, 0.0),  # lift on the advancing side: advancing side up, C_L < 0
    (1.5 * math.pi, 1.0, 0.0),  # on the retreating side: advancing side down
    (math.pi, 0.0, 1.0),  # over the nose: nose up, C_M > 0
    (0.0, 0.0, -1.0),  # over the tail: nose down
])
def test_hub_moments_map_to_the_pitt_peters_convention(psi, roll, pitch):
    """A unit lift at r = 0.8 on a blade at one azimuth (hub_loads averages over the
    instants given: one here), mapped by pitt_peters_moments, against the definition
    C_L = -(1/pi) int dp r sin psi dA, C_M = -(1/pi) int dp r cos psi dA (disk loading
    positive up; inflow.dynamic)."""
    r = 0.8
    root = RootLoads(np.array([psi]), np.array([[0.0, 0.0, 1.0]]),
                     np.array([[0.0, -r, 0.0]]))  # (r, 0, 0) x (0, 0, 1)
    c_l, c_m = pitt_peters_moments(hub_loads(_hub_rotor(), root, hub_offset=0.0)
                                   .coefficients[3:5])
    assert c_l == pytest.approx(-r * math.sin(psi), abs=1e-15)
    assert c_m == pytest.approx(-r * math.cos(psi), abs=1e-15)
    assert np.sign(round(c_l, 12)) == roll and np.sign(round(c_m, 12)) == pitch


def test_pitt_peters_states_respond_to_the_moments_with_the_convention():
    # a nose-up aerodynamic moment (more lift ahead, psi = 180 deg) means more inflow
    # ahead: lambda_1c r cos psi larger at psi = 180 deg, so lambda_1c falls
    base = pitt_peters_steady(0.007, 0.0, 0.0, 0.0)
    up = pitt_peters_steady(0.007, 0.0, 0.0005, 0.0)
    assert up.longitudinal < base.longitudinal
    # advancing side down (more lift on the retreating side, psi = 270 deg): lambda_1s < 0
    assert pitt_peters_steady(0.007, 0.0005, 0.0, 0.0).lateral < 0.0


def test_case_file_choices():
    case = load_case_data({"preset": "model_rotor"})
    assert steady_inflow(case) is SteadyInflow.DREES
    assert case.rotor.tip_loss == "none"
    case = load_case_data({"preset": "model_rotor",
                           "flight": {"ct_sigma": 0.08, "inflow": "pitt-peters"}})
    assert steady_inflow(case) is SteadyInflow.PITT_PETERS


@pytest.mark.parametrize(("data", "field"), [
    ({"flight": {"ct_sigma": 0.08, "inflow": "vortex"}}, "flight.inflow"),
    ({"rotor": {"tip_loss": "goldstein"}}, "rotor.tip_loss"),
])
def test_unknown_models_are_input_errors(data, field):
    with pytest.raises(InputError) as err:
        load_case_data({"preset": "model_rotor", **data})
    assert field in str(err.value)


@pytest.fixture(scope="module")
def rotors():
    plain = load_case_data({"preset": "model_rotor"})
    lossy = load_case_data({"preset": "model_rotor", "rotor": {"tip_loss": "prandtl"}})
    return build_rotor_model(plain, n_modes=4), build_rotor_model(lossy, n_modes=4)


def test_case_file_tip_loss_reaches_the_rotor(rotors):
    plain, lossy = rotors
    assert plain.tip_loss is TipLoss.NONE and lossy.tip_loss is TipLoss.PRANDTL


def test_tip_loss_factor_is_prandtl_at_the_mean_inflow_angle(rotors):
    _, rotor = rotors
    inflow = Drees().distribution(0.007, 0.2, math.radians(4.0))
    f = tip_loss_factor(rotor, Flight(0.2, math.radians(4.0), inflow))
    lam = inflow.freestream + inflow.induced
    r = rotor.stations
    np.testing.assert_array_equal(f, prandtl_tip_loss(r, lam / r, rotor.blades, small_angle=True))
    assert np.all(np.diff(f.ravel()) <= 0.0) and f.ravel()[0] == 1.0
    # the outermost point by hand: f = (N/2)(1 - r)/(r phi) = (N/2)(1 - r)/lambda
    tip = r.ravel()[-1]
    by_hand = 2.0 / math.pi * math.acos(math.exp(-0.5 * rotor.blades * (1.0 - tip) / lam))
    assert f.ravel()[-1] == pytest.approx(by_hand, rel=1e-12)
    # no inflow, or an inflow up through the disk: no loss (the phi -> 0+ limit)
    np.testing.assert_array_equal(tip_loss_factor(rotor, Flight(0.2, 0.0, None)), 1.0)
    up = Drees().distribution(0.007, 0.3, math.radians(-10.0))
    assert up.freestream + up.induced < 0.0
    np.testing.assert_array_equal(tip_loss_factor(rotor, Flight(0.3, math.radians(-10.0), up)),
                                  1.0)


def test_the_cli_option_reaches_the_trim(tmp_path, capsys):
    import json

    from rotorelastic.cli import main

    case = tmp_path / "case.yaml"
    case.write_text("preset: model_rotor\nflight: {ct_sigma: 0.08, inflow: pitt-peters}\n")
    assert main(["trim", str(case), "--mu", "0.2", "--inflow", "uniform", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["inflow"]["k_x"] == 0.0 and doc["inflow"]["k_y"] == 0.0
    # without the option, the case's choice: Pitt–Peters, whose lateral gradient comes from
    # the roll moment, not Drees's -2 mu
    assert main(["trim", str(case), "--mu", "0.2", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["inflow"]["k_x"] > 1.0 and abs(doc["inflow"]["k_y"]) < 0.1
