"""The blade, its finite element discretization, and the assembled equations of motion.

:class:`Blade` is the physical (SI) description of one hingeless blade: radius, rotor
speed, hub length, precone, pitch and pretwist, and its sections as
``SectionProperties``. :func:`discretize` turns it into a :class:`BladeModel`: the mesh of
23-DOF elements (``beam.shape``), the cantilever (hingeless) root conditions, the section
constants at the Gauss points in the rotor's nondimensional system, and the assembly
operators. :func:`assemble` evaluates the nonlinear residual of Hamilton's principle
(the seed paper's Eqs. 4–8) and its exact tangents (stiffness, damping/gyroscopic, mass)
at any state, from the generated density code (``beam._generated``).

Nondimensional system (DESIGN.md): lengths by R, time by 1/Omega_ref (Omega_ref = the
blade's nominal rotor speed), mass per length by m0, so forces by m0 Omega_ref^2 R^2, EI
and GJ by m0 Omega_ref^2 R^4, EA and GA by m0 Omega_ref^2 R^2. The rotor speed of an
analysis enters as Omega / Omega_ref (1 at the nominal speed, 0 for a nonrotating blade).
"""

from __future__ import annotations

import dataclasses
import itertools
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
import scipy.sparse as sps
from numpy.typing import NDArray
from scipy.linalg import lu_solve

from rotorelastic.beam import kernels
from rotorelastic.beam.derive import AXIAL_FIELDS, FIELDS, STIFFNESS_ENTRIES
from rotorelastic.beam.shape import (
    ELEMENT_DOFS,
    INTERNAL_DOFS,
    N_ELEMENT_DOFS,
    NODE_DOFS,
    SHEAR_FIELDS,
    field_matrix,
    gauss_legendre,
)
from rotorelastic.beam.spanwise import (
    ConcentratedMass,
    RootHinge,
    SpanwiseSections,
    StructuralDamping,
    mesh_nodes,
)
from rotorelastic.errors import InputError, SolutionError
from rotorelastic.section.properties import SectionProperties, ShearModel

SectionSpec = (
    SectionProperties
    | Sequence[tuple[float, SectionProperties]]
    | Callable[[float], SectionProperties]
)
"""A uniform section, piecewise-constant sections ``[(r_start (m), props), ...]``, or a
function of the radial station r (m) returning the section there."""

_F = {name: i for i, name in enumerate(FIELDS)}

MAX_ELEMENTS = 200
"""Most elements a blade mesh may have: 200 take about 8 s for the modes on one core
(400: 24 s and 3 GB; 2000 ran out of 24 GB)."""


@dataclass(frozen=True, eq=False)
class Blade:
    """A hingeless rotor blade (SI inputs).

    Parameters
    ----------
    radius : float
        Rotor radius R (m), from the rotation axis to the tip.
    rotor_speed : float
        Nominal rotor speed Omega_ref (rad/s), > 0; the time scale of the nondimensional
        system.
    sections : SectionProperties, sequence of (float, SectionProperties), or callable
        Section properties along the span: one for a uniform blade, piecewise-constant
        ``[(r_start, props), ...]`` with r_start (m) the radial station where each begins
        (the first at or inside the hub length), or a function ``props(r)`` of the radial
        station r (m).
    hub_length : float
        Radial station e of the blade root, where the blade is clamped, or the hinge
        offset of an articulated root (m).
    precone : float
        Precone beta_p (rad), positive tilting the blade up.
    root_pitch : float
        Built-in geometric pitch theta_0 at the root (rad), positive nose up.
    pretwist : float
        Linear pretwist, tip pitch minus root pitch (rad); negative is nose down at the tip.
    n_elements : int
        Number of 23-DOF finite elements: equal length on a uniform blade; the minimum
        count where the mesh has breakpoints (see :func:`~rotorelastic.beam.spanwise.mesh_nodes`).
    reference_mass_per_length : float or None
        m0 (kg/m) of the nondimensional system; None takes the blade's mean mass per
        length.
    twist : sequence of (float, float)
        Built-in twist table ``[(r (m), theta (rad)), ...]``, linear between its stations
        and constant beyond them, added to the root pitch and the linear pretwist. It turns
        the section frame (principal axes, chord) at each station.
    point_masses : sequence of ConcentratedMass
        Tip and balance weights.
    breakpoints : sequence of float
        Radial stations (m) where an element boundary must lie (property discontinuities,
        the root cut-out); the stations of :class:`SpanwiseSections` and of the point
        masses are added.
    damping : StructuralDamping or None
        Structural damping; the stiffness-proportional part enters the beam's equations
        here, the modal part where the modes are known (``rotor.build_rotor``).
    root : RootHinge or None
        An articulated root (flap and/or lag hinges at ``hub_length``, springs, lag
        damper) and the pitch bearing (control-system stiffness, kinematic pitch-flap and
        pitch-lag coupling); None is the hingeless (clamped) root.
    """

    radius: float
    rotor_speed: float
    sections: SectionSpec
    hub_length: float = 0.0
    precone: float = 0.0
    root_pitch: float = 0.0
    pretwist: float = 0.0
    n_elements: int = 10
    reference_mass_per_length: float | None = None
    twist: tuple[tuple[float, float], ...] = ()
    point_masses: tuple[ConcentratedMass, ...] = ()
    breakpoints: tuple[float, ...] = ()
    damping: StructuralDamping | None = None
    root: RootHinge | None = None

    def __post_init__(self) -> None:
        if self.root is not None and not isinstance(self.root, RootHinge):
            raise InputError("blade.root", self.root, "a RootHinge (or None: clamped)")
        if not self.radius > 0:
            raise InputError("blade.radius", self.radius, "must be positive (m)")
        if not self.rotor_speed > 0:
            raise InputError("blade.rotor_speed", self.rotor_speed, "must be positive (rad/s)")
        if not 0 <= self.hub_length < self.radius:
            raise InputError("blade.hub_length", self.hub_length, "0 <= e < radius (m)")
        if int(self.n_elements) != self.n_elements or self.n_elements < 1:
            raise InputError("blade.n_elements", self.n_elements, "a positive integer")
        if self.reference_mass_per_length is not None and not self.reference_mass_per_length > 0:
            raise InputError(
                "blade.reference_mass_per_length", self.reference_mass_per_length, "> 0 (kg/m)"
            )
        if not isinstance(self.sections, SectionProperties) and not callable(self.sections):
            stations = [float(r) for r, _ in self.sections]
            if not stations or stations[0] > self.hub_length + 1e-12 * self.radius:
                raise InputError(
                    "blade.sections", stations, "the first section must start at or inside e"
                )
            if any(b <= a for a, b in itertools.pairwise(stations)):
                raise InputError("blade.sections", stations, "stations must increase")
            object.__setattr__(self, "sections", tuple((float(r), p) for r, p in self.sections))
        twist = tuple((float(r), float(t)) for r, t in self.twist)
        if twist:
            radii = [r for r, _ in twist]
            if not all(np.isfinite(twist).ravel()):
                raise InputError("blade.twist", twist, "finite stations (m) and angles (rad)")
            if any(b <= a for a, b in itertools.pairwise(radii)):
                raise InputError("blade.twist", radii, "twist stations must increase")
        object.__setattr__(self, "twist", twist)
        masses = tuple(self.point_masses)
        for i, pm in enumerate(masses):
            if not isinstance(pm, ConcentratedMass):
                raise InputError(f"point_masses[{i}]", pm, "a ConcentratedMass")
            if not self.hub_length - 1e-12 * self.radius <= pm.radius <= self.radius * (1 + 1e-12):
                raise InputError(
                    f"point_masses[{i}].radius",
                    pm.radius,
                    f"must lie on the blade, {self.hub_length:g} <= r <= {self.radius:g} (m)",
                )
        object.__setattr__(self, "point_masses", masses)
        object.__setattr__(self, "breakpoints", tuple(float(b) for b in self.breakpoints))
        if self.damping is not None and not isinstance(self.damping, StructuralDamping):
            raise InputError("blade.damping", self.damping, "a StructuralDamping")
        root = self.root
        if (root is not None and root.lag and root.lag_spring == 0.0
                and self.hub_length <= 1e-9 * self.radius):
            raise InputError(
                "blade.root.lag_hinge", True,
                "a lag hinge off the shaft (rotor.hub_length > 0) or a lag spring "
                "(blade.root.lag_spring > 0): a lag hinge on the shaft without a spring has "
                "no lag stiffness, the centrifugal one being proportional to the offset")
        if self.n_elements > MAX_ELEMENTS:
            raise InputError("blade.n_elements", self.n_elements,
                             f"at most {MAX_ELEMENTS} elements")
        tol = 1e-9 * self.radius
        inner = [b for b in self.mesh_breakpoints
                 if self.hub_length + tol < b < self.radius - tol]
        if len(inner) + 1 > MAX_ELEMENTS:
            raise InputError(
                "blade.stations", f"{len(inner)} stations, point masses and cut-outs between "
                "root and tip",
                f"at most {MAX_ELEMENTS - 1}: each is an element boundary, and a mesh of over "
                f"{MAX_ELEMENTS} elements takes minutes and gigabytes (thin the table; "
                "sections are interpolated between the stations kept)")

    @property
    def length(self) -> float:
        """Length of the elastic blade, R - e (m)."""
        return self.radius - self.hub_length

    def section_at(self, r: float) -> SectionProperties:
        """Section properties at radial station r (m)."""
        if isinstance(self.sections, SectionProperties):
            return self.sections
        if callable(self.sections):
            return self.sections(r)
        chosen = self.sections[0][1]
        for start, props in self.sections:
            if r >= start:
                chosen = props
        return chosen

    def pitch_at(self, r: float | NDArray) -> float | NDArray:
        """Built-in pitch theta_0 (rad) at radial station r (m)."""
        r = np.asarray(r, dtype=float)
        pitch = self.root_pitch + self.pretwist * (r - self.hub_length) / self.length
        if self.twist:
            radii, angles = zip(*self.twist, strict=True)
            pitch = pitch + np.interp(r, radii, angles)
        return pitch

    @property
    def mesh_breakpoints(self) -> tuple[float, ...]:
        """Radial stations (m) where the mesh puts element boundaries."""
        points = list(self.breakpoints)
        if isinstance(self.sections, SpanwiseSections):
            points += list(self.sections.breakpoints)
        elif not isinstance(self.sections, SectionProperties) and not callable(self.sections):
            points += [r for r, _ in self.sections]
        points += [pm.radius for pm in self.point_masses]
        return tuple(sorted(set(points)))

    def with_shear_model(self, shear_model: ShearModel) -> Blade:
        """The same blade with every section under another shear model."""
        s = self.sections
        if isinstance(s, SectionProperties | SpanwiseSections):
            new: SectionSpec = s.with_shear_model(shear_model)
        elif callable(s):

            def new(r: float, _s=s) -> SectionProperties:
                return _s(r).with_shear_model(shear_model)

        else:
            new = tuple((r, p.with_shear_model(shear_model)) for r, p in s)
        return dataclasses.replace(self, sections=new)

    def with_elements(self, n_elements: int) -> Blade:
        """The same blade with another number of elements."""
        return dataclasses.replace(self, n_elements=n_elements)


