"""Cost of the sensitivities of one stability point beside the point itself
(``pytest benchmarks/bench_sensitivity.py --benchmark-only``).

Model rotor (the seed's Table 1, baseline layup, kim shear), 8 modes, propulsive trim at
C_W/sigma = 0.08, mu = 0.35, Floquet with 72 azimuths. The point is the trim, the
linearization and the Floquet analysis (``trim.trim`` and ``stability.analyse``); the
sensitivities are the frozen-equilibrium derivatives of every mode with respect to all
31 standard parameters (21 stiffness entries, k_h, k_v, Lock number, precone, pretwist,
c_d0, a0, three damping ratios): one or two linearizations (or structural tangents) per
parameter (shared where the tangent is affine in it) and the adjoint of the Magnus
propagation (one batched exponential for every mode and step). The target is 1.5x the point;
``extra_info["ratio"]`` records the measured ratio of the medians (both on one BLAS
thread, as the command line runs them).
"""

from __future__ import annotations

import time

import pytest

from rotorelastic.config import load_case_data
from rotorelastic.config.vehicle import build_vehicle
from rotorelastic.models import FlightCondition
from rotorelastic.section import ShearModel
from rotorelastic.stability import analyse
from rotorelastic.stability.sensitivity import point_sensitivity, standard_parameters
from rotorelastic.study.advance import stability_rotor
from rotorelastic.threads import blas_threads
from rotorelastic.trim import PropulsiveTrim, trim

MU, CT_SIGMA = 0.35, 0.08


def trimmed_stability(rotor, vehicle, ct_sigma, mu):
    """The point: the propulsive trim and the modes about it."""
    return analyse(rotor, trim(rotor, FlightCondition(mu, ct_sigma), PropulsiveTrim(vehicle)))


@pytest.fixture(scope="module")
def model():
    case = load_case_data({"preset": "model_rotor"})
    rotor = stability_rotor(case, ShearModel(case.shear))
    vehicle = build_vehicle(case)
    with blas_threads(1):
        point = trimmed_stability(rotor, vehicle, CT_SIGMA, MU)
    return rotor, vehicle, point


def _median(f, rounds: int = 3) -> float:
    times = []
    for _ in range(rounds):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return sorted(times)[len(times) // 2]


def test_all_sensitivities_of_a_point(benchmark, model):
    rotor, vehicle, point = model
    params = standard_parameters(rotor)
    with blas_threads(1):
        sens = benchmark.pedantic(point_sensitivity, args=(rotor, point, params), rounds=3,
                                  warmup_rounds=1)
        t_point = _median(lambda: trimmed_stability(rotor, vehicle, CT_SIGMA, MU))
    t_sens = benchmark.stats.stats.median
    benchmark.extra_info["parameters"] = len(params)
    benchmark.extra_info["point_s"] = t_point
    benchmark.extra_info["ratio"] = t_sens / t_point
    assert sens.d_damping.shape == (len(params), len(point.result.labels))


def test_stability_point_for_the_ratio(benchmark, model):
    rotor, vehicle, _ = model
    with blas_threads(1):
        point = benchmark.pedantic(trimmed_stability, args=(rotor, vehicle, CT_SIGMA, MU),
                                   rounds=3, warmup_rounds=1)
    assert point.lag_damping > 0


def test_total_sensitivities_through_the_trim(benchmark, model):
    """The total derivatives of every mode through the trim (``trimmed_sensitivity``:
    the implicit function theorem on the converged trim, two linearizations per
    parameter) for all 31 parameters, beside the point; ``extra_info["ratio"]`` the ratio
    of the medians."""
    from rotorelastic.stability.sensitivity import trimmed_sensitivity

    rotor, vehicle, point = model
    params = standard_parameters(rotor)
    with blas_threads(1):
        sens = benchmark.pedantic(trimmed_sensitivity, args=(rotor, point, params), rounds=3,
                                  warmup_rounds=1)
        t_point = _median(lambda: trimmed_stability(rotor, vehicle, CT_SIGMA, MU))
    benchmark.extra_info["parameters"] = len(params)
    benchmark.extra_info["point_s"] = t_point
    benchmark.extra_info["ratio"] = benchmark.stats.stats.median / t_point
    assert sens.d_damping.shape == (len(params), len(point.result.labels))
