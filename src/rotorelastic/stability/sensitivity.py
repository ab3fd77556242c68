"""Sensitivities of a stability point: the derivative of every mode's damping and frequency
with respect to named model parameters.

Eigenvalue derivatives from left and right eigenvectors
--------------------------------------------------------
A simple eigenvalue lambda of a matrix B with right and left eigenvectors v, u
(``B v = lambda v``, ``u^H B = lambda u^H``) moves under a change dB by

    d lambda = u^H dB v / (u^H v)                      (first order; Wilkinson 1965, 2.8)

Floquet: B is the monodromy Phi(T) of ``x' = A(psi) x`` and the exponent is
eta = ln(lambda) / T, so

    d eta = (1/T) u^H dPhi v / (lambda u^H v).

Constant coefficient: B is the azimuthal mean of A and lambda is eta itself. Damping is
-Re(eta) and frequency Im(eta) per rev; the whole-per-rev ambiguity of the Floquet
frequency does not touch its derivative.

How dPhi is formed
------------------
dA(psi_k)/dp at the sample azimuths comes from differences of the linearization
(``stability.linearize.linearize``) of the perturbed rotor about the same periodic
equilibrium: the linearization has no closed-form derivative in the parameters (its
aerodynamic part is itself a forward difference, and the axial DOF re-solve their
equilibrium), but it is smooth in them. Central differences with a relative step of 1e-3
of the parameter's scale (0.1 for the weak, nearly affine c_d0 and a0) leave a truncation
~1e-6; where A is affine in the parameter (Lock number, damping ratios, stiffness entries
off the extension row) one one-sided difference is exact, and where the parameter leaves
the condensed axial DOF unmoved (the last two) the structural tangents alone give it
(``rotor.jacobian.structural_tangents``). The linearizations are shared between the
parameters (:func:`system_derivatives`): the nominal structural tangents once; off the
extension row, where only the modal stiffness block moves, that block alone at zero rates
(``rotor.jacobian.batched_modal_stiffness``); the aerodynamic parameters with the nominal
structural tangents;
the modal damping ratios (C linear in them) and the Lock number (the loads proportional
to the air density) exactly, with no further evaluation.

dPhi is that of the same fourth-order Magnus product that gave the eigenvalues
(``floquet.transition_matrix_magnus``), exactly: each step ``E_k = exp(Omega_k)`` has the
derivative ``dE_k = L_exp(Omega_k, dOmega_k)`` (the Frechet derivative of the
exponential) with ``dOmega_k = h/6 (dA_0 + 4 dA_1 + dA_2) - h^2/12 ([dA_0, A_2] + [A_0,
dA_2])``. Only u^H dPhi v is wanted, so it is formed by the adjoint of the propagation:
u^H dPhi v = sum_k a_k^H dE_k b_k with a_k^H = u^H E_K ... E_{k+1}, b_k = E_{k-1} ... E_1 v,
and a^H L_exp(Omega, dOmega) b = tr(L_exp(Omega, b a^H) dOmega) (L_exp is self-adjoint
under the trace pairing). One Frechet derivative per mode and step (all in one batched
exponential of the block matrix [[Omega, Y], [0, Omega]]) then gives a weight on each
sample of A, and every parameter's derivative is the inner product of the weights with
its dA: no propagation per parameter (:func:`_magnus_weights`).
Differentiating the Magnus product needs no second step size, and dPhi is the derivative
of exactly the discrete transition matrix whose eigenvalues are reported, so the only
approximation left is the difference of A. (Differencing the monodromy would cost the
same linearizations and a second integration per side.)

What is held fixed
------------------
``Held.EQUILIBRIUM`` (frozen equilibrium, a partial derivative): the periodic response
r0(psi), r0'(psi), the controls, the flight condition and its inflow, the modal basis Phi,
the steady state q0 and the modal mass are those of the nominal point; the perturbed
model is linearized about that same motion (its axial DOF, condensed quasi-statically,
re-solve their equilibrium with the perturbed model). This is the change of the
stability operator alone.

``Held.TRIM`` (re-trimmed, a total derivative): the helicopter is re-trimmed to the same
C_W / sigma and mu with the perturbed model (same modal basis), and the eigenvalues are
differenced centrally between the two trimmed points (two trims per parameter; see
:func:`retrimmed_sensitivity`). The change of the equilibrium is then included.

Near-repeated eigenvalues
-------------------------
The formula holds for simple eigenvalues; as two eigenvalues approach each other
``u^H v`` tends to zero and the derivative grows without bound (at a coalescence it does
not exist). Each mode's relative separation from its nearest neighbour,
``min |lambda_j - lambda_k| / |lambda_k|`` (multipliers for Floquet), and its condition
number ``|u| |v| / |u^H v|`` are returned; below ``repeated`` (1e-6 by default) the
derivatives are NaN rather than a number that depends on the direction of the change.

Parameters
----------
Each parameter is a small frozen dataclass that knows its nominal value, its unit and how
to perturb a :class:`~rotorelastic.rotor.RotorModel` (a copy; the basis kept):
:class:`StiffnessEntry` (an entry of the section's 6x6 stiffness, couplings included),
:class:`ShearCorrection` (k_h, k_v), :class:`LockNumber`, :class:`Precone`,
:class:`Pretwist`, :class:`ProfileDrag` (c_d0), :class:`LiftSlope` and
:class:`ModalDamping` (the structural damping ratio of one mode family).

References
----------
Wilkinson, J. H., *The Algebraic Eigenvalue Problem*, Oxford, 1965, Sec. 2.8
(perturbation of simple eigenvalues).
Najm, H. H., Al-Mohy, A. H., Higham, N. J., "Computing the Frechet derivative of the
matrix exponential", SIAM J. Matrix Anal. Appl. 30(4), 2009, 1639-1657.
Peters, D. A., Hohenemser, K. H., J. American Helicopter Society 16(2), 1971, 25-33.
"""

from __future__ import annotations

import dataclasses
import enum
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np
from numpy.typing import NDArray
from scipy.linalg import eig, expm

from rotorelastic.beam.derive import STIFFNESS_ENTRIES
from rotorelastic.beam.model import _nondim_stiffness
from rotorelastic.beam.spanwise import StructuralDamping
from rotorelastic.errors import InputError
from rotorelastic.frames import GENERALIZED_STRAINS
from rotorelastic.modes import ModeKind
from rotorelastic.response.equilibrium import Equilibrium
from rotorelastic.rotor import RotorModel
from rotorelastic.rotor.jacobian import (
    batched_modal_stiffness,
    directional_aero_loads,
    modal_aero_derivative,
    modal_directions,
    structural_tangents,
    tangent_jacobian,
)
from rotorelastic.rotor.model import AxialTreatment, BladeState, _with_modal_damping
from rotorelastic.section import ShearModel
from rotorelastic.section.properties import corrected_stiffness
from rotorelastic.stability.analysis import StabilityMethod, StabilityResult
from rotorelastic.stability.linearize import PeriodicLinearSystem, first_order

if TYPE_CHECKING:
    import xarray as xr

    from rotorelastic.stability.point import TrimmedStability
    from rotorelastic.trim import TrimSettings

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]

