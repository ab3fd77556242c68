"""Section properties: the one result the beam sees of a cross section.

:class:`SectionProperties` holds the 6x6 stiffness in the package's generalized-strain
order (``rotorelastic.frames.GENERALIZED_STRAINS``), SI units (N, N m, N m^2), the shear
model it was built with, the shear correction factors, and the mass properties about the
reference (elastic) axis. It can be computed from a box (``rotorelastic.section.box``),
given as engineering properties, or given as a 6x6 matrix from another tool.
"""

from __future__ import annotations

import dataclasses
import enum
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from rotorelastic.errors import InputError
from rotorelastic.frames import (
    BEND_FLAP,
    BEND_LAG,
    CLASSICAL_INDICES,
    EXTENSION,
    GENERALIZED_STRAINS,
    SHEAR_CHORD,
    SHEAR_FLAP,
    TORSION,
)


class ShearModel(enum.Enum):
    """Transverse shear model of the section and beam.

    ``KIM``: Timoshenko with shear correction factors from the energy equivalence of the
    seed's Appendix (nonuniform shear, with couplings). ``UNITY``: uniform shear
    (SCF = 1). ``NONE``: shear rigid (Euler–Bernoulli); the beam drops its shear DOF.
    """

    KIM = "kim"
    UNITY = "unity"
    NONE = "none"


@dataclass(frozen=True)
class SectionMass:
    """Mass properties per unit length about the reference axis (SI).

    Attributes
    ----------
    mass_per_length : float
        (kg/m).
    centre : tuple of float
        Mass centre (y, z) (m); y toward the leading edge.
    inertia_flap : float
        Integral of rho z^2 over the section (kg m): rotary inertia of flap bending.
    inertia_lag : float
        Integral of rho y^2 (kg m): rotary inertia of lag bending.
    inertia_product : float
        Integral of rho y z (kg m).
    """

    mass_per_length: float
    centre: tuple[float, float] = (0.0, 0.0)
    inertia_flap: float = 0.0
    inertia_lag: float = 0.0
    inertia_product: float = 0.0

    def __post_init__(self) -> None:
        if not self.mass_per_length > 0:
            raise InputError("mass_per_length", self.mass_per_length, "must be positive (kg/m)")
        for name in ("inertia_flap", "inertia_lag"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0):
                raise InputError(name, value, "a finite mass moment >= 0 (kg m)")

    @property
    def polar_inertia(self) -> float:
        """Torsional mass moment of inertia per length about the reference axis (kg m)."""
        return self.inertia_flap + self.inertia_lag

    @property
    def radius_of_gyration(self) -> float:
        """Polar mass radius of gyration about the reference axis (m)."""
        return float(np.sqrt(self.polar_inertia / self.mass_per_length))

    def __add__(self, other: SectionMass) -> SectionMass:
        m = self.mass_per_length + other.mass_per_length
        centre = (
            (self.mass_per_length * self.centre[0] + other.mass_per_length * other.centre[0]) / m,
            (self.mass_per_length * self.centre[1] + other.mass_per_length * other.centre[1]) / m,
        )
        return SectionMass(
            m,
            centre,
            self.inertia_flap + other.inertia_flap,
            self.inertia_lag + other.inertia_lag,
            self.inertia_product + other.inertia_product,
        )


