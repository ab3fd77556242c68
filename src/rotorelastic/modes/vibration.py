"""Rotating free vibration about the steady state, mode labels, and the fan plot.

The rotating natural modes are the real eigenpairs of ``K phi = omega^2 M phi`` with K
and M the exact tangent stiffness and mass of the beam equations at the nonlinear
steady state (centrifugal and geometric stiffening included), the Coriolis (gyroscopic)
matrix left out as is usual for the modal basis of the seed paper's Eqs. 9–10; it is
available from ``rotorelastic.beam.model.assemble`` for the response and stability
analyses that need it.

Modes are labelled flap, lag, torsion or axial by the share of kinetic energy of each
field group (flap: w_b, w_b', w_s; lag: v_b, v_b', v_s; torsion: phi; axial: u), using
the diagonal blocks of the mass matrix.

Two options serve comparisons with other references:

* ``coriolis=True`` keeps the Coriolis (gyroscopic) matrix G and solves the quadratic
  eigenproblem ``(lambda^2 M + lambda G + K) phi = 0`` in first-order form: complex modes
  whose frequencies are Im(lambda). G couples lag bending to axial stretch (and, at a
  deflected state, to flap), so the lag frequencies drop below the real modes' ones.
* ``stretch=False`` linearizes as the linear analyses do that prestress the beam with
  T(x) = int m Omega^2 r dr and no steady deflection: the state q~ is the axial
  equilibrium of the blade with EA multiplied by ``INEXTENSIBLE_FACTOR`` and the bending
  and torsion DOF at zero (the tension of the undeformed blade; no radial stretch, no
  steady flap or coupled twist), and the tangents are taken there with the blade's own
  EA in the axial rows and that tension in the bending rows:
  ``K = K(q~) + P [K~(q~) - K(q~)] P`` with K~ the tangent of the stiffened blade and P
  the projection off the axial DOF. The axial dynamics, and so their Coriolis coupling
  to lag, are kept.
"""

from __future__ import annotations

import dataclasses
import enum
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.linalg import cholesky, eigh, solve_triangular
from scipy.linalg.blas import dsbmv
from scipy.linalg.lapack import dpbtrf, dtbtrs

from rotorelastic.beam.model import Blade, BladeModel, assemble, formed
from rotorelastic.errors import InputError
from rotorelastic.modes.steady import (
    SteadyState,
    as_model,
    bandwidths,
    newton_system,
    structural_bandwidth,
)
from rotorelastic.threads import one_blas_thread


class ModeKind(enum.Enum):
    """Dominant motion of a mode, in the order of :attr:`Modes.fractions` columns."""

    FLAP = "flap"
    LAG = "lag"
    TORSION = "torsion"
    AXIAL = "axial"


_GROUPS: dict[ModeKind, tuple[str, ...]] = {
    ModeKind.FLAP: ("wb", "wb_x", "ws"),
    ModeKind.LAG: ("vb", "vb_x", "vs"),
    ModeKind.TORSION: ("phi",),
    ModeKind.AXIAL: ("u",),
}
KINDS: tuple[ModeKind, ...] = tuple(_GROUPS)

INEXTENSIBLE_FACTOR = 1e6
"""Factor on EA for ``stretch=False`` (the stretch u' = T / EA drops by this much)."""


