"""Time finite elements: periodic solutions against time marching, and convergence rates.

Method of comparison (DESIGN.md's validation plan): an independent time-marching solution
of the same equations (scipy's DOP853 at tolerance 1e-12), integrated over 60 periods
until the transient has decayed (damping 0.3 gives e^-56 by then), is the reference.
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from rotorelastic.errors import SolutionError
from rotorelastic.response.timefe import TimeMesh, periodic_response

C, W2, E, NL = 0.3, 1.7, 0.4, 0.5


def force(psi, q, qd):
    """Two coupled oscillators, periodic stiffness, cubic spring, harmonic forcing."""
    k = (W2 + E * np.cos(psi))[:, None]
    g = np.empty_like(q)
    g[:, 0] = C * qd[:, 0] + k[:, 0] * q[:, 0] + NL * q[:, 0] ** 3 + 0.2 * q[:, 1]
    g[:, 0] -= np.cos(psi) + np.sin(2 * psi)
    g[:, 1] = 0.5 * C * qd[:, 1] + 3.0 * q[:, 1] + 0.2 * q[:, 0] - 0.3 * np.sin(psi)
    return g


def jacobian(psi, q, qd):
    n = psi.size
    jq = np.zeros((n, 2, 2))
    jq[:, 0, 0] = W2 + E * np.cos(psi) + 3 * NL * q[:, 0] ** 2
    jq[:, 0, 1] = 0.2
    jq[:, 1, 0] = 0.2
    jq[:, 1, 1] = 3.0
    jqd = np.zeros((n, 2, 2))
    jqd[:, 0, 0] = C
    jqd[:, 1, 1] = 0.5 * C
    return jq, jqd


@pytest.fixture(scope="module")
def marched():
    def rhs(t, y):
        q, qd = y[None, :2], y[None, 2:]
        return np.concatenate([y[2:], -force(np.array([t]), q, qd)[0]])

    periods = 60
    sol = solve_ivp(
        rhs,
        (0, 2 * np.pi * periods),
        np.zeros(4),
        method="DOP853",
        rtol=1e-12,
        atol=1e-13,
        dense_output=True,
    )
    ts = np.linspace(0, 2 * np.pi, 97)
    return ts, sol.sol(2 * np.pi * (periods - 1) + ts)[:2].T


def test_matches_time_marching(marched):
    ts, ref = marched
    sol = periodic_response(np.eye(2), force, TimeMesh(12, 6), jacobian=jacobian)
    q, _ = sol.evaluate(ts)
    assert sol.converged and sol.iterations <= 8
    # 12 elements of order 6: measured 3.4e-7 against an amplitude of ~0.7.
    assert np.abs(q - ref).max() < 1e-6


@pytest.mark.parametrize("order", [2, 3, 4])
def test_convergence_rate_in_elements(marched, order):
    """Error falls as h^(p+1) with the number of elements.

    The rate is fitted over 8, 16 and 32 elements; 0.3 allows for the pre-asymptotic
    range (measured 3.25, 4.45, 4.81 for p = 2, 3, 4).
    """
    ts, ref = marched
    counts = np.array([8, 16, 32])
    errors = []
    for ne in counts:
        sol = periodic_response(np.eye(2), force, TimeMesh(int(ne), order), jacobian=jacobian)
        errors.append(np.abs(sol.evaluate(ts)[0] - ref).max())
    rate = -np.polyfit(np.log(counts), np.log(errors), 1)[0]
    assert rate > order + 1 - 0.3, (order, errors, rate)


def test_default_mesh_of_the_paper(marched):
    """Six elements of 4th order (the seed's choice): error measured and bounded."""
    ts, ref = marched
    sol = periodic_response(np.eye(2), force, TimeMesh(), jacobian=jacobian)
    assert np.abs(sol.evaluate(ts)[0] - ref).max() < 2e-3


def test_difference_jacobian_gives_same_solution():
    exact = periodic_response(np.eye(2), force, TimeMesh(6, 4), jacobian=jacobian)
    approx = periodic_response(np.eye(2), force, TimeMesh(6, 4))
    np.testing.assert_allclose(approx.nodal, exact.nodal, atol=1e-9)
    # Newton with the exact Jacobian converges quadratically: over the last steps the
    # residual falls at least as its square (measured ratios h[k+1] / h[k]^2 of 0.3-2).
    tail = exact.residual_history[-4:]
    assert all(b <= 5 * a**2 for a, b in itertools.pairwise(tail)), tail


def test_failure_keeps_history_and_iterate():
    with pytest.raises(SolutionError) as info:
        periodic_response(np.eye(2), force, TimeMesh(6, 4), jacobian=jacobian, max_iterations=1)
    assert len(info.value.history) == 1 and info.value.last.shape == (24, 2)


def test_a_newton_cycle_fails_when_it_repeats():
    """g(q) = q^3 - 2 q + 2 with no mass: from q = 0 every node takes scalar Newton's
    steps, which go round the two-cycle 0 -> 1 -> 0 for ever; the solve fails when three
    periods of residuals repeat, not after ``max_iterations``."""
    cubic = lambda psi, q, qd: q**3 - 2.0 * q + 2.0  # noqa: E731
    slope = lambda psi, q, qd: ((3.0 * q**2 - 2.0)[..., None], np.zeros((*q.shape, 1)))  # noqa: E731
    with pytest.raises(SolutionError, match="cycles") as info:
        periodic_response(np.zeros((1, 1)), cubic, TimeMesh(2, 3), jacobian=slope)
    history = info.value.history
    assert len(history) == 6 and history[0] == pytest.approx(history[2], rel=1e-12)


def test_single_element_periodicity():
    """One element joins its last node to its first."""
    f = lambda psi, q, qd: 0.5 * qd + 2.0 * q - np.cos(psi)[:, None]  # noqa: E731
    sol = periodic_response(np.eye(1), f, TimeMesh(1, 10))
    ts = np.linspace(0, 2 * np.pi, 9)
    # exact: q = A cos psi + B sin psi with (2 - 1) A + 0.5 B = 1, (2 - 1) B - 0.5 A = 0
    a, b = np.linalg.solve([[1.0, 0.5], [-0.5, 1.0]], [1.0, 0.0])
    assert np.abs(sol.evaluate(ts)[0][:, 0] - (a * np.cos(ts) + b * np.sin(ts))).max() < 1e-5


def test_one_newton_step_is_the_neighbouring_solution_to_second_order():
    """``newton_step`` from the converged solution at forcing amplitude 1, on its exact
    Jacobian, reaches the converged solution at amplitude 1 + h with an error of order h^2
    (the cubic spring makes the problem nonlinear): relative to the change itself the
    error halves with h."""
    from rotorelastic.response.timefe import newton_step

    def forced(amplitude):
        def g(psi, q, qd):
            out = force(psi, q, qd)
            out[:, 0] -= (amplitude - 1.0) * np.cos(psi)
            return out
        return g

    mass = np.eye(2)
    base = periodic_response(mass, force, jacobian=jacobian, final_jacobian=True,
                             reuse_jacobian=True, tol=1e-13)
    errors = []
    for h in (1e-2, 5e-3, 2.5e-3):
        exact = periodic_response(mass, forced(1 + h), jacobian=jacobian, tol=1e-13).nodal
        step = newton_step(mass, forced(1 + h), base.mesh, base.nodal, base.factorization)
        errors.append(np.abs(step - exact).max() / np.abs(exact - base.nodal).max())
    rates = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert errors[0] < 1e-2 and np.all(np.abs(rates - 1.0) < 0.1), (errors, rates)
