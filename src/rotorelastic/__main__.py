"""``python -m rotorelastic``: the same as the ``rotorelastic`` command."""

from rotorelastic.cli import run

run()
