"""Hopper discharge rate with the mu(I) rheology against Beverloo.

Each run is the paper's short hopper (10.5 cm cylinder, 30 degree cone, 5
degree wedge) with its orifice diameter D changed, filled to a given height
of the cylinder with the 60/40 mixture, the granular viscosity of the muI
model (no calibration), Coulomb walls (mu_w 0.3) and no segregation (the
bulk flow alone).  The discharge rate W is the slope of the hopper's mass
against time while the free surface is still in the cylinder, between 10 %
discharged and the moment the surface reaches the cone (or 60 %).

Usage:
    /usr/bin/python3 -m gsf.beverloo OUTDIR [--diameters 0.015 0.02 ...]
        [--cell-size 0.0025] [--fill 0.063] [--mu-max 1000] [--jobs 2]
"""
from __future__ import annotations

import argparse
import math
import re
import shutil
import subprocess
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from gsf.foamcase import PROJECT, Case, read_table
from gsf.hopper import Hopper

TUTORIAL = PROJECT / "tutorials" / "shortHopper6040"
HEADSPACE = 0.016
F_BED = 0.452          # solids fraction of the fill (950/2100)
RHO_S = 2100.0


@dataclass
class Run:
    diameter: float
    fill: float                 # fill height in the cylinder [m]
    cell_size: float = 0.0025
    mu_max: float = 1000.0
    max_co: float = 0.25

    @property
    def name(self) -> str:
        return (f"D{self.diameter * 1e3:.0f}mm_fill{self.fill * 1e3:.0f}mm_"
                f"dx{self.cell_size * 1e4:.0f}_cap{self.mu_max:g}")


def _set(text: str, key: str, value: str) -> str:
    new, n = re.subn(rf"^(\s*{key}\s+)[^;]*;", rf"\g<1>{value};", text, flags=re.M)
    if n == 0:
        raise KeyError(key)
    return new


def prepare(run: Run, root: Path) -> Case:
    """Copy the tutorial and change geometry, fill, rheology and output."""
    if root.exists():
        shutil.rmtree(root)
    shutil.copytree(TUTORIAL, root)
    case = Case(root)
    h = Hopper(orifice_diameter=run.diameter,
               cylinder_height=run.fill + HEADSPACE)
    subprocess.run(
        ["/usr/bin/python3", "-m", "gsf.hopper", str(root),
         "--orifice-diameter", f"{run.diameter}",
         "--cylinder-height", f"{run.fill + HEADSPACE}",
         "--cell-size", f"{run.cell_size}"],
        check=True, capture_output=True, env=_env())
    case.run("blockMesh")
    shutil.copytree(root / "0.orig", root / "0", dirs_exist_ok=True)
    sf = root / "system" / "setFieldsDict"
    top = h.cone_height + run.fill
    sf.write_text(re.sub(r"box \(-1 -1 -1\) \(1 1 [0-9.eE+-]+\);",
                         f"box (-1 -1 -1) (1 1 {top:.6g});", sf.read_text()))
    case.run("setFields")
    gp = root / "constant" / "granularProperties"
    t = gp.read_text()
    t = re.sub(r"granularViscosity\s*\{.*?\n\}", "granularViscosity\n{\n"
               f"    model muI;\n    muICoeffs {{ muMax {run.mu_max:g}; }}\n}}",
               t, flags=re.S)
    t = re.sub(r"segregationFlux\s*\{.*?\n\}", "segregationFlux { model none; }",
               t, flags=re.S)
    gp.write_text(t)
    cd = root / "system" / "controlDict"
    t = cd.read_text()
    t = _set(t, "endTime", "20")
    t = _set(t, "maxCo", f"{run.max_co:g}")
    t = _set(t, "writeInterval", "100")
    t = _set(t, "radii", f"({run.diameter / 2:.6g})")
    t = _set(t, "stopAtFraction", "0.6")
    cd.write_text(t)
    return case


def _env() -> dict[str, str]:
    from gsf.foamcase import foam_env
    return dict(foam_env())


def cone_fraction(run: Run) -> float:
    """Share of the initial inventory held by the cone."""
    h = Hopper(orifice_diameter=run.diameter, cylinder_height=run.fill)
    r0, R, hc = run.diameter / 2, h.cylinder_diameter / 2, h.cone_height
    cone = math.pi * hc / 3 * (R * R + R * r0 + r0 * r0)
    return cone / (cone + math.pi * R * R * run.fill)


def discharge_rate(case: Case, run: Run) -> tuple[float, np.ndarray, np.ndarray]:
    """W [kg/s] of the full 360 degree hopper, and the time series."""
    path = next((case.root / "postProcessing").glob("*/0/granularDischarge.dat"))
    t = read_table(path)
    scale = 360.0 / Hopper().slice_angle
    m = (t["mass.fines"] + t["mass.coarse"]) * scale
    frac = 1 - m / m[0]
    end = min(0.6, 1 - cone_fraction(run))
    sel = (frac >= 0.1) & (frac <= end)
    if sel.sum() < 5:
        raise RuntimeError(f"{case.root}: too few samples in the cylinder phase")
    W = -np.polyfit(t["time"][sel], m[sel], 1)[0]
    return W, t["time"], m


def execute(run: Run, out: Path) -> dict[str, float]:
    case = prepare(run, out / run.name)
    t0 = time.time()
    case.run("granularSegregationFoam", timeout=7200)
    wall = time.time() - t0
    W, tt, m = discharge_rate(case, run)
    # steadiness: rate in the first and second half of the cylinder phase
    frac = 1 - m / m[0]
    end = min(0.6, 1 - cone_fraction(run))
    mid = 0.5 * (0.1 + end)
    w1 = -np.polyfit(tt[(frac >= 0.1) & (frac <= mid)], m[(frac >= 0.1) & (frac <= mid)], 1)[0]
    w2 = -np.polyfit(tt[(frac >= mid) & (frac <= end)], m[(frac >= mid) & (frac <= end)], 1)[0]
    np.savetxt(out / f"{run.name}.csv", np.c_[tt, m], delimiter=",",
               header="time_s,mass_kg", comments="")
    return {"D": run.diameter, "fill": run.fill, "cell": run.cell_size,
            "muMax": run.mu_max, "W": W, "W_first": w1, "W_second": w2,
            "wall_s": wall}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out", type=Path)
    ap.add_argument("--diameters", type=float, nargs="+",
                    default=[0.015, 0.02, 0.025, 0.03, 0.04])
    ap.add_argument("--fill", type=float, nargs="+", default=[0.063])
    ap.add_argument("--cell-size", type=float, default=0.0025)
    ap.add_argument("--mu-max", type=float, nargs="+", default=[1000.0])
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()
    a.out.mkdir(parents=True, exist_ok=True)
    runs = [Run(D, f, a.cell_size, mm) for D in a.diameters for f in a.fill
            for mm in a.mu_max]
    with ThreadPoolExecutor(a.jobs) as pool:
        rows = list(pool.map(lambda r: execute(r, a.out), runs))
    for r in rows:
        print(", ".join(f"{k} {v:.5g}" for k, v in r.items()))


if __name__ == "__main__":
    main()
