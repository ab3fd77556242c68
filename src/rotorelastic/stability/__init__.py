"""Stability stage: linearization about the periodic response, Floquet and
constant-coefficient eigenanalysis, the trimmed stability point.

Public API::

    trimmed_stability(rotor, vehicle, ct_sigma, mu, method) -> TrimmedStability
    stability(system, method, reference) -> StabilityResult
    linearize.linearize(rotor, controls, flight, response) -> PeriodicLinearSystem
    (the submodule keeps its name; the function is not re-exported here)
    floquet_stability(system), constant_coefficient_stability(system)
    StabilityMethod (floquet, constant), StabilityResult (labels, damping, frequency,
    least_damped, unstable)
    # why a mode is damped as it is
    damping_contributions(rotor, equilibrium, mode) -> DampingContributions (.to_xarray())
    point_sensitivity(rotor, trimmed_point, parameters) -> Sensitivity (.to_xarray())
    standard_parameters(rotor): K[i,j], k_h, k_v, lock_number, precone, pretwist, c_d0, ...
    # the N blades coupled through dynamic inflow, in multiblade coordinates
    dynamic_inflow_stability(rotor, equilibrium, InflowModel, method, aero=None)
        -> DynamicInflowStability (.result: MultibladeResult, labels "lag 1 regressive", ...)
    multiblade_system(rotor, blade_system, channels, coupling), multiblade_stability(system)
"""

from rotorelastic.stability.analysis import (
    StabilityMethod,
    StabilityResult,
    constant_coefficient_stability,
    floquet_stability,
    stability,
)
from rotorelastic.stability.contributions import DampingContributions, damping_contributions
from rotorelastic.stability.linearize import PeriodicLinearSystem, select_modes
from rotorelastic.stability.multiblade import (
    DynamicInflowStability,
    MultibladeResult,
    MultibladeSystem,
    dynamic_inflow_stability,
    multiblade_stability,
    multiblade_system,
)
from rotorelastic.stability.sensitivity import (
    Sensitivity,
    point_sensitivity,
    retrimmed_sensitivity,
    standard_parameters,
)
from rotorelastic.stability.trimmed import TrimmedStability, trimmed_stability

__all__ = [
    "DampingContributions",
    "DynamicInflowStability",
    "MultibladeResult",
    "MultibladeSystem",
    "PeriodicLinearSystem",
    "Sensitivity",
    "StabilityMethod",
    "StabilityResult",
    "TrimmedStability",
    "constant_coefficient_stability",
    "damping_contributions",
    "dynamic_inflow_stability",
    "floquet_stability",
    "multiblade_stability",
    "multiblade_system",
    "point_sensitivity",
    "retrimmed_sensitivity",
    "select_modes",
    "stability",
    "standard_parameters",
    "trimmed_stability",
]
