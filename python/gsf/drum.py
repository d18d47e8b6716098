"""A 2D drum (a disk, one cell deep) as a blockMesh O-grid: a square core
and four blocks out to the circular wall.

The drum axis is z through the origin; the wall patch is `wall`, the front
and back faces `frontAndBack` (empty).

With --report, reads a run drum case (tutorials/rotatingDrum) instead and
writes the radial segregation: the fines fraction of the solids,
c = f_fines/(f_fines + f_coarse), in rings of r/R over the bed cells
(f > 0.2) at every written time (drumRadial.csv), the volume-weighted
segregation index std(c)/mean(c) against time (drumIndex.csv) and a figure
(drumSegregation.png: maps of c at the start and the end, and the radial
profiles).

Usage: /usr/bin/python3 -m gsf.drum CASE [--radius 0.05] [--cells 16]
       /usr/bin/python3 -m gsf.drum CASE --report [--out DIR]
"""
from __future__ import annotations

import argparse
import math
from pathlib import Path

from gsf.foamcase import HEADER as FOAM_HEADER

HEADER = FOAM_HEADER.format(cls="dictionary", loc="system", obj="blockMeshDict")


def block_mesh_dict(radius: float, n: int, depth: float | None = None) -> str:
    """n cells along each side of the core (and around each quarter of the
    wall); radial cells chosen for near-square cells at the wall."""
    a = 0.4 * radius                       # core half-width
    c = radius / math.sqrt(2)
    dz = depth if depth is not None else 2 * a / n
    m = max(2, round((radius - a) / (math.pi * radius / 2 / n)))
    plane = [(-a, -a), (a, -a), (a, a), (-a, a), (-c, -c), (c, -c), (c, c), (-c, c)]
    pts = [(x, y, 0.0) for x, y in plane] + [(x, y, dz) for x, y in plane]
    verts = "\n".join(f"    ({x:.12g} {y:.12g} {z:.12g})" for x, y, z in pts)
    blocks = [
        ("0 1 2 3 8 9 10 11", n, n),
        ("4 5 1 0 12 13 9 8", n, m),
        ("5 6 2 1 13 14 10 9", n, m),
        ("6 7 3 2 14 15 11 10", n, m),
        ("7 4 0 3 15 12 8 11", n, m),
    ]
    btext = "\n".join(f"    hex ({v}) ({i} {j} 1) simpleGrading (1 1 1)"
                      for v, i, j in blocks)
    R = radius
    arcs = []
    for k, (p, q, mid) in enumerate([(4, 5, (0, -R)), (5, 6, (R, 0)),
                                     (6, 7, (0, R)), (7, 4, (-R, 0))]):
        for off, z in ((0, 0.0), (8, dz)):
            arcs.append(f"    arc {p + off} {q + off} ({mid[0]:.12g} {mid[1]:.12g} {z:.12g})")
    return (HEADER + "scale 1;\nvertices\n(\n" + verts + "\n);\nblocks\n(\n"
            + btext + "\n);\nedges\n(\n" + "\n".join(arcs) + "\n);\n"
            "boundary\n(\n    wall\n    {\n        type wall;\n        faces\n"
            "        (\n            (4 12 13 5)\n            (5 13 14 6)\n"
            "            (6 14 15 7)\n            (7 15 12 4)\n        );\n    }\n);\n"
            "defaultPatch { name frontAndBack; type empty; }\n"
            "mergePatchPairs ();\n")


RINGS = 10
BED = 0.2


def radial_report(case_dir: Path, out: Path, radius: float) -> list[str]:
    """Write the CSVs and the figure; returns summary lines."""
    import csv

    import numpy as np

    from gsf.foamcase import Case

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
        sc = a.scatter(C[k, 0], C[k, 1], c=c[k], s=(1.15 * side[k] * ppm) ** 2,
                       marker="s", cmap="coolwarm", vmin=0.3, vmax=0.7,
                       linewidths=0)
        a.add_patch(plt.Circle((0, 0), radius, fill=False, color="k", lw=0.8))
        a.set_aspect("equal")
        a.set_title(f"t = {float(t):.3g} s: fines fraction of the solids", fontsize=9)
        a.set_xlim(-1.05 * radius, 1.05 * radius)
        a.set_ylim(-1.05 * radius, 1.05 * radius)
    fig.colorbar(sc, ax=ax[1], fraction=0.046)
    mids = 0.5 * (edges[1:] + edges[:-1])
    for t, prof in rows[:: max(1, len(rows) // 5)] + [rows[-1]]:
        ax[2].plot(mids, prof, "o-", ms=3, label=f"t = {t:.3g} s")
    ax[2].set_xlabel("r / R")
    ax[2].set_ylabel("fines fraction of the solids in the ring")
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
    ap.add_argument("--cells", type=int, default=16,
                    help="cells along a side of the core / a quarter of the wall")
    ap.add_argument("--report", action="store_true",
                    help="write the radial segregation of a run drum case")
    ap.add_argument("--out", type=Path, default=None,
                    help="report folder (default CASE/postProcessing/drumReport)")
    a = ap.parse_args()
    if a.report:
        out = a.out or a.case / "postProcessing" / "drumReport"
        for line in radial_report(a.case, out, a.radius):
            print(line)
        print(f"wrote {out}/drumRadial.csv, drumIndex.csv, drumSegregation.png")
        return
    out = a.case / "system" / "blockMeshDict"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(block_mesh_dict(a.radius, a.cells))
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
