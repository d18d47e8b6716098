"""The wedge's step count: the paper's short hopper (tutorials/shortHopper6040)
on the blockMesh wedge and on the gmsh wedge at the same cell size, each
against the full 3D hopper's outflow curve at that size.

The blockMesh wedge's cone is one block with the same number of radial
cells at every height, so its cells are compressed radially toward the
orifice (at 2.5 mm: 21 cells over the orifice radius of 12.5 mm, 0.60 mm
wide); the gmsh wedge meshes the profile with cells of the target size
everywhere.  Both run the tutorial unchanged otherwise (its Allrun, with
-gmsh for the second).  Writes wedgeMesh.json (steps, wall time, cells, the
cells of the orifice row, rate, discharged fraction, the
RMS and largest difference of the 20-bin outflow curves against each other
and against the 3D run of validation/hopper3D), wedgeMesh.csv (the curves)
and wedgeMesh.png.

Two more runs of the blockMesh wedge with the tutorial's setting before
issue 16 point 5, three PISO correctors instead of five: blockMesh3 at the
adjustable step (at 2.5 mm the step hovers at the limit where the
correctors' velocity error grows, below the Courant number's), and
blockMesh3SmallStep with maxDeltaT 0.2 s/m times the cell size (5e-4 s at
2.5 mm), where three correctors are stable: the answer of that setting
without the instability.

Usage: gsf wedgemesh OUTDIR [--cell 0.0025] [--reference-3d DIR] [--reuse]
"""
from __future__ import annotations

import argparse
import csv
import json
import re
import subprocess
import time
from pathlib import Path

import numpy as np

from gsf.case import dictedit
from gsf.case.foamcase import PROJECT, Case, copy_inputs, foam_env
from gsf.mesh.hopper import FULL_SCALE
from gsf.post import discharge as Dis

TUTORIAL = PROJECT / "tutorials" / "shortHopper6040"
REFERENCE_3D = PROJECT / "validation" / "hopper3D" / "cell2.5mm"
BINS = 20
VARIANTS = {"blockMesh": [], "blockMesh3": [], "blockMesh3SmallStep": [], "gmsh": ["-gmsh"]}
SMALL_STEP_PER_CELL = 0.2     # [s/m]: maxDeltaT of blockMesh3SmallStep over the cell size


def run(case: Path, cell: float, opts: list[str]) -> float:
    """The tutorial's Allrun in a copy; its wall time [s]."""
    t0 = time.perf_counter()
    with open(case / "log.Allrun", "w") as log:
        proc = subprocess.run(["./Allrun", "-cell", f"{cell:g}", *opts], cwd=case,
                              env=dict(foam_env(), PWD=str(case)),
                              stdout=log, stderr=subprocess.STDOUT)
    if proc.returncode != 0:
        raise RuntimeError(f"{case}: Allrun failed (see {case}/log.Allrun and log.*)")
    wall = time.perf_counter() - t0
    (case / "wallTime").write_text(f"{wall:.3f}\n")
    return wall


def setting_before(case: Path, cell: float, small_step: bool) -> None:
    """The tutorial's setting before issue 16 point 5 in a copy: three
    pressure correctors; small_step: maxDeltaT SMALL_STEP_PER_CELL * cell."""
    fvs = case / "system" / "fvSolution"
    text = fvs.read_text()
    new = dictedit.set_entry(text, "PIMPLE/nCorrectors", "3")
    if new == text:
        raise RuntimeError(f"{fvs}: PIMPLE/nCorrectors not changed")
    fvs.write_text(new)
    if small_step:
        cd = case / "system" / "controlDict"
        cd.write_text(dictedit.set_entry(cd.read_text(), "maxDeltaT",
                                         f"{SMALL_STEP_PER_CELL * cell:g}"))


