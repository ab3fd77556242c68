"""One trimmed forward-flight point: Table 1 helicopter, mu = 0.2, C_T/sigma = 0.07,
6 modes, 6 time elements of 4th order (``pytest benchmarks/bench_trim.py``)."""

from __future__ import annotations

import math

import pytest

from rotorelastic.config import build_blade, load_case_data
from rotorelastic.config.vehicle import build_vehicle
from rotorelastic.models import FlightCondition
from rotorelastic.rotor import build_rotor
from rotorelastic.trim import PropulsiveTrim, trim


@pytest.fixture(scope="module")
def setup():
    case = load_case_data({"preset": "model_rotor"})
    rotor = build_rotor(build_blade(case), blades=4, chord=case.rotor.chord, lock_number=6.5,
                        tip_mach=0.27, reference_pitch=math.radians(8))
    return rotor, PropulsiveTrim(build_vehicle(case))


def test_propulsive_trim_point(benchmark, setup):
    rotor, target = setup
    sol = benchmark.pedantic(trim, args=(rotor, FlightCondition(0.2, 0.07), target), rounds=3,
                             warmup_rounds=1)
    assert sol.converged
