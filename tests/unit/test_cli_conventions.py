"""Command-line conventions: --version, python -m rotorelastic, the exit codes, no
traceback without --debug, progress on stderr only."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

import rotorelastic
from rotorelastic.cli import main


def test_start_up_imports_no_physics():
    """The command's start-up (its help) loads no solver: imports happen on demand."""
    code = ("import sys; from rotorelastic.cli import main; main(['--help']); "
            "print(sorted(m for m in sys.modules if m.startswith('rotorelastic.') and "
            "not m.startswith(('rotorelastic.cli', 'rotorelastic.errors', "
            "'rotorelastic.threads'))))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True)
    assert out.stdout.strip().splitlines()[-1] == "[]"


def test_version(capsys):
    assert main(["--version"]) == 0
    assert capsys.readouterr().out.strip() == f"rotorelastic {rotorelastic.__version__}"


def test_python_dash_m_runs_the_command():
    out = subprocess.run([sys.executable, "-m", "rotorelastic", "--version"],
                         capture_output=True, text=True, check=True)
    assert out.stdout.startswith("rotorelastic ")


def test_an_internal_error_is_one_line_exit_1_and_a_traceback_with_debug(monkeypatch, capsys):
    import rotorelastic.config

    def boom(*args, **kwargs):
        raise RuntimeError("something inside broke")

    monkeypatch.setattr(rotorelastic.config, "load_case", boom)
    assert main(["modes", "x.yaml"]) == 1
    err = capsys.readouterr().err
    assert "Traceback" not in err and "RuntimeError: something inside broke" in err
    assert "--debug" in err
    with pytest.raises(RuntimeError):
        main(["--debug", "modes", "x.yaml"])


def test_an_unwritable_output_is_refused_before_the_work(capsys, tmp_path):
    assert main(["fanplot", "examples/baseline.yaml", "--rpm", "0:600:300",
                 "--plot", str(tmp_path / "missing" / "fan.png")]) == 2
    assert "--plot" in capsys.readouterr().err


def test_a_non_finite_result_is_a_failure_naming_the_place(monkeypatch, capsys):
    import rotorelastic.cli.modes as modes_cli

    real = modes_cli.modes_document

    def with_nan(result):
        doc = real(result)
        doc["modes"][1]["frequency_hz"] = float("nan")
        return doc

    monkeypatch.setattr(modes_cli, "modes_document", with_nan)
    assert main(["modes", "examples/baseline.yaml", "--json"]) == 3
    captured = capsys.readouterr()
    assert "modes[1].frequency_hz" in captured.err and captured.out == ""


def test_plots_are_written_atomically(tmp_path):
    from rotorelastic.cli._options import write_atomically

    def fails_half_way(tmp):
        tmp.write_text("half")
        raise RuntimeError("the writer failed")

    target = tmp_path / "fig.png"
    target.write_text("old")
    with pytest.raises(RuntimeError):
        write_atomically(target, fails_half_way)
    assert target.read_text() == "old" and len(list(tmp_path.iterdir())) == 1
    write_atomically(target, lambda tmp: tmp.write_text("new"))
    assert target.read_text() == "new" and len(list(tmp_path.iterdir())) == 1


def test_verbose_diagnostics_go_to_stderr_and_quiet_silences_them(capsys):
    args = ["stability", "examples/baseline.yaml", "--mu", "0.1", "--json"]
    assert main(["--verbose", *args]) == 0
    captured = capsys.readouterr()
    doc = json.loads(captured.out)  # stdout holds the result alone
    assert "converged in" in captured.err and "blade responses" in captured.err
    lag = doc["rows"][0]["lag_damping_per_rev"]
    assert f"lag damping {lag:+.5f} /rev" in captured.err
    assert main(["--quiet", *args]) == 0
    captured = capsys.readouterr()
    assert captured.err == "" and json.loads(captured.out) == doc
    assert main(["--quiet", "--verbose", *args]) == 2
    assert "--quiet" in capsys.readouterr().err


def test_an_interrupt_exits_130_with_a_message(monkeypatch, capsys):
    """Ctrl-C during a command: exit status 130 and 'interrupted' (docs/cli.md), not 0 (the
    app turns the interrupt into 130 itself and returns it instead of raising)."""
    import rotorelastic.config

    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(rotorelastic.config, "load_case", interrupted)
    assert main(["section", "examples/baseline.yaml"]) == 130
    assert "interrupted" in capsys.readouterr().err
