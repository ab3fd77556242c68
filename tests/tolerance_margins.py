"""Run tolerance-sensitive tests under several roundings and report each bound's margin.

    python tests/tolerance_margins.py                  # sensitivity and regression tests
    python tests/tolerance_margins.py tests/verification -m "not slow"
    python tests/tolerance_margins.py --from run1.jsonl run2.jsonl   # report recorded runs

Each run is a pytest process with ``ROTORELASTIC_MARGINS`` set (``tests/margins.py``
records the used fraction of every bound). The three default roundings: one BLAS thread,
two BLAS threads, and one thread with the NumPy kernels instead of the compiled ones
(``ROTORELASTIC_NUMBA=0``). For each assertion (test and line) the report gives the worst
used fraction over the runs (1 is the bound), the spread between runs, and the room left
in units of that spread: an assertion whose spread is a large part of its remaining room
fails on some machine. Exit status 1 if an assertion passes in one run and fails in
another.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_TESTS = ["tests/verification/test_stability_sensitivity.py",
                 "tests/verification/test_damping_regression.py"]
ROUNDINGS = {
    "1 thread": {"OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1"},
    "2 threads": {"OPENBLAS_NUM_THREADS": "2", "OMP_NUM_THREADS": "2"},
    "1 thread, NumPy kernels": {"OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1",
                                "ROTORELASTIC_NUMBA": "0"},
}


def run(pytest_args: list[str], name: str, env_extra: dict[str, str], out: Path) -> int:
    env = dict(os.environ, **env_extra, ROTORELASTIC_MARGINS=str(out))
    out.unlink(missing_ok=True)
    cmd = [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", *pytest_args]
    print(f"== {name}: {' '.join(cmd[3:])}", flush=True)
    return subprocess.call(cmd, cwd=ROOT, env=env)


def load(path: Path) -> dict[tuple[str, str], list[float]]:
    """Worst ratio per (test, site) of one run; an assertion hit twice at one site (a
    loop) keeps its worst."""
    worst: dict[tuple[str, str], list[float]] = {}
    for line in path.read_text().splitlines():
        row = json.loads(line)
        key = (row["test"], row["site"])
        ratio = float(row["ratio"])
        prev = worst.get(key)
        worst[key] = [max(prev[0], ratio) if prev else ratio,
                      bool(row["passed"]) and (prev[1] if prev else True)]
    return worst


def report(runs: dict[str, Path], top: int) -> int:
    """Print the tables; 1 if an assertion that passes in one run fails in another.

    A comparison that is meant to fail (``assert x != approx(y)``) or one inside an xfail
    test records a used fraction above 1 in every run: counted, left out of the tables."""
    tables = {name: load(path) for name, path in runs.items() if path.exists()}
    keys = sorted(set().union(*tables.values())) if tables else []
    rows = []
    always_over = flaky = 0
    for key in keys:
        seen = [t[key] for t in tables.values() if key in t]
        passed = [ok for _, ok in seen]
        if not any(passed):
            always_over += 1
            continue
        if not all(passed):
            flaky += 1
        ratios = [ratio for ratio, _ in seen]
        worst, spread = max(ratios), max(ratios) - min(ratios)
        room = 1.0 - worst
        rows.append((worst, spread, room / spread if spread > 0 else math.inf, key))
    print(f"\n{len(keys)} assertion sites over {len(tables)} runs; {len(rows)} pass in some "
          f"run, {flaky} of them fail in another; {always_over} never within their bound "
          "(negated comparisons, xfail tests)")
    if not rows:
        return int(flaky > 0)
    rows.sort(key=lambda r: -r[0])
    print(f"\nWorst used fraction of the bound (1 = at the bound), top {top}:\n")
    print("| used | spread between runs | room / spread | test | line |")
    print("|---|---|---|---|---|")
    for worst, spread, k, (test, site) in rows[:top]:
        print(f"| {worst:.3g} | {spread:.2g} | {k:.3g} | {test} | {site} |")
    tight = sorted((r for r in rows if r[1] > 0), key=lambda r: r[2])[:top]
    print(f"\nSmallest room in units of the run-to-run spread, top {top}:\n")
    print("| room / spread | used | spread | test | line |")
    print("|---|---|---|---|---|")
    for worst, spread, k, (test, site) in tight:
        print(f"| {k:.3g} | {worst:.3g} | {spread:.2g} | {test} | {site} |")
    return int(flaky > 0)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("pytest_args", nargs="*", help="tests and pytest options")
    parser.add_argument("--from", dest="recorded", nargs="+", type=Path,
                        help="report these recorded runs instead of running")
    parser.add_argument("--keep", type=Path, help="folder for the recorded runs")
    parser.add_argument("--top", type=int, default=15)
    args = parser.parse_args(argv)
    if args.recorded:
        return report({p.name: p for p in args.recorded}, args.top)
    folder = args.keep or Path(tempfile.mkdtemp(prefix="margins-"))
    folder.mkdir(parents=True, exist_ok=True)
    pytest_args = args.pytest_args or DEFAULT_TESTS
    runs = {}
    for i, (name, env) in enumerate(ROUNDINGS.items()):
        runs[name] = folder / f"run{i + 1}.jsonl"
        run(pytest_args, name, env, runs[name])
    print(f"(recorded runs in {folder})")
    return report(runs, args.top)


if __name__ == "__main__":
    sys.exit(main())
