"""The semi-implicit species transport (MULESCorr yes in the species'
solver entry): bounded and conservative above the explicit Courant limit
without sub-cycling, a steady state that does not depend on the step, and
the explicit default untouched (its own tests)."""
from __future__ import annotations

import re

import numpy as np

from gsf.case import exact as V
from gsf.studies import stability as S


def _semi_implicit(case, extra: str = "") -> None:
    sol = case.root / "system" / "fvSolution"
    sol.write_text(sol.read_text().replace(
        "nDriftLimiterIter 30;", f"nDriftLimiterIter 30;\n        MULESCorr yes;{extra}", 1))


def _steps(case) -> int:
    log = (case.root / "log.granularSegregationFoam").read_text()
    return len(re.findall(r"^Time = ", log, re.M))


def test_column_steady_state_does_not_depend_on_the_step(case_dir):
    """The percolation + diffusion column of validation/verification with
    the TVD drift: at species Courant numbers 5 and 20 (fixed steps) the
    steady profile is the explicit scheme's (L2 error 1.224e-4 against the
    exact profile at Co 0.5), since the drift's high-order correction is
    deferred to the latest iterate; mass to round-off."""
    n = 50
    z = (np.arange(n) + 0.5) * V.COLUMN["H"] / n
    steps = {}
    for co in (5.0, 20.0):
        case = V.column_case(case_dir / f"co{co:g}", n, 400.0, co=co,
                             drift_scheme=V.TVD_DRIFT)
        _semi_implicit(case)
        proc = case.run("granularSegregationFoam")
        assert "sub-cycles" not in proc.stdout
        f = case.read_field("f.fines")
        e = V.Errors.of(f, V.column_exact(z), np.ones(n))
        print(f"Co {co:g}: column L2 error {e.l2:.4e}")
        assert e.l2 < 1.01 * 1.224e-4
        assert abs(f.mean() - V.COLUMN["F1"]) < 1e-12
        assert f.min() > 0
        steps[co] = _steps(case)
    # the run at Co 20 takes a quarter of the steps of the run at Co 5
    assert steps[20.0] <= steps[5.0] / 4 + 1


def test_slice_at_courant_5_bounded_without_sub_cycling(case_dir):
    """The periodic slice at a fixed step of Courant number 5: no
    sub-cycles, the profile inside its initial range [0.05, 0.4] (the
    implicit predictor and the MULES-limited corrections), mass to
    round-off; the front is smeared (measured L1 error 0.0934 against
    0.00195 of the explicit transport at Co 0.5)."""
    n = 100
    case = V.slice_case(case_dir, n, co=5.0)
    _semi_implicit(case)
    proc = case.run("granularSegregationFoam")
    assert "sub-cycles" not in proc.stdout
    e = V.slice_error(case, n)
    print(f"slice at Co 5: {e}")
    assert e["mass"] < 1e-14
    assert e["fmin"] >= 0.05 - 1e-12 and e["fmax"] <= 0.40 + 1e-12
    assert e["l1"] < 1.05 * 0.0934
    hist = V.log_history(case)
    assert hist["min.fines"].min() >= 0.05 - 1e-12
    assert hist["max.fines"].max() <= 0.40 + 1e-12


def test_stability_scenes_at_courant_10(case_dir):
    """Two of the stability map's scenes on the hexahedral mesh at species
    Courant number 10 (the first step set from the reference run's Courant
    rate): finished, bounded (0 <= f_i, f <= fMax), every species' mass to
    1e-10, no new extrema in the pocket, the largest species Courant number
    of the run above 5 (the explicit limit is 1), and no sub-cycles."""
    clen = S.contour_length()
    for scene in ("pocket", "emptying"):
        ref = S.build(case_dir / f"{scene}_ref", "hex", scene, "limitedCubic", "0.25")
        ref.run("granularSegregationFoam")
        rate = S.courant_rate(ref, 1e-5)
        case = S.build(case_dir / scene, "hex", scene, "limitedCubic",
                       "10, semi-implicit", rate)
        proc = case.run("granularSegregationFoam", check=False)
        r = S.classify(case, "hex", scene, "limitedCubic", "10, semi-implicit",
                       0.0, proc.returncode, clen)
        print(scene, r)
        assert r.finished and r.finite and r.bounded and r.conserved
        assert r.noNewExtrema
        assert "sub-cycles" not in proc.stdout
        co = [float(x) for x in re.findall(r"^Species Courant number max: (\S+)",
                                           proc.stdout, re.M)]
        assert max(co) > 5
        assert r.steps < 10


def test_stability_merge_replaces_only_the_rerun_runs():
    """gsf stability --merge: a rerun subset replaces the same runs of the
    file, the file's reference runs and every other run are kept."""
    def run(mesh, courant, wall):
        return S.Result(mesh, "emptying", "upwind", courant, 64, True, True, True, True,
                        True, float("nan"), float("nan"), 0.0, 0.0, 0.0, 0.0, 1, wall, "")
    old = [run("hex", S.REFERENCE_CO, 1.0), run("hex", "2, semi-implicit", 1.0),
           run("tet", S.REFERENCE_CO, 1.0), run("tet", "2, semi-implicit", 1.0)]
    new = [run("hex", S.REFERENCE_CO, 2.0), run("hex", "2, semi-implicit", 2.0),
           run("hex", "5, semi-implicit", 2.0)]
    out = S.merge_results(old, new)
    assert [(r.mesh, r.courant, r.wall) for r in out] == [
        ("hex", S.REFERENCE_CO, 1.0), ("hex", "2, semi-implicit", 2.0),
        ("tet", S.REFERENCE_CO, 1.0), ("tet", "2, semi-implicit", 1.0),
        ("hex", "5, semi-implicit", 2.0)]
