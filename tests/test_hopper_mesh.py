"""The parametric hopper wedge's orifice refinement (gsf hopper
--refine-orifice, tutorials' -refineOrifice): the default mesh is the
uniform one, and a graded cone keeps the geometry while its first axial
cell at the orifice is the cell size over N."""
from __future__ import annotations

import re
import shutil

import numpy as np
import pytest

from gsf.case.foamcase import PROJECT, Case
from gsf.mesh import hopper as H

TUTORIAL = PROJECT / "tutorials" / "shortHopper6040"


def test_no_refinement_is_the_uniform_mesh():
    h = H.Hopper(cylinder_height=0.079)
    for cell in (0.005, 0.0025, 0.00125):
        nr, nzc, nzy = H.cells_for(h, cell)
        assert H.orifice_grading(h.cone_height, cell, 1.0) == (nzc, 1.0)
    with pytest.raises(ValueError, match="< 1"):
        H.orifice_grading(h.cone_height, 0.0025, 0.5)


@pytest.mark.parametrize("refine", [2.0, 4.0])
def test_graded_cone(case_dir, refine):
    h = H.Hopper(cylinder_height=0.079)
    cell = 0.005
    uniform = Case(case_dir / "uniform")
    graded = Case(case_dir / "graded")
    H.write_wedge(uniform.root, h, cell)
    H.write_wedge(graded.root, h, cell, refine)
    for c in (uniform, graded):
        for f in ("controlDict", "fvSchemes", "fvSolution"):
            shutil.copy(TUTORIAL / "system" / f, c.root / "system" / f)
        c.run("blockMesh")
        log = c.run("checkMesh").stdout
        assert "Mesh OK." in log, log[-2000:]
    nr, _, nzy = H.cells_for(h, cell)
    nzc, grading = H.orifice_grading(h.cone_height, cell, refine)
    assert grading == refine
    C = graded.cell_centres()
    assert len(C) == nr * (nzc + nzy)
    # the same hopper: total volume to round-off
    assert graded.cell_volumes().sum() == pytest.approx(uniform.cell_volumes().sum(), rel=1e-9)
    # the first axial cell at the orifice is at most cell / N, the cone's
    # last one about the cell size (geometric growth)
    text = (graded.root / "constant" / "polyMesh" / "points").read_text()
    pts = np.array(re.findall(r"\(([-0-9.e+]+) ([-0-9.e+]+) ([-0-9.e+]+)\)", text), float)
    levels = np.unique(np.round(pts[:, 2], 12))
    cone = levels[levels <= h.cone_height + 1e-12]
    assert len(cone) == nzc + 1
    dz = np.diff(cone)
    assert dz[0] <= cell / refine * (1 + 1e-6)
    assert dz[0] > 0.8 * cell / refine
    assert 0.8 * cell < dz[-1] <= cell * (1 + 1e-6)
    assert np.all(np.diff(dz) > 0)          # growing away from the orifice


def test_3d_orifice_region_dictionary():
    """gsf hopper3d --refine-orifice: level 0 writes no region (the uniform
    mesh's dictionary); level L a searchable cylinder over the orifice and
    its arch at level L, the orifice faces at L."""
    from gsf.mesh import hopper3d as H3
    h = H.Hopper(cylinder_height=0.079)
    plain = H3.snappy_dict(h, 0.005, 0)
    assert "orificeRegion" not in plain and "refinementRegions { }" in plain
    assert re.search(r"orifice \{ level \(0 0\);", plain)
    s = H3.snappy_dict(h, 0.005, 3)
    assert re.search(r"orificeRegion \{ mode inside; levels \(\(1e15 3\)\); \}", s)
    assert re.search(r"orifice \{ level \(3 3\);", s)
    assert re.search(r"radius\s+0.0225;", s)           # r0 + 2 cells
    assert re.search(r"point2\s+\(0 0 0.025\);", s)     # one diameter up


