"""The stability's inflow choice (``flight.dynamic_inflow``, ``--dynamic-inflow``): objects,
case file, the API and the CLI."""

from __future__ import annotations

import json

import pytest

from rotorelastic.cli import main
from rotorelastic.config import load_case_data
from rotorelastic.config.build import perturbation_inflow
from rotorelastic.inflow import InflowModel, PerturbationInflow
from rotorelastic.study.advance import stability_point


def test_choices_are_objects_and_the_default_is_none():
    assert PerturbationInflow("none").model() is None
    assert PerturbationInflow("pitt-peters").model() is InflowModel.PITT_PETERS
    assert PerturbationInflow("peters-he").model() is InflowModel.PETERS_HE
    assert perturbation_inflow(load_case_data({"preset": "model_rotor"})) == (
        PerturbationInflow.NONE, 1)
    case = load_case_data({"preset": "model_rotor", "flight": {
        "ct_sigma": 0.08, "dynamic_inflow": "peters-he", "inflow_harmonics": 2}})
    assert perturbation_inflow(case) == (PerturbationInflow.PETERS_HE, 2)


def test_hover_point_with_dynamic_inflow(model_rotor_case):
    """The reactionless (differential) lag mode keeps the single blade's damping in hover
    (exact: Pitt–Peters reaches only the collective and first cyclic coordinates); the
    regressive one does not, and the point's lag damping is the least damped form."""
    plain = stability_point(model_rotor_case, 0.0)
    coupled = stability_point(model_rotor_case, 0.0, dynamic_inflow="pitt-peters")
    assert coupled.dynamic_inflow is PerturbationInflow.PITT_PETERS
    labels = dict(zip(coupled.labels, coupled.damping, strict=True))
    assert labels["lag 1 differential"] == pytest.approx(plain.lag_damping, abs=1e-10)
    assert abs(labels["lag 1 regressive"] - plain.lag_damping) > 1e-3
    lag_forms = [d for lab, d in labels.items() if lab.startswith("lag 1 ")]
    assert len(lag_forms) == 4
    assert coupled.lag_damping == min(lag_forms)


def test_cli_json_names_the_inflow(tmp_path, capsys):
    case = tmp_path / "c.yaml"
    case.write_text("preset: model_rotor\n")
    assert main(["stability", str(case), "--mu", "0", "--dynamic-inflow", "pitt-peters",
                 "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    row = doc["rows"][0]
    assert row["dynamic_inflow"] == "pitt-peters"
    labels = [m["label"] for m in row["modes"]]
    assert {"lag 1 regressive", "lag 1 progressive", "lag 1 collective",
            "lag 1 differential", "inflow 1"} <= set(labels)
