"""gsf siloaxi (issue 12, points 2, 4, 5): the case it prepares, the run
names (the runs of gsf beverloo before these options keep theirs, so that
--reuse finds them), the exponents, the mesh and fill-height changes and
the merge into issue 12's summary.json."""
import json
import re

import numpy as np
import pytest

from gsf.case.foamcase import Case
from gsf.mesh.hopper import Hopper, cells_for, orifice_grading
from gsf.studies import beverloo as B
from gsf.studies import siloaxi as S
from gsf.studies.silo import merge_summary


def test_old_run_names_unchanged():
    assert B.Run(0.025, 0.063).name == "D25mm_fill63mm_dx25_cap100"
    assert B.Run(0.02, 0.063, 0.00125, mu_constant=16).name == "D20mm_fill63mm_dx12_mu16"
    r = S.make_run(0.0105, (0.0025, 8))
    assert r.name == "D10.5mm_fill63mm_dx25_cap100_refine8_full_dt0.0001_stop0.35"
    # every option of the sweep is in the name: no two runs share a folder
    names = {S.make_run(D, m, f).name for D in (0.0105, 0.015) for m in
             ((0.0025, 4), (0.0025, 8), (0.00125, 4)) for f in (0.063, 0.126)}
    assert len(names) == 12


def test_prepared_case(case_dir):
    run = S.make_run(0.021, (0.0025, 4))
    B.prepare(run, case_dir)
    gp = (case_dir / "constant" / "granularProperties").read_text()
    cd = (case_dir / "system" / "controlDict").read_text()
    assert re.search(r"^viscousStress\s+full;", gp, re.M)
    assert re.search(r"model muI;", gp) and re.search(r"model none;", gp)
    assert re.search(r"^maxDeltaT\s+0.0001;", cd, re.M)
    assert re.search(r"^maxCo\s+0.5;", cd, re.M)
    assert re.search(r"stopAtFraction\s+0.35;", cd)
    assert re.search(r"radii\s+\(0.0105\);", cd)
    # the cone graded to a quarter of the cell at the orifice
    bm = (case_dir / "system" / "blockMeshDict").read_text()
    assert re.search(r"simpleGrading \(1 1 4\)", bm)
    h = Hopper(orifice_diameter=0.021, cylinder_height=0.063 + B.HEADSPACE)
    nr, _, nzy = cells_for(h, 0.0025)
    nzc, grading = orifice_grading(h.cone_height, 0.0025, 4)
    assert grading == 4
    assert Case(case_dir).n_cells() == nr * (nzc + nzy)


def test_exponents():
    D = np.array([0.0105, 0.015, 0.021, 0.03, 0.042])
    W = 3.0 * D ** 2.5
    assert S.exponent(D, W) == pytest.approx(2.5, abs=1e-12)
    Wk = 3.0 * (D - S.K_BEVERLOO * S.D_MEAN) ** 2.5
    assert S.exponent(D, Wk, S.K_BEVERLOO) == pytest.approx(2.5, abs=1e-12)
    # a continuum without the empty annulus (k = 0) fitted with k = 1.5
    # gives a smaller exponent
    assert S.exponent(D, W, S.K_BEVERLOO) < 2.4


def _row(D, cell, refine, W, fill=S.FILL):
    return {"D": D, "cell": cell, "refine": refine, "W": W, "fill": fill,
            "outTop": 0.0, "balance": 1e-15, "ratio": W / 0.1, "ratio_cone": W / 0.12}


