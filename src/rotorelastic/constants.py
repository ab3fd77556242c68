"""Physical constants, in one place (SI).

The sea-level standard atmosphere (ISO 2533 / ICAO): temperature 288.15 K, density
1.225 kg/m^3, speed of sound sqrt(1.4 x 287.053 x 288.15) = 340.29 m/s, here 340.3 as
the presets state their tip Mach numbers with it.
"""

from typing import Final

SEA_LEVEL_DENSITY: Final[float] = 1.225
"""Air density at sea level, ISA (kg/m^3)."""

SEA_LEVEL_SPEED_OF_SOUND: Final[float] = 340.3
"""Speed of sound at sea level, ISA (m/s)."""

# The International Standard Atmosphere (ISO 2533), to 20 km: the troposphere's lapse
# rate, then the isothermal lower stratosphere.
ISA_SEA_LEVEL_TEMPERATURE: Final[float] = 288.15
"""K."""
ISA_SEA_LEVEL_PRESSURE: Final[float] = 101325.0
"""Pa."""
ISA_LAPSE_RATE: Final[float] = 0.0065
"""Temperature decrease with geopotential altitude in the troposphere (K/m)."""
ISA_TROPOPAUSE: Final[float] = 11000.0
"""Geopotential altitude of the tropopause (m)."""
ISA_TOP: Final[float] = 20000.0
"""Highest altitude of the model here: the top of the isothermal layer (m)."""
GAS_CONSTANT_AIR: Final[float] = 287.05287
"""Specific gas constant of dry air (J/(kg K))."""
HEAT_CAPACITY_RATIO_AIR: Final[float] = 1.4
"""c_p / c_v of air."""
STANDARD_GRAVITY: Final[float] = 9.80665
"""m/s^2."""
ISA_EARTH_RADIUS: Final[float] = 6356766.0
"""The radius that turns a geometric altitude z into the geopotential one,
H = r z / (r + z) (m)."""
