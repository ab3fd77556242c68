"""The rotor: one elastic blade, its modal basis, its aerodynamics and inflow, composed.

This is the seam between the physics and the solvers (``response``, ``trim``,
``stability``). It exposes the blade's modal equations of motion in the form the time
finite elements and the Floquet analysis take,

    Mbar r'' + g(psi, r, r'; controls, flight, inflow) = 0,

(the seed paper's Eqs. 9-10: q = q0 + Phi r, every nonlinear structural and
aerodynamic term kept in g), the blade root loads, and the hub loads of all blades in the
fixed frame. Everything is nondimensional: lengths by R, time by 1/Omega (psi = Omega t),
mass per length by m0 (the blade's mean), so forces by m0 Omega^2 R^2 and moments by
m0 Omega^2 R^3 (per blade; hub coefficients use the rotor's rho pi R^2 (Omega R)^2).

Modal reduction. The basis Phi holds the lowest rotating modes about the steady state q0
under centrifugal load. How the axial DOF enter is an :class:`AxialTreatment`:

* ``CONDENSED`` (the default): Phi is restricted to the non-axial DOF, and the axial DOF
  are not modal coordinates: at each instant they solve their own equilibrium
  quasi-statically, so the blade's centrifugal tension and the axial foreshortening of
  bending, u ~ -1/2 int (v'^2 + w'^2) (and its Coriolis force in lag), are those of the
  nonlinear beam rather than of a truncated axial series; the axial inertia is neglected.
* ``MODAL``: q = q0 + Phi r for every DOF. The axial motion is what the basis holds: the
  axial components of the coupled rotating modes (the linearized foreshortening about q0)
  and the extension mode(s), with their inertia; the quadratic foreshortening is not
  relaxed, as in a modal reduction of the full beam that keeps the axial DOF in the
  basis (the seed's 3 flap, 2 lag, 2 torsion and 1 extension mode).

The mass matrix of the modal equations is Phi^T M(q0) Phi; the products of accelerations
with deflections are neglected.

Aerodynamic loads are evaluated at the beam's Gauss points from the deformed blade
(positions and velocities of the elastic axis, bending slopes, elastic twist), the
control pitch, the advance ratio, the shaft tilt and the inflow (``rotorelastic.inflow``),
with the section model chosen (``rotorelastic.aero``).
"""

from __future__ import annotations

import dataclasses
import enum
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
from numpy.typing import NDArray
from scipy.linalg import lu_factor

from rotorelastic.aero import (
    QuasiSteady,
    SectionGeometry,
    SectionKinematics,
    SectionLoadModel,
    SectionLoads,
    SectionState,
    StationAirfoils,
    section_kinematics,
    virtual_work_loads,
)
from rotorelastic.aero.kinematics import check_flight
from rotorelastic.beam import Blade, BladeModel, assemble, discretize
from rotorelastic.beam.derive import FIELDS
from rotorelastic.beam.kernels import contiguous
from rotorelastic.beam.model import AXIAL_ACCELERATION_STEP, axial_motion, formed
from rotorelastic.errors import InputError, SolutionError
from rotorelastic.frames import rotating_to_hub, undeformed_to_rotating
from rotorelastic.inflow.drees import InducedInflow
from rotorelastic.inflow.tiploss import prandtl_tip_loss
from rotorelastic.modes import ModeKind, Modes, rotating_modes, steady_state
from rotorelastic.modes.basis import ModeCounts, describe, select_modes
from rotorelastic.rotor import _aero_kernel, _compiled_residual

_F = {name: i for i, name in enumerate(FIELDS)}


class TipLoss(enum.Enum):
    """Tip loss of the quasi-steady section lift.

    ``NONE`` (the default): the section loads as the airfoil gives them. ``PRANDTL``: the
    lift at each section (its circulatory and apparent-mass parts, and the pitching
    moment of that lift about the elastic axis) times Prandtl's factor F(r, phi_bar) of
    :func:`rotorelastic.inflow.prandtl_tip_loss` in Leishman's small-angle form
    (*Principles of Helicopter Aerodynamics*, 2nd ed., 2006, Sec. 3.3.6), the form
    ``inflow.hover_bemt_inflow`` uses. phi_bar = lambda_bar / r with lambda_bar =
    mu tan(alpha_s) + lambda_0 the disk-mean total inflow of the flight: in hover with a
    uniform inflow this is the local inflow angle of momentum theory; in forward flight it
    is the azimuthally averaged inflow angle (the usual engineering extension of the
    hover factor, e.g. Leishman Sec. 3.3.6 and Johnson, *Helicopter Theory*, 1980,
    Sec. 4.1.4, whose tip-loss factor B = 1 - sqrt(2 C_T) / N is its integral), so F is
    a fixed weight per section for a flight condition and the linearized (Floquet)
    equations see it as such. Where lambda_bar <= 0 F = 1 (its limit as phi -> 0+). The
    profile drag is not scaled. Only the quasi-steady loads of ``aero_loads`` carry it
    (the trim, the periodic response, the quasi-steady Floquet analysis); the
    Leishman–Beddoes loads of ``rotor.unsteady`` are computed without it. No root-loss
    factor is applied: the root cut-out (``build_rotor(aero_start=...)``, the case's
    ``blade.root_cutout``) already removes every aerodynamic load inboard of it through
    ``aero_weight``.
    """

    NONE = "none"
    PRANDTL = "prandtl"


class AxialTreatment(enum.Enum):
    """How the blade's axial DOF enter the modal equations.

    ``CONDENSED``: quasi-static condensation; at each instant the axial DOF solve their
    equilibrium for the bending and torsion the modes give (exact foreshortening, no
    axial inertia), and the basis has its axial rows zeroed. ``MODAL``: the axial DOF
    move only through the modal basis, q = q0 + Phi r, with the extension mode(s) among
    the basis modes and the axial inertia in the modal mass; no axial solve.
    """

    CONDENSED = "condensed"
    MODAL = "modal"


@dataclass(frozen=True)
class Controls:
    """Blade pitch controls (rad): theta = theta_0.75 + theta_tw (x - 0.75) + theta_1c cos psi
    + theta_1s sin psi (the seed paper's nomenclature)."""

    collective: float = 0.0
    cosine: float = 0.0
    sine: float = 0.0

    def pitch(self, psi: NDArray | float) -> NDArray:
        """theta_0.75 + theta_1c cos psi + theta_1s sin psi (rad)."""
        psi = np.asarray(psi, dtype=float)
        return self.collective + self.cosine * np.cos(psi) + self.sine * np.sin(psi)

    def pitch_rate(self, psi: NDArray | float) -> NDArray:
        """d theta / d psi (rad per rad of azimuth)."""
        psi = np.asarray(psi, dtype=float)
        return -self.cosine * np.sin(psi) + self.sine * np.cos(psi)

    def pitch_acceleration(self, psi: NDArray | float) -> NDArray:
        psi = np.asarray(psi, dtype=float)
        return -self.cosine * np.cos(psi) - self.sine * np.sin(psi)


