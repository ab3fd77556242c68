"""Floquet stability of the elastic model rotor: convergence, hover identity, brute force.

Exact references used: for a time-invariant system (hover) the characteristic exponents
are the eigenvalues of A, and the constant-coefficient approximation is exact
(Peters & Hohenemser 1971); the fourth-order Magnus scheme is exact for constant A
(Blanes, Casas & Ros 2000) and converges at fourth order otherwise; the decay rate of a
perturbation integrated for many revolutions by an independent adaptive integrator
(scipy DOP853) and fitted by Prony's method gives the damping without any transition
matrix.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from rotorelastic.config import build_blade, load_case_data
from rotorelastic.inflow.drees import Drees
from rotorelastic.response.equilibrium import periodic_equilibrium
from rotorelastic.rotor import Controls, Flight, build_rotor
from rotorelastic.stability.analysis import (
    Integrator,
    constant_coefficient_stability,
    floquet_stability,
)
from rotorelastic.stability.floquet import transition_matrix_magnus
from rotorelastic.stability.linearize import linearize, select_modes


@pytest.fixture(scope="module")
def rotor():
    case = load_case_data({"preset": "model_rotor"})
    blade = build_blade(case)
    kw = dict(blades=4, chord=case.rotor.chord, lock_number=6.5, tip_mach=0.27,
              reference_pitch=np.deg2rad(8), n_modes=8)
    kinds = build_rotor(blade, **kw).modes.kinds
    return build_rotor(blade, mode_selection=select_modes(kinds), **kw)


def _system(rotor, mu, controls, samples=72):
    alpha = np.deg2rad(3.0) if mu > 0 else 0.0
    flight = Flight(mu, alpha, Drees().distribution(0.08 * rotor.solidity, mu, alpha))
    eq = periodic_equilibrium(rotor, controls, flight)
    return linearize(rotor, controls, flight, eq.response, samples=samples)


@pytest.fixture(scope="module")
def hover_system(rotor):
    return _system(rotor, 0.0, Controls(np.deg2rad(8)))


@pytest.fixture(scope="module")
def forward_system(rotor):
    return _system(rotor, 0.3, Controls(np.deg2rad(8), np.deg2rad(1), np.deg2rad(-3)))


def damped_mathieu(c, a, q):
    return lambda psi: np.array([[0.0, 1.0], [-(a - 2 * q * np.cos(2 * psi)), -c]])


def test_magnus_converges_at_fourth_order():
    sys = damped_mathieu(0.2, 1.3, 0.6)
    exact = transition_matrix_magnus(sys, 2, steps=3200)
    errors = [np.abs(transition_matrix_magnus(sys, 2, steps=n) - exact).max()
              for n in (25, 50, 100)]
    rates = np.log2(np.array(errors[:-1]) / errors[1:])
    assert np.all(rates > 3.8), rates


def test_hover_floquet_equals_constant_coefficient_equals_eigenvalues(hover_system):
    """Hover is time invariant: all three methods give the same exponents."""
    system = hover_system
    spread = np.abs(system.matrices - system.matrices[0]).max() / np.abs(system.matrices).max()
    assert spread < 1e-8  # the linearized hover system is axisymmetric
    fl = floquet_stability(system, steps=12)
    cc = constant_coefficient_stability(system)
    lam = np.linalg.eigvals(system.matrices[0])
    lam = lam[lam.imag >= -1e-9]
    np.testing.assert_allclose(np.sort_complex(fl.exponents), np.sort_complex(lam), atol=1e-9)
    np.testing.assert_allclose(np.sort_complex(cc.exponents), np.sort_complex(lam), atol=1e-12)
    assert fl.labels == cc.labels
    assert "lag 1" in fl.labels and fl.lag_damping > 0  # soft-in-plane rotor, stable in hover


@pytest.mark.parametrize("integrator", [Integrator.MAGNUS, Integrator.RK4])
def test_forward_flight_lag_damping_converges_in_steps(forward_system, integrator):
    system = forward_system
    steps = (9, 18, 36) if integrator is Integrator.MAGNUS else (36, 72, 144)
    ref = floquet_stability(system, steps=2 * steps[-1], integrator=integrator).lag_damping
    errors = [abs(floquet_stability(system, steps=s, integrator=integrator).lag_damping - ref)
              for s in steps]
    assert errors[-1] < 1e-5, errors
    # ~fourth order: halving the step divides the error by more than 8
    assert errors[0] > 8 * errors[1] or errors[1] < 1e-8, errors


def test_floquet_against_brute_force_time_integration(forward_system):
    """Prony fit of a lag perturbation integrated for 60 revs (DOP853) vs Floquet."""
    system = forward_system
    fl = floquet_stability(system)
    n = system.n_modes
    lag = system.coordinate_kinds.index(system.coordinate_kinds[0])  # lag 1 coordinate
    x0 = np.zeros(system.size)
    x0[n + lag] = 1.0
    revs = 60
    t_eval = 2 * np.pi * np.arange(revs + 1)
    sol = solve_ivp(lambda t, x: system.interpolate(np.array([t]))[0] @ x, (0, t_eval[-1]), x0,
                    method="DOP853", t_eval=t_eval, rtol=1e-11, atol=1e-13)
    y = sol.y[lag, 4:]  # once per rev, after the well-damped modes have gone
    order = 6
    rows = np.array([y[k:k + order][::-1] for k in range(len(y) - order)])
    coef, *_ = np.linalg.lstsq(rows, y[order:], rcond=None)
    roots = np.roots(np.concatenate([[1.0], -coef]))
    target = fl.multipliers[fl.index("lag 1")]
    z = roots[np.argmin(np.abs(roots - target))]
    brute = -np.log(abs(z)) / (2 * np.pi)
    assert brute == pytest.approx(fl.lag_damping, abs=1e-3)
    assert abs(brute - fl.lag_damping) < 1e-4  # measured agreement, much tighter than required
