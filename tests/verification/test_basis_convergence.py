"""Convergence of the modal basis: the default basis against one three times larger.

Every analysis takes the default basis (``modes.basis.DEFAULT_BASIS``: 3 flap, 2 lag,
2 torsion and the lowest remaining mode, eight coordinates). The criterion: the trimmed
lag 1 damping and collective within 1 % of those with the 24 lowest rotating modes (which
are within 0.01 % of 36 on all three rotors), in hover and at mu = 0.35, C_T/sigma = 0.08,
on the model rotor, the full-scale preset and a spanwise blade (examples/spanwise_blade,
shear-rigid: its table gives no shear rigidities; hover only, it has no vehicle).

Measured (lag 1 damping, collective; relative to 24 modes): model rotor -0.22 %, -0.05 %
(hover) and -0.79 %, -0.12 % (mu = 0.35); full-scale -0.998 %, -0.04 % (at the bound;
-1.006 % against 36 modes) and -1.60 %, -0.11 %; spanwise -0.43 %, -0.04 %. The collective
meets the criterion everywhere, the lag damping misses it on the full-scale rotor. The 12
lowest modes meet it everywhere (at most +0.75 %, full-scale at mu = 0.35), and so do 16
(0.14 %): the candidate default, left for a deliberate change of every pinned result.
"""

from __future__ import annotations

import numpy as np
import pytest

from rotorelastic.config import build_rotor_model, load_case, load_case_data
from rotorelastic.config.vehicle import build_vehicle
from rotorelastic.models import FlightCondition
from rotorelastic.section import ShearModel
from rotorelastic.stability import analyse
from rotorelastic.trim import PropulsiveTrim, trim

REFERENCE_MODES = 24  # three times the default basis
CT_SIGMA = 0.08


def _case(name):
    if name == "spanwise":
        return load_case("examples/spanwise_blade.yaml"), ShearModel.NONE
    case = load_case_data({"preset": name})
    return case, ShearModel(case.shear)


def _point(name, mu, n_modes):
    case, shear = _case(name)
    rotor = build_rotor_model(case, shear, n_modes=n_modes)
    vehicle = build_vehicle(case) if case.vehicle is not None else None
    pt = analyse(rotor, trim(rotor, FlightCondition(mu, CT_SIGMA), PropulsiveTrim(vehicle)))
    r = pt.result
    return r.damping[r.index("lag 1")], pt.equilibrium.controls.collective


POINTS = [("model_rotor", 0.0), ("model_rotor", 0.35), ("fullscale_rotor", 0.0),
          ("fullscale_rotor", 0.35), ("spanwise", 0.0)]
MISSES = {  # (rotor, mu) -> (lag 1 damping off the 24-mode value, strict)
    ("fullscale_rotor", 0.0): ("-0.998 % off, at the bound (-1.006 % against 36 modes)",
                               False),
    ("fullscale_rotor", 0.35): ("-1.60 % off", True),
}


def _marks(name, mu):
    if (name, mu) not in MISSES:
        return ()
    off, strict = MISSES[name, mu]
    return pytest.mark.xfail(strict=strict, reason=(
        f"the default basis' lag 1 damping is {off} on the full-scale rotor (collective "
        "-0.04 to -0.11 %); the 12 lowest modes are within 0.75 %"))


@pytest.mark.slow
@pytest.mark.parametrize("name, mu", [pytest.param(n, m, marks=_marks(n, m)) for n, m in POINTS],
                         ids=lambda v: str(v))
def test_default_basis_within_one_percent_of_a_three_times_larger_one(name, mu):
    lag, collective = _point(name, mu, None)
    lag_ref, collective_ref = _point(name, mu, REFERENCE_MODES)
    assert collective == pytest.approx(collective_ref, rel=0.01)
    assert lag == pytest.approx(lag_ref, rel=0.01)


@pytest.mark.slow
@pytest.mark.parametrize("name, mu", POINTS, ids=lambda v: str(v))
def test_twelve_modes_meet_the_criterion(name, mu):
    """The candidate default: the 12 lowest rotating modes (measured at most 0.75 % off in
    lag damping, 0.08 % in collective)."""
    lag, collective = _point(name, mu, 12)
    lag_ref, collective_ref = _point(name, mu, REFERENCE_MODES)
    assert collective == pytest.approx(collective_ref, rel=0.01)
    assert lag == pytest.approx(lag_ref, rel=0.01)
    assert np.isfinite(lag)
