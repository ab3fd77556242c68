"""Linearized perturbation equations about a periodic equilibrium (the seed's Eq. 11).

About a periodic solution r0(psi) of the modal equations ``Mbar r'' + g(psi, r, r') = 0``
(``rotorelastic.rotor``), a small perturbation dr obeys

    Mbar dr'' + C(psi) dr' + K(psi) dr = 0,   K = dg/dr,  C = dg/dr'  at r0(psi),

written in first-order form (the seed paper's Eq. 11)

    d/dpsi [dr, dr'] = A(psi) [dr, dr'],   A = [[0, I], [-Mbar^-1 K, -Mbar^-1 C]].

A is sampled at equally spaced azimuths over one revolution; the sampled system is a
:class:`PeriodicLinearSystem`, from which ``stability.analysis`` forms the Floquet
transition matrix (RK4 on the sample grid) or the constant-coefficient approximation.

Tangent linearization. ``modal_jacobian`` of the seam differentiates the full modal
residual by forward differences: 2n + 1 nonlinear evaluations per instant, each solving
the condensed axial equilibrium to round-off. :func:`tangent_jacobian` forms the same
derivatives from the beam's exact structural tangents (``beam.assemble``: stiffness and
Coriolis matrices from the generated energy-density Hessians) and forward differences of
the aerodynamic loads alone, in the 2n physical directions of the modal perturbations.
The axial DOF, condensed quasi-statically in the seam, follow the perturbation through
their linearized equilibrium,

    dq_a = -K_aa^-1 (K_a* Phi dr + C_a* Phi dr'),
    dq_a' = -K_aa^-1 (K_a* Phi dr' + [d/dpsi K_a*] dq),

and the axial rate, which the seam forms as the derivative of the condensed axial solution
along the motion, varies with dr through the rate of the tangent along the motion
(``rotorelastic.rotor.jacobian``, where :func:`tangent_jacobian` lives and from which it is
re-exported here). ``tests/verification/test_stability_linearize.py`` compares
it with the seam's Jacobian and the resulting damping with that of the seam's Jacobian.
With the axial DOF in the modal basis (``rotor.AxialTreatment.MODAL``) there is no
condensation and the directions are Phi itself
(``tests/verification/test_axial_treatment.py``).

References
----------
Peters, D. A., Hohenemser, K. H., "Application of the Floquet transition matrix to
problems of lifting rotor stability", J. American Helicopter Society 16(2), 1971, 25-33.
Panda, B., Chopra, I., "Dynamics of composite rotor blades in forward flight", Vertica
11(1/2), 1987, 187-209 (linearization about the time-FE periodic response).
"""

from __future__ import annotations

import enum
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from numpy.typing import NDArray

from rotorelastic.errors import InputError
from rotorelastic.modes import ModeKind
from rotorelastic.modes.basis import ModeCounts, select_modes  # re-exported
from rotorelastic.modes.vibration import KINDS
from rotorelastic.response.timefe import PeriodicSolution
from rotorelastic.rotor import (
    Controls,
    Flight,
    RotorModel,
    basis_mode_indices,
    modal_jacobian,
)
from rotorelastic.rotor.jacobian import tangent_jacobian  # re-exported (it lives in the seam)

FloatArray = NDArray[np.float64]


class Linearization(enum.Enum):
    """How dg/dr and dg/dr' are formed.

    ``TANGENT``: exact structural tangents and forward differences of the aerodynamic
    loads (fast; the default). ``SEAM``: the seam's forward differences of the whole
    modal residual (``rotor.modal_jacobian``), kept as the reference.
    """

    TANGENT = "tangent"
    SEAM = "seam"


