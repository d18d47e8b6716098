"""The flux-form segregation closures (shearRateSegregation,
shearRateDiffusion, grayThornton) against exact answers, and the paper's
short hopper with mu(I) and each closure.  Writes into OUT: summary.json
(galileanMaxChange, galileanMaxChangePaper, columnL2 {Pe10, Pe30},
shockErrorCells, tridisperseMassError, fluxSumMax, and the details),
exact.png (columns, shocks, Galilean profiles, polydisperse layers),
hopper.csv and hopper.png (outflow and ring curves per closure), and the
tumbler: tutorials/rotatingDrum with the mu(I)-solved rolling layer, the
paper-style default closure and the shear-rate closures (tumbler.csv:
ring profiles and index per half turn; the dynamic angle of the surface),
and the heap: tutorials/boundedHeap at two feed rates and two meshes, and
at rest (heap.csv: the deposit's fines share against x/W; heap.png).

Usage: gsf segregation OUT [--work DIR]
       [--only exact hopper tumbler heap] [--hopper-cell 0.0025]
       [--heap-runs q24_n160 ...]
(--only: those parts, the others' entries of an existing summary.json kept;
--heap-runs: only those heap runs, merged into the summary's heap entries;
heapMesh.csv/png: the deposit of each feed on every mesh run)
"""
from __future__ import annotations

import argparse
import csv
import json
import re
import time
from pathlib import Path

import numpy as np

from gsf.case import closures as C
from gsf.case import dictedit
from gsf.case.foamcase import PROJECT, Case, copy_inputs, run_allrun
from gsf.post.drumreport import surface_line

TUTORIAL = PROJECT / "tutorials" / "shortHopper6040"
BINS = 20

HOPPER_CLOSURES = {
    "paper": None,     # the tutorial's: eqs. 4a-4c
    "shearRate": """{
    model           composite;
    compositeCoeffs { mechanisms (shearRateSegregation shearRateDiffusion); }
    shearRateSegregationCoeffs { Cs 0.26; }
    shearRateDiffusionCoeffs   { CD 0.042; }
}""",
    "shearRatePressure": """{
    model           composite;
    compositeCoeffs { mechanisms (shearRateSegregation shearRateDiffusion); }
    shearRateSegregationCoeffs { Cs 0.26; pressureScaled yes; }
    shearRateDiffusionCoeffs   { CD 0.042; }
}""",
}


