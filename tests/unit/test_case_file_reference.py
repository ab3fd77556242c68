"""The committed case-file reference page is what the schema generates."""

from __future__ import annotations

from rotorelastic.config import reference


def test_committed_reference_matches_the_schema():
    assert reference.PAGE.read_text(encoding="utf-8") == reference.reference(), (
        "run `python -m rotorelastic.config.reference` and commit docs/case-file-reference.md")


def test_every_schema_model_is_on_the_page():
    import inspect

    from pydantic import BaseModel

    from rotorelastic.config import schema

    models = {n for n, o in vars(schema).items() if inspect.isclass(o)
              and issubclass(o, BaseModel) and o.__module__ == schema.__name__
              and n != "Strict"}
    assert models <= set(reference._ORDER)