@dataclass(frozen=True)
class Flight:
    """Operating condition of the rotor disk.

    Parameters
    ----------
    advance_ratio : float
        mu = V cos(alpha_s) / (Omega R) (-).
    shaft_tilt : float
        alpha_s, disk tilt, positive forward (nose down) (rad).
    inflow : InducedInflow or None
        Inflow distribution (``LinearInflow``, ``PittPetersInflow``: anything with
        ``freestream``, ``induced``, ``k_x``, ``k_y`` and ``induced_at(r, psi)``); None for
        no induced inflow.
    """

    advance_ratio: float = 0.0
    shaft_tilt: float = 0.0
    inflow: InducedInflow | None = None

    def __post_init__(self) -> None:
        if not 0.0 <= self.advance_ratio <= 1.0:
            raise InputError("advance_ratio", self.advance_ratio, "0 <= mu <= 1")

    def induced(self, r: NDArray, psi: NDArray) -> NDArray:
        if self.inflow is None:
            return np.zeros(np.broadcast_shapes(np.shape(r), np.shape(psi)))
        return self.inflow.induced_at(r, psi)


@dataclass(frozen=True, eq=False)
class RotorModel:
    """A rotor of identical blades, reduced on the blade's rotating modes.

    Build with :func:`build_rotor`. Attributes are nondimensional.

    Attributes
    ----------
    beam : BladeModel
    modes : Modes
        Rotating modes about ``q0`` (the basis is ``basis``).
    q0 : ndarray (n_dof,)
        Steady state under centrifugal load at the reference pitch.
    basis : ndarray (n_dof, n_modes)
        Phi: the chosen modes, with their axial rows zeroed where the axial DOF are
        condensed (``axial_treatment``).
    modal_mass : ndarray (n_modes, n_modes)
    blades : int
    chord : float
        c / R.
    solidity : float
        sigma = N c / (pi R).
    air_density : float
        rho R^2 / m0 (from the Lock number).
    lock_number : float
    speed_of_sound : float
        a / (Omega R) = 1 / M_tip.
    elastic_axis : float
        Chord fraction of the elastic axis aft of the leading edge.
    aero : object
        Section load model (``QuasiSteady`` by default).
    reference_pitch : float
        Collective at 0.75 R at which the modes were computed (rad).
    flap_inertia : float
        I_b / (m0 R^3), blade flap inertia about the rotation axis (point masses
        included).
    section_chord : ndarray (n_elements, n_gauss)
        Chord c / R at the Gauss points (``chord`` is the reference chord of the Lock
        number and the solidity).
    section_elastic_axis : ndarray (n_elements, n_gauss)
        Elastic axis as a chord fraction aft of the leading edge at the Gauss points.
    aero_weight : ndarray (n_elements, n_gauss)
        1 where the blade carries aerodynamic loads, 0 inboard of the root cut-out.
    axial_treatment : AxialTreatment
        Quasi-static condensation of the axial DOF (default) or axial motion through the
        modal basis.
    tip_loss : TipLoss
        None (default) or Prandtl's factor on the section lift (:class:`TipLoss`).
    """

    beam: BladeModel
    modes: Modes
    q0: NDArray[np.float64]
    basis: NDArray[np.float64]
    modal_mass: NDArray[np.float64]
    blades: int
    chord: float
    solidity: float
    air_density: float
    lock_number: float
    speed_of_sound: float
    elastic_axis: float
    aero: SectionLoadModel
    reference_pitch: float
    flap_inertia: float
    axial: NDArray[np.bool_] = field(repr=False)
    axial_lu: tuple = field(repr=False, default=())
    section_chord: NDArray[np.float64] | None = field(repr=False, default=None)
    section_elastic_axis: NDArray[np.float64] | None = field(repr=False, default=None)
    aero_weight: NDArray[np.float64] | None = field(repr=False, default=None)
    axial_treatment: AxialTreatment = AxialTreatment.CONDENSED
    tip_loss: TipLoss = TipLoss.NONE

    def __post_init__(self) -> None:
        shape = self.beam.weights.shape
        if self.section_chord is None:
            object.__setattr__(self, "section_chord", np.full(shape, float(self.chord)))
        if self.section_elastic_axis is None:
            object.__setattr__(
                self, "section_elastic_axis", np.full(shape, float(self.elastic_axis))
            )
        if self.aero_weight is None:
            object.__setattr__(self, "aero_weight", np.ones(shape))

    def section_geometry(self) -> SectionGeometry:
        """Chord, elastic axis and air density of the sections at the Gauss points."""
        assert self.section_chord is not None and self.section_elastic_axis is not None
        return SectionGeometry(
            chord=self.section_chord,
            elastic_axis=self.section_elastic_axis,
            air_density=self.air_density,
        )

    @property
    def n_modes(self) -> int:
        return self.basis.shape[1]

    @property
    def stations(self) -> NDArray[np.float64]:
        """Radial stations r / R of the Gauss points (n_elements, n_gauss)."""
        b = self.beam
        return (b.geometry[:, 0] + b.blade.hub_length / b.blade.radius).reshape(b.weights.shape)

    def with_beam(self, **changes) -> RotorModel:
        """The rotor with fields of its beam replaced (section constants, geometry, damping)
        about the same steady state ``q0`` and basis, the factor of its condensed axial
        tangent formed again for the new beam. The chord step of the axial motion is the
        exact equilibrium only with the K_aa of the beam in use: a stale factor converges
        the axial DOF by iterating, but leaves their rates in error by the relative change
        of EA."""
        beam = dataclasses.replace(self.beam, **changes)
        pitch = self.reference_pitch - float(beam.blade.pitch_at(0.75 * beam.blade.radius))
        zero = np.zeros_like(self.q0)
        system = assemble(beam, self.q0, zero, zero, pitch=pitch)
        return dataclasses.replace(self, beam=beam, axial_lu=_axial_factor(system, self.axial))

    def aligned_to(self, reference: RotorModel) -> RotorModel:
        """This rotor with its basis vectors put in the order and signs of the nearest of
        ``reference``'s (largest |cosine| on the mass-free dot product, a one-to-one
        pairing), the modal mass with them: the same reduced model in coordinates that
        vary smoothly between neighbouring designs, so that the difference of two
        designs' linearizations is the derivative of one smooth family of matrices."""
        a, b = reference.basis, self.basis
        if a.shape != b.shape:
            raise InputError("reference", f"a basis of shape {a.shape}",
                             f"the same shape as this rotor's, {b.shape}")
        cos = (a.T @ b) / np.outer(np.linalg.norm(a, axis=0), np.linalg.norm(b, axis=0))
        order = [-1] * a.shape[1]
        free = set(range(b.shape[1]))
        for k in np.argsort(-np.abs(cos).max(axis=1)):  # the clearest pairs first
            j = max(free, key=lambda c: abs(cos[k, c]))
            order[k] = j
            free.remove(j)
        signs = np.sign(cos[np.arange(a.shape[1]), order])
        signs[signs == 0] = 1.0
        basis = b[:, order] * signs[None, :]
        mass = self.modal_mass[np.ix_(order, order)] * np.outer(signs, signs)
        return dataclasses.replace(self, basis=basis, modal_mass=mass)

    @property
    def basis_description(self) -> str:
        """The modal basis named by its modes ("8 rotating modes: 3 flap, 3 lag, 2 torsion")."""
        return describe(self.modes.kinds[i] for i in basis_mode_indices(self))

    @property
    def builtin_pitch_075(self) -> float:
        """Built-in pitch (root pitch + pretwist) at 0.75 R (rad)."""
        return float(self.beam.blade.pitch_at(0.75 * self.beam.blade.radius))

    def control_pitch(self, controls: Controls, psi: NDArray | float) -> NDArray:
        """Pitch added to the built-in distribution so that theta(0.75 R) follows controls."""
        return controls.pitch(psi) - self.builtin_pitch_075

    @cached_property
    def modal_load_map(self) -> NDArray[np.float64]:
        """Field loads at the Gauss points to the modal loads, (n_elements n_gauss 14,
        n_modes): the generalized load (``beam.generalized_load``) projected on the basis
        in one product."""
        return np.ascontiguousarray(self.beam._integration_map @ self.basis)

    def modal_load(self, field_loads: NDArray) -> NDArray[np.float64]:
        """Modal loads Phi^T Q (..., n_modes) of field loads (..., n_elements, n_gauss, 14)."""
        fl = np.asarray(field_loads, dtype=float)
        return fl.reshape((*fl.shape[:-3], -1)) @ self.modal_load_map

    @cached_property
    def section_map(self) -> NDArray[np.float64]:
        """The linear map from the blade's DOF to what the aerodynamics reads at the Gauss
        points, (n_dof, n_elements n_gauss 6): the displacement of the elastic axis
        (u, v_b + v_s, w_b + w_s) turned into the hub-rotating frame by the precone, then
        the bending slopes v_b', w_b' and the elastic twist phi."""
        b = self.beam
        per_dof = b.fields(np.eye(b.n_dof)).reshape(b.n_dof, -1, len(FIELDS))
        tp = undeformed_to_rotating(b.blade.precone)
        disp = np.stack([per_dof[..., _F["u"]], per_dof[..., _F["vb"]] + per_dof[..., _F["vs"]],
                         per_dof[..., _F["wb"]] + per_dof[..., _F["ws"]]], axis=-1) @ tp.T
        rest = per_dof[..., [_F["vb_x"], _F["wb_x"], _F["phi"]]]
        return np.ascontiguousarray(np.concatenate([disp, rest], axis=-1).reshape(b.n_dof, -1))


