"""The literate examples run as written, and what they print is what the library computes."""

from __future__ import annotations

import json
import runpy
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).parents[2]
EXAMPLES = sorted((ROOT / "examples").glob("*.py"))
PINNED = json.loads((ROOT / "tests" / "data" / "regression" / "trimmed_dampings.json")
                    .read_text())


@pytest.mark.parametrize("path", EXAMPLES, ids=[p.name for p in EXAMPLES])
def test_example_runs(path, capsys):
    runpy.run_path(str(path), run_name="__main__")
    assert capsys.readouterr().out.strip()


@pytest.mark.slow
def test_walkthrough_results(capsys):
    """The walkthrough's numbers, reached through the public API only, are the library's:
    the hover trim meets its thrust, the hover lag damping equals the pinned regression
    value of the same point (propulsive sweep path, baseline layup, C_T/sigma = 0.08), and
    the figure holds the sweep's data."""
    g = runpy.run_path(str(ROOT / "examples" / "walkthrough.py"), run_name="__main__")
    capsys.readouterr()
    rotor, hover, case = g["rotor"], g["hover"], g["case"]
    assert hover.converged
    assert hover.hub.coefficients[2] / rotor.solidity == pytest.approx(
        case.flight.ct_sigma, abs=1e-6)
    points = g["points"]
    assert [p.mu for p in points] == [0.0, 0.1, 0.2, 0.3]
    # the explicit verbs give the sweep's point at mu = 0.3: the same trim to its tolerance
    # (the sweep's starts from mu = 0.2, the explicit one cold; converged trims differ by
    # ~2e-9 in a damping at the trim tolerance 1e-9, test_damping_regression's docstring)
    assert g["point"].lag_damping == pytest.approx(points[3].lag_damping, abs=1e-8)
    assert points[0].lag_damping == pytest.approx(PINNED["baseline@0.0"]["lag 1"][0], rel=1e-8)
    line = g["figure"].axes[0].lines[0]
    np.testing.assert_array_equal(line.get_ydata(), [p.lag_damping for p in points])
    assert g["out"].stat().st_size > 10_000


def test_quickstart_results(capsys):
    """The quick start's layup is the seed's negative pitch-lag box (Table 2, symmetric B):
    a lag-back tip load twists it nose up (negative pitch-lag coupling), its shear
    correction factors lie in (0, 1], the first mode is the soft-inplane lag mode below
    1/rev, and the hover trim meets the thrust."""
    g = runpy.run_path(str(ROOT / "examples" / "quickstart.py"), run_name="__main__")
    capsys.readouterr()
    section, modes, hover, rotor = g["section"], g["modes"], g["hover"], g["rotor"]
    from rotorelastic.section import tip_response

    assert tip_response(section, 1.0, force=(0.0, -1.0, 0.0)).twist > 0
    assert all(0 < k <= 1 for k in section.shear_correction)
    assert modes.kinds[0].value == "lag" and 0.5 < modes.frequency_per_rev[0] < 1.0
    assert hover.converged
    assert hover.hub.coefficients[2] / rotor.solidity == pytest.approx(0.08, abs=1e-6)