def test_analyse_mesh_and_fill_change():
    meshes = [(0.0025, 4), (0.0025, 8)]
    rows = [_row(D, *m, W) for m, k in zip(meshes, (1.0, 1.02))
            for D, W in ((0.015, 0.07 * k), (0.021, 0.17), (0.03, 0.43))]
    rows += [_row(0.021, 0.0025, 8, 0.17 * 1.025, fill=0.126),
             _row(0.021, 0.0025, 8, 0.17 * 0.99, fill=0.0315)]
    res = S.analyse(rows, meshes, 0.021)
    assert res["meshChange"]["0.015"] == pytest.approx(0.02)
    assert res["meshChange"]["0.021"] == pytest.approx(0.0)
    assert res["fillHeightChange"] == pytest.approx(1.025 / 0.99 - 1)
    assert set(res["exponent"]) == {"0.0025:4", "0.0025:8"}
    assert res["meshChange"] and res["meshChangeMax"] == pytest.approx(0.02)
    # a finer bulk mesh for one diameter counts against the finest mesh
    rows.append(_row(0.021, 0.00125, 4, 0.17 * 0.95))
    res = S.analyse(rows, meshes, 0.021)
    assert res["checkChange"]["0.00125:4@0.021"] == pytest.approx(-0.05)
    assert res["meshChangeMax"] == pytest.approx(0.05)
    # a run that burst out of the top is not in the fits
    rows.append(dict(_row(0.042, 0.0025, 8, 5.0), outTop=0.1))
    assert S.analyse(rows, meshes, 0.021)["diameters"]["0.0025:8"] == [0.015, 0.021, 0.03]


def test_merge_summary(tmp_path):
    p = tmp_path / "summary.json"
    p.write_text(json.dumps({"sandglass": [1], "meshChangeMaxSandglass": 0.9}))
    s = merge_summary(p, {"meshChangeMaxHopper": -0.02, "axisymmetricExponent": 2.5})
    assert s["meshChangeMax"] == pytest.approx(0.9)
    assert s["sandglass"] == [1] and s["axisymmetricExponent"] == 2.5
    assert s["wedgeVs3DCurveRMS"] is None
    s = merge_summary(p, {"meshChangeMaxSandglass": 0.01})
    assert s["meshChangeMax"] == pytest.approx(0.02)
    assert json.loads(p.read_text()) == s


@pytest.mark.parametrize("tutorial", ["shortHopper6040", "hopper3D"])
def test_wedge3d_prepare(case_dir, tutorial):
    """gsf wedge3d's copies of the two tutorials: mu(I), the full stress,
    the step limit and the stop, nothing else of the case files changed."""
    from gsf.case.foamcase import PROJECT
    from gsf.studies import wedge3d as W3
    src = PROJECT / "tutorials" / tutorial
    W3.prepare(src, case_dir / "c", 0.35)
    gp = (case_dir / "c" / "constant" / "granularProperties").read_text()
    cd = (case_dir / "c" / "system" / "controlDict").read_text()
    assert re.search(r"^viscousStress\s+full;", gp, re.M)
    assert re.search(r"model muI;\s*muICoeffs \{ muMax 100; \}", gp)
    assert re.search(r"model\s+composite;", gp)          # the closures stay
    assert re.search(r"^maxDeltaT\s+1e-4;", cd, re.M)
    assert re.search(r"stopAtFraction\s+0.35;", cd)
    for f in ("system/fvSchemes", "system/fvSolution", "0.orig/U", "Allrun"):
        assert (case_dir / "c" / f).read_text() == (src / f).read_text()
    assert not (case_dir / "c" / "0").exists()


def test_wedge3d_slip_walls(case_dir):
    """--walls slip replaces the Coulomb walls' U condition, and only it."""
    from gsf.case.foamcase import PROJECT
    from gsf.studies import wedge3d as W3
    src = PROJECT / "tutorials" / "shortHopper6040"
    W3.prepare(src, case_dir / "c", 0.35, "slip")
    u = (case_dir / "c" / "0.orig" / "U").read_text()
    assert "coulombWallFriction" not in u
    assert re.search(r"\n    walls\s*\{ type slip; \}", u)
    ref = (src / "0.orig" / "U").read_text()
    assert u.count("type") == ref.count("type") and "front           { type wedge; }" in u
