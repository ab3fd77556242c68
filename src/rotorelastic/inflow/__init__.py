"""Rotor inflow: Glauert momentum theory, Drees linear distribution, Pitt–Peters states.

Public API::

    momentum_inflow(C_T, mu, shaft_tilt) -> MomentumInflow
    UniformMomentum().distribution(...), Drees().distribution(...) -> LinearInflow
    PittPetersSteady().distribution(C_T, mu, alpha_s, C_L, C_M) -> PittPetersInflow
    SteadyInflow.DREES | UNIFORM | PITT_PETERS (.model()); InducedInflow (protocol)
    drees_coefficients(mu, lambda) -> (k_x, k_y, chi)
    # dynamic inflow (states (lambda_0, lambda_1s, lambda_1c) or Peters-He's)
    pitt_peters_steady(C_T, C_L, C_M, mu, shaft_tilt) -> PittPetersInflow
    linear_inflow_dynamics(InflowModel.PITT_PETERS | PETERS_HE, mass_flow(..)) -> InflowDynamics
    PerturbationInflow.NONE | PITT_PETERS | PETERS_HE (.model()): the stability's choice
    # tip loss
    prandtl_tip_loss(r, inflow_angle, blades), hover_bemt_inflow(..) -> BemtInflow
"""

from rotorelastic.inflow.drees import (
    Drees,
    InducedInflow,
    LinearInflow,
    PittPetersSteady,
    SteadyInflow,
    UniformMomentum,
    drees_coefficients,
)
from rotorelastic.inflow.dynamic import (
    InflowDynamics,
    InflowModel,
    MassFlow,
    PerturbationInflow,
    PetersHeInflow,
    PittPetersInflow,
    linear_inflow_dynamics,
    mass_flow,
    peters_he_states,
    pitt_peters_steady,
)
from rotorelastic.inflow.momentum import MomentumInflow, momentum_inflow
from rotorelastic.inflow.tiploss import BemtInflow, hover_bemt_inflow, prandtl_tip_loss

__all__ = [
    "BemtInflow",
    "Drees",
    "InducedInflow",
    "InflowDynamics",
    "InflowModel",
    "LinearInflow",
    "MassFlow",
    "MomentumInflow",
    "PerturbationInflow",
    "PetersHeInflow",
    "PittPetersInflow",
    "PittPetersSteady",
    "SteadyInflow",
    "UniformMomentum",
    "drees_coefficients",
    "hover_bemt_inflow",
    "linear_inflow_dynamics",
    "mass_flow",
    "momentum_inflow",
    "peters_he_states",
    "pitt_peters_steady",
    "prandtl_tip_loss",
]