def orifice_row(case: Case, cell: float) -> int:
    """Cells in the orifice row: centres less than 0.75 cell sizes above
    the orifice plane (z = 0)."""
    return int(np.count_nonzero(case.cell_centres()[:, 2] < 0.75 * cell))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out", type=Path)
    ap.add_argument("--cell", type=float, default=0.0025, help="cell size [m]")
    ap.add_argument("--reference-3d", type=Path, default=REFERENCE_3D,
                    help="folder of a gsf hopper3dreport comparison at this cell size "
                         "(segregationInTime3D.csv, comparison.json)")
    ap.add_argument("--work", type=Path, default=None)
    ap.add_argument("--reuse", action="store_true",
                    help="post-process finished runs in WORK instead of running them")
    a = ap.parse_args()
    a.out.mkdir(parents=True, exist_ok=True)
    work = a.work or a.out / "cases"
    work.mkdir(parents=True, exist_ok=True)

    ref_rows = list(csv.DictReader(open(a.reference_3d / "segregationInTime3D.csv")))
    x = np.array([float(r["dischargedFraction"]) for r in ref_rows])
    curve3d = np.array([float(r["fines3D"]) for r in ref_rows])
    ref = json.loads((a.reference_3d / "comparison.json").read_text())["3D"]

    res: dict = {"3D": {k: ref[k] for k in ("cells", "steps", "rate_kg_s", "end_time",
                                              "discharged")}}
    curves = {}
    for name, opts in VARIANTS.items():
        case = work / name
        if not a.reuse:
            if case.exists():
                import shutil
                shutil.rmtree(case)
            copy_inputs(TUTORIAL, case)
            if name.startswith("blockMesh3"):
                setting_before(case, a.cell, name == "blockMesh3SmallStep")
            wall = run(case, a.cell, opts)
        else:
            wall = float((case / "wallTime").read_text())
        table = Dis.read_discharge(case)
        xs, y = Dis.segregation_in_time(table, "fines", BINS)
        curves[name] = y
        c = Case(case)
        res[name] = dict(cells=c.n_cells(), steps=len(table["time"]), wall_s=wall,
                         orifice_row_cells=orifice_row(c, a.cell),
                         rate_kg_s=float(Dis.measured_rate(table)) * FULL_SCALE,
                         end_time=float(table["time"][-1]),
                         discharged=float(table["dischargedFraction"][-1]),
                         max_balance_error=float(np.abs(table["balanceError"]).max()),
                         steps_over_3D=len(table["time"]) / ref["steps"])

    def diff(u, v):
        d = np.abs(u - v)
        ok = np.isfinite(d)
        return {"rms": float(np.sqrt(np.mean(d[ok] ** 2))), "max": float(d[ok].max())}

    res["curves"] = {"gmsh_vs_blockMesh": diff(curves["gmsh"], curves["blockMesh"]),
                     "blockMesh_vs_3D": diff(curves["blockMesh"], curve3d),
                     "gmsh_vs_3D": diff(curves["gmsh"], curve3d),
                     "blockMesh_vs_blockMesh3": diff(curves["blockMesh"], curves["blockMesh3"]),
                     "blockMesh_vs_blockMesh3SmallStep":
                         diff(curves["blockMesh"], curves["blockMesh3SmallStep"]),
                     "blockMesh3_vs_blockMesh3SmallStep":
                         diff(curves["blockMesh3"], curves["blockMesh3SmallStep"]),
                     "blockMesh3_vs_3D": diff(curves["blockMesh3"], curve3d),
                     "gmsh_vs_blockMesh3": diff(curves["gmsh"], curves["blockMesh3"])}
    (a.out / "wedgeMesh.json").write_text(json.dumps(res, indent=1) + "\n")
    with open(a.out / "wedgeMesh.csv", "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["dischargedFraction", "fines3D", "finesBlockMesh", "finesGmsh",
                    "finesBlockMesh3", "finesBlockMesh3SmallStep"])
        for row in zip(x, curve3d, curves["blockMesh"], curves["gmsh"], curves["blockMesh3"],
                       curves["blockMesh3SmallStep"]):
            w.writerow([f"{row[0]:.3f}"] + [f"{v:.6f}" for v in row[1:]])

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    ax.plot(x, curve3d, "ko-", ms=4, label=f"3D: {ref['steps']} steps, "
            f"{ref['rate_kg_s']:.3f} kg/s")
    labels = {"blockMesh": "blockMesh wedge", "gmsh": "gmsh wedge",
              "blockMesh3": "blockMesh, 3 correctors",
              "blockMesh3SmallStep": "blockMesh, 3 correctors, small step"}
    for name, st in (("blockMesh", "s--"), ("gmsh", "^-"), ("blockMesh3", "x:"),
                     ("blockMesh3SmallStep", "d-.")):
        r = res[name]
        ax.plot(x, curves[name], st, ms=4,
                label=f"{labels[name]}: {r['steps']} steps, {r['rate_kg_s']:.3f} kg/s")
    ax.set_xlabel("fraction of the inventory discharged")
    ax.set_ylabel("fines mass fraction of the outflow")
    ax.set_title(f"Short hopper, {1e3 * a.cell:g} mm cells: the two wedges and the 3D mesh",
                 fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(a.out / "wedgeMesh.png", dpi=110)
    plt.close(fig)
    print(json.dumps(res, indent=1))


if __name__ == "__main__":
    main()
