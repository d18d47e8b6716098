"""Bulk flow models (bulkFlow in granularProperties): prescribed analytic
profiles with exactly divergence-free fluxes, frozen fields read once, and
their bad input."""
from __future__ import annotations

import math
import re
import shutil

import numpy as np
import pytest

from gsf import templates as T
from gsf.drum import block_mesh_dict
from gsf.foamcase import Case
from builders import ALL_MECHANISMS, lid_driven_box, periodic_slice

BINARY = {"fines": (5e-4, 2100.0), "coarse": (1e-3, 2100.0)}
ROTATION = ("bulkFlow { model prescribed; prescribedCoeffs { profile "
            "solidBodyRotation; origin (0 0 0); axis (0 0 1); omega constant 1; } }")


def drum(root, bulk_flow: str, end: float, n: int = 16) -> Case:
    """A full drum of radius 5 cm, uniform mixture with a fines-rich blob
    centred at (2 cm, 0), no gravity."""
    case = Case(root)
    dt = 0.25 * (math.pi * 0.05 / 2 / n) / 0.05          # Courant ~0.25
    steps = max(1, round(end / dt))
    case.write("system/controlDict", T.control_dict(end, end / steps,
                                                     write_interval=end))
    case.write("system/fvSchemes", T.fv_schemes())
    case.write("system/fvSolution", T.fv_solution())
    case.write("constant/g", T.gravity((0.0, 0.0, 0.0)),
               cls="uniformDimensionedVectorField")
    case.write("constant/granularProperties",
               T.granular_properties(BINARY, extra=bulk_flow))
    (case.root / "system" / "blockMeshDict").write_text(block_mesh_dict(0.05, n))
    case.run("blockMesh")
    C = case.cell_centres()
    blob = (C[:, 0] - 0.02) ** 2 + C[:, 1] ** 2 < 0.012 ** 2
    bc = "    wall { type zeroGradient; }\n    frontAndBack { type empty; }"
    case.write_scalar_field("f.fines", np.where(blob, 0.4, 0.05), bc)
    case.write_scalar_field("f.coarse", np.where(blob, 0.05, 0.4), bc)
    case.write_vector_field(
        "U", (0.0, 0.0, 0.0),
        "    wall { type fixedValue; value uniform (0 0 0); }\n"
        "    frontAndBack { type empty; }")
    case.write_scalar_field(
        "p_rgh", 0.0,
        "    wall { type fixedFluxPressure; value uniform 0; }\n"
        "    frontAndBack { type empty; }", dims="[1 -1 -2 0 0 0 0]")
    return case


def blob_centroid(case: Case, time: str) -> np.ndarray:
    C = case.cell_centres()
    V = case.cell_volumes()
    w = (case.read_field("f.fines", time) - 0.05) * V
    return np.array([(w * C[:, 0]).sum(), (w * C[:, 1]).sum()]) / w.sum()


def test_prescribed_rotation_turns_a_blob(case_dir):
    case = drum(case_dir, ROTATION, end=math.pi / 2)
    proc = case.run("granularSegregationFoam")
    div = float(re.search(r"max \|div\(phi\)\| = (\S+)", proc.stdout).group(1))
    V = case.cell_volumes()
    m0 = (case.read_field("f.fines", "0") * V).sum()
    end = case.times()[-1]
    m1 = (case.read_field("f.fines", end) * V).sum()
    c = blob_centroid(case, end)
    U = case.read_field("U", end)
    C = case.cell_centres()
    u_exact = np.c_[-C[:, 1], C[:, 0]]                 # omega z ^ x
    print(f"max |div phi| {div:.2e} 1/s, mass change {m1 / m0 - 1:.2e}, "
          f"centroid after a quarter turn {c * 100} cm (exact (0, 2))")
    assert div < 1e-12
    assert abs(m1 / m0 - 1) < 1e-13
    assert np.abs(U[:, :2] - u_exact).max() < 1e-14
    # the blob is carried a quarter turn (within a tenth of a cell)
    assert np.hypot(c[0], c[1] - 0.02) < 0.1 * (math.pi * 0.05 / 2 / 16)
    f = case.read_field("f.fines", end)
    assert f.min() >= 0.05 - 1e-12 and f.max() <= 0.4 + 1e-12


def test_frozen_model_equals_pimple_frozen_flow(case_dir):
    a = periodic_slice(case_dir / "pimple", n=50, steps=50)
    a.run("granularSegregationFoam")
    b = periodic_slice(case_dir / "model", n=50, steps=50)
    fvs = b.root / "system" / "fvSolution"
    fvs.write_text(fvs.read_text().replace("frozenFlow      yes", "frozenFlow      no"))
    gp = b.root / "constant" / "granularProperties"
    gp.write_text(gp.read_text() + "bulkFlow { model frozen; }\n")
    b.run("granularSegregationFoam")
    for s in ("fines", "coarse"):
        assert np.array_equal(a.read_field(f"f.{s}"), b.read_field(f"f.{s}"))
    assert np.array_equal(a.read_field("U"), b.read_field("U"))


def test_frozen_reads_a_converged_flow(case_dir):
    """Solve a lid-driven box for 200 steps, then transport the species from
    t = 0 in the flow of t = 0.2: U is that flow, unchanged, and the species
    move (the frozen flow is not zero)."""
    solved = lid_driven_box(case_dir / "solved", ALL_MECHANISMS, steps=200)
    solved.run("granularSegregationFoam")
    t1 = solved.times()[-1]
    frozen = case_dir / "frozen"
    shutil.copytree(solved.root, frozen)
    fz = Case(frozen)
    # the converged flow moves to time 5; the run starts again from 0
    (frozen / t1).rename(frozen / "5")
    cd = frozen / "system" / "controlDict"
    cd.write_text(re.sub(r"startFrom\s+\w+;", "startFrom startTime;", cd.read_text()))
    gp = frozen / "constant" / "granularProperties"
    gp.write_text(gp.read_text() + "bulkFlow { model frozen; frozenCoeffs { time 5; } }\n")
    fz.run("granularSegregationFoam")
    U_solved = solved.read_field("U", t1)
    U_frozen = fz.read_field("U", t1)
    assert np.array_equal(U_solved, U_frozen)
    f0 = fz.read_field("f.fines", "0")
    assert np.abs(fz.read_field("f.fines", t1) - f0).max() > 1e-3


@pytest.mark.parametrize(
    "bulk,expect",
    [
        ("bulkFlow { model precomputed; }", ["bulkFlow model", "precomputed", "prescribed"]),
        ("bulkFlow { model prescribed; prescribedCoeffs { profile vortex; } }",
         ["prescribedCoeffs", "vortex", "solidBodyRotation"]),
        ("bulkFlow { model prescribed; prescribedCoeffs { profile solidBodyRotation; "
         "axis (0 0 0); omega constant 1; } }", ["prescribedCoeffs", "axis"]),
        ("bulkFlow { model frozen; frozenCoeffs { time 7; } }", ["frozenCoeffs", "time", "7"]),
    ],
    ids=["unknown_model", "unknown_profile", "zero_axis", "missing_time"],
)
def test_bulk_flow_bad_input(case_dir, bulk, expect):
    case = drum(case_dir, bulk, end=0.01, n=8)
    proc = case.run("granularSegregationFoam", check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0
    msg = out[out.index("FATAL"):]
    assert "granularProperties" in msg
    for e in expect:
        assert e in msg, msg[:1500]
    assert "Starting time loop" not in out