def basis_mode_indices(rotor: RotorModel) -> list[int]:
    """Which rotating modes the modal basis holds, one index per basis vector: matched by
    shape on the non-axial DOF where these are condensed (the basis' axial rows then carry
    no motion of their own), on all DOF where the axial DOF are modal."""
    na = (~rotor.axial if rotor.axial_treatment is AxialTreatment.CONDENSED
          else np.ones_like(rotor.axial))
    shapes = rotor.modes.shapes[na]
    basis = rotor.basis[na]
    dots = np.abs(basis.T @ shapes) / (np.linalg.norm(basis, axis=0)[:, None]
                                       * np.linalg.norm(shapes, axis=0)[None, :] + 1e-300)
    return [int(np.argmax(row)) for row in dots]


def build_rotor(
    blade: Blade,
    *,
    blades: int,
    chord: float,
    lock_number: float | None,
    aero: SectionLoadModel | None = None,
    tip_mach: float = 0.65,
    elastic_axis: float = 0.25,
    n_modes: int = 6,
    reference_pitch: float = 0.0,
    mode_selection: tuple[int, ...] | None = None,
    mode_counts: ModeCounts | None = None,
    density: float | None = None,
    chord_at: Callable[[NDArray], NDArray] | None = None,
    elastic_axis_at: Callable[[NDArray], NDArray] | None = None,
    aero_start: float | None = None,
    airfoils: StationAirfoils | None = None,
    axial_treatment: AxialTreatment = AxialTreatment.CONDENSED,
    tip_loss: TipLoss = TipLoss.NONE,
) -> RotorModel:
    """Compose the rotor model.

    Parameters
    ----------
    blade : Blade
        The elastic blade (SI).
    blades : int
        Number of blades N.
    chord : float
        Blade chord (m).
    lock_number : float or None
        gamma = rho a c R^4 / I_b with a the airfoil's incompressible lift slope and
        I_b the blade's flap inertia about the rotation axis; it sets the air density.
        None: derived from ``density``.
    aero : object
        Section load model; ``QuasiSteady()`` (NACA 0012) by default.
    tip_mach : float
        Omega R / a (hover tip Mach number).
    elastic_axis : float
        Chord fraction of the elastic axis aft of the leading edge.
    n_modes : int
        Number of non-axial rotating modes in the basis (the lowest; axial modes are
        skipped). With ``AxialTreatment.MODAL`` the lowest axial (extension) mode is
        added, n_modes + 1 coordinates in all.
    reference_pitch : float
        Collective at 0.75 R for the steady state and modes (rad).
    mode_selection : tuple of int, optional
        Indices (into the rotating modes ordered by frequency) to use instead; with
        ``AxialTreatment.MODAL`` it must hold an axial mode.
    density : float, optional
        Air density (kg/m^3): the Lock number is derived from it and the blade's own flap
        inertia where ``lock_number`` is None, and checked against it (1 %) otherwise.
    mode_counts : ModeCounts, optional
        Numbers of modes of each kind instead (``modes.basis.select_modes``, a kind the
        blade lacks filled with the lowest remaining modes; e.g. the package's default,
        ``modes.basis.DEFAULT_BASIS``); ``n_modes`` is then ignored in favour of its total.
    chord_at : callable, optional
        Chord (m) as a function of the radial station r (m), vectorized; ``chord`` is
        then the reference chord of the Lock number (gamma = rho a c_ref R^4 / I_b) and
        of the solidity.
    elastic_axis_at : callable, optional
        Elastic-axis chord fraction as a function of r (m); ``elastic_axis`` otherwise.
    aero_start : float, optional
        Root cut-out (m): no aerodynamic loads inboard of this radial station. Put an
        element boundary there (``Blade.breakpoints``) for an exact integral.
    airfoils : StationAirfoils, optional
        Airfoils along the span (radial stations in m). They replace the airfoil of
        ``aero``, blended at the section points (:class:`~rotorelastic.aero.SpanwiseAirfoil`);
        the Lock number's lift slope is then the blend at 0.75 R.
    axial_treatment : AxialTreatment
        ``CONDENSED`` (default): the axial DOF solve their equilibrium at each instant.
        ``MODAL``: they move only through the basis (q = q0 + Phi r).
    tip_loss : TipLoss
        ``NONE`` (default) or ``PRANDTL`` (:class:`TipLoss`).

    Notes
    -----
    Structural damping: the stiffness-proportional part is in the blade's equations
    (``beam.discretize``); the modal ratios of ``blade.damping`` enter here as
    ``C = M Phi diag(2 zeta omega) Phi^T M`` over the rotating modes of each family at
    the reference state, restricted to the non-axial DOF where these are condensed (over
    all DOF with ``AxialTreatment.MODAL``, so that each basis mode has its ratio), and so
    reach the response, the trim and the linearized (Floquet) equations through the same
    residual.
    """
    if blades < 1:
        raise InputError("rotor.blades", blades, "at least 1")
    if lock_number is None and density is None:
        raise InputError("lock_number", None, "a Lock number, or the air density to derive it")
    for name, value in (("chord", chord), ("lock_number", lock_number), ("density", density),
                        ("tip_mach", tip_mach)):
        if value is not None and not value > 0:
            raise InputError(f"rotor.{name}", value, "must be positive")
    aero = aero if aero is not None else QuasiSteady()
    modal_axial = AxialTreatment(axial_treatment) is AxialTreatment.MODAL
    if mode_counts is not None:
        if mode_selection is not None:
            raise InputError("mode_counts", mode_counts,
                             "either mode counts or a mode selection, not both")
        n_modes = mode_counts.total
    model = discretize(blade)
    builtin = float(blade.pitch_at(0.75 * blade.radius))
    extra = reference_pitch - builtin
    steady = _steady_with_pitch(model, extra)
    modes = rotating_modes(model, steady, n_modes=min(model.n_dof, 3 * n_modes + 6))
    if modal_axial and ModeKind.AXIAL not in modes.kinds:
        modes = rotating_modes(model, steady, n_modes=model.n_dof)
    axial = np.array([f == "u" for f in model.dof_fields])
    damping = blade.damping
    if damping is not None and damping.modal:
        rows = np.zeros_like(axial) if modal_axial else axial
        model = dataclasses.replace(
            model, damping_matrix=_with_modal_damping(model, modes, damping, rows)
        )
        steady = dataclasses.replace(steady, model=model)
    if mode_counts is not None:
        chosen = list(select_modes(modes.kinds, mode_counts, fill=True))
    elif mode_selection is None:
        chosen = [i for i, k in enumerate(modes.kinds) if k.value != "axial"][:n_modes]
    else:
        chosen = list(mode_selection)
    if len(chosen) < n_modes and mode_selection is None and mode_counts is None:
        raise InputError("n_modes", n_modes, f"only {len(chosen)} non-axial modes available")
    if modal_axial:
        extension = [i for i, k in enumerate(modes.kinds) if k is ModeKind.AXIAL]
        if mode_selection is None and mode_counts is None:
            chosen = sorted([*chosen, extension[0]])
        elif not set(chosen) & set(extension):
            raise InputError("mode_counts" if mode_counts is not None else "mode_selection",
                             tuple(chosen),
                             "with the axial DOF modal, an axial (extension) mode among them")
    basis = modes.shapes[:, chosen].copy()
    if not modal_axial:
        basis[axial] = 0.0
    system = assemble(
        model, steady.q, np.zeros_like(steady.q), np.zeros_like(steady.q), pitch=extra
    )
    modal_mass = basis.T @ formed(system.mass) @ basis
    scales = model.scales
    r_g = model.geometry[:, 0] * scales.length + blade.hub_length  # m
    m_g = np.array([blade.section_at(float(r)).mass.mass_per_length for r in r_g])
    i_b = float(np.sum(model.weights.ravel() * scales.length * m_g * r_g**2))
    i_b += float(sum(pm.mass * pm.radius**2 for pm in blade.point_masses))
    flap_inertia = i_b / (scales.mass_per_length * scales.length**3)
    shape = model.weights.shape
    r_pts = r_g.reshape(shape)
    if airfoils is not None:
        if not (dataclasses.is_dataclass(aero) and hasattr(aero, "airfoil")):
            raise InputError("aero", type(aero).__name__, "a load model with an airfoil field")
        aero = dataclasses.replace(aero, airfoil=airfoils.at(r_pts, 0.75 * blade.radius))
    lift_slope = _lift_slope(aero)
    if not lift_slope > 0.0:
        raise InputError(
            "airfoil", f"lift slope {lift_slope:.3g} /rad at 0.75 R",
            "an airfoil that lifts at 0.75 R: the Lock number and the air density are "
            "referred to its lift slope (a drag-only section, such as a root cylinder, "
            "belongs inboard)")
    c_nd = chord / scales.length
    if density is not None:
        derived = density * lift_slope * chord * blade.radius**4 / i_b
        if lock_number is None:
            lock_number = derived
        elif abs(lock_number / derived - 1.0) > LOCK_NUMBER_TOLERANCE:
            raise InputError(
                "rotor.lock_number", lock_number,
                f"the Lock number of the air, rho a c R^4 / I_b = {derived:.4g} (rho = "
                f"{density:.4g} kg/m^3, a = {lift_slope:.4g} /rad, I_b = {i_b:.4g} kg m^2 of "
                "the blade), within 1 %: leave it out to derive it, or leave out the "
                "flight's air")
    assert lock_number is not None
    air_density = lock_number * flap_inertia / (lift_slope * c_nd)
    if chord_at is not None:
        section_chord = np.asarray(chord_at(r_pts), float).reshape(shape) / scales.length
    else:
        section_chord = np.full(shape, c_nd)
    if elastic_axis_at is not None:
        section_ea = np.asarray(elastic_axis_at(r_pts), float).reshape(shape)
    else:
        section_ea = np.full(shape, float(elastic_axis))
    aero_weight = np.ones(shape)
    if aero_start is not None:
        if not blade.hub_length <= aero_start < blade.radius:
            raise InputError(
                "rotor.root_cutout", aero_start, f"{blade.hub_length:g} <= r < {blade.radius:g} (m)"
            )
        aero_weight = (r_pts >= aero_start * (1 - 1e-12)).astype(float)
    return RotorModel(
        beam=model,
        modes=modes,
        q0=steady.q,
        basis=basis,
        modal_mass=0.5 * (modal_mass + modal_mass.T),
        blades=int(blades),
        chord=c_nd,
        solidity=blades * c_nd / np.pi,
        air_density=float(air_density),
        lock_number=float(lock_number),
        speed_of_sound=1.0 / tip_mach,
        elastic_axis=float(elastic_axis),
        aero=aero,
        reference_pitch=float(reference_pitch),
        flap_inertia=float(flap_inertia),
        axial=axial,
        axial_lu=_axial_factor(system, axial),
        section_chord=section_chord,
        section_elastic_axis=section_ea,
        aero_weight=aero_weight,
        axial_treatment=AxialTreatment(axial_treatment),
        tip_loss=TipLoss(tip_loss),
    )


