"""Trim with unsteady (Leishman–Beddoes) loads, by load correction.

The quasi-steady trim, then the blade response, the trim variables and the load
correction (``response.unsteady.load_correction``: LB minus QS loads, on the blade's
equations and on the hub loads) moved together, one chord step at a time
(:func:`_chord_iteration`), until a step changes the trim variables and the response by
less than ``SETTLE * tol``; the trim that settles the iteration is then solved to
``TrimSettings.tol`` with the correction of the last response. At the fixed point the
trimmed response satisfies the blade equations with the LB loads of its own motion, and
the vehicle (or the balance) is in equilibrium with the LB hub loads. With dynamic stall
(``aero.stall`` set) each correction is the dynamic-stall loads of the response (the
separated-flow states marched to their periodic solution for it) minus the quasi-steady
ones.

Why chord steps and not a trim per correction. The correction's fixed point contracts by
about 0.5-0.7 per correction in many directions at once: on the model rotor at mu = 0.35,
C_T/sigma = 0.08, the map of the nodal response (one time-FE step on the quasi-steady
Jacobian with the correction of its own motion) has some twenty eigenvalues of modulus
0.4 to 0.67 spread over every phase (finite differences in the 192 nodal values; mostly
flap 1 at several harmonics), which secant mixing of a few corrections does not shorten
(Anderson of depth 3 to 14 on the correction: 15 to 13 corrections). A trim converged
for each correction (about four blade responses) only to take the next such step bought
nothing; a chord step costs one correction, one time-FE step and the trim residual of the
stepped response. Measured there (one BLAS thread, process time, medians of five,
interleaved in one process on a loaded machine): the unsteady trim 1.45 s -> 0.71 s (15
corrected trims -> 15 chord steps and the settling trim), its trim variables within
2.4e-8 rad of the fixed point solved to 1e-10 (the trims per correction: 1.1e-6). Nor
does a chord step solve the corrected blade equations, which need not have a root where
the analytic airfoil's lift jumps (``stability.unsteady``): the full-scale negative
pitch-lag rotor at mu = 0.35, C_T/sigma = 0.10 (wind tunnel, drag-balance tilt), where
the trims per correction two-cycled, settles in 21 steps.

References
----------
Leishman, J. G., Beddoes, T. S., J. American Helicopter Society 34(3), 1989, 3-17.
Walker, H. F., Ni, P., SIAM J. Numerical Analysis 49(4), 2011, 1715-1735 (Anderson).
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
from numpy.typing import NDArray

from rotorelastic.errors import InputError, SolutionError
from rotorelastic.inflow.drees import Drees
from rotorelastic.numerics import anderson
from rotorelastic.response.timefe import PeriodicSolution
from rotorelastic.response.unsteady import correction_of, correction_values
from rotorelastic.rotor import Controls, RotorModel
from rotorelastic.rotor.unsteady import UnsteadyAero
from rotorelastic.trim.solver import (
    OuterIteration,
    SteadyModel,
    Target,
    TrimError,
    TrimFailure,
    TrimSettings,
    TrimSolution,
    _Problem,
    newton_trim,
)

DIVERGED = 100.0
"""A chord step this many times the smallest before it ends the iteration (diverging)."""

SETTLE = 0.25
"""The chord steps stop at steps of ``SETTLE * tol``: a step of an iteration contracting by
rho leaves about rho / (1 - rho) such steps to the fixed point, within ``tol`` for rho up
to 0.8."""


def unsteady_trim(
    rotor: RotorModel,
    aero: UnsteadyAero,
    advance_ratio: float,
    target: Target,
    settings: TrimSettings = TrimSettings(),  # noqa: B008 (frozen, immutable default)
    inflow: SteadyModel | None = None,
    initial: NDArray | None = None,
    tol: float = 1e-6,
    max_iterations: int = 60,
) -> TrimSolution:
    """The load-correction trim (see the module).

    Parameters
    ----------
    tol : float
        The trim variables' tolerance (rad; C_T scaled by C_W): the chord steps stop at a
        step of at most ``SETTLE * tol`` in the trim variables and in the nodal response
        (relative to max(1, max |r|)).
    max_iterations : int
        Corrections after the quasi-steady trim (chord steps, and the corrected trim
        where the start kept no Jacobian).

    Returns
    -------
    TrimSolution
        The trim whose blade response and hub loads carry the load correction of its own
        response; its ``outer`` holds the quasi-steady start, the last correction and
        the change of the trim variables per correction (the Newton step of a chord
        step).

    Raises
    ------
    SolutionError
        If the iteration does not settle in ``max_iterations``, diverges (a step
        ``DIVERGED`` times the smallest, or an iterate outside the section loads' range);
        a ``TrimError`` of a trim as it is, or of the collective leaving
        ``settings.max_collective``.
    """
    qs = newton_trim(rotor, advance_ratio, target, settings, inflow, initial=initial)
    sol, history = qs, []
    restart = qs.restart
    if restart is None or restart.jacobian is None or restart.sensitivity is None:
        # a start trimmed without a Newton step (given its own trim): one corrected trim
        # forms the Jacobian and the linear responses the chord steps take
        values = correction_values(rotor, aero, qs.controls, qs.flight, qs.response.solution)
        correction = correction_of(values, aero.grid)
        sol = newton_trim(rotor, advance_ratio, target, settings, inflow,
                          initial=qs.variable_history[-1], correction=correction,
                          warm_start=qs)
        history.append(float(np.abs(sol.variable_history[-1]
                                    - qs.variable_history[-1]).max()))
    if not history or history[-1] > tol:
        values, x, nodal, steps = _chord_iteration(rotor, aero, advance_ratio, target,
                                                   settings, inflow, sol, tol,
                                                   max_iterations - len(history))
        history.extend(steps)
        correction = correction_of(values, aero.grid)
        assert sol.restart is not None  # checked by _chord_iteration
        start = replace(sol, restart=replace(sol.restart, x=x, nodal=nodal))
        sol = newton_trim(rotor, advance_ratio, target, settings, inflow, initial=x,
                          correction=correction, warm_start=start)
    outer = OuterIteration("load-correction", len(history), tuple(history), qs, correction)
    return replace(sol, outer=outer)


def _chord_iteration(rotor: RotorModel, aero: UnsteadyAero, advance_ratio: float,
                     target: Target, settings: TrimSettings, inflow: SteadyModel | None,
                     start: TrimSolution, tol: float, max_iterations: int):
    """Blade response, trim variables and correction moved together from a trim (the
    quasi-steady one, or the corrected one where that kept no Jacobian).

    Each step takes the correction of the current response r at the trim variables x,
    one time-FE step of the corrected blade equations from r on the factorized
    quasi-steady Jacobian (``trim.solver``'s linear response) and the trim residual R of
    the stepped response, the Newton step dx = -J^-1 R on the start's (Broyden-updated)
    trim Jacobian, and the stepped response moved along the start's linear responses to
    the trim variables; (r, x) are Anderson-mixed (depth ``aero.anderson``).

    Returns
    -------
    (values, x, nodal, history)
        The last ``correction_values`` vector, the trim variables and nodal response to
        start the settling trim from, and the largest change of the trim variables per
        step.
    """
    restart = start.restart
    if restart is None or restart.jacobian is None or restart.sensitivity is None:
        raise SolutionError("unsteady trim: the starting trim kept no Jacobian to step with")
    problem = _Problem(rotor, advance_ratio, target, settings,
                       Drees() if inflow is None else inflow)
    problem.factor, problem.sensitivity = restart.factor, restart.sensitivity
    jacobian = restart.jacobian
    x = np.array(start.variable_history[-1], dtype=float)
    nodal = np.array(start.response.solution.nodal, dtype=float)
    size = nodal.size
    history: list[float] = []
    inputs: list[NDArray] = []
    outputs: list[NDArray] = []
    for _ in range(max_iterations):
        if abs(x[0]) > settings.max_collective:
            raise TrimError(TrimFailure.STALL, "unsteady trim: the collective left "
                            f"+-{math.degrees(settings.max_collective):.0f} deg (stall)",
                            tuple(history), dict(zip(start.variable_names, map(float, x),
                                                     strict=True)))
        controls = Controls(float(x[0]), float(x[1]), float(x[2]))
        try:
            values = correction_values(rotor, aero, controls, problem.flight(x),
                                       PeriodicSolution(settings.mesh, nodal, True, 0))
            problem.correction = correction_of(values, aero.grid)
            problem.nodal = nodal
            ev = problem.linear(x)
        except InputError as exc:  # a diverging iterate (a section's Mach number past 1)
            raise SolutionError(f"unsteady trim did not settle: a chord step left the "
                                f"section loads' range ({exc.field}: {exc.allowed})",
                                tuple(history)) from None
        step = np.linalg.solve(jacobian, -ev.residual)
        stepped = ev.response.solution.nodal + np.tensordot(step, problem.sensitivity, axes=1)
        change = float(np.abs(step).max())
        history.append(change)
        if not (np.isfinite(change) and np.all(np.isfinite(stepped))):
            raise SolutionError("unsteady trim: a chord step is not finite", tuple(history))
        if change > DIVERGED * min(history):
            raise SolutionError(f"unsteady trim did not settle: the chord steps diverge "
                                f"(step {change:.3g}, smallest {min(history):.3g})",
                                tuple(history))
        moved = float(np.abs(stepped - nodal).max())
        if (change <= SETTLE * tol
                and moved <= SETTLE * tol * max(1.0, float(np.abs(stepped).max()))):
            return values, x + step, stepped, history
        inputs.append(np.concatenate([nodal.ravel(), x]))
        outputs.append(np.concatenate([stepped.ravel(), x + step]))
        mixed = anderson(inputs[-aero.anderson - 1:], outputs[-aero.anderson - 1:])
        nodal, x = mixed[:size].reshape(nodal.shape), mixed[size:]
    raise SolutionError(f"unsteady trim did not settle (last change {history[-1]:.3g})",
                        tuple(history))


__all__ = ["unsteady_trim"]