RELATIVE_STEP = 1e-3
"""Central-difference step of the linearization, as a fraction of the parameter's scale."""

REPEATED = 1e-6
"""Relative eigenvalue separation below which the derivative is reported as NaN."""


# ---------------------------------------------------------------------------------------
# Parameters
# ---------------------------------------------------------------------------------------


class Parameter(Protocol):
    """A model input that a sensitivity differentiates with respect to.

    ``name`` is what a user types (``K[3,5]``, ``lock_number``); ``units`` and
    ``long_name`` describe it; ``value(rotor)`` is its nominal value and ``scale(rotor)``
    the size by which its normalized sensitivity is formed (the nominal magnitude, or a
    reference magnitude where the nominal value is zero); ``perturbed(rotor, delta)``
    returns a copy of the rotor with the parameter increased by ``delta`` (its units),
    the modal basis, steady state and modal mass kept. ``affine`` says whether the
    linearized system A(psi) is affine in the parameter at a frozen equilibrium (then a
    one-sided difference is exact); ``step`` is the relative step of its central
    difference otherwise. ``structural`` says that it enters only the beam's structural
    tangents and leaves the condensed axial DOF as they were, so that the aerodynamic part
    of A does not change and the structural tangents alone give dA.
    """

    @property
    def name(self) -> str: ...

    @property
    def affine(self) -> bool: ...

    @property
    def step(self) -> float: ...

    @property
    def structural(self) -> bool: ...

    @property
    def units(self) -> str: ...

    @property
    def long_name(self) -> str: ...

    def value(self, rotor: RotorModel) -> float: ...

    def scale(self, rotor: RotorModel) -> float: ...

    def perturbed(self, rotor: RotorModel, delta: float) -> RotorModel: ...


def _gauss_radii(rotor: RotorModel) -> FloatArray:
    """Radial stations r (m) of the beam's Gauss points."""
    b = rotor.beam
    return b.blade.hub_length + b.geometry[:, 0] * b.scales.length


def _reference_section(rotor: RotorModel):
    blade = rotor.beam.blade
    return blade.section_at(0.75 * blade.radius)


_STRAIN_UNITS = ("", "", "", "m", "m", "m")


@dataclass(frozen=True)
class StiffnessEntry:
    """Entry (i, j) of the section stiffness (0-based, ``frames.GENERALIZED_STRAINS``
    order: extension, shear chordwise, shear flapwise, torsion, flap, lag), as the beam
    consumes it (shear correction applied).

    The pair (i, j), (j, i) changes together (the matrix stays symmetric) by the same
    amount at every section of the span; the nominal value is that of the 0.75 R section
    (SI: N, N m or N m^2). A zero coupling is normalized by sqrt(K_ii K_jj).
    """

    i: int
    j: int
    step = RELATIVE_STEP

    @property
    def affine(self) -> bool:
        """Whether A is affine in the entry: the beam's residual is linear in the section
        stiffness at a fixed state, and only the extension row reaches the condensed axial
        DOF, whose re-solved equilibrium makes A nonlinear in K[0, j] (measured: one-sided
        and central differences of A agree to 1e-11 for K[3,5], K[4,4]; to 1e-4 for EA)."""
        return self.i != 0

    @property
    def structural(self) -> bool:
        """Off the extension row the axial DOF do not move, so only the structural tangents
        change (measured: the aerodynamic part of A changes by 3e-16 of itself)."""
        return self.i != 0

    def __post_init__(self) -> None:
        if not (0 <= self.i < 6 and 0 <= self.j < 6):
            raise InputError("parameter", f"K[{self.i},{self.j}]", "indices 0..5")
        if self.i > self.j:
            i, j = self.j, self.i
            object.__setattr__(self, "i", i)
            object.__setattr__(self, "j", j)

    @property
    def name(self) -> str:
        return f"K[{self.i},{self.j}]"

    @property
    def units(self) -> str:
        u = " ".join(s for s in (_STRAIN_UNITS[self.i], _STRAIN_UNITS[self.j]) if s)
        return {"": "N", "m": "N m", "m m": "N m2"}[u]

    @property
    def long_name(self) -> str:
        a, b = GENERALIZED_STRAINS[self.i], GENERALIZED_STRAINS[self.j]
        return f"section stiffness {a}-{b}" if a != b else f"section stiffness {a}"

    def value(self, rotor: RotorModel) -> float:
        return float(_reference_section(rotor).stiffness[self.i, self.j])

    def scale(self, rotor: RotorModel) -> float:
        k = _reference_section(rotor).stiffness
        v = abs(float(k[self.i, self.j]))
        ref = math.sqrt(abs(float(k[self.i, self.i] * k[self.j, self.j])))
        return v if v > 1e-9 * ref else ref

    def stiffness(self, rotor: RotorModel, delta: float) -> FloatArray:
        """The beam's section stiffness (``BladeModel.stiffness``) with the entry
        increased by ``delta``."""
        unit = np.zeros((6, 6))
        unit[self.i, self.j] = unit[self.j, self.i] = 1.0
        column = STIFFNESS_ENTRIES.index((self.i, self.j))
        stiffness = rotor.beam.stiffness.copy()
        stiffness[:, column] += delta * _nondim_stiffness(unit, rotor.beam.scales)[self.i, self.j]
        return stiffness

    def perturbed(self, rotor: RotorModel, delta: float) -> RotorModel:
        return rotor.with_beam(stiffness=self.stiffness(rotor, delta))


@dataclass(frozen=True)
class ShearCorrection:
    """Shear correction factor k_h (``direction`` 0, chordwise) or k_v (1, flapwise) of
    every section (-), applied about the shear centre as in
    ``section.properties.corrected_stiffness``. Needs the ``KIM`` shear model."""

    direction: int
    affine = False  # the correction scales the shear rows by sqrt(k)
    step = RELATIVE_STEP
    structural = False

    def __post_init__(self) -> None:
        if self.direction not in (0, 1):
            raise InputError("parameter", self.direction, "0 (k_h) or 1 (k_v)")

    @property
    def name(self) -> str:
        return ("k_h", "k_v")[self.direction]

    @property
    def units(self) -> str:
        return "1"

    @property
    def long_name(self) -> str:
        return ("chordwise", "flapwise")[self.direction] + " shear correction factor"

    def _check(self, rotor: RotorModel) -> None:
        if rotor.beam.shear_model is not ShearModel.KIM:
            raise InputError("parameter", self.name,
                             f"needs the kim shear model (this rotor: "
                             f"{rotor.beam.shear_model.value})")

    def value(self, rotor: RotorModel) -> float:
        self._check(rotor)
        return float(_reference_section(rotor).shear_correction[self.direction])

    def scale(self, rotor: RotorModel) -> float:
        return abs(self.value(rotor))

    def stiffness(self, rotor: RotorModel, delta: float) -> FloatArray:
        """The beam's section stiffness (``BladeModel.stiffness``) with the factor
        increased by ``delta`` at every section."""
        self._check(rotor)
        blade, scales = rotor.beam.blade, rotor.beam.scales
        iu = np.triu_indices(6)
        rows = []
        for r in _gauss_radii(rotor):
            p = blade.section_at(float(r))
            k = list(p.shear_correction)
            k[self.direction] += delta
            rows.append(_nondim_stiffness(corrected_stiffness(p.uniform_stiffness, (k[0], k[1])),
                                          scales)[iu])
        return np.array(rows)

    def perturbed(self, rotor: RotorModel, delta: float) -> RotorModel:
        return rotor.with_beam(stiffness=self.stiffness(rotor, delta))


