"""The studies end to end: ``make run``'s quick study and the full 131-point study.

``rotorelastic reproduce`` (quick: Tables 1-3, the fan plot, 6 stability points and 6
full-scale points, in this process) and ``rotorelastic reproduce --full`` (131 trimmed
stability points and the 81 full-scale points of Figs. 13-14 on a local Dask cluster of 2
workers), each into a fresh folder. One round each: they are minutes of
work, not microseconds.
"""

from __future__ import annotations

import json

from rotorelastic.cli import main


def test_quick_study(benchmark, tmp_path_factory):
    def run():
        return main(["--quiet", "reproduce", "--out", str(tmp_path_factory.mktemp("quick")),
                     "--workers", "0"])

    assert benchmark.pedantic(run, rounds=1, iterations=1) == 0


def test_full_study_two_workers(benchmark, tmp_path_factory, capsys):
    """The whole ``--full`` run; its own timings split it into the 131-point stability
    study of the model rotor (the target) and the full-scale sweeps of Figs. 13-14 (81
    points, three aerodynamic models)."""
    def run():
        return main(["--quiet", "reproduce", "--full", "--json", "--out",
                     str(tmp_path_factory.mktemp("full")), "--workers", "2"])

    assert benchmark.pedantic(run, rounds=1, iterations=1) == 0
    timings = json.loads(capsys.readouterr().out)["timings"]
    benchmark.extra_info["stability_sweeps_s"] = timings["stability sweeps"]
    benchmark.extra_info["full_scale_sweeps_s"] = timings["full-scale sweeps (Figs. 13-14)"]
