"""The basis' rotating modes are found by shape for both axial treatments (the trim's
dataset labels and the linearized system's coordinate kinds come from it)."""

from __future__ import annotations

from rotorelastic.config import load_case_data
from rotorelastic.modes import ModeKind
from rotorelastic.rotor import basis_mode_indices
from rotorelastic.study.advance import stability_rotor


def test_condensed_and_modal_bases():
    for axial, has_extension in (("condensed", False), ("modal", True)):
        case = load_case_data({"preset": "model_rotor", "rotor": {"axial": axial}})
        rotor = stability_rotor(case)
        chosen = basis_mode_indices(rotor)
        kinds = [rotor.modes.kinds[i] for i in chosen]
        assert len(set(chosen)) == rotor.n_modes == 8  # each basis vector its own mode
        assert (ModeKind.AXIAL in kinds) is has_extension
        assert kinds.count(ModeKind.FLAP) == 3 and kinds.count(ModeKind.TORSION) == 2
