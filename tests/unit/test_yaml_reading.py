"""Case files are parsed by libyaml where PyYAML has it (``config.loader.YAML_LOADER``,
composed once, checked, then constructed): the data equal those of PyYAML's pure-Python
safe loader on every example case and on the bad-input corpus's documents that are valid
YAML, and a syntax error is reported at the line and column where that loader finds it
(libyaml words the problem a little differently)."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from rotorelastic.config.loader import read_yaml_text
from rotorelastic.errors import InputError

ROOT = Path(__file__).resolve().parents[2]
DOCUMENTS = sorted((ROOT / "examples").glob("*.yaml")) + sorted(
    (ROOT / "tests" / "data" / "bad_inputs").glob("*.yaml"))


@pytest.mark.parametrize("path", DOCUMENTS, ids=[p.name for p in DOCUMENTS])
def test_the_data_are_those_of_the_python_safe_loader(path):
    try:
        text = path.read_text(encoding="utf-8")
    except UnicodeDecodeError:
        pytest.skip("not UTF-8 text (a file-reading case of the corpus)")
    try:
        want = yaml.load(text, Loader=yaml.SafeLoader)
    except yaml.YAMLError:
        pytest.skip("not valid YAML (a syntax case of the corpus)")
    try:
        got = read_yaml_text(text, path.name)
    except InputError as exc:
        assert "given twice" in str(exc) or "YAML nodes" in str(exc)
        return
    assert got == want


@pytest.mark.parametrize("text", [
    "rotor:\n  blades: 4\n  radius: [1, 2\n",
    "rotor:\n  blades: 4\n   radius: 3\n",
    "a: 1\nb: [\n  - x\nc: 2\n",
    "a:\n\t- 1\n",
    "a: 'x\nb: 1\n",
])
def test_a_syntax_error_is_reported_where_the_python_loader_finds_it(text):
    with pytest.raises(yaml.YAMLError) as python:
        yaml.load(text, Loader=yaml.SafeLoader)
    mark = python.value.problem_mark
    with pytest.raises(InputError, match=f"line {mark.line + 1}, column {mark.column + 1}"):
        read_yaml_text(text, "bad.yaml")
