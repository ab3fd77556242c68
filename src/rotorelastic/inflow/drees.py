"""Linear inflow distributions over the disk: uniform, Drees (1949) and steady Pitt–Peters.

::

    lambda(r, psi) = mu tan(alpha_s) + lambda_0 (1 + k_x r cos psi + k_y r sin psi)

with lambda_0 the uniform momentum induced inflow, r the radial station (by R) and psi
the azimuth (zero over the tail). Drees's coefficients, with the wake skew angle
chi = atan(mu / lambda)::

    k_x = (4/3) (1 - cos chi - 1.8 mu^2) / sin chi,     k_y = -2 mu

References
----------
Drees, J. M., "A theory of airflow through rotors and its application to some helicopter
problems", J. Helicopter Association of Great Britain 3(2), 1949, 79-104.
Leishman, J. G., *Principles of Helicopter Aerodynamics*, 2nd ed., 2006, Sec. 3.4,
Table 3.1.

The steady inflow models a trim can choose (:class:`SteadyInflow`, objects with a
``distribution`` method):

* :class:`Drees`: Glauert momentum with Drees's gradients (the default);
* :class:`UniformMomentum`: Glauert momentum, no gradients;
* :class:`PittPetersSteady`: the steady Pitt–Peters states (lambda_0, lambda_1s,
  lambda_1c) of :func:`~rotorelastic.inflow.dynamic.pitt_peters_steady` for the rotor's
  thrust and aerodynamic hub roll and pitch moments C_L (advancing side down) and C_M
  (nose up); ``uses_moments`` tells a trim to supply them. In hover at zero moments it
  is Glauert's momentum inflow; in forward flight its k_x = lambda_1c / lambda_0 for
  moment-free loads is (15 pi / 32) tan(chi / 2) (Pitt & Peters 1981, Peters & HaQuang
  1988).

Every distribution satisfies :class:`InducedInflow` (what ``rotor.Flight`` takes).
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass
from typing import ClassVar, Protocol, runtime_checkable

import numpy as np
from numpy.typing import ArrayLike, NDArray

from rotorelastic.errors import InputError
from rotorelastic.inflow.dynamic import PittPetersInflow, pitt_peters_steady
from rotorelastic.inflow.momentum import MomentumInflow, momentum_inflow


@runtime_checkable
class InducedInflow(Protocol):
    """An inflow over the disk as the rotor's aerodynamics read it (ratios by Omega R, -).

    ``freestream`` is mu tan(alpha_s), ``induced`` the mean induced inflow lambda_0,
    ``k_x`` and ``k_y`` the first-harmonic gradients by lambda_0 (r cos psi, r sin psi),
    ``induced_at(r, psi)`` lambda_i at radial stations r (by R) and azimuths psi (rad).
    :class:`LinearInflow` and :class:`~rotorelastic.inflow.dynamic.PittPetersInflow` are
    two.
    """

    @property
    def freestream(self) -> float: ...

    @property
    def induced(self) -> float: ...

    @property
    def k_x(self) -> float: ...

    @property
    def k_y(self) -> float: ...

    def induced_at(self, r: ArrayLike, psi: ArrayLike) -> NDArray[np.float64]: ...


@dataclass(frozen=True)
class LinearInflow:
    """A first-harmonic linear inflow distribution (ratios by Omega R, -).

    Attributes
    ----------
    freestream : float
        mu tan(alpha_s).
    induced : float
        lambda_0, the mean induced inflow.
    k_x, k_y : float
        Longitudinal (cos psi) and lateral (sin psi) gradients.
    wake_skew : float
        chi (rad).
    momentum : MomentumInflow
        The momentum solution it was built from.
    """

    freestream: float
    induced: float
    k_x: float
    k_y: float
    wake_skew: float
    momentum: MomentumInflow

    def induced_at(self, r: ArrayLike, psi: ArrayLike) -> NDArray[np.float64]:
        """lambda_i(r, psi) (-); r by R, psi (rad)."""
        r = np.asarray(r, dtype=float)
        psi = np.asarray(psi, dtype=float)
        return self.induced * (1.0 + self.k_x * r * np.cos(psi) + self.k_y * r * np.sin(psi))

    def __call__(self, r: ArrayLike, psi: ArrayLike) -> NDArray[np.float64]:
        """Total inflow ratio lambda(r, psi) (-)."""
        return self.freestream + self.induced_at(r, psi)


def drees_coefficients(advance_ratio: float, total_inflow: float) -> tuple[float, float, float]:
    """(k_x, k_y, chi) of Drees (1949) for mu (-) and total inflow lambda (-).

    At mu = 0 (chi = 0) the limit k_x = 0 is returned.
    """
    mu, lam = float(advance_ratio), float(total_inflow)
    if not (math.isfinite(mu) and mu >= 0.0 and math.isfinite(lam)):
        raise InputError("advance_ratio/total_inflow", (mu, lam), "finite mu >= 0 and lambda")
    chi = math.atan2(mu, lam)
    if mu == 0.0 or math.sin(chi) == 0.0:
        kx = 0.0
    else:
        kx = (4.0 / 3.0) * (1.0 - math.cos(chi) - 1.8 * mu * mu) / math.sin(chi)
    return kx, -2.0 * mu, chi


@dataclass(frozen=True)
class UniformMomentum:
    """Uniform Glauert momentum inflow (no gradients)."""

    uses_moments: ClassVar[bool] = False

    def distribution(
        self, thrust_coefficient: float, advance_ratio: float = 0.0, shaft_tilt: float = 0.0
    ) -> LinearInflow:
        """The uniform inflow for C_T (-), mu (-) and shaft tilt (rad)."""
        m = momentum_inflow(thrust_coefficient, advance_ratio, shaft_tilt)
        return LinearInflow(m.freestream, m.induced, 0.0, 0.0, m.wake_skew, m)


@dataclass(frozen=True)
class Drees:
    """Glauert momentum inflow with the Drees linear distribution."""

    uses_moments: ClassVar[bool] = False

    def distribution(
        self, thrust_coefficient: float, advance_ratio: float = 0.0, shaft_tilt: float = 0.0
    ) -> LinearInflow:
        """Drees inflow for C_T (-), mu (-) and shaft tilt (rad)."""
        m = momentum_inflow(thrust_coefficient, advance_ratio, shaft_tilt)
        kx, ky, chi = drees_coefficients(m.advance_ratio, m.total)
        return LinearInflow(m.freestream, m.induced, kx, ky, chi, m)


@dataclass(frozen=True)
class PittPetersSteady:
    """Steady Pitt–Peters inflow from the rotor's thrust and aerodynamic hub moments.

    The states solve [V] Lt(chi)^-1 x = (C_T, C_L, C_M) with the nonlinear mass flow
    (:func:`~rotorelastic.inflow.dynamic.pitt_peters_steady`); C_L is positive advancing
    side down, C_M nose up, both by rho pi R^3 (Omega R)^2.
    """

    uses_moments: ClassVar[bool] = True

    def distribution(
        self,
        thrust_coefficient: float,
        advance_ratio: float = 0.0,
        shaft_tilt: float = 0.0,
        roll_coefficient: float = 0.0,
        pitch_coefficient: float = 0.0,
    ) -> PittPetersInflow:
        """The steady states for C_T > 0 (-), mu (-), alpha_s (rad), C_L and C_M (-)."""
        return pitt_peters_steady(
            thrust_coefficient, roll_coefficient, pitch_coefficient, advance_ratio, shaft_tilt
        )


class SteadyInflow(enum.Enum):
    """The steady inflow model of a trim and its periodic response (case file
    ``flight.inflow``, ``--inflow``)."""

    DREES = "drees"
    UNIFORM = "uniform"
    PITT_PETERS = "pitt-peters"
    PETERS_HE = "peters-he"
    """The steady Peters–He states of the trimmed lift distribution: an iteration of
    trims (``trim.finite_state``), not a distribution of the hub loads alone."""

    def model(self) -> Drees | UniformMomentum | PittPetersSteady:
        """The inflow object of this choice (not for Peters–He: see
        ``trim.trim`` with ``Models(inflow="peters-he")``)."""
        if self is SteadyInflow.PETERS_HE:
            raise InputError("inflow", self.value,
                             "drees, uniform or pitt-peters as a trim's inflow model; "
                             "Peters–He iterates trims (trim.trim with the Peters–He "
                             "inflow of Models)")
        if self is SteadyInflow.UNIFORM:
            return UniformMomentum()
        if self is SteadyInflow.PITT_PETERS:
            return PittPetersSteady()
        return Drees()
