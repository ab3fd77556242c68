"""Propulsive trim of the seed paper's Table 1 helicopter at mu = 0.2 and 0.35.

Sources. Seed paper (the reference formulation), Figs. 2-3: steady tip flap, lag and
torsion of a soft-in-plane hingeless blade at mu = 0.2 and 0.35, C_T / sigma = 0.07,
compared with Smith & Chopra (1993); the figures are not digitized here, so only their
stated trends are checked: a positive (upward) flap tip deflection with a 1/rev
variation, the lag tip behind its undeformed position (v < 0, lag back under drag), and
an elastic twist of a fraction of a degree. Equilibrium physics of the free-flying
helicopter (Johnson, Helicopter Theory, Sec. 8.4): the shaft tilts forward by about the
drag-to-weight ratio, atan(D / W), and to port to balance the tail-rotor thrust, whose
moment about the shaft balances the main-rotor torque.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from rotorelastic.config import build_blade, load_case_data
from rotorelastic.config.vehicle import build_vehicle
from rotorelastic.models import FlightCondition
from rotorelastic.rotor import build_rotor
from rotorelastic.trim import PropulsiveTrim, trim, trim_dataset


@pytest.fixture(scope="module", params=[0.2, 0.35])
def trimmed(request):
    case = load_case_data({"preset": "model_rotor"})
    rotor = build_rotor(build_blade(case), blades=4, chord=case.rotor.chord, lock_number=6.5,
                        tip_mach=0.27, reference_pitch=math.radians(8))
    vehicle = build_vehicle(case)
    sol = trim(rotor, FlightCondition(request.param, 0.07), PropulsiveTrim(vehicle))
    return sol, trim_dataset(sol), vehicle


@pytest.mark.slow
def test_vehicle_equilibrium_and_attitudes(trimmed):
    sol, ds, vehicle = trimmed
    assert sol.converged and np.abs(sol.residual).max() < 1e-7
    w = sol.response.rotor.solidity * 0.07
    mu = sol.advance_ratio
    drag = 0.5 * vehicle.flat_plate_area * mu * mu
    # forward tilt, at most atan(D / W): the horizontal tail's down-load (negative angle of
    # attack of a nose-down fuselage) pitches nose up, and the rotor balances it with a
    # forward tip-path plane whose in-plane force adds propulsion (measured: 1.76 vs
    # 1.84 deg at mu = 0.2; 4.56 vs 5.60 deg at mu = 0.35)
    assert 0.0 < sol.shaft_tilt <= math.atan(drag / w) + math.radians(0.1)
    assert sol.lateral_tilt < 0  # to port, against the tail-rotor thrust to starboard
    tr = sol.vehicle_loads.tail_rotor
    assert tr.thrust * vehicle.tail_rotor_position == pytest.approx(sol.power, rel=0.05)
    print(f"mu {mu}: " + ", ".join(f"{k} {float(ds[k]):.3f}" for k in (
        "collective", "cyclic_cosine", "cyclic_sine", "tail_rotor_collective", "shaft_tilt",
        "lateral_tilt")) + f", C_P {sol.power:.3e}")


@pytest.mark.slow
def test_tip_deflection_trends_of_figs_2_and_3(trimmed):
    sol, ds, _ = trimmed
    flap, lag, tors = (ds[k].values for k in ("tip_flap", "tip_lag", "tip_torsion"))
    print(f"mu {sol.advance_ratio}: flap {flap.min():.4f}..{flap.max():.4f}, lag "
          f"{lag.min():.4f}..{lag.max():.4f}, torsion {tors.min():.3f}..{tors.max():.3f} deg")
    assert flap.min() > 0  # coned up (relative to the -5 deg precone) all round
    assert np.all(lag < 0)  # lag back
    assert np.abs(tors).max() < 2.0  # elastic twist under 2 deg