@dataclass(frozen=True)
class LockNumber:
    """Lock number gamma = rho a c R^4 / I_b (-): the air density changes with it."""

    name = "lock_number"
    units = "1"
    long_name = "Lock number"
    affine = True  # the aerodynamic loads are proportional to the air density
    step = RELATIVE_STEP
    structural = False

    def value(self, rotor: RotorModel) -> float:
        return float(rotor.lock_number)

    def scale(self, rotor: RotorModel) -> float:
        return abs(self.value(rotor))

    def perturbed(self, rotor: RotorModel, delta: float) -> RotorModel:
        g = rotor.lock_number
        return dataclasses.replace(rotor, lock_number=g + delta,
                                   air_density=rotor.air_density * (g + delta) / g)


@dataclass(frozen=True)
class Precone:
    """Precone beta_p (rad), positive up: the blade's undeformed axis and its
    aerodynamic and inertial frames tilt together."""

    name = "precone"
    units = "rad"
    long_name = "precone angle"
    affine = False
    step = RELATIVE_STEP
    structural = False
    reference = math.radians(1.0)

    def value(self, rotor: RotorModel) -> float:
        return float(rotor.beam.blade.precone)

    def scale(self, rotor: RotorModel) -> float:
        return abs(self.value(rotor)) or self.reference

    def perturbed(self, rotor: RotorModel, delta: float) -> RotorModel:
        b = rotor.beam
        blade = dataclasses.replace(b.blade, precone=b.blade.precone + delta)
        geometry, points = b.geometry.copy(), b.point_geometry.copy()
        geometry[:, 4] += delta
        points[:, 4] += delta
        return rotor.with_beam(blade=blade, geometry=geometry, point_geometry=points)


@dataclass(frozen=True)
class Pretwist:
    """Linear pretwist theta_tw (rad, root to tip) at a fixed collective: the built-in
    pitch turns about 0.75 R, where the controls are defined."""

    name = "pretwist"
    units = "rad"
    long_name = "linear pretwist, root to tip"
    affine = False
    step = RELATIVE_STEP
    structural = False
    reference = math.radians(1.0)

    def value(self, rotor: RotorModel) -> float:
        return float(rotor.beam.blade.pretwist)

    def scale(self, rotor: RotorModel) -> float:
        return abs(self.value(rotor)) or self.reference

    def perturbed(self, rotor: RotorModel, delta: float) -> RotorModel:
        b = rotor.beam
        blade = dataclasses.replace(b.blade, pretwist=b.blade.pretwist + delta)
        length = b.scales.length
        geometry, points = b.geometry.copy(), b.point_geometry.copy()
        geometry[:, 1] = blade.pitch_at(blade.hub_length + geometry[:, 0] * length)
        if len(points):
            points[:, 1] = blade.pitch_at(blade.hub_length + points[:, 0] * length)
        return rotor.with_beam(blade=blade, geometry=geometry, point_geometry=points)


def _airfoil_field(rotor: RotorModel, field: str, name: str):
    airfoil = getattr(rotor.aero, "airfoil", None)
    if airfoil is None or not dataclasses.is_dataclass(airfoil) or not hasattr(airfoil, field):
        raise InputError("parameter", name,
                         f"an analytic airfoil with {field} (this rotor: "
                         f"{type(airfoil).__name__})")
    return airfoil


def _with_airfoil(rotor: RotorModel, field: str, name: str, delta: float) -> RotorModel:
    airfoil = _airfoil_field(rotor, field, name)
    changed = dataclasses.replace(airfoil, **{field: getattr(airfoil, field) + delta})
    aero: Any = rotor.aero  # a dataclass with an airfoil field (checked above)
    return dataclasses.replace(rotor, aero=dataclasses.replace(aero, airfoil=changed))


@dataclass(frozen=True)
class ProfileDrag:
    """Profile drag coefficient c_d0 of the airfoil (-) (analytic airfoils)."""

    name = "c_d0"
    units = "1"
    long_name = "profile drag coefficient c_d0"
    # A is nearly affine in c_d0 (curvature ~3e-4 of dA over a doubling, measured) and
    # depends on it weakly: a central step of 0.1 keeps the round-off of A small beside it
    affine = False
    step = 0.1
    structural = False

    def value(self, rotor: RotorModel) -> float:
        return float(_airfoil_field(rotor, "cd0", self.name).cd0)

    def scale(self, rotor: RotorModel) -> float:
        return abs(self.value(rotor)) or 0.01

    def perturbed(self, rotor: RotorModel, delta: float) -> RotorModel:
        return _with_airfoil(rotor, "cd0", self.name, delta)


@dataclass(frozen=True)
class LiftSlope:
    """Incompressible lift-curve slope a0 of the airfoil (1/rad), at fixed air density
    (the Lock number follows a0)."""

    name = "lift_slope"
    units = "rad-1"
    long_name = "incompressible lift-curve slope a0"
    affine = False  # nearly affine (lift and moment linear in a0); see ProfileDrag
    step = 0.1
    structural = False

    def value(self, rotor: RotorModel) -> float:
        return float(_airfoil_field(rotor, "lift_slope_incompressible",
                                    self.name).lift_slope_incompressible)

    def scale(self, rotor: RotorModel) -> float:
        return abs(self.value(rotor))

    def perturbed(self, rotor: RotorModel, delta: float) -> RotorModel:
        a0 = self.value(rotor)
        out = _with_airfoil(rotor, "lift_slope_incompressible", self.name, delta)
        return dataclasses.replace(out, lock_number=rotor.lock_number * (a0 + delta) / a0)


@dataclass(frozen=True)
class ModalDamping:
    """Structural (viscous) damping ratio zeta (-) of the rotating modes of one family
    (flap, lag or torsion), entering as ``C = M Phi diag(2 zeta omega) Phi^T M`` as in
    ``rotor.build_rotor`` (over the rotor's rotating modes at the reference state)."""

    kind: ModeKind
    reference = 0.01
    affine = True  # C is linear in zeta
    step = RELATIVE_STEP
    structural = True  # no axial rows (they are zeroed in C), no aerodynamics

    def __post_init__(self) -> None:
        if self.kind not in (ModeKind.FLAP, ModeKind.LAG, ModeKind.TORSION):
            raise InputError("parameter", self.kind.value, "flap, lag or torsion")

    @property
    def name(self) -> str:
        return f"damping_{self.kind.value}"

    @property
    def units(self) -> str:
        return "1"

    @property
    def long_name(self) -> str:
        return f"structural damping ratio of the {self.kind.value} modes"

    def value(self, rotor: RotorModel) -> float:
        d = rotor.beam.blade.damping
        return 0.0 if d is None else float(getattr(d, self.kind.value))

    def scale(self, rotor: RotorModel) -> float:
        return abs(self.value(rotor)) or self.reference

    def unit_damping(self, rotor: RotorModel) -> FloatArray:
        """The beam's damping matrix per unit ratio (n_dof, n_dof), axial rows and
        columns zero."""
        # the modal damping matrix is linear in zeta; formed at zeta = 1/2 (ratios < 1)
        ratios = {"flap": 0.0, "lag": 0.0, "torsion": 0.0} | {self.kind.value: 0.5}
        half = StructuralDamping(ratios["flap"], ratios["lag"], ratios["torsion"])
        bare = dataclasses.replace(rotor.beam, damping_matrix=None)
        return 2.0 * _with_modal_damping(bare, rotor.modes, half, rotor.axial)

    def perturbed(self, rotor: RotorModel, delta: float) -> RotorModel:
        c = self.unit_damping(rotor)
        base = rotor.beam.damping_matrix
        return rotor.with_beam(damping_matrix=delta * c if base is None else base + delta * c)