def exact_cases(work: Path) -> tuple[dict, dict]:
    """Every exact case; the summary and the curves for the figure."""
    out: dict = {}
    curves: dict = {}
    t0 = time.perf_counter()
    g = C.measure_galilean(work / "galilean")
    out["galileanMaxChange"] = max(g["shearRate"], g["grayThornton"])
    out["galileanMaxChangePaper"] = g["paper"]
    out["galilean"] = g
    for cl in ("shearRate", "grayThornton", "paper"):
        for dU in (0.0, C.GALILEAN["dU"]):
            case = Case(work / "galilean" / f"{cl}_dU{dU:g}")
            z = case.cell_centres()[:, 2]
            x = case.cell_centres()[:, 0]
            sel = np.abs(x - x.min()) < 1e-9
            o = np.argsort(z[sel])
            curves[f"gal_{cl}_{dU:g}"] = (z[sel][o], C.shares(case, C.BINARY)["fines"][sel][o])
    print(f"galilean: {g} ({time.perf_counter() - t0:.0f} s)", flush=True)

    out["columnL2"] = {}
    for pe in (10, 30):
        r = C.measure_gt_column(work / f"column_Pe{pe}", pe)
        out["columnL2"][f"Pe{pe}"] = r["l2"]
        out.setdefault("columnFChange", {})[f"Pe{pe}"] = r["fChange"]
        case = Case(work / f"column_Pe{pe}")
        z = case.cell_centres()[:, 2]
        o = np.argsort(z)
        curves[f"col{pe}"] = (z[o] / C.COLUMN["H"], C.shares(case, C.BINARY)["fines"][o],
                              C.logistic_cell_means(pe, C.COLUMN["M"], len(z)))
    print(f"columns: {out['columnL2']}", flush=True)

    out["shearColumnL2"] = {}
    for n in (20, 40, 80, 160):
        out["shearColumnL2"][str(n)] = C.measure_shear_column(work / f"shearColumn_{n}", n)["l2"]
    e = [out["shearColumnL2"][k] for k in ("20", "40", "80", "160")]
    out["shearColumnOrder"] = [float(np.log2(e[i] / e[i + 1])) for i in range(3)]
    case = Case(work / "shearColumn_80")
    z = case.cell_centres()[:, 2]
    o = np.argsort(z)
    curves["shearCol"] = (z[o] / C.SHEAR_COLUMN["H"], C.shares(case, C.BINARY)["coarse"][o],
                          C.shear_column_profile(80))
    print(f"shear column: {out['shearColumnL2']}", flush=True)

    s = C.measure_shocks(work / "shocks")
    out["shockErrorCells"] = max(s["lowerCells"], s["upperCells"])
    out["shocks"] = s
    case = Case(work / "shocks")
    cc = case.cell_centres()
    curves["shocks"] = (cc[:, 0], cc[:, 2], C.shares(case, C.BINARY)["fines"])
    print(f"shocks: {s}", flush=True)

    for name, species in (("tridisperse", C.TRI), ("fiveSizes", C.FIVE)):
        r = C.measure_polydisperse(work / name, species)
        out[name] = r
        case = Case(work / name)
        z = case.cell_centres()[:, 2]
        o = np.argsort(z)
        sh = C.shares(case, species)
        curves[name] = (z[o], {k: v[o] for k, v in sh.items()})
    out["tridisperseMassError"] = out["tridisperse"]["massError"]
    print(f"polydisperse: {out['tridisperse']} {out['fiveSizes']}", flush=True)

    sums = {}
    for model in C.FLUX_MODELS:
        for mix in ("BINARY", "TRI", "FIVE"):
            r = C.measure_flux_sum(work / f"fluxSum_{model}_{mix}", model, getattr(C, mix))
            sums[f"{model}/{mix}"] = r["fluxSumMax"]
    out["fluxSumMax"] = max(sums.values())
    out["fluxSum"] = sums
    print(f"flux sums: max {out['fluxSumMax']:.3g}", flush=True)
    return out, curves


def hopper(work: Path, cell: float) -> dict:
    """The paper's short hopper, mu(I), with each closure: the outflow's
    fines curve and the rings, wall time."""
    from gsf.post.discharge import read_discharge, segregation_in_time
    from gsf.post.paper2002 import segregation_in_space

    results = {}
    for name, seg in HOPPER_CLOSURES.items():
        case = work / f"hopper_{name}"
        copy_inputs(TUTORIAL, case)
        if seg:
            gp = case / "constant" / "granularProperties"
            text = dictedit.remove_entry(gp.read_text(), "segregationFlux")
            gp.write_text(text.rstrip("\n") + "\n\nsegregationFlux\n" + seg + "\n")
        wall = run_allrun(case, f"-muI -cell {cell}")
        table = read_discharge(case)
        x, y = segregation_in_time(table, "fines", BINS)
        _, xs, rings = segregation_in_space(table, BINS)
        log = (case / "log.granularSegregationFoam").read_text()
        steps = log.count("\nTime = ")
        results[name] = dict(wall=wall, steps=steps, x=x.tolist(), y=y.tolist(),
                             ringX=xs.tolist(), rings=[r.tolist() for r in rings],
                             spread=float(np.nanmax(y) - np.nanmin(y)))
        print(f"hopper {name}: {wall:.0f} s, {steps} steps, outflow spread "
              f"{results[name]['spread']:.4f}", flush=True)
    return results


DRUM = PROJECT / "tutorials" / "rotatingDrum"
HEAP = PROJECT / "tutorials" / "boundedHeap"


def surface_angle(case: Case, t: str) -> float:
    """Dynamic angle [deg] of the bed's free surface: the height where f
    crosses half the bed's fraction in 13 columns |x| <= 3 cm, fitted."""
    C = case.cell_centres()
    f = sum(case.read_field(f"f.{k}", t) for k in ("fines", "coarse"))
    # a column of cells: within about half a cell of x0
    slope, _ = surface_line(C, f, np.hypot(C[:, 0], C[:, 1]).max())
    return float(np.degrees(np.arctan(slope)))


