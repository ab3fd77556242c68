"""The lock (requirements/*.txt, written by ``make lock``) agrees with pyproject.toml.

pyproject.toml keeps the ranges a user's ``pip install rotorelastic`` resolves; the
Makefile installs the exact versions of the lock. These tests fail when the two drift
apart: a dependency added, removed or re-ranged in pyproject.toml without ``make lock``,
or a lock edited by hand into something pip-compile would not write.
"""

from __future__ import annotations

import re
import tomllib
from pathlib import Path

import pytest
from packaging.requirements import Requirement
from packaging.utils import canonicalize_name
from packaging.version import Version

ROOT = Path(__file__).parents[2]
LOCK = ROOT / "requirements"
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text())
PIN = re.compile(r"^([A-Za-z0-9][A-Za-z0-9._-]*)==([^\s#;]+)\s*(?:#\s*(.*))?$")
DIRECT = "rotorelastic (pyproject.toml)"


def _lock(name: str) -> dict[str, tuple[Version, str]]:
    """Package -> (pinned version, 'via' annotation) of one lock file; every requirement
    line must be an exact pin."""
    pins = {}
    for number, line in enumerate((LOCK / name).read_text().splitlines(), 1):
        text = line.strip()
        if not text or text.startswith("#"):
            continue
        m = PIN.match(text)
        assert m, f"requirements/{name}:{number} is not an exact pin: {text!r}"
        pins[canonicalize_name(m.group(1))] = (Version(m.group(2)), m.group(3) or "")
    return pins


def _requirements(*groups: str) -> list[Requirement]:
    project = PYPROJECT["project"]
    out = []
    for group in groups:
        specs = (project["dependencies"] if group == "runtime"
                 else project["optional-dependencies"][group])
        out += [Requirement(s) for s in specs]
    return out


BUILD = [Requirement(s) for s in PYPROJECT["build-system"]["requires"]]
LOCKS = {  # lock file -> the pyproject groups it is compiled from
    "run.txt": ("runtime",),
    "test.txt": ("runtime", "test", "lock"),
}


@pytest.mark.parametrize("lock", sorted(LOCKS))
def test_every_dependency_is_pinned_inside_its_range(lock):
    pins = _lock(lock)
    for req in [*_requirements(*LOCKS[lock]), *BUILD]:
        name = canonicalize_name(req.name)
        assert name in pins, f"{req} of pyproject.toml is not in requirements/{lock}"
        assert req.specifier.contains(pins[name][0], prereleases=True), (
            f"requirements/{lock} pins {name}=={pins[name][0]}, outside pyproject's {req}")


@pytest.mark.parametrize("lock", sorted(LOCKS))
def test_the_direct_dependencies_are_pyprojects(lock):
    """Whatever the lock says comes from pyproject.toml does (a dependency removed from
    pyproject.toml without ``make lock`` shows here)."""
    direct = {name for name, (_, via) in _lock(lock).items() if DIRECT in via}
    wanted = {canonicalize_name(r.name) for r in _requirements(*LOCKS[lock])}
    assert direct == wanted, (f"requirements/{lock}: from pyproject.toml "
                              f"{sorted(direct - wanted)} no longer, {sorted(wanted - direct)} "
                              "not yet")


def test_the_main_job_runs_the_tested_versions():
    """run.txt is compiled under test.txt's pins: the same version of every package."""
    run, test = _lock("run.txt"), _lock("test.txt")
    differ = {n: (str(v), str(test[n][0]) if n in test else None)
              for n, (v, _) in run.items() if n not in test or test[n][0] != v}
    assert not differ, f"run.txt and test.txt pin differently: {differ}"


def test_the_installer_is_pinned():
    pip = _lock("pip.txt")
    assert set(pip) == {"pip"}
    test = _lock("test.txt")
    if "pip" in test:
        assert test["pip"][0] == pip["pip"][0]


def test_the_makefile_installs_from_the_lock():
    """No environment of the Makefile resolves versions of its own."""
    makefile = (ROOT / "Makefile").read_text()
    installs = [line.strip() for line in makefile.splitlines() if "pip install" in line]
    assert installs
    for line in installs:
        assert "-r $(LOCK)/" in line or "--no-deps" in line, line
    assert "--no-build-isolation" in makefile  # the build uses the locked setuptools


def test_the_pin_pattern_refuses_ranges():
    assert PIN.match("numpy==2.4.6   # via rotorelastic (pyproject.toml)")
    assert not PIN.match("numpy>=1.26")
    assert not PIN.match("-e file:.")