def standard_parameters(rotor: RotorModel) -> tuple[Parameter, ...]:
    """Every parameter this module differentiates for ``rotor``: the 21 independent
    stiffness entries, k_h and k_v (kim shear), the Lock number, precone, pretwist,
    c_d0 and lift slope (analytic airfoils), and the three modal damping ratios."""
    out: list[Parameter] = [StiffnessEntry(i, j) for i, j in STIFFNESS_ENTRIES]
    if rotor.beam.shear_model is ShearModel.KIM:
        out += [ShearCorrection(0), ShearCorrection(1)]
    out += [LockNumber(), Precone(), Pretwist()]
    airfoil = getattr(rotor.aero, "airfoil", None)
    if hasattr(airfoil, "cd0"):
        out.append(ProfileDrag())
    if hasattr(airfoil, "lift_slope_incompressible"):
        out.append(LiftSlope())
    out += [ModalDamping(k) for k in (ModeKind.FLAP, ModeKind.LAG, ModeKind.TORSION)]
    return tuple(out)


# ---------------------------------------------------------------------------------------
# Result
# ---------------------------------------------------------------------------------------


class Held(enum.Enum):
    """What a sensitivity holds fixed (see the module docstring)."""

    EQUILIBRIUM = "equilibrium"
    TRIM = "trim"


def normalizing_scale(parameter: Parameter, rotor: RotorModel) -> float:
    """The scale s of ``parameter`` in the normalized sensitivity s d/dp: its value (a
    negative one kept negative, so that s d/dp = p d/dp = d/d ln|p|, the change per unit
    relative change of the parameter's size), or its positive reference size
    (``parameter.scale``) where the value is 0."""
    size = parameter.scale(rotor)
    value = parameter.value(rotor)
    return -size if value < 0.0 and size == abs(value) else size


@dataclass(frozen=True)
class Sensitivity:
    """Derivatives of every mode's damping and frequency at one stability point.

    Attributes
    ----------
    parameters, units, long_names : tuple of str (p,)
        Parameter names (``K[3,5]``, ``lock_number``, ...), their units and descriptions.
    labels : tuple of str (m,)
        Mode labels of the stability result.
    damping, frequency : ndarray (m,)
        Nominal damping (per rev, positive = stable) and frequency (per rev).
    values : ndarray (p,)
        Nominal parameter values (their units).
    scales : ndarray (p,)
        Normalizing scale of each parameter (:func:`normalizing_scale`): its value, sign
        kept, or a positive reference size where the value is 0.
    d_damping, d_frequency : ndarray (p, m)
        d(damping)/dp and d(frequency)/dp (per rev per unit of the parameter).
    separation : ndarray (m,)
        Relative distance of each mode's eigenvalue from its nearest neighbour.
    condition : ndarray (m,)
        Eigenvalue condition number |u| |v| / |u^H v| (inf where not computed).
    method : StabilityMethod
    held : Held
    """

    parameters: tuple[str, ...]
    units: tuple[str, ...]
    long_names: tuple[str, ...]
    labels: tuple[str, ...]
    damping: FloatArray
    frequency: FloatArray
    values: FloatArray
    scales: FloatArray
    d_damping: FloatArray
    d_frequency: FloatArray
    separation: FloatArray
    condition: FloatArray
    method: StabilityMethod
    held: Held

    @property
    def normalized_damping(self) -> FloatArray:
        """scale * d(damping)/dp (per rev): d(damping)/d ln|p|, the change per unit
        relative change of the parameter's size (per its reference size where p = 0)."""
        return self.scales[:, None] * self.d_damping

    @property
    def normalized_frequency(self) -> FloatArray:
        """scale * d(frequency)/dp (per rev)."""
        return self.scales[:, None] * self.d_frequency

    def mode(self, label: str) -> int:
        """Position of the mode named ``label``."""
        if label not in self.labels:
            raise InputError("mode", label, f"modes present: {', '.join(self.labels)}")
        idx = [i for i, lab in enumerate(self.labels) if lab == label]
        return min(idx, key=lambda i: self.damping[i])

    def ranking(self, label: str) -> tuple[int, ...]:
        """Parameters by decreasing |normalized damping sensitivity| of one mode."""
        col = np.abs(self.normalized_damping[:, self.mode(label)])
        return tuple(int(i) for i in np.argsort(-np.nan_to_num(col, nan=np.inf), kind="stable"))

    def to_xarray(self) -> xr.Dataset:
        """The sensitivities as a Dataset over (parameter, mode), CF units and long names."""
        import xarray as xr

        def var(dims, data, units, long_name):
            return (dims, data, {"units": units, "long_name": long_name})

        per = [f"1/rev/({u})" if u != "1" else "1/rev" for u in self.units]
        return xr.Dataset(
            {
                "damping": var("mode", self.damping, "1/rev",
                               "modal damping, -Re(eta) (> 0 stable)"),
                "frequency": var("mode", self.frequency, "1/rev", "modal frequency, Im(eta)"),
                "value": var("parameter", self.values, "various (see parameter_units)",
                             "nominal parameter value"),
                "parameter_units": var("parameter", np.array(self.units, dtype=str), "1",
                                       "unit of each parameter"),
                "parameter_long_name": var("parameter", np.array(self.long_names, dtype=str),
                                           "1", "description of each parameter"),
                "scale": var("parameter", self.scales, "various (see parameter_units)",
                             "normalizing scale of the parameter (its value, or a "
                             "reference size where the value is 0)"),
                "d_damping": var(("parameter", "mode"), self.d_damping,
                                 "1/rev per parameter unit (see d_damping_units)",
                                 "derivative of the damping with respect to the parameter"),
                "d_damping_units": var("parameter", np.array(per, dtype=str), "1",
                                       "unit of d_damping for each parameter"),
                "d_frequency": var(("parameter", "mode"), self.d_frequency,
                                   "1/rev per parameter unit (see d_damping_units)",
                                   "derivative of the frequency with respect to the parameter"),
                "normalized_damping": var(("parameter", "mode"), self.normalized_damping,
                                          "1/rev", "scale * d(damping)/d(parameter)"),
                "normalized_frequency": var(("parameter", "mode"), self.normalized_frequency,
                                            "1/rev", "scale * d(frequency)/d(parameter)"),
                "separation": var("mode", self.separation, "1",
                                  "relative distance to the nearest other eigenvalue"),
                "condition": var("mode", self.condition, "1",
                                 "eigenvalue condition number |u||v|/|u^H v|"),
            },
            coords={"parameter": list(self.parameters), "mode": list(self.labels)},
            attrs={"method": self.method.value, "held": self.held.value,
                   "Conventions": "CF-1.10"},
        )


