"""Zero thrust (flat pitch, C_T/sigma = 0): a standard measured hover point, trimmed as in
a wind tunnel; refused, before any point, where a propulsive trim would need it."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from rotorelastic.cli import main
from rotorelastic.config import load_case_data
from rotorelastic.config.vehicle import build_vehicle
from rotorelastic.errors import InputError
from rotorelastic.models import FlightCondition
from rotorelastic.section import ShearModel
from rotorelastic.stability import analyse
from rotorelastic.study.advance import stability_rotor
from rotorelastic.trim import PropulsiveTrim, WindTunnelTrim
from rotorelastic.trim import trim as trim_rotor

CASE = "examples/baseline.yaml"


@pytest.fixture(scope="module")
def rotor():
    case = load_case_data({"preset": "model_rotor"})
    return case, stability_rotor(case, ShearModel(case.shear))


def test_hover_trim_to_zero_thrust(rotor):
    """The trim reaches zero thrust with the pitch where the lift integrates to zero.

    Exact for a rigid blade in zero inflow with linear twist from the rotation axis:
    int_0^1 (theta_75 + theta_tw (r - 0.75)) r^2 dr = theta_75 / 3, so theta_75 = 0; the
    hub cut-out (0.015 R) and the elastic twist move it by hundredths of a degree."""
    _, model = rotor
    sol = trim_rotor(model, FlightCondition(0.0, 0.0), WindTunnelTrim())
    assert sol.converged
    ct = sol.hub.coefficients[2]
    assert abs(ct) < 1e-8 * model.solidity
    assert abs(math.degrees(sol.controls.collective)) < 0.1


def test_zero_thrust_lag_damping_is_the_limit_of_the_square_root_law(rotor):
    """Near zero thrust the lag damping changes with the induced inflow, which goes as
    sqrt(C_T) (momentum theory, lambda = sqrt(C_T / 2) in hover): from the zero-thrust
    point, the change at C_T/sigma = 2e-4 is sqrt(2) times that at 1e-4. Measured 1.445
    (the terms linear in C_T add 2 %); the zero point is no special case."""
    case, model = rotor
    vehicle = build_vehicle(case)
    lag = [analyse(model, trim_rotor(model, FlightCondition(0.0, ct),
                                     PropulsiveTrim(vehicle))).result
           for ct in (0.0, 1e-4, 2e-4)]
    d = np.array([r.damping[r.index("lag 1")] for r in lag])
    assert np.all(np.isfinite(d))
    assert (d[2] - d[0]) / (d[1] - d[0]) == pytest.approx(math.sqrt(2.0), rel=0.05)


def test_propulsive_trim_refuses_zero_thrust(rotor):
    _, model = rotor
    with pytest.raises(InputError, match="wind-tunnel"):
        trim_rotor(model, FlightCondition(0.2, 0.0), PropulsiveTrim(build_vehicle(rotor[0])))


def test_cli_hover_range_from_zero(capsys):
    assert main(["stability", CASE, "--mu", "0", "--ct-sigma", "0:0.02:0.02", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)["rows"]
    assert [r["ct_sigma"] for r in rows] == [0.0, 0.02]
    assert rows[1]["lag_damping_per_rev"] > rows[0]["lag_damping_per_rev"]


def test_cli_refuses_zero_thrust_in_propulsive_forward_flight(capsys):
    assert main(["stability", CASE, "--mu", "0:0.2:0.1", "--ct-sigma", "0"]) == 2
    err = capsys.readouterr().err
    assert "--ct-sigma" in err and "wind-tunnel" in err


def test_a_small_negative_damping_is_marked_as_within_structural_damping(capsys):
    """The model rotor at zero thrust in hover, without structural damping: lag 1 at
    -1.1e-5 /rev (zeta = -0.0015 %), marked as smaller than typical structural damping,
    with a note that the case has none."""
    assert main(["stability", CASE, "--mu", "0", "--ct-sigma", "0"]) == 0
    out = " ".join(capsys.readouterr().out.split())
    assert "UNSTABLE" in out and "lag 1 (zeta = -0.0015" in out
    assert "within structural damping" in out and "no structural damping" in out