@dataclass(frozen=True)
class SectionProperties:
    """Stiffness and mass of a beam section: what the beam element consumes.

    Attributes
    ----------
    stiffness : ndarray (6, 6)
        Stiffness in ``GENERALIZED_STRAINS`` order (N, N m, N m^2) for ``shear_model``:
        with ``KIM`` its shear rows and columns carry the correction (diagonal k GA);
        with ``NONE`` the shear entries are those of uniform shear and the beam treats the
        section as shear rigid.
    shear_model : ShearModel
    shear_correction : tuple of float
        (k_h, k_v): chordwise and flapwise shear correction factors of the energy
        equivalence (1.0 where unknown).
    uniform_stiffness : ndarray (6, 6)
        Stiffness with uniform shear (SCF = 1).
    mass : SectionMass
    nonuniform_stiffness : ndarray (6, 6) or None
        Stiffness of the thin-walled solution with the actual shear distribution, where
        the section was analysed (None for given properties).
    """

    stiffness: NDArray[np.float64]
    shear_model: ShearModel
    shear_correction: tuple[float, float]
    uniform_stiffness: NDArray[np.float64]
    mass: SectionMass
    nonuniform_stiffness: NDArray[np.float64] | None = None

    def __post_init__(self) -> None:
        for name in ("stiffness", "uniform_stiffness"):
            _check_stiffness(getattr(self, name), name)

    # -- constructors -------------------------------------------------------------------
    @classmethod
    def from_uniform(
        cls,
        uniform: NDArray[np.float64],
        mass: SectionMass,
        shear_model: ShearModel = ShearModel.KIM,
        shear_correction: tuple[float, float] = (1.0, 1.0),
        nonuniform: NDArray[np.float64] | None = None,
    ) -> SectionProperties:
        """Section from its uniform-shear stiffness and correction factors."""
        k = (1.0, 1.0) if shear_model is not ShearModel.KIM else shear_correction
        return cls(
            corrected_stiffness(uniform, k),
            shear_model,
            (float(shear_correction[0]), float(shear_correction[1])),
            np.array(uniform, float),
            mass,
            nonuniform,
        )

    @classmethod
    def from_engineering(
        cls,
        *,
        axial: float,
        torsion: float,
        flap: float,
        lag: float,
        mass: SectionMass,
        shear_chordwise: float | None = None,
        shear_flapwise: float | None = None,
        couplings: Mapping[tuple[str, str], float] | None = None,
        shear_correction: tuple[float, float] = (1.0, 1.0),
        shear_model: ShearModel | None = None,
    ) -> SectionProperties:
        """Section from engineering stiffnesses (SI).

        Parameters
        ----------
        axial, torsion, flap, lag : float
            EA (N), GJ (N m^2), EI_flap and EI_lag (N m^2).
        shear_chordwise, shear_flapwise : float, optional
            Uncorrected shear rigidities GA_h, GA_v (N). Leave out for a shear-rigid
            section (the shear model is then ``NONE``).
        couplings : mapping, optional
            Off-diagonal terms keyed by pairs of ``GENERALIZED_STRAINS`` names, e.g.
            ``{("extension", "torsion"): K14}`` (units of the product of the rows).
        shear_correction : tuple of float
            (k_h, k_v) applied to the shear rows when the shear model is ``KIM``.
        """
        rigid = shear_chordwise is None or shear_flapwise is None
        if shear_model is None:
            shear_model = ShearModel.NONE if rigid else ShearModel.KIM
        if rigid:
            # A stand-in shear rigidity far above the bending ones; the beam drops shear DOF.
            big = 1e6 * max(axial, 1.0)
            shear_chordwise = shear_flapwise = big
            if shear_model is not ShearModel.NONE:
                raise InputError(
                    "section.shear",
                    shear_model.value,
                    "needs shear_chordwise and shear_flapwise rigidities (or shear: none)",
                )
        k = np.zeros((6, 6))
        for index, value, name in (
            (EXTENSION, axial, "axial"),
            (SHEAR_CHORD, shear_chordwise, "shear_chordwise"),
            (SHEAR_FLAP, shear_flapwise, "shear_flapwise"),
            (TORSION, torsion, "torsion"),
            (BEND_FLAP, flap, "flap"),
            (BEND_LAG, lag, "lag"),
        ):
            if value is None or not value > 0:
                raise InputError(f"section.{name}", value, "must be positive")
            k[index, index] = value
        for (a, b), value in (couplings or {}).items():
            i, j = _strain_index(a, "section.couplings"), _strain_index(b, "section.couplings")
            if i == j:
                raise InputError("section.couplings", (a, b), "couples two different strains")
            k[i, j] = k[j, i] = value
        return cls.from_uniform(k, mass, shear_model, shear_correction)

    @classmethod
    def from_matrix(
        cls,
        matrix: Sequence[Sequence[float]] | NDArray[np.float64],
        mass: SectionMass,
        order: Sequence[str] = GENERALIZED_STRAINS,
        signs: Sequence[float] = (1, 1, 1, 1, 1, 1),
        shear_model: ShearModel = ShearModel.UNITY,
    ) -> SectionProperties:
        """Section from a 6x6 stiffness computed elsewhere (VABS, BECAS, ANBA).

        Parameters
        ----------
        matrix : (6, 6) array
            Stiffness whose rows follow ``order`` (SI units). A matrix from a
            cross-section code already carries its shear distribution, so the default
            shear model is ``UNITY`` (no further correction).
        order : sequence of str
            Names of the rows, a permutation of ``GENERALIZED_STRAINS``.
        signs : sequence of float
            +1 or -1 per row of ``matrix`` to map its strain signs to this package's
            (VABS: ``(1, 1, 1, 1, -1, 1)`` with its order (extension, shear 2, shear 3,
            torsion, bending 2, bending 3), since kappa_flap = -kappa_2).
        """
        m = np.asarray(matrix, dtype=float)
        if m.shape != (6, 6):
            raise InputError("section.matrix", m.shape, "must be 6x6")
        if sorted(order) != sorted(GENERALIZED_STRAINS):
            raise InputError(
                "section.order", list(order), f"must be a permutation of {GENERALIZED_STRAINS}"
            )
        sign = np.asarray(signs, float)
        if sign.shape != (6,) or not np.all(np.abs(sign) == 1):
            raise InputError("section.signs", list(signs), "six values, each +1 or -1")
        m = m * np.outer(sign, sign)
        perm = [list(order).index(name) for name in GENERALIZED_STRAINS]
        m = m[np.ix_(perm, perm)]
        return cls.from_uniform(m, mass, shear_model)

    # -- derived quantities --------------------------------------------------------------
    def with_shear_model(self, shear_model: ShearModel) -> SectionProperties:
        """The same section under another shear model."""
        return SectionProperties.from_uniform(
            self.uniform_stiffness,
            self.mass,
            shear_model,
            self.shear_correction,
            self.nonuniform_stiffness,
        )

    def with_mass(self, mass: SectionMass) -> SectionProperties:
        """The same stiffness with other mass properties."""
        return dataclasses.replace(self, mass=mass)

    @property
    def flexibility(self) -> NDArray[np.float64]:
        """Inverse of :attr:`stiffness` (compliance per unit length)."""
        return np.asarray(np.linalg.inv(self.stiffness), dtype=np.float64)

    @property
    def classical_stiffness(self) -> NDArray[np.float64]:
        """4x4 classical stiffness (extension, torsion, flap, lag), shear strains condensed.

        With ``NONE`` the shear strains are held at zero instead (the sub-matrix), which is
        what a beam without shear DOF uses.
        """
        c = list(CLASSICAL_INDICES)
        k = self.stiffness
        if self.shear_model is ShearModel.NONE:
            return k[np.ix_(c, c)].copy()
        return np.linalg.inv(np.linalg.inv(k)[np.ix_(c, c)])

    @property
    def shear_rigidity(self) -> tuple[float, float]:
        """Uncorrected shear rigidities (GA_h, GA_v) of uniform shear (N)."""
        return (
            float(self.uniform_stiffness[SHEAR_CHORD, SHEAR_CHORD]),
            float(self.uniform_stiffness[SHEAR_FLAP, SHEAR_FLAP]),
        )

    @property
    def shear_centre(self) -> tuple[float, float]:
        """(y, z) of the shear centre (m): transverse shear there causes no twist.

        From the actual shear distribution where the section was analysed, else from the
        stiffness.
        """
        k = self.nonuniform_stiffness if self.nonuniform_stiffness is not None else self.stiffness
        f = np.linalg.inv(k)
        return (
            float(-f[TORSION, SHEAR_FLAP] / f[TORSION, TORSION]),
            float(f[TORSION, SHEAR_CHORD] / f[TORSION, TORSION]),
        )

    @property
    def tension_centre(self) -> tuple[float, float]:
        """(y, z) of the tension centre (m): an axial force there causes no bending.

        An axial force N through (y, z) carries the moments M_flap = -z N and
        M_lag = -y N about the reference axis.
        """
        f = np.linalg.inv(self.classical_stiffness)  # order ext, tors, flap, lag
        # curvatures of (flap, lag) for N = 1 at (y, z): f[b, 0] - f[b, 2] z - f[b, 3] y = 0
        fb = f[2:, 2:]
        rhs = f[2:, 0]
        z, y = np.linalg.solve(fb, rhs)
        return (float(y), float(z))


