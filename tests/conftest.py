"""Shared fixtures: the paper's material and Table 2 boxes."""

from __future__ import annotations

import margins
import pytest

from rotorelastic.config import build_box, load_case_data, preset_layups, preset_materials
from rotorelastic.config.build import material_from_spec

margins.install()  # records how near each assertion comes to its bound, where asked


@pytest.fixture(scope="session")
def as4():
    """AS4/3501-6 as the seed paper gives it."""
    return material_from_spec("AS4/3501-6", preset_materials()["AS4/3501-6"])


@pytest.fixture(scope="session")
def model_rotor_case():
    return load_case_data({"preset": "model_rotor"})


@pytest.fixture(scope="session")
def table2_boxes(model_rotor_case):
    """The model-rotor box with each of the seven layups of the seed's Table 2."""
    spec = model_rotor_case.section
    names = [n for n in preset_layups() if not n.startswith("fullscale")]
    out = {}
    for name in names:
        walls = {w: getattr(preset_layups()[name], w) for w in ("top", "bottom", "left", "right")}
        out[name] = build_box(model_rotor_case, spec, walls)
    return out


# --- the validation status page (docs/validation-status.md) --------------------------------
# Every test of tests/validation reports its outcome here; at the end of the session the
# outcomes go to build/validation-results.json, from which tests/validation_status.py
# writes the generated docs page (``make test`` and ``make docs`` run it).

_RESULTS: list[dict] = []


def pytest_runtest_logreport(report):
    if "tests/validation/" not in report.nodeid.replace("\\", "/"):
        return
    if report.when == "call" or (report.when == "setup" and report.skipped):
        outcome = "xfailed" if hasattr(report, "wasxfail") and report.skipped else (
            "xpassed" if hasattr(report, "wasxfail") else report.outcome)
        reason = getattr(report, "wasxfail", "")
        if report.skipped and not reason and isinstance(report.longrepr, tuple):
            reason = str(report.longrepr[2])
        _RESULTS.append({"nodeid": report.nodeid, "outcome": outcome, "reason": reason,
                         "seconds": round(report.duration, 3)})


def pytest_sessionfinish(session, exitstatus):
    import json
    from pathlib import Path

    if not _RESULTS:
        return
    out = Path(session.config.rootpath) / "build" / "validation-results.json"
    out.parent.mkdir(exist_ok=True)
    out.write_text(json.dumps(_RESULTS, indent=1))
