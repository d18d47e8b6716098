"""The tumbler to steady segregation against the scaling of Schlick,
Fan, Umbanhowar, Ottino and Lueptow (2015, J. Fluid Mech. 765, 632): the
steady degree of segregation depends only on the ratio of segregation to
diffusion, Lambda Pe, and grows with it; the time to reach it depends on
advection (issue 13, the tumbler scene).

tutorials/rotatingDrum -shearRate (shearRateSegregation +
shearRateDiffusion) in one of two flows: `--flow muI` (-muI: the flow
solved, the wall turning at 1 rad/s, no slip; the layer from the
rheology) or `--flow prescribed` (the tutorial's rolling layer, 10 mm deep
at the centre, solid-body rotation below: the kinematics of the paper's
own model), at `--cells N` per quarter wall, run for TURNS turns with the
closures' coefficients scaled:

- C_s and C_D scaled together (k, k): Lambda times k, Pe over k, Lambda Pe
  unchanged -> the paper: the same steady index, another transient;
- C_s alone (k, 1): Lambda Pe times k -> the paper: the index grows with k.

The groups are measured from the solved flow, per run, averaged over the
written times after the first turn: the flowing layer's depth delta_0 on the
line through the drum's centre normal to the free surface (from the free
surface, where f crosses half its bed value, to where the velocity along
the surface changes sign), its half-length L (the drum radius: half full),
the layer's shear rate gamma_dot = u_s/delta_0 (u_s the largest speed along
the surface above the layer's base, on the same line).  With w_0 = S gamma_dot (S = C_s d_s ln(d_l/d_s)), u_0 = gamma_dot
delta_0 and D_0 = C_D gamma_dot dbar^2 (dbar the volume-mean diameter):

    Lambda = w_0 L/(u_0 delta_0) = S L/delta_0^2      (segregation/advection)
    Pe     = u_0 delta_0^2/(L D_0) = delta_0^3/(L C_D dbar^2)
    Lambda Pe = S delta_0/(C_D dbar^2)                (segregation/diffusion)
    epsilon = delta_0/L

(the roles the paper gives its groups; its O(1) normalisation could not
be checked here: the absolute Lambda Pe is ours, the ratios between runs
are not affected).

Steady index: the mean of the index std(c)/mean(c) (per half turn) over
the second half of the run, with its standard deviation there (the solved
layer is unsteady: the index fluctuates once saturated); its drift: the
mean over the last quarter minus that over the third.  Transient: the time
[turns] at which the index first reaches 90 % of the steady index.

`--band-cell H` runs on the layer-aligned mesh of the tutorial's
`-bandCell H` (the O-grid turned to the surface, cells of H across the
layer and its front; `--angle`, `--band` as the tutorial's): the set is
then named e.g. prescribed48band100um.  `--flow muI` needs it (the
tutorial's -muI: on the plain O-grid the air over the slanted surface
drags the layer below tan^-1 mu_s; validation/segregation/report.md, "The
mu(I) drum flow"); the set muI24 of the summary is the plain O-grid with
the earlier -muI numerics.

Each flow and mesh is a set (muI24, prescribed24, prescribed48, ...):
writes the key `tumblerScaling` of OUT/summary.json ({set: {run: ...}},
the sets not run kept, as the other keys), OUT/tumblerScaling.csv (a row
per set and run), OUT/tumblerScalingIndex.csv (the index per half turn)
and OUT/tumblerScaling.png, all from every set in the summary.

Usage: gsf tumblerscaling OUT [--work DIR] [--flow muI|prescribed]
       [--cells 24] [--band-cell H [--angle 30] [--band LO HI]] [--turns 30]
       [--runs base same2 same0.5 ...] [--jobs 1] [--reuse]
"""
from __future__ import annotations

import argparse
import csv
import json
import math
import re
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

from gsf.case import dictedit
from gsf.case.foamcase import PROJECT, Case, copy_inputs, run_allrun
from gsf.mesh.drum import ANGLE, BAND
from gsf.post.drumreport import surface_line