#: the tumbler's mesh: the layer-aligned one that -muI needs (on the plain
#: O-grid the air over the slanted surface drags it below tan^-1 mu_s),
#: turned to the solved surface (25 degrees) with the band around its
#: 12.5 mm layer (validation/segregation/report.md, "The mu(I) drum flow")
TUMBLER_MESH = "-bandCell 4e-4 -angle 25 -band -0.019 0.004"


def tumbler(work: Path) -> dict:
    """rotatingDrum -muI (flow solved, wall turning at 1 rad/s) on the
    layer-aligned mesh with the default closure and with -shearRate: ring
    profiles, index, angle."""

    results = {}
    for name, opts in (("default", f"-muI {TUMBLER_MESH}"),
                       ("shearRate", f"-muI -shearRate {TUMBLER_MESH}")):
        case = work / f"tumbler_{name}"
        copy_inputs(DRUM, case)
        wall = run_allrun(case, opts)
        rep = case / "postProcessing" / "drumReport"
        with open(rep / "drumRadial.csv") as fh:
            radial = [[float(v) for v in r] for r in list(csv.reader(fh))[1:]]
        with open(rep / "drumIndex.csv") as fh:
            index = [[float(v) for v in r] for r in list(csv.reader(fh))[1:]]
        c = Case(case)
        angles = {t: surface_angle(c, t) for t in c.times()[1:]}
        log = (case / "log.granularSegregationFoam").read_text()
        mass = {}
        for k in ("fines", "coarse"):
            m = [float(v) for v in re.findall(rf"Species {k}: mass = (\S+)", log)]
            mass[k] = abs(m[-1] - m[0]) / m[0]
        results[name] = dict(wall=wall, radial=radial, index=index, angles=angles,
                             massChange=mass, finalIndex=index[-1][-1],
                             rings=radial[-1][1:])
        print(f"tumbler {name}: {wall:.0f} s, index {index[-1][-1]:.3f}, rings "
              f"{[round(v, 3) for v in radial[-1][1:]]}, angle "
              f"{np.mean(list(angles.values())[1:]):.1f} deg", flush=True)
    return results


#: the heap's runs: name -> Allrun options (the feed of 6 cm2/s for 15 s,
#: and four times that for a quarter of the time: the same deposit at four
#: times the rise velocity; the heap at rest for 2 s)
HEAP_RUNS = {
    "q6_n40": "-cells 40",
    "q24_n40": "-cells 40 -feedSpeed 0.24 -feedTime 3.75",
    "static_n40": "-cells 40 -static",
    "static_n80": "-cells 80 -static",
    "q24_n80": "-cells 80 -feedSpeed 0.24 -feedTime 3.75",
    "q6_n80": "-cells 80",
}

#: the mesh check of the heap (--heap-runs q24_n160: about an hour here),
#: not part of the default set
HEAP_MESH_RUNS = {
    "q24_n160": "-cells 160 -feedSpeed 0.24 -feedTime 3.75",
}


def heap(work: Path, report_only: bool = False, names: list[str] | None = None) -> dict:
    """tutorials/boundedHeap: the deposit's profile, the layer, the mass.
    report_only: the cases of an earlier run reported again (gsf
    heapreport), not rerun; their wall times are those recorded then.
    names: only these runs (of HEAP_RUNS and HEAP_MESH_RUNS)."""
    import subprocess

    from gsf.case.foamcase import foam_env

    runs = {**HEAP_RUNS, **HEAP_MESH_RUNS}
    results = {}
    for name in names or list(HEAP_RUNS):
        opts = runs[name]
        case = work / f"heap_{name}"
        wall_file = case / "wallTime"
        if report_only:
            subprocess.run(["gsf", "heapreport", "."], cwd=case, env=foam_env(),
                           check=True, capture_output=True)
            wall = float(wall_file.read_text())
        else:
            copy_inputs(HEAP, case)
            if name.startswith("static"):
                cd = case / "system" / "controlDict"
                text = dictedit.set_entry(cd.read_text(), "endTime", "2")
                cd.write_text(dictedit.set_entry(text, "writeInterval", "0.1"))
            wall = run_allrun(case, opts)
            wall_file.write_text(f"{wall:.1f}\n")
        rep = case / "postProcessing" / "heapReport"
        summary = json.loads((rep / "heapSummary.json").read_text())
        with open(rep / "heapProfile.csv") as fh:
            profile = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(fh)]
        with open(rep / "heapTime.csv") as fh:
            series = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(fh)]
        results[name] = dict(wall=wall, summary=summary, profile=profile, series=series)
        print(f"heap {name}: {wall:.0f} s, deposit fines share "
              f"{[None if v is None else round(v, 3) for v in summary['depositFinesShare']]}, "
              f"angle {summary['surfaceAngle']:.1f} deg, final max speed "
              f"{summary['finalMaxSpeedBulk']:.2e} m/s", flush=True)
    return results