@dataclass(frozen=True)
class Scales:
    """Reference quantities of the nondimensional system.

    Attributes
    ----------
    length : float
        R (m).
    rotor_speed : float
        Omega_ref (rad/s).
    mass_per_length : float
        m0 (kg/m).
    """

    length: float
    rotor_speed: float
    mass_per_length: float

    @property
    def force(self) -> float:
        """m0 Omega_ref^2 R^2 (N)."""
        return self.mass_per_length * self.rotor_speed**2 * self.length**2

    @property
    def moment(self) -> float:
        """m0 Omega_ref^2 R^3 (N m)."""
        return self.force * self.length

    @property
    def bending_stiffness(self) -> float:
        """m0 Omega_ref^2 R^4 (N m^2)."""
        return self.force * self.length**2


@dataclass(frozen=True, eq=False)
class PitchLink:
    """A pitch link that couples the root's pitch to its hinges (nondimensional).

    Its deflection is ``d = c . q`` (rad; ``RootHinge.pitch_link``: phi plus K_Pbeta times
    the flap hinge rotation plus K_Pzeta times the lag hinge rotation) and its strain
    energy ``k d^2 / 2``, so it adds ``k c (c . q)`` to the residual and ``k c c^T`` to the
    stiffness. ``c`` is nonzero on DOF of the root node alone.

    Attributes
    ----------
    stiffness : float
        k (by m0 Omega_ref^2 R^3 per rad).
    deflection : ndarray (n_dof,)
        c (rad per unit DOF).
    """

    stiffness: float
    deflection: NDArray[np.float64]

    def force(self, q: NDArray) -> NDArray:
        """k c (c . q), (..., n_dof), of free-DOF vectors q (..., n_dof)."""
        c = self.deflection
        return self.stiffness * (np.asarray(q) @ c)[..., None] * c

    def matrix(self, basis: NDArray | None = None) -> NDArray:
        """k c c^T (n_dof, n_dof), or on the columns of ``basis`` (n_dof, m),
        k (B^T c)(B^T c)^T (m, m)."""
        c = self.deflection if basis is None else self.deflection @ basis
        return self.stiffness * np.outer(c, c)


