"""Compiled beam kernels: the generated residual density as a Numba point loop.

``_generated.residual_density`` evaluates the Euler–Lagrange density with NumPy array
expressions, one temporary array per common subexpression. The same expressions, written
per point in a loop, are compiled by Numba (``_generated_kernels.py``, produced from
``_generated.py`` by :func:`kernel_source`, a text transformation, and committed beside
it); compilation is cached on disk, so only the first process that uses a kernel pays for
it. Without Numba, or with ``ROTORELASTIC_NUMBA=0`` in the environment, the NumPy path
runs; the two agree to round-off (``tests/verification/test_beam_kernels.py``).
"""

from __future__ import annotations

import os
import re
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from rotorelastic.beam import _generated

KERNELS_PATH = Path(__file__).with_name("_generated_kernels.py")


def kernel_source(generated: str) -> str:
    """Source of the point-loop kernel module made from the generated module's text."""
    match = re.search(r"\ndef residual_density\(.*?\n(?=\n\ndef |\Z)", generated, re.S)
    if match is None:
        raise ValueError("the generated module has no residual_density")
    body = match.group(0).split('    """', 2)[2].split("\n", 1)[1]  # after the docstring
    lines = []
    for line in body.splitlines():
        stripped = line.strip()
        if not stripped or stripped.startswith(("shape =", "zero =", "e = np.zeros", "return")):
            continue
        lines.append("        " + stripped.replace("[..., ", "[p, "))
    header = [
        '"""Generated from ``_generated.py`` by ``rotorelastic.beam.kernels.kernel_source``;',
        'do not edit (``python -m rotorelastic.beam.derive`` writes both)."""',
        "",
        "# ruff: noqa",
        "# fmt: off",
        "import numpy as np",
        "",
        "",
        "def residual_density_points(f, fd, fdd, k, mass, geometry, e):",
        '    """``residual_density`` at points p of 2-D inputs (points, entries) into e."""',
        "    for p in range(f.shape[0]):",
    ]
    return "\n".join(header + lines) + "\n"


def _load_compiled():
    if os.environ.get("ROTORELASTIC_NUMBA", "1") == "0":
        return None
    try:
        import numba
    except ImportError:
        return None
    from rotorelastic.beam import _generated_kernels

    return numba.njit(cache=True, nogil=True)(_generated_kernels.residual_density_points)


_COMPILED: dict[str, object] = {}


def compiled_residual():
    """The compiled kernel, or None when Numba is not available (or switched off)."""
    if "residual" not in _COMPILED:
        _COMPILED["residual"] = _load_compiled()
    return _COMPILED["residual"]


def residual_density(f: NDArray, fd: NDArray, fdd: NDArray, k: NDArray, mass: NDArray,
                     geometry: NDArray) -> NDArray:
    """``_generated.residual_density`` through the compiled kernel where it is available."""
    kernel = compiled_residual()
    if kernel is None:
        return _generated.residual_density(f, fd, fdd, k, mass, geometry)
    shape = np.broadcast_shapes(f.shape[:-1], fd.shape[:-1], fdd.shape[:-1], k.shape[:-1],
                                mass.shape[:-1], geometry.shape[:-1])

    def flat(a: NDArray) -> NDArray:
        a = np.broadcast_to(np.asarray(a, dtype=float), (*shape, a.shape[-1]))
        return np.ascontiguousarray(a.reshape(-1, a.shape[-1]))

    out = np.empty((int(np.prod(shape, dtype=np.int64)), _generated.N_FIELDS))
    kernel(flat(f), flat(fd), flat(fdd), flat(k), flat(mass), flat(geometry), out)
    return out.reshape((*shape, _generated.N_FIELDS))