DRUM = PROJECT / "tutorials" / "rotatingDrum"
CS, CD = 0.26, 0.042          # the closures' defaults (Schlick 2015; Fan 2014)
RADIUS = 0.05
OMEGA = 1.0
D_SMALL, D_LARGE = 0.5e-3, 1.0e-3
BED = 0.2

#: name -> (factor on C_s, factor on C_D)
RUNS = {
    "base": (1.0, 1.0),
    "same2": (2.0, 2.0),
    "same0.5": (0.5, 0.5),
    "seg0.5": (0.5, 1.0),
    "seg2": (2.0, 1.0),
    "seg0.25": (0.25, 1.0),
    # C_D times 16: Lambda Pe 16 times smaller, the front across the layer
    # (width about delta_0/(Lambda Pe)) 16 times wider, resolved by the mesh
    "D16_base": (1.0, 16.0),
    "D16_same2": (2.0, 32.0),
    "D16_same0.5": (0.5, 8.0),
    "D16_seg0.5": (0.5, 16.0),
    "D16_seg2": (2.0, 16.0),
    "D16_seg4": (4.0, 16.0),
}


class Mesh:
    """The drum's mesh: cells per quarter wall and, for the layer-aligned
    mesh, the cell across the band, the surface angle and the band."""

    def __init__(self, cells: int = 24, band_cell: float | None = None,
                 angle: float = ANGLE, band: tuple[float, float] = BAND):
        self.cells, self.band_cell, self.angle, self.band = cells, band_cell, angle, band

    def tag(self) -> str:
        """24, 48, ... or 48band100um (the band's cell in micrometres)."""
        if self.band_cell is None:
            return f"{self.cells}"
        return f"{self.cells}band{self.band_cell * 1e6:.0f}um"

    def across(self) -> float:
        """The cell size across the layer at the drum's centre [m]: the
        band's, or the uniform core's (0.8 R / cells)."""
        return self.band_cell if self.band_cell is not None else 0.8 * RADIUS / self.cells

    def options(self) -> str:
        opts = f"-cells {self.cells}"
        if self.band_cell is not None:
            opts += (f" -bandCell {self.band_cell:g} -angle {self.angle:g}"
                     f" -band {self.band[0]:g} {self.band[1]:g}")
        return opts


def _mesh(cells) -> Mesh:
    return cells if isinstance(cells, Mesh) else Mesh(cells)


def case_name(name: str, flow: str = "muI", cells: int | Mesh = 24) -> str:
    """The run's folder (the mu(I) set at 24 cells keeps its first name)."""
    tag = _mesh(cells).tag()
    return f"tumbler_{name}" if (flow, tag) == ("muI", "24") else f"tumbler_{flow}{tag}_{name}"


def allrun_options(flow: str, cells: int | Mesh) -> str:
    return ("-muI " if flow == "muI" else "") + "-shearRate " + _mesh(cells).options()


def prepare(work: Path, name: str, turns: float, flow: str = "muI",
            cells: int | Mesh = 24) -> Path:
    kS, kD = RUNS[name]
    case = work / case_name(name, flow, cells)
    copy_inputs(DRUM, case)
    cd = case / "system" / "controlDict"
    text = dictedit.set_entry(cd.read_text(), "endTime", f"{turns * 2 * math.pi:.6f}")
    cd.write_text(text)
    gp = case / "constant" / "granularProperties"
    text = gp.read_text()
    seg = dictedit.find(text, "segregationFlux")
    body = (f"    shearRateSegregationCoeffs {{ Cs {CS * kS:.6g}; }}\n"
            f"    shearRateDiffusionCoeffs   {{ CD {CD * kD:.6g}; }}\n")
    ls = text.rfind("\n", 0, seg.close) + 1
    gp.write_text(text[:ls] + body + text[ls:])
    return case