@dataclass(frozen=True, eq=False)
class BladeModel:
    """A discretized blade: mesh, DOF layout, section data at Gauss points.

    Built by :func:`discretize`; treat as immutable. All arrays are nondimensional.

    Attributes
    ----------
    blade : Blade
    scales : Scales
    shear_model : ShearModel
    nodes : ndarray (n_elements + 1,)
        Node positions x along the blade from the root (by R).
    element_dofs : ndarray of int (n_elements, 23)
        Free-DOF index of each element DOF, -1 where constrained (root clamp, or shear
        DOF under ``ShearModel.NONE``).
    dof_fields : tuple of str
        Field name of each free DOF (``u``, ``vb``, ``vb_x``, ``wb``, ``wb_x``, ``phi``,
        ``vs``, ``ws``).
    dof_positions : ndarray (n_dof,)
        Position x (by R) of each free DOF along the blade.
    shape : ndarray (n_elements, n_gauss, 14, 23)
        Field matrices S at the Gauss points.
    weights : ndarray (n_elements, n_gauss)
        Gauss weights times element length.
    stiffness : ndarray (n_elements * n_gauss, 21)
        Nondimensional section stiffness (upper triangle) at the Gauss points.
    mass : ndarray (n_elements * n_gauss, 6)
        Nondimensional mass parameters at the Gauss points.
    geometry : ndarray (n_elements * n_gauss, 5)
        x, theta_0, (rotor speed placeholder), hub length e/R, precone.
    point_shape : ndarray (n_points, 14, 23)
        Field matrices at the concentrated masses, in their elements ``point_element``.
    point_mass : ndarray (n_points, 6)
        Mass parameters of the concentrated masses as the integrals of delta densities:
        M / (m0 R), offsets by R, second moments by m0 R^3.
    point_geometry : ndarray (n_points, 5)
        As ``geometry``, at the concentrated masses.
    damping_matrix : ndarray (n_dof, n_dof) or None
        Structural damping C (nondimensional): ``C q'`` adds to the residual.
    root_springs : ndarray (n_dof,) or None
        Diagonal stiffness of the hinge springs (nondimensional, by m0 Omega_ref^2 R^3):
        ``k q`` adds to the residual.
    pitch_link : PitchLink or None
        The pitch link where it couples the pitch to the hinges (kinematic pitch-flap and
        pitch-lag coupling); its stiffness is then here and not in ``root_springs``.
    """

    blade: Blade
    scales: Scales
    shear_model: ShearModel
    nodes: NDArray[np.float64]
    element_dofs: NDArray[np.int64]
    dof_fields: tuple[str, ...]
    dof_positions: NDArray[np.float64]
    shape: NDArray[np.float64]
    weights: NDArray[np.float64]
    stiffness: NDArray[np.float64]
    mass: NDArray[np.float64]
    geometry: NDArray[np.float64]
    point_shape: NDArray[np.float64] = field(default_factory=lambda: np.zeros((0, 14, 23)))
    point_element: NDArray[np.int64] = field(default_factory=lambda: np.zeros(0, np.int64))
    point_mass: NDArray[np.float64] = field(default_factory=lambda: np.zeros((0, 6)))
    point_geometry: NDArray[np.float64] = field(default_factory=lambda: np.zeros((0, 5)))
    damping_matrix: NDArray[np.float64] | None = None
    root_springs: NDArray[np.float64] | None = None
    pitch_link: PitchLink | None = None

    @property
    def n_points(self) -> int:
        """Number of concentrated masses."""
        return len(self.point_element)

    @cached_property
    def inertia_scale(self) -> float:
        """Size of the blade's nondimensional inertia, at least 1: the larger of its mass
        per length (distributed and concentrated mass over the length, by m0) and its
        section polar inertia per length (flap plus lag second moments, by m0 R^2).

        It is 1 for a blade whose mass is distributed (m0 is then its mean mass per
        length); concentrated masses raise it, and with it the size of the nondimensional
        loads, by their share of the blade's mass.
        """
        w = self.weights.ravel()
        length = float(self.nodes[-1] - self.nodes[0])
        mass = float(w @ self.mass[:, 0] + self.point_mass[:, 0].sum())
        polar = float(w @ (self.mass[:, 3] + self.mass[:, 4])
                      + (self.point_mass[:, 3] + self.point_mass[:, 4]).sum())
        return max(1.0, mass / length, polar / length)

    def point_fields(self, q: NDArray) -> NDArray:
        """Field quantities (..., n_points, 14) at the concentrated masses."""
        qe = self.element_values(q)[..., self.point_element, :]
        return np.matmul(self.point_shape, qe[..., None])[..., 0]

    @property
    def n_dof(self) -> int:
        """Number of free DOF."""
        return len(self.dof_fields)

    @property
    def n_elements(self) -> int:
        return self.element_dofs.shape[0]

    @cached_property
    def _gather(self) -> sps.csr_matrix:
        """Sparse map from free DOF to element DOF (n_elements * 23, n_dof)."""
        idx = self.element_dofs.ravel()
        rows = np.nonzero(idx >= 0)[0]
        return sps.csr_matrix((np.ones(len(rows)), (rows, idx[rows])), shape=(len(idx), self.n_dof))

    @cached_property
    def _matrix_dofs(self) -> NDArray:
        """The element DOF (of the 23) that are free in some element. The others (the
        shear DOF under ``ShearModel.NONE``) are constrained in every element, so the
        element matrices leave out their rows and columns."""
        return np.nonzero(np.any(self.element_dofs >= 0, axis=0))[0]

    @cached_property
    def _scatter_matrix(self) -> sps.csr_matrix:
        """Sparse map from element matrices (flattened, on ``_matrix_dofs``) to the global
        matrix (flattened)."""
        n = self.n_dof
        e = self.element_dofs[:, self._matrix_dofs]
        d = e.shape[1]
        ii = np.repeat(e[:, :, None], d, axis=2).ravel()
        jj = np.repeat(e[:, None, :], d, axis=1).ravel()
        keep = np.nonzero((ii >= 0) & (jj >= 0))[0]
        return sps.csr_matrix(
            (np.ones(len(keep)), (ii[keep] * n + jj[keep], keep)),
            shape=(n * n, e.size * d),
        )

    def rotor_speed_ratio(self, rotor_speed: float | NDArray | None) -> NDArray:
        """Omega / Omega_ref for a rotor speed (rad/s); None is the nominal speed."""
        if rotor_speed is None:
            return np.asarray(1.0)
        return np.asarray(rotor_speed, dtype=float) / self.scales.rotor_speed

    def element_values(self, q: NDArray) -> NDArray:
        """Element DOF values (..., n_elements, 23) of free-DOF vectors q (..., n_dof)."""
        q = np.asarray(q, dtype=float)
        flat = (self._gather @ q.reshape(-1, self.n_dof).T).T
        return flat.reshape((*q.shape[:-1], self.n_elements, N_ELEMENT_DOFS))

    def fields(self, q: NDArray) -> NDArray:
        """Field quantities (..., n_elements, n_gauss, 14) at the Gauss points: each
        element's DOF gathered (zero where constrained) times its shape functions, one
        batched product over the elements (a quarter of the work of the dense
        ``_field_map``, the same sums)."""
        q = np.asarray(q, dtype=float)
        ne, ng, nf, _ = self.shape.shape
        flat = q.reshape(-1, self.n_dof)
        if len(flat) < 2:  # one state: the dense product (its sums, the modes' fields)
            return (flat @ self._field_map).reshape((*q.shape[:-1], ne, ng, nf))
        padded = np.concatenate([flat, np.zeros((len(flat), 1))], axis=1)
        per_element = np.matmul(padded[:, self._element_index].transpose(1, 0, 2),
                                self._element_shape)  # (ne, batch, ng * nf)
        return per_element.transpose(1, 0, 2).reshape((*q.shape[:-1], ne, ng, nf))

    @cached_property
    def _element_index(self) -> NDArray[np.intp]:
        """The free DOF of each element's 23 (n_elements, 23); n_dof (a zero appended to
        q) where the element DOF is constrained."""
        return np.where(self.element_dofs >= 0, self.element_dofs, self.n_dof)

    @cached_property
    def _element_shape(self) -> NDArray:
        """S^T of each element: (n_elements, 23, n_gauss * 14)."""
        ne, nd = self.shape.shape[0], self.shape.shape[3]
        return np.ascontiguousarray(np.transpose(self.shape, (0, 3, 1, 2)).reshape(ne, nd, -1))

    @cached_property
    def _field_map(self) -> NDArray:
        """The linear map from free DOF to the field quantities at every Gauss point,
        (n_dof, n_elements * n_gauss * 14): the gather of element DOF composed with the
        shape functions, one matrix product per evaluation. The gather picks each free
        DOF of an element once, so the row of a DOF holds, in each of its elements, the
        shape functions of its local DOF there (placed, not multiplied through)."""
        ne, ng, nf, _ = self.shape.shape
        elements, local = np.nonzero(self.element_dofs >= 0)
        per_dof = np.zeros((self.n_dof, ne, ng, nf))
        per_dof[self.element_dofs[elements, local], elements] = self.shape[elements, :, :, local]
        return per_dof.reshape(self.n_dof, -1)

    @cached_property
    def _integration_map(self) -> NDArray:
        """(w S gather)^T: (n_elements n_gauss 14, n_dof), point densities at the Gauss
        points to the free-DOF vector of their integral, int S^T e dx summed over the
        elements (``integrate_vector`` then ``scatter_vector`` in one product)."""
        ne, ng, nf, _ = self.shape.shape
        per_dof = self._field_map.reshape(self.n_dof, ne * ng, nf)
        return np.ascontiguousarray(
            (per_dof * self.weights.reshape(1, -1, 1)).reshape(self.n_dof, -1).T)

    @cached_property
    def axial_dofs(self) -> NDArray[np.intp]:
        """Indices of the free DOF of the axial displacement u, in DOF order."""
        return np.nonzero(np.array([name == "u" for name in self.dof_fields], bool))[0]

    @cached_property
    def _axial_field_map(self) -> NDArray:
        """The ``AXIAL_FIELDS`` (u, u') at the Gauss points, then at the concentrated
        masses, from the axial DOF: (n_axial, (n_elements n_gauss + n_points) * 2). The
        axial DOF enter no other field, and no other DOF enters these (checked here), so
        the axial rows of the residual need the density's u and u' components alone."""
        ne, ng, nf, _ = self.shape.shape
        eye = np.eye(self.n_dof)
        per_dof = self._field_map.reshape(self.n_dof, ne * ng, nf)
        if self.n_points:
            per_dof = np.concatenate([per_dof, self.point_fields(eye)], axis=1)
        ax = self.axial_dofs
        other = np.setdiff1d(np.arange(self.n_dof), ax)
        k = np.array([FIELDS.index(name) for name in AXIAL_FIELDS])
        rest = np.array([i for i in range(nf) if i not in k])
        assert k.tolist() == list(range(len(AXIAL_FIELDS)))
        assert not np.any(per_dof[np.ix_(ax, np.arange(per_dof.shape[1]), rest)])
        assert not np.any(per_dof[np.ix_(other, np.arange(per_dof.shape[1]), k)])
        return np.ascontiguousarray(per_dof[ax][:, :, k].reshape(len(ax), -1))

    @cached_property
    def _axial_integration(self) -> NDArray:
        """(w S)^T on the axial rows: ((n_elements n_gauss + n_points) * 2, n_axial), the
        Gauss weights (1 at the concentrated masses) times ``_axial_field_map``."""
        w = np.concatenate([self.weights.ravel(), np.ones(self.n_points)])
        w2 = np.repeat(w, len(AXIAL_FIELDS))
        return np.ascontiguousarray((self._axial_field_map * w2[None, :]).T)

    @cached_property
    def _point_field_map(self) -> NDArray:
        """The field quantities at the Gauss points, then at the concentrated masses, from
        the free DOF: ((n_elements n_gauss + n_points), 14, n_dof)."""
        ne, ng, nf, _ = self.shape.shape
        per_dof = self._field_map.reshape(self.n_dof, ne * ng, nf)
        if self.n_points:
            per_dof = np.concatenate([per_dof, self.point_fields(np.eye(self.n_dof))], axis=1)
        return np.ascontiguousarray(np.transpose(per_dof, (1, 2, 0)))

    @cached_property
    def _weighted_shape_t(self) -> NDArray:
        """(w S)^T stacked over the Gauss points: (n_elements, 23, n_gauss * 14)."""
        ne, ng, nf, nd = self.shape.shape
        ws = self.shape * self.weights[:, :, None, None]
        return np.ascontiguousarray(np.transpose(ws, (0, 3, 1, 2)).reshape(ne, nd, ng * nf))

    def integrate_vector(self, density: NDArray) -> NDArray:
        """Element vectors int S^T e dx (..., n_elements, 23) of point values
        (..., n_elements, n_gauss, 14)."""
        flat = density.reshape((*density.shape[:-2], -1, 1))
        return np.matmul(self._weighted_shape_t, flat)[..., 0]

    @cached_property
    def _matrix_shape(self) -> NDArray:
        """S on the element DOF of ``_matrix_dofs``: (n_elements, n_gauss, 14, d)."""
        return np.ascontiguousarray(self.shape[..., self._matrix_dofs])

    @cached_property
    def _weighted_matrix_shape_t(self) -> NDArray:
        """(w S)^T on ``_matrix_dofs``, stacked over the Gauss points:
        (n_elements, d, n_gauss * 14)."""
        ne, ng, nf, nd = self._matrix_shape.shape
        ws = self._matrix_shape * self.weights[:, :, None, None]
        return np.ascontiguousarray(np.transpose(ws, (0, 3, 1, 2)).reshape(ne, nd, ng * nf))

    def integrate_matrix(self, density: NDArray) -> NDArray:
        """Element matrices int S^T J S dx (..., n_elements, d, d) of point Jacobians
        (..., n_elements, n_gauss, 14, 14), on the d element DOF of ``_matrix_dofs`` (all
        23 with shear DOF, 15 without)."""
        js = np.matmul(density, self._matrix_shape)  # (..., e, g, 14, d)
        flat = js.reshape((*js.shape[:-4], js.shape[-4], -1, js.shape[-1]))
        return np.matmul(self._weighted_matrix_shape_t, flat)

    def scatter_vector(self, ve: NDArray) -> NDArray:
        """Sum element vectors (..., n_elements, 23) into free-DOF vectors (..., n_dof)."""
        flat = ve.reshape((*ve.shape[:-2], -1))
        out = (self._gather.T @ flat.reshape(-1, flat.shape[-1]).T).T
        return out.reshape((*ve.shape[:-2], self.n_dof))

    def project_matrix(self, me: NDArray, basis: NDArray) -> NDArray:
        """B^T M B (..., m, m) of the global matrix M that the element matrices
        (..., n_elements, d, d) of :meth:`integrate_matrix` sum to, for B (n_dof, m):
        element by element, sum_e B_e^T M_e B_e, without forming M.

        Columns of B that are unit vectors (a DOF itself, as the axial DOF of the
        condensation's [Phi, E_a]) are not multiplied through: their rows and columns of
        the product are the element entries at that DOF, summed by sparse maps, so the
        cost grows with the dense columns alone (about 8 against 146 on a 46-element
        blade)."""
        basis = np.asarray(basis, dtype=float)
        idx = self.element_dofs[:, self._matrix_dofs]
        units, dofs = _unit_columns(basis)
        if len(units) < UNIT_COLUMNS_MIN:
            b_e = np.where((idx >= 0)[..., None], basis[idx], 0.0)
            return np.matmul(np.swapaxes(b_e, -1, -2), me @ b_e).sum(axis=-3)
        dense = np.setdiff1d(np.arange(basis.shape[1]), units)
        b_e = np.where((idx >= 0)[..., None], basis[:, dense][idx], 0.0)  # (e, d, nd)
        pick, pair = _unit_maps(idx, dofs, self.n_dof)
        batch, (ne, d) = me.shape[:-3], idx.shape
        mb = me @ b_e  # (..., e, d, nd)
        mtb = np.swapaxes(me, -1, -2) @ b_e  # (..., e, d, nd): (B_e^T M_e)^T
        nd, nu = len(dense), len(units)
        out = np.empty((*batch, basis.shape[1], basis.shape[1]))
        out[..., dense[:, None], dense[None, :]] = np.matmul(np.swapaxes(b_e, -1, -2),
                                                             mb).sum(axis=-3)
        # the unit rows: sum over (e, j) of M_e B_e at the DOF's entries, and the columns
        flat_mb = np.moveaxis(mb.reshape((*batch, ne * d, nd)), -2, 0).reshape(ne * d, -1)
        ud = (pick.T @ flat_mb).reshape(nu, *batch, nd)
        out[..., units[:, None], dense[None, :]] = np.moveaxis(ud, 0, -2)
        flat_mtb = np.moveaxis(mtb.reshape((*batch, ne * d, nd)), -2, 0).reshape(ne * d, -1)
        du = (pick.T @ flat_mtb).reshape(nu, *batch, nd)
        out[..., dense[:, None], units[None, :]] = np.moveaxis(du, 0, -1)
        flat_m = np.moveaxis(me.reshape((*batch, ne * d * d)), -1, 0).reshape(ne * d * d, -1)
        uu = (pair.T @ flat_m).reshape(nu, nu, *batch)
        out[..., units[:, None], units[None, :]] = np.moveaxis(uu, (0, 1), (-2, -1))
        return out

    def scatter_matrix(self, me: NDArray) -> NDArray:
        """Sum element matrices (..., n_elements, d, d) of :meth:`integrate_matrix` into
        (..., n_dof, n_dof)."""
        batch = me.shape[:-3]
        flat = me.reshape((-1, me.shape[-3] * me.shape[-1] ** 2))
        out = (self._scatter_matrix @ flat.T).T
        return out.reshape((*batch, self.n_dof, self.n_dof))

    def nodal_fields(self, q: NDArray) -> dict[str, NDArray]:
        """Values of the nodal DOF at the end nodes, root included (zero there).

        Returns a dict keyed by ``NODE_DOFS`` names plus ``v`` = v_b + v_s and
        ``w`` = w_b + w_s, each (..., n_elements + 1), nondimensional (by R; slopes and
        phi in rad).
        """
        q = np.asarray(q, dtype=float)
        ev = self.element_values(q)
        out = {}
        for k, name in enumerate(NODE_DOFS):
            first = ev[..., :, k]
            last = ev[..., -1:, N_ELEMENT_DOFS - len(NODE_DOFS) + k]
            out[name] = np.concatenate([first, last], axis=-1)
        out["v"] = out["vb"] + out["vs"]
        out["w"] = out["wb"] + out["ws"]
        return out


