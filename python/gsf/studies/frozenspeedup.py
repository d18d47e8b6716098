"""Speed-up of the frozen bulk flow over the momentum solution on a scene
whose bulk flow is steady, and the agreement of the species results.

A closed 5 cm box, 40 x 40 cells, sheared by its lid, a binary mixture of
equal solids densities (the segregation does not change rho_b or mu_b, so
the flow stays steady): the flow is first spun up without segregation; from
that state the species are transported (advection + diffusion) for the same
time twice, once solving eq. (1) (`solve`) and once in the spun-up U and phi
(`frozen`). Every wall time is measured in this run, each the shortest of
--repeats runs, the configurations interleaved round by round
(frozenSpeedup.csv).
The frozen flow then runs again at larger steps: Courant number 0.95
(explicit Euler), 0.95, 1.9 and 3.8 with SSPRK(s,2) of 2, 3 and 5 stages
(timeScheme SSPRK2, each stage at Co 0.95), 5 and 10 (semi-implicit
transport), each compared with the solved run at its step DT
(frozenSteps.csv: the speed-up, the largest and the L1 difference of
f.fines, the latter over the L1 change of f.fines in the run, and the
same L1 ratio of the frozen run at DT).  Beside them: the solved run at
DT/4 (its own time-step error), a frozen run of no step (the start-up),
and the solved run on twice the cells each way from the same species
state (its mesh error, mesh_error).  The tolerance of "the same answer":
a larger step may add at most a tenth of that mesh error to the frozen
run's difference at DT (frozenAnswer.json: per setting the errors, the
tolerance, each variant's speed-up, also net of the start-up, and the
fastest within the tolerance).

Usage: gsf frozenspeedup OUT [--cells 40] [--time 2] [--no-mesh-error]
"""
from __future__ import annotations

import argparse
import json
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
LARGER_STEPS = {"frozen Co 0.95": (0.95, "Euler", 1),
                "frozen Co 0.95 SSPRK2": (0.95, "SSPRK2", 2),
                "frozen Co 1.9 SSPRK2 3 stages": (1.9, "SSPRK2", 3),
                "frozen Co 3.8 SSPRK2 5 stages": (3.8, "SSPRK2", 5),
                "frozen Co 5 semi-implicit": (5.0, "semi-implicit", 1),
                "frozen Co 10 semi-implicit": (10.0, "semi-implicit", 1)}
# (SSPRK(s,2), timeScheme SSPRK2 with nStages s: s explicit stages of
# Courant number Co/(s - 1) = 0.95 each, second order in time)


def _courant_rate(case: Case, dt: float) -> float:
    """Largest Courant number per unit step of a fixed-step run (the bulk
    flow's; the adjustable step then also keeps the species' below its
    maximum)."""
    log = (case.root / "log.granularSegregationFoam").read_text()
    co = [float(x) for x in re.findall(r"^Courant Number mean: \S+ max: (\S+)", log, re.M)]
    return max(co) / dt


def _larger_step(case: Case, co: float, scheme: str, stages: int, rate: float) -> None:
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
    extra = {"Euler": "", "semi-implicit": "MULESCorr yes;",
             "SSPRK2": f"timeScheme SSPRK2; nStages {stages};"}[scheme]
    if extra:
        fs = case.root / "system" / "fvSolution"
        t = fs.read_text()
        assert "nDriftLimiterIter" in t
        fs.write_text(re.sub(r"(nDriftLimiterIter\s+[^;]*;)", rf"\1\n        {extra}", t, 1))


def _fixed_step(case: Case, dt: float) -> None:
    """The solved run at another fixed step (its own time-step error)."""
    cd = case.root / "system" / "controlDict"
    cd.write_text(re.sub(r"\ndeltaT\s+[^;]*;", f"\ndeltaT {dt:.12g};", cd.read_text()))
    for ut in case.root.glob("*/uniform/time"):
        u = ut.read_text()
        for key in ("deltaT", "deltaT0"):
            u = re.sub(rf"\n{key}\s+[^;]*;", f"\n{key} {dt:.12g};", u)
        ut.write_text(u)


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
    t = re.sub(r"writeInterval\s+[^;]+;", f"writeInterval {span if span > 0 else 1:.12g};", t)
    cd.write_text(t)
    _set_segregation(case, segregation)
    gp = dst / "constant" / "granularProperties"
    gp.write_text(gp.read_text() + bulk + "\n")
    return case


def _plane_index(case: Case, n: int) -> tuple[np.ndarray, np.ndarray]:
    """Column and row of each cell of the n x n box (x and z)."""
    C = case.cell_centres()
    L = 0.05
    return (np.floor(C[:, 0] / L * n).astype(int), np.floor(C[:, 2] / L * n).astype(int))


def _set_internal(path: Path, values: np.ndarray) -> None:
    text = path.read_text()
    m = re.search(r"internalField\s+nonuniform List<scalar>\s*\n(\d+)\n\(\n(.*?)\n\)\n;",
                  text, re.S)
    if m is None or int(m.group(1)) != len(values):
        raise ValueError(f"{path}: no nonuniform internal field of {len(values)} values")
    path.write_text(text[:m.start(2)] + "\n".join(f"{v:.17g}" for v in values)
                    + text[m.end(2):])