LOCK_NUMBER_TOLERANCE = 0.01
"""A Lock number given beside an air density must agree with the one derived from it."""


def _axial_factor(system, axial: NDArray) -> tuple:
    """LU factors of the axial tangent K_aa of an assembled blade system (the same at any
    state: the axial rows are linear in the axial DOF)."""
    return lu_factor(formed(system.stiffness)[np.ix_(axial, axial)])


def _with_modal_damping(model: BladeModel, modes: Modes, damping, axial: NDArray) -> NDArray:
    """The blade's damping matrix plus the modal viscous damping of ``damping`` (rows and
    columns of the DOF ``axial`` zeroed)."""
    ratio = {"flap": damping.flap, "lag": damping.lag, "torsion": damping.torsion}
    zeta = np.array([ratio.get(k.value, 0.0) for k in modes.kinds])
    mphi = modes.mass @ modes.shapes  # mass-normalized shapes
    c = (mphi * (2.0 * zeta * modes.frequency)) @ mphi.T
    c[axial, :] = 0.0
    c[:, axial] = 0.0
    c = 0.5 * (c + c.T)
    base = model.damping_matrix
    return c if base is None else base + c


def _lift_slope(aero: object) -> float:
    airfoil = getattr(aero, "airfoil", None)
    slope = getattr(airfoil, "lift_slope", None)
    if slope is None:
        return 2 * np.pi
    return float(slope(0.0) if callable(slope) else slope)


