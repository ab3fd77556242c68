"""Gradient-based tailoring (``study.optimize``) against the package's own objective.

Sources: exact identities. (1) The gradient SLSQP uses (total derivatives through the
trim by the implicit function theorem, ``trimmed_sensitivity``, with each perturbed
design's basis rebuilt and aligned) is the derivative of the objective itself, so it must
equal central differences of whole designs, each rebuilt from its case and trimmed from
scratch. (2) On a smooth problem SLSQP with that gradient and COBYLA without it must find
the same optimum.

The model rotor (Table 1) with the air given and the Lock number derived (a thickness
changes the blade's inertia), its baseline box, three variables: the side walls' outer
plies (antisymmetric), the top and bottom walls' (symmetric) and the top and bottom
walls' ply thickness; hover and mu = 0.3 (propulsive trim at C_T/sigma = 0.08).
"""

from __future__ import annotations

import numpy as np
import pytest
from margins import within

from rotorelastic.config import load_case_data
from rotorelastic.config.schema import DesignSpec
from rotorelastic.study.optimize import _Designs, constraint_values, design_problem, optimize_design
from rotorelastic.threads import one_blas_thread

SIDE = {"name": "side", "type": "angle", "walls": {"left": -1, "right": 1}, "plies": [1, 2],
        "start": "10 deg", "lower": "-60 deg", "upper": "60 deg"}
TOP = {"name": "top_bottom", "type": "angle", "walls": {"top": 1, "bottom": 1},
       "plies": [1, 2], "start": "20 deg", "lower": "-60 deg", "upper": "60 deg"}
THICKNESS = {"name": "thickness", "type": "thickness", "walls": {"top": 1, "bottom": 1},
             "start": "0.127 mm", "lower": "0.1 mm", "upper": "0.2 mm"}
CASE = {"preset": "model_rotor", "section": {"layup": "baseline"},
        "rotor": {"lock_number": None}, "flight": {"density": "1.225 kg/m^3"}}
RELATIVE = 1e-3  # of the reference derivative
FLOOR = 2e-6  # /rev, on the derivative times the variable's size


@pytest.fixture(scope="module")
def gradients():
    case = load_case_data(CASE)
    spec = DesignSpec.model_validate({
        "variables": [SIDE, TOP, THICKNESS], "conditions": [{"mu": 0.0}, {"mu": 0.3}],
        "frequency_margin": {"modes": ["lag 1", "torsion 1"], "margin": 0.1},
        "section_bounds": {"torsion": ["9 N m^2", None], "mass_per_length": [None, "0.6 kg/m"]}})
    problem = design_problem(spec, case)

    @one_blas_thread
    def run():
        x = problem.start
        grad, grad_c = _Designs(case, problem, None).gradient(x)
        ref = np.zeros_like(grad)
        ref_c = np.zeros_like(grad_c)
        for j, v in enumerate(problem.variables):
            h = 2e-3 * v.size  # not the gradient's own step (1e-3)
            sides = []
            for sign in (1.0, -1.0):
                xs = x.copy()
                xs[j] += sign * h
                sides.append(_Designs(case, problem, None).point(xs))  # afresh
            ref[:, j] = (sides[0].lag_damping - sides[1].lag_damping) / (2 * h)
            ref_c[:, j] = (constraint_values(problem, sides[0])
                           - constraint_values(problem, sides[1])) / (2 * h)
        return problem, grad, ref, grad_c, ref_c

    return run()


@pytest.mark.slow
def test_damping_gradient_is_the_difference_of_whole_designs(gradients):
    """Measured: 2.5e-5 relative (side), 1.2e-5 (thickness), 1.8e-3 on the top and bottom
    angle, whose derivative is 70 times smaller (6.7e-6 /rev per deg, near a stationary
    point), normalized 1.8e-7 /rev."""
    problem, grad, ref, _, _ = gradients
    size = np.array([v.size for v in problem.variables])
    within(np.abs(grad - ref) * size, RELATIVE * np.abs(ref) * size + FLOOR,
           "d lag damping / dx, normalized by each variable's size")


@pytest.mark.slow
def test_constraint_gradient_is_the_difference_of_whole_designs(gradients):
    """Frequency margins and section bounds: measured 3.7e-5 of the largest term."""
    problem, _, _, grad_c, ref_c = gradients
    size = np.array([v.size for v in problem.variables])
    within(np.abs(grad_c - ref_c) * size, RELATIVE * np.abs(ref_c).max() * size.max(),
           "d constraints / dx, normalized")


@pytest.mark.slow
def test_slsqp_finds_the_derivative_free_optimum():
    """Two ply angles (antisymmetric side walls, antisymmetric top and bottom walls) of
    the model rotor's baseline box, hover and mu = 0.2, torsion >= 4.5 /rev: SLSQP with
    the total derivatives and COBYLA (tolerance 1e-4 of the ranges) reach the same
    optimum. Measured: (-1.596, 2.732) and (-1.602, 2.722) deg, least lag damping
    0.0238399 /rev equal to 2.1e-9; SLSQP 7 designs and 6 gradients (14 trims), COBYLA
    26 designs (52 trims)."""
    case = load_case_data({"preset": "model_rotor", "section": {"layup": "baseline"}})
    spec = {"variables": [
        {**SIDE, "start": "10 deg"},
        {**TOP, "walls": {"top": -1, "bottom": 1}, "start": "10 deg"}],
        "conditions": [{"mu": 0.0}, {"mu": 0.2}], "frequencies": {"torsion 1": [4.5, None]}}
    runs = {}
    for method, tol in (("slsqp", 1e-6), ("cobyla", 1e-4)):
        problem = design_problem(DesignSpec.model_validate(
            {**spec, "method": method, "tolerance": tol, "max_iterations": 200}), case)
        runs[method] = one_blas_thread(optimize_design)(case, problem)
    a, b = runs["slsqp"], runs["cobyla"]
    assert a.converged and b.converged
    within(np.abs(a.optimum.x - b.optimum.x), np.array([0.1, 0.1]), "optimum angles (deg)")
    within(abs(a.optimum.min_lag_damping - b.optimum.min_lag_damping),
           1e-6 * abs(b.optimum.min_lag_damping), "least lag damping (/rev)")
    assert a.optimum.min_lag_damping > a.start.min_lag_damping + 1e-3
    assert a.trims < b.trims / 2
