"""Unsteady (Leishman–Beddoes) aerodynamics composed with the blade: limits and checks.

Sources:

* Theodorsen, T., NACA Report 496, 1935 — the lift of a harmonically plunging section,
  C_L = 2 pi C(k) alpha (circulatory part), with C(k) in R. T. Jones's two-exponential
  approximation (NACA Report 667, 1939), against which the composition's exact periodic
  aerodynamic states are checked;
* Leishman, J. G., Nguyen, K. Q., AIAA Journal 28(5), 1990 — the state-space model whose
  frequency response H(i omega) = C (i omega - A)^-1 B + D the periodic states reproduce;
* the quasi-steady limit of the indicial model (Leishman 2006, Ch. 8): as the reduced
  frequency vanishes the lift deficiency vanishes and the loads, the periodic response and
  the damping equal the quasi-steady ones (here: the chord shrunk at fixed Lock number,
  which keeps the loads and lowers k = omega c / 2U in proportion);
* Floquet theory (Peters & Hohenemser 1971): for a time-invariant system (hover) the
  Floquet exponents are the eigenvalues of the constant matrix.
"""

from __future__ import annotations

import numpy as np
import pytest

from rotorelastic.aero import (
    JONES_WAGNER,
    LeishmanBeddoes,
    SectionGeometry,
    SectionState,
    attached_flow_channels,
    section_kinematics,
    theodorsen_function,
)
from rotorelastic.aero.indicial import INPUT_MAP
from rotorelastic.aero.leishman_beddoes import state_derivative
from rotorelastic.config import build_blade, load_case_data
from rotorelastic.inflow.drees import Drees
from rotorelastic.response.equilibrium import periodic_equilibrium
from rotorelastic.response.unsteady import unsteady_equilibrium
from rotorelastic.rotor import Controls, Flight, build_rotor
from rotorelastic.rotor.unsteady import UnsteadyAero, aero_state_count, periodic_states
from rotorelastic.stability.analysis import constant_coefficient_stability, floquet_stability
from rotorelastic.stability.linearize import linearize, select_modes
from rotorelastic.stability.unsteady import linearize_unsteady


def _harmonic(values: np.ndarray, n: int) -> complex:
    """Complex amplitude of harmonic n of equally spaced periodic samples."""
    return 2.0 * np.fft.fft(values)[n] / values.size


@pytest.mark.parametrize("harmonic", [1, 3])
def test_plunging_section_through_periodic_states_matches_theodorsen(harmonic):
    # a rigid section at r = 1 in a rotor with Omega = 1 plunging as w = h sin(n psi):
    # U = 1, alpha = -atan(w'), k = n b / U
    n_psi = 720
    psi = np.arange(n_psi) * 2 * np.pi / n_psi
    chord, amp = 0.2, 0.01
    w = amp * np.sin(harmonic * psi)
    wd = amp * harmonic * np.cos(harmonic * psi)
    one = np.ones_like(psi)
    state = SectionState(psi=psi, position=np.stack([one, 0 * one, w], -1),
                         velocity=np.stack([0 * one, 0 * one, wd], -1), pitch=0 * one,
                         pitch_rate=-one * 0.0)
    mach = 0.01  # incompressible limit
    kin = section_kinematics(state, 0.0, 0.0, speed_of_sound=1.0 / mach)
    geom = SectionGeometry(chord=chord, elastic_axis=0.25, air_density=1.0)
    lb = LeishmanBeddoes(constants=JONES_WAGNER)
    alpha, q = lb.inputs(kin, geom)
    slope = lb.airfoil.lift_slope(kin.mach)
    ch = attached_flow_channels(kin.mach, kin.speed, chord, JONES_WAGNER, slope,
                                noncirculatory=False)
    uj = np.stack([alpha, q], -1) @ INPUT_MAP.T
    x = periodic_states(ch.poles, uj)
    _, y = state_derivative(ch, x, alpha, q)
    k = harmonic * 0.5 * chord
    ratio = _harmonic(y[:, 0], harmonic) / (slope[0] * _harmonic(alpha, harmonic))
    c_theodorsen = complex(theodorsen_function(k))
    c_jones = complex(JONES_WAGNER.lift_deficiency(k))
    # the composition reproduces its own model's C(k) to the hold/step error (720 steps)
    assert abs(ratio - c_jones) < 2e-4, (ratio, c_jones)
    # Jones's approximation is within 2.5% of Theodorsen's function (Jones 1939; measured
    # 1.2% at k = 0.1, 2.0% at k = 0.3)
    assert abs(ratio - c_theodorsen) < 0.025 * abs(c_theodorsen), (ratio, c_theodorsen)


