"""Scaling part of the benchmark (bench/run): cost per time step of
granularSegregationFoam on the 3D hopper (tutorials/hopper3D, snappyHexMesh)
from a few thousand to half a million cells, serial and on 2 ranks, with
peak memory; and the serial/parallel difference of the outlet curve.

Every size starts from the same flowing state: the 5 mm hopper run to
t = 0.5 s (discharge under way, shear zones and percolation active),
mapped onto the finer mesh with mapFields (inverse-distance interpolation,
bounded).  The time step is fixed at that run's step scaled with the cell
size (the same Courant number on every mesh); the cost per step is the
difference of a long and a short run (start-up, mesh and field reading
cancel).

Usage: gsf benchscale OUTDIR [--cells 0.006 0.004 ...]
       [--parallel-cell 0.0016]
"""
from __future__ import annotations

import argparse
import json
import re
import shutil
import subprocess
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from gsf.case.foamcase import PROJECT, Case, copy_inputs, foam_env
from gsf.post.discharge import read_discharge, segregation_in_time

REF_CELL = 0.005
MAP_TIME = 0.5


@dataclass
class StepCost:
    """Cost per step [s], peak memory [MB] and cells of one configuration."""
    cell: float
    cells: int
    ranks: int
    steps: tuple[int, int]
    per_step: float
    peak_mb: float
    iterations: dict[str, float] | None = None


def solver_iterations(log: str) -> dict[str, float]:
    """Linear-solver iterations per time step of a run's log: p_rgh (all
    correctors), U (sum of the components), species (all f.*)."""
    steps = max(1, len(re.findall(r"\nTime = ", log)))
    out = {}
    for key, pat in (("p_rgh", r"Solving for p_rgh,"), ("U", r"Solving for U[xyz],"),
                     ("f", r"Solving for f\.[^,]+,")):
        its = re.findall(pat + r".*No Iterations (\d+)", log)
        out[key] = sum(int(i) for i in its) / steps
    return out


def _allrun(case: Path, *args: str, timeout: float = 3600) -> None:
    proc = subprocess.run(["bash", "./Allrun", *args], cwd=case, env=foam_env(),
                          capture_output=True, text=True, timeout=timeout)
    if proc.returncode != 0:
        raise RuntimeError(f"Allrun {' '.join(args)} failed in {case}:\n"
                           f"{proc.stdout[-2000:]}{proc.stderr[-2000:]}")


def _set(case: Case, key: str, value: str) -> None:
    cd = case.root / "system" / "controlDict"
    text = cd.read_text()
    if re.search(rf"\n{key}\s+[^;]*;", text):
        text = re.sub(rf"\n{key}\s+[^;]*;", f"\n{key} {value};", text)
    else:
        text = text.replace("\nstopAt", f"\n{key} {value};\nstopAt", 1)
    cd.write_text(text)


def prepare(root: Path, cell: float, renumber: bool = True) -> Case:
    """The 3D hopper meshed at a cell size (snappyHexMesh, renumbered unless
    told not to), initial fields set; the tutorial's Allrun -prepare."""
    case = copy_inputs(PROJECT / "tutorials" / "hopper3D", root)
    _allrun(case.root, "-cell", f"{cell}", "-prepare", *([] if renumber else ["-no-renumber"]))
    return case


def reference(root: Path) -> tuple[Case, float]:
    """The 5 mm hopper run serially to MAP_TIME; returns it and the median
    time step of its last 50 steps."""
    case = prepare(root, REF_CELL)
    _set(case, "endTime", f"{MAP_TIME}")
    _set(case, "writeInterval", f"{MAP_TIME}")
    case.run("granularSegregationFoam")
    log = (case.root / "log.granularSegregationFoam").read_text()
    dts = [float(x) for x in re.findall(r"\ndeltaT = ([0-9.eE+-]+)", log)]
    return case, float(np.median(dts[-50:]))


def flowing(root: Path, cell: float, ref: Case, dt_ref: float, renumber: bool = True) -> Case:
    """The hopper at a cell size started from the reference's flow at
    MAP_TIME, fixed step dt_ref * cell/REF_CELL, no output."""
    case = prepare(root, cell, renumber)
    case.run("mapFields", str(ref.root.resolve()), "-consistent", "-sourceTime", f"{MAP_TIME}")
    cd = case.root / "system" / "controlDict"
    text = re.sub(r"\nfunctions\s*\{.*", "\n", cd.read_text(), flags=re.S)
    cd.write_text(text)
    # The first steps on the finer mesh adjust the mapped velocity, and the
    # paper's shear-induced drift (grad|u|/|u|) peaks there: 26 species
    # sub-steps in the second step at 1.6 mm, 106 at 1.2 mm (more than the
    # default cap of 100).  The cap raised: the transient is in the short
    # and the long run alike and cancels in the cost per step
    fvs = case.root / "system" / "fvSolution"
    text, n = re.subn(r'(\n    "f\\\.\.\*"\n    \{\n)', r"\1        maxSubCycles    1000;\n",
                      fvs.read_text(), count=1)
    if n != 1:
        raise RuntimeError(f'{fvs}: no "f\\..*" solver entry')
    fvs.write_text(text)
    for key, val in (("adjustTimeStep", "no"), ("deltaT", f"{dt_ref * cell / REF_CELL:.6g}"),
                     ("writeControl", "timeStep"), ("writeInterval", "1000000"),
                     ("startFrom", "startTime")):
        _set(case, key, val)
    return case


