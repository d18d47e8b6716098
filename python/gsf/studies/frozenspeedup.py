"""Speed-up of the frozen bulk flow over the momentum solution on a scene
whose bulk flow is steady, and the agreement of the species results.

A closed 5 cm box, 40 x 40 cells, sheared by its lid, a binary mixture of
equal solids densities (the segregation does not change rho_b or mu_b, so
the flow stays steady): the flow is first spun up without segregation; from
that state the species are transported (advection + diffusion) for the same
time twice, once solving eq. (1) (`solve`) and once in the spun-up U and phi
(`frozen`). Both wall times are measured in this run, each the shortest of
--repeats runs (frozenSpeedup.csv).
The frozen flow then runs again at larger steps, Courant number 0.95
(explicit) and 5 and 10 (semi-implicit transport), each compared with the
solved run at its step DT (frozenSteps.csv: the speed-up, the largest and
the L1 difference of f.fines, the latter over the L1 change of f.fines in
the run, and the same L1 ratio of the frozen run at DT).

Usage: gsf frozenspeedup OUT [--cells 40] [--time 2]
"""
from __future__ import annotations

import argparse
import re
import shutil
import time
from pathlib import Path

import numpy as np

from gsf.case.boxes import lid_driven_box
from gsf.case.foamcase import Case

SPIN_UP = 10.0      # s, about two viscous times L^2 rho_b/mu_b of the box
DT = 2.5e-3

# Two transport settings.  "advection": no drift; the total solids fraction
# stays uniform, so rho_b and mu_b, hence the flow, are exactly steady while
# the two layers are stirred.  "paper": the paper's diffusion and
# percolation coefficients (section 4); eq. (4a)'s J_i = -D_i f_i grad f_i
# changes the total solids fraction where the layers meet, so the solved
# flow drifts a little and frozen departs from it by as much.  (The
# shear-induced drift is left out: its 1/|u| packs the box's stagnant
# corners to fMax within a second.)
SETTINGS = {
    "advection": "model none;",
    "paper": """model composite;
compositeCoeffs { mechanisms (diffusion percolation); }
diffusionCoeffs     { D   { fines 6.5e-8; coarse 2.8e-7; } }
percolationCoeffs   { coarse coarse; K { fines 1e-10; coarse 0; } }""",
}


def _set_segregation(case: Case, text: str) -> None:
    gp = case.root / "constant" / "granularProperties"
    gp.write_text(re.sub(r"segregationFlux\n\{.*?\n\}", f"segregationFlux\n{{\n{text}\n}}",
                         gp.read_text(), flags=re.S))


# Frozen runs at larger species steps (issue 16 point 4): the adjustable
# step at maxCo = maxSpeciesCo = Co from the solved run's step DT, explicit
# (Co <= 1) or semi-implicit (MULESCorr yes, no sub-cycling)
# (explicit at 0.95, not 1: writeControl adjustable rounds the step to hit
# the write time and can lift the Courant number a little above 1, and the
# explicit transport then sub-cycles twice; the first step is already at
# the Courant number, from the Courant rate of the frozen run at DT)
LARGER_STEPS = {"frozen Co 0.95": (0.95, False), "frozen Co 5 semi-implicit": (5.0, True),
                "frozen Co 10 semi-implicit": (10.0, True)}


def _courant_rate(case: Case, dt: float) -> float:
    """Largest Courant number per unit step of a fixed-step run (the bulk
    flow's; the adjustable step then also keeps the species' below its
    maximum)."""
    log = (case.root / "log.granularSegregationFoam").read_text()
    co = [float(x) for x in re.findall(r"^Courant Number mean: \S+ max: (\S+)", log, re.M)]
    return max(co) / dt


def _larger_step(case: Case, co: float, semi: bool, rate: float) -> None:
    cd = case.root / "system" / "controlDict"
    t = cd.read_text()
    for key, value in (("adjustTimeStep", "yes"), ("maxCo", f"{co:g}"),
                       ("maxSpeciesCo", f"{co:g}"), ("writeControl", "adjustable"),
                       ("deltaT", f"{co / rate:.12g}")):
        t = re.sub(rf"\n{key}\s+[^;]*;", f"\n{key} {value};", t)
    cd.write_text(t)
    # a restart takes its step from the start time's uniform/time
    for ut in case.root.glob("*/uniform/time"):
        u = ut.read_text()
        for key in ("deltaT", "deltaT0"):
            u = re.sub(rf"\n{key}\s+[^;]*;", f"\n{key} {co / rate:.12g};", u)
        ut.write_text(u)
    if semi:
        fs = case.root / "system" / "fvSolution"
        t = fs.read_text()
        assert "nDriftLimiterIter" in t
        fs.write_text(re.sub(r"(nDriftLimiterIter\s+[^;]*;)", r"\1\n        MULESCorr yes;", t, 1))


