"""``rotorelastic stability --aero unsteady``: the Leishman–Beddoes states in the command."""

from __future__ import annotations

import json

import pytest

from rotorelastic.cli import main

CASE = "examples/baseline.yaml"


@pytest.mark.slow
def test_unsteady_stability_json_in_hover(capsys):
    assert main(["stability", CASE, "--mu", "0", "--aero", "unsteady", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["aero"] == "unsteady"
    row = doc["rows"][0]
    labels = [m["label"] for m in row["modes"]]
    assert "lag 1" in labels and "aero 1" in labels  # the aerodynamic modes are listed too
    assert len(set(labels)) == len(labels)  # labels are unique
    assert 0.6 < row["lag_frequency_per_rev"] < 0.75
    assert 0.0 < row["lag_damping_per_rev"] < 0.1
