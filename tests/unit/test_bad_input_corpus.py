"""The corpus of malformed inputs (tests/data/bad_inputs): every one exits 2, before any
long work, with one message that names the field, and no traceback.

Each corpus file starts with two comment lines: ``# args: COMMAND [OPTIONS]`` (the case
file itself is passed after the command when the file has a body) and ``# field: TEXT``,
a piece of the field path (or option) the message must name.
"""

from __future__ import annotations

import shlex
from pathlib import Path

import pytest

from rotorelastic.cli import main

CORPUS = Path(__file__).parents[1] / "data" / "bad_inputs"
FILES = sorted(CORPUS.glob("*.yaml"))


def _header(path: Path) -> tuple[list[str], str, bool]:
    raw = path.read_bytes()
    lines = raw.split(b"\n")
    args = lines[0].decode("latin-1").removeprefix("# args:").strip()
    field = lines[1].decode("latin-1").removeprefix("# field:").strip()
    has_body = any(line.strip() for line in lines[2:])
    return shlex.split(args), field, has_body


def test_the_corpus_is_large():
    assert len(FILES) >= 70


@pytest.mark.parametrize("path", FILES, ids=[p.stem for p in FILES])
def test_bad_input_exits_2_naming_the_field(path, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # outputs of a case that slipped through land here
    args, field, has_body = _header(path)
    argv = [args[0], str(path), *args[1:]] if has_body else args
    code = main(argv)
    err = capsys.readouterr().err
    assert "Traceback" not in err
    assert code == 2, err
    assert err.startswith("error:") or "Error" in err, err
    assert field in err, err
