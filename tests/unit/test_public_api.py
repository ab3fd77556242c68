"""The public API: every top-level verb resolves, every stage exports what it lists, and
no export shadows a submodule of the same name."""

from __future__ import annotations

import importlib
import pkgutil
import types

import pytest

import rotorelastic

STAGES = ["config", "section", "beam", "modes", "aero", "inflow", "rotor", "response",
          "trim", "stability", "study"]


@pytest.mark.parametrize("name", rotorelastic.__all__)
def test_top_level_names_resolve(name):
    assert getattr(rotorelastic, name) is not None


@pytest.mark.parametrize("stage", STAGES)
def test_stage_exports_exist_and_do_not_shadow_submodules(stage):
    package = importlib.import_module(f"rotorelastic.{stage}")
    for name in getattr(package, "__all__", []):
        assert hasattr(package, name), f"{stage}.{name}"
    for info in pkgutil.iter_modules(package.__path__):
        importlib.import_module(f"rotorelastic.{stage}.{info.name}")
        assert isinstance(getattr(package, info.name), types.ModuleType), (
            f"rotorelastic.{stage}.{info.name} is shadowed by an export of the same name")
