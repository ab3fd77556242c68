"""One answer per case, whatever the route: every public route from a case to a trim or a
lag damping gives the same numbers (to 1e-10) for the same case.

The routes: the API verbs (``trim.trim`` and ``stability.analyse`` with
``config.build.case_models``), ``study.stability_point``, the sweep-file analysis
(``study.analyses.stability_point``), and the CLI's ``trim``, ``stability``, ``explain``
and ``sweep``. The case asks for a steady inflow other than the default (Pitt–Peters), so
that a route that trims with Drees whatever ``flight.inflow`` says (as ``explain``, the
tailoring and the re-trimmed sensitivities once did) shows; a second case couples the
blades through Pitt–Peters dynamic inflow (``explain`` is the single blade's by design and
says so, so it is not a route of that case). Exact agreement is the claim: the routes run
the same code, so the tolerance is round-off, not a model error.
"""

from __future__ import annotations

import json
import math

import pytest
import yaml

from rotorelastic.cli import main
from rotorelastic.config import load_case
from rotorelastic.config.build import case_models
from rotorelastic.config.vehicle import case_target
from rotorelastic.models import FlightCondition, TrimKind
from rotorelastic.stability import analyse
from rotorelastic.study import stability_point
from rotorelastic.study.advance import stability_rotor
from rotorelastic.study.analyses import stability_point as sweep_point
from rotorelastic.trim import trim

MU, CT_SIGMA = 0.3, 0.08
TOL = 1e-10
CASES = {
    "pitt-peters steady": {"inflow": "pitt-peters"},
    "dynamic inflow": {"inflow": "drees", "dynamic_inflow": "pitt-peters"},
}


def _case_file(tmp_path, flight) -> str:
    path = tmp_path / "case.yaml"
    path.write_text(yaml.safe_dump({"preset": "model_rotor",
                                    "flight": {"ct_sigma": CT_SIGMA, **flight}}))
    return str(path)


def _json(capsys, argv) -> dict:
    assert main(argv) == 0
    return json.loads(capsys.readouterr().out)


@pytest.fixture(scope="module", params=sorted(CASES))
def reference(request, tmp_path_factory):
    """The API verbs: the reference every other route is compared with."""
    path = _case_file(tmp_path_factory.mktemp("case"), CASES[request.param])
    case = load_case(path)
    rotor = stability_rotor(case)
    models = case_models(case)
    solution = trim(rotor, FlightCondition(MU, CT_SIGMA), case_target(case, TrimKind.PROPULSIVE),
                    models)
    point = analyse(rotor, solution, models)
    return request.param, path, solution, point


def _same(value, expected, what):
    assert abs(value - expected) <= TOL * max(1.0, abs(expected)), (what, value, expected)


@pytest.mark.slow
def test_every_route_gives_the_same_trim_and_lag_damping(reference, capsys, tmp_path):
    name, path, solution, point = reference
    lag = point.lag_damping
    collective = math.degrees(solution.controls.collective)

    study = stability_point(load_case(path), MU)
    _same(study.lag_damping, lag, "study.stability_point")
    _same(math.degrees(study.collective), collective, "study.stability_point collective")

    swept = sweep_point({"case": path, "mu": MU})
    _same(swept["lag_damping_per_rev"], lag, "sweep analysis")
    _same(swept["collective_deg"], collective, "sweep analysis collective")

    cli = _json(capsys, ["stability", path, "--mu", str(MU), "--json"])
    (record,) = cli["rows"]
    _same(record["lag_damping_per_rev"], lag, "CLI stability")
    _same(record["controls_deg"]["collective"], collective, "CLI stability collective")

    trimmed = _json(capsys, ["trim", path, "--mu", str(MU), "--json"])
    _same(trimmed["controls"]["collective"], collective, "CLI trim")

    spec = tmp_path / "sweep.yaml"
    spec.write_text(yaml.safe_dump({"analysis": "stability", "fixed": {"case": path},
                                    "axes": {"mu": [MU]}}))
    store = tmp_path / "store"
    assert main(["sweep", str(spec), "--out", str(store), "--workers", "0"]) == 0
    capsys.readouterr()
    (record_file,) = store.glob("point-*.json")
    results = json.loads(record_file.read_text())["record"]["results"]
    _same(results["lag_damping_per_rev"], lag, "CLI sweep")
    _same(results["collective_deg"], collective, "CLI sweep collective")

    if name == "dynamic inflow":
        return
    explained = _json(capsys, ["explain", path, "--mu", str(MU), "--mode", "lag 1",
                               "--param", "lock_number", "--json"])
    _same(explained["mode"]["damping_per_rev"], lag, "CLI explain")
