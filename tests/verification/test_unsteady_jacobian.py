"""Tangent linearization of the unsteady coupled system against whole-residual differences.

Reference: forward differences of the coupled residual and state rates with the axial DOF
re-solved (``stability.unsteady.unsteady_jacobian(tangent=False)``), independent of the
beam's tangent matrices.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parents[1] / "validation"))
from test_unsteady_rotor import _condition, _rotor

from rotorelastic.response.unsteady import unsteady_option
from rotorelastic.rotor.unsteady import periodic_states, unsteady_loads
from rotorelastic.stability.unsteady import unsteady_jacobian


def test_tangent_unsteady_jacobian_matches_residual_differences():
    rotor = _rotor(1.0)
    controls, flight = _condition(rotor, 0.3)
    aero = unsteady_option(rotor)
    psi = np.arange(8) * 2 * np.pi / 8
    rng = np.random.default_rng(5)
    r = rng.normal(scale=0.01, size=(8, rotor.n_modes))
    rd = rng.normal(scale=0.01, size=(8, rotor.n_modes))
    x = unsteady_loads(rotor, aero, controls, flight, psi, r, rd, periodic_states).states
    tan = unsteady_jacobian(rotor, aero, controls, flight, psi, r, rd, x)
    ref = unsteady_jacobian(rotor, aero, controls, flight, psi, r, rd, x, tangent=False)
    for name, a, b in zip(("K", "C", "G_x", "B_r", "B_rd", "p"), tan, ref, strict=True):
        scale = np.abs(b).max()
        # forward differences of step 1e-7 on both sides: measured K 2.0e-6, C 9.4e-6
        # relative; G_x and p are the same exact expressions in both
        assert np.abs(a - b).max() <= 1e-4 * scale, (name, np.abs(a - b).max(), scale)