# ---------------------------------------------------------------------------------------
# Frozen-equilibrium sensitivities
# ---------------------------------------------------------------------------------------


AERO_STEP = 1e-7
"""Forward-difference step of the aerodynamic Jacobian in the perturbed linearizations:
that of ``linearize`` (the derivative is of the very matrices whose eigenvalues are
reported). Its round-off, ~1e-9 of the aerodynamic part of A, changes irregularly with
the parameter; a larger step lowers it, but the scatter that limits the derivatives with
respect to EA comes from the condensed axial DOF (``rotor.model``), not from here."""

AFFINE_STEP = 1.0
"""Step (a fraction of the scale) of the one-sided difference for parameters in which A is
affine at the frozen equilibrium: exact for any step, so a large one (the parameter
doubled) keeps the round-off of A (~1e-10 absolute, from the aerodynamic differences)
small beside a weak dependence such as that on c_d0 (2e-8 of dA at this step, 3e-6 at
0.1 of it)."""


def _matrices(rotor: RotorModel, equilibrium: Equilibrium, samples: int,
              aero_step: float) -> FloatArray:
    """A(psi_k) (ns, N, N) of ``rotor`` about the frozen equilibrium (``linearize`` with
    the aerodynamic difference step ``aero_step``)."""
    psi = np.arange(samples) * 2 * np.pi / samples
    r, rd = equilibrium.response.evaluate(psi)
    k, c = tangent_jacobian(rotor, equilibrium.controls, equilibrium.flight,
                            step=aero_step)(psi, r, rd)
    return first_order(rotor.modal_mass, k, c)


def _structural(rotor: RotorModel, equilibrium: Equilibrium,
                samples: int) -> tuple[FloatArray, FloatArray]:
    """Modal structural tangents (K_s, C_s) (ns, n, n) about the frozen equilibrium."""
    psi = np.arange(samples) * 2 * np.pi / samples
    r, rd = equilibrium.response.evaluate(psi)
    out = structural_tangents(rotor, equilibrium.controls, psi, r, rd)
    return out[4], out[5]


@dataclass
class _Nominal:
    """The unperturbed matrices, formed when a one-sided difference first needs them."""

    matrices: FloatArray | None = None
    structural: tuple[FloatArray, FloatArray] | None = None


def system_derivative(
    rotor: RotorModel,
    equilibrium: Equilibrium,
    parameter: Parameter,
    samples: int,
    relative_step: float | None = None,
    aero_step: float = AERO_STEP,
    nominal: _Nominal | None = None,
) -> FloatArray:
    """dA(psi_k)/dp (ns, N, N) at the frozen equilibrium.

    Central differences of the linearization of the perturbed rotor (step
    ``relative_step * parameter.scale``, the parameter's own ``step`` by default); for a
    parameter in which A is affine (``parameter.affine``) a one-sided difference from the
    unperturbed matrices, which is exact, with the step ``AFFINE_STEP``; for a structural
    one (``parameter.structural``) that of the structural tangents alone. ``nominal``
    keeps the unperturbed matrices between calls (filled as needed).
    """
    cache = _Nominal() if nominal is None else nominal
    scale = parameter.scale(rotor)
    if parameter.affine and parameter.structural:
        h = AFFINE_STEP * scale
        if cache.structural is None:
            cache.structural = _structural(rotor, equilibrium, samples)
        k0, c0 = cache.structural
        k, c = _structural(parameter.perturbed(rotor, h), equilibrium, samples)
        out = first_order(rotor.modal_mass, (k - k0) / h, (c - c0) / h)
        out[:, : rotor.n_modes, rotor.n_modes:] = 0.0  # the identity block does not move
        return out
    if parameter.affine:
        h = AFFINE_STEP * scale
        if cache.matrices is None:
            cache.matrices = _matrices(rotor, equilibrium, samples, aero_step)
        return (_matrices(parameter.perturbed(rotor, h), equilibrium, samples, aero_step)
                - cache.matrices) / h
    h = (parameter.step if relative_step is None else relative_step) * scale
    ahead = _matrices(parameter.perturbed(rotor, h), equilibrium, samples, aero_step)
    behind = _matrices(parameter.perturbed(rotor, -h), equilibrium, samples, aero_step)
    return (ahead - behind) / (2.0 * h)


def _aero_tangents(rotor: RotorModel, equilibrium: Equilibrium, state: BladeState,
                   maps: tuple[FloatArray, FloatArray, FloatArray],
                   aero_step: float) -> tuple[FloatArray, FloatArray]:
    """Modal aerodynamic tangents (K_a, C_a) (..., nq, n, n) of ``tangent_jacobian`` for
    states (..., nq, n_dof) and their maps (..., nq, n_dof, n) (``structural_tangents``),
    every leading member in one batch of ``directional_aero_loads``."""
    g_q = maps[0]
    lead, nd, n = g_q.shape[:-3], g_q.shape[-2], g_q.shape[-1]
    nq = int(np.prod(g_q.shape[:-2]))
    flat = BladeState(
        psi=np.broadcast_to(state.psi, g_q.shape[:-2]).ravel(),
        q=np.reshape(state.q, (nq, nd)), qd=np.reshape(state.qd, (nq, nd)),
        qdd=np.zeros((nq, nd)),
        pitch=np.broadcast_to(state.pitch, g_q.shape[:-2]).ravel())
    dq, dqd = modal_directions(*(m.reshape(nq, nd, n) for m in maps))
    loads = directional_aero_loads(rotor, equilibrium.controls, equilibrium.flight, flat, dq,
                                   dqd, aero_step)
    dload = modal_aero_derivative(rotor, loads, nq, 2 * n, aero_step)
    k_a = np.transpose(dload[:, :n, :], (0, 2, 1)).reshape((*lead, -1, n, n))
    c_a = np.transpose(dload[:, n:, :], (0, 2, 1)).reshape((*lead, -1, n, n))
    return k_a, c_a


def _lower(mass: FloatArray, stiffness: FloatArray, damping: FloatArray) -> FloatArray:
    """The derivative of ``first_order(mass, K, C)`` for dK, dC: its lower blocks alone
    (the identity block does not move)."""
    out = first_order(mass, stiffness, damping)
    n = mass.shape[0]
    out[..., :n, n:] = 0.0
    return out


def _stiffness_of(parameter: Parameter, rotor: RotorModel, delta: float) -> FloatArray:
    assert isinstance(parameter, (StiffnessEntry, ShearCorrection))
    return parameter.stiffness(rotor, delta)


_AERODYNAMIC = (LockNumber, ProfileDrag, LiftSlope)
"""Parameters that change the aerodynamic loads alone: the beam, and so the structural
tangents and the condensed axial DOF at the frozen equilibrium, are those of the nominal
rotor."""


