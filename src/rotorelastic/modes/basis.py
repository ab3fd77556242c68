"""The modal basis of the rotor's equations: which rotating modes it holds.

One default for every analysis (:data:`DEFAULT_BASIS`), so that a trim, a stability point
and the API give the same answer for the same case.
"""

from __future__ import annotations

from dataclasses import dataclass

from rotorelastic.errors import InputError
from rotorelastic.modes.vibration import ModeKind


@dataclass(frozen=True)
class ModeCounts:
    """Numbers of rotating modes of each kind in the stability basis.

    The seed paper uses 3 flap, 2 lag, 2 torsion and 1 extension mode. With the axial
    DOF condensed quasi-statically (``rotor.model``, the default) no axial mode enters
    the basis; ``extra`` takes the lowest remaining non-axial modes instead (for the model
    rotor the third lag mode, 10.9 /rev), keeping eight modal coordinates. With the axial
    DOF modal, ``axial`` takes the lowest axial (extension) modes: ``ModeCounts(extra=0,
    axial=1)`` is the seed's set.
    """

    flap: int = 3
    lag: int = 2
    torsion: int = 2
    extra: int = 1
    axial: int = 0

    @property
    def total(self) -> int:
        return self.flap + self.lag + self.torsion + self.extra + self.axial


def select_modes(kinds: tuple[ModeKind, ...], counts: ModeCounts = ModeCounts(), *,
                 fill: bool = False) -> tuple[int, ...]:
    """Indices of the modes (ordered by frequency) for a stability basis.

    Parameters
    ----------
    kinds : tuple of ModeKind
        Labels of the rotating modes, ascending in frequency (``Modes.kinds``).
    counts : ModeCounts
    fill : bool
        Where the blade has fewer flap, lag or torsion modes than asked (a blade without
        polar inertia has no torsion modes), take the lowest remaining non-axial modes in
        their place, keeping ``counts.total`` coordinates, instead of refusing.

    Returns
    -------
    tuple of int, ascending
    """
    want = {ModeKind.FLAP: counts.flap, ModeKind.LAG: counts.lag, ModeKind.TORSION: counts.torsion,
            ModeKind.AXIAL: counts.axial}
    chosen: list[int] = []
    missing = 0
    for kind, n in want.items():
        idx = [i for i, k in enumerate(kinds) if k is kind][:n]
        if len(idx) < n:
            if not fill or kind is ModeKind.AXIAL:
                raise InputError(f"modes.{kind.value}", n,
                                 f"only {len(idx)} {kind.value} modes computed")
            missing += n - len(idx)
        chosen += idx
    rest = [i for i, k in enumerate(kinds) if k is not ModeKind.AXIAL and i not in chosen]
    extra = counts.extra + missing
    if len(rest) < extra:
        raise InputError("modes.extra", extra, f"only {len(rest)} further modes")
    chosen += rest[:extra]
    return tuple(sorted(chosen))


DEFAULT_BASIS = ModeCounts()
"""The basis of every analysis unless one is asked for: 3 flap, 2 lag, 2 torsion modes and
the lowest remaining one (docs/validation.md, "Modal basis")."""

MODAL_AXIAL_BASIS = ModeCounts(extra=0, axial=1)
"""The same with the axial DOF modal (``rotor.axial: modal``): the extension mode instead of
the extra one, the seed's set."""


def describe(kinds) -> str:
    """A basis named by its modes, e.g. ``"8 rotating modes: 3 flap, 3 lag, 2 torsion"``."""
    kinds = list(kinds)
    counts = [(kind.value, sum(k is kind for k in kinds)) for kind in ModeKind]
    parts = ", ".join(f"{n} {name}" for name, n in counts if n)
    return f"{len(kinds)} rotating modes: {parts}"
