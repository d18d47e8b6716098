"""The wedge and the full 3D hopper with mu(I) (issue 12, point 6): the
paper's short hopper meshed as the 5 degree wedge (blockMesh, the cone
graded to the orifice) and in 3D (snappyHexMesh with the orifice's
refinement region, or with --mesh3d ogrid the blockMesh O-grid whose walls
are the true cone and cylinder), both with the orifice cells at the same
size, the same
case files otherwise, and the issue-12 numerics: the muI model with its
defaults, the full stress, maxCo 0.5, maxDeltaT 1e-4 s.  The paper's
segregation closures stay on (the tutorials'), so that the outflow
composition can be compared.

Each run stops at --stop discharged.  Compared: the discharge rate from 10 %
to the stop or --rate-to (full hopper: the wedge's times 360/5), the outflow fines
fraction in 20 bins of the discharged fraction over the bins reached by
both, the mass balance and the wall time.

Writes OUT/wedge3d.json and OUT/wedge3d.csv (the two curves) and merges
wedgeVs3DRateChange (3D over wedge minus 1) and wedgeVs3DCurveRMS into
--summary (with wedgeVs3DCurveTo, the discharged fraction the curves
cover, and wedgeVs3DMesh, the 3D mesh).

Usage:
    gsf wedge3d OUT [--work DIR] [--cell 0.005] [--level 2] [--stop 0.35]
        [--np 2] [--walls slip] [--mesh3d ogrid] [--rate-to 0.35]
        [--summary validation/silo/summary.json] [--reuse]
"""
from __future__ import annotations

import argparse
import json
import re
import shutil
import subprocess
import time
from pathlib import Path

import numpy as np

from gsf.case.foamcase import PROJECT, Case, foam_env
from gsf.mesh.hopper import FULL_SCALE
from gsf.post.discharge import measured_rate, read_discharge, segregation_in_time
from gsf.studies.beverloo import _set
from gsf.studies.silo import merge_summary

BINS = 20
IGNORE = shutil.ignore_patterns("0", "[1-9]*", "processor*", "postProcessing",
                                "log.*", "polyMesh", "triSurface", "*.foam")


def prepare(src: Path, root: Path, stop: float, walls: str = "") -> None:
    """Copy a tutorial and set mu(I), the full stress and the step limit;
    walls: "" the tutorial's Coulomb walls, else the U condition of the
    walls (slip: the wall friction out of the comparison)."""
    if root.exists():
        shutil.rmtree(root)
    shutil.copytree(src, root, ignore=IGNORE)
    gp = root / "constant" / "granularProperties"
    t = gp.read_text()
    t = re.sub(r"granularViscosity\s*\{.*?\n\}",
               "granularViscosity\n{\n    model muI;\n    muICoeffs { muMax 100; }\n}",
               t, flags=re.S)
    t = _set(t, "viscousStress", "full")
    gp.write_text(t)
    cd = root / "system" / "controlDict"
    t = cd.read_text()
    t = _set(t, "maxCo", "0.5")
    t = _set(t, "maxDeltaT", "1e-4")
    t = _set(t, "writeInterval", "100")
    t = _set(t, "stopAtFraction", f"{stop:g}")
    cd.write_text(t)
    if walls:
        u = root / "0.orig" / "U"
        t, n = re.subn(r"(\n    walls\s*\{)[^}]*\}", rf"\1 type {walls}; }}", u.read_text())
        if n != 1:
            raise KeyError(f"{u}: no walls entry")
        u.write_text(t)


def run(root: Path, args: list[str]) -> float:
    t0 = time.time()
    p = subprocess.run(["bash", "-c", "./Allrun " + " ".join(args)], cwd=root,
                       env=foam_env(), capture_output=True, text=True, timeout=14400)
    if p.returncode != 0:
        raise RuntimeError(f"{root}: Allrun failed\n{p.stdout[-3000:]}\n{p.stderr[-3000:]}")
    wall = time.time() - t0
    (root / "wallTime").write_text(f"{wall:.3f}\n")
    return wall


