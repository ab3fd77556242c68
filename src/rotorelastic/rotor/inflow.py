"""How a dynamic-inflow model's states reach a blade, and how the blade's lift reaches them.

A finite-state inflow model (``rotorelastic.inflow.dynamic``) describes the induced inflow
over the disk by states x_s, each a radial shape times a harmonic of the azimuth,

    lambda_i(r, psi) = sum_s f_s(r) h_s(m_s psi),   h = cos or sin,

and is driven by loads that project the blades' lift on the same kind of functions,

    q_l = c_l sum_b int F_b(r) f_l(r) h_l(m_l psi_b) dr,

where F_b is the aerodynamic force per unit span of blade b normal to the disk (the
hub-rotating Z component, positive up) and c_l a model constant. :class:`InflowCoupling`
holds this description for Pitt–Peters (shapes 1 and r: lambda_0, lambda_1s r sin psi,
lambda_1c r cos psi; loads C_T, C_L, C_M) and for Peters–He (the shapes phi_j^r and the
generalized loads tau_j^r).

:func:`inflow_linearization` linearizes one blade about its periodic equilibrium in the
directions the coupling needs: the modal force's derivative with respect to an inflow of
each radial shape (at fixed blade motion), and the derivatives of the load integrals
int F f_k dr with respect to the modal coordinates, their rates and the inflow shapes.
The blade's own stiffness and damping tangents come from ``rotor.jacobian``; the
directions of the modal perturbations are its physical ones (the axial DOF follow
through their linearized condensation), and the aerodynamic loads are differenced forward
in each direction, in the same evaluation as the blade's own aerodynamic tangents.

Units: loads F by m0 Omega^2 R (per unit span), radius by R, inflow by Omega R; the
coupling's constants include the rotor's nondimensional air density, so that q is in the
model's own coefficients (C_T = T / (rho pi R^2 (Omega R)^2), ...).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from rotorelastic.aero import SectionLoads
from rotorelastic.errors import InputError
from rotorelastic.inflow.drees import InducedInflow
from rotorelastic.inflow.dynamic import (
    InflowDynamics,
    InflowModel,
    MassFlow,
    linear_inflow_dynamics,
    mass_flow,
    peters_he_shape,
    peters_he_states,
)
from rotorelastic.rotor.jacobian import (
    directional_aero_loads,
    modal_aero_derivative,
    modal_directions,
    structural_tangents,
)
from rotorelastic.rotor.model import Controls, Flight, RotorModel

FloatArray = NDArray[np.float64]
Shape = Callable[[NDArray], NDArray]


def _uniform(r: NDArray) -> NDArray:
    return np.ones_like(r)


def _linear(r: NDArray) -> NDArray:
    return np.asarray(r, dtype=float)


@dataclass(frozen=True)
class InflowCoupling:
    """A dynamic-inflow model's states and loads as functions over the disk.

    Attributes
    ----------
    dynamics : InflowDynamics
        M x' + L^-1 x = G q about the steady state.
    shapes : tuple of callables
        The distinct radial functions f_k(r) (r by R).
    state_shape, state_harmonic : tuple of int
        For each state: index into ``shapes`` and harmonic m_s.
    state_sine : tuple of bool
        For each state: sin(m psi) (True) or cos(m psi).
    load_shape, load_harmonic, load_sine : tuple
        The same for each load.
    load_scale : ndarray
        c_l of each load, including 1 / rho (rho the rotor's nondimensional air density,
        rho R^2 / m0), so that loads from forces by m0 Omega^2 R come out in the model's
        coefficients.
    """

    dynamics: InflowDynamics
    shapes: tuple[Shape, ...]
    state_shape: tuple[int, ...]
    state_harmonic: tuple[int, ...]
    state_sine: tuple[bool, ...]
    load_shape: tuple[int, ...]
    load_harmonic: tuple[int, ...]
    load_sine: tuple[bool, ...]
    load_scale: FloatArray

    @property
    def n_states(self) -> int:
        return len(self.state_shape)

    def state_weights(self, psi: ArrayLike) -> FloatArray:
        """S (..., n_shapes, n_states): the inflow of state s at azimuth psi is
        f_k(r) S[k, s]."""
        return self._weights(psi, self.state_shape, self.state_harmonic, self.state_sine,
                             np.ones(self.n_states))

    def load_weights(self, psi: ArrayLike) -> FloatArray:
        """W (..., n_loads, n_shapes): a blade at psi adds W @ (int F f_k dr) to q."""
        w = self._weights(psi, self.load_shape, self.load_harmonic, self.load_sine,
                          self.load_scale)
        return np.swapaxes(w, -1, -2)

    def _weights(self, psi, shape, harmonic, sine, scale) -> FloatArray:
        p = np.asarray(psi, dtype=float)[..., None]
        m = np.array(harmonic, dtype=float)
        trig = np.where(np.array(sine), np.sin(m * p), np.cos(m * p)) * scale
        out = np.zeros((*p.shape[:-1], len(self.shapes), len(shape)))
        out[..., np.array(shape), np.arange(len(shape))] = trig
        return out


def inflow_coupling(
    rotor: RotorModel,
    model: InflowModel,
    flow: MassFlow,
    harmonics: int = 1,
    max_radial: int | None = None,
) -> InflowCoupling:
    """The coupling description of a model about a steady state of mass flow ``flow``.

    Pitt–Peters: states (lambda_0, lambda_1s, lambda_1c) on the shapes (1, r, r); loads
    C_T = sum_b int F / (rho pi), C_L = -sum_b int F r sin psi_b / (rho pi),
    C_M = -sum_b int F r cos psi_b / (rho pi) (``inflow.dynamic``'s signs). Peters–He:
    the states alpha_j^r, beta_j^r on phi_j^r, loads tau_j^r = (1/pi) sum_b int F phi_j^r
    (cos, sin)(r psi_b) dr / rho (1/(2 pi) for r = 0), ``harmonics`` and ``max_radial``
    as ``inflow.dynamic.peters_he_states``.
    """
    dynamics = linear_inflow_dynamics(model, flow, harmonics, max_radial)
    rho = float(rotor.air_density)
    if model is InflowModel.PITT_PETERS:
        return InflowCoupling(
            dynamics, (_uniform, _linear),
            state_shape=(0, 1, 1), state_harmonic=(0, 1, 1), state_sine=(False, True, False),
            load_shape=(0, 1, 1), load_harmonic=(0, 1, 1), load_sine=(False, True, False),
            load_scale=np.array([1.0, -1.0, -1.0]) / (math.pi * rho),
        )
    states = peters_he_states(harmonics, max_radial)
    index = {pair: k for k, pair in enumerate(states.cosine)}
    shapes = tuple(_peters_he_shape(m, j) for m, j in states.cosine)
    pairs = [(p, False) for p in states.cosine] + [(p, True) for p in states.sine]
    shape = tuple(index[p] for p, _ in pairs)
    harmonic = tuple(p[0] for p, _ in pairs)
    sine = tuple(s for _, s in pairs)
    scale = np.array([(0.5 if p[0] == 0 else 1.0) / (math.pi * rho) for p, _ in pairs])
    return InflowCoupling(dynamics, shapes, shape, harmonic, sine, shape, harmonic, sine,
                          scale)


def _peters_he_shape(m: int, j: int) -> Shape:
    def f(r: NDArray) -> NDArray:
        return peters_he_shape(m, j, r)

    return f


def steady_mass_flow(flight: Flight) -> MassFlow:
    """The mass flow of the flight's steady inflow (V_T, V and the wake skew)."""
    inflow = flight.inflow
    if inflow is None:
        raise InputError("flight.inflow", None,
                         "a steady inflow (Drees, uniform or Pitt–Peters) for dynamic inflow")
    return mass_flow(flight.advance_ratio, float(inflow.freestream + inflow.induced),
                     float(inflow.induced))


@dataclass(frozen=True)
class ShiftedInflow:
    """A steady inflow plus a given induced inflow at each evaluated point: ``shift``
    broadcasts against the (instants, elements, Gauss points) the rotor evaluates."""

    base: InducedInflow | None
    shift: FloatArray

    @property
    def freestream(self) -> float:
        return 0.0 if self.base is None else float(self.base.freestream)

    @property
    def induced(self) -> float:
        return 0.0 if self.base is None else float(self.base.induced)

    @property
    def k_x(self) -> float:
        return 0.0 if self.base is None else float(self.base.k_x)

    @property
    def k_y(self) -> float:
        return 0.0 if self.base is None else float(self.base.k_y)

    def induced_at(self, r: ArrayLike, psi: ArrayLike) -> FloatArray:
        base = (np.zeros(np.broadcast_shapes(np.shape(r), np.shape(psi))) if self.base is None
                else self.base.induced_at(r, psi))
        return np.asarray(base + self.shift, dtype=float)


def shape_values(rotor: RotorModel, shapes: tuple[Shape, ...]) -> FloatArray:
    """The radial shapes at the rotor's Gauss points, (n_shapes, n_elements, n_gauss)."""
    r = rotor.stations
    return np.stack([np.broadcast_to(s(r), r.shape) for s in shapes])


def normal_force(rotor: RotorModel, section: SectionLoads) -> FloatArray:
    """F dr at the Gauss points (..., n_elements, n_gauss): the aerodynamic force normal to
    the disk (hub-rotating Z, positive up) times the quadrature weight, zero in the root
    cut-out; summed with a shape it is the load integral int F f dr."""
    weight = rotor.aero_weight
    assert weight is not None  # set in RotorModel.__post_init__
    return section.force_rotating[..., 2] * weight * rotor.beam.weights


@dataclass(frozen=True)
class InflowChannels:
    """One blade's linear couplings to an inflow, at sampled azimuths (per rev units).

    With a_k the amplitude of an induced inflow of shape f_k(r) and L_k = int F f_k dr
    the blade's load integrals, the perturbation equations are

        Mbar dr'' + C dr' + K dr + forcing @ da = 0,
        dL = loads_r @ dr + loads_rd @ dr' + loads_inflow @ da.

    Attributes
    ----------
    psi : ndarray (ns,)
    forcing : ndarray (ns, n, n_shapes)
        d g / d a_k (g the modal force of ``rotor.modal_force``).
    loads_r, loads_rd : ndarray (ns, n_shapes, n)
    loads_inflow : ndarray (ns, n_shapes, n_shapes)
    state_forcing : ndarray (ns, n_a, n_shapes), optional
        With aerodynamic states x (x' = ... - p x): d x' / d a_k at fixed x.
    loads_states : ndarray (ns, n_shapes, n_a), optional
        d L_k / d x.
    """

    psi: FloatArray
    forcing: FloatArray
    loads_r: FloatArray
    loads_rd: FloatArray
    loads_inflow: FloatArray
    state_forcing: FloatArray | None = None
    loads_states: FloatArray | None = None


def inflow_linearization(
    rotor: RotorModel,
    controls: Controls,
    flight: Flight,
    psi: ArrayLike,
    r: ArrayLike,
    rd: ArrayLike,
    shapes: tuple[Shape, ...],
    step: float = 1e-7,
) -> tuple[FloatArray, FloatArray, InflowChannels]:
    """The blade's tangents (dg/dr, dg/dr') and its inflow channels, in one evaluation.

    ``r`` and ``rd`` (ns, n) are the equilibrium's modal coordinates and rates at ``psi``.
    The tangents are ``rotor.jacobian.tangent_jacobian``'s (the same directions, step and
    forward differences of the aerodynamic loads); the channels add the inflow shapes as
    further directions (at fixed blade motion, the inflow raised by ``step`` f_k(r)), and
    the load integrals int F f_k dr are differenced in all of them.
    """
    azimuth = np.atleast_1d(np.asarray(psi, dtype=float))
    coords = np.atleast_2d(np.asarray(r, dtype=float))
    rates = np.atleast_2d(np.asarray(rd, dtype=float))
    *_, state, k_s, c_s, g_q, e_d, w_q = structural_tangents(rotor, controls, azimuth,
                                                             coords, rates)
    nq, n = coords.shape
    nf = len(shapes)
    radius = rotor.stations
    f = shape_values(rotor, shapes)
    dq, dqd = modal_directions(g_q, e_d, w_q)
    nd = dq.shape[-1]
    dq = np.concatenate([dq, np.zeros((nq, nf, nd))], axis=1)
    dqd = np.concatenate([dqd, np.zeros((nq, nf, nd))], axis=1)
    n_dir = 2 * n + nf
    shift = np.zeros((nq, 1 + n_dir, *radius.shape))
    shift[:, 1 + 2 * n:] = step * f[None]
    # the batch is (base instants, then instant-major directions): order the shifts alike
    shift = np.concatenate([shift[:, 0], shift[:, 1:].reshape(nq * n_dir, *radius.shape)])
    batch_flight = dataclasses.replace(flight, inflow=ShiftedInflow(flight.inflow, shift))
    loads = directional_aero_loads(rotor, controls, flight, state, dq, dqd, step,
                                   flight_of_batch=batch_flight)
    d_modal = modal_aero_derivative(rotor, loads, nq, n_dir, step)
    integrals = np.einsum("peg,keg->pk", normal_force(rotor, loads.section), f)
    d_int = (integrals[nq:].reshape(nq, n_dir, nf) - integrals[:nq, None, :]) / step
    # g = internal - aerodynamic modal load
    k = k_s - np.transpose(d_modal[:, :n], (0, 2, 1))
    c = c_s - np.transpose(d_modal[:, n:2 * n], (0, 2, 1))
    channels = InflowChannels(
        azimuth,
        forcing=-np.transpose(d_modal[:, 2 * n:], (0, 2, 1)),
        loads_r=np.transpose(d_int[:, :n], (0, 2, 1)),
        loads_rd=np.transpose(d_int[:, n:2 * n], (0, 2, 1)),
        loads_inflow=np.transpose(d_int[:, 2 * n:], (0, 2, 1)),
    )
    return k, c, channels


__all__ = [
    "InflowChannels",
    "InflowCoupling",
    "ShiftedInflow",
    "inflow_coupling",
    "inflow_linearization",
    "normal_force",
    "shape_values",
    "steady_mass_flow",
]
