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
"""

from rotorelastic.stability.analysis import (
    StabilityMethod,
    StabilityResult,
    constant_coefficient_stability,
    floquet_stability,
    stability,
)
from rotorelastic.stability.linearize import PeriodicLinearSystem, select_modes
from rotorelastic.stability.trimmed import TrimmedStability, trimmed_stability

__all__ = [
    "PeriodicLinearSystem",
    "StabilityMethod",
    "StabilityResult",
    "TrimmedStability",
    "constant_coefficient_stability",
    "floquet_stability",
    "select_modes",
    "stability",
    "trimmed_stability",
]