def plot_heap(res: dict, out: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    lines = ["run,xOverW,depositFinesShare,depositSolidsVolume,surfaceSpeed,layerThickness"]
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    for name, v in res.items():
        if name.startswith("static"):
            series = [r for r in v["series"] if r["time"] > 0]
            ax[1].plot([r["time"] for r in series],
                       [1e3 * r["maxSpeedBulk"] for r in series], "o-", ms=3,
                       label=f"{name}: largest speed in the interior")
            continue
        for r in v["profile"]:
            lines.append(f"{name},{r['xOverW']:.3f},{r['depositFinesShare']:.5f},"
                         f"{r['depositSolidsVolume']:.5g},{r['surfaceSpeed']:.5g},"
                         f"{r['layerThickness']:.5g}")
        ax[0].plot([r["xOverW"] for r in v["profile"]],
                   [r["depositFinesShare"] for r in v["profile"]], "o-", label=name)
    (out / "heap.csv").write_text("\n".join(lines) + "\n")
    ax[0].axhline(0.5, color="0.5", lw=0.8, ls="--", label="feed")
    ax[0].set_xlabel("x / W from the feed wall [-]")
    ax[0].set_ylabel("fines' share of the deposit [-]")
    ax[0].set_title("bounded heap, mu(I) layer, shear-rate closures", fontsize=10)
    ax[0].set_ylim(0.2, 0.8)
    # the cap's Newtonian creep at the feed wall: tan(20) rho_b g H^2/(2 muMax)
    H = 0.01 + 0.2 * np.tan(np.radians(20))
    creep = np.tan(np.radians(20)) * (0.55 * 2500 + 0.45 * 1.2) * 9.81 * H ** 2 / 2e4
    ax[1].axhline(1e3 * creep, color="0.4", ls="--", lw=0.8, label="the cap's creep")
    ax[1].set_ylim(0, None)
    ax[1].set_xlabel("time [s]")
    ax[1].set_ylabel("[mm/s]")
    ax[1].set_title("heap at rest (20 deg, cap 1e4, consistent)", fontsize=10)
    for a in ax:
        a.grid(alpha=0.3)
        a.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "heap.png", dpi=110)
    plt.close(fig)