UNIT_COLUMNS_MIN = 8
"""Unit columns of a projection below which :meth:`BladeModel.project_matrix` multiplies
the whole basis through."""


def _unit_columns(basis: NDArray) -> tuple[NDArray, NDArray]:
    """The columns of ``basis`` that are unit vectors (one entry 1, the rest 0) and the
    DOF of each."""
    nonzero = basis != 0.0
    single = np.nonzero(nonzero.sum(axis=0) == 1)[0]
    dofs = np.argmax(nonzero[:, single], axis=0)
    ones = basis[dofs, single] == 1.0
    return single[ones], dofs[ones]


def _unit_maps(idx: NDArray, dofs: NDArray, n_dof: int) -> tuple[sps.csr_matrix, sps.csr_matrix]:
    """Sparse maps from element entries to the unit columns' DOF: ``pick`` (e d, n_u)
    takes an element DOF to the unit column at its global DOF, ``pair`` (e d d, n_u^2) an
    element matrix entry to the entry of the two unit columns."""
    ne, d = idx.shape
    column = np.full(n_dof + 1, -1)
    column[dofs] = np.arange(len(dofs))
    local = column[np.where(idx >= 0, idx, n_dof)].ravel()  # (e d,), -1 off the units
    at = np.nonzero(local >= 0)[0]
    nu = len(dofs)
    pick = sps.csr_matrix((np.ones(len(at)), (at, local[at])), shape=(ne * d, nu))
    rows = local.reshape(ne, d)
    ii = np.repeat(rows[:, :, None], d, axis=2).ravel()
    jj = np.repeat(rows[:, None, :], d, axis=1).ravel()
    both = np.nonzero((ii >= 0) & (jj >= 0))[0]
    pair = sps.csr_matrix((np.ones(len(both)), (both, ii[both] * nu + jj[both])),
                          shape=(ne * d * d, nu * nu))
    return pick, pair


def _nondim_stiffness(k: NDArray, scales: Scales) -> NDArray:
    s = np.array([1.0, 1.0, 1.0, 1.0 / scales.length, 1.0 / scales.length, 1.0 / scales.length])
    return np.asarray(k, float) * np.outer(s, s) / scales.force


def _mass_row(params, m0: float, R: float) -> list[float]:
    """Nondimensional mass parameters (``derive.MASS_ENTRIES``) of SI ones."""
    m, yc, zc, i_flap, i_lag, i_yz = params
    return [m / m0, yc / R, zc / R, i_flap / (m0 * R**2), i_lag / (m0 * R**2), i_yz / (m0 * R**2)]