def _steady_with_pitch(model: BladeModel, pitch: float):
    """Steady state at an added control pitch (Newton, starting from the unpitched one)."""
    base = steady_state(model)
    if pitch == 0.0:
        return base
    q = base.q.copy()
    for _ in range(30):
        sys = assemble(model, q, pitch=pitch, rates=False)
        step = np.linalg.solve(formed(sys.stiffness), -sys.residual)
        q = q + step
        if np.abs(step).max() < 1e-12 * max(1.0, np.abs(q).max()):
            break
    else:
        raise SolutionError("steady state at the reference pitch did not converge")
    return type(base)(model, q, base.rotor_speed, 0, float(np.abs(sys.residual).max()))


# ---------------------------------------------------------------------------------------
# States: modal coordinates -> physical DOF (axial DOF condensed or modal)
# ---------------------------------------------------------------------------------------


@dataclass(frozen=True)
class BladeState:
    """Physical DOF of the blade at a batch of instants (nondimensional)."""

    psi: NDArray[np.float64]
    q: NDArray[np.float64]
    qd: NDArray[np.float64]
    qdd: NDArray[np.float64]
    pitch: NDArray[np.float64]  # control pitch added to the built-in distribution
    # the beam's point inputs of (q, qd, no accelerations), where expand formed them
    point_inputs: object | None = field(default=None, repr=False, compare=False)


def expand(
    rotor: RotorModel,
    controls: Controls,
    psi: NDArray,
    r: NDArray,
    rd: NDArray,
    rdd: NDArray | None = None,
    axial_guess: NDArray | None = None,
) -> BladeState:
    """Physical DOF at instants ``psi`` for modal coordinates r, r', r'' (batch (nq, n)).

    With the axial DOF condensed they solve their equilibrium at each instant (from
    ``axial_guess`` if given), and their rates follow from the derivative of that solution
    along the motion (a directional difference, ``beam.model.axial_motion``). With
    ``AxialTreatment.MODAL`` every DOF is q0 + Phi r (``axial_guess`` is not used).
    """
    psi = np.atleast_1d(np.asarray(psi, dtype=float))
    r = np.atleast_2d(r)
    rd = np.atleast_2d(rd)
    rdd = np.zeros_like(r) if rdd is None else np.atleast_2d(rdd)
    phi = rotor.basis
    ax = rotor.axial
    pitch = rotor.control_pitch(controls, psi)
    q = rotor.q0[None, :] + r @ phi.T
    qd = rd @ phi.T
    qdd = rdd @ phi.T
    if rotor.axial_treatment is AxialTreatment.MODAL:
        return BladeState(psi, q, qd, qdd, pitch)
    if axial_guess is not None:
        q[:, ax] = axial_guess
    dp = controls.pitch_rate(psi)
    if rdd is None or not np.any(rdd):
        q, qd, _, inputs = axial_motion(rotor.beam, q, qd, factor=rotor.axial_lu,
                                        pitch=pitch, pitch_rate=dp, with_inputs=True)
        return BladeState(psi, q, qd, qdd, pitch, inputs)
    # With accelerations: the axial solution along the local motion
    # q(psi + h) = q + h q' + h^2 q'' / 2 (and the control pitch likewise), differenced
    # centrally for the axial rates and accelerations (the force summation needs the
    # radial acceleration of the bending foreshortening).
    q, qd, moved = axial_motion(rotor.beam, q, qd, qdd, factor=rotor.axial_lu, pitch=pitch,
                                pitch_rate=dp,
                                pitch_acceleration=controls.pitch_acceleration(psi),
                                step=AXIAL_ACCELERATION_STEP)
    assert moved is not None  # accelerations given, accelerations returned
    return BladeState(psi, q, qd, moved, pitch)


# ---------------------------------------------------------------------------------------
# Aerodynamic loads at the Gauss points
# ---------------------------------------------------------------------------------------


@dataclass(frozen=True)
class AeroLoads:
    """Aerodynamic loads at the Gauss points for a batch of instants."""

    field_loads: NDArray[np.float64]  # (nq, ne, ng, 14), virtual-work densities
    section: SectionLoads  # arrays (nq, ne, ng)
    kinematics: SectionKinematics


def aero_loads(
    rotor: RotorModel, controls: Controls, flight: Flight, state: BladeState,
    air_velocity: NDArray | None = None,
) -> AeroLoads:
    """Quasi-steady (or chosen model's) section loads from the deformed blade;
    ``air_velocity`` (nq, n_elements, n_gauss, 3), hub-rotating components, is added to the
    relative wind (``aero.kinematics.section_kinematics``)."""
    model = rotor.beam
    nq = len(state.psi)
    shape = (nq, *model.weights.shape, 6)
    smap = rotor.section_map
    # displacement (hub-rotating frame), bending slopes and elastic twist, and their rates
    s = (state.q @ smap).reshape(shape)
    sd = (state.qd @ smap).reshape(shape)
    sdd = (state.qdd @ smap).reshape(shape) if np.any(state.qdd) else None
    hub = model.blade.hub_length / model.blade.radius
    x = model.geometry[:, 0].reshape(model.weights.shape)
    psi = state.psi[:, None, None] * np.ones_like(x)[None]
    tp = undeformed_to_rotating(model.blade.precone)
    origin = (hub + x)[..., None] * tp[:, 0]  # the undeformed axis, (hub + x, 0, 0) turned
    radius = hub + x
    induced = flight.induced(radius[None], psi)
    loops = (_aero_kernel.compiled(nq * x.size) if type(rotor.aero) is QuasiSteady
             else None)
    if loops is not None:
        return _compiled_aero_loads(loops, rotor, controls, flight, state, s, sd, sdd, induced,
                                    air_velocity)
    position = s[..., :3] + origin
    velocity = sd[..., :3]
    acceleration = None if sdd is None else sdd[..., :3]
    rot = np.matmul(tp, _slope_axes_of(s[..., 3], s[..., 4]))
    builtin = model.geometry[:, 1].reshape(model.weights.shape)
    theta = builtin[None] + state.pitch[:, None, None] + s[..., 5]
    theta_d = controls.pitch_rate(state.psi)[:, None, None] + sd[..., 5]
    theta_dd = np.broadcast_to(controls.pitch_acceleration(state.psi)[:, None, None],
                               theta.shape)
    if sdd is not None:
        theta_dd = theta_dd + sdd[..., 5]
    sec_state = SectionState(
        psi=psi,
        position=position,
        velocity=velocity,
        pitch=theta,
        pitch_rate=theta_d,
        slope_rotation=rot,
        acceleration=acceleration,
        pitch_acceleration=theta_dd,
    )
    kin = section_kinematics(
        sec_state,
        flight.advance_ratio,
        induced,
        flight.shaft_tilt,
        speed_of_sound=rotor.speed_of_sound,
        air_velocity=air_velocity,
    )
    loads = rotor.aero.loads(kin, rotor.section_geometry())
    if rotor.tip_loss is TipLoss.PRANDTL:
        loads = _with_tip_loss(loads, kin, tip_loss_factor(rotor, flight), rotor)
    fl = field_loads(loads, model.blade.precone, shape[:-1], rotor.aero_weight)
    return AeroLoads(fl, loads, kin)


