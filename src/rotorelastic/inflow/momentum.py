"""Uniform momentum inflow (Glauert) for a rotor in hover and forward flight.

Glauert's momentum equation for the total inflow ratio lambda (positive down through
the disk, by Omega R), with the shaft (disk) tilted forward by alpha_s::

    lambda = mu tan(alpha_s) + lambda_i,     lambda_i = C_T / (2 sqrt(mu^2 + lambda^2))

solved for lambda_i by bracketed root finding (scipy's Brent method). In hover
lambda = sqrt(C_T / 2); at high advance ratio lambda_i -> C_T / (2 mu).

References
----------
Glauert, H., "A general theory of the autogyro", ARC R&M 1111, 1926.
Leishman, J. G., *Principles of Helicopter Aerodynamics*, 2nd ed., 2006, Sec. 2.14.
Johnson, W., *Helicopter Theory*, 1980, Sec. 4.1.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from rotorelastic.errors import InputError, SolutionError
from rotorelastic.numerics import brentq


@dataclass(frozen=True)
class MomentumInflow:
    """Solution of Glauert's momentum equation (all ratios by Omega R, -).

    Attributes
    ----------
    total : float
        lambda, total inflow ratio (positive down).
    induced : float
        lambda_i, induced inflow ratio.
    freestream : float
        mu tan(alpha_s), the free-stream part.
    thrust_coefficient, advance_ratio, shaft_tilt : float
        The inputs (C_T, mu, alpha_s in rad).
    wake_skew : float
        chi = atan2(mu, lambda) (rad).
    dlambda_dthrust, dlambda_dmu : float
        Sensitivities of lambda to C_T and mu (implicit differentiation).
    residual : float
        Residual of the momentum equation at the solution.
    """

    total: float
    induced: float
    freestream: float
    thrust_coefficient: float
    advance_ratio: float
    shaft_tilt: float
    wake_skew: float
    dlambda_dthrust: float
    dlambda_dmu: float
    residual: float


def _check(thrust_coefficient: float, advance_ratio: float, shaft_tilt: float) -> None:
    if not math.isfinite(thrust_coefficient):
        raise InputError("thrust_coefficient", thrust_coefficient, "a finite C_T")
    if not (math.isfinite(advance_ratio) and advance_ratio >= 0.0):
        raise InputError("advance_ratio", advance_ratio, "a finite advance ratio mu >= 0")
    if not abs(shaft_tilt) < 0.5 * math.pi:
        raise InputError("shaft_tilt", shaft_tilt, "a shaft tilt between -pi/2 and pi/2 rad")


def momentum_inflow(
    thrust_coefficient: float,
    advance_ratio: float = 0.0,
    shaft_tilt: float = 0.0,
    xtol: float = 1e-14,
) -> MomentumInflow:
    """Uniform inflow ratio from Glauert's momentum theory.

    Parameters
    ----------
    thrust_coefficient : float
        C_T = T / (rho pi R^2 (Omega R)^2) (-); negative thrust gives negative lambda_i.
    advance_ratio : float
        mu = V cos(alpha_s) / (Omega R) (-).
    shaft_tilt : float
        alpha_s, positive forward (nose down) (rad).
    xtol : float
        Absolute tolerance on lambda_i (-).

    Returns
    -------
    MomentumInflow
    """
    _check(thrust_coefficient, advance_ratio, shaft_tilt)
    ct, mu = float(thrust_coefficient), float(advance_ratio)
    lam_fs = mu * math.tan(shaft_tilt)
    sign = 1.0 if ct >= 0.0 else -1.0
    act = abs(ct)

    def g(li: float) -> float:
        # lambda_i - C_T / (2 sqrt(mu^2 + lambda^2)) for the thrust's sign
        lam = lam_fs + sign * li
        return li - act / (2.0 * math.hypot(mu, lam))

    if act == 0.0:
        li = 0.0
    else:
        s = math.sqrt(act / 2.0)
        # bracket: at lambda_i = s + max(0, -lambda_fs) the total inflow is at least s, so
        # g >= s - C_T / (2 s) = 0; and g(C_T / (2 mu)) >= 0 in forward flight
        upper = s * (1.0 + 1e-9) + max(0.0, -sign * lam_fs)
        if mu > 0.0:
            upper = min(upper, act / (2.0 * mu) * (1.0 + 1e-9))
        lower = 0.0 if math.hypot(mu, lam_fs) > 0.0 else 1e-6 * s
        if not (g(lower) < 0.0 <= g(upper)):  # pragma: no cover - bracket is guaranteed
            raise SolutionError("momentum inflow: root not bracketed", last=(lower, upper))
        li = sign * brentq(g, lower, upper, xtol=xtol, rtol=1e-15, maxiter=500)
    lam = lam_fs + li
    v = math.hypot(mu, lam)
    if v == 0.0:
        d_ct = math.inf
        d_mu = 0.0
    else:
        f_lam = 1.0 + ct * lam / (2.0 * v**3)
        f_ct = -1.0 / (2.0 * v)
        f_mu = -math.tan(shaft_tilt) + ct * mu / (2.0 * v**3)
        d_ct = -f_ct / f_lam
        d_mu = -f_mu / f_lam
    residual = lam - lam_fs - (ct / (2.0 * v) if v > 0.0 else 0.0)
    return MomentumInflow(
        total=lam,
        induced=li,
        freestream=lam_fs,
        thrust_coefficient=ct,
        advance_ratio=mu,
        shaft_tilt=float(shaft_tilt),
        wake_skew=math.atan2(mu, lam),
        dlambda_dthrust=d_ct,
        dlambda_dmu=d_mu,
        residual=residual,
    )