def discretize(blade: Blade, n_gauss: int = 6) -> BladeModel:
    """Mesh a blade into 23-DOF elements with its root clamped.

    Element boundaries lie at the blade's breakpoints (section stations, point masses,
    given stations) with at least ``blade.n_elements`` elements; a blade without
    breakpoints gets equal elements.

    Parameters
    ----------
    blade : Blade
    n_gauss : int
        Gauss points per element (6 integrates the mass and linear stiffness of the cubic
        fields exactly).

    Returns
    -------
    BladeModel
    """
    ne_min = int(blade.n_elements)
    R = blade.radius
    L = blade.length / R
    breaks = [(b - blade.hub_length) / R for b in blade.mesh_breakpoints]
    nodes = mesh_nodes(L, breaks, ne_min)
    ne = len(nodes) - 1
    xi, w = gauss_legendre(n_gauss)
    if len(nodes) == ne_min + 1 and not any(L * 1e-9 < b < L * (1 - 1e-9) for b in breaks):
        h_e = np.full(ne, L / ne)
    else:
        h_e = np.diff(nodes)
    distinct = {float(h): field_matrix(xi, float(h)) for h in np.unique(h_e)}
    shape = np.stack([distinct[float(h)] for h in h_e])
    weights = w[None, :] * h_e[:, None]
    xg = (nodes[:-1, None] + xi[None, :] * h_e[:, None]).ravel()
    r = blade.hub_length + xg * R
    props = [blade.section_at(float(ri)) for ri in r]
    models = {p.shear_model for p in props}
    if len(models) != 1:
        raise InputError(
            "blade.sections", sorted(m.value for m in models), "all sections need one shear model"
        )
    shear_model = models.pop()
    if blade.reference_mass_per_length is not None:
        m0 = float(blade.reference_mass_per_length)
    else:
        m0 = float(np.sum(weights.ravel() * [p.mass.mass_per_length for p in props]) / L)
    scales = Scales(R, float(blade.rotor_speed), m0)
    iu = np.triu_indices(6)
    assert list(zip(*iu, strict=True)) == list(STIFFNESS_ENTRIES)
    stiffness = np.ascontiguousarray(
        _nondim_stiffness(np.array([p.stiffness for p in props]), scales)[:, iu[0], iu[1]])
    mass = np.array(
        [
            _mass_row(
                (
                    p.mass.mass_per_length,
                    p.mass.centre[0],
                    p.mass.centre[1],
                    p.mass.inertia_flap,
                    p.mass.inertia_lag,
                    p.mass.inertia_product,
                ),
                m0,
                R,
            )
            for p in props
        ]
    )

    def geometry_of(x: NDArray) -> NDArray:
        rr = blade.hub_length + x * R
        return np.stack(
            [
                x,
                blade.pitch_at(rr),
                np.zeros_like(x),
                np.full_like(x, blade.hub_length / R),
                np.full_like(x, blade.precone),
            ],
            axis=-1,
        )

    geometry = geometry_of(xg)

    # concentrated masses: the mass densities of a delta at each point, weight 1
    xp = np.array([(pm.radius - blade.hub_length) / R for pm in blade.point_masses])
    point_element = np.clip(np.searchsorted(nodes, xp, side="right") - 1, 0, ne - 1)
    point_element = point_element.astype(np.int64)
    if len(xp):
        local = (xp - nodes[point_element]) / h_e[point_element]
        point_shape = np.stack(
            [
                field_matrix(np.array([t]), float(h_e[e]))[0]
                for t, e in zip(local, point_element, strict=True)
            ]
        )
        point_mass = np.array(
            [_mass_row(pm.mass_parameters(), m0 * R, R) for pm in blade.point_masses]
        )
        # mass parameters of a point mass: M / (m0 R) and second moments by m0 R^3
    else:
        point_shape = np.zeros((0, len(FIELDS), N_ELEMENT_DOFS))
        point_mass = np.zeros((0, 6))
    point_geometry = geometry_of(xp) if len(xp) else np.zeros((0, 5))

    # DOF numbering: free DOF in order of position; root node clamped.
    shear_free = shear_model is not ShearModel.NONE
    fields: list[str] = []
    positions: list[float] = []
    node_index = np.full((ne + 1, len(NODE_DOFS)), -1)
    internal_index = np.full((ne, len(INTERNAL_DOFS)), -1)

    def add(name: str, x: float) -> int:
        if name in SHEAR_FIELDS and not shear_free:
            return -1
        fields.append(name)
        positions.append(x)
        return len(fields) - 1

    released = blade.root.released if blade.root is not None else {}
    for k, name in enumerate(NODE_DOFS):
        if name in released:
            node_index[0, k] = add(name, nodes[0])
    for e in range(ne):
        for k, (name, pos) in enumerate(INTERNAL_DOFS):
            internal_index[e, k] = add(name, nodes[e] + pos * h_e[e])
        for k, name in enumerate(NODE_DOFS):
            node_index[e + 1, k] = add(name, nodes[e + 1])
    element_dofs = np.concatenate([node_index[:-1], internal_index, node_index[1:]], axis=1).astype(
        np.int64
    )
    assert element_dofs.shape[1] == len(ELEMENT_DOFS)
    model = BladeModel(
        blade=blade,
        scales=scales,
        shear_model=shear_model,
        nodes=nodes,
        element_dofs=element_dofs,
        dof_fields=tuple(fields),
        dof_positions=np.array(positions),
        shape=shape,
        weights=weights,
        stiffness=stiffness,
        mass=mass,
        geometry=geometry,
        point_shape=point_shape,
        point_element=point_element,
        point_mass=point_mass,
        point_geometry=point_geometry,
    )
    if released:
        springs = np.zeros(len(fields))
        dampers = np.zeros(len(fields))
        for k, name in enumerate(NODE_DOFS):
            if name in released:
                springs[node_index[0, k]] = released[name][0] / scales.moment
                dampers[node_index[0, k]] = released[name][1] * scales.rotor_speed / scales.moment
        link = _pitch_link(blade.root, node_index[0], springs)
        model = dataclasses.replace(model, root_springs=springs if springs.any() else None,
                                    pitch_link=link)
    damping = blade.damping
    c_s = None
    if damping is not None and damping.stiffness_proportional > 0.0:
        beta = damping.stiffness_proportional * scales.rotor_speed  # by 1/Omega_ref
        c_s = beta * elastic_stiffness(model)
    if damping is not None and any(damping.strain_proportional or ()):
        mu = np.asarray(damping.strain_proportional) * scales.rotor_speed  # by 1/Omega_ref
        weight = np.array([0.5 * (mu[i] + mu[j]) for i, j in STIFFNESS_ENTRIES])
        per_strain = elastic_stiffness(dataclasses.replace(model,
                                                           stiffness=model.stiffness * weight))
        c_s = per_strain if c_s is None else c_s + per_strain
    if released and dampers.any():
        c_s = np.diag(dampers) if c_s is None else c_s + np.diag(dampers)
    if c_s is not None:
        model = dataclasses.replace(model, damping_matrix=c_s)
    return model


def _pitch_link(root: RootHinge | None, root_index: NDArray,
                springs: NDArray) -> PitchLink | None:
    """The coupling pitch link of a root (None without coupling): its deflection on the
    root node's free DOF (``root_index``, ``NODE_DOFS`` order), its stiffness taken out of
    ``springs`` (the spring on phi there; changed in place)."""
    coefficients = None if root is None else root.pitch_link
    if coefficients is None:
        return None
    deflection = np.zeros(len(springs))
    for k, name in enumerate(NODE_DOFS):
        if coefficients.get(name, 0.0) != 0.0:
            assert root_index[k] >= 0, f"a coupling on the clamped root DOF {name}"
            deflection[root_index[k]] = coefficients[name]
    phi = root_index[NODE_DOFS.index("phi")]
    stiffness = float(springs[phi])
    springs[phi] = 0.0
    return PitchLink(stiffness, deflection)


def formed(matrix: NDArray | None) -> NDArray:
    """A matrix of a :class:`BeamSystem` that the assembly was asked to form."""
    if matrix is None:
        raise ValueError("the system was assembled without this matrix (tangents/rates off)")
    return matrix


def elastic_stiffness(model: BladeModel) -> NDArray:
    """Linear elastic stiffness K_e of the nonrotating, undeflected blade (nondimensional)."""
    zero = np.zeros(model.n_dof)
    return formed(assemble(dataclasses.replace(model, damping_matrix=None), zero,
                           rotor_speed=0.0, rates=False).stiffness)


@dataclass(frozen=True)
class BeamSystem:
    """Assembled equations of motion of the blade at a state (nondimensional).

    The equations are ``residual(q, q', q'') = 0`` with ' = d/dpsi (psi = Omega_ref t),
    and ``residual = int S^T E dx - Q`` (E the Euler–Lagrange density of
    ``beam.derive``, Q the generalized external load).

    Attributes
    ----------
    residual : ndarray (..., n_dof)
    stiffness : ndarray (..., n_dof, n_dof)
        d residual / d q: elastic, centrifugal and (at a deflected state) geometric
        stiffness; symmetric at rest.
    damping : ndarray (..., n_dof, n_dof) or None
        d residual / d q': Coriolis (gyroscopic, skew-symmetric at rest) terms.
    mass : ndarray (..., n_dof, n_dof) or None
        d residual / d q''.
    strain_energy, kinetic_energy : ndarray (...)
        Totals over the blade (by m0 Omega_ref^2 R^3).
    root_reaction : ndarray (..., 8) or None
        Residual at the clamped root DOF (``shape.NODE_DOFS`` order: u, v_b, v_b', w_b,
        w_b', phi, v_s, w_s): the generalized forces the hub exerts on the blade there
        (by m0 Omega_ref^2 R for forces, m0 Omega_ref^2 R^2 for moments). Formed when
        distributed loads are given as ``field_loads``.
    """

    residual: NDArray[np.float64]
    stiffness: NDArray[np.float64] | None
    damping: NDArray[np.float64] | None
    mass: NDArray[np.float64] | None
    strain_energy: NDArray[np.float64]
    kinetic_energy: NDArray[np.float64]
    root_reaction: NDArray[np.float64] | None = None


@dataclass(frozen=True)
class _PointInputs:
    """Fields, section constants and geometry at the Gauss points, then the concentrated
    masses (extra points of weight 1 with no stiffness), for a batch of states."""

    f: NDArray
    fd: NDArray
    fdd: NDArray
    stiffness: NDArray
    mass: NDArray
    geometry: NDArray


def _point_inputs(model: BladeModel, q: NDArray, qd: NDArray | None, qdd: NDArray | None,
                  rotor_speed, pitch) -> tuple[tuple[int, ...], _PointInputs]:
    """The batch shape and the inputs of the density kernels at every point; rates that are
    None are zero."""
    q = np.asarray(q, dtype=float)
    omega = model.rotor_speed_ratio(rotor_speed)
    shapes = [q.shape[:-1], np.shape(omega), () if pitch is None else np.shape(pitch)]
    shapes += [np.shape(x)[:-1] for x in (qd, qdd) if x is not None]
    batch = np.broadcast_shapes(*shapes)
    ne, ng = model.weights.shape
    nf = len(FIELDS)
    npt = model.n_points

    def geometry_of(base: NDArray) -> NDArray:
        g = np.broadcast_to(base, batch + base.shape).copy()
        g[..., 2] = np.broadcast_to(omega, batch)[..., None]
        if pitch is not None:
            g[..., 1] += np.broadcast_to(pitch, batch)[..., None]
        return g

    def fields_of(x: NDArray | None) -> NDArray:
        if x is None:  # zero rates: one row, broadcast (the kernels tile it)
            return np.zeros((1, nf))
        xb = np.asarray(x, dtype=float)
        if xb.shape[:-1] != batch:
            xb = np.broadcast_to(xb, (*batch, model.n_dof))
        out = model.fields(xb).reshape((*batch, ne * ng, nf))
        if npt:
            out = np.concatenate([out, model.point_fields(xb)], axis=-2)
        return out

    geometry = geometry_of(model.geometry)
    stiffness, mass = model.stiffness, model.mass
    if npt:
        geometry = np.concatenate([geometry, geometry_of(model.point_geometry)], axis=-2)
        stiffness = np.concatenate([stiffness, np.zeros((npt, stiffness.shape[1]))])
        mass = np.concatenate([mass, model.point_mass])
    return batch, _PointInputs(fields_of(q), fields_of(qd), fields_of(qdd), stiffness, mass,
                               geometry)


