"""Trim with the steady Peters–He inflow: the finite-state inflow of the trimmed loads.

Pitt–Peters's steady states follow from the hub loads alone (C_T, C_L, C_M: two more trim
unknowns, ``trim.solver``). Peters–He's states are driven by the generalized loads of the
whole lift distribution,

    tau_j^r = (N / pi) < int F(r, psi) phi_j^r(r) (cos, sin)(r psi) dr > / rho
              (N / (2 pi) for r = 0),

<.> the mean over a revolution of the blade's periodic response (each blade carries the
same periodic lift, shifted by 2 pi / N, so the time mean of the N-blade sum is N times
one blade's harmonic), F the aerodynamic force per unit span normal to the disk. So the
trim iterates: trim at a prescribed inflow (the states held fixed, the freestream
mu tan(alpha_s) following the trim's tilt), the generalized loads of that trim's
response, their steady states with the nonlinear mass flow
(``inflow.dynamic.peters_he_steady_state``), until the states repeat. At the fixed point
the trim and the inflow are consistent; the states are Anderson-mixed.

The start is a trim with another steady inflow (Drees by default).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import cast

import numpy as np
from numpy.typing import NDArray

from rotorelastic.errors import InputError, SolutionError
from rotorelastic.inflow import Drees, PittPetersSteady
from rotorelastic.inflow.dynamic import (
    PetersHeDistribution,
    PetersHeInflow,
    PetersHeStates,
    peters_he_shape,
    peters_he_states,
    peters_he_steady_state,
)
from rotorelastic.numerics import anderson
from rotorelastic.rotor import RotorModel, aero_loads, expand
from rotorelastic.rotor.inflow import normal_force
from rotorelastic.trim.solver import (
    OuterIteration,
    SteadyModel,
    Target,
    TrimSettings,
    TrimSolution,
    newton_trim,
)

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class PrescribedInflow:
    """A steady induced inflow held fixed through a trim; the freestream mu tan(alpha_s)
    follows the trim's shaft tilt (a steady inflow model of ``trim.solver.newton_trim``)."""

    inflow: PetersHeInflow

    def distribution(self, thrust_coefficient: float, advance_ratio: float = 0.0,
                     shaft_tilt: float = 0.0) -> PetersHeDistribution:
        """The held inflow at mu (-) and alpha_s (rad); the thrust is not used."""
        return PetersHeDistribution(self.inflow, advance_ratio * math.tan(shaft_tilt))


def generalized_loads(rotor: RotorModel, solution: TrimSolution, states: PetersHeStates,
                      azimuths: int = 36) -> tuple[FloatArray, FloatArray]:
    """(tau^c, tau^s) of the trimmed response's lift over the disk (see the module)."""
    resp = solution.response
    psi = np.arange(azimuths) * 2 * np.pi / azimuths
    r, rd = resp.solution.evaluate(psi)
    state = expand(rotor, resp.controls, psi, r, rd)
    loads = aero_loads(rotor, resp.controls, resp.flight, state)
    fz = normal_force(rotor, loads.section)  # (nq, ne, ng)
    radius = rotor.stations
    scale = rotor.blades / (math.pi * rotor.air_density)

    def tau(m: int, j: int, trig) -> float:
        span = np.einsum("qeg,eg->q", fz, peters_he_shape(m, j, radius))
        return scale * (0.5 if m == 0 else 1.0) * float(np.mean(span * trig(m * psi)))

    tc = np.array([tau(m, j, np.cos) for m, j in states.cosine])
    ts = np.array([tau(m, j, np.sin) for m, j in states.sine])
    return tc, ts


def peters_he_trim(
    rotor: RotorModel,
    advance_ratio: float,
    target: Target,
    settings: TrimSettings = TrimSettings(),  # noqa: B008 (frozen, immutable default)
    start: SteadyModel | None = None,
    harmonics: int = 4,
    max_radial: int | None = None,
    tol: float = 1e-8,
    max_iterations: int = 30,
    initial: NDArray | None = None,
) -> TrimSolution:
    """Trim with the steady Peters–He inflow of the trimmed loads (see the module).

    Parameters
    ----------
    rotor, advance_ratio, target, settings
        As ``trim.solver.newton_trim``.
    start : Drees, UniformMomentum or PittPetersSteady
        The inflow of the starting trim (Drees if None).
    harmonics, max_radial : int
        The Peters–He states (``inflow.dynamic.peters_he_states``).
    tol : float
        On the largest change of a state, relative to the mean induced inflow.
    initial : ndarray, optional
        Trim variables to start the first trim from (``start``'s layout).

    Returns
    -------
    TrimSolution
        The last trim (at the converged inflow); its ``outer`` holds the steady states,
        the trims at prescribed inflow after the start and the change of the states per
        iteration.

    Raises
    ------
    TrimError
        If a trim fails.
    SolutionError
        If the iteration does not settle in ``max_iterations``.
    """
    states = peters_he_states(harmonics, max_radial)
    start = Drees() if start is None else start
    if isinstance(start, PrescribedInflow):
        raise InputError("start", "PrescribedInflow", "the starting inflow model")
    mu = float(advance_ratio)
    first = newton_trim(rotor, mu, target, settings, start, initial=initial)
    solution = first
    # start the held-inflow trims where the first one ended (same layout without moments)
    size = len(solution.variable_history[-1]) - (2 if isinstance(start, PittPetersSteady) else 0)
    initial = np.asarray(solution.variable_history[-1][:size], dtype=float)
    x = None
    inputs: list[FloatArray] = []
    outputs: list[FloatArray] = []
    history: list[float] = []
    for it in range(1, max_iterations + 1):
        tc, ts = generalized_loads(rotor, solution, states)
        inflow = peters_he_steady_state(states, tc, ts, solution.flight.advance_ratio,
                                        solution.flight.shaft_tilt)
        new = np.concatenate([inflow.cosine, inflow.sine])
        if x is not None:
            change = float(np.abs(new - x).max())
            history.append(change)
            if change <= tol * abs(float(inflow.cosine[0])):
                outer = OuterIteration("peters-he", it - 1, tuple(history), first,
                                       inflow=inflow)
                return replace(solution, outer=outer)
            inputs.append(x)
            outputs.append(new)
            new = anderson(inputs[-4:], outputs[-4:])
        x = new
        nc = len(states.cosine)
        held = PrescribedInflow(PetersHeInflow(states, x[:nc], x[nc:], inflow.flow))
        solution = newton_trim(rotor, mu, target, settings, cast(Drees, held),
                               initial=initial, warm_start=solution)
        initial = solution.variable_history[-1]
    raise SolutionError(f"Peters–He trim did not settle in {max_iterations} trims "
                        f"(last change {history[-1]:.3g})" if history else
                        "Peters–He trim did not settle", tuple(history))


__all__ = [
    "PrescribedInflow",
    "generalized_loads",
    "peters_he_trim",
]
