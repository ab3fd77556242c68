"""docs/cli.md documents every command and every option of the command line."""

from __future__ import annotations

import re
from pathlib import Path

import typer.main

from rotorelastic.cli import app

CLI_PAGE = Path(__file__).parents[2] / "docs" / "cli.md"


def _sections() -> dict[str, str]:
    """The page's ``## `rotorelastic NAME ...``` sections by command name."""
    out = {}
    for part in re.split(r"^## ", CLI_PAGE.read_text(), flags=re.M)[1:]:
        m = re.match(r"`rotorelastic ([\w-]+)", part)
        if m:
            out[m.group(1)] = part
    return out


def _commands():
    """(command name, section name, click command) for every command and sub-command."""
    root = typer.main.get_command(app)
    for name, command in root.commands.items():  # type: ignore[attr-defined]
        if hasattr(command, "commands"):  # a group (typer's own click, or click's)
            for sub_name, sub in command.commands.items():
                yield f"{name} {sub_name}", name, sub
        else:
            yield name, name, command


def _long_options(command) -> list[str]:
    return [o for p in command.params if p.param_type_name == "option" and not p.hidden
            for o in (*p.opts, *p.secondary_opts) if o.startswith("--")]


def _mentions(text: str, word: str) -> bool:
    return re.search(re.escape(word) + r"(?![\w-])", text) is not None


def test_every_command_has_a_section_naming_each_of_its_options():
    sections = _sections()
    missing = []
    for full, section, command in _commands():
        text = sections.get(section)
        if text is None:
            missing.append(f"{full}: no section")
            continue
        if section != full and not _mentions(text, full.split()[1]):
            missing.append(f"{full}: not named in the `{section}` section")
        missing += [f"{full} {o}" for o in _long_options(command) if not _mentions(text, o)]
    assert not missing, f"docs/cli.md does not document: {missing}"


def test_the_global_options_are_documented():
    text = CLI_PAGE.read_text()
    root = typer.main.get_command(app)
    options = [o for p in root.params for o in p.opts if o.startswith("--")]
    assert options and all(_mentions(text, o) for o in options), options


def test_the_check_sees_a_missing_option():
    """The check is not vacuous: an option absent from a section is reported."""
    sections = _sections()
    assert _mentions(sections["modes"], "--coriolis")
    assert not _mentions(sections["modes"], "--coriolis-extra")
    assert not _mentions("`--no-stretch`", "--no")
