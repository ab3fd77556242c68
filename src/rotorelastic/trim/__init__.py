"""Trim: vehicle and wind-tunnel equilibrium with the elastic blade response.

Public API::

    trim(rotor, FlightCondition(mu, ct_sigma),
         PropulsiveTrim(vehicle) | WindTunnelTrim(shaft_tilt, ...) | DragBalanceTrim(f),
         Models(...), TrimSettings(...)) -> TrimSolution
    Vehicle(...), vehicle_balance(...), tail_rotor(...)
    trim_dataset(solution) -> xarray.Dataset

The one trim: every model choice (``rotorelastic.models.Models``: Leishman–Beddoes loads,
the steady Peters–He inflow) and the hover rule are inside it.
"""

from rotorelastic.models import FlightCondition, Models, TrimKind
from rotorelastic.trim.api import (
    DragBalanceTrim,
    PropulsiveTrim,
    TrimTarget,
    WindTunnelTrim,
    drag_shaft_tilt,
    trim,
)
from rotorelastic.trim.results import trim_dataset
from rotorelastic.trim.solver import (
    MAX_ADVANCE_RATIO,
    OuterIteration,
    TrimError,
    TrimFailure,
    TrimSettings,
    TrimSolution,
)
from rotorelastic.trim.vehicle import (
    TailRotorState,
    Vehicle,
    VehicleLoads,
    body_axes,
    tail_rotor,
    vehicle_balance,
)

__all__ = [
    "MAX_ADVANCE_RATIO",
    "DragBalanceTrim",
    "FlightCondition",
    "Models",
    "OuterIteration",
    "PropulsiveTrim",
    "TailRotorState",
    "TrimError",
    "TrimFailure",
    "TrimKind",
    "TrimSettings",
    "TrimSolution",
    "TrimTarget",
    "Vehicle",
    "VehicleLoads",
    "WindTunnelTrim",
    "body_axes",
    "drag_shaft_tilt",
    "tail_rotor",
    "trim",
    "trim_dataset",
    "vehicle_balance",
]