def layer(case: Case, t: str, C: np.ndarray) -> dict:
    """Depth, surface speed and shear rate of the flowing layer on the line
    through the centre normal to the free surface."""
    ff = case.read_field("f.fines", t)
    fc = case.read_field("f.coarse", t)
    f = ff + fc
    U = case.read_field("U", t)[:, :2]
    half = 0.5 * f.max()
    # the free surface: a line fitted through the half-f crossings of the
    # columns |x| <= 3 cm
    tol = 0.6 * math.sqrt(math.pi * RADIUS ** 2 / len(C))
    slope, y0 = surface_line(C, f, RADIUS)
    beta = math.atan(slope)
    down = -np.array([math.cos(beta), math.sin(beta)])    # downhill (omega > 0)
    normal = np.array([-math.sin(beta), math.cos(beta)])  # out of the bed
    surf = np.array([0.0, y0])
    rel = C[:, :2] - surf
    depth_all = -(rel @ normal)         # depth below the surface
    off = rel @ down                    # along the surface

    def probe(width: float):
        sel = (np.abs(off) < width) & (depth_all > -0.01) & (depth_all < 0.04)
        s, us, fv = depth_all[sel], U[sel] @ down, f[sel]
        o = np.argsort(s)
        s, us, fv = s[o], us[o], fv[o]
        bed = fv > 0.5 * half
        s, us = s[bed], us[bed]
        i = np.nonzero((us[:-1] > 0) & (us[1:] <= 0))[0]
        depth = float("nan")
        if len(i):
            j = i[0]
            depth = float(s[j] + (s[j + 1] - s[j]) * us[j] / (us[j] - us[j + 1]))
        return s, us, depth

    # the line's cells: within tol of it; on a layer-aligned mesh (cells
    # long along the surface and centred off the line) none may be, and
    # the window is widened until the line crosses the layer's base
    for k in (1.0, 1.5, 2.0, 3.0):
        s, us, depth = probe(k * tol)
        if depth == depth:
            break
    # the surface speed: the largest along the line above the layer's base
    # (the prescribed flow is at rest above the fill height, so the cell
    # that straddles the surface may have none)
    top = s < depth if depth == depth else np.zeros(len(s), bool)
    u_s = float(us[top].max()) if top.any() else float("nan")
    return dict(angle=math.degrees(beta), depth=depth, surfaceSpeed=u_s,
                gammaDot=u_s / depth if depth > 0 else float("nan"))


def analyse(name: str, case: Path, wall: float) -> dict:
    kS, kD = RUNS[name]
    c = Case(case)
    with open(case / "postProcessing" / "drumReport" / "drumIndex.csv") as fh:
        rows = [[float(v) for v in r] for r in list(csv.reader(fh))[1:]]
    t = np.array([r[0] for r in rows])
    idx = np.array([r[2] for r in rows])
    turn = 2 * math.pi / OMEGA
    turns = t / turn
    end = turns[-1]
    # the solved layer is unsteady (the index fluctuates by about 0.01-0.02
    # from half turn to half turn once it has saturated): the steady index
    # is the mean over the second half of the run, its drift the mean of
    # the last quarter minus that of the third
    half = turns > 0.5 * end + 1e-6
    last = turns > 0.75 * end + 1e-6
    steady = float(idx[half].mean())
    spread = float(idx[half].std())
    drift = float(idx[last].mean() - idx[half & ~last].mean())
    k = np.nonzero(idx >= 0.9 * steady)[0]
    t90 = float("nan")
    if len(k) and k[0] > 0:
        j = k[0]
        t90 = float(turns[j - 1] + (turns[j] - turns[j - 1])
                    * (0.9 * steady - idx[j - 1]) / (idx[j] - idx[j - 1]))
    C = c.cell_centres()
    lay = [layer(c, tt, C) for tt in c.times()[1:] if float(tt) / turn > 1 - 1e-6]
    depth = float(np.nanmean([v["depth"] for v in lay]))
    gd = float(np.nanmean([v["gammaDot"] for v in lay]))
    us = float(np.nanmean([v["surfaceSpeed"] for v in lay]))
    angle = float(np.mean([v["angle"] for v in lay]))
    S = CS * kS * D_SMALL * math.log(D_LARGE / D_SMALL)
    cd = CD * kD
    ff0 = c.read_field("f.fines", c.times()[0])
    fc0 = c.read_field("f.coarse", c.times()[0])
    V = c.cell_volumes()
    dbar = float((ff0 * D_SMALL + fc0 * D_LARGE) @ V / ((ff0 + fc0) @ V))
    L = RADIUS
    lam = S * L / depth ** 2
    pe = depth ** 3 / (L * cd * dbar ** 2)
    log = (case / "log.granularSegregationFoam").read_text()
    mass = {}
    for sp in ("fines", "coarse"):
        m = [float(v) for v in re.findall(rf"Species {sp}: mass = (\S+)", log)]
        mass[sp] = abs(m[-1] - m[0]) / m[0]
    # bounds: the smallest species fraction and the largest solids fraction
    # of every step (the log's species and solids lines)
    fmin = min(float(v) for v in re.findall(r"Species \S+: mass = \S+\s+min = (\S+)", log))
    fmax = max(float(v) for v in re.findall(r"Solids: max f = (\S+)", log))
    with open(case / "postProcessing" / "drumReport" / "drumRadial.csv") as fh:
        radial = [[float(v) for v in r] for r in list(csv.reader(fh))[1:]]
    return dict(name=name, Cs=CS * kS, CD=cd, S=S, dbar=dbar, delta0=depth,
                surfaceSpeed=us, gammaDot=gd, angleDeg=angle, L=L, epsilon=depth / L,
                Lambda=lam, Pe=pe, LambdaPe=lam * pe, steadyIndex=steady,
                steadySpread=spread, drift=drift, t90Turns=t90, turns=float(end), wallTimeS=wall,
                massChange=max(mass.values()), minFraction=fmin, maxSolids=fmax,
                cells=len(V), rings=radial[-1][1:],
                index=[[float(a), float(b)] for a, b in zip(turns, idx)])