def _compiled_aero_loads(loops, rotor: RotorModel, controls: Controls, flight: Flight,
                         state: BladeState, s: NDArray, sd: NDArray, sdd: NDArray | None,
                         induced: NDArray, air_velocity: NDArray | None = None) -> AeroLoads:
    """:func:`aero_loads` of a :class:`QuasiSteady` model through the compiled point loops
    of ``rotor._aero_kernel`` (``CompiledLoads``); the same kinematics, section loads and
    field loads as the NumPy path to round-off."""
    check_flight(flight.advance_ratio, flight.shaft_tilt, rotor.speed_of_sound)
    assert isinstance(rotor.aero, QuasiSteady)
    batch = s.shape[:-1]
    n = int(np.prod(batch))
    tip = (tip_loss_factor(rotor, flight) if rotor.tip_loss is TipLoss.PRANDTL
           else np.ones(rotor.beam.weights.shape))
    compiled = _aero_kernel.CompiledLoads(rotor, flight, tip, _LOAD_SLOTS)
    psi = state.psi
    kin, rot, out, f_sec, f_rot, fl = compiled(
        loops, psi, np.asarray(state.pitch, dtype=float),
        contiguous(controls.pitch_rate(psi), psi.shape),
        contiguous(controls.pitch_acceleration(psi), psi.shape), compiled.inflow(psi, induced),
        s.reshape(n, 6), sd.reshape(n, 6), None if sdd is None else sdd.reshape(n, 6),
        None if air_velocity is None else np.reshape(air_velocity, (n, 3)))
    k = {name: kin[i].reshape(batch) for i, name in enumerate(_aero_kernel.KINEMATICS)}
    o = {name: out[i].reshape(batch) for i, name in enumerate(_aero_kernel.LOADS)}
    kinematics = SectionKinematics(
        **{name: k[name] for name in _aero_kernel.KINEMATICS[:13]},
        reversed_flow=k["u_t"] < 0.0,
        slope_rotation=rot.reshape(*batch, 3, 3),
    )
    section = SectionLoads(**o, force_section=f_sec.reshape(*batch, 3),
                           force_rotating=f_rot.reshape(*batch, 3))
    return AeroLoads(fl.reshape(*batch, len(FIELDS)), section, kinematics)


_LOAD_SLOTS = np.array([_F[name] for name in ("u", "vb", "vs", "wb", "ws", "phi")])


def tip_loss_factor(rotor: RotorModel, flight: Flight) -> NDArray[np.float64]:
    """Prandtl's F (n_elements, n_gauss) at the Gauss points for the flight (:class:`TipLoss`).

    phi_bar = lambda_bar / r (small angle) with lambda_bar = mu tan(alpha_s) + lambda_0 the
    disk-mean total inflow; F = 1 where lambda_bar <= 0 or without an inflow.
    """
    r = rotor.stations
    if flight.inflow is None:
        return np.ones_like(r)
    lam = float(flight.inflow.freestream + flight.inflow.induced)
    if not lam > 0.0:
        return np.ones_like(r)
    return prandtl_tip_loss(r, lam / r, rotor.blades, small_angle=True)


def _with_tip_loss(
    loads: SectionLoads, kin: SectionKinematics, factor: NDArray, rotor: RotorModel
) -> SectionLoads:
    """The section loads with the lift (and its moment about the elastic axis) times F.

    The whole section lift is scaled, its apparent-mass part with the circulatory one
    (the section model returns them summed); the drag and the airfoil's own moment about
    the quarter chord are not.
    """
    scale = factor - 1.0  # broadcasts over the instants
    d_lift = scale * loads.lift
    u = kin.speed
    inv_u = np.where(u > 1e-12, 1.0 / np.maximum(u, 1e-12), 0.0)
    # lift is perpendicular to the in-plane relative wind: (eta, zeta) = (-U_P, U_T) / U
    d_sec = np.stack([np.zeros_like(d_lift), -d_lift * kin.u_p * inv_u,
                      d_lift * kin.u_t * inv_u], axis=-1)
    assert rotor.section_chord is not None and rotor.section_elastic_axis is not None
    xea = np.where(kin.reversed_flow, 1.0 - rotor.section_elastic_axis,
                   rotor.section_elastic_axis)
    # moment of the lift about the elastic axis, lift at the quarter chord of the airfoil
    # that meets the air (the chord mirrored in reversed flow)
    d_moment = d_lift * rotor.section_chord * (xea - 0.25)
    d_rot = np.einsum("...ij,...j->...i", kin.slope_rotation, d_sec)
    cm = loads.cm + scale * loads.cl * (xea - 0.25)
    return dataclasses.replace(
        loads,
        lift=loads.lift + d_lift,
        moment=loads.moment + d_moment,
        cl=loads.cl * factor,
        cm=cm,
        force_section=loads.force_section + d_sec,
        force_rotating=loads.force_rotating + d_rot,
    )


def field_loads(
    loads, precone: float, shape: tuple[int, ...], weight: NDArray | None = None
) -> NDArray:
    """Virtual-work field loads (..., n_elements, n_gauss, 14) of section loads.

    The edgewise and flapwise forces enter both the bending and the shear slots (they do
    work on v = v_b + v_s and w = w_b + w_s), the axial force the u slot and the pitching
    moment the phi slot (``beam.generalized_load``). ``weight`` (n_elements, n_gauss)
    multiplies the loads (0 in the root cut-out).
    """
    lu, lv, lw, mphi = virtual_work_loads(loads, precone)
    if weight is not None:
        lu, lv, lw, mphi = (x * weight for x in (lu, lv, lw, mphi))
    fl = np.zeros((*shape, len(FIELDS)))
    fl[..., _F["u"]] = lu
    fl[..., _F["vb"]] = lv
    fl[..., _F["vs"]] = lv
    fl[..., _F["wb"]] = lw
    fl[..., _F["ws"]] = lw
    fl[..., _F["phi"]] = mphi
    return fl


# ---------------------------------------------------------------------------------------
# Modal equations
# ---------------------------------------------------------------------------------------


def _modal_residual(rotor, controls, flight, psi, r, rd, axial_guess=None):
    state = expand(rotor, controls, psi, r, rd, axial_guess=axial_guess)
    loads = aero_loads(rotor, controls, flight, state)
    sys = assemble(
        rotor.beam,
        state.q,
        state.qd,
        None,  # zero accelerations
        pitch=state.pitch,
        tangents=False,
        field_loads=loads.field_loads,
        point_inputs=state.point_inputs,
    )
    return sys.residual @ rotor.basis, state


def modal_force(
    rotor: RotorModel, controls: Controls, flight: Flight
) -> Callable[[NDArray, NDArray, NDArray], NDArray]:
    """g(psi, r, r') of the modal equations Mbar r'' + g = 0, batched over instants.

    Where the compiled kernels serve a quasi-steady rotor, g runs them on the state alone,
    the arrays of the rotor, the condition and the instants formed once
    (``rotor._compiled_residual``); the same g to round-off.
    """
    fast = compiled_force(rotor, controls, flight)

    def g(psi: NDArray, r: NDArray, rd: NDArray) -> NDArray:
        if fast is not None:
            out = fast(psi, r, rd)
            if out is not None:
                return out
        return _modal_residual(rotor, controls, flight, psi, r, rd)[0]

    return g


