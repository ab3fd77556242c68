"""Response stage: the periodic blade response by time finite elements.

Public API::

    blade_response(rotor, controls, flight, mesh) -> BladeResponse
    periodic_response(...) -> PeriodicSolution; TimeMesh(elements, order)
"""

from rotorelastic.response.blade import BladeResponse, blade_response
from rotorelastic.response.timefe import PeriodicSolution, TimeMesh, periodic_response

__all__ = ["BladeResponse", "PeriodicSolution", "TimeMesh", "blade_response",
           "periodic_response"]