@dataclass(frozen=True, eq=False)
class Modes:
    """Rotating natural modes of a blade at a rotor speed.

    Attributes
    ----------
    steady : SteadyState
        The equilibrium the modes are linearized about.
    frequency : ndarray (n_modes,)
        Natural frequencies omega / Omega_ref (per nominal rev), ascending.
    frequency_hz : ndarray (n_modes,)
        Natural frequencies (Hz).
    frequency_per_rev : ndarray (n_modes,)
        omega / Omega at the analysis rotor speed (NaN for a nonrotating blade).
    shapes : ndarray (n_dof, n_modes)
        Mode shapes (free DOF), normalized to unit generalized mass.
    kinds : tuple of ModeKind
        Label of each mode (largest kinetic-energy fraction).
    fractions : ndarray (n_modes, 4)
        Kinetic-energy fraction of flap, lag, torsion and axial motion (rows sum to 1).
    stiffness, mass : ndarray (n_dof, n_dof)
        Tangent stiffness and mass at the steady state (nondimensional).
    gyroscopic : ndarray (n_dof, n_dof)
        Coriolis matrix d residual / d q' at the steady state (skew-symmetric), plus the
        blade's structural damping matrix where it has one.
    coriolis : bool
        Whether the frequencies and shapes are those of the Coriolis-coupled complex
        modes (``complex_shapes``) rather than of ``K phi = omega^2 M phi``.
    stretch : bool
        False where the steady state was made inextensible (``INEXTENSIBLE_FACTOR``).
    complex_shapes : ndarray (n_dof, n_modes) or None
        Complex mode shapes (displacement part of the first-order eigenvectors),
        normalized to unit kinetic norm phi^H M phi, with ``coriolis``.
    decay_rate : ndarray (n_modes,) or None
        -Re(lambda) (per nominal rev) of the complex modes, with ``coriolis``: the
        structural damping of the blade in vacuo (zero without a damping matrix).
    """

    steady: SteadyState
    frequency: NDArray[np.float64]
    frequency_hz: NDArray[np.float64]
    frequency_per_rev: NDArray[np.float64]
    shapes: NDArray[np.float64]
    kinds: tuple[ModeKind, ...]
    fractions: NDArray[np.float64]
    stiffness: NDArray[np.float64]
    mass: NDArray[np.float64]
    gyroscopic: NDArray[np.float64]
    coriolis: bool = False
    stretch: bool = True
    complex_shapes: NDArray[np.complex128] | None = None
    decay_rate: NDArray[np.float64] | None = None

    @property
    def model(self) -> BladeModel:
        return self.steady.model

    @property
    def rotor_speed(self) -> float:
        """Rotor speed of the analysis (rad/s)."""
        return self.steady.rotor_speed

    def of_kind(self, kind: ModeKind) -> NDArray[np.float64]:
        """Frequencies (per nominal rev) of the modes labelled ``kind``, ascending."""
        return self.frequency[[k is kind for k in self.kinds]]


@dataclass(frozen=True, eq=False)
class FanPlot:
    """Natural frequencies over rotor speed (Campbell / fan diagram data).

    Attributes
    ----------
    rotor_speed : ndarray (n_speeds,)
        Rotor speeds (rad/s).
    frequency_hz : ndarray (n_speeds, n_modes)
        Natural frequencies (Hz), ascending at each speed.
    frequency : ndarray (n_speeds, n_modes)
        omega / Omega_ref (per nominal rev).
    kinds : tuple of tuple of ModeKind
        Labels, per speed and mode.
    fractions : ndarray (n_speeds, n_modes, 4)
        Kinetic-energy fractions (flap, lag, torsion, axial).
    nominal_rotor_speed : float
        Omega_ref (rad/s).
    coriolis, stretch : bool
        The options the modes were computed with (see :class:`Modes`).
    curves : ndarray of int (n_speeds, n_modes)
        ``curves[k, c]``: the mode (column of ``frequency_hz``) that curve c passes
        through at speed k. Curve c starts at mode c of the first speed and is followed
        from speed to speed by its shape (the pairing of largest total modal assurance
        criterion, mass-weighted), so a curve keeps its identity where two curves veer
        and their energy labels swap.
    curve_labels : tuple of str
        Each curve's name at the first speed (``"flap 3"``: the third flap mode there).
    """

    rotor_speed: NDArray[np.float64]
    frequency_hz: NDArray[np.float64]
    frequency: NDArray[np.float64]
    kinds: tuple[tuple[ModeKind, ...], ...]
    fractions: NDArray[np.float64]
    nominal_rotor_speed: float
    coriolis: bool = False
    stretch: bool = True
    curves: NDArray[np.int64] | None = None
    curve_labels: tuple[str, ...] = ()

    @property
    def rpm(self) -> NDArray[np.float64]:
        """Rotor speeds (rev/min)."""
        return self.rotor_speed * 30.0 / np.pi

    def curve(self, label: str) -> NDArray[np.float64]:
        """Frequencies (Hz) along the curve named ``label`` (``curve_labels``), one per
        speed."""
        if self.curves is None or label not in self.curve_labels:
            raise InputError("curve", label, f"one of {', '.join(self.curve_labels)}")
        c = self.curve_labels.index(label)
        return self.frequency_hz[np.arange(len(self.rotor_speed)), self.curves[:, c]]


