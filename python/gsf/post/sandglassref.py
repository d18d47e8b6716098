"""The planar sandglass against Basilisk's own reruns of its reference: Q
of this solver's sweep (gsf silo's CSV) beside the reference points and
Basilisk at other time steps and meshes (a CSV of its runs), the table
and a plot.

The reference points (REFCASES/outWQ_granular_sandglass.dat) are
Basilisk's granular_sandglass.c at 128 cells and its time step DT 0.01.
The reruns' CSV has one row per Basilisk run: W, cells, DT, TOLERANCE, Q
(the largest -dV/dt sampled every 0.05 over t <= 4, as the reference),
plateau (the mean sampled rate over 3 < t <= 4), steps, cpuS
(validation/silo/basilisk/basilisk.csv; how it was made: the report).

Writes OUT/comparison.csv (per orifice: the reference, Basilisk at each
DT at 128 cells, this solver on each mesh, and this solver's finest mesh
against each) and OUT/comparison.png, and prints the Markdown table.

Usage: gsf sandglassref BASILISK_CSV SWEEP_CSV OUT
"""
from __future__ import annotations

import argparse
import csv
from pathlib import Path

import numpy as np

from gsf.case import sandglass as S
from gsf.report import write_csv

REF = dict(S.REFERENCE)


def read(path: Path) -> list[dict]:
    with open(path) as fh:
        return [{k: (float(v) if _num(v) else v) for k, v in r.items()}
                for r in csv.DictReader(fh)]


def _num(v: str) -> bool:
    try:
        float(v)
        return True
    except ValueError:
        return False


def _key(W: float) -> float:
    """The reference's W of a row (the CSVs round it)."""
    return min(REF, key=lambda w: abs(w - W))


def compare(basilisk: list[dict], sweep: list[dict]) -> list[dict]:
    """One row per reference orifice."""
    dts = sorted({r["DT"] for r in basilisk if r["cells"] == 128}, reverse=True)
    ns = sorted({int(r["n"]) for r in sweep})
    rows = []
    for W, qref in S.REFERENCE:
        row = {"W": W, "Qref": qref}
        for dt in dts:
            hit = [r for r in basilisk if _key(r["W"]) == W and r["cells"] == 128
                   and r["DT"] == dt]
            row[f"basilisk128_dt{dt:g}"] = hit[0]["Q"] if hit else float("nan")
        for n in ns:
            hit = [r for r in sweep if _key(r["W"]) == W and int(r["n"]) == n]
            row[f"Q{n}"] = hit[0]["Q"] if hit else float("nan")
        fine = row[f"Q{ns[-1]}"]
        row["fineOverRef"] = fine / qref - 1
        for dt in dts:
            row[f"fineOverBasilisk_dt{dt:g}"] = fine / row[f"basilisk128_dt{dt:g}"] - 1
        rows.append(row)
    return rows


def table(rows: list[dict]) -> str:
    keys = [k for k in rows[0] if k != "W"]
    lines = ["| W | " + " | ".join(keys) + " |", "|" + "---|" * (len(keys) + 1)]
    for r in rows:
        cells = [f"{100 * r[k]:+.1f} %" if ("Over" in k) else f"{r[k]:.4f}" for k in keys]
        lines.append(f"| {r['W']:g} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def plot(out: Path, basilisk: list[dict], sweep: list[dict]) -> None:
    """Q against W (log-log) and Q / Q_ref against W (a jammed run, below
    the right panel's range, is marked at its foot)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax, ar) = plt.subplots(1, 2, figsize=(10.5, 4.4))
    rw, rq = zip(*S.REFERENCE)
    ax.loglog(rw, rq, "ks", mfc="none", ms=8, label="reference (Basilisk, 128, DT 0.01)")
    ar.axhline(1.0, color="k", lw=0.8)
    lo = 0.85
    marks = {0.01: "^", 0.005: "v", 0.002: "<", 0.001: "x"}
    series = []
    for dt in sorted({r["DT"] for r in basilisk}, reverse=True):
        for cells in sorted({int(r["cells"]) for r in basilisk}):
            sel = sorted((r for r in basilisk if r["DT"] == dt and int(r["cells"]) == cells),
                         key=lambda r: r["W"])
            if sel:
                series.append((f"Basilisk rerun, {cells} cells, DT {dt:g}",
                               marks.get(dt, "+") + ("--" if len(sel) > 1 else ""), sel))
    for n in sorted({int(r["n"]) for r in sweep}):
        sel = sorted((r for r in sweep if int(r["n"]) == n), key=lambda r: r["W"])
        series.append((f"granularSegregationFoam, {n} cells", "o-", sel))
    for label, style, sel in series:
        w = np.array([r["W"] for r in sel])
        q = np.array([r["Q"] for r in sel])
        ratio = q / np.array([REF[_key(x)] for x in w])
        line, = ax.loglog(w, q, style, lw=0.9, label=label)
        shown = np.where(ratio >= lo, ratio, np.nan)
        ar.plot(w, shown, style, lw=0.9, color=line.get_color())
        jam = ratio < lo
        ar.plot(w[jam], np.full(jam.sum(), lo + 0.005), marks.get(0.001, "x"), ls="none",
                color=line.get_color(), ms=9)
    ax.set_ylim(0.01, 3)
    ax.set_xlabel("orifice half-width W")
    ax.set_ylabel("Q = max(-dV/dt)")
    ax.legend(fontsize=7)
    ax.set_title("planar sandglass: the reference's own time step", fontsize=10)
    ar.set_ylim(lo, 1.04)
    ar.set_xlabel("orifice half-width W")
    ar.set_ylabel("Q / Q_ref (x at the foot: jammed runs, below 0.85)")
    ar.set_title("against the published points", fontsize=10)
    fig.tight_layout()
    fig.savefig(out / "comparison.png", dpi=110)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("basilisk", type=Path, help="CSV of Basilisk's runs")
    ap.add_argument("sweep", type=Path, help="CSV of gsf silo's sweep")
    ap.add_argument("out", type=Path)
    a = ap.parse_args(argv)
    a.out.mkdir(parents=True, exist_ok=True)
    basilisk, sweep = read(a.basilisk), read(a.sweep)
    rows = compare(basilisk, sweep)
    write_csv(a.out / "comparison.csv", rows)
    plot(a.out, basilisk, sweep)
    print(table(rows))
    worst = max(abs(r["fineOverRef"]) for r in rows)
    print(f"largest |Q/Qref - 1| on the finest mesh: {100 * worst:.1f} %")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
