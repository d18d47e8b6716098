"""The cost of an answer (issue 16 point 7): the paper's short hopper with
mu(I) (tutorials/shortHopper6040 -muI: the muI model, the full stress, the
orifice-refined wedge), the whole discharge, at the resolution that
validation/silo shows converged and at coarser ones, each run alone on the
machine's cores (--np ranks, the tutorial's -parallel), its wall time
beside its error against the converged one.

The converged resolution is the -muI default at 2.5 mm: the cone graded 8
times to 0.3125 mm at the orifice (validation/silo/report.md: 1.25 mm bulk
cells with the same orifice row change the rate by +0.2 to +0.6 % at 5e-5
s; the two finest orifice gradings by at most 2.1 %).  The others: 5 mm
with the orifice graded 8 times (the quick look: -coarse -muI), 5 mm and
2.5 mm graded 4 times.  Errors: the discharge rate (10-40 % discharged, of
the full hopper, the calibration's measure) relative to the converged
one's, and the outflow fines fraction in 20 bins of the discharged
fraction, RMS and largest difference over the bins both runs reach.

Writes OUT/costOfAnswer.csv, costOfAnswer.json and costOfAnswer.png.

Usage: gsf costofanswer OUT [--work DIR] [--np 2] [--reuse]
"""
from __future__ import annotations

import argparse
import json
import re
from pathlib import Path

import numpy as np

from gsf.case.foamcase import PROJECT, copy_inputs, run_allrun
from gsf.post.discharge import measured_rate, read_discharge, segregation_in_time

TUTORIAL = PROJECT / "tutorials" / "shortHopper6040"
BINS = 20
FULL = 72.0                     # the 5 degree wedge -> the full hopper

#: (name, cell [m], orifice grading), the converged one first
RUNS = [("converged", 0.0025, 8), ("2.5 mm, orifice / 4", 0.0025, 4),
        ("quick look (5 mm, orifice / 8)", 0.005, 8), ("5 mm, orifice / 4", 0.005, 4)]


def _tag(cell: float, refine: int) -> str:
    return f"muI_{cell * 1e3:g}mm_refine{refine}"


def run(work: Path, cell: float, refine: int, np_: int, reuse: bool) -> dict:
    case = work / _tag(cell, refine)
    log = case / "log.granularSegregationFoam"
    if not (reuse and (case / "wallTime").is_file() and log.is_file()):
        copy_inputs(TUTORIAL, case)
        opts = f"-cell {cell:g} -muI -refineOrifice {refine}"
        if np_ > 1:
            opts += f" -parallel {np_}"
        wall = run_allrun(case, opts)
        (case / "wallTime").write_text(f"{wall:.2f}\n")
    wall = float((case / "wallTime").read_text())
    text = log.read_text()
    steps = len(re.findall(r"^Time = ", text, re.M))
    table = read_discharge(case)
    x, y = segregation_in_time(table, "fines", BINS)
    reached = x + 0.5 / BINS <= table["dischargedFraction"][-1] + 1e-9
    cells = re.search(r"^\s*cells:\s+(\d+)", (case / "log.checkMesh").read_text(), re.M)
    return {"cell": cell, "refine": refine, "orificeCell": cell / refine,
            "cells": int(cells.group(1)) if cells else None, "np": np_,
            "wallS": wall, "steps": steps,
            "rate": measured_rate(table) * FULL,
            "discharged": float(table["dischargedFraction"][-1]),
            "balance": float(np.abs(table["balanceError"]).max()),
            "x": x[reached].tolist(), "fines": y[reached].tolist()}


def compare(r: dict, ref: dict) -> None:
    n = min(len(r["fines"]), len(ref["fines"]))
    d = np.array(r["fines"][:n]) - np.array(ref["fines"][:n])
    r["rateError"] = r["rate"] / ref["rate"] - 1
    r["curveRMS"] = float(np.sqrt(np.mean(d ** 2)))
    r["curveMax"] = float(np.abs(d).max())
    r["curveTo"] = r["x"][n - 1] + 0.5 / BINS
    r["costOverConverged"] = r["wallS"] / ref["wallS"]


def plot(path: Path, rows: dict) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))
    for name, r in rows.items():
        a.plot(r["x"], r["fines"], "o-", ms=3, label=f"{name}: {r['wallS']:.0f} s")
        if name != "converged":
            b.loglog(r["wallS"], max(r["curveRMS"], 1e-6), "o")
            b.annotate(f"{name}\nrate {100 * r['rateError']:+.1f} %", (r["wallS"],
                       max(r["curveRMS"], 1e-6)), fontsize=7)
    a.set_xlabel("discharged fraction")
    a.set_ylabel("outflow fines fraction (20 bins)")
    a.legend(fontsize=7)
    b.set_xlabel("wall time, mesh + run [s]")
    b.set_ylabel("RMS difference from the converged curve")
    b.set_title("the short hopper with mu(I), whole discharge", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out", type=Path)
    ap.add_argument("--work", type=Path, default=None)
    ap.add_argument("--np", type=int, default=2, help="MPI ranks of each run")
    ap.add_argument("--reuse", action="store_true",
                    help="keep the cases in --work that have a wallTime")
    a = ap.parse_args(argv)
    a.out.mkdir(parents=True, exist_ok=True)
    work = a.work or a.out / "cases"
    work.mkdir(parents=True, exist_ok=True)
    rows = {}
    for name, cell, refine in RUNS:
        rows[name] = run(work, cell, refine, a.np, a.reuse)
        print(f"{name}: {rows[name]['cells']} cells, {rows[name]['steps']} steps, "
              f"{rows[name]['wallS']:.0f} s, rate {rows[name]['rate']:.4f} kg/s, "
              f"{100 * rows[name]['discharged']:.2f} % discharged", flush=True)
    ref = rows["converged"]
    for r in rows.values():
        compare(r, ref)
    (a.out / "costOfAnswer.json").write_text(json.dumps(rows, indent=2) + "\n")
    with open(a.out / "costOfAnswer.csv", "w") as fh:
        fh.write("run,cell_mm,orifice_cell_mm,cells,ranks,steps,wall_s,cost_over_converged,"
                 "rate_kg_s,rate_error,curve_rms,curve_max,curve_to,discharged,balance\n")
        for name, r in rows.items():
            fh.write(f"{name},{r['cell'] * 1e3:g},{r['orificeCell'] * 1e3:g},{r['cells']},"
                     f"{r['np']},{r['steps']},{r['wallS']:.1f},{r['costOverConverged']:.4f},"
                     f"{r['rate']:.5f},{r['rateError']:.4e},{r['curveRMS']:.4e},"
                     f"{r['curveMax']:.4e},{r['curveTo']:.3f},{r['discharged']:.5f},"
                     f"{r['balance']:.2e}\n")
    plot(a.out / "costOfAnswer.png", rows)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