def assemble(
    model: BladeModel,
    q: NDArray,
    qd: NDArray | None = None,
    qdd: NDArray | None = None,
    *,
    rotor_speed: float | NDArray | None = None,
    load: NDArray | None = None,
    rates: bool = True,
    pitch: float | NDArray | None = None,
    field_loads: NDArray | None = None,
    tangents: bool = True,
    damping: bool = True,
    mass_matrix: bool = True,
    point_inputs: object | None = None,
    projection: NDArray | None = None,
) -> BeamSystem:
    """Nonlinear residual and exact tangents of the blade at a state.

    Parameters
    ----------
    model : BladeModel
    q, qd, qdd : ndarray (..., n_dof)
        Free DOF, their rates d/dpsi and accelerations d^2/dpsi^2 (nondimensional);
        qd and qdd default to zero (a steady state). Leading dimensions batch.
    rotor_speed : float or ndarray, optional
        Rotor speed (rad/s), broadcast against the batch; None is the nominal speed.
    load : ndarray (..., n_dof), optional
        Generalized external load Q (see :func:`generalized_load`).
    rates : bool
        Also form the damping and mass matrices (None otherwise, for Newton on the
        steady state).
    pitch : float or ndarray, optional
        Control pitch (rad, nose up) added to the built-in pitch at every station,
        broadcast against the batch (collective and cyclic pitch at an azimuth).
    field_loads : ndarray (..., n_elements, n_gauss, 14), optional
        Distributed external loads as in :func:`generalized_load`, subtracted from the
        residual; with them the root reaction is formed too.
    tangents : bool
        Form the stiffness (and, with ``rates``, damping and mass) matrices; without
        them only the residual (and root reaction) is evaluated, much faster.
    damping : bool
        With ``rates``, also form the damping (Coriolis) matrix; False leaves it None
        (the real modes need the stiffness and mass alone).
    mass_matrix : bool
        With ``rates``, also form the mass matrix; False leaves it None (a linearization
        whose modal mass is known needs the stiffness and damping alone).
    point_inputs : object, optional
        The fields and geometry at the Gauss points of exactly this (q, qd, qdd, pitch),
        as :func:`axial_motion` returns them (``with_inputs``): not formed again.
    projection : ndarray (n_dof, m), optional
        Return the matrices projected on its columns, B^T K B (..., m, m), formed element
        by element (a reduced tangent without the n_dof x n_dof matrices).

    Returns
    -------
    BeamSystem
    """
    at_rest = qd is None and qdd is None
    if isinstance(point_inputs, _PointInputs):
        batch, p = np.asarray(q).shape[:-1], point_inputs
    else:
        batch, p = _point_inputs(model, q, qd, qdd, rotor_speed, pitch)
    q = np.asarray(q, dtype=float)
    qd = np.zeros_like(q) if qd is None else np.asarray(qd, dtype=float)
    ne, ng = model.weights.shape
    npt = model.n_points
    nf = len(FIELDS)
    f, stiffness, mass, geometry = p.f, p.stiffness, p.mass, p.geometry
    shp = (*batch, ne, ng)
    n_g = ne * ng

    def matrix(j: NDArray) -> NDArray:
        states = j.reshape((-1, *j.shape[-3:]))
        if len(states) > 1 and np.array_equal(states[0], states[-1]) and np.all(
            states == states[0]
        ):
            # the same point Jacobians at every state of the batch (the mass of a blade
            # that neither bends nor twists, at any rotor speed): integrated once
            one = matrix(states[0])
            return np.broadcast_to(one, (*j.shape[:-3], *one.shape)).copy()
        me = model.integrate_matrix(j[..., :n_g, :, :].reshape((*j.shape[:-3], ne, ng, nf, nf)))
        if npt:
            me = me.copy()
            sp_ = model.point_shape[..., model._matrix_dofs]
            pm = np.swapaxes(sp_, -1, -2) @ j[..., n_g:, :, :] @ sp_
            for k, el in enumerate(model.point_element):
                me[..., el, :, :] += pm[..., k, :, :]
        if projection is not None:
            return model.project_matrix(me, projection)
        return model.scatter_matrix(me)

    def densities(f_: NDArray, fd_: NDArray, fdd_: NDArray, geometry_: NDArray):
        if at_rest:
            return kernels.density_at_rest(f_, stiffness, mass, geometry_)
        return kernels.density(f_, fd_, fdd_, stiffness, mass, geometry_)

    wanted = (True, rates and damping, rates and mass_matrix)
    chunk = _chunk_states(batch, p, at_rest) if tangents else None
    if not tangents:
        e = kernels.residual_density(f, p.fd, p.fdd, stiffness, mass, geometry)
        strain = kinetic = np.zeros(e.shape[:-1])
        rates = False
        mats: list[NDArray | None] = [None, None, None]
    elif chunk is None:
        e, j_f, j_fd, j_fdd, strain, kinetic = densities(f, p.fd, p.fdd, geometry)
        mats = [matrix(j) if want else None
                for j, want in zip((j_f, j_fd, j_fdd), wanted, strict=True)]
    else:
        # the point Jacobians a chunk of states at a time, each chunk's matrices written
        # into the batch's (ASSEMBLY_CHUNK_POINTS); the fields, the residual and the
        # energies of the whole batch as without chunks
        count, n_pts = kernels.count(batch), f.shape[-2]

        def rows(x: NDArray, s: slice) -> NDArray:
            return x if x.ndim == 2 else x.reshape(count, n_pts, x.shape[-1])[s]

        e = np.empty((count, n_pts, nf))
        strain, kinetic = np.empty((count, n_pts)), np.empty((count, n_pts))
        mats = [None, None, None]
        for part_states in np.array_split(np.arange(count), -(-count // chunk)):
            s = slice(int(part_states[0]), int(part_states[-1]) + 1)
            e[s], *jacobians, strain[s], kinetic[s] = densities(
                rows(f, s), rows(p.fd, s), rows(p.fdd, s), rows(geometry, s))
            for i, (j, want) in enumerate(zip(jacobians, wanted, strict=True)):
                if want:
                    part = matrix(j)
                    if mats[i] is None:
                        mats[i] = np.empty((count, *part.shape[1:]))
                    mats[i][s] = part  # type: ignore[index]
        e = e.reshape((*batch, n_pts, nf))
        strain, kinetic = strain.reshape((*batch, n_pts)), kinetic.reshape((*batch, n_pts))
        mats = [None if m is None else m.reshape((*batch, *m.shape[1:])) for m in mats]
    root_reaction = None
    if not npt:
        # integrated and summed into the free DOF in one product; the root element's
        # vector alone for the reaction
        density = e.reshape((*shp, nf))
        if field_loads is not None:
            density = density - np.asarray(field_loads, dtype=float)
            root = np.matmul(model._weighted_shape_t[0],
                             density[..., 0, :, :].reshape((*batch, ng * nf, 1)))[..., 0]
            root_reaction = root[..., : len(NODE_DOFS)]
        residual = density.reshape((*batch, n_g * nf)) @ model._integration_map
    else:
        element_residual = model.integrate_vector(e[..., :n_g, :].reshape((*shp, nf)))
        element_residual = element_residual.copy()
        pe = np.matmul(np.swapaxes(model.point_shape, -1, -2), e[..., n_g:, :, None])[..., 0]
        for k, el in enumerate(model.point_element):
            element_residual[..., el, :] += pe[..., k, :]
        if field_loads is not None:
            element_load = model.integrate_vector(np.asarray(field_loads, dtype=float))
            element_residual = element_residual - element_load
            root_reaction = element_residual[..., 0, : len(NODE_DOFS)]
        residual = model.scatter_vector(element_residual)

    k_s = model.root_springs
    b = projection
    if k_s is not None:
        residual = residual + q * k_s
        if mats[0] is not None:
            mats[0] = mats[0] + (np.diag(k_s) if b is None else b.T @ (k_s[:, None] * b))
    link = model.pitch_link
    if link is not None:
        residual = residual + link.force(q)
        if mats[0] is not None:
            mats[0] = mats[0] + link.matrix(b)
    c_s = model.damping_matrix
    if c_s is not None:
        if not at_rest:
            residual = residual + qd @ c_s.T
        if mats[1] is not None:
            mats[1] = mats[1] + (c_s if b is None else b.T @ c_s @ b)
    if load is not None:
        residual = residual - load
    w = np.concatenate([model.weights.ravel(), np.ones(npt)])
    return BeamSystem(
        residual=residual,
        stiffness=mats[0],
        damping=mats[1],
        mass=mats[2],
        strain_energy=np.sum(strain * w, axis=-1),
        kinetic_energy=np.sum(kinetic * w, axis=-1),
        root_reaction=root_reaction,
    )


ASSEMBLY_CHUNK_POINTS = 512
"""Points (Gauss points and concentrated masses, over the states) whose point Jacobians
:func:`assemble` forms at a time where the batch is larger (whole states, at least two):
three 14 x 14 matrices a point, 2.4 MB a chunk, where the 33 speeds of a 13-element
blade's fan plot formed 12 MB of them and 4 MB of their products with the shape functions
at once, fresh pages at every call (the kernel took 10 ms into fresh output, 2.4 ms into
the same output reused)."""


def _chunk_states(batch: tuple[int, ...], p: _PointInputs, at_rest: bool) -> int | None:
    """States per chunk of the tangent assembly of a batch (see ``ASSEMBLY_CHUNK_POINTS``);
    None where the batch is formed at once: it is no larger than two chunks, its fields and
    geometry are not laid out per state, its section constants are not those of the points
    alone (given point inputs may carry a batch of them), or the compiled kernel does not
    serve it (the NumPy kernels take the batch as one array expression)."""
    count = kernels.count(batch)
    if (not count or p.f.shape[:-2] != batch or p.geometry.shape[:-2] != batch
            or p.stiffness.ndim != 2 or p.mass.ndim != 2
            or any(x.ndim != 2 and x.shape[:-2] != batch for x in (p.fd, p.fdd))):
        return None
    per_state = p.f.shape[-2]
    states = max(2, ASSEMBLY_CHUNK_POINTS // per_state)
    name = "density_at_rest_points" if at_rest else "density_points"
    if count <= 2 * states or kernels.compiled(name, count * per_state) is None:
        return None
    return states


def _axial_rows(model: BladeModel, p: _PointInputs, q: NDArray, qd: NDArray | None) -> NDArray:
    """The residual rows of the axial DOF at the point inputs ``p`` (fields of q)."""
    e = kernels.axial_residual_density(p.f, p.fd, p.fdd, p.stiffness, p.mass, p.geometry)
    res = e.reshape((*e.shape[:-2], -1)) @ model._axial_integration
    ax = model.axial_dofs
    if model.root_springs is not None:
        res = res + q[..., ax] * model.root_springs[ax]
    if model.damping_matrix is not None and qd is not None:
        res = res + qd @ model.damping_matrix[ax].T
    return res


def axial_residual(
    model: BladeModel,
    q: NDArray,
    qd: NDArray | None = None,
    qdd: NDArray | None = None,
    *,
    rotor_speed: float | NDArray | None = None,
    pitch: float | NDArray | None = None,
) -> NDArray:
    """The rows of the axial DOF (``BladeModel.axial_dofs``) of the residual of
    :func:`assemble` without external loads, (..., n_axial).

    Only the u and u' components of the Euler–Lagrange density are evaluated
    (``derive.AXIAL_FIELDS``: the axial DOF enter no other field) and integrated on the
    axial rows alone; equal to ``assemble(...).residual[..., axial_dofs]`` to round-off.
    Arguments as in :func:`assemble`.
    """
    _, p = _point_inputs(model, q, qd, qdd, rotor_speed, pitch)
    return _axial_rows(model, p, np.asarray(q, dtype=float), qd)


def axial_stiffness(
    model: BladeModel,
    q: NDArray,
    qd: NDArray | None = None,
    qdd: NDArray | None = None,
    *,
    rotor_speed: float | NDArray | None = None,
    pitch: float | NDArray | None = None,
) -> NDArray:
    """The rows of the axial DOF of the stiffness of :func:`assemble`, d residual_a / d q
    (..., n_axial, n_dof), from the u and u' rows of the density's Jacobian alone
    (``derive.AXIAL_FIELDS``); equal to ``assemble(...).stiffness[..., axial_dofs, :]`` to
    round-off. Arguments as in :func:`assemble`.
    """
    batch, p = _point_inputs(model, q, qd, qdd, rotor_speed, pitch)
    _, j_f = kernels.axial_density(p.f, p.fd, p.fdd, p.stiffness, p.mass, p.geometry)
    jf = np.matmul(j_f, model._point_field_map)  # (..., points, 2, n_dof)
    rows = np.matmul(model._axial_integration.T, jf.reshape((*batch, -1, model.n_dof)))
    if model.root_springs is not None:
        ax = model.axial_dofs
        rows[..., np.arange(len(ax)), ax] += model.root_springs[ax]
    return rows


def axial_stiffness_rate(
    model: BladeModel,
    q: NDArray,
    qd: NDArray,
    *,
    pitch: NDArray,
    pitch_rate: NDArray,
    basis: NDArray,
    step: float,
) -> NDArray:
    """The rate along the motion (q', theta') of the axial rows of the stiffness at zero
    accelerations, on the columns of ``basis`` (n_dof, m) and then of the axial DOF:
    (nq, n_axial, m + n_axial), the central
    difference of :func:`axial_stiffness` between q +- step q' (the pitch likewise), with
    the two states in one batch and the density's u and u' rows differenced point by point
    before they are mapped (the root springs, the same at both, drop out). ``q``, ``qd``
    (nq, n_dof); ``pitch``, ``pitch_rate`` (nq,).
    """
    q, qd = np.asarray(q, dtype=float), np.asarray(qd, dtype=float)
    sides = np.array([1.0, -1.0])[:, None]
    shifted = q[None] + step * sides[..., None] * qd[None]
    _, p = _point_inputs(model, shifted, qd, None, None,
                         np.asarray(pitch, float)[None] + step * sides * pitch_rate)
    _, j_f = kernels.axial_density(p.f, p.fd, p.fdd, p.stiffness, p.mass, p.geometry)
    d_jf = (j_f[0] - j_f[1]) / (2.0 * step)  # (nq, points, 2, 14)
    on = _field_map_on(model, basis)
    mapped = np.matmul(d_jf, on)  # (nq, points, 2, m + n_axial)
    return np.matmul(model._axial_integration.T, mapped.reshape((len(q), -1, on.shape[-1])))


_KEPT: dict[tuple[str, tuple[int, ...]], tuple[tuple[object, ...], NDArray]] = {}


def _kept(name: str, owners: tuple[object, ...], make: Callable[[], NDArray]) -> NDArray:
    """``make()``, kept for the last few sets of ``owners`` (the objects it is made of,
    held with it, so that their ids name it): a rotor's factors and basis are used at
    every evaluation."""
    key = (name, tuple(id(o) for o in owners))
    kept = _KEPT.get(key)
    if kept is None or any(a is not b for a, b in zip(kept[0], owners, strict=True)):
        if len(_KEPT) > 32:
            _KEPT.clear()
        kept = (owners, make())
        _KEPT[key] = kept
    return kept[1]


def _field_map_on(model: BladeModel, basis: NDArray) -> NDArray:
    """The point field map on [basis, E_axial]: (points, 14, m + n_axial)."""
    def make() -> NDArray:
        pfm = model._point_field_map
        return np.ascontiguousarray(
            np.concatenate([pfm @ basis, pfm[..., model.axial_dofs]], axis=-1))

    return _kept("field map", (model, basis), make)


AXIAL_TOLERANCE = 1e-12
"""Largest chord step of the condensed axial iteration at convergence, relative to
max(1, |u|_max) of the start."""
AXIAL_MAX_ITERATIONS = 25
AXIAL_MOTION_STEP = 1e-6
"""Step along the motion of the forward difference that gives the condensed axial DOF's
rates (:func:`axial_motion` without accelerations)."""
AXIAL_ACCELERATION_STEP = 1e-3
"""Step of the central differences along the local motion that give the condensed axial
DOF's rates and accelerations where the accelerations are wanted (the force summation of
the root loads, ``rotor.expand``)."""


def axial_equilibrium(
    model: BladeModel,
    q: NDArray,
    qd: NDArray | None = None,
    qdd: NDArray | None = None,
    *,
    factor: tuple,
    rotor_speed: float | NDArray | None = None,
    pitch: float | NDArray | None = None,
    tol: float = AXIAL_TOLERANCE,
    max_iterations: int = AXIAL_MAX_ITERATIONS,
) -> NDArray:
    """q (..., n_dof) with its axial DOF made to solve their equilibrium, the axial rows
    of the residual (:func:`axial_residual`) zero, the other DOF and the rates held.

    Chord iteration from the axial DOF of ``q`` with ``factor``, the LU factors
    (``scipy.linalg.lu_factor``) of an axial tangent K_aa, e.g. the one at the steady state:
    the axial rows are linear in the axial DOF (the extension enters the strain energy
    linearly through u', the kinetic energy through the position x + u), so with the exact
    K_aa one step solves them and a second confirms it. Converged when the largest
    correction is below ``tol`` max(1, |u|_max) of the start. Only the u and u' fields
    change between iterations; the others are formed once.

    Raises
    ------
    SolutionError
        Not converged in ``max_iterations``.
    """
    batch, p = _point_inputs(model, q, qd, qdd, rotor_speed, pitch)
    return _solve_axial_rows(model, batch, p, q, qd, factor, tol, max_iterations)


def axial_motion(
    model: BladeModel,
    q: NDArray,
    qd: NDArray,
    qdd: NDArray | None = None,
    *,
    factor: tuple,
    pitch: NDArray,
    pitch_rate: NDArray,
    pitch_acceleration: NDArray | None = None,
    rotor_speed: float | NDArray | None = None,
    tol: float = AXIAL_TOLERANCE,
    max_iterations: int = AXIAL_MAX_ITERATIONS,
    step: float = AXIAL_MOTION_STEP,
    with_inputs: bool = False,
) -> tuple:
    """The axial DOF in equilibrium and their rates (and accelerations) along a motion.

    Returns (q, q', q'') (..., n_dof): q as :func:`axial_equilibrium` gives it (the axial
    inertia neglected, so the accelerations do not enter the equilibrium), q' and q''
    with their axial components replaced by the derivatives of that equilibrium along the
    motion (q', q'' and the pitch's rate ``pitch_rate`` and acceleration
    ``pitch_acceleration``). Without ``qdd``: a forward difference of ``step`` (q''
    returned as None); with it, central differences of ``step`` between the equilibria at
    the states q +- step q' + step^2 q'' / 2 (and the pitch likewise). Each of those is the
    chord step -K_aa^-1 r_a from q: the axial rows being linear in the axial DOF, one step
    is the equilibrium there to round-off; the fields of those states are those of q
    shifted by the fields of its rates.

    ``with_inputs`` (without ``qdd``): a fourth item, the point inputs of the returned
    (q, q', zero accelerations) for :func:`assemble` (``point_inputs``), the fields of the
    solution updated rather than formed again.

    Where the compiled kernels run (``beam.kernels``), the iteration and the chord steps
    are one loop over the instants (``axial_motion_points``): the same iteration with the
    sums in another order, equal to round-off.
    """
    batch, p = _point_inputs(model, q, qd, qdd, rotor_speed, pitch)
    f_acc = p.fdd
    p = dataclasses.replace(p, fdd=np.zeros((1, p.f.shape[-1])))  # no axial inertia
    ax = model.axial_dofs
    n_ax = len(ax)
    qd_b = np.asarray(qd, dtype=float)
    theta_d = np.asarray(pitch_rate, dtype=float)
    h = step
    if qdd is None:
        shifts = [(h * p.fd, h * qd_b, h * theta_d)]
    else:
        qdd_b = np.asarray(qdd, dtype=float)
        theta_dd = 0.0 if pitch_acceleration is None else np.asarray(pitch_acceleration, float)
        shifts = [(sign * h * p.fd + 0.5 * h * h * f_acc, sign * h * qd_b + 0.5 * h * h * qdd_b,
                   sign * h * theta_d + 0.5 * h * h * theta_dd) for sign in (1.0, -1.0)]
    kernel = kernels.compiled("axial_motion_points", kernels.count(batch) * p.f.shape[-2])
    if kernel is not None:
        q, steps, p = _axial_motion_compiled(kernel, model, batch, p, q, qd_b, factor, tol,
                                             max_iterations, shifts)
    else:
        q = _solve_axial_rows(model, batch, p, q, qd, factor, tol, max_iterations)

        def chord_step(f_shift: NDArray, q_shift: NDArray, pitch_shift: NDArray) -> NDArray:
            geometry = p.geometry.copy()
            geometry[..., 1] += np.broadcast_to(pitch_shift, batch)[..., None]
            trial = dataclasses.replace(p, f=p.f + f_shift, geometry=geometry)
            res = _axial_rows(model, trial, q + q_shift, qd)
            return lu_solve(factor, -res.reshape(-1, n_ax).T).T.reshape(res.shape)

        steps = [chord_step(*shift) for shift in shifts]
    qd = np.array(np.broadcast_to(qd_b, q.shape))
    if qdd is None:
        du = steps[0]
        qd[..., ax] += du / step
        if not with_inputs:
            return q, qd, None
        f_shape = (*batch, p.f.shape[-2], len(AXIAL_FIELDS))
        p.fd[..., : len(AXIAL_FIELDS)] += ((du / step) @ model._axial_field_map).reshape(f_shape)
        return q, qd, None, p
    plus, minus = steps
    qdd = np.array(np.broadcast_to(qdd_b, q.shape))
    qd[..., ax] += (plus - minus) / (2 * h)
    qdd[..., ax] += (plus + minus) / h**2
    return q, qd, qdd


def axial_inverse(factor: tuple) -> NDArray:
    """K_aa^-1 of LU factors (kept with the factors, see :func:`_kept`)."""
    lu = factor[0]
    return _kept("inverse", (lu,), lambda: lu_solve(factor, np.eye(lu.shape[0])))


def _axial_motion_compiled(kernel, model: BladeModel, batch: tuple[int, ...], p: _PointInputs,
                           q: NDArray, qd: NDArray, factor: tuple, tol: float,
                           max_iterations: int, shifts: list):
    """(q, chord steps, point inputs) of :func:`axial_motion` from the compiled
    instant-by-instant loop (``kernels``' ``axial_motion_points``): the point inputs with
    the u and u' fields of the solution, as on the NumPy path."""
    ax = model.axial_dofs
    n_ax = len(ax)
    nq, npt, nf = kernels.count(batch), p.f.shape[-2], p.f.shape[-1]
    q = np.array(np.broadcast_to(np.asarray(q, dtype=float), (*batch, model.n_dof)))
    flat_q = q.reshape(nq, model.n_dof)
    scale = max(1.0, float(np.abs(flat_q[:, ax]).max())) if q.size else 1.0
    if not p.f.flags.c_contiguous:
        p = dataclasses.replace(p, f=np.ascontiguousarray(p.f))
    f = p.f.reshape(nq * npt, nf)  # a view: the loop writes the solution's fields into p.f
    rows = kernels.contiguous

    shift_f = np.stack([rows(s[0], p.f.shape).reshape(nq * npt, nf) for s in shifts])
    shift_q = np.stack([rows(s[1], q.shape).reshape(nq, -1)[:, ax] for s in shifts])
    shift_pitch = np.stack([rows(s[2], batch).reshape(nq) for s in shifts])
    springs = model.root_springs
    damping = model.damping_matrix
    cd = (np.zeros((nq, n_ax)) if damping is None
          else np.ascontiguousarray(rows(qd, q.shape).reshape(nq, -1) @ damping[ax].T))
    qax = np.ascontiguousarray(flat_q[:, ax])
    steps = np.zeros((len(shifts), nq, n_ax))
    status = np.zeros(nq, dtype=np.int64)
    kernel(f, rows(p.fd, p.fd.shape).reshape(-1, nf), rows(p.fdd, p.fdd.shape).reshape(-1, nf),
           rows(p.stiffness, p.stiffness.shape), rows(p.mass, p.mass.shape),
           rows(p.geometry, (*batch, *p.geometry.shape[-2:])).reshape(nq * npt, -1),
           shift_f, shift_q, shift_pitch, model._axial_integration, model._axial_field_map,
           axial_inverse(factor), cd,
           np.zeros(n_ax) if springs is None else np.ascontiguousarray(springs[ax]),
           qax, tol * scale, max_iterations, steps, status)
    if status.any():
        raise SolutionError("axial equilibrium of the blade did not converge")
    flat_q[:, ax] = qax
    return q, [steps[k].reshape(*batch, n_ax) for k in range(len(shifts))], p


def _solve_axial_rows(model: BladeModel, batch: tuple[int, ...], p: _PointInputs, q: NDArray,
                      qd: NDArray | None, factor: tuple, tol: float,
                      max_iterations: int) -> NDArray:
    """The chord iteration of :func:`axial_equilibrium` on the point inputs ``p`` (of q);
    on return the u and u' fields of ``p`` are those of the solution."""
    q = np.array(np.broadcast_to(np.asarray(q, dtype=float), (*batch, model.n_dof)))
    ax = model.axial_dofs
    n_ax = len(ax)
    amap = model._axial_field_map
    f_shape = (*batch, p.f.shape[-2], len(AXIAL_FIELDS))
    scale = max(1.0, float(np.abs(q[..., ax]).max())) if q.size else 1.0
    for _ in range(max_iterations):
        res = _axial_rows(model, p, q, qd)
        du = lu_solve(factor, -res.reshape(-1, n_ax).T).T.reshape(res.shape)
        q[..., ax] += du
        p.f[..., : len(AXIAL_FIELDS)] = (q[..., ax] @ amap).reshape(f_shape)
        if not du.size or np.abs(du).max() <= tol * scale:
            return q
    raise SolutionError("axial equilibrium of the blade did not converge")


def generalized_load(model: BladeModel, field_loads: NDArray) -> NDArray:
    """Generalized load vector Q of distributed loads (the seed paper's Eq. 7).

    Parameters
    ----------
    model : BladeModel
    field_loads : ndarray (..., n_elements, n_gauss, 14)
        Virtual-work coefficients at the Gauss points: the load density conjugate to each
        field quantity of ``derive.FIELDS`` (``dW = sum_k L_k df_k`` per unit span). A
        lead-lag force per span L_v (by m0 Omega_ref^2 R) enters both the ``vb`` and
        ``vs`` slots, a flap force both ``wb`` and ``ws``, a pitching moment (by
        m0 Omega_ref^2 R^2) the ``phi`` slot.

    Returns
    -------
    ndarray (..., n_dof)
    """
    fl = np.asarray(field_loads, dtype=float)
    return fl.reshape((*fl.shape[:-3], -1)) @ model._integration_map


def field_index(name: str) -> int:
    """Index of a field quantity (``derive.FIELDS``) in field vectors."""
    return _F[name]
