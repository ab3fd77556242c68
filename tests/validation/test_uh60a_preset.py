"""The UH-60A preset (a spanwise table, articulated root) against a published fan plot.

Source: the rotating natural frequencies of the UH-60A blade at 100 % rotor speed
(27 rad/s) computed by Bowen-Davies (PhD dissertation, University of Maryland), as
digitized in the SONATA package (``jobs/VariSpeed/uh60a_data_blade/
Fanplot_Bowen_Davies_Diss.csv``, the point of each curve nearest Omega / Omega_0 = 1):
lag 1 1.1837 Hz, flap 1 4.4020, flap 2 12.096, flap 3 20.049, lag 2 20.937, torsion 1
22.232 Hz. The digitization steps are 0.037 Hz (3 % of lag 1, 0.3 % of flap 2).

That analysis and this preset share the blade's structural table but not all of the
model: it has the swept tip, the pitch-link and elastomeric-bearing flexibility and the
blade's own airfoil sections; the preset clamps torsion at the hinge. The modes away
from torsion (lag 1, flap 1, flap 2) are compared within 3 % (the digitization of lag 1
and the table's transcription). Flap 3, lag 2 and torsion 1 miss (xfail, with the
numbers). The cause is not settled: it is not the clamped torsion (a root segment 25
times softer in torsion moves torsion 1 from 21.3 to 15.1 Hz but flap 3 only from
22.57 to 22.32 Hz), nor the 0.6895 factor between the table's bending stiffness and
Davis's (the stiffer set raises flap 3); the swept tip's mass and offset, and the
sections' own inertia distribution in that analysis, remain.
"""

from __future__ import annotations

import pytest

from rotorelastic.config import build_blade, load_case_data
from rotorelastic.modes import ModeKind, rotating_modes

REFERENCE_HZ = {
    ("lag", 1): 1.18372,
    ("flap", 1): 4.40197,
    ("flap", 2): 12.0962,
    ("flap", 3): 20.0493,
    ("lag", 2): 20.9371,
    ("torsion", 1): 22.2318,
}


@pytest.fixture(scope="module")
def modes():
    case = load_case_data({"preset": "uh60a"})
    return rotating_modes(build_blade(case), n_modes=10)


def _frequency(modes, kind: str, n: int) -> float:
    hz = [f for f, k in zip(modes.frequency_hz, modes.kinds, strict=True)
          if k is ModeKind(kind)]
    return float(hz[n - 1])


@pytest.mark.parametrize("kind,n", [("lag", 1), ("flap", 1), ("flap", 2)])
def test_modes_away_from_torsion_match_the_published_fan_plot(modes, kind, n):
    ours = _frequency(modes, kind, n)
    assert ours == pytest.approx(REFERENCE_HZ[(kind, n)], rel=0.03)


@pytest.mark.xfail(reason="flap 3 22.57 Hz vs 20.05 (+12.6 %), lag 2 19.89 vs 20.94 (-5.0 %), "
                          "torsion 21.28 vs 22.23 (-4.3 %); cause open, not the clamped "
                          "torsion (docs/validation.md)", strict=True)
@pytest.mark.parametrize("kind,n", [("flap", 3), ("lag", 2), ("torsion", 1)])
def test_modes_near_torsion_match_the_published_fan_plot(modes, kind, n):
    ours = _frequency(modes, kind, n)
    assert ours == pytest.approx(REFERENCE_HZ[(kind, n)], rel=0.03)


def test_preset_blade_mass_and_hinge_offset():
    """The table integrates to the blade: 116.8 kg hinge to tip (Davis 1981's step table
    integrates to 118.9 kg, SONATA's note), the hinge at 15 in (e / R = 0.0466)."""
    case = load_case_data({"preset": "uh60a"})
    blade = build_blade(case)
    assert blade.root is not None and blade.root.flap and blade.root.lag
    assert blade.hub_length / blade.radius == pytest.approx(0.0466, abs=1e-4)
    from rotorelastic.beam import discretize

    model = discretize(blade)
    r = model.geometry[:, 0] * blade.radius + blade.hub_length
    m = [blade.section_at(float(x)).mass.mass_per_length for x in r]
    mass = float((model.weights.ravel() * blade.radius * m).sum())
    assert mass == pytest.approx(118.9, rel=0.02)