def system_derivatives(
    rotor: RotorModel,
    equilibrium: Equilibrium,
    parameters: Sequence[Parameter],
    samples: int,
    relative_step: float | None = None,
    aero_step: float = AERO_STEP,
) -> FloatArray:
    """dA(psi_k)/dp (p, ns, N, N) of every parameter at the frozen equilibrium.

    As :func:`system_derivative` parameter by parameter, with the linearizations shared:
    the nominal structural tangents and axial maps once; the structural stiffness entries
    (affine: one-sided at ``AFFINE_STEP``) by the modal stiffness block alone at the
    nominal state and zero rates (``rotor.jacobian.batched_modal_stiffness``: off the
    extension row the axial rows, the axial maps and the damping tangent do not move, bit
    for bit, so that block is the whole change); the modal damping ratios
    exactly (``C`` is linear in them: Phi^T dC Phi, no assembly); the aerodynamic
    parameters with the nominal structural tangents and maps (the Lock number exactly:
    the loads are proportional to the air density, so dA = (A - A_s) / gamma with A_s the
    structural part); the others (the extension row, k_h, k_v, precone, pretwist) by
    their own linearizations (``system_derivative``: both sides of the stiffness entries
    and shear factors in one batched condensation with their loads in one batch were
    measured slower than one linearization at a time, 1.6-2.1 s against 1.2 s for the
    eight of this rotor).
    """
    params = tuple(parameters)
    controls = equilibrium.controls
    psi = np.arange(samples) * 2 * np.pi / samples
    r, rd = equilibrium.response.evaluate(psi)
    mass = rotor.modal_mass
    phi = rotor.basis
    out: list[FloatArray | None] = [None] * len(params)
    tangents = structural_tangents(rotor, controls, psi, r, rd)
    state, maps = tangents[3], tangents[6:]
    need_aero = any(isinstance(p, _AERODYNAMIC) for p in params)
    k_a0, c_a0 = _aero_tangents(rotor, equilibrium, state, maps, aero_step) if need_aero \
        else (None, None)

    def step_of(p: Parameter) -> float:
        return (p.step if relative_step is None else relative_step) * p.scale(rotor)

    condensed = rotor.axial_treatment is AxialTreatment.CONDENSED
    affine_k = []
    for idx, p in enumerate(params):
        if isinstance(p, ModalDamping):
            dc = phi.T @ p.unit_damping(rotor) @ phi
            out[idx] = np.broadcast_to(_lower(mass, np.zeros_like(dc), dc),
                                       (samples, 2 * len(dc), 2 * len(dc))).copy()
        elif isinstance(p, LockNumber):
            assert k_a0 is not None and c_a0 is not None
            out[idx] = _lower(mass, -k_a0, -c_a0) / rotor.lock_number
        elif isinstance(p, _AERODYNAMIC):
            h = step_of(p)
            k_p, c_p = _aero_tangents(p.perturbed(rotor, h), equilibrium, state, maps,
                                      aero_step)
            k_m, c_m = _aero_tangents(p.perturbed(rotor, -h), equilibrium, state, maps,
                                      aero_step)
            out[idx] = _lower(mass, -(k_p - k_m) / (2 * h), -(c_p - c_m) / (2 * h))
        elif isinstance(p, StiffnessEntry) and p.affine and p.structural and condensed:
            affine_k.append(idx)
    if affine_k:
        # off the extension row the axial rows, the axial maps and the damping tangent are
        # those of the nominal rotor: the change is that of the modal stiffness block alone
        # (one entry per assembly: larger batches were measured no faster)
        k0 = batched_modal_stiffness(rotor, state, rotor.beam.stiffness[None])[0]
        for i in affine_k:
            h = AFFINE_STEP * params[i].scale(rotor)
            k = batched_modal_stiffness(rotor, state, _stiffness_of(params[i], rotor, h)[None])
            dk = (k[0] - k0) / h
            out[i] = _lower(mass, dk, np.zeros_like(dk))
    for idx, p in enumerate(params):
        if out[idx] is None:
            out[idx] = system_derivative(rotor, equilibrium, p, samples, relative_step,
                                         aero_step)
    return np.array(out)


def _magnus_steps(system: PeriodicLinearSystem,
                  steps: int) -> tuple[FloatArray, FloatArray, FloatArray]:
    """The samples A_j (ns, N, N), the Magnus exponents Omega_k and the steps
    E_k = exp(Omega_k) (steps, N, N) of ``floquet.transition_matrix_magnus`` (step k on
    the samples 2k, 2k + 1, 2k + 2)."""
    ns = system.n_samples
    assert 2 * steps == ns  # the steps on the sample grid
    a = system.matrices
    h = system.period / steps
    a0, a1, a2 = a[0:ns:2], a[1:ns:2], np.roll(a, -2, axis=0)[0:ns:2]
    omega = h / 6 * (a0 + 4 * a1 + a2) - h * h / 12 * (a0 @ a2 - a2 @ a0)
    return a, omega, expm(omega)


def _frechet_at(omega: FloatArray, direction: ComplexArray) -> ComplexArray:
    """L_exp(Omega, Y) for a batch (..., N, N): the upper right block of
    exp([[Omega, Y], [0, Omega]]) (Najm, Al-Mohy & Higham 2009, Eq. 1.3 and Sec. 2), each
    Y scaled to the norm of its Omega first (L is linear in Y) so that the scaling and
    squaring of the block matrix is that of Omega."""
    n = omega.shape[-1]
    size = np.abs(direction).max(axis=(-2, -1), keepdims=True)
    ref = np.abs(omega).max(axis=(-2, -1), keepdims=True)
    factor = np.where(size > 0, ref / np.where(size > 0, size, 1.0), 1.0)
    block = np.zeros((*direction.shape[:-2], 2 * n, 2 * n), complex)
    block[..., :n, :n] = omega
    block[..., n:, n:] = omega
    block[..., :n, n:] = direction * factor
    return expm(block)[..., :n, n:] / factor


