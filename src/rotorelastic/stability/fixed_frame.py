"""Fixed-frame subsystems coupled to the N blades: one protocol, the inflow its first case.

A subsystem in the fixed frame (the rotor's dynamic inflow; later a fuselage on its
landing gear, a gimbal, a test stand) has states x of its own and meets the blades
twice: the blades' motion drives it (through the hub loads it takes from them, or the
load integrals of the inflow), and it drives the blades (through the hub motion it gives
them, or the inflow they see). Linearized about a periodic equilibrium, with y_b the
first-order state of blade b at its azimuth psi_b = psi + 2 pi b / N::

    y_b' = A(psi_b) y_b + F(psi_b) x + H(psi_b) x'
    x'   = D x + sum_b [ L(psi_b) y_b + E(psi_b) x + P(psi_b) y_b' + G(psi_b) x' ]

(H, P and G, the inertial blocks, are zero but for a subsystem that moves the hub: its
accelerations drive the blades and theirs load it, ``stability.body``).
:class:`FixedFrameCoupling` holds D (``dynamics``) and F, L, E, H, P, G sampled at the blade
system's azimuths (one blade's; blade b takes the samples shifted by b ns / N), and
``stability.multiblade.multiblade_system`` assembles any number of them with the blades
in multiblade coordinates. A :class:`FixedFrameSubsystem` is what builds its coupling
about an equilibrium; ``Models.fixed_frame`` lists them for the stability analysis, after
the perturbation inflow's :class:`InflowSubsystem`.

:class:`InflowSubsystem` (Pitt–Peters, Peters–He) is the coupling of ``rotor.inflow``:
F = -[0; Mbar^-1 F_a S] (F_a = dg/da the modal force per inflow shape, S the states'
shape weights), L = W [L_r, L_rd] (the derivatives of the blade's load integrals
int F_z f_k dr, weighted by the model's input matrix and the load weights), E = W L_a S,
D the model's state matrix (``inflow.dynamic``); with Leishman–Beddoes states the
inflow drives them through the section angle of attack as well.

References
----------
Hohenemser, K. H., Yin, S. K., J. American Helicopter Society 17(3), 1972 (multiblade
coordinates); Pitt, D. M., Peters, D. A., Vertica 5(1), 1981 (dynamic inflow in them).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any, Protocol, runtime_checkable

import numpy as np
from numpy.typing import NDArray

from rotorelastic.errors import InputError
from rotorelastic.inflow.dynamic import InflowModel
from rotorelastic.models import Models
from rotorelastic.response.equilibrium import Equilibrium
from rotorelastic.response.unsteady import UnsteadyEquilibrium, state_samples
from rotorelastic.rotor import BladeState, RotorModel
from rotorelastic.rotor.inflow import (
    InflowChannels,
    InflowCoupling,
    ShiftedInflow,
    inflow_coupling,
    inflow_linearization,
    normal_force,
    shape_values,
    steady_mass_flow,
)
from rotorelastic.rotor.jacobian import modal_directions, structural_tangents
from rotorelastic.rotor.unsteady import UnsteadyAero, evaluate_state
from rotorelastic.stability.linearize import PeriodicLinearSystem

FloatArray = NDArray[np.float64]

INFLOW_LABEL = "inflow"
"""Label of modes carried by the inflow states."""


@dataclass(frozen=True, eq=False)
class FixedFrameCoupling:
    """A fixed-frame subsystem linearized about one equilibrium (the module's equations).

    Attributes
    ----------
    states : tuple of str
        Names of its states x (nx).
    label : str
        Name of the modes its states hold (``"inflow"``: ``"inflow 1"``, ...).
    dynamics : ndarray (nx, nx)
        D.
    blade_forcing : ndarray (ns, m, nx)
        F at the blade system's azimuths (m the blade's first-order size).
    blade_loads : ndarray (ns, nx, m)
        L.
    feedback : ndarray (ns, nx, nx)
        E.
    blade_tangents : (ndarray (ns, n, n), ndarray (ns, n, n)) or None
        The blade's dg/dr, dg/dr' at the same azimuths where the subsystem's linearization
        formed them in the same evaluation (the inflow's, with quasi-steady loads: the
        tangents of ``rotor.jacobian.tangent_jacobian``); the analysis then builds the
        single-blade system from them instead of linearizing again.
    blade_inertia : ndarray (ns, m, nx) or None
        H (None: zero).
    load_inertia : ndarray (ns, nx, m) or None
        P (None: zero).
    feedback_inertia : ndarray (ns, nx, nx) or None
        G (None: zero).
    named_modes : bool
        Name the modes the subsystem holds by their dominant state (``"body roll"``)
        rather than by count (``"inflow 1"``).
    """

    states: tuple[str, ...]
    label: str
    dynamics: FloatArray
    blade_forcing: FloatArray
    blade_loads: FloatArray
    feedback: FloatArray
    blade_tangents: tuple[FloatArray, FloatArray] | None = None
    blade_inertia: FloatArray | None = None
    load_inertia: FloatArray | None = None
    feedback_inertia: FloatArray | None = None
    named_modes: bool = False

    @property
    def size(self) -> int:
        return len(self.states)


@dataclass(frozen=True, eq=False)
class BladeLayout:
    """What a subsystem couples to: the single-blade system's azimuths (one blade's, over
    a revolution) and its layout (first-order states ``size``: the ``n_modes`` modal
    coordinates, their rates, then any aerodynamic states)."""

    psi: FloatArray
    size: int
    n_modes: int

    @property
    def n_samples(self) -> int:
        return len(self.psi)


@runtime_checkable
class FixedFrameSubsystem(Protocol):
    """A fixed-frame subsystem: builds its coupling to the blades about an equilibrium.

    ``couple`` gets the rotor, the equilibrium (an ``UnsteadyEquilibrium`` where the
    blades carry Leishman–Beddoes states), the layout of the single-blade system it couples
    to (a :class:`BladeLayout` or the ``PeriodicLinearSystem`` itself), the
    ``UnsteadyAero`` option or None, and the scale of the aerodynamic states in the blade
    system.
    """

    def couple(self, rotor: RotorModel, equilibrium: Equilibrium | UnsteadyEquilibrium,
               blade: BladeLayout | PeriodicLinearSystem, aero: UnsteadyAero | None,
               state_scale: float) -> FixedFrameCoupling: ...


def unsteady_channels(
    rotor: RotorModel,
    aero: UnsteadyAero,
    equilibrium: UnsteadyEquilibrium,
    samples: int,
    shapes: tuple,
    step: float = 1e-7,
) -> InflowChannels:
    """The blade's inflow channels with the Leishman–Beddoes states, at ``samples``
    azimuths of the equilibrium's state grid.

    Forward differences (``step``) of the LB aerodynamic modal loads, of the state rates
    x' = E u - p x and of the load integrals (from the LB section loads) in the physical
    directions of the modal coordinates and rates (``rotor.jacobian.modal_directions``),
    in the aerodynamic states and in each inflow shape; separated-flow states, where the
    equilibrium has them, frozen as in ``stability.unsteady.linearize_unsteady``. A Gauss
    point's loads depend on its own station's states alone, so one direction moves a
    channel at every station and the load integrals' change is split by station: the
    differences of the per-state directions, in a third of the evaluations.
    """
    sel, psi, r, rd, x = state_samples(equilibrium, samples)
    nq, n = r.shape
    xshape = x.shape[1:]  # (elements, stations, channels)
    na, nc = int(np.prod(xshape)), xshape[-1]
    nf = len(shapes)
    radius = rotor.stations
    f = shape_values(rotor, shapes)
    s0, a0 = 1 + 2 * n, 1 + 2 * n + nc  # the first state and inflow directions
    n_dir = a0 + nf
    # physical directions of dr, dr' (the tangent linearization's: the axial DOF follow
    # their linearized condensation); the states and inflow directions move nothing
    *_, state, _, _, g_q, e_d, w_q = structural_tangents(rotor, equilibrium.controls, psi,
                                                         r, rd)
    dq, dqd = modal_directions(g_q, e_d, w_q)  # (nq, 2n, nd)
    nd = dq.shape[-1]
    qq = np.repeat(state.q[:, None], n_dir, axis=1)
    qqd = np.repeat(state.qd[:, None], n_dir, axis=1)
    qq[:, 1:1 + 2 * n] += step * dq
    qqd[:, 1:1 + 2 * n] += step * dqd
    xx = np.repeat(x[:, None], n_dir, axis=1)
    for j in range(nc):  # channel j at every station
        xx[:, s0 + j, ..., j] += step
    shift = np.zeros((nq, n_dir, *radius.shape))
    shift[:, a0:] = step * f[None]
    flight = dataclasses.replace(equilibrium.flight, inflow=ShiftedInflow(
        equilibrium.flight.inflow, shift.reshape(nq * n_dir, *radius.shape)))
    stall = None if equilibrium.stall is None else equilibrium.stall.take(
        np.repeat(sel, n_dir))
    batch = BladeState(np.repeat(psi, n_dir), qq.reshape(-1, nd), qqd.reshape(-1, nd),
                       np.zeros((nq * n_dir, nd)), np.repeat(state.pitch, n_dir))
    ev = evaluate_state(rotor, aero, equilibrium.controls, flight, batch,
                        xx.reshape(nq * n_dir, *xshape), structure=False, stall=stall)
    force = normal_force(rotor, ev.sections)
    integrals = np.einsum("peg,keg->pk", force, f).reshape(nq, n_dir, nf)
    residual = ev.residual.reshape(nq, n_dir, n)
    rate = ev.state_rate.reshape(nq, n_dir, na)

    def d(values, lo, hi):
        return np.transpose((values[:, lo:hi] - values[:, :1]) / step, (0, 2, 1))

    force = force.reshape(nq, n_dir, *force.shape[1:])
    owner = np.eye(xshape[1])[aero.station_map(force.shape[-1])]  # (n_gauss, stations)
    loads_states = np.einsum("pceg,keg,gs->pkesc", (force[:, s0:a0] - force[:, :1]) / step,
                             f, owner).reshape(nq, nf, na)
    return InflowChannels(
        psi,
        forcing=d(residual, a0, n_dir),
        loads_r=d(integrals, 1, 1 + n),
        loads_rd=d(integrals, 1 + n, 1 + 2 * n),
        loads_inflow=d(integrals, a0, n_dir),
        state_forcing=d(rate, a0, n_dir),
        loads_states=loads_states,
    )


def inflow_blocks(rotor: RotorModel, blade: BladeLayout | PeriodicLinearSystem,
                  channels: InflowChannels, coupling: InflowCoupling,
                  state_scale: float = 1.0,
                  tangents: tuple[FloatArray, FloatArray] | None = None) -> FixedFrameCoupling:
    """The :class:`FixedFrameCoupling` of an inflow model from the blade's inflow channels
    at ``blade.psi`` (``rotor.inflow``) and the model's description.

    ``state_scale``: s of the blade system's aerodynamic states (x_sys = s x), where it
    has them; their channels are then required.
    """
    ns, m, n = blade.n_samples, blade.size, blade.n_modes
    if m != 2 * n and (channels.state_forcing is None or channels.loads_states is None):
        raise InputError("channels", f"{m - 2 * n} aerodynamic states per blade",
                         "the inflow channels of the aerodynamic states (unsteady_channels)")
    dyn = coupling.dynamics
    nx = coupling.n_states
    s_w = coupling.state_weights(blade.psi)  # (ns, nf, nx)
    l_w = dyn.input_matrix @ coupling.load_weights(blade.psi)  # (ns, nx, nf)
    minv = np.linalg.inv(rotor.modal_mass)
    forcing = np.zeros((ns, m, nx))
    loads = np.zeros((ns, nx, m))
    forcing[:, n:2 * n] = -minv @ channels.forcing @ s_w
    loads[:, :, :n] = l_w @ channels.loads_r
    loads[:, :, n:2 * n] = l_w @ channels.loads_rd
    if m > 2 * n:
        assert channels.state_forcing is not None and channels.loads_states is not None
        forcing[:, 2 * n:] = state_scale * channels.state_forcing @ s_w
        loads[:, :, 2 * n:] = l_w @ channels.loads_states / state_scale
    return FixedFrameCoupling(tuple(dyn.states), INFLOW_LABEL,
                              np.array(dyn.state_matrix, dtype=float), forcing, loads,
                              l_w @ channels.loads_inflow @ s_w, tangents)


@dataclass(frozen=True)
class InflowSubsystem:
    """The rotor's dynamic inflow as a fixed-frame subsystem: Pitt–Peters (3 states) or
    Peters–He (``harmonics``, ``max_radial``), linearized about the equilibrium's steady
    inflow (its mass flow and wake skew, ``rotor.inflow.steady_mass_flow``), whichever
    steady model the trim used."""

    model: InflowModel = InflowModel.PITT_PETERS
    harmonics: int = 1
    max_radial: int | None = None

    def description(self, rotor: RotorModel,
                    equilibrium: Equilibrium | UnsteadyEquilibrium) -> InflowCoupling:
        """The inflow model about the equilibrium (``rotor.inflow.inflow_coupling``)."""
        return inflow_coupling(rotor, self.model, steady_mass_flow(equilibrium.flight),
                               self.harmonics, self.max_radial)

    def couple(self, rotor: RotorModel, equilibrium: Equilibrium | UnsteadyEquilibrium,
               blade: BladeLayout | PeriodicLinearSystem, aero: UnsteadyAero | None,
               state_scale: float) -> FixedFrameCoupling:
        coupling = self.description(rotor, equilibrium)
        tangents = None
        if aero is not None:
            if not isinstance(equilibrium, UnsteadyEquilibrium):
                raise InputError("equilibrium", type(equilibrium).__name__,
                                 "the UnsteadyEquilibrium of the Leishman–Beddoes loads")
            channels = unsteady_channels(rotor, aero, equilibrium, blade.n_samples,
                                         coupling.shapes)
        else:
            r, rd = equilibrium.response.evaluate(blade.psi)
            k, c, channels = inflow_linearization(rotor, equilibrium.controls,
                                                  equilibrium.flight, blade.psi, r, rd,
                                                  coupling.shapes)
            tangents = (k, c)
        return inflow_blocks(rotor, blade, channels, coupling, state_scale, tangents)


def subsystems(models: Models) -> tuple[Any, ...]:
    """The fixed-frame subsystems of the models: the perturbation inflow's (if any), then
    ``models.fixed_frame``."""
    model = models.dynamic_inflow.model()
    own = () if model is None else (InflowSubsystem(model, models.harmonics),)
    for k, sub in enumerate(models.fixed_frame):
        if not isinstance(sub, FixedFrameSubsystem):
            raise InputError(f"models.fixed_frame[{k}]", type(sub).__name__,
                             "an object with couple(rotor, equilibrium, blade, aero, "
                             "state_scale) (stability.fixed_frame.FixedFrameSubsystem)")
    return (*own, *models.fixed_frame)


__all__ = [
    "INFLOW_LABEL",
    "BladeLayout",
    "FixedFrameCoupling",
    "FixedFrameSubsystem",
    "InflowSubsystem",
    "inflow_blocks",
    "subsystems",
    "unsteady_channels",
]