def _restart(src: Case, dst: Path, t0: str, span: float, bulk: str,
             segregation: str) -> Case:
    if dst.exists():
        shutil.rmtree(dst)
    dst.mkdir(parents=True)
    for d in ("constant", "system", t0):
        shutil.copytree(src.root / d, dst / d)
    case = Case(dst)
    cd = dst / "system" / "controlDict"
    t = cd.read_text()
    t = re.sub(r"endTime\s+[^;]+;", f"endTime {float(t0) + span:.12g};", t)
    t = re.sub(r"writeInterval\s+[^;]+;", f"writeInterval {span:.12g};", t)
    cd.write_text(t)
    _set_segregation(case, segregation)
    gp = dst / "constant" / "granularProperties"
    gp.write_text(gp.read_text() + bulk + "\n")
    return case


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out", type=Path)
    ap.add_argument("--work", type=Path, default=None)
    ap.add_argument("--cells", type=int, default=40)
    ap.add_argument("--time", type=float, default=2.0,
                    help="transport time after the spin-up [s]")
    ap.add_argument("--repeats", type=int, default=3,
                    help="runs of each setting; the wall times are the shortest")
    a = ap.parse_args()
    work = a.work or a.out / "cases"
    work.mkdir(parents=True, exist_ok=True)
    a.out.mkdir(parents=True, exist_ok=True)

    spin = lid_driven_box(work / "spinUp", "model none;", n=a.cells,
                          steps=round(SPIN_UP / DT), delta_t=DT)
    spin.run("granularSegregationFoam", timeout=7200)
    t0 = spin.times()[-1]
    lines = ["setting,solve_s,frozen_s,speedup,max_change_f,max_diff_f,diff_over_change,dU_over_lid"]
    step_rows = ["setting,variant,steps,wall_s,speedup_over_solve,max_diff_f,"
                 "l1_diff_over_l1_change,l1_diff_over_l1_change_frozen_dt,min_f,mass_error"]
    for name, seg in SETTINGS.items():
        runs = {}
        for label in ("solve", "frozen"):
            walls = []
            for _ in range(a.repeats):
                case = _restart(spin, work / f"{name}_{label}", t0, a.time,
                                f"bulkFlow {{ model {label}; }}", seg)
                start = time.time()
                case.run("granularSegregationFoam", timeout=7200)
                walls.append(time.time() - start)
            runs[label] = (case, min(walls))
        (cs, ws), (cf, wf) = runs["solve"], runs["frozen"]
        end = cs.times()[-1]
        f0 = cs.read_field("f.fines", t0)
        fs, ff = cs.read_field("f.fines", end), cf.read_field("f.fines", end)
        change = np.abs(fs - f0).max()
        diff = np.abs(fs - ff).max()
        du = np.abs(cs.read_field("U", end) - cs.read_field("U", t0)).max() / 0.05
        lines.append(f"{name},{ws:.3f},{wf:.3f},{ws / wf:.3f},{change:.4e},"
                     f"{diff:.4e},{diff / change:.3e},{du:.3e}")
        # the larger steps, against the solved run at DT
        vol = cs.cell_volumes()
        dchange = np.sum(np.abs(fs - f0) * vol)
        for variant, (co, semi) in LARGER_STEPS.items():
            tag = re.sub(r"[^A-Za-z0-9]+", "", variant)
            walls = []
            for _ in range(a.repeats):
                case = _restart(spin, work / f"{name}_{tag}", t0, a.time,
                                "bulkFlow { model frozen; }", seg)
                _larger_step(case, co, semi, _courant_rate(cf, DT))
                start = time.time()
                proc = case.run("granularSegregationFoam", timeout=7200)
                walls.append(time.time() - start)
            wl = min(walls)
            fl = case.read_field("f.fines", case.times()[-1])
            steps = len(re.findall(r"^Time = ", proc.stdout, re.M))
            step_rows.append(
                f"{name},{variant},{steps},{wl:.3f},{ws / wl:.3f},"
                f"{np.abs(fl - fs).max():.4e},{np.sum(np.abs(fl - fs) * vol) / dchange:.4e},"
                f"{np.sum(np.abs(ff - fs) * vol) / dchange:.4e},"
                f"{fl.min():.3e},{np.abs(np.sum(fl * vol) - np.sum(f0 * vol)) / np.sum(f0 * vol):.3e}")
            print(f"{name} {variant}: {steps} steps, {wl:.2f} s, speed-up {ws / wl:.2f} over "
                  f"solve; |f - solve| <= {np.abs(fl - fs).max():.3e}", flush=True)
        print(f"{name}: {a.cells ** 2} cells, {a.time} s of transport: solve "
              f"{ws:.2f} s, frozen {wf:.2f} s, speed-up {ws / wf:.2f}; f.fines "
              f"changed by up to {change:.3e}, |solve - frozen| <= {diff:.3e}; "
              f"the solved U changed by {du:.2e} of the lid speed")
    (a.out / "frozenSpeedup.csv").write_text("\n".join(lines) + "\n")
    (a.out / "frozenSteps.csv").write_text("\n".join(step_rows) + "\n")


if __name__ == "__main__":
    main()