def _magnus_weights(a: FloatArray, omega: FloatArray, steps_exp: FloatArray,
                    left: ComplexArray, right: ComplexArray, period: float) -> ComplexArray:
    """Weights W (ns, m, N, N) with u_m^H dPhi v_m = sum_j sum_ab W[j, m, a, b] dA_j[a, b]
    for the monodromy Phi = E_K ... E_1 of the Magnus steps and any change dA_j of the
    samples: the adjoint of the propagation of dPhi.

    u^H dPhi v = sum_k a_k^H dE_k b_k with a_k^H = u^H E_K ... E_{k+1} and
    b_k = E_{k-1} ... E_1 v, and a^H L_exp(Omega, dOmega) b = tr(Z dOmega) with
    Z = L_exp(Omega, b a^H) (the Frechet derivative of the exponential is self-adjoint
    under tr(X Y)); the trace against dOmega_k = h/6 (dA_0 + 4 dA_1 + dA_2)
    - h^2/12 ([dA_0, A_2] + [A_0, dA_2]) then gives each sample's weight. ``left``,
    ``right`` (N, m): u and v of each mode."""
    ns, steps = len(a), len(omega)
    h = period / steps
    after = np.empty((steps, *left.shape), complex)  # a_k
    before = np.empty_like(after)  # b_k
    after[-1], before[0] = left, right
    for k in range(steps - 1, 0, -1):
        after[k - 1] = steps_exp[k].T @ after[k]
    for k in range(1, steps):
        before[k] = steps_exp[k - 1] @ before[k - 1]
    outer = np.einsum("kim,kjm->kmij", before, after.conj())  # b_k a_k^H
    z = _frechet_at(np.broadcast_to(omega[:, None], outer.shape), outer)  # (steps, m, N, N)
    a0, a2 = a[0:ns:2, None], np.roll(a, -2, axis=0)[0:ns:2, None]
    trace = np.zeros((ns, *z.shape[1:]), complex)  # tr(T_j dA_j) per sample
    trace[0:ns:2] += h / 6 * z - h * h / 12 * (a2 @ z - z @ a2)
    trace[1:ns:2] += 4 * h / 6 * z
    trace[(np.arange(steps) * 2 + 2) % ns] += h / 6 * z - h * h / 12 * (z @ a0 - a0 @ z)
    return np.swapaxes(trace, -1, -2)


def _eigenvectors(matrix: FloatArray, targets: ComplexArray):
    """The eigenvalues of ``matrix`` nearest ``targets`` (m,), their left and right
    eigenvectors u, v (N, m), u^H v, relative separation and condition numbers."""
    lam, left, right = eig(matrix, left=True, right=True)
    idx = np.array([int(np.argmin(np.abs(lam - t))) for t in targets])
    scale = np.maximum(np.abs(lam[idx]), 1e-300)
    others = np.abs(lam[None, :] - lam[idx, None])
    others[np.arange(len(idx)), idx] = np.inf
    separation = others.min(axis=1) / scale
    u, v = left[:, idx], right[:, idx]
    uv = np.einsum("im,im->m", u.conj(), v)
    condition = np.linalg.norm(u, axis=0) * np.linalg.norm(v, axis=0) / np.abs(uv)
    return lam[idx], u, v, uv, separation, condition


def _eigen_derivatives(matrix: FloatArray, d_matrix: FloatArray, targets: ComplexArray,
                       repeated: float):
    """d lambda (p, m) of the eigenvalues of ``matrix`` nearest ``targets`` (m,), with
    their relative separation and condition numbers."""
    lam, u, v, uv, separation, condition = _eigenvectors(matrix, targets)
    d_lam = np.einsum("im,pij,jm->pm", u.conj(), d_matrix, v) / uv[None, :]
    d_lam[:, separation < repeated] = np.nan
    return lam, d_lam, separation, condition