def _group_masks(model: BladeModel) -> NDArray[np.bool_]:
    fields = np.array(model.dof_fields)
    return np.array([np.isin(fields, _GROUPS[k]) for k in KINDS])


def _symmetric(a: NDArray) -> NDArray:
    return (a + np.swapaxes(a, -1, -2)) / 2


def _eigen(stiffness: NDArray, mass: NDArray, n_modes: int,
           bandwidth: int | None = None) -> tuple[NDArray, NDArray]:
    """Symmetric generalized eigenproblem, lowest ``n_modes`` modes, one pair or a batch.

    Solved in inverse form, ``(L^-1 M L^-T) y = (1 / lambda) y`` with ``K = L L^T``: the
    low modes are the dominant ones there, so round-off scales with 1 / lambda_min
    instead of with the stiffest axial and torsion modes (a blade with EA / EI ~ 1e6 and
    small torsional inertia spans 1e13 in lambda, and the reduction on M mixes its flap
    and lag modes). Where K is not positive definite (a rotor speed beyond an instability
    of the steady state) the reduction on M is used. A batch is solved by the banded
    Lanczos iteration of :func:`_eigen_lanczos`; the pairs it leaves (no narrow band, too
    few DOF, K not positive definite, not converged) by :func:`_eigen_single`. The
    symmetric parts of K and M are used; ``bandwidth`` bounds their band where it is
    known (``steady.structural_bandwidth``).
    """
    if stiffness.ndim == 2:
        return _eigen_single(_symmetric(stiffness), _symmetric(mass), n_modes)
    n = stiffness.shape[-1]
    ks, ms = stiffness.reshape(-1, n, n), mass.reshape(-1, n, n)
    count = min(n_modes, n)
    lam, shapes, done = _eigen_lanczos(ks, ms, count, bandwidth)
    for i in np.nonzero(~done)[0]:
        lam[i], shapes[i] = _eigen_single(_symmetric(ks[i]), _symmetric(ms[i]), count)
    batch = stiffness.shape[:-2]
    return lam.reshape((*batch, count)), shapes.reshape((*batch, n, count))


LANCZOS_BLOCK = 2
"""Start vectors of the block Lanczos iteration (:func:`_eigen_lanczos`): eigenvalues of
multiplicity up to two (the flap and lag modes of a symmetric section at rest) are found;
a single start vector would miss the second mode of such a pair."""

LANCZOS_TOLERANCE = 1e-13
"""Ritz pairs are accepted where ``|C z - mu z| <= LANCZOS_TOLERANCE * mu_1`` (C the
inverse-form matrix, whose norm is mu_1): a backward error of a few hundred machine
epsilons, the size the dense reduction commits in forming C."""


LANCZOS_RATE = 20.0
"""The factor by which the Lanczos residuals are taken to fall per block once the space
holds ``3 n_modes`` vectors, to size its growth (:func:`_eigen_lanczos`): measured 20 to
400 on the fan-plot benchmarks' blades at 13 and 40 elements (8 modes); a slower fall
(5, once, on a coupled blade's 12 modes) costs one more Rayleigh-Ritz check, not
accuracy."""


def _band_lower(a: NDArray, kd: int) -> NDArray:
    """Lower band storage (kd + 1, n * batch) of the symmetric parts (a + a^T) / 2 of a
    batch of matrices (batch, n, n), the blocks stacked along the diagonal (LAPACK
    pbtrf / sbmv layout)."""
    count, n, _ = a.shape
    band = np.zeros((kd + 1, count, n))
    band[0] = np.diagonal(a, 0, -2, -1)
    for i in range(1, kd + 1):
        band[i, :, : n - i] = (np.diagonal(a, -i, -2, -1) + np.diagonal(a, i, -2, -1)) / 2
    return band.reshape(kd + 1, count * n)


def _band_transpose(lower: NDArray) -> NDArray:
    """Upper band storage of L^T from the lower band storage of L (kd + 1, n): the
    triangular band solve with L^T runs about twice as fast as an upper solve (LAPACK
    tbtrs, ``uplo="U"``) as it does as a transposed lower one."""
    kd = lower.shape[0] - 1
    upper = np.zeros_like(lower)
    for d in range(kd + 1):
        upper[kd - d, d:] = lower[d, : lower.shape[1] - d]
    return upper


