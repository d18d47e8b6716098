"""gsf benchsolvers (issue 16 point 1): the tutorial's linear solvers are the
variant the study measured as its default, and every variant the study
writes is a dictionary OpenFOAM reads with the entries it names."""
from __future__ import annotations

import shutil
import subprocess

import numpy as np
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


def _p_rgh_iterations(case: Case) -> tuple[float, int]:
    """p_rgh's linear-solver iterations per step (gsf.bench's own count), and
    the steps."""
    import re
    from gsf.bench.scale import solver_iterations
    log = (case.root / "log.granularSegregationFoam").read_text()
    return solver_iterations(log)["p_rgh"], len(re.findall(r"\nTime = ", log))


def test_interpolated_coarse_correction_cuts_p_rgh_iterations(tmp_path):
    """The tutorial's p_rgh V-cycle with its coarse correction interpolated
    (interpolateCorrection yes, issue 16 point 1) needs fewer PCG
    iterations than the same setting without it, for the same answer: the
    8 mm snappyHexMesh hopper, 0.5 s of discharge from the fill (measured
    775 against 1188 iterations over 115 steps, 6.7 and 10.3 per step,
    the discharged fraction within 3e-8).  Iteration counts do not depend on the machine's load."""
    from gsf.case import dictedit
    from gsf.case.foamcase import run_allrun
    from gsf.post.discharge import read_discharge
    on = tmp_path / "on"
    shutil.copytree(TUTORIAL.parents[1], on,
                    ignore=shutil.ignore_patterns("[1-9]*", "processor*", "postProcessing",
                                                  "log.*", "polyMesh", "triSurface"))
    cd = on / "system" / "controlDict"
    cd.write_text(dictedit.set_entry(cd.read_text(), "endTime", "0.5"))
    run_allrun(on, "-cell 0.008 -np 1")
    off = Case(tmp_path / "off")
    off.root.mkdir()
    for d in ("0", "constant", "system"):
        shutil.copytree(on / d, off.root / d)
    fvs = off.root / "system" / "fvSolution"
    text = fvs.read_text()
    assert text.count("interpolateCorrection yes;") == 1
    fvs.write_text(text.replace("interpolateCorrection yes;", ""))
    off.run("granularSegregationFoam")
    (n_on, steps_on), (n_off, steps_off) = _p_rgh_iterations(Case(on)), _p_rgh_iterations(off)
    assert abs(steps_on - steps_off) <= 1 and steps_off > 50, (steps_on, steps_off)
    assert n_on < 0.8*n_off, (n_on, n_off)
    a, b = read_discharge(on), read_discharge(off.root)
    assert a["dischargedFraction"][-1] > 0.05
    assert np.abs(a["dischargedFraction"]
                  - np.interp(a["time"], b["time"], b["dischargedFraction"])).max() < 1e-5
    assert np.abs(a["balanceError"]).max() < 1e-12
