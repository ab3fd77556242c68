"""The ``modes``, ``fanplot`` and ``design-section`` commands."""

from __future__ import annotations

import json

import pytest
import yaml

from rotorelastic.cli import main

CASE = "examples/baseline.yaml"


def test_modes_json(capsys):
    assert main(["modes", CASE, "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["rotor_speed_rpm"] == pytest.approx(660.0)
    first = doc["modes"][0]
    assert first["label"] == "lag"
    assert first["frequency_per_rev"] == pytest.approx(0.721, rel=1e-3)
    assert first["frequency_hz"] == pytest.approx(0.721 * 11.0, rel=1e-3)
    assert sum(first["participation"].values()) == pytest.approx(1.0)
    labels = [m["label"] for m in doc["modes"]]
    assert {"flap", "lag", "torsion"} <= set(labels)


def test_modes_at_other_speed_and_table(capsys):
    assert main(["modes", CASE, "--rpm", "-1", "--modes", "4"]) == 2  # a negative speed
    assert "--rpm" in capsys.readouterr().err
    assert main(["modes", CASE, "--rpm", "0", "--modes", "4"]) == 0  # at rest
    assert "at rest (0 rpm)" in capsys.readouterr().out
    assert main(["modes", CASE, "--rpm", "400", "--modes", "4"]) == 0
    assert "400.0 rpm" in capsys.readouterr().out


def test_fanplot_json_and_png(tmp_path, capsys):
    png = tmp_path / "fan.png"
    assert main(["fanplot", CASE, "--rpm", "0:660:110", "--plot", str(png), "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["rpm"] == [0, 110, 220, 330, 440, 550, 660]
    assert len(doc["frequency_hz"]) == 7 and len(doc["labels"][0]) == 8
    assert png.stat().st_size > 20_000


@pytest.mark.parametrize("bad", ["800:0:25", "0:800", "a:b:c", "0:800:0"])
def test_fanplot_bad_range(capsys, bad):
    assert main(["fanplot", CASE, "--rpm", bad]) == 2
    assert "START:STOP:STEP" in capsys.readouterr().err


def test_design_section_reproduces_the_preset(tmp_path, capsys):
    """Designing from the preset returns the preset (it was made this way)."""
    out = tmp_path / "design.yaml"
    assert main(["design-section", CASE, "--json", "--write", str(out)]) == 0
    doc = json.loads(capsys.readouterr().out)
    for k, v in {"lag": 0.721, "flap": 1.12, "torsion": 5.02}.items():
        assert doc["achieved"][k] == pytest.approx(v, rel=1e-6)
    assert doc["section"]["width"] == "0.72713 in"
    assert yaml.safe_load(out.read_text())["section"]["height"] == "0.37604 in"


def test_design_section_needs_a_box(tmp_path, capsys):
    case = tmp_path / "props.yaml"
    case.write_text(
        yaml.safe_dump(
            {
                "preset": "model_rotor",
                "section": {
                    "type": "properties",
                    "axial": "3.6e6 N",
                    "torsion": "4.8 N*m^2",
                    "flap": "21.7 N*m^2",
                    "lag": "142 N*m^2",
                    "mass_per_length": "0.41464 kg/m",
                },
            }
        )
    )
    assert main(["design-section", str(case)]) == 2
    assert "needs a box section" in capsys.readouterr().err