def modal_jacobian(
    rotor: RotorModel, controls: Controls, flight: Flight, step: float = 1e-7
) -> Callable[[NDArray, NDArray, NDArray], tuple[NDArray, NDArray]]:
    """(dg/dr, dg/dr') by forward differences, all perturbations in one batch.

    The perturbed states start their axial equilibrium from the unperturbed one.
    """

    def jac(psi: NDArray, r: NDArray, rd: NDArray) -> tuple[NDArray, NDArray]:
        nq, n = r.shape
        base, state = _modal_residual(rotor, controls, flight, psi, r, rd)
        eye = np.eye(n) * step
        rr = np.concatenate([r[:, None, :] + eye, np.repeat(r[:, None, :], n, axis=1)], axis=1)
        rrd = np.concatenate([np.repeat(rd[:, None, :], n, axis=1), rd[:, None, :] + eye], axis=1)
        pp = np.repeat(psi[:, None], 2 * n, axis=1).ravel()
        guess = np.repeat(state.q[:, None, rotor.axial], 2 * n, axis=1).reshape(nq * 2 * n, -1)
        out, _ = _modal_residual(
            rotor, controls, flight, pp, rr.reshape(-1, n), rrd.reshape(-1, n), axial_guess=guess
        )
        out = out.reshape(nq, 2 * n, n) - base[:, None, :]
        jq = out[:, :n] / step
        jqd = out[:, n:] / step
        return np.transpose(jq, (0, 2, 1)), np.transpose(jqd, (0, 2, 1))

    return jac


# ---------------------------------------------------------------------------------------
# Root and hub loads
# ---------------------------------------------------------------------------------------


@dataclass(frozen=True)
class RootLoads:
    """Loads the blade exerts on the hub, per blade, at a batch of instants.

    ``force`` and ``moment`` (nq, 3) are in the hub-rotating frame (X outboard, Y toward
    the leading edge, Z up), about the blade root; by m0 Omega^2 R^2 and m0 Omega^2 R^3.
    """

    psi: NDArray[np.float64]
    force: NDArray[np.float64]
    moment: NDArray[np.float64]


def root_loads(
    rotor: RotorModel, controls: Controls, flight: Flight, state: BladeState,
    sections: SectionLoads | None = None,
) -> RootLoads:
    """Root force and moment by force summation.

    The aerodynamic forces and moments and the inertial forces -m a of the section mass
    centres are integrated along the span, with exact moment arms from the deformed blade
    (a is the acceleration in the inertial frame: relative acceleration, Coriolis and
    centripetal terms of the rotation). Elastic forces are internal and do not appear. A
    modal solution does not satisfy equilibrium at the truncated DOF, so summing the
    applied loads — not the root reactions of the finite elements — is what gives hub loads
    free of the truncation error (the force-summation method). Neglected: the rotary
    inertia moments of the sections (their mass radii of gyration are ~1e-2 R) and the
    rates of rotation of a mass-centre offset.

    ``state.qdd`` must hold the accelerations (``expand`` with ``rdd``). ``sections``
    replaces the quasi-steady section loads (e.g. those of the Leishman–Beddoes model at
    the same state, ``rotor.unsteady``); the kinematics stay those of ``state``.
    """
    loads = aero_loads(rotor, controls, flight, state)
    section = loads.section if sections is None else sections
    smap = rotor.section_map
    shape = (len(state.psi), *rotor.beam.weights.shape, 6)
    disp, vel, acc = ((x @ smap).reshape(shape)[..., :3] for x in (state.q, state.qd, state.qdd))
    root = summed_root_loads(rotor, state.psi, disp, vel, acc,
                             loads.kinematics.slope_rotation, loads.kinematics.pitch,
                             section.force_rotating, section.moment)
    if rotor.beam.n_points:
        pf, pm_ = _point_inertial_loads(rotor.beam, state,
                                        float(rotor.beam.rotor_speed_ratio(None)))
        root = RootLoads(state.psi, root.force + pf, root.moment + pm_)
    return root


def compiled_force(rotor: RotorModel, controls: Controls, flight: Flight,
                   load_slots: NDArray | None = None):
    """The compiled modal force of ``rotor._compiled_residual`` where it serves the rotor
    (quasi-steady loads, condensed axial DOF, no concentrated masses), else None."""
    tip = tip_loss_factor(rotor, flight) if rotor.tip_loss is TipLoss.PRANDTL else None
    return _compiled_residual.compiled_modal_force(
        rotor, controls, flight, _LOAD_SLOTS if load_slots is None else load_slots,
        condensed=rotor.axial_treatment is AxialTreatment.CONDENSED, tip=tip,
        summation=summed_root_loads)


def summed_root_loads(rotor: RotorModel, psi: NDArray, displacement: NDArray,
                      velocity: NDArray, acceleration: NDArray, slope_rotation: NDArray,
                      pitch: NDArray, force_rotating: NDArray, moment: NDArray) -> RootLoads:
    """The force summation of :func:`root_loads` over the Gauss points (the concentrated
    masses not included): from the elastic axis' displacement, velocity and acceleration
    in the hub-rotating frame (nq, n_elements, n_gauss, 3), the unpitched deformed section
    axes (..., 3, 3), the section pitch, and the aerodynamic force (hub-rotating frame) and
    moment about the elastic axis per span."""
    model = rotor.beam
    shape = model.weights.shape
    x = model.geometry[:, 0].reshape(shape)
    hub = model.blade.hub_length / model.blade.radius
    tp = undeformed_to_rotating(model.blade.precone)
    arm = displacement + x[..., None] * tp[:, 0]  # from the root
    mass = model.mass.reshape((*shape, -1))
    sec = slope_rotation  # unpitched deformed axes (..., 3, 3)
    theta = pitch
    c, s_ = np.cos(theta), np.sin(theta)
    # mass-centre offset (0, y_c, z_c) in the pitched section, in the hub-rotating frame
    off_eta = mass[..., 1] * c - mass[..., 2] * s_
    off_zeta = mass[..., 1] * s_ + mass[..., 2] * c
    arm_cm = arm + sec[..., :, 1] * off_eta[..., None] + sec[..., :, 2] * off_zeta[..., None]
    position = arm_cm + np.array([hub, 0.0, 0.0])
    om = float(model.rotor_speed_ratio(None))
    coriolis = 2.0 * _spin(om, velocity)
    centripetal = _spin(om, _spin(om, position))
    inertial = -mass[..., 0:1] * (acceleration + coriolis + centripetal)
    weight = rotor.aero_weight
    assert weight is not None  # set in __post_init__
    aero = force_rotating * weight[..., None]
    xi = sec[..., :, 0]
    moment_density = (
        np.cross(arm, aero)
        + np.cross(arm_cm, inertial)
        + (moment * weight)[..., None] * xi
    )
    w = model.weights
    force_on_blade = np.tensordot(aero + inertial, w, axes=([1, 2], [0, 1]))
    moment_on_blade = np.tensordot(moment_density, w, axes=([1, 2], [0, 1]))
    # the hub holds the blade against these loads; the blade pushes on the hub with them
    return RootLoads(np.asarray(psi, dtype=float), force_on_blade, moment_on_blade)


