"""Blade-section aerodynamics: airfoils, kinematics, quasi-steady and unsteady loads.

Public API::

    # airfoil data
    AnalyticAirfoil, naca0012(), thin_airfoil(), C81Airfoil, parse_c81(text), format_c81(..)
    parse_aerodyn_polar(text) -> C81Airfoil (an OpenFAST AirfoilInfo polar)
    StationAirfoils(radii, airfoils, constant) -> .at(points, reference): SpanwiseAirfoil
    # section kinematics
    SectionState, rigid_blade_state(..), section_kinematics(state, mu, lambda_i, ...)
    # load models (choices are objects)
    QuasiSteady(airfoil=...), LeishmanBeddoes(constants=..., airfoil=...)
    SectionGeometry, SectionLoads, virtual_work_loads(loads, precone)
    # unsteady theory
    IndicialConstants, LEISHMAN_BEDDOES, JONES_WAGNER, IndicialSet
    attached_flow_state_space(M, V, c, ...) -> A, B, C, D
    attached_flow_recursive(alpha, q, dt, M, V, c, ...)
    theodorsen_function(k)
    # separated flow and dynamic stall (2-D section, prescribed motion)
    dynamic_stall_response(alpha, dt, M, V, c, airfoil) -> DynamicStallResponse
    static_separation(airfoil, M) -> StaticSeparation, StallConstants
"""

from rotorelastic.aero.airfoil import (
    AnalyticAirfoil,
    C81Airfoil,
    CoefficientTable,
    Compressibility,
    SpanwiseAirfoil,
    StationAirfoils,
    format_c81,
    is_aerodyn_polar,
    naca0012,
    parse_aerodyn_polar,
    parse_c81,
    tabulate,
    thin_airfoil,
)
from rotorelastic.aero.dynamic_stall import (
    DynamicStallResponse,
    StallConstants,
    StaticSeparation,
    dynamic_stall_response,
    static_separation,
)
from rotorelastic.aero.indicial import (
    JONES_WAGNER,
    LEISHMAN_BEDDOES,
    IndicialConstants,
    IndicialSet,
    attached_flow_channels,
    time_constant_factors,
)
from rotorelastic.aero.kinematics import (
    SectionKinematics,
    SectionState,
    rigid_blade_state,
    section_kinematics,
)
from rotorelastic.aero.leishman_beddoes import (
    AttachedFlowStateSpace,
    RecursiveResponse,
    attached_flow_recursive,
    attached_flow_state_space,
)
from rotorelastic.aero.loads import (
    LeishmanBeddoes,
    QuasiSteady,
    SectionGeometry,
    SectionLoadModel,
    SectionLoads,
    virtual_work_loads,
)
from rotorelastic.aero.theodorsen import theodorsen_function

__all__ = [
    "JONES_WAGNER",
    "LEISHMAN_BEDDOES",
    "AnalyticAirfoil",
    "AttachedFlowStateSpace",
    "C81Airfoil",
    "CoefficientTable",
    "Compressibility",
    "DynamicStallResponse",
    "IndicialConstants",
    "IndicialSet",
    "LeishmanBeddoes",
    "QuasiSteady",
    "RecursiveResponse",
    "SectionGeometry",
    "SectionKinematics",
    "SectionLoadModel",
    "SectionLoads",
    "SectionState",
    "SpanwiseAirfoil",
    "StallConstants",
    "StaticSeparation",
    "StationAirfoils",
    "attached_flow_channels",
    "attached_flow_recursive",
    "attached_flow_state_space",
    "dynamic_stall_response",
    "format_c81",
    "is_aerodyn_polar",
    "naca0012",
    "parse_aerodyn_polar",
    "parse_c81",
    "rigid_blade_state",
    "section_kinematics",
    "static_separation",
    "tabulate",
    "theodorsen_function",
    "thin_airfoil",
    "time_constant_factors",
    "virtual_work_loads",
]