def reference_shift(dy: float, dz: float) -> NDArray[np.float64]:
    """Matrix T with e_P = T e_O: generalized strains about a point P = O + (dy, dz).

    A rigid section has at P the translations v_P = v_O - dz phi, w_P = w_O + dy phi and
    u_P = u_O - dz beta_flap - dy beta_lag, so the stiffness about O is ``T.T @ K_P @ T``.
    """
    t = np.eye(6)
    t[EXTENSION, BEND_FLAP] = -dz
    t[EXTENSION, BEND_LAG] = -dy
    t[SHEAR_CHORD, TORSION] = -dz
    t[SHEAR_FLAP, TORSION] = dy
    return t


def corrected_stiffness(uniform: NDArray[np.float64], k: tuple[float, float]) -> NDArray:
    """Apply shear correction factors to a uniform-shear stiffness.

    About the shear centre the shear strains are scaled by sqrt(k) (``K = S K_u S``,
    S = diag(1, sqrt k_h, sqrt k_v, 1, 1, 1)): the diagonal shear rigidities become k GA as
    in the seed's Eq. (2), the shear couplings scale by sqrt(k), and the matrix stays
    positive definite. Doing it about the shear centre keeps the correction independent of
    where the reference axis lies (torsion and shear stay uncoupled there).
    """
    uniform = np.asarray(uniform, float)
    f = np.linalg.inv(uniform)
    dy = -f[TORSION, SHEAR_FLAP] / f[TORSION, TORSION]
    dz = f[TORSION, SHEAR_CHORD] / f[TORSION, TORSION]
    t = reference_shift(dy, dz)
    t_inv = np.linalg.inv(t)
    about_centre = t_inv.T @ uniform @ t_inv
    s = np.ones(6)
    s[SHEAR_CHORD] = np.sqrt(k[0])
    s[SHEAR_FLAP] = np.sqrt(k[1])
    out = t.T @ (about_centre * np.outer(s, s)) @ t
    return 0.5 * (out + out.T)


def _strain_index(name: str, field: str) -> int:
    try:
        return GENERALIZED_STRAINS.index(name)
    except ValueError:
        raise InputError(field, name, f"must be one of {', '.join(GENERALIZED_STRAINS)}") from None


def _check_stiffness(k: NDArray[np.float64], field: str) -> None:
    k = np.asarray(k)
    if k.shape != (6, 6) or not np.all(np.isfinite(k)):
        raise InputError(field, getattr(k, "shape", k), "must be a finite 6x6 matrix")
    scale = np.sqrt(np.outer(np.abs(np.diag(k)), np.abs(np.diag(k)))) + 1e-300
    if np.max(np.abs(k - k.T) / scale) > 1e-8:
        raise InputError(field, "asymmetric matrix", "a stiffness must be symmetric")
    d = 1.0 / np.sqrt(np.abs(np.diag(k)) + 1e-300)
    eig = np.linalg.eigvalsh((k * np.outer(d, d) + (k * np.outer(d, d)).T) / 2)
    if eig.min() <= 1e-12:
        raise InputError(
            field, f"smallest scaled eigenvalue {eig.min():.3g}", "must be positive definite"
        )
