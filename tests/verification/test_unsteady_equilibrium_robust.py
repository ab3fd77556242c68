"""Unsteady periodic equilibrium where the quasi-steady lift jumps (verification).

Full-scale rotor (preset ``fullscale_rotor``), negative pitch-lag layup, wind-tunnel trim
at mu = 0.35 at the drag-balance shaft tilt (flat plate 0.01), the seed paper's Fig. 14
sweep C_T/sigma = 0.06-0.10. At C_T/sigma = 0.10 the former nested load-correction
iteration (the time-FE Newton converged to 1e-8 for every load correction) failed in its
first correction: the analytic airfoil's lift, linear up to |alpha| = 90 deg, changes
sign there (c_l jumps by a pi ~ 18), so the quasi-steady residual jumps where a
quadrature point crosses 90 deg (psi = 238 deg, r = 0.28, reversed flow, U = 0.027),
that inner equation had no root and Newton alternated across the jump (residual 7.98e-6
for 27 iterations against 1.4e-10 asked). ``response.unsteady`` now takes one chord
Newton step per correction; its fixed point is the same, and lies 1.4 deg from the jump.

What is checked is what the answer must satisfy, not how it was found:

* the returned response solves its own equations (quasi-steady residual plus the load
  correction of its own motion): their exact root, found by Newton from it, is within
  the iteration's tolerance ``aero.tol`` of it;
* the iteration has no floor from the discontinuity: with the tolerance 1e-9 it
  converges, to a solution within twice the default's last change of it;
* the lag damping at C_T/sigma = 0.10 continues the sweep 0.06-0.09 smoothly, quasi-steady
  and unsteady alike.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from rotorelastic.config import build_blade, load_case_data
from rotorelastic.models import FlightCondition, Models
from rotorelastic.response.timefe import periodic_response
from rotorelastic.response.unsteady import unsteady_equilibrium, unsteady_option
from rotorelastic.rotor import build_rotor, modal_force
from rotorelastic.stability import analyse
from rotorelastic.stability.linearize import select_modes, tangent_jacobian
from rotorelastic.trim import WindTunnelTrim, drag_shaft_tilt, trim

pytestmark = pytest.mark.slow

MU = 0.35
SPEED_OF_SOUND = 340.3


@pytest.fixture(scope="module")
def setup():
    cfg = load_case_data({"preset": "fullscale_rotor",
                          "section": {"layup": "fullscale_negative_pitch_lag"}})
    blade = build_blade(cfg)
    spec = cfg.rotor
    kw = dict(blades=spec.blades, chord=spec.chord, lock_number=spec.lock_number,
              tip_mach=spec.rotor_speed * spec.radius / SPEED_OF_SOUND, n_modes=8,
              reference_pitch=np.deg2rad(8.0))
    rotor = build_rotor(blade, mode_selection=select_modes(build_rotor(blade, **kw).modes.kinds),
                        **kw)
    return rotor, cfg


def _trimmed(rotor, cfg, ct_sigma):
    tilt = drag_shaft_tilt(MU, ct_sigma * rotor.solidity, cfg.vehicle.flat_plate_area)
    return trim(rotor, FlightCondition(MU, ct_sigma), WindTunnelTrim(tilt)).equilibrium


@pytest.fixture(scope="module")
def heavy(setup):
    rotor, cfg = setup
    eq = _trimmed(rotor, cfg, 0.10)
    aero = unsteady_option(rotor)
    return rotor, eq, aero, unsteady_equilibrium(rotor, aero, eq.controls, eq.flight,
                                                 quasi_steady=eq)


def _own_equations(rotor, aero, ueq):
    """The time-FE force of the equations ``ueq`` solves: quasi-steady plus the load
    correction of its own motion (``stability.unsteady``, step 2)."""
    from rotorelastic.response.unsteady import _states_for, _trig

    _, ev = _states_for(rotor, aero, ueq.controls, ueq.flight, ueq.psi, ueq.response)
    correction = _trig(ev.residual - ev.quasi_steady_residual)
    g_qs = modal_force(rotor, ueq.controls, ueq.flight)
    return lambda p, r, rd: g_qs(p, r, rd) + correction(p)


def test_response_solves_its_own_equations_to_the_tolerance(heavy):
    rotor, _, aero, ueq = heavy
    assert ueq.iterations < aero.max_iterations
    sol = ueq.response
    root = periodic_response(rotor.modal_mass, _own_equations(rotor, aero, ueq), sol.mesh,
                             jacobian=tangent_jacobian(rotor, ueq.controls, ueq.flight),
                             initial=sol.nodal, tol=1e-10, atol=1e-11)
    # Newton from the returned response converges quadratically (measured 4.2e-5 ->
    # 8.3e-10 -> 2.3e-12, the atol floor of this force) to a root 6.0e-6 away: within
    # aero.tol = 1e-5 (relative to max(1, max |r|) = 1), the stated tolerance
    assert root.converged and root.iterations <= 3, root.residual_history
    distance = float(np.abs(root.nodal - sol.nodal).max())
    assert distance <= aero.tol * max(1.0, float(np.abs(sol.nodal).max())), distance


def test_no_floor_from_the_discontinuity(heavy):
    rotor, eq, aero, ueq = heavy
    tight = dataclasses.replace(aero, tol=1e-9, max_iterations=60)
    fine = unsteady_equilibrium(rotor, tight, eq.controls, eq.flight, quasi_steady=eq)
    # measured: 6.9e-10 in 33 iterations; the changes fall without a plateau (the
    # discontinuity, 1.4 deg away, is not met)
    assert fine.change_history[-1] <= 1e-9
    # aero.tol bounds the last change, not the error. The Anderson-mixed iteration has no
    # fixed contraction ratio, so the error is bounded by the last changes rather than by
    # c rho / (1 - rho) of one: measured, error 1.11e-5 against the last two changes
    # 1.49e-5 and 4.1e-6 (about the quasi-steady trim of the inexact-Newton trim; before
    # it, error 8.8e-6 against a last change 8.1e-6)
    last = ueq.change_history[-2] + ueq.change_history[-1]
    assert np.abs(fine.response.nodal - ueq.response.nodal).max() <= last
    # without the trim's factorization (the Jacobian formed at the quasi-steady
    # solution instead): the same iterates to 8.6e-7
    bare = dataclasses.replace(eq, response=dataclasses.replace(eq.response,
                                                                factorization=None))
    other = unsteady_equilibrium(rotor, aero, eq.controls, eq.flight, quasi_steady=bare)
    assert np.abs(other.response.nodal - ueq.response.nodal).max() <= aero.tol


def test_fig14_lag_damping_continues_smoothly_to_the_heaviest_point(setup):
    rotor, cfg = setup
    cts = (0.06, 0.07, 0.08, 0.09, 0.10)
    lag_qs, lag_us = [], []
    for c in cts:
        eq = _trimmed(rotor, cfg, c)
        lag_qs.append(analyse(rotor, eq, Models()).lag_damping)
        lag_us.append(analyse(rotor, eq, Models(aero="unsteady")).lag_damping)
    lag_qs, lag_us = np.array(lag_qs), np.array(lag_us)
    # measured (1/rev): QS 0.033971 0.032932 0.032842 0.033327 0.034157,
    # unsteady 0.031408 0.031002 0.031432 0.032391 0.033688 (the nested iteration gave
    # the same at 0.06-0.09 to 7e-7 and failed at 0.10). The cubic through 0.06-0.09
    # predicts 0.10 to 1.4e-4 (QS) and 1.2e-4 (unsteady), the unsteady increment
    # (-2.56e-3 ... -0.47e-3, falling by 6.3e-4 ... 4.7e-4 per step) to 2.9e-5; bounds
    # twice these. A response pinned on the jump or a wrong fixed point would show as a
    # break of the increment's trend at 0.10.
    for name, lag, bound in (("qs", lag_qs, 3e-4), ("us", lag_us, 3e-4),
                             ("us - qs", lag_us - lag_qs, 6e-5)):
        predicted = np.polyval(np.polyfit(cts[:4], lag[:4], 3), cts[4])
        assert abs(predicted - lag[4]) <= bound, (name, lag.tolist(), predicted)
    # the unsteady loads lower the lag damping at every point, less as the thrust grows
    increment = lag_us - lag_qs
    assert np.all(increment < 0) and np.all(np.diff(increment) > 0), increment.tolist()
