"""Speed of one stability point: periodic response + linearization + Floquet (pytest-benchmark).

Run with ``pytest benchmarks/bench_stability.py --benchmark-only``. Model rotor (the seed's
Table 1, baseline layup, kim shear, 6 elements), quasi-steady aerodynamics, 8 modes,
mu = 0.3 at fixed controls (a trim multiplies the response part by its iterations).
"""

from __future__ import annotations

import numpy as np
import pytest

from rotorelastic.config import build_blade, load_case_data
from rotorelastic.inflow.drees import Drees
from rotorelastic.response.equilibrium import periodic_equilibrium
from rotorelastic.rotor import Controls, Flight, build_rotor, modal_jacobian
from rotorelastic.stability.analysis import floquet_stability
from rotorelastic.stability.linearize import Linearization, linearize, select_modes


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
    return rotor, controls, flight


def test_stability_point_quasi_steady(benchmark, point):
    rotor, controls, flight = point

    def run():
        eq = periodic_equilibrium(rotor, controls, flight)
        system = linearize(rotor, controls, flight, eq.response, samples=72)
        return floquet_stability(system).lag_damping

    assert benchmark(run) > 0


def test_periodic_response(benchmark, point):
    benchmark(lambda: periodic_equilibrium(*point))


def test_linearize_tangent(benchmark, point):
    rotor, controls, flight = point
    eq = periodic_equilibrium(rotor, controls, flight)
    benchmark(lambda: linearize(rotor, controls, flight, eq.response, samples=72))


def test_linearize_seam_differences(benchmark, point):
    rotor, controls, flight = point
    eq = periodic_equilibrium(rotor, controls, flight)
    benchmark.pedantic(lambda: linearize(rotor, controls, flight, eq.response, samples=72,
                                         method=Linearization.SEAM), rounds=2)


def test_floquet_magnus_36_steps(benchmark, point):
    rotor, controls, flight = point
    eq = periodic_equilibrium(rotor, controls, flight)
    system = linearize(rotor, controls, flight, eq.response, samples=72)
    benchmark(lambda: floquet_stability(system))


def test_seam_jacobian_36_points(benchmark, point):
    """The seam's modal_jacobian at the time-FE Gauss points (the response's hot path)."""
    rotor, controls, flight = point
    psi = np.linspace(0, 2 * np.pi, 36, endpoint=False)
    r = np.zeros((36, rotor.n_modes))
    benchmark.pedantic(lambda: modal_jacobian(rotor, controls, flight)(psi, r, r), rounds=3)