def modal_root_loads(rotor: RotorModel, controls: Controls, flight: Flight, psi: NDArray,
                     r: NDArray, rd: NDArray, rdd: NDArray) -> RootLoads:
    """:func:`root_loads` of the state :func:`expand` gives from modal coordinates with
    accelerations (quasi-steady loads): through the compiled kernels alone where they
    serve (``rotor._compiled_residual``), the same loads to round-off."""
    fast = compiled_force(rotor, controls, flight)
    if fast is not None:
        out = fast.root_loads(psi, r, rd, rdd)
        if out is not None:
            return out
    return root_loads(rotor, controls, flight, expand(rotor, controls, psi, r, rd, rdd))


def _spin(om: float, v: NDArray) -> NDArray:
    """Omega Z x v for vectors v (..., 3) of the hub-rotating frame."""
    out = np.empty_like(v)
    out[..., 0] = -om * v[..., 1]
    out[..., 1] = om * v[..., 0]
    out[..., 2] = 0.0
    return out


def _displacement(g: NDArray, x: NDArray | float, tp: NDArray) -> NDArray:
    """(u + x, v_b + v_s, w_b + w_s) of field vectors ``g`` (..., 14) in the hub-rotating
    frame (``tp``: undeformed to rotating); ``x`` adds the undeformed station."""
    u = g[..., _F["u"]] + x
    v = g[..., _F["vb"]] + g[..., _F["vs"]]
    w = g[..., _F["wb"]] + g[..., _F["ws"]]
    return np.stack([u, v, w], axis=-1) @ tp.T


def _point_inertial_loads(model: BladeModel, state: BladeState, om: float):
    """Inertial force and moment about the root (nq, 3) of the concentrated masses."""
    f = model.point_fields(state.q)
    fd = model.point_fields(state.qd)
    fdd = model.point_fields(state.qdd)
    x = model.point_geometry[:, 0]
    hub = model.blade.hub_length / model.blade.radius
    tp = undeformed_to_rotating(model.blade.precone)

    def vec(g, with_x):
        return _displacement(g, x if with_x else 0.0, tp)

    arm = vec(f, True)
    rot = np.einsum("ij,...jk->...ik", tp, _slope_axes(f))
    theta = model.point_geometry[:, 1][None] + state.pitch[:, None] + f[..., _F["phi"]]
    c, s_ = np.cos(theta), np.sin(theta)
    yc, zc = model.point_mass[:, 1], model.point_mass[:, 2]
    off = np.stack([np.zeros_like(theta), yc * c - zc * s_, yc * s_ + zc * c], axis=-1)
    arm_cm = arm + np.einsum("...ij,...j->...i", rot, off)
    position = arm_cm + np.array([hub, 0.0, 0.0])
    omega = np.array([0.0, 0.0, om])
    acc = vec(fdd, False) + 2.0 * np.cross(omega, vec(fd, False))
    acc = acc + np.cross(omega, np.cross(omega, position))
    inertial = -model.point_mass[:, 0:1] * acc
    return inertial.sum(axis=-2), np.cross(arm_cm, inertial).sum(axis=-2)


def _slope_axes(f: NDArray) -> NDArray:
    """Unpitched deformed section axes (..., 3, 3) in the undeformed frame (columns xi,
    eta, zeta) from the bending slopes of field vectors ``f``."""
    return _slope_axes_of(f[..., _F["vb_x"]], f[..., _F["wb_x"]])


def _slope_axes_of(sv: NDArray, sw: NDArray) -> NDArray:
    """Unpitched deformed section axes (..., 3, 3) in the undeformed frame (columns xi,
    eta, zeta) from the bending slopes v_b', w_b', small-angle and orthonormalized:
    xi = (1, v', w') / |.|, eta = (-v', 1, 0) / |.| (already normal to xi), zeta = xi x eta."""
    n_xi = 1.0 / np.sqrt(1.0 + sv * sv + sw * sw)
    n_eta = 1.0 / np.sqrt(1.0 + sv * sv)
    a, b, c = n_xi, sv * n_xi, sw * n_xi
    d, e = -sv * n_eta, n_eta
    axes = np.empty((*np.shape(sv), 3, 3))
    axes[..., 0, 0], axes[..., 1, 0], axes[..., 2, 0] = a, b, c
    axes[..., 0, 1], axes[..., 1, 1], axes[..., 2, 1] = d, e, 0.0
    axes[..., 0, 2], axes[..., 1, 2], axes[..., 2, 2] = -c * e, c * d, a * e - b * d
    return axes


@dataclass(frozen=True)
class HubLoads:
    """Mean hub loads of all blades in the hub-fixed nonrotating frame (per rotor).

    Forces by m0 Omega^2 R^2 and moments by m0 Omega^2 R^3; ``coefficients`` divides
    by rho pi R^2 (Omega R)^2 (R): (C_X, C_Y, C_Z = C_T, C_Mx, C_My, C_Mz = C_Q).
    """

    force: NDArray[np.float64]
    moment: NDArray[np.float64]
    coefficients: NDArray[np.float64]


def hub_loads(rotor: RotorModel, root: RootLoads, hub_offset: float | None = None) -> HubLoads:
    """Mean fixed-frame hub loads of N blades from one blade's root loads over a period.

    The root loads at equally spaced azimuths are turned into the hub-fixed frame and
    averaged (the zeroth harmonic of the multiblade sum), times the number of blades.
    ``hub_offset`` (e / R) moves the root loads to the hub centre; by default the
    blade's hub length.
    """
    e = rotor.beam.blade.hub_length / rotor.beam.blade.radius if hub_offset is None else hub_offset
    f, m = np.asarray(root.force, float), np.asarray(root.moment, float)
    # the moment about the hub centre: plus (e, 0, 0) x f
    m = m + np.stack([np.zeros(len(f)), -e * f[:, 2], e * f[:, 1]], axis=-1)
    t = np.stack([rotating_to_hub(float(psi)) for psi in root.psi])  # (nq, 3, 3)
    force = rotor.blades * np.mean(np.matmul(t, f[:, :, None])[..., 0], axis=0)
    moment = rotor.blades * np.mean(np.matmul(t, m[:, :, None])[..., 0], axis=0)
    norm = _hub_norm(rotor)
    return HubLoads(force, moment, np.concatenate([force / norm, moment / norm]))


def _hub_norm(rotor: RotorModel) -> float:
    """Loads (m0 Omega^2 R^2, R^3) per coefficient (rho pi R^2 (Omega R)^2 (R))."""
    return rotor.air_density * np.pi


def hub_from_coefficients(rotor: RotorModel, coefficients: NDArray) -> HubLoads:
    """The hub loads of given coefficients (C_X, C_Y, C_T, C_Mx, C_My, C_Q)."""
    c = np.asarray(coefficients, dtype=float)
    norm = _hub_norm(rotor)
    return HubLoads(c[:3] * norm, c[3:] * norm, c)
