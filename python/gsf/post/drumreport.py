"""Radial segregation of a run drum case (tutorials/rotatingDrum): the
fines fraction of the solids, c = f_fines/(f_fines + f_coarse), in rings of
r/R over the bed cells (f > 0.2) at every written time (drumRadial.csv),
the volume-weighted segregation index std(c)/mean(c) against time
(drumIndex.csv) and a figure (drumSegregation.png: maps of c at the start
and the end, and the radial profiles).

Usage: gsf drumreport CASE [--radius 0.05] [--out DIR]
"""
from __future__ import annotations

import argparse
from pathlib import Path


RINGS = 10
BED = 0.2


def surface_crossings(C, f, tol: float, columns=None) -> tuple[list, list]:
    """The free surface of a drum's bed: in each column of cells within tol
    of x0 (default 13 columns, |x0| <= 3 cm), the height where f crosses
    half its largest value, the highest crossing; the lists of x0 and of
    those heights (columns without a crossing are left out)."""
    import numpy as np

    if columns is None:
        columns = np.linspace(-0.03, 0.03, 13)
    half = 0.5 * f.max()
    xs, ys = [], []
    for x0 in columns:
        sel = np.abs(C[:, 0] - x0) < tol
        yy, ff = C[sel, 1], f[sel]
        o = np.argsort(yy)
        yy, ff = yy[o], ff[o]
        i = np.nonzero((ff[:-1] >= half) & (ff[1:] < half))[0]
        if len(i):
            j = i[-1]
            xs.append(x0)
            ys.append(yy[j] + (yy[j + 1] - yy[j]) * (ff[j] - half) / (ff[j] - ff[j + 1]))
    return xs, ys


def surface_line(C, f, radius: float) -> tuple[float, float]:
    """The bed's free surface as a line y = slope x + y0 through the
    crossings of surface_crossings in columns about half a cell wide (the
    cell size from the drum's area, pi radius^2, over the cell count)."""
    import numpy as np

    xs, ys = surface_crossings(C, f, 0.6 * np.sqrt(np.pi * radius ** 2 / len(C)))
    slope, y0 = np.polyfit(xs, ys, 1)
    return float(slope), float(y0)


def radial_report(case_dir: Path, out: Path, radius: float) -> list[str]:
    """Write the CSVs and the figure; returns summary lines."""
    import csv

    import numpy as np

    from gsf.case.foamcase import Case

    case = Case(case_dir)
    C = case.cell_centres()
    V = case.cell_volumes()
    r = np.hypot(C[:, 0], C[:, 1]) / radius
    edges = np.linspace(0, 1, RINGS + 1)
    out.mkdir(parents=True, exist_ok=True)
    rows, index = [], []
    fields = {}
    for t in case.times():
        ff = case.read_field("f.fines", t)
        fc = case.read_field("f.coarse", t)
        f = ff + fc
        bed = f > BED
        c = np.where(bed, ff / np.maximum(f, 1e-30), np.nan)
        fields[t] = c
        w = V[bed] * f[bed]
        mean = float((w * c[bed]).sum() / w.sum())
        std = float(np.sqrt((w * (c[bed] - mean) ** 2).sum() / w.sum()))
        index.append((float(t), mean, std / mean))
        prof = []
        for a, b in zip(edges[:-1], edges[1:]):
            k = bed & (r >= a) & (r < b)
            prof.append(float(ff[k] @ V[k] / (f[k] @ V[k])) if k.any() else float("nan"))
        rows.append((float(t), prof))
    with open(out / "drumRadial.csv", "w", newline="") as fh:
        wr = csv.writer(fh)
        wr.writerow(["time"] + [f"r{0.5 * (a + b):.2f}" for a, b in zip(edges[:-1], edges[1:])])
        for t, prof in rows:
            wr.writerow([f"{t:.6g}"] + [f"{v:.5f}" for v in prof])
    with open(out / "drumIndex.csv", "w", newline="") as fh:
        wr = csv.writer(fh)
        wr.writerow(["time", "meanFinesFraction", "segregationIndex"])
        for t, m, si in index:
            wr.writerow([f"{t:.6g}", f"{m:.6f}", f"{si:.5f}"])

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    times = case.times()
    fig, ax = plt.subplots(1, 3, figsize=(13, 4.2))
    # square markers of about the cell size (points per metre of the axes)
    depth = V.sum() / (np.pi * radius ** 2)
    side = np.sqrt(V / depth)
    ppm = 72 * 3.6 / (2.1 * radius)
    for a, t in zip(ax[:2], (times[0], times[-1])):
        c = fields[t]
        k = np.isfinite(c)
        sc = a.scatter(C[k, 0] * 100, C[k, 1] * 100, c=c[k],
                       s=(1.15 * side[k] * ppm) ** 2,
                       marker="s", cmap="coolwarm", vmin=0.3, vmax=0.7,
                       linewidths=0)
        a.add_patch(plt.Circle((0, 0), radius * 100, fill=False, color="k", lw=0.8))
        a.set_aspect("equal")
        a.set_title(f"t = {float(t):.3g} s: fines fraction of the solids", fontsize=9)
        a.set_xlim(-105 * radius, 105 * radius)
        a.set_ylim(-105 * radius, 105 * radius)
        a.set_xlabel("x [cm]")
        a.set_ylabel("y [cm]")
    fig.colorbar(sc, ax=ax[1], fraction=0.046, label="fines fraction of the solids [-]")
    mids = 0.5 * (edges[1:] + edges[:-1])
    # about five profiles, the last time once (it was drawn twice when it
    # fell on the stride)
    shown = rows[:: max(1, len(rows) // 5)]
    if shown[-1][0] != rows[-1][0]:
        shown.append(rows[-1])
    for t, prof in shown:
        ax[2].plot(mids, prof, "o-", ms=3, label=f"t = {t:.3g} s")
    ax[2].set_xlabel("r / R [-]")
    ax[2].set_ylabel("fines fraction of the solids in the ring [-]")
    ax[2].legend(fontsize=7)
    ax[2].grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out / "drumSegregation.png", dpi=110)
    plt.close(fig)

    t0, m0, s0 = index[0]
    t1, m1, s1 = index[-1]
    core = rows[-1][1][: RINGS // 2]
    rim = rows[-1][1][RINGS // 2:]
    return [
        f"segregation index std(c)/mean(c): {s0:.4f} at t = {t0:g} s, "
        f"{s1:.4f} at t = {t1:g} s",
        f"mean fines fraction of the solids: {m0:.6f} -> {m1:.6f}",
        f"inner half (r < R/2) fines fraction {np.nanmean(core):.3f}, "
        f"outer half {np.nanmean(rim):.3f} at the end",
    ]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("case", type=Path)
    ap.add_argument("--radius", type=float, default=0.05)
    ap.add_argument("--out", type=Path, default=None,
                    help="report folder (default CASE/postProcessing/drumReport)")
    a = ap.parse_args()
    out = a.out or a.case / "postProcessing" / "drumReport"
    for line in radial_report(a.case, out, a.radius):
        print(line)
    print(f"wrote {out}/drumRadial.csv, drumIndex.csv, drumSegregation.png")


if __name__ == "__main__":
    main()
