"""Beam stage: the 23-DOF rotating composite beam element, assembly and root conditions.

Energy densities are derived symbolically in :mod:`rotorelastic.beam.derive` and their
derivatives generated into :mod:`rotorelastic.beam._generated`; see docs/architecture.md.
"""

from rotorelastic.beam.model import (
    BeamSystem,
    Blade,
    BladeModel,
    Scales,
    assemble,
    discretize,
    generalized_load,
)
from rotorelastic.beam.spanwise import RootHinge

__all__ = [
    "BeamSystem",
    "Blade",
    "BladeModel",
    "RootHinge",
    "Scales",
    "assemble",
    "discretize",
    "generalized_load",
]
