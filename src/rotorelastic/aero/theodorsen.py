"""Theodorsen's incompressible unsteady thin-airfoil theory (exact frequency domain).

Lift deficiency function, k = omega b / V (b = semichord)::

    C(k) = H1^(2)(k) / [H1^(2)(k) + i H0^(2)(k)]

Harmonic motion of a flat plate, plunge h (positive down) and pitch alpha (nose up)
about an axis ``a`` semichords aft of midchord (Theodorsen 1935, Eqs. as in
Bisplinghoff, Ashley & Halfman 1955, Sec. 5-6)::

    L = pi rho b^2 (h'' + V alpha' - b a alpha'')
        + 2 pi rho V b C(k) [V alpha + h' + b (1/2 - a) alpha']
    M_a = pi rho b^2 [b a h'' - V b (1/2 - a) alpha' - b^2 (1/8 + a^2) alpha'']
        + 2 pi rho V b^2 (a + 1/2) C(k) [V alpha + h' + b (1/2 - a) alpha']

References
----------
Theodorsen, T., "General theory of aerodynamic instability and the mechanism of
flutter", NACA Report 496, 1935.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from rotorelastic.errors import InputError

ComplexArray = NDArray[np.complex128]


def theodorsen_function(k: ArrayLike) -> ComplexArray:
    """C(k) of Theodorsen (NACA Rep. 496) for reduced frequency k = omega b / V > 0 (-)."""
    kk = np.asarray(k, dtype=float)
    if np.any(kk <= 0.0):
        raise InputError("reduced_frequency", kk.tolist() if kk.ndim else float(kk), "k > 0")
    from scipy.special import hankel2  # on first use: a tenth of a second to import

    h1 = hankel2(1, kk)
    h0 = hankel2(0, kk)
    return h1 / (h1 + 1j * h0)


def harmonic_lift_pitch(
    k: ArrayLike, a: float = -0.5, circulatory_only: bool = False
) -> ComplexArray:
    """Complex C_L per radian of pitch amplitude, alpha = exp(i omega t), about axis ``a``.

    Parameters
    ----------
    k : array_like
        Reduced frequency omega b / V (-).
    a : float
        Pitch axis, semichords aft of midchord (-0.5 = quarter chord).
    circulatory_only : bool
        Keep only the C(k) term.
    """
    kk = np.asarray(k, dtype=float)
    ck = theodorsen_function(kk)
    ik = 1j * kk
    # lift / (rho V^2 b) with alpha' = i omega alpha -> i k (V/b)
    circ = 2.0 * np.pi * ck * (1.0 + (0.5 - a) * ik)
    if circulatory_only:
        return circ
    nc = np.pi * (ik - a * ik * ik)
    return circ + nc


def harmonic_lift_plunge(k: ArrayLike, circulatory_only: bool = False) -> ComplexArray:
    """Complex C_L per unit plunge amplitude h/b, h = b exp(i omega t), positive down."""
    kk = np.asarray(k, dtype=float)
    ck = theodorsen_function(kk)
    ik = 1j * kk
    circ = 2.0 * np.pi * ck * ik
    if circulatory_only:
        return circ
    return circ + np.pi * ik * ik


def harmonic_moment_pitch(k: ArrayLike, a: float = -0.5) -> ComplexArray:
    """Complex C_M about the pitch axis (nose up) per radian of pitch, c^2-based coefficient."""
    kk = np.asarray(k, dtype=float)
    ck = theodorsen_function(kk)
    ik = 1j * kk
    # M / (rho V^2 b^2), then C_M = M / (1/2 rho V^2 c^2) = M / (2 rho V^2 b^2)
    m = np.pi * (-(0.5 - a) * ik - (0.125 + a * a) * ik * ik) + 2.0 * np.pi * (a + 0.5) * ck * (
        1.0 + (0.5 - a) * ik
    )
    return 0.5 * m
