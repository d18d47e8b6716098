"""Small cases for the solver-level tests, built from Python."""
from __future__ import annotations

import re
import shutil
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np

from gsf.case.foamcase import Case, block_mesh_box
from gsf.case import templates as T
from gsf.mesh import hopper as H

from gsf.case.boxes import (ALL_MECHANISMS, BINARY, EMPTY_SIDES,  # noqa: F401
                       lid_driven_box, setup_system, slice_channel,
                       write_granular)


def periodic_slice(root: Path, n: int = 100, steps: int = 200,
                   f_scheme: str = "Gauss vanLeer") -> Case:
    """1D periodic channel (x in [0,1]), uniform U = 1 m/s, Co = 0.5; a sharp
    fines-rich slice in [0.3, 0.5]."""
    case = Case(root)
    dt = 0.5 / n
    setup_system(case, steps * dt, dt, frozen=True, f_scheme=f_scheme)
    write_granular(case, g=(0, 0, 0))
    slice_channel(case, n)
    return case


def closed_column(
    root: Path,
    n: int,
    height: float,
    fines: float | np.ndarray,
    coarse: float | np.ndarray,
    segregation: str,
    f_max: float,
    end_time: float,
    delta_t: float,
) -> Case:
    """A closed vertical 1D column (z in [0, height]), bulk at rest."""
    case = Case(root)
    setup_system(case, end_time, delta_t, frozen=True)
    write_granular(case, segregation=segregation, f_max=f_max)
    patches = """    walls { type wall; faces (bottom top); }
    frontAndBack { type empty; faces (left right front back); }"""
    block_mesh_box(case, (0.01, 0.01, height), (1, 1, n), patches)
    bc = "    walls { type zeroGradient; }\n" + EMPTY_SIDES
    case.write_scalar_field("f.fines", fines, bc)
    case.write_scalar_field("f.coarse", coarse, bc)
    case.write_vector_field("U", (0.0, 0.0, 0.0),
                            "    walls { type noSlip; }\n" + EMPTY_SIDES)
    case.write_scalar_field(
        "p_rgh", 0.0,
        "    walls { type fixedFluxPressure; value uniform 0; }\n" + EMPTY_SIDES,
        dims="[1 -1 -2 0 0 0 0]",
    )
    return case


def hopper_wedge(
    root: Path,
    end_time: float,
    cell_size: float = 0.008,
    fines: float = 0.6 * 0.452,
    coarse: float = 0.4 * 0.452,
    segregation: str = "model none;",
    mu: float = 1.0,
    wall: str = "type noSlip;",
    cylinder_height: float = 0.063,
    headspace: float = 0.016,
    viscosity: str | None = None,
) -> Case:
    """The paper's short hopper as a 5 degree wedge, filled to the top of its
    cylinder, with an air headspace above (the mesh's cylinder is taller by
    headspace)."""
    case = Case(root)
    setup_system(case, end_time, 1e-4, frozen=False, adjust=True, max_co=0.5,
                 functions=T.discharge_function(["orifice"]),
                 write_interval=end_time, n_correctors=3, non_orth=0,
                 c_alpha=1.0)
    write_granular(case, segregation=segregation, mu=mu, viscosity=viscosity)
    h = H.Hopper(cylinder_height=cylinder_height + headspace)
    fill = h.cone_height + cylinder_height
    nr, nzc, nzy = H.cells_for(h, cell_size)
    (case.root / "system" / "blockMeshDict").write_text(
        H.block_mesh_dict(h, nr, nzc, nzy))
    case.run("blockMesh")
    z = case.cell_centres()[:, 2]
    sides = ("    front { type wedge; }\n    back { type wedge; }\n"
             "    defaultFaces { type empty; }")
    open_f = "{ type inletOutlet; inletValue uniform 0; value uniform 0; }"
    for name, val in (("f.fines", fines), ("f.coarse", coarse)):
        case.write_scalar_field(
            name, np.where(z < fill, val, 0.0),
            f"    orifice {open_f}\n    top {open_f}\n"
            f"    walls {{ type zeroGradient; }}\n{sides}",
        )
    open_u = "{ type pressureInletOutletVelocity; value uniform (0 0 0); }"
    case.write_vector_field(
        "U", (0.0, 0.0, 0.0),
        f"    orifice {open_u}\n    top {open_u}\n    walls {{ {wall} }}\n{sides}",
    )
    open_p = "{ type totalPressure; p0 uniform 0; value uniform 0; }"
    case.write_scalar_field(
        "p_rgh", 0.0,
        f"    orifice {open_p}\n    top {open_p}\n"
        f"    walls {{ type fixedFluxPressure; value uniform 0; }}\n{sides}",
        dims="[1 -1 -2 0 0 0 0]",
    )
    return case


def run_test_app(case: Case, app: str, *args: str, mpi: bool = False,
                 check: bool = True, log: str = "log.test"):
    """Run one of applications/test's bitwise comparisons (serial, or
    mpirun -np 2 ... -parallel in a decomposed case): its process and the
    "key integer" lines it prints, as a dict."""
    cmd = ("mpirun", "-np", "2", app, "-parallel") if mpi else (app,)
    proc = case.run(*cmd, *args, log=log, check=check, mpi=mpi)
    out = re.findall(r"^([\w.]+) (-?\d+)$", proc.stdout, re.M)
    return proc, {k: int(v) for k, v in out}


def decomposed_copy(case: Case, root: Path) -> Case:
    """A copy of the case decomposed on 2 ranks (simple, 2 1 1)."""
    par = Case(root)
    shutil.copytree(case.root, par.root)
    par.write("system/decomposeParDict",
              "numberOfSubdomains 2;\nmethod simple;\ncoeffs { n (2 1 1); }\n")
    par.run("decomposePar")
    return par


def prepared_coarse_hopper(root: Path) -> Case:
    """tutorials/shortHopper6040 copied to root/shortHopper6040 and prepared
    at 5 mm (Allrun -coarse -prepare: the wedge mesh and initial fields)."""
    from gsf.case.foamcase import PROJECT
    case = Case(root / "shortHopper6040")
    shutil.copytree(PROJECT / "tutorials" / "shortHopper6040", case.root)
    case.run("./Allrun", "-coarse", "-prepare", case_flag=False)
    return case

