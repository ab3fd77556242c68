"""Linear static response of a uniform cantilever under tip loads.

Exact for a uniform Timoshenko beam with a fully coupled 6x6 section (small deflections,
no rotation): the resultants follow from statics, the generalized strains from the
section flexibility, and displacements from integrating them. Used to show the sign of
each elastic coupling (lag back -> pitch down, ...) and to compare with bench tests of
composite beams (bending slopes and twists under tip loads).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from rotorelastic.errors import InputError
from rotorelastic.frames import (
    BEND_FLAP,
    BEND_LAG,
    EXTENSION,
    SHEAR_CHORD,
    SHEAR_FLAP,
    TORSION,
)
from rotorelastic.section.properties import SectionProperties, ShearModel


@dataclass(frozen=True)
class TipResponse:
    """Tip displacements and rotations of the cantilever (m, rad)."""

    extension: float
    lag: float
    flap: float
    twist: float
    flap_slope: float
    lag_slope: float


def tip_response(
    section: SectionProperties,
    length: float,
    force: tuple[float, float, float] = (0.0, 0.0, 0.0),
    moment: tuple[float, float, float] = (0.0, 0.0, 0.0),
) -> TipResponse:
    """Tip response of a uniform cantilever, clamped at x = 0, loaded at x = ``length``.

    Parameters
    ----------
    section : SectionProperties
        Its ``stiffness`` is used; with ``ShearModel.NONE`` the shear strains are zero.
    length : float
        Beam length (m).
    force : tuple of float
        Tip force (F_x, F_y, F_z) (N): axial, chordwise (+ lead), flapwise (+ up).
    moment : tuple of float
        Tip moment (M_x, M_flap, M_lag) (N m) as work-conjugate resultants: M_x nose up,
        M_flap and M_lag as in ``rotorelastic.frames``.

    Returns
    -------
    TipResponse
        Bending slopes are the section rotations (beta_flap, beta_lag): for a shear-rigid
        beam they are w' and v'.
    """
    if not length > 0:
        raise InputError("length", length, "must be positive")
    fx, fy, fz = force
    mx, mf, ml = moment
    # Resultants T(x) = t0 + t1 x; with dM_flap/dx = -Q_zeta: M_flap = F_z (L - x) + M_f.
    t0 = np.zeros(6)
    t1 = np.zeros(6)
    t0[EXTENSION], t0[SHEAR_CHORD], t0[SHEAR_FLAP], t0[TORSION] = fx, fy, fz, mx
    t0[BEND_FLAP] = fz * length + mf
    t0[BEND_LAG] = fy * length + ml
    t1[BEND_FLAP] = -fz
    t1[BEND_LAG] = -fy
    flex = _flexibility(section)
    a, b = flex @ t0, flex @ t1  # strains e(x) = a + b x
    L = length

    def integral(i: int) -> float:
        return float(a[i] * L + b[i] * L**2 / 2)

    def double_integral(i: int) -> float:
        return float(a[i] * L**2 / 2 + b[i] * L**3 / 6)

    return TipResponse(
        extension=integral(EXTENSION),
        lag=double_integral(BEND_LAG) + integral(SHEAR_CHORD),
        flap=double_integral(BEND_FLAP) + integral(SHEAR_FLAP),
        twist=integral(TORSION),
        flap_slope=integral(BEND_FLAP),
        lag_slope=integral(BEND_LAG),
    )


def _flexibility(section: SectionProperties) -> NDArray[np.float64]:
    k = section.stiffness
    if section.shear_model is ShearModel.NONE:
        keep = [EXTENSION, TORSION, BEND_FLAP, BEND_LAG]
        flex = np.zeros((6, 6))
        flex[np.ix_(keep, keep)] = np.linalg.inv(k[np.ix_(keep, keep)])
        return flex
    return np.asarray(np.linalg.inv(k), dtype=np.float64)
