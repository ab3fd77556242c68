"""Gradient-based tailoring beside the derivative-free search on the same problem
(``pytest benchmarks/bench_tailoring.py --benchmark-only``).

The model rotor's baseline box (Table 1), two ply angles (the side walls' and the top and
bottom walls' outer plies, antisymmetric, within +-60 deg from 10 deg), the least lag
damping over hover and mu = 0.2 (propulsive trim at C_T/sigma = 0.08), torsion >= 4.5
/rev: SLSQP with the total derivatives through the trim (``study.optimize``, tolerance
1e-6) and COBYLA (tolerance 1e-4 of the ranges), both to the same optimum
(tests/verification/test_gradient_tailoring.py). One round each, one BLAS thread;
``extra_info`` records the designs, gradients and trims, and on the SLSQP run the ratio
of its time to COBYLA's (the issue's target: 1/5).
"""

from __future__ import annotations

import time

import pytest

from rotorelastic.config import load_case_data
from rotorelastic.config.schema import DesignSpec
from rotorelastic.study.optimize import design_problem, optimize_design
from rotorelastic.threads import blas_threads

ANGLE = {"type": "angle", "plies": [1, 2], "start": "10 deg", "lower": "-60 deg",
         "upper": "60 deg"}
PROBLEM = {"variables": [{**ANGLE, "name": "side", "walls": {"left": -1, "right": 1}},
                         {**ANGLE, "name": "top_bottom", "walls": {"top": -1, "bottom": 1}}],
           "conditions": [{"mu": 0.0}, {"mu": 0.2}], "frequencies": {"torsion 1": [4.5, None]},
           "max_iterations": 200}
TOLERANCE = {"slsqp": 1e-6, "cobyla": 1e-4}
SECONDS: dict[str, float] = {}


@pytest.mark.parametrize("method", ["cobyla", "slsqp"])
def test_tailoring_two_angles(benchmark, method):
    case = load_case_data({"preset": "model_rotor", "section": {"layup": "baseline"}})
    problem = design_problem(DesignSpec.model_validate(
        {**PROBLEM, "method": method, "tolerance": TOLERANCE[method]}), case)

    def run():
        began = time.perf_counter()
        res = optimize_design(case, problem)
        SECONDS[method] = time.perf_counter() - began
        return res

    with blas_threads(1):
        res = benchmark.pedantic(run, rounds=1, iterations=1)
    benchmark.extra_info.update(designs=res.evaluations, gradients=res.gradients,
                                trims=res.trims, least_lag_damping=res.optimum.min_lag_damping,
                                optimum_deg=[float(v) for v in res.optimum.x])
    if method == "slsqp" and "cobyla" in SECONDS:
        benchmark.extra_info["ratio"] = SECONDS["slsqp"] / SECONDS["cobyla"]
    assert res.converged
