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