def plot_heap_mesh(runs: dict, out: Path) -> None:
    """The deposit's profile of each feed on every mesh run (from the
    summary's heap entries): heapMesh.csv and heapMesh.png."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    lines = ["feed,cells,xOverW,depositFinesShare"]
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    for k, feed in enumerate(("q6", "q24")):
        names = sorted((n for n in runs if n.startswith(feed + "_n")),
                       key=lambda n: int(n.split("_n")[1]))
        for name in names:
            share = runs[name]["depositFinesShare"]
            n = int(name.split("_n")[1])
            x = (np.arange(len(share)) + 0.5) / len(share)
            for xx, v in zip(x, share):
                lines.append(f"{feed},{n},{xx:.3f},{v:.5f}")
            ax[k].plot(x, share, "o-", label=f"{n} cells (drop {runs[name]['depositShareDrop']:.3f})")
        ax[k].set_title(f"feed {feed[1:]} cm2/s: the deposit on each mesh", fontsize=10)
        ax[k].set_xlabel("x / W from the feed wall [-]")
        ax[k].set_ylabel("fines' share of the deposit [-]")
        ax[k].axhline(0.5, color="0.5", lw=0.8, ls="--")
        ax[k].grid(alpha=0.3)
        ax[k].legend(fontsize=7)
    (out / "heapMesh.csv").write_text("\n".join(lines) + "\n")
    fig.tight_layout()
    fig.savefig(out / "heapMesh.png", dpi=110)
    plt.close(fig)


def plot_tumbler(res: dict, out: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    lines = ["closure,time,r0.05,r0.15,r0.25,r0.35,r0.45,r0.55,r0.65,r0.75,r0.85,r0.95,index"]
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    r = np.arange(0.05, 1.0, 0.1)
    for name, v in res.items():
        idx = {round(t, 3): s for t, _, s in v["index"]}
        for row in v["radial"]:
            lines.append(f"{name},{row[0]:.4f}," + ",".join(f"{x:.5f}" for x in row[1:])
                         + f",{idx.get(round(row[0], 3), float('nan')):.5f}")
        ax[0].plot(r, v["rings"], "o-", label=f"{name} (index {v['finalIndex']:.3f})")
        ax[1].plot([t for t, _, _ in v["index"]], [s for _, _, s in v["index"]], "o-", label=name)
    (out / "tumbler.csv").write_text("\n".join(lines) + "\n")
    ax[0].set_xlabel("r / R [-]"); ax[0].set_ylabel("fines fraction of the solids [-]")
    ax[0].set_title("mu(I) tumbler after 5 turns: rings", fontsize=10)
    ax[1].set_xlabel("time [s]"); ax[1].set_ylabel("segregation index std(c)/mean(c) [-]")
    ax[1].set_title("index per half turn", fontsize=10)
    for a in ax:
        a.grid(alpha=0.3); a.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "tumbler.png", dpi=110)


def plot_exact(curves: dict, out: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(2, 3, figsize=(15, 8.4))
    a = ax[0, 0]
    for pe in (10, 30):
        z, c, ex = curves[f"col{pe}"]
        a.plot(ex, z, "k-", lw=1)
        a.plot(c, z, "o", ms=2.5, label=f"Pe {pe}, 100 cells")
    a.set_xlabel("fines share c [-]"); a.set_ylabel("z / H [-]")
    a.set_title("grayThornton column: logistic (black) vs solver", fontsize=10)
    a.legend(fontsize=8)
    a = ax[0, 1]
    z, c, ex = curves["shearCol"]
    a.plot(ex, z, "k-", lw=1, label="exact (closed form)")
    a.plot(c, z, "o", ms=2.5, label="solver, 80 cells")
    a.set_xlabel("coarse share [-]"); a.set_ylabel("z / H [-]")
    a.set_title("shearRate closures, sheared column", fontsize=10)
    a.legend(fontsize=8)
    a = ax[0, 2]
    x, z, c = curves["shocks"]
    p = C.SHOCKS
    xs, zs = np.unique(np.round(x, 12)), np.unique(np.round(z, 12))
    grid = np.full((len(zs), len(xs)), np.nan)
    ix = np.searchsorted(xs, np.round(x, 12)); iz = np.searchsorted(zs, np.round(z, 12))
    grid[iz, ix] = c
    a.imshow(grid, origin="lower", aspect="auto", cmap="viridis",
             extent=(0, p["L"], 0, p["h"]))
    X = np.linspace(0, 1 / p["Sr"], 50)
    a.plot(X * p["L"], p["Sr"] * p["c0"] * X * p["h"], "w--", lw=1)
    a.plot(X * p["L"], p["h"] * (1 - p["Sr"] * (1 - p["c0"]) * X), "w--", lw=1)
    a.set_xlabel("x [m]"); a.set_ylabel("z [m]")
    a.set_title("plug-flow shocks: fines share, exact (dashed)", fontsize=10)
    a = ax[1, 0]
    for cl, st in (("shearRate", "-"), ("grayThornton", "-"), ("paper", "-")):
        for dU, mk in ((0.0, "o"), (C.GALILEAN["dU"], "x")):
            z, c = curves[f"gal_{cl}_{dU:g}"]
            a.plot(c, z, mk, ms=3, label=f"{cl}, dU {dU:g} m/s")
    a.set_xlabel("fines share [-]"); a.set_ylabel("z [m]")
    a.set_title("Galilean invariance: shear plus a uniform velocity", fontsize=10)
    a.legend(fontsize=7)
    for a, name in ((ax[1, 1], "tridisperse"), (ax[1, 2], "fiveSizes")):
        z, sh = curves[name]
        for k, v in sh.items():
            a.plot(v, z, label=k)
        a.set_xlabel("share of the solids [-]"); a.set_ylabel("z [m]")
        a.set_title(f"{name}: steady layers in a uniform shear", fontsize=10)
        a.legend(fontsize=8)
    for a in ax.flat:
        a.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out / "exact.png", dpi=100)


def plot_hopper(res: dict, out: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    lines = ["closure,series,dischargedFraction,finesMassFraction"]
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    for name, r in res.items():
        ax[0].plot(r["x"], r["y"], "o-", ms=3, label=name)
        for xx, yy in zip(r["x"], r["y"]):
            lines.append(f"{name},outflow,{xx:.4f},{yy:.6f}")
        for ring, cv, ls in zip(("central", "intermediate", "wall"), r["rings"], ("-", "--", ":")):
            ax[1].plot(r["ringX"], cv, ls, label=f"{name} {ring}" if ring == "central" or
                       name == "paper" else None, color=ax[0].lines[-1].get_color())
            for xx, yy in zip(r["ringX"], cv):
                lines.append(f"{name},{ring},{xx:.4f},{yy:.6f}")
    (out / "hopper.csv").write_text("\n".join(lines) + "\n")
    ax[0].set_title("short hopper, mu(I): outflow per closure", fontsize=10)
    ax[1].set_title("rings (central -, intermediate --, wall :)", fontsize=10)
    for a in ax:
        a.set_xlabel("fraction of the initial inventory discharged [-]")
        a.set_ylabel("fines mass fraction [-]")
        a.grid(alpha=0.3)
        a.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "hopper.png", dpi=110)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out", type=Path)
    ap.add_argument("--work", type=Path, default=None)
    ap.add_argument("--only", nargs="*", default=["exact", "hopper", "tumbler", "heap"],
                    choices=["exact", "hopper", "tumbler", "heap"])
    ap.add_argument("--hopper-cell", type=float, default=0.0025)
    ap.add_argument("--heap-report-only", action="store_true",
                    help="report the heap's cases of an earlier run again "
                         "(gsf heapreport) instead of rerunning them")
    ap.add_argument("--heap-runs", nargs="*", default=None,
                    choices=list(HEAP_RUNS) + list(HEAP_MESH_RUNS),
                    help="only these heap runs, merged into the summary's heap "
                         "entries (heap.csv and heap.png are left alone; "
                         "heapMesh.csv and heapMesh.png are redrawn): e.g. "
                         "the mesh check q24_n160")
    a = ap.parse_args(argv)
    a.out.mkdir(parents=True, exist_ok=True)
    work = a.work or a.out / "cases"
    work.mkdir(parents=True, exist_ok=True)
    path = a.out / "summary.json"
    # the parts' entries, merged into summary.json when they are done: the
    # file is read then, not at the start (a study that wrote into it
    # meanwhile, e.g. gsf tumblerscaling, keeps its entries)
    new: dict = {}
    heap_entries = None
    if "exact" in a.only:
        exact, curves = exact_cases(work)
        new.update(exact)
        plot_exact(curves, a.out)
    if "hopper" in a.only:
        res = hopper(work, a.hopper_cell)
        plot_hopper(res, a.out)
        new["hopper"] = {k: {"wallTimeS": v["wall"], "steps": v["steps"],
                             "outflowSpread": v["spread"]} for k, v in res.items()}
    if "tumbler" in a.only:
        res = tumbler(work)
        plot_tumbler(res, a.out)
        new["tumbler"] = {k: {"wallTimeS": v["wall"], "finalIndex": v["finalIndex"],
                              "rings": v["rings"], "surfaceAngleDeg": v["angles"],
                              "massChange": v["massChange"]} for k, v in res.items()}
    if "heap" in a.only:
        res = heap(work, a.heap_report_only, a.heap_runs)
        heap_entries = {k: dict(v["summary"], wallTimeS=v["wall"]) for k, v in res.items()}
        if not a.heap_runs:
            plot_heap(res, a.out)
    summary = json.loads(path.read_text()) if path.exists() and len(a.only) < 4 else {}
    summary.update(new)
    if heap_entries is not None:
        if a.heap_runs:
            summary.setdefault("heap", {}).update(heap_entries)
        else:
            summary["heap"] = heap_entries
        plot_heap_mesh(summary["heap"], a.out)
    path.write_text(json.dumps(summary, indent=1) + "\n")
    keys = ("galileanMaxChange", "galileanMaxChangePaper", "columnL2", "shockErrorCells",
            "tridisperseMassError", "fluxSumMax")
    print(json.dumps({k: summary.get(k) for k in keys}, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