def timed(case: Case, steps: int, ranks: int) -> tuple[float, float]:
    """Wall time [s] and peak memory [MB, summed over ranks] of a run of
    `steps` fixed steps from time 0."""
    dt = float(re.search(r"\ndeltaT\s+([^;]+);", (case.root / "system" / "controlDict")
                         .read_text()).group(1))
    _set(case, "endTime", f"{steps * dt:.10g}")
    env = foam_env()
    if ranks == 1:
        cmd = ["/usr/bin/time", "-v", "granularSegregationFoam"]
    else:
        cmd = ["/usr/bin/time", "-v", "mpirun", "--allow-run-as-root", "--oversubscribe",
               "-np", str(ranks), "granularSegregationFoam", "-parallel"]
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, cwd=case.root, env=env, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    log = case.root / f"log.bench.{ranks}.{steps}"
    log.write_text(proc.stdout + proc.stderr)
    keep = case.root.parent / "logs" / case.root.name
    keep.mkdir(parents=True, exist_ok=True)
    shutil.copy(log, keep / log.name)
    if proc.returncode != 0:
        raise RuntimeError(f"run failed in {case.root}:\n{proc.stderr[-2000:]}")
    # /usr/bin/time reports the largest process of the tree (mpirun's
    # children included): the rank's peak; times ranks for the total
    rss = float(re.search(r"Maximum resident set size \(kbytes\): (\d+)", proc.stderr).group(1))
    return wall, ranks * rss / 1024


def step_cost(case: Case, cell: float, ranks: int, steps: tuple[int, int],
              repeats: int) -> StepCost:
    if ranks > 1 and not (case.root / f"processor{ranks - 1}").exists():
        dpd = case.root / "system" / "decomposeParDict"
        t = dpd.read_text()
        t = re.sub(r"\nnumberOfSubdomains\s+\d+;", f"\nnumberOfSubdomains {ranks};", t)
        t = re.sub(r"\n    n\s+\([^)]*\);", f"\n    n           ({ranks} 1 1);", t)
        dpd.write_text(t)
        case.run("decomposePar", "-force")
    best, mem = float("inf"), 0.0
    for _ in range(repeats):
        w1, _m = timed(case, steps[0], ranks)
        w2, m2 = timed(case, steps[1], ranks)
        best = min(best, (w2 - w1) / (steps[1] - steps[0]))
        mem = max(mem, m2)
    its = solver_iterations((case.root / f"log.bench.{ranks}.{steps[1]}").read_text())
    return StepCost(cell, case.n_cells(), ranks, steps, best, mem, its)


def steps_for(cells: int) -> tuple[int, int]:
    """Short and long run lengths: about 2e7 cell-steps in the long run
    (10 to 400 steps)."""
    n = int(min(400, max(20, 2e7 / cells)))
    return max(4, n // 4), n


def outlet_parallel(work: Path, cell: float) -> dict:
    """The whole 3D discharge at `cell`, serial and on 2 ranks: outlet
    curves (segregation in time, discharged fraction) and wall times."""
    out = {}
    tables = {}
    for ranks in (1, 2):
        case = copy_inputs(PROJECT / "tutorials" / "hopper3D", work / f"outlet{ranks}")
        t0 = time.perf_counter()
        _allrun(case.root, "-cell", f"{cell}", "-np", str(ranks))
        out[f"wall{ranks}"] = time.perf_counter() - t0
        tables[ranks] = read_discharge(case.root)
    a, b = tables[1], tables[2]
    _, ya = segregation_in_time(a, "fines", 20)
    _, yb = segregation_in_time(b, "fines", 20)
    fb = np.interp(a["time"], b["time"], b["dischargedFraction"])
    out.update(
        cell=cell,
        segregationMaxDiff=float(np.nanmax(np.abs(ya - yb))),
        segregationRmsDiff=float(np.sqrt(np.nanmean((ya - yb) ** 2))),
        dischargedMaxDiff=float(np.abs(fb - a["dischargedFraction"]).max()),
        balance1=float(np.abs(a["balanceError"]).max()),
        balance2=float(np.abs(b["balanceError"]).max()),
        curve1=[float(v) for v in ya], curve2=[float(v) for v in yb],
    )
    return out


def run(out: Path, cells: list[float], parallel_cell: float, outlet_cell: float) -> dict:
    work = out.resolve() / "cases" / "scale"
    work.mkdir(parents=True, exist_ok=True)
    ref, dt_ref = reference(work / "ref")
    serial: list[StepCost] = []
    par: list[StepCost] = []
    for h in sorted(set(cells) | {parallel_cell}, reverse=True):
        case = flowing(work / f"h{h * 1e4:.0f}", h, ref, dt_ref)
        n = case.n_cells()
        steps = steps_for(n)
        repeats = 2 if n < 1e5 else 1
        s = step_cost(case, h, 1, steps, repeats)
        print(json.dumps(asdict(s)), flush=True)
        if h in cells:
            serial.append(s)
        if h == parallel_cell:
            p = step_cost(case, h, 2, steps, repeats)
            print(json.dumps(asdict(p)), flush=True)
            par += [s, p]
        shutil.rmtree(case.root, ignore_errors=True)
    result = {"dtRef": dt_ref, "serial": [asdict(s) for s in serial],
              "parallel": [asdict(s) for s in par],
              "outlet": outlet_parallel(work, outlet_cell)}
    (out / "scaling.json").write_text(json.dumps(result, indent=1))
    return result


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out", type=Path)
    ap.add_argument("--cells", type=float, nargs="+",
                    default=[0.006, 0.004, 0.0026, 0.0016, 0.0012])
    ap.add_argument("--parallel-cell", type=float, default=0.0016)
    ap.add_argument("--outlet-cell", type=float, default=0.005)
    a = ap.parse_args()
    print(json.dumps(run(a.out, a.cells, a.parallel_cell, a.outlet_cell), indent=1))


if __name__ == "__main__":
    main()