def _exponent_derivatives(system: PeriodicLinearSystem, result: StabilityResult,
                          derivs: FloatArray, repeated: float,
                          modes: Sequence[int] | None = None):
    """d eta (p, modes) of the result's exponents for dA (p, ns, N, N), with each mode's
    relative separation and condition number (the module docstring); with ``modes``
    (indices of the result's modes) the Floquet weights of those alone, NaN elsewhere."""
    if result.method is StabilityMethod.CONSTANT:
        d_mean = derivs.mean(axis=1)
        _, d_eta, sep, cond = _eigen_derivatives(system.mean(), d_mean, result.exponents,
                                                 repeated)
    else:
        if system.n_samples % 2:
            raise InputError("samples", system.n_samples,
                             "an even number (Magnus steps on the sample grid)")
        a, omega, steps_exp = _magnus_steps(system, system.n_samples // 2)
        phi = np.eye(system.size)
        for e in steps_exp:
            phi = e @ phi
        lam, u, v, uv, sep, cond = _eigenvectors(phi, result.multipliers)
        chosen = np.arange(len(lam)) if modes is None else np.asarray(modes, int)
        weights = _magnus_weights(a, omega, steps_exp, u[:, chosen], v[:, chosen],
                                  system.period)
        d_lam = np.full((len(derivs), len(lam)), np.nan, complex)
        d_lam[:, chosen] = np.einsum("jmab,pjab->pm", weights, derivs) / uv[None, chosen]
        d_lam[:, sep < repeated] = np.nan
        miss = np.abs(lam - result.multipliers).max() / max(np.abs(lam).max(), 1e-300)
        if miss > 1e-8:
            raise InputError("result", f"multipliers off by {miss:.1e}",
                             "a Floquet result of this system by the default Magnus steps")
        d_eta = d_lam / (system.period * lam[None, :])
    return d_eta, sep, cond


def stability_sensitivity(
    rotor: RotorModel,
    equilibrium: Equilibrium,
    system: PeriodicLinearSystem,
    result: StabilityResult,
    parameters: Sequence[Parameter] | None = None,
    *,
    relative_step: float | None = None,
    aero_step: float = AERO_STEP,
    repeated: float = REPEATED,
) -> Sensitivity:
    """Frozen-equilibrium derivatives of every mode's damping and frequency.

    Parameters
    ----------
    rotor : RotorModel
        The rotor of the stability point.
    equilibrium : Equilibrium
        Its periodic equilibrium (held fixed).
    system : PeriodicLinearSystem
        The linearization about it (``stability.analyse``'s ``system`` or a
        ``TrimmedStability.system``).
    result : StabilityResult
        Its modes, Floquet (fourth-order Magnus, the default steps: half the samples) or
        constant coefficient.
    parameters : sequence of Parameter, optional
        Default :func:`standard_parameters`.
    relative_step : float, optional
        Central-difference step of the linearization, a fraction of each parameter's
        scale (-); each parameter's ``step`` by default (1e-3; 0.1 for c_d0 and a0).
    aero_step : float
        Forward-difference step of the aerodynamic Jacobian in the perturbed
        linearizations (nondimensional modal coordinates; see ``AERO_STEP``).
    repeated : float
        Relative eigenvalue separation below which derivatives are NaN (-).
    """
    params = tuple(standard_parameters(rotor) if parameters is None else parameters)
    if not params:
        raise InputError("parameters", "()", "at least one parameter")
    derivs = system_derivatives(rotor, equilibrium, params, system.n_samples, relative_step,
                                aero_step)
    d_eta, sep, cond = _exponent_derivatives(system, result, derivs, repeated)
    return _sensitivity(rotor, params, result, d_eta, sep, cond, Held.EQUILIBRIUM)


def _sensitivity(rotor: RotorModel, params: Sequence[Parameter], result: StabilityResult,
                 d_eta: ComplexArray, separation: FloatArray, condition: FloatArray,
                 held: Held) -> Sensitivity:
    return Sensitivity(
        parameters=tuple(p.name for p in params),
        units=tuple(p.units for p in params),
        long_names=tuple(p.long_name for p in params),
        labels=result.labels,
        damping=result.damping.copy(),
        frequency=result.frequency.copy(),
        values=np.array([p.value(rotor) for p in params]),
        scales=np.array([normalizing_scale(p, rotor) for p in params]),
        d_damping=-d_eta.real,
        d_frequency=d_eta.imag,
        separation=separation,
        condition=condition,
        method=result.method,
        held=held,
    )


def point_sensitivity(
    rotor: RotorModel,
    point: TrimmedStability,
    parameters: Sequence[Parameter] | None = None,
    **options,
) -> Sensitivity:
    """Frozen-equilibrium sensitivities of a stability point (``stability.analyse``) of
    the single blade with quasi-steady loads.

    Raises
    ------
    InputError
        A point with fixed-frame subsystems or Leishman–Beddoes states, whose system
        derivative this does not form.
    """
    _single_blade(point)
    assert isinstance(point.equilibrium, Equilibrium)  # quasi-steady loads
    return stability_sensitivity(rotor, point.equilibrium, point.system, point.result,
                                 parameters, **options)


# ---------------------------------------------------------------------------------------
# Re-trimmed (total) sensitivities
# ---------------------------------------------------------------------------------------


def _nearest(exponents: ComplexArray, targets: ComplexArray) -> ComplexArray:
    """The exponents nearest the targets by multiplier (whole-per-rev shifts ignored),
    with the frequency moved by whole per rev to the target's."""
    lam = np.exp(2 * np.pi * exponents)
    out = []
    for t in targets:
        k = int(np.argmin(np.abs(lam - np.exp(2 * np.pi * t))))
        e = exponents[k]
        out.append(complex(e.real, e.imag + np.round(t.imag - e.imag)))
    return np.array(out)


def _single_blade(point: TrimmedStability) -> None:
    if point.multiblade is not None or point.models.aero.has_states:
        raise InputError("models", point.models.describe(),
                         "quasi-steady loads without fixed-frame subsystems (the single "
                         "blade's system derivative)")


def _trim_of(point: TrimmedStability):
    """The trim of a single-blade quasi-steady point (refused otherwise)."""
    nominal = point.trim
    if nominal is None or nominal.condition is None:
        raise InputError("point", "an analysis about a fixed-control equilibrium",
                         "a point about a trim (trim.trim)")
    _single_blade(point)
    return nominal


def retrimmed_sensitivity(
    rotor: RotorModel,
    point: TrimmedStability,
    parameters: Sequence[Parameter],
    *,
    relative_step: float = RELATIVE_STEP,
) -> Sensitivity:
    """Total derivatives: the point re-trimmed with each perturbed rotor (its trim's
    condition, target and models), eigenvalues differenced centrally (two trims per
    parameter, each started from the nominal trim).

    Parameters
    ----------
    rotor : RotorModel
        The rotor of ``point``.
    point : TrimmedStability
        The nominal point, about a trim (``stability.analyse`` of ``trim.trim``).
    parameters : sequence of Parameter
    relative_step : float
        Step of the differences, a fraction of each parameter's scale (-).
    """
    from rotorelastic.stability.point import analyse
    from rotorelastic.trim import trim

    nominal = _trim_of(point)
    params = tuple(parameters)
    res = point.result
    d_eta = np.zeros((len(params), len(res.labels)), complex)
    for k, p in enumerate(params):
        h = relative_step * p.scale(rotor)
        sides = []
        for sign in (1.0, -1.0):
            other_rotor = p.perturbed(rotor, sign * h)
            tr = trim(other_rotor, nominal.condition, nominal.target, nominal.models,
                      neighbour=nominal)
            other = analyse(other_rotor, tr, point.models, res.method, reference=res,
                            samples=point.system.n_samples)
            sides.append(_nearest(other.result.exponents, res.exponents))
        d_eta[k] = (sides[0] - sides[1]) / (2 * h)
    n = len(res.labels)
    return _sensitivity(rotor, params, res, d_eta, np.full(n, np.nan), np.full(n, np.inf),
                        Held.TRIM)


def trimmed_sensitivity(
    rotor: RotorModel,
    point: TrimmedStability,
    parameters: Sequence[Parameter],
    *,
    relative_step: float | None = None,
    aero_step: float = AERO_STEP,
    repeated: float = REPEATED,
    settings: TrimSettings | None = None,
    modes: Sequence[str] | None = None,
) -> Sensitivity:
    """Total derivatives through the trim without re-trimming: the trimmed equilibrium's
    change by the implicit function theorem (``trim.derivative.trim_tangents``), and dA
    as the central difference of the linearizations of the rotors at p +- h about the
    equilibria moved to first order with them; then the exponents' derivatives by the
    adjoint of the Magnus product, as the frozen sensitivities (the module docstring).

    The same derivatives as :func:`retrimmed_sensitivity` (the same modal basis; the
    trim's convergence and the step's truncation apart) for four linear blade responses,
    one solve with the trim Jacobian and two linearizations per parameter, where that
    takes two converged trims and two stability analyses.

    Parameters
    ----------
    rotor : RotorModel
        The rotor of ``point``.
    point : TrimmedStability
        The nominal point about a quasi-steady Newton trim (``stability.analyse`` of
        ``trim.trim``), single blade.
    parameters : sequence of Parameter
    relative_step : float, optional
        Central-difference step, a fraction of each parameter's scale (-); each
        parameter's ``step`` by default.
    aero_step : float
        Forward-difference step of the aerodynamic Jacobian in the linearizations.
    repeated : float
        Relative eigenvalue separation below which derivatives are NaN (-).
    settings : TrimSettings, optional
        Those the trim was solved with (the default settings by default).
    modes : sequence of str, optional
        Labels of the modes whose derivatives are wanted (Floquet: the weights of the
        Magnus adjoint, one Frechet derivative per mode and step, are formed for those
        alone); the others are NaN. Every mode by default.
    """
    from rotorelastic.trim import TrimSettings as Settings
    from rotorelastic.trim.derivative import trim_tangents

    nominal = _trim_of(point)
    params = tuple(parameters)
    if not params:
        raise InputError("parameters", "()", "at least one parameter")
    steps = [(p.step if relative_step is None else relative_step) * p.scale(rotor)
             for p in params]
    sides = [(p.perturbed(rotor, h), p.perturbed(rotor, -h), h)
             for p, h in zip(params, steps, strict=True)]
    tangents = trim_tangents(rotor, nominal, sides, Settings() if settings is None else settings)
    samples = point.system.n_samples
    derivs = np.array([
        (_matrices(ahead, t.ahead, samples, aero_step)
         - _matrices(behind, t.behind, samples, aero_step)) / (2 * h)
        for (ahead, behind, h), t in zip(sides, tangents, strict=True)])
    chosen = None if modes is None else [point.result.index(m) for m in modes]
    d_eta, sep, cond = _exponent_derivatives(point.system, point.result, derivs, repeated,
                                             chosen)
    return _sensitivity(rotor, params, point.result, d_eta, sep, cond, Held.TRIM)


__all__ = [
    "RELATIVE_STEP",
    "REPEATED",
    "Held",
    "LiftSlope",
    "LockNumber",
    "ModalDamping",
    "Parameter",
    "Precone",
    "Pretwist",
    "ProfileDrag",
    "Sensitivity",
    "ShearCorrection",
    "StiffnessEntry",
    "normalizing_scale",
    "point_sensitivity",
    "retrimmed_sensitivity",
    "stability_sensitivity",
    "standard_parameters",
    "system_derivative",
    "system_derivatives",
    "trimmed_sensitivity",
]
