"""Speed of one unsteady stability point (pytest-benchmark).

Run with ``pytest benchmarks/bench_stability_unsteady.py --benchmark-only``. Model rotor
(Table 1, baseline, kim shear, 6 elements), 8 modes, mu = 0.3 at fixed controls, as
``bench_stability.py``; Leishman–Beddoes circulatory states at two stations per element
(36 states, a 52-state Floquet system), starting from the quasi-steady equilibrium.
"""

from __future__ import annotations

import numpy as np
import pytest

from rotorelastic.config import build_blade, load_case_data
from rotorelastic.inflow.drees import Drees
from rotorelastic.response.equilibrium import periodic_equilibrium
from rotorelastic.response.unsteady import unsteady_equilibrium, unsteady_option
from rotorelastic.rotor import Controls, Flight, build_rotor
from rotorelastic.stability.analysis import floquet_stability
from rotorelastic.stability.linearize import select_modes
from rotorelastic.stability.unsteady import linearize_unsteady


@pytest.fixture(scope="module")
def point():
    case = load_case_data({"preset": "model_rotor"})
    blade = build_blade(case)
    kw = dict(blades=4, chord=case.rotor.chord, lock_number=6.5, tip_mach=0.27,
              reference_pitch=np.deg2rad(8), n_modes=8)
    rotor = build_rotor(blade, mode_selection=select_modes(build_rotor(blade, **kw).modes.kinds),
                        **kw)
    controls = Controls(np.deg2rad(8), np.deg2rad(1), np.deg2rad(-3))
    alpha = np.deg2rad(3)
    flight = Flight(0.3, alpha, Drees().distribution(0.08 * rotor.solidity, 0.3, alpha))
    eq = periodic_equilibrium(rotor, controls, flight)
    return rotor, controls, flight, eq, unsteady_option(rotor)


def test_unsteady_point(benchmark, point):
    rotor, controls, flight, eq, aero = point

    def run():
        ueq = unsteady_equilibrium(rotor, aero, controls, flight, quasi_steady=eq)
        return floquet_stability(linearize_unsteady(rotor, aero, ueq)).lag_damping

    assert benchmark.pedantic(run, rounds=3) > 0


def test_unsteady_response(benchmark, point):
    rotor, controls, flight, eq, aero = point
    benchmark.pedantic(lambda: unsteady_equilibrium(rotor, aero, controls, flight,
                                                    quasi_steady=eq), rounds=3)


def test_unsteady_linearization(benchmark, point):
    rotor, controls, flight, eq, aero = point
    ueq = unsteady_equilibrium(rotor, aero, controls, flight, quasi_steady=eq)
    benchmark.pedantic(lambda: linearize_unsteady(rotor, aero, ueq), rounds=3)
