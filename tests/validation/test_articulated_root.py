"""Articulated roots (flap and lag hinges, springs, a lag damper) against exact solutions.

Sources
-------
* Rigid blade with hinge offset e (Johnson, *Helicopter Theory*, 1980, Secs. 9.2-9.3;
  Bramwell, *Helicopter Dynamics*, 2nd ed., 2001, Ch. 7): for a uniform blade of mass m
  per length from e to R, with S = m (R - e)^2 / 2 and I = m (R - e)^3 / 3 about the
  hinge, nu_flap^2 = 1 + e S / I + k_flap / (I Omega^2) and
  nu_lag^2 = e S / I + k_lag / (I Omega^2), per rev. A lag damper c adds
  zeta = c / (2 I omega_lag) to the rigid lag mode.
* Elastic hinged-free uniform beam on the rotation axis (e = 0): the rigid rotation
  w = x solves the rotating beam equation with omega = Omega exactly (its tension term
  (T w')' = -m Omega^2 x cancels m omega^2 w), so the first flap frequency is exactly
  1 /rev at every rotor speed; the higher modes against the exact solution of
  (EI w'')'' - (T w')' - m omega^2 w = 0 with w(0) = M_b(0) = 0 (the transfer matrix of
  ``test_nonuniform_rotating_beams``, converged to 1e-10 there).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from test_nonuniform_rotating_beams import _transfer, roots_near, section

from rotorelastic.beam import Blade, RootHinge
from rotorelastic.modes import ModeKind, rotating_modes
from rotorelastic.section import SectionMass, SectionProperties


def _exact_hinged(lam: float, guesses):
    """Roots of the tip determinant with the root pinned: y(0) = (0, w', 0, Q)."""

    def det(omega):
        t = _transfer(omega, np.ones_like, np.ones_like, lambda x: lam**2 * (1 - x**2) / 2,
                      400)
        cols = t[:, [1, 3]]
        return float(np.linalg.det(cols[2:]))

    return roots_near(det, guesses)


@pytest.mark.parametrize("lam", [3.0, 7.0, 12.0])
def test_hinged_uniform_beam_flap_frequencies_are_exact(lam):
    """e = 0, flap hinge (lag clamped): flap 1 = 1 /rev exactly, flap 2-3 exact roots."""
    blade = Blade(radius=1.0, rotor_speed=lam, sections=section(1.0, 1.0), n_elements=24,
                  root=RootHinge(flap=True, lag=False))
    modes = rotating_modes(blade, n_modes=10)
    flap = lam * np.array([w for w, k in zip(modes.frequency_per_rev, modes.kinds,
                                             strict=True) if k is ModeKind.FLAP][:3])
    # 24 cubic elements: discretization error < 1e-5 (as for the clamped beam)
    assert flap[0] / lam == pytest.approx(1.0, abs=2e-6)
    exact = _exact_hinged(lam, flap[1:])
    assert len(exact) == 2
    np.testing.assert_allclose(flap[1:], exact, rtol=2e-5)


def _rigid_blade(e, root, n_elements=8):
    stiff = SectionProperties.from_engineering(
        axial=1e7, torsion=1e3, flap=1e4, lag=1e4,
        mass=SectionMass(1.0, inertia_flap=1e-8, inertia_lag=1e-8))
    return Blade(radius=1.0, rotor_speed=1.0, sections=stiff, hub_length=e,
                 n_elements=n_elements, root=root)


@pytest.mark.parametrize("e", [0.03, 0.05, 0.1])
def test_rigid_articulated_blade_matches_the_closed_form(e):
    """Flap and lag frequencies of a stiff blade with hinge offset e and hinge springs."""
    i_b = (1 - e) ** 3 / 3
    k_f, k_l = 0.2 * i_b, 0.05 * i_b  # springs of 0.2 and 0.05 I Omega^2
    modes = rotating_modes(_rigid_blade(e, RootHinge(flap_spring=k_f, lag_spring=k_l)),
                           n_modes=4)
    lag, flap = sorted(modes.frequency_per_rev[:2])
    es_i = e * (1 - e) ** 2 / 2 / i_b
    # EI = 1e4 m0 Omega^2 R^4: bending lowers the rigid frequencies by ~(Omega/omega_e)^2
    # ~ 1e-6. A stiffer blade is not closer: the rigid lag stiffness e S Omega^2 is
    # ~1e-2, and round-off grows as eps EI n^4 / (e S Omega^2) (1e-5 at EI = 1e6)
    assert flap == pytest.approx(math.sqrt(1 + es_i + k_f / i_b), rel=1e-5)
    assert lag == pytest.approx(math.sqrt(es_i + k_l / i_b), rel=1e-5)


def test_lag_damper_gives_the_rigid_blade_damping_ratio():
    """zeta = c / (2 I omega_lag) of the rigid lag mode, in the complex modes."""
    e = 0.05
    i_b = (1 - e) ** 3 / 3
    nu = math.sqrt(e * (1 - e) ** 2 / 2 / i_b)
    c = 2 * 0.1 * i_b * nu  # zeta = 0.1
    modes = rotating_modes(_rigid_blade(e, RootHinge(lag_damper=c)), n_modes=4,
                           coriolis=True)
    k = int(np.argmin(np.abs(modes.frequency_per_rev - nu)))
    # decay rate per rev = zeta nu; the Coriolis flap-lag coupling of the straight
    # blade at zero coning vanishes
    assert modes.decay_rate[k] / nu == pytest.approx(0.1, rel=1e-3)