@dataclass(frozen=True, eq=False)
class PeriodicLinearSystem:
    """x' = A(psi) x sampled at equally spaced azimuths over one period.

    Attributes
    ----------
    psi : ndarray (ns,)
        Sample azimuths k * period / ns (rad).
    matrices : ndarray (ns, N, N)
        A(psi_k), per rev (psi in rad).
    n_modes : int
        Number of modal coordinates n; the state is (dr (n), dr' (n), aerodynamic
        states (N - 2n)).
    coordinate_kinds : tuple of ModeKind
        Kind of each basis mode (its rotating-mode label).
    coordinate_fractions : ndarray (n, 4)
        Kinetic-energy fractions (flap, lag, torsion, axial) of each basis mode.
    coordinate_frequencies : ndarray (n,)
        Rotating natural frequency of each basis mode (per rev).
    period : float
        2 pi (one revolution).
    """

    psi: FloatArray
    matrices: FloatArray
    n_modes: int
    coordinate_kinds: tuple[ModeKind, ...]
    coordinate_fractions: FloatArray
    coordinate_frequencies: FloatArray
    period: float = 2.0 * np.pi

    @property
    def size(self) -> int:
        return self.matrices.shape[-1]

    @property
    def n_samples(self) -> int:
        return self.matrices.shape[0]

    def mean(self) -> FloatArray:
        """Azimuthal mean of A (the constant-coefficient approximation), (N, N)."""
        return self.matrices.mean(axis=0)

    def __call__(self, psi: float) -> FloatArray:
        """A(psi): the sample where psi falls on one, else trigonometric interpolation."""
        t = float(np.mod(psi, self.period))
        k = t / self.period * self.n_samples
        kr = round(k)
        if abs(k - kr) < 1e-9:
            return self.matrices[kr % self.n_samples]
        return self.interpolate(np.array([t]))[0]

    def interpolate(self, psi: NDArray) -> FloatArray:
        """A at any azimuths by trigonometric interpolation of the samples, (len, N, N)."""
        coef = self._fourier
        k = np.arange(coef.shape[0])
        phase = np.exp(1j * np.outer(np.asarray(psi, float) * 2 * np.pi / self.period, k))
        return np.einsum("pk,kij->pij", phase, coef).real

    @cached_property
    def _fourier(self) -> NDArray[np.complex128]:
        """One-sided Fourier coefficients of the samples (Nyquist term halved)."""
        ns = self.n_samples
        coef = np.fft.rfft(self.matrices, axis=0) / ns  # (ns//2+1, N, N)
        w = np.full(coef.shape[0], 2.0)
        w[0] = 1.0
        if ns % 2 == 0:
            w[-1] = 1.0  # Nyquist term, taken as the real cosine
        return coef * w[:, None, None]


def first_order(mass: FloatArray, stiffness: FloatArray, damping: FloatArray) -> FloatArray:
    """[[0, I], [-M^-1 K, -M^-1 C]] batched over leading dimensions (Eq. 11)."""
    n = mass.shape[0]
    batch = stiffness.shape[:-2]
    a = np.zeros((*batch, 2 * n, 2 * n))
    a[..., :n, n:] = np.eye(n)
    minv = np.linalg.inv(mass)
    a[..., n:, :n] = -minv @ stiffness
    a[..., n:, n:] = -minv @ damping
    return a


def linearize(
    rotor: RotorModel,
    controls: Controls,
    flight: Flight,
    response: PeriodicSolution,
    samples: int = 144,
    method: Linearization = Linearization.TANGENT,
) -> PeriodicLinearSystem:
    """The first-order perturbation system about a periodic equilibrium.

    Parameters
    ----------
    rotor : RotorModel
    controls : Controls
        Controls of the equilibrium (rad).
    flight : Flight
        Flight condition of the equilibrium.
    response : PeriodicSolution
        The periodic equilibrium r0(psi) (from ``response.periodic_response`` or a trim).
    samples : int
        Equally spaced azimuths per rev at which A is formed; RK4 with ``samples / 2``
        steps uses exactly these (default 144: 72 steps of 5 deg).
    method : Linearization
    """
    if samples < 2:
        raise InputError("samples", samples, "at least 2 azimuths per rev")
    psi = np.arange(samples) * 2 * np.pi / samples
    r, rd = response.evaluate(psi)
    jac = (tangent_jacobian(rotor, controls, flight) if method is Linearization.TANGENT
           else modal_jacobian(rotor, controls, flight))
    k, c = jac(psi, r, rd)
    a = first_order(rotor.modal_mass, k, c)
    return system_from_matrices(rotor, psi, a)


def system_from_matrices(
    rotor: RotorModel, psi: NDArray, matrices: NDArray
) -> PeriodicLinearSystem:
    """Wrap sampled first-order matrices with the labels of the rotor's basis."""
    chosen = _basis_indices(rotor)
    modes = rotor.modes
    return PeriodicLinearSystem(
        psi=np.asarray(psi, float),
        matrices=np.asarray(matrices, float),
        n_modes=rotor.n_modes,
        coordinate_kinds=tuple(modes.kinds[i] for i in chosen),
        coordinate_fractions=modes.fractions[chosen],
        coordinate_frequencies=modes.frequency_per_rev[chosen],
    )


def _basis_indices(rotor: RotorModel) -> list[int]:
    """Which rotating modes the basis holds (``rotor.basis_mode_indices``)."""
    return basis_mode_indices(rotor)


__all__ = [
    "KINDS",
    "Linearization",
    "ModeCounts",
    "PeriodicLinearSystem",
    "first_order",
    "linearize",
    "select_modes",
    "system_from_matrices",
    "tangent_jacobian",
]
