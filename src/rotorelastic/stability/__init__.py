"""Stability stage: linearization about the periodic response, Floquet and
constant-coefficient eigenanalysis, fixed-frame subsystems in multiblade coordinates.

Public API::

    analyse(rotor, trim, models, method) -> TrimmedStability   # the one stability verb
        (.result: StabilityResult with labels, damping, frequency, least_damped, unstable;
         .to_xarray())
    stability(system, method, reference) -> StabilityResult      # of a linear system
    StabilityMethod (floquet, constant)
    # why a mode is damped as it is
    damping_contributions(rotor, equilibrium, mode) -> DampingContributions (.to_xarray())
    point_sensitivity(rotor, point, parameters) -> Sensitivity (.to_xarray())
    retrimmed_sensitivity(rotor, point, parameters) -> Sensitivity
    standard_parameters(rotor): K[i,j], k_h, k_v, lock_number, precone, pretwist, c_d0, ...
    # the N blades coupled with fixed-frame subsystems, in multiblade coordinates
    FixedFrameSubsystem (protocol), InflowSubsystem, FixedFrameCoupling
    multiblade_system(rotor, blade_system, couplings), multiblade_stability(system)
"""

from rotorelastic.stability.analysis import StabilityMethod, StabilityResult, stability
from rotorelastic.stability.contributions import DampingContributions, damping_contributions
from rotorelastic.stability.fixed_frame import (
    FixedFrameCoupling,
    FixedFrameSubsystem,
    InflowSubsystem,
)
from rotorelastic.stability.linearize import PeriodicLinearSystem
from rotorelastic.stability.multiblade import (
    MultibladeResult,
    MultibladeSystem,
    multiblade_stability,
    multiblade_system,
)
from rotorelastic.stability.point import TrimmedStability, analyse
from rotorelastic.stability.sensitivity import (
    Sensitivity,
    point_sensitivity,
    retrimmed_sensitivity,
    standard_parameters,
)

__all__ = [
    "DampingContributions",
    "FixedFrameCoupling",
    "FixedFrameSubsystem",
    "InflowSubsystem",
    "MultibladeResult",
    "MultibladeSystem",
    "PeriodicLinearSystem",
    "Sensitivity",
    "StabilityMethod",
    "StabilityResult",
    "TrimmedStability",
    "analyse",
    "damping_contributions",
    "multiblade_stability",
    "multiblade_system",
    "point_sensitivity",
    "retrimmed_sensitivity",
    "stability",
    "standard_parameters",
]