def test_periodic_states_match_state_space_frequency_response():
    # full model (noncirculatory states too) at M = 0.5, harmonic pitch about the quarter
    # chord at k = 0.1: periodic states vs H(i omega) of the state-space form
    from rotorelastic.aero import attached_flow_state_space

    n_psi, n = 1440, 2
    psi = np.arange(n_psi) * 2 * np.pi / n_psi
    chord, speed, mach = 0.1, 1.0, 0.5
    alpha = 0.02 * np.sin(n * psi)
    q = 0.02 * n * np.cos(n * psi) * chord / speed
    ch = attached_flow_channels(mach * np.ones(n_psi), speed, chord)
    x = periodic_states(ch.poles, np.stack([alpha, q], -1) @ INPUT_MAP.T)
    _, y = state_derivative(ch, x, alpha, q)
    ss = attached_flow_state_space(mach, speed, chord)
    h = ss.frequency_response([float(n)])[0]
    expect = h @ np.array([_harmonic(alpha, n), _harmonic(q, n)])
    got = np.array([_harmonic(y[:, 0], n), _harmonic(y[:, 1], n)])
    # second order in the step (fast noncirculatory poles, p h ~ 0.4): measured 1e-4
    np.testing.assert_allclose(got, expect, rtol=2e-3, atol=2e-5)


def _rotor(chord_scale: float):
    case = load_case_data({"preset": "model_rotor"})
    blade = build_blade(case)
    kw = dict(blades=4, chord=case.rotor.chord * chord_scale, lock_number=6.5, tip_mach=0.27,
              reference_pitch=np.deg2rad(8), n_modes=8)
    kinds = build_rotor(blade, **kw).modes.kinds
    return build_rotor(blade, mode_selection=select_modes(kinds), **kw)


def _condition(rotor, mu, cyclic=True):
    controls = (Controls(np.deg2rad(8), np.deg2rad(1), np.deg2rad(-3)) if cyclic
                else Controls(np.deg2rad(8)))
    alpha = np.deg2rad(3) if mu > 0 else 0.0
    flight = Flight(mu, alpha, Drees().distribution(0.08 * rotor.solidity, mu, alpha))
    return controls, flight


def _both(rotor, mu, cyclic=True, grid=72):
    controls, flight = _condition(rotor, mu, cyclic)
    aero = UnsteadyAero(LeishmanBeddoes(airfoil=rotor.aero.airfoil), grid=grid)
    eq = periodic_equilibrium(rotor, controls, flight)
    ueq = unsteady_equilibrium(rotor, aero, controls, flight, quasi_steady=eq)
    qs = linearize(rotor, controls, flight, eq.response, samples=72)
    us = linearize_unsteady(rotor, aero, ueq, samples=72)
    return aero, eq, ueq, qs, us


@pytest.mark.slow
def test_vanishing_reduced_frequency_gives_quasi_steady_response_and_damping():
    misses = {}
    for scale in (1.0, 0.05):
        rotor = _rotor(scale)
        # states on 2.5 deg: at k / 20 the poles reach ~300 /rad and the input's hold error
        # shows at 5 deg (response 2.0% instead of 1.35%)
        _, eq, ueq, qs, us = _both(rotor, 0.3, grid=144)
        rel = np.abs(ueq.response.nodal - eq.response.nodal).max() / np.abs(
            eq.response.nodal).max()
        lag_q = floquet_stability(qs).lag_damping
        # the aerodynamic states are stiff at k / 20 (poles ~300 /rad): Magnus steps of
        # 2.5 deg (converged to 1e-6 /rev, measured against 576 and 1152 steps)
        lag_u = floquet_stability(us, steps=144).lag_damping
        misses[scale] = (rel, abs(lag_u - lag_q), lag_q)
    # measured: response 14.3% -> 1.35%, lag damping 3.5e-4 -> 1.0e-4 /rev (2.1% -> 0.7%)
    assert misses[0.05][0] < 0.15 * misses[1.0][0], misses
    assert misses[0.05][1] < 0.4 * misses[1.0][1], misses
    assert misses[0.05][0] < 0.02, misses
    assert misses[0.05][1] < 0.01 * misses[0.05][2], misses


def test_hover_floquet_equals_constant_coefficient_with_aero_states():
    rotor = _rotor(1.0)
    aero, _, _, _, us = _both(rotor, 0.0, cyclic=False)
    assert us.size == 2 * rotor.n_modes + aero_state_count(rotor, aero) == 16 + 36
    fl = floquet_stability(us)
    cc = constant_coefficient_stability(us)
    structural = [i for i, lab in enumerate(cc.labels) if lab != "aero"]
    assert {"lag 1", "lag 2", "flap 1"} <= {cc.labels[i] for i in structural}
    for i in structural:
        # compare multipliers (the Floquet frequency is known modulo 1/rev)
        j = int(np.argmin(np.abs(fl.multipliers - cc.multipliers[i])))
        # Magnus is exact for a constant matrix; what remains is the hover response's own
        # azimuthal round-off (measured 3e-6 on the multipliers, 4.5e-7 on the lag damping)
        assert abs(fl.multipliers[j] - cc.multipliers[i]) < 2e-5 * max(
            1.0, abs(cc.multipliers[i])), (fl.exponents[j], cc.exponents[i])
    assert abs(fl.lag_damping - cc.lag_damping) < 2e-6
