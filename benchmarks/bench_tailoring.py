"""Gradient-based tailoring beside the derivative-free search on the same problems
(``pytest benchmarks/bench_tailoring.py --benchmark-only``).

The model rotor's baseline box (Table 1), propulsive trims at C_T/sigma = 0.08, torsion
>= 4.5 /rev; SLSQP with the total derivatives through the trim (``study.optimize``,
tolerance 1e-6) and COBYLA (tolerance 1e-4 of the ranges), both to the same optimum:

- ``two_angles``: the side walls' and the top and bottom walls' outer plies
  (antisymmetric, within +-60 deg from 10 deg), the least lag damping over hover and
  mu = 0.2 (tests/verification/test_gradient_tailoring.py);
- ``angles_and_thicknesses``: the same two angles and the ply thickness of the side and
  of the top and bottom walls (0.1-0.2 mm from 0.127 mm; the air given, the Lock number
  derived), over mu = 0.1 and 0.3, mass per length <= 0.45 kg/m.

One round each, one BLAS thread, COBYLA first; ``extra_info`` records the designs,
gradients and trims, and on the SLSQP run the ratio of its time to COBYLA's (the issue's
target: 1/5). The family's figure is its worst problem.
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
THICKNESS = {"type": "thickness", "start": "0.127 mm", "lower": "0.1 mm", "upper": "0.2 mm"}
TWO_ANGLES = [{**ANGLE, "name": "side", "walls": {"left": -1, "right": 1}},
              {**ANGLE, "name": "top_bottom", "walls": {"top": -1, "bottom": 1}}]
PROBLEMS = {
    "two_angles": ({"preset": "model_rotor", "section": {"layup": "baseline"}}, {
        "variables": TWO_ANGLES, "conditions": [{"mu": 0.0}, {"mu": 0.2}],
        "frequencies": {"torsion 1": [4.5, None]}}),
    "angles_and_thicknesses": ({"preset": "model_rotor", "section": {"layup": "baseline"},
                                "rotor": {"lock_number": None},
                                "flight": {"density": "1.225 kg/m^3"}}, {
        "variables": [*TWO_ANGLES,
                      {**THICKNESS, "name": "side_ply", "walls": {"left": 1, "right": 1}},
                      {**THICKNESS, "name": "top_bottom_ply", "walls": {"top": 1, "bottom": 1}}],
        "conditions": [{"mu": 0.1}, {"mu": 0.3}], "frequencies": {"torsion 1": [4.5, None]},
        "section_bounds": {"mass_per_length": [None, "0.45 kg/m"]}}),
}
TOLERANCE = {"slsqp": 1e-6, "cobyla": 1e-4}
SECONDS: dict[tuple[str, str], float] = {}
RUNS = [(name, method) for name in PROBLEMS for method in ("cobyla", "slsqp")]


@pytest.mark.parametrize(("name", "method"), RUNS, ids=[f"{n}-{m}" for n, m in RUNS])
def test_tailoring(benchmark, name, method):
    source, spec = PROBLEMS[name]
    case = load_case_data(source)
    problem = design_problem(DesignSpec.model_validate(
        {**spec, "method": method, "tolerance": TOLERANCE[method], "max_iterations": 300}),
        case)

    def run():
        began = time.perf_counter()
        res = optimize_design(case, problem)
        SECONDS[name, method] = time.perf_counter() - began
        return res

    with blas_threads(1):
        res = benchmark.pedantic(run, rounds=1, iterations=1)
    benchmark.extra_info.update(designs=res.evaluations, gradients=res.gradients,
                                trims=res.trims, least_lag_damping=res.optimum.min_lag_damping,
                                optimum=[float(v) for v in res.optimum.x])
    if method == "slsqp" and (name, "cobyla") in SECONDS:
        benchmark.extra_info["ratio"] = SECONDS[name, "slsqp"] / SECONDS[name, "cobyla"]
    assert res.converged
