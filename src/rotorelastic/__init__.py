"""rotorelastic: aeroelastic analysis of composite hingeless helicopter rotors.

The package is laid out in the order the computation flows::

    config -> section -> beam -> modes -> rotor (aero, inflow) -> response/trim
    -> stability -> study

Physics modules work in SI units (section properties) or in the rotor's
nondimensional system (beam and beyond); units are parsed once, in ``config``.
"""

__version__ = "0.1.0"
