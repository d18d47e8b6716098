"""gsf benchsolvers (issue 16 point 1): the tutorial's linear solvers are the
variant the study measured as its default, and every variant the study
writes is a dictionary OpenFOAM reads with the entries it names."""
from __future__ import annotations

import shutil
import subprocess

import pytest

from gsf.bench.solvers import TUTORIAL_DEFAULT, VARIANTS, apply_variant
from gsf.case.foamcase import PROJECT, Case, foam_env

TUTORIAL = PROJECT / "tutorials" / "hopper3D" / "system" / "fvSolution"


def _entry(case: Case, key: str, check: bool = True) -> str | None:
    """The entry's value (None if it is missing and check is False)."""
    proc = subprocess.run(["foamDictionary", "-entry", key, "-value",
                           str(case.root / "system" / "fvSolution")],
                          env=foam_env(), capture_output=True, text=True, check=check)
    return proc.stdout.strip() if proc.returncode == 0 else None


def _copy(tmp_path) -> Case:
    (tmp_path / "system").mkdir()
    shutil.copy(TUTORIAL, tmp_path / "system" / "fvSolution")
    return Case(tmp_path)


def test_tutorial_is_the_default_variant(tmp_path):
    variant, _, renumbered = TUTORIAL_DEFAULT.partition("+")
    # the mesh order: Allrun renumbers by default exactly when the study's
    # default setting is the renumbered one
    allrun = (PROJECT / "tutorials" / "hopper3D" / "Allrun").read_text()
    assert ("\nrenumber=yes\n" in allrun) == bool(renumbered)
    case = _copy(tmp_path)
    before = (case.root / "system" / "fvSolution").read_text()
    apply_variant(case, variant)
    assert (case.root / "system" / "fvSolution").read_text() == before
    apply_variant(case, "baseline")
    assert (case.root / "system" / "fvSolution").read_text() != before


@pytest.mark.parametrize("variant", sorted(VARIANTS))
def test_variant_reads(tmp_path, variant):
    case = _copy(tmp_path)
    apply_variant(case, variant)
    pcg = _entry(case, "solvers/p_rgh/solver")
    assert pcg == ("PCG" if variant.startswith("pcg") else "GAMG")
    assert _entry(case, "solvers/p_rghFinal/relTol") == "0"
    assert float(_entry(case, "solvers/p_rghFinal/tolerance")) == 1e-10
    # the species' entry is untouched
    assert _entry(case, 'solvers/"f\\..*"/nDriftLimiterIter') == "30"
    assert float(_entry(case, 'solvers/"U.*"/tolerance')) == \
        (1e-7 if variant.startswith("pcgGamgU7") or variant == "pcgGamgUpbicgGamg7"
         else 1e-9)
    assert float(_entry(case, "solvers/p_rgh/relTol")) == \
        (0.05 if variant.endswith("Loose") else 0.01)
    if variant.startswith("pcg"):
        assert _entry(case, "solvers/p_rgh/preconditioner/nVcycles", check=False) == \
            ("1" if "V1" in variant else None)
        assert _entry(case, "solvers/p_rgh/preconditioner/agglomerator", check=False) == \
            ("algebraicPair" if "Alg" in variant else None)
        assert _entry(case, "solvers/p_rgh/preconditioner/mergeLevels", check=False) == \
            ("2" if "C100" in variant else None)
        assert _entry(case, "solvers/p_rgh/preconditioner/nCellsInCoarsestLevel",
                      check=False) == ("100" if "C100" in variant else None)
        assert _entry(case, "solvers/p_rgh/preconditioner/nFinestSweeps", check=False) == \
            ("1" if "F1" in variant else None)
        assert _entry(case, "solvers/p_rgh/preconditioner/interpolateCorrection",
                      check=False) == ("yes" if variant.endswith("Ic") else None)
    assert _entry(case, 'solvers/"U.*"/solver') == \
        {"pcgGamgUsgs": "smoothSolver", "pcgGamgUgamg": "GAMG"}.get(variant, "PBiCGStab")