def execute(work: Path, name: str, turns: float, reuse: bool, flow: str = "muI",
            cells: int | Mesh = 24) -> dict:
    case = work / case_name(name, flow, cells)
    stamp = case / "wallTime"
    if reuse and stamp.exists():
        wall = float(stamp.read_text())
    else:
        case = prepare(work, name, turns, flow, cells)
        wall = run_allrun(case, allrun_options(flow, cells))
        stamp.write_text(f"{wall:.3f}\n")
    res = analyse(name, case, wall)
    print(f"tumbler {flow}{_mesh(cells).tag()} {name}: Cs {res['Cs']:.4g} CD {res['CD']:.4g}: delta0 "
          f"{res['delta0'] * 1e3:.2f} mm, Lambda {res['Lambda']:.3g}, Pe {res['Pe']:.3g}, "
          f"Lambda Pe {res['LambdaPe']:.3g}; steady index {res['steadyIndex']:.4f} "
          f"+- {res['steadySpread']:.4f} (drift {res['drift']:+.4f}), t90 {res['t90Turns']:.2f} turns, "
          f"{wall:.0f} s", flush=True)
    return res


KEYS = ("name", "Cs", "CD", "delta0", "surfaceSpeed", "gammaDot", "angleDeg", "epsilon",
        "Lambda", "Pe", "LambdaPe", "steadyIndex", "steadySpread", "drift", "t90Turns", "turns",
        "massChange", "minFraction", "maxSolids", "wallTimeS")


def write_tables(sets: dict, series: dict, out: Path) -> None:
    """tumblerScaling.csv (a row per set and run) and
    tumblerScalingIndex.csv (set, run, turns, index)."""
    with open(out / "tumblerScaling.csv", "w") as fh:
        fh.write("set," + ",".join(KEYS) + "\n")
        for sname, runs in sets.items():
            for name, r in runs.items():
                row = dict(r, name=name)
                fh.write(sname + "," + ",".join(
                    row[k] if isinstance(row[k], str) else f"{row[k]:.6g}" for k in KEYS) + "\n")
    with open(out / "tumblerScalingIndex.csv", "w") as fh:
        fh.write("set,name,turns,index\n")
        for (sname, name), pts in series.items():
            for t, v in pts:
                fh.write(f"{sname},{name},{t:.4f},{v:.5f}\n")


def read_series(out: Path) -> dict:
    series: dict = {}
    path = out / "tumblerScalingIndex.csv"
    if path.exists():
        with open(path) as fh:
            for r in csv.DictReader(fh):
                series.setdefault((r["set"], r["name"]), []).append(
                    (float(r["turns"]), float(r["index"])))
    return series