def _eigen_lanczos(
    k: NDArray, m: NDArray, n_modes: int, bandwidth: int | None = None
) -> tuple[NDArray, NDArray, NDArray]:
    """Lowest modes of a batch (B, n, n) of banded pencils by block Lanczos in inverse
    form.

    The Krylov space of ``C = L^-1 M L^-T`` from ``LANCZOS_BLOCK`` fixed random start
    vectors is built with full (twice repeated) reorthogonalization, C applied through
    the band Cholesky factor of K (two triangular band solves and a band product with M,
    O(n b) per vector: the beam's matrices couple only the DOF of neighbouring
    elements); the Rayleigh-Ritz values of C on that space are the largest
    mu = 1 / lambda. The inverse-form spectrum falls off as 1 / lambda, so a space of
    ``3 n_modes`` to ``4 n_modes`` vectors resolves the lowest modes to round-off; the
    residuals are first looked at two blocks past ``3 n_modes`` vectors (at ``3 n_modes``
    every pencil of the fan-plot family's blades was still 1.6 to 1000 times above
    ``LANCZOS_TOLERANCE``, and a Rayleigh-Ritz check costs about as much as two or three
    blocks), and while one is above it the space grows by the blocks that
    take the worst one below it at ``LANCZOS_RATE`` a block, up to ``8 n_modes`` vectors
    (and n / 2; a pencil with fewer than ``6 n_modes`` DOF is left to the dense solver).
    The pencils are solved together, the B Cholesky factors stacked as one band matrix.
    The symmetric parts of k and m are used; ``bandwidth`` bounds their band where it is
    known.

    Returns
    -------
    lam : ndarray (B, n_modes)
        Eigenvalues, ascending, where ``done``.
    shapes : ndarray (B, n, n_modes)
        Eigenvectors with x^T M x = 1 (signs as :func:`_signed`), where ``done``.
    done : ndarray of bool (B,)
        The pencils solved here; the others are left to the dense solver (K not
        positive definite, a pencil without a narrow band or too small for the
        iteration, a residual not converged).
    """
    count, n, _ = k.shape
    lam = np.zeros((count, n_modes))
    shapes = np.zeros((count, n, n_modes))
    done = np.zeros(count, dtype=bool)
    p = LANCZOS_BLOCK
    first = 3 * max(n_modes, p)
    last = p * (min(8 * max(n_modes, p), n // 2) // p)  # whole blocks
    if first > last:
        return lam, shapes, done
    kd = max(*bandwidths(k, bandwidth), *bandwidths(m, bandwidth))
    if 4 * (kd + 1) > n:
        return lam, shapes, done
    stiff = _band_lower(k, kd).reshape(kd + 1, count, n)
    factors = np.zeros_like(stiff)
    for i in range(count):
        factor, info = dpbtrf(stiff[:, i], lower=1)
        if info == 0:
            factors[:, i], done[i] = factor, True
    solved = np.nonzero(done)[0]
    if not len(solved):
        return lam, shapes, done
    size = len(solved) * n
    if len(solved) < count:
        factors, m = factors[:, solved], m[solved]
    # the band arrays in LAPACK's (Fortran) order, which the wrappers would otherwise
    # copy at every product
    factor = np.asfortranarray(factors.reshape(kd + 1, size))
    factor_t = np.asfortranarray(_band_transpose(factor))
    mass_band = np.asfortranarray(_band_lower(m, kd))

    def inverse_form(z: NDArray) -> NDArray:
        """C z for blocks z (B, n, p)."""
        x, _ = dtbtrs(factor_t, z.reshape(size, -1), uplo="U")
        mx = np.empty(x.shape, order="F")
        for j in range(x.shape[1]):
            mx[:, j] = dsbmv(kd, 1.0, mass_band, x[:, j], lower=1)
        w, _ = dtbtrs(factor, mx, uplo="L")
        return w.reshape(len(solved), n, -1)

    start = np.linalg.qr(np.random.default_rng(0).standard_normal((n, p)))[0]
    basis = np.zeros((len(solved), last, n))  # orthonormal rows
    images = np.zeros((len(solved), last, n))  # C applied to them
    z = np.broadcast_to(start, (len(solved), n, p))
    dim, check = 0, min(first + 2 * p, last)
    while True:
        basis[:, dim : dim + p] = np.swapaxes(z, -1, -2)
        w = inverse_form(z)
        images[:, dim : dim + p] = np.swapaxes(w, -1, -2)
        dim += p
        if dim >= check:
            zz, cz = basis[:, :dim], images[:, :dim]
            h = zz @ np.swapaxes(cz, -1, -2)
            mu, y = np.linalg.eigh((h + np.swapaxes(h, -1, -2)) / 2)
            mu, y = mu[:, ::-1][:, :n_modes], y[:, :, ::-1][:, :, :n_modes]
            ritz = np.swapaxes(zz, -1, -2) @ y
            residual = np.swapaxes(cz, -1, -2) @ y - ritz * mu[:, None, :]
            with np.errstate(divide="ignore", invalid="ignore"):
                excess = (np.max(np.linalg.norm(residual, axis=-2), axis=-1)
                          / (LANCZOS_TOLERANCE * np.abs(mu[:, 0])))
            converged = (excess <= 1.0) & np.all(mu > 0.0, axis=-1)
            if np.all(converged) or dim + p > last:
                break
            worst = np.max(excess[~converged])
            blocks = (int(np.ceil(np.log(worst) / np.log(LANCZOS_RATE)))
                      if LANCZOS_RATE < worst < np.inf else 1)
            check = dim + p * min(blocks, (last - dim) // p)
        zz = basis[:, :dim]
        for _ in range(2):
            w = w - np.swapaxes(zz, -1, -2) @ (zz @ w)
        z = np.linalg.qr(w)[0]
    x, _ = dtbtrs(factor_t, ritz.reshape(size, n_modes), uplo="U")
    x = x.reshape(len(solved), n, n_modes) / np.sqrt(mu)[:, None, :]  # x^T M x = 1
    lam[solved], shapes[solved] = 1.0 / mu, _signed(x)
    done[solved] = converged
    return lam, shapes, done


def _eigen_single(k: NDArray, m: NDArray, n_modes: int) -> tuple[NDArray, NDArray]:
    """:func:`_eigen` for one matrix pair: triangular solves and only the wanted
    eigenpairs of the inverse form (LAPACK syevr on an index range)."""
    try:
        lk = cholesky(k, lower=True, check_finite=False)
    except np.linalg.LinAlgError:
        return _eigen_on_mass(k, m, n_modes)
    b = solve_triangular(lk, m, lower=True, check_finite=False)
    b = solve_triangular(lk, b.T, lower=True, check_finite=False)
    n = b.shape[0]
    count = min(n_modes, n)
    mu, y = eigh((b + b.T) / 2, subset_by_index=(n - count, n - 1), driver="evr",
                 check_finite=False)
    mu, y = mu[::-1], y[:, ::-1]
    if np.any(mu <= 0.0):
        try:
            return _eigen_on_mass(k, m, n_modes)
        except InputError:
            raise InputError(
                "blade.sections.mass", f"{n_modes} modes asked",
                f"positive mass and polar inertia in every section for more than "
                f"{int(np.sum(mu > 0.0))} modes (a section without polar inertia leaves "
                "its twist massless: give inertia_flap and inertia_lag)") from None
    shapes = solve_triangular(lk, y, lower=True, trans="T", check_finite=False)
    return 1.0 / mu, _signed(shapes / np.sqrt(mu)[None, :])


def _signed(shapes: NDArray) -> NDArray:
    """Mode shapes with a fixed sign: the largest entry of each is positive (LAPACK's
    sign depends on the driver and the build)."""
    big = np.take_along_axis(shapes, np.argmax(np.abs(shapes), axis=-2)[..., None, :], -2)
    return shapes * np.where(big < 0.0, -1.0, 1.0)


def _eigen_on_mass(k: NDArray, m: NDArray, n_modes: int) -> tuple[NDArray, NDArray]:
    """The eigenproblem by Cholesky reduction on the mass matrix."""
    try:
        chol = np.linalg.cholesky(m)
    except np.linalg.LinAlgError:
        raise InputError(
            "blade.sections.mass",
            "singular mass matrix",
            "every section needs positive mass and polar (torsional) inertia",
        ) from None
    a = np.linalg.solve(chol, k)
    a = np.linalg.solve(chol, np.swapaxes(a, -1, -2))
    lam, y = np.linalg.eigh((a + np.swapaxes(a, -1, -2)) / 2)
    lam, y = lam[..., :n_modes], y[..., :n_modes]
    shapes = np.linalg.solve(np.swapaxes(chol, -1, -2), y)
    return lam, _signed(shapes)


def _fractions(model: BladeModel, mass: NDArray, shapes: NDArray) -> NDArray:
    """Kinetic-energy fractions phi_g^H M_gg phi_g / sum_g (...) of the field groups g, M_gg
    the diagonal block of the group's DOF (gathered by index: the DOF of a group are
    interleaved along the blade)."""
    parts = []
    for mask in _group_masks(model):
        idx = np.nonzero(mask)[0]
        sub = mass[..., idx[:, None], idx[None, :]]
        phi = shapes[..., idx, :]
        parts.append(np.sum((np.conj(phi) * (sub @ phi)).real, axis=-2))
    e = np.stack(parts, axis=-1)
    return e / np.sum(e, axis=-1, keepdims=True)


def _frequencies(lam: NDArray, model: BladeModel, rotor_speed: NDArray):
    if np.any(lam < -1e-9 * np.max(np.abs(lam))):
        speed = np.atleast_1d(np.asarray(rotor_speed, float))[
            np.any(np.atleast_2d(lam) < -1e-9 * np.max(np.abs(lam)), axis=-1)]
        raise InputError(
            "rotor_speed", f"{speed[0]:.6g} rad/s",
            "a speed where the blade's steady state is stable: its stiffness there is "
            "negative (a blade buckled by compression, or a hinge without restoring stiffness)")
    nd = np.sqrt(np.clip(lam, 0.0, None))
    hz = nd * model.scales.rotor_speed / (2 * np.pi)
    ratio = np.asarray(rotor_speed, float) / model.scales.rotor_speed
    with np.errstate(divide="ignore", invalid="ignore"):
        per_rev = np.where(ratio[..., None] > 0, nd / ratio[..., None], np.nan)
    return nd, hz, per_rev


def inextensible(model: BladeModel) -> BladeModel:
    """The same blade with EA multiplied by ``INEXTENSIBLE_FACTOR`` (see the module)."""
    k = model.stiffness.copy()
    k[:, 0] *= INEXTENSIBLE_FACTOR  # entry (0, 0) of the upper triangle: EA
    return dataclasses.replace(model, stiffness=k)


def _tangents(model: BladeModel, q: NDArray, rotor_speed, stretch: bool,
              damping: bool = True):
    """Tangent system at q: the blade's own, or the linear (inextensible) one; without
    ``damping`` the Coriolis matrix is not formed."""
    system = assemble(model, q, rotor_speed=rotor_speed, damping=damping)
    if stretch:
        return system
    # the tension of the stiffened blade in the bending rows, the blade's own EA in the
    # axial rows (q holds the axial DOF alone, see tension_state)
    keep = np.array([f != "u" for f in model.dof_fields])
    stiff = formed(assemble(inextensible(model), q, rotor_speed=rotor_speed,
                            rates=False).stiffness)
    both = keep[:, None] & keep[None, :]
    own = formed(system.stiffness)
    k = own + np.where(both, stiff - own, 0.0)
    return dataclasses.replace(system, stiffness=k)


def tension_state(model: BladeModel, rotor_speed) -> NDArray:
    """The state of the linear analyses: the inextensible blade's axial equilibrium under
    its centrifugal load with the bending and torsion DOF held at zero (no steady
    deflection, no stretch: the tension T(x) = int m Omega^2 r dr of the undeformed
    blade)."""
    stiff = inextensible(model)
    axial = np.array([f == "u" for f in model.dof_fields])
    speed = np.asarray(rotor_speed, dtype=float)
    q = np.zeros((*speed.shape, model.n_dof))
    for _ in range(3):
        sys_ = assemble(stiff, q, rotor_speed=speed, rates=False)
        k_uu = formed(sys_.stiffness)[..., axial, :][..., :, axial]
        q[..., axial] += np.linalg.solve(k_uu, -sys_.residual[..., axial, None])[..., 0]
    return q


def _complex_eigen(
    stiffness: NDArray, gyroscopic: NDArray, mass: NDArray, n_modes: int
) -> tuple[NDArray, NDArray, NDArray]:
    """Lowest modes of (lambda^2 M + lambda G + K) phi = 0, batched.

    Returns the frequencies Im(lambda) > 0 (ascending), the decay rates -Re(lambda) and
    the displacement parts of the eigenvectors, normalized to phi^H M phi = 1.
    """
    n = stiffness.shape[-1]
    batch = stiffness.shape[:-2]
    # inverse form, mu = 1 / lambda: B (y, x) = mu (y, x) with y = mu x and
    # B = [[-K^-1 G, -K^-1 M], [I, 0]]; the low modes dominate (see _eigen)
    k_inv_g = np.linalg.solve(stiffness, gyroscopic)
    k_inv_m = np.linalg.solve(stiffness, mass)
    b = np.zeros((*batch, 2 * n, 2 * n))
    b[..., :n, :n] = -k_inv_g
    b[..., :n, n:] = -k_inv_m
    b[..., n:, :n] = np.eye(n)
    mu, vec = np.linalg.eig(b)
    with np.errstate(divide="ignore", invalid="ignore"):
        lam_all = np.where(np.abs(mu) > 0, 1.0 / mu, np.inf)
    freq_all = lam_all.imag
    order = np.argsort(np.where(freq_all > 1e-12, freq_all, np.inf), axis=-1)[..., :n_modes]
    lam = np.take_along_axis(lam_all, order, axis=-1)
    phi = np.take_along_axis(vec[..., n:, :], order[..., None, :], axis=-1)
    norm = np.einsum("...im,...ij,...jm->...m", np.conj(phi), mass, phi).real
    phi = phi / np.sqrt(norm)[..., None, :]
    return lam.imag, -lam.real, phi


@one_blas_thread
def rotating_modes(
    blade: Blade | BladeModel,
    steady: SteadyState | None = None,
    n_modes: int = 8,
    *,
    rotor_speed: float | None = None,
    coriolis: bool = False,
    stretch: bool = True,
) -> Modes:
    """Rotating natural modes about the nonlinear steady state.

    Parameters
    ----------
    blade : Blade or BladeModel
    steady : SteadyState, optional
        Equilibrium to linearize about; computed at ``rotor_speed`` if not given.
    n_modes : int
        Number of lowest modes returned.
    rotor_speed : float, optional
        Rotor speed (rad/s) when ``steady`` is not given; nominal by default.
    coriolis : bool
        Keep the Coriolis coupling: complex modes (see the module notes).
    stretch : bool
        False linearizes about an inextensible steady state (see the module notes); a
        given ``steady`` must then have been computed on ``inextensible(model)``.

    Raises
    ------
    InputError
        Where the steady state is unstable (a negative stiffness).

    Returns
    -------
    Modes
    """
    from rotorelastic.modes.steady import steady_state

    model = steady.model if steady is not None else as_model(blade)
    if steady is None and not stretch:
        speed = model.scales.rotor_speed if rotor_speed is None else float(rotor_speed)
        steady = SteadyState(model, tension_state(model, speed), speed, 3, 0.0)
    elif steady is None:
        steady = steady_state(model, rotor_speed)
    n_modes = min(int(n_modes), model.n_dof)
    system = _tangents(model, steady.q, steady.rotor_speed, stretch)
    complex_shapes = decay = None
    if coriolis:
        freq, decay, complex_shapes = _complex_eigen(
            system.stiffness, system.damping, system.mass, n_modes
        )
        lam = freq**2
        shapes = complex_shapes.real
        fractions = _fractions(model, system.mass, complex_shapes)
    else:
        lam, shapes = _eigen(system.stiffness, system.mass, n_modes)
        fractions = _fractions(model, system.mass, shapes)
    nd, hz, per_rev = _frequencies(lam, model, np.asarray(steady.rotor_speed))
    kinds = tuple(KINDS[i] for i in np.argmax(fractions, axis=-1))
    return Modes(
        steady=steady,
        frequency=nd,
        frequency_hz=hz,
        frequency_per_rev=per_rev,
        shapes=shapes,
        kinds=kinds,
        fractions=fractions,
        stiffness=system.stiffness,
        mass=system.mass,
        gyroscopic=system.damping,
        coriolis=bool(coriolis),
        stretch=bool(stretch),
        complex_shapes=complex_shapes,
        decay_rate=decay,
    )


@one_blas_thread
def fan_plot(
    blade: Blade | BladeModel,
    rotor_speeds: NDArray | list[float],
    n_modes: int = 8,
    *,
    coriolis: bool = False,
    stretch: bool = True,
) -> FanPlot:
    """Rotating natural frequencies over a range of rotor speeds (fan plot).

    All speeds are solved together: one batched Newton iteration for the steady states
    and one batched eigenproblem (band Lanczos, :func:`_eigen_lanczos`). Where Newton
    stops at the point of its last tangent (``steady.newton_system``), the stiffness and
    mass formed there are the modes' tangents, not assembled again.

    Parameters
    ----------
    blade : Blade or BladeModel
    rotor_speeds : array_like (n_speeds,)
        Rotor speeds (rad/s), 0 allowed.
    n_modes : int
    coriolis, stretch : bool
        As for :func:`rotating_modes`.

    Returns
    -------
    FanPlot
    """
    model = as_model(blade)
    speeds = np.asarray(rotor_speeds, dtype=float).ravel()
    n_modes = min(int(n_modes), model.n_dof)
    system = None
    if stretch:
        q, _, _, system = newton_system(model, speeds, mass=not coriolis)
    else:
        q = tension_state(model, speeds)
    if system is None or coriolis:  # (the Coriolis matrix is not formed by Newton)
        system = _tangents(model, q, speeds, stretch, damping=coriolis)
    stiffness, mass = formed(system.stiffness), formed(system.mass)
    if coriolis:
        freq, _, shapes = _complex_eigen(stiffness, formed(system.damping), mass, n_modes)
        lam = freq**2
    else:
        lam, shapes = _eigen(stiffness, mass, n_modes, structural_bandwidth(model))
    nd, hz, _ = _frequencies(lam, model, speeds)
    fractions = _fractions(model, mass, shapes)
    kinds = tuple(tuple(KINDS[i] for i in row) for row in np.argmax(fractions, axis=-1))
    return FanPlot(
        speeds, hz, nd, kinds, fractions, model.scales.rotor_speed, bool(coriolis), bool(stretch),
        _follow_curves(mass, shapes), _curve_labels(kinds[0]),
    )


def _follow_curves(mass: NDArray, shapes: NDArray) -> NDArray[np.int64]:
    """``curves[k, c]``: the mode at speed k on curve c, curve c being mode c at the first
    speed; from each speed to the next the pairing maximizes the sum of the modal
    assurance criteria |phi_a^H M phi_b|^2 / (phi_a^H M phi_a phi_b^H M phi_b) (the
    assignment problem, ``scipy.optimize.linear_sum_assignment``). A curve that enters
    the computed window from above is paired with whichever leaves it."""
    from scipy.optimize import linear_sum_assignment

    n_speeds, _, n_modes = shapes.shape
    curves = np.empty((n_speeds, n_modes), dtype=np.int64)
    curves[0] = np.arange(n_modes)
    weighted = mass @ shapes  # M phi at every speed
    norms = np.sum(shapes.conj() * weighted, axis=1).real
    # MAC of every mode of a speed with every mode of the next, all speeds at once; the
    # rows are then taken in the order of the curves
    cross = np.abs(np.swapaxes(shapes[:-1].conj(), -1, -2) @ weighted[1:]) ** 2
    macs = cross / (norms[:-1, :, None] * norms[1:, None, :])
    for k in range(1, n_speeds):
        rows, cols = linear_sum_assignment(-macs[k - 1][curves[k - 1]])
        curves[k, rows] = cols
    return curves


def _curve_labels(kinds: tuple[ModeKind, ...]) -> tuple[str, ...]:
    """Names of the modes of one speed in ascending order: "flap 1", "lag 1", "flap 2"..."""
    count: dict[ModeKind, int] = {}
    labels = []
    for kind in kinds:
        count[kind] = count.get(kind, 0) + 1
        labels.append(f"{kind.value} {count[kind]}")
    return tuple(labels)