def mesh_error(coarse: Case, fine_spin: Case, dst: Path, t0: str, t0_fine: str,
               span: float, segregation: str, n: int) -> float:
    """The solved run's mesh error: the same transport on the box with
    twice the cells each way (its own spun-up flow, at DT/2: the same
    Courant number), started from the coarse run's species at t0 (each
    coarse cell's value in its four fine cells), its result averaged back
    onto the coarse cells; L1 difference from the coarse solve over the
    coarse solve's L1 change."""
    fine = _restart(fine_spin, dst, t0_fine, span, "bulkFlow { model solve; }", segregation)
    ic, kc = _plane_index(coarse, n)
    fi, fk = _plane_index(fine, 2 * n)
    for field in ("f.fines", "f.coarse"):
        grid = np.zeros((n, n))
        grid[ic, kc] = coarse.read_field(field, t0)
        _set_internal(fine.root / t0_fine / field, grid[fi // 2, fk // 2])
    fine.run("granularSegregationFoam", timeout=7200)
    f0, fc = np.zeros((n, n)), np.zeros((n, n))
    f0[ic, kc] = coarse.read_field("f.fines", t0)
    fc[ic, kc] = coarse.read_field("f.fines", coarse.times()[-1])
    ff = np.zeros((2 * n, 2 * n))
    ff[fi, fk] = fine.read_field("f.fines", fine.times()[-1])
    back = ff.reshape(n, 2, n, 2).mean(axis=(1, 3))
    return float(np.abs(back - fc).sum() / np.abs(fc - f0).sum())


#: the tolerance of "the same species answer" (issue 16 point 4): a larger
#: step may add to the frozen run's L1 difference from the solved run (over
#: its L1 change) at most this fraction of the solved run's own mesh error
#: (mesh_error), i.e. it changes the answer by less than a tenth of the
#: answer's own discretisation error
TOLERANCE_OF_MESH_ERROR = 0.1


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out", type=Path)
    ap.add_argument("--work", type=Path, default=None)
    ap.add_argument("--cells", type=int, default=40)
    ap.add_argument("--time", type=float, default=2.0,
                    help="transport time after the spin-up [s]")
    ap.add_argument("--repeats", type=int, default=3,
                    help="runs of each setting; the wall times are the shortest")
    ap.add_argument("--no-mesh-error", action="store_true",
                    help="skip the solved run on twice the cells (the tolerance)")
    a = ap.parse_args()
    work = a.work or a.out / "cases"
    work.mkdir(parents=True, exist_ok=True)
    a.out.mkdir(parents=True, exist_ok=True)

    spin = lid_driven_box(work / "spinUp", "model none;", n=a.cells,
                          steps=round(SPIN_UP / DT), delta_t=DT)
    spin.run("granularSegregationFoam", timeout=7200)
    t0 = spin.times()[-1]
    # the same spin-up on twice the cells each way, at DT/2 (the mesh error)
    fine_spin = None
    if not a.no_mesh_error:
        fine_spin = lid_driven_box(work / "spinUpFine", "model none;", n=2 * a.cells,
                                   steps=round(SPIN_UP / (DT / 2)), delta_t=DT / 2)
        fine_spin.run("granularSegregationFoam", timeout=7200)
    answer = {"toleranceOfMeshError": TOLERANCE_OF_MESH_ERROR, "settings": {}}
    lines = ["setting,solve_s,frozen_s,speedup,max_change_f,max_diff_f,diff_over_change,"
             "dU_over_lid,startup_s"]
    step_rows = ["setting,variant,steps,wall_s,speedup_over_solve,max_diff_f,"
                 "l1_diff_over_l1_change,l1_diff_over_l1_change_frozen_dt,min_f,mass_error"]
    for name, seg in SETTINGS.items():
        # Every run of the setting, timed in interleaved rounds (each round
        # runs each configuration once, from a fresh copy): a slow spell of
        # the machine then costs every configuration alike; the wall time
        # of each is the shortest over the rounds
        def frozen_at(co, scheme, stages, tag):
            def make():
                c = _restart(spin, work / f"{name}_{tag}", t0, a.time,
                             "bulkFlow { model frozen; }", seg)
                _larger_step(c, co, scheme, stages, rate)
                return c
            return make

        def plain(label, span=None):
            def make():
                return _restart(spin, work / f"{name}_{label}", t0,
                                a.time if span is None else span,
                                f"bulkFlow {{ model {label.split('_')[0]}; }}", seg)
            return make

        # the frozen run at DT first (its Courant rate sets the larger steps)
        cf = plain("frozen")()
        cf.run("granularSegregationFoam", timeout=7200)
        rate = _courant_rate(cf, DT)
        configs = {"solve": plain("solve"), "frozen": plain("frozen"),
                   "startup": plain("frozen_startup", 0.0)}
        for variant, (co, scheme, stages) in LARGER_STEPS.items():
            configs[variant] = frozen_at(co, scheme, stages,
                                         re.sub(r"[^A-Za-z0-9]+", "", variant))
        walls = {k: [] for k in configs}
        cases, procs = {}, {}
        for _ in range(a.repeats):
            for key, make in configs.items():
                c = make()
                start = time.time()
                procs[key] = c.run("granularSegregationFoam", timeout=7200)
                walls[key].append(time.time() - start)
                cases[key] = c
        wall = {k: min(v) for k, v in walls.items()}
        cs, cf = cases["solve"], cases["frozen"]
        ws, wf, startup = wall["solve"], wall["frozen"], wall["startup"]
        end = cs.times()[-1]
        f0 = cs.read_field("f.fines", t0)
        fs, ff = cs.read_field("f.fines", end), cf.read_field("f.fines", end)
        change = np.abs(fs - f0).max()
        diff = np.abs(fs - ff).max()
        du = np.abs(cs.read_field("U", end) - cs.read_field("U", t0)).max() / 0.05
        lines.append(f"{name},{ws:.3f},{wf:.3f},{ws / wf:.3f},{change:.4e},"
                     f"{diff:.4e},{diff / change:.3e},{du:.3e},{startup:.3f}")
        vol = cs.cell_volumes()
        dchange = np.sum(np.abs(fs - f0) * vol)
        # the solved run's own time-step error: the same at DT/4 (once,
        # not timed against the others)
        cq = _restart(spin, work / f"{name}_solveQuarterDT", t0, a.time,
                      "bulkFlow { model solve; }", seg)
        _fixed_step(cq, DT / 4)
        start = time.time()
        proc = cq.run("granularSegregationFoam", timeout=7200)
        wq = time.time() - start
        fq = cq.read_field("f.fines", cq.times()[-1])
        step_rows.append(
            f"{name},solve at DT/4,{len(re.findall(r'^Time = ', proc.stdout, re.M))},"
            f"{wq:.3f},{ws / wq:.3f},{np.abs(fq - fs).max():.4e},"
            f"{np.sum(np.abs(fq - fs) * vol) / dchange:.4e},,{fq.min():.3e},"
            f"{np.abs(np.sum(fq * vol) - np.sum(f0 * vol)) / np.sum(f0 * vol):.3e}")
        # the tolerance: a tenth of the solved run's mesh error
        l1_frozen_dt = float(np.sum(np.abs(ff - fs) * vol) / dchange)
        ans = {"solveTimeStepError": float(np.sum(np.abs(fq - fs) * vol) / dchange) * 4 / 3,
               "frozenAtDT": l1_frozen_dt, "solveS": ws, "frozenAtDTS": wf,
               "startupS": startup, "variants": {}}
        if fine_spin is not None:
            ans["meshError"] = mesh_error(cs, fine_spin, work / f"{name}_solveFine", t0,
                                          fine_spin.times()[-1], a.time, seg, a.cells)
            ans["tolerance"] = TOLERANCE_OF_MESH_ERROR * ans["meshError"]
        for variant in LARGER_STEPS:
            case, wl = cases[variant], wall[variant]
            fl = case.read_field("f.fines", case.times()[-1])
            steps = len(re.findall(r"^Time = ", procs[variant].stdout, re.M))
            l1 = float(np.sum(np.abs(fl - fs) * vol) / dchange)
            step_rows.append(
                f"{name},{variant},{steps},{wl:.3f},{ws / wl:.3f},"
                f"{np.abs(fl - fs).max():.4e},{l1:.4e},{l1_frozen_dt:.4e},"
                f"{fl.min():.3e},{np.abs(np.sum(fl * vol) - np.sum(f0 * vol)) / np.sum(f0 * vol):.3e}")
            ans["variants"][variant] = {
                "steps": steps, "wallS": wl, "speedup": ws / wl,
                "l1": l1, "added": l1 - l1_frozen_dt,
                "withinTolerance": ("tolerance" in ans
                                    and l1 - l1_frozen_dt <= ans["tolerance"])}
            print(f"{name} {variant}: {steps} steps, {wl:.2f} s, speed-up {ws / wl:.2f} over "
                  f"solve; |f - solve| <= {np.abs(fl - fs).max():.3e}", flush=True)
        within = {v: r for v, r in ans["variants"].items() if r["withinTolerance"]}
        if within:
            best = max(within, key=lambda v: within[v]["speedup"])
            ans["best"] = {"variant": best, **within[best]}
        answer["settings"][name] = ans
        print(f"{name}: {a.cells ** 2} cells, {a.time} s of transport: solve "
              f"{ws:.2f} s, frozen {wf:.2f} s, speed-up {ws / wf:.2f}; start-up "
              f"{startup:.2f} s; f.fines changed by up to {change:.3e}, |solve - frozen| "
              f"<= {diff:.3e}; the solved U changed by {du:.2e} of the lid speed", flush=True)
    (a.out / "frozenSpeedup.csv").write_text("\n".join(lines) + "\n")
    (a.out / "frozenSteps.csv").write_text("\n".join(step_rows) + "\n")
    (a.out / "frozenAnswer.json").write_text(json.dumps(answer, indent=2) + "\n")


if __name__ == "__main__":
    main()