def plot(sets: dict, series: dict, out: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = [k for k in sets if len(sets[k]) > 1]     # the scaling sets
    fig, ax = plt.subplots(1, 1 + len(names), figsize=(5 * (1 + len(names)), 4.3))
    marks = "osD^v<>"
    for k, sname in enumerate(names):
        a = ax[1 + k]
        for name, r in sets[sname].items():
            same = RUNS[name][0] == RUNS[name][1]
            if (sname, name) in series:
                tt, ii = zip(*series[(sname, name)])
                a.plot(tt, ii, "-" if same else "--",
                       label=f"{name}: C_s x{RUNS[name][0]:g}, C_D x{RUNS[name][1]:g}")
        a.set_xlabel("turns [-]"); a.set_ylabel("segregation index std(c)/mean(c) [-]")
        a.set_title(f"{sname}: index per half turn (solid: Lambda Pe of base)", fontsize=9)
        a.grid(alpha=0.3); a.legend(fontsize=7)
        xs = [r["LambdaPe"] for r in sets[sname].values()]
        ys = [r["steadyIndex"] for r in sets[sname].values()]
        es = [r["steadySpread"] for r in sets[sname].values()]
        o = np.argsort(xs)
        ax[0].errorbar(np.array(xs)[o], np.array(ys)[o], yerr=np.array(es)[o],
                       fmt=marks[k % len(marks)], capsize=3, label=sname)
        for name, r in sets[sname].items():
            if RUNS[name][0] == RUNS[name][1] and name != "base":
                ax[0].annotate(name, (r["LambdaPe"], r["steadyIndex"]), fontsize=6,
                               xytext=(3, 3), textcoords="offset points")
    ax[0].set_xscale("log")
    ax[0].set_xlabel("Lambda Pe = S delta_0 / (C_D dbar^2) [-]")
    ax[0].set_ylabel("steady index (second half of the run) [-]")
    ax[0].set_title("steady segregation against Lambda Pe", fontsize=10)
    ax[0].grid(alpha=0.3); ax[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "tumblerScaling.png", dpi=110)
    plt.close(fig)


def mesh_rows(sets: dict) -> list[dict]:
    """The base run of every set, with its mesh: the cell across the layer
    and the cells (sets run before these were recorded: from the set's
    name, the tutorial's mesh)."""
    from gsf.mesh.drum import block_mesh_dict

    rows = []
    for sname, runs in sets.items():
        if "base" not in runs:
            continue
        r = runs["base"]
        m = re.fullmatch(r"(muI|prescribed)(\d+)(?:band(\d+)um)?", sname)
        if not m:
            continue
        flow, n = m.group(1), int(m.group(2))
        band = int(m.group(3)) / 1e6 if m.group(3) else None
        across = r.get("acrossCell", band if band else 0.8 * RADIUS / n)
        cells = r.get("cells")
        if cells is None:
            # the tutorial's band and angle (the sets that recorded no
            # cells were run with them)
            text = block_mesh_dict(RADIUS, n, angle=ANGLE if band else 0.0, band_cell=band)
            cells = sum(int(a) * int(b) for a, b in
                        re.findall(r"hex \([^)]*\) \((\d+) (\d+) 1\)", text))
        rows.append(dict(set=sname, flow=flow, cellsAlong=n, acrossCell=across, cells=cells,
                         LambdaPe=r["LambdaPe"], delta0=r["delta0"],
                         steadyIndex=r["steadyIndex"], steadySpread=r["steadySpread"],
                         drift=r["drift"], t90Turns=r["t90Turns"], turns=r["turns"],
                         massChange=r["massChange"], wallTimeS=r["wallTimeS"]))
    return rows


def plot_mesh(sets: dict, series: dict, out: Path) -> None:
    """The base run on every mesh (issue 13, the tumbler's mesh
    dependence): tumblerMesh.csv and tumblerMesh.png, the steady index
    against the cell across the layer, and the index in time."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = mesh_rows(sets)
    keys = ("set", "flow", "cellsAlong", "acrossCell", "cells", "LambdaPe", "delta0",
            "steadyIndex", "steadySpread", "drift", "t90Turns", "turns", "massChange",
            "wallTimeS")
    with open(out / "tumblerMesh.csv", "w") as fh:
        fh.write(",".join(keys) + "\n")
        for r in rows:
            fh.write(",".join(r[k] if isinstance(r[k], str) else f"{r[k]:.6g}"
                              for k in keys) + "\n")
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.3))
    # one line per family: the O-grid, and the aligned mesh at each number
    # of cells along the layer, for each flow
    families: dict = {}
    for r in rows:
        aligned = "band" in r["set"]
        key = (r["flow"], f"aligned, {r['cellsAlong']} along" if aligned else "O-grid")
        families.setdefault(key, []).append(r)
    marks = "osD^v<>"
    for k, ((flow, fam), rr) in enumerate(sorted(families.items())):
        rr.sort(key=lambda r: r["acrossCell"])
        ax[0].errorbar([r["acrossCell"] * 1e3 for r in rr], [r["steadyIndex"] for r in rr],
                       yerr=[r["steadySpread"] for r in rr], fmt=marks[k % len(marks)] + "-",
                       capsize=3, label=f"{flow} layer, {fam}")
    for r in rows:
        if (r["set"], "base") in series:
            tt, ii = zip(*series[(r["set"], "base")])
            ax[1].plot(tt, ii, "-" if r["flow"] == "prescribed" else "--", label=r["set"])
    ax[0].set_xscale("log")
    ax[0].set_xlabel("cell across the layer [mm]")
    ax[0].set_ylabel("steady index [-]")
    ax[0].set_title("the closures' own coefficients (C_s 0.26, C_D 0.042)", fontsize=10)
    ax[1].set_xlabel("turns [-]"); ax[1].set_ylabel("segregation index std(c)/mean(c) [-]")
    ax[1].set_title("base run on each mesh", fontsize=10)
    for a in ax:
        a.grid(alpha=0.3); a.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "tumblerMesh.png", dpi=110)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out", type=Path)
    ap.add_argument("--work", type=Path, default=None)
    ap.add_argument("--flow", choices=["muI", "prescribed"], default="muI")
    ap.add_argument("--cells", type=int, default=24,
                    help="cells along a quarter of the wall (the tutorial's -cells)")
    ap.add_argument("--band-cell", type=float, default=None,
                    help="the layer-aligned mesh (the tutorial's -bandCell): cell [m] "
                         "across the band")
    ap.add_argument("--angle", type=float, default=ANGLE,
                    help="its surface angle [deg] (the tutorial's -angle)")
    ap.add_argument("--band", type=float, nargs=2, default=BAND,
                    metavar=("LO", "HI"), help="its band [m] (the tutorial's -band)")
    ap.add_argument("--turns", type=float, default=30)
    ap.add_argument("--runs", nargs="*", default=list(RUNS), choices=list(RUNS))
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--reuse", action="store_true",
                    help="analyse complete runs found in the work folder again")
    a = ap.parse_args(argv)
    a.out.mkdir(parents=True, exist_ok=True)
    work = a.work or a.out / "cases"
    work.mkdir(parents=True, exist_ok=True)
    mesh = Mesh(a.cells, a.band_cell, a.angle, tuple(a.band))
    with ThreadPoolExecutor(a.jobs) as pool:
        res = list(pool.map(lambda n: execute(work, n, a.turns, a.reuse, a.flow, mesh),
                            a.runs))
    sname = f"{a.flow}{mesh.tag()}"
    path = a.out / "summary.json"
    summary = json.loads(path.read_text()) if path.exists() else {}
    sets = summary.get("tumblerScaling", {})
    sets[sname] = {r["name"]: {**{k: r[k] for k in KEYS if k != "name"},
                               "cells": r["cells"], "acrossCell": mesh.across()}
                   for r in res}
    summary["tumblerScaling"] = sets
    path.write_text(json.dumps(summary, indent=1) + "\n")
    series = {k: v for k, v in read_series(a.out).items() if k[0] != sname}
    for r in res:
        series[(sname, r["name"])] = [tuple(p) for p in r["index"]]
    write_tables(sets, series, a.out)
    plot(sets, series, a.out)
    plot_mesh(sets, series, a.out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