def measure(root: Path, scale: float, stop: float) -> dict:
    """stop: the end of the rate's window (from 10 % discharged)."""
    t = read_discharge(root)
    x, fines = segregation_in_time(t, "fines", BINS)
    reached = x + 0.5 / BINS <= t["dischargedFraction"][-1] + 1e-9
    return {"rate": measured_rate(t, 0.1, stop) * scale,
            "binCentres": x[reached].tolist(), "fines": fines[reached].tolist(),
            "balance": float(np.abs(t["balanceError"]).max()),
            "discharged": float(t["dischargedFraction"][-1]),
            "cells": Case(root).n_cells(),
            "wallS": float((root / "wallTime").read_text())}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out", type=Path)
    ap.add_argument("--work", type=Path, default=None)
    ap.add_argument("--cell", type=float, default=0.005, help="background cell size [m]")
    ap.add_argument("--level", type=int, default=2,
                    help="orifice refinement levels in 3D; the wedge's cone is "
                         "graded to cell / 2^level at the orifice")
    ap.add_argument("--stop", type=float, default=0.35)
    ap.add_argument("--rate-to", type=float, default=None,
                    help="end of the rate's window, discharged fraction (from 0.1; "
                         "default --stop): a run to a later --stop compares the "
                         "composition curves further")
    ap.add_argument("--np", type=int, default=2, help="MPI ranks of the 3D run")
    ap.add_argument("--walls", default="",
                    help="U condition of the walls instead of the tutorials' "
                         "Coulomb friction (e.g. slip); not merged into --summary")
    ap.add_argument("--mesh3d", choices=("snappy", "ogrid"), default="snappy",
                    help="the 3D mesh: snappyHexMesh (the tutorial's default) or the "
                         "blockMesh O-grid (hopper3D/Allrun -ogrid: true walls, no axis)")
    ap.add_argument("--summary", type=Path, default=None)
    ap.add_argument("--reuse", action="store_true")
    a = ap.parse_args(argv)
    a.out.mkdir(parents=True, exist_ok=True)
    work = a.work or a.out / "cases"
    work.mkdir(parents=True, exist_ok=True)
    cases = {
        "wedge": (PROJECT / "tutorials" / "shortHopper6040", FULL_SCALE,
                  ["-cell", f"{a.cell:g}", "-refineOrifice", f"{2 ** a.level:g}"]),
        "3D": (PROJECT / "tutorials" / "hopper3D", 1.0,
               ["-cell", f"{a.cell:g}", "-refineOrifice", f"{a.level}",
                "-np", f"{a.np}"] + (["-ogrid"] if a.mesh3d == "ogrid" else [])),
    }
    res = {"cell": a.cell, "orificeCell": a.cell / 2 ** a.level, "stop": a.stop,
           "rateTo": a.rate_to or a.stop,
           "walls": a.walls or "coulombWallFriction", "mesh3d": a.mesh3d}
    for name, (src, scale, args) in cases.items():
        root = work / name
        if not (a.reuse and (root / "wallTime").exists()):
            prepare(src, root, a.stop, a.walls)
            run(root, args)
        res[name] = measure(root, scale, a.rate_to or a.stop)
        print(f"{name}: {res[name]['cells']} cells, rate {res[name]['rate']:.5f} kg/s, "
              f"{res[name]['wallS']:.0f} s, balance {res[name]['balance']:.1e}", flush=True)
    n = min(len(res["wedge"]["fines"]), len(res["3D"]["fines"]))
    d = np.array(res["3D"]["fines"][:n]) - np.array(res["wedge"]["fines"][:n])
    res["rateChange"] = res["3D"]["rate"] / res["wedge"]["rate"] - 1
    res["curveRMS"] = float(np.sqrt(np.mean(d ** 2))) if n else None
    res["curveMax"] = float(np.abs(d).max()) if n else None
    res["curveTo"] = res["wedge"]["binCentres"][n - 1] + 0.5 / BINS if n else None
    (a.out / "wedge3d.json").write_text(json.dumps(res, indent=2) + "\n")
    with open(a.out / "wedge3d.csv", "w") as fh:
        fh.write("dischargedFraction,finesWedge,fines3D\n")
        for i in range(n):
            fh.write(f"{res['wedge']['binCentres'][i]:.6g},{res['wedge']['fines'][i]:.6g},"
                     f"{res['3D']['fines'][i]:.6g}\n")
    if not a.walls:
        merge_summary(a.summary or a.out / "summary.json", {
            "wedgeVs3DRateChange": res["rateChange"],
            "wedgeVs3DCurveRMS": res["curveRMS"],
            "wedgeVs3DCurveTo": res["curveTo"],
            "wedgeVs3DMesh": a.mesh3d,
        })
    print(json.dumps({k: res[k] for k in ("rateChange", "curveRMS", "curveMax", "curveTo")}))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