def test_3d_refined_orifice_mesh(case_dir):
    """tutorials/hopper3D -refineOrifice 2 at 1 cm: snappyHexMesh gives a
    valid mesh whose cells on the orifice are a quarter of the background
    cell, and the cylinder's cells the background size."""
    import subprocess
    from gsf.case.foamcase import foam_env
    case = case_dir / "hopper3D"
    shutil.copytree(PROJECT / "tutorials" / "hopper3D", case,
                    ignore=shutil.ignore_patterns("0", "[1-9]*", "processor*",
                                                  "postProcessing", "log.*",
                                                  "polyMesh", "triSurface"))
    proc = subprocess.run(["bash", "-c", "./Allrun -cell 0.01 -refineOrifice 2 -np 1 -prepare"],
                          cwd=case, env=foam_env(), capture_output=True, text=True,
                          timeout=600)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    assert "Mesh OK." in (case / "log.checkMesh").read_text()
    c = Case(case)
    V, C = c.cell_volumes(), c.cell_centres()
    h = np.cbrt(V)
    r = np.hypot(C[:, 0], C[:, 1])
    near = (C[:, 2] < 0.004) & (r < 0.0125)
    far = C[:, 2] > 0.06
    assert near.sum() > 20
    assert h[near].max() < 0.3 * 0.01
    assert abs(np.median(h[far]) / 0.01 - 1) < 0.05


def test_3d_ogrid_is_the_true_hopper(case_dir):
    """gsf hopper --ogrid (hopper3D/Allrun -ogrid): the full 3D hopper as a
    blockMesh O-grid, checkMesh OK, the cell count of its blocks, the volume
    within 0.2 % of the hopper's (the 4n-sided polygon of the arcs: its
    deficit is 1 - sin(2 pi/4n)/(2 pi/4n)), no axis or wedge patch, every
    wall point on the cone or the cylinder to round-off (no staircase), and
    the cone graded to the orifice as the wedge's."""
    h = H.Hopper(cylinder_height=0.079)
    cell, refine = 0.005, 4.0
    case = Case(case_dir)
    H.write_ogrid(case.root, h, cell, refine)
    for f in ("controlDict", "fvSchemes", "fvSolution"):
        shutil.copy(PROJECT / "tutorials" / "hopper3D" / "system" / f, case.root / "system" / f)
    case.run("blockMesh")
    log = case.run("checkMesh").stdout
    assert "Mesh OK." in log, log[-2000:]
    n, m = H.ogrid_cells(h, cell)
    _, _, nzy = H.cells_for(h, cell)
    nzc, _ = H.orifice_grading(h.cone_height, cell, refine)
    vol = case.cell_volumes()
    assert len(vol) == (n * n + 4 * n * m) * (nzc + nzy)
    a = 2 * np.pi / (4 * n)
    deficit = 1 - np.sin(a) / a
    assert vol.sum() == pytest.approx(h.volume_2pi() * (1 - deficit), rel=2e-3)
    assert abs(vol.sum() / h.volume_2pi() - 1) < 2e-3
    boundary = (case.root / "constant" / "polyMesh" / "boundary").read_text()
    names = re.findall(r"\n\s*(\w+)\s*\n\s*\{", boundary)
    assert sorted(set(names) - {"FoamFile"}) == ["orifice", "top", "walls"]
    # the wall points: on r = radius_at(z)
    text = (case.root / "constant" / "polyMesh" / "points").read_text()
    pts = np.array(re.findall(r"\(([-0-9.e+]+) ([-0-9.e+]+) ([-0-9.e+]+)\)", text), float)
    r = np.hypot(pts[:, 0], pts[:, 1])
    rw = np.array([h.radius_at(z) for z in pts[:, 2]])
    on_wall = r > rw * (1 - 1e-6)
    assert np.all(r <= rw * (1 + 1e-9))
    # every level's wall ring: 4n points
    levels = np.unique(np.round(pts[:, 2], 12))
    assert len(levels) == nzc + nzy + 1
    assert on_wall.sum() == 4 * n * len(levels)
    dz = np.diff(levels[levels <= h.cone_height + 1e-12])
    assert dz[0] <= cell / refine * (1 + 1e-6)
