"""The benchmark's report (bench/results.md) and plots."""
from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np

from gsf.bench.cases import DT
from gsf.case.foamcase import PROJECT

def fit_power(x, y) -> tuple[float, float]:
    """Least-squares y = a x^b in log-log: (a, b)."""
    b, loga = np.polyfit(np.log(x), np.log(y), 1)
    return float(np.exp(loga)), float(b)


def plots(out: Path, w: dict, sc: dict) -> list[str]:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = []
    ser = sc["serial"]
    cells = np.array([s["cells"] for s in ser], float)
    cost = np.array([s["per_step"] for s in ser])
    mem = np.array([s["peak_mb"] for s in ser])
    a, b = fit_power(cells, cost)
    fig, ax = plt.subplots(1, 3, figsize=(13, 4))
    ax[0].loglog(cells, cost, "o-", label="measured, serial")
    xx = np.geomspace(cells.min(), cells.max(), 50)
    ax[0].loglog(xx, a * xx ** b, "--", label=f"fit: cells^{b:.2f}")
    ax[0].loglog(xx, cost[0] * (xx / cells[0]) ** 1.1, ":", label="target: cells^1.1")
    for p in sc["parallel"]:
        if p["ranks"] > 1:
            ax[0].loglog([p["cells"]], [p["per_step"]], "s", label=f"{p['ranks']} ranks")
    ax[0].set_xlabel("cells")
    ax[0].set_ylabel("wall time per step [s]")
    ax[0].legend()
    ax[1].semilogx(cells, 1e6 * cost / cells, "o-")
    ax[1].set_xlabel("cells")
    ax[1].set_ylabel("wall time per cell per step [us]")
    ax[1].set_ylim(bottom=0)
    ax[2].plot(cells / 1e3, mem, "o-")
    ax[2].set_xlabel("cells [thousands]")
    ax[2].set_ylabel("peak memory [MB]")
    fig.suptitle("3D hopper (snappyHexMesh), 2 species, every mechanism")
    fig.tight_layout()
    fig.savefig(out / "scaling.png", dpi=110)
    plt.close(fig)
    names.append("scaling.png")
    with open(out / "scaling.csv", "w") as fh:
        fh.write("ranks,cells,perStepS,peakMB\n")
        for s in ser:
            fh.write(f"1,{s['cells']},{s['per_step']:.6g},{s['peak_mb']:.6g}\n")
        for p in sc["parallel"]:
            fh.write(f"{p['ranks']},{p['cells']},{p['per_step']:.6g},\n")

    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    sp = sorted((int(k), v) for k, v in w["species"].items())
    ax[0].plot([n for n, _ in sp], [v / w["species"][2] for _, v in sp], "o-", label="measured")
    ax[0].plot([1, 5], [1 - 0.1, 1 + 0.3], ":", label="target: +10 % per species")
    ax[0].set_xlabel("species")
    ax[0].set_ylabel("cost per step / cost with 2 species")
    ax[0].legend()
    labels = ["granular", "granular\nglibc heap", "granular\nno grad(U) cache",
              "interFoam", "interFoam\nheap policy"]
    vals = [w["granular"], w["granularNoHeap"], w["granularNoCache"], w["inter"], w["interHeap"]]
    ax[1].bar(range(len(vals)), [1e3 * v for v in vals])
    ax[1].set_xticks(range(len(vals)))
    ax[1].set_xticklabels(labels, fontsize=8)
    ax[1].set_ylabel(f"{_measure(w)} per step [ms]")
    ax[1].set_title(f"hopper wedge, {w['cells']} cells")
    fig.tight_layout()
    fig.savefig(out / "perstep.png", dpi=110)
    plt.close(fig)
    names.append("perstep.png")
    with open(out / "perstep.csv", "w") as fh:
        fh.write("configuration,perStepS\n")
        for lab, v in zip(labels, vals):
            fh.write(f"{lab.replace(chr(10), ' ')},{v:.6g}\n")
        for n, v in sp:
            fh.write(f"granular {n} species,{v:.6g}\n")
    return names


def _measure(w: dict) -> str:
    return "CPU time (user + system)" if w.get("measure") == "cpu" else "wall time"


def _iters(s: dict) -> str:
    its = s.get("iterations")
    return " / ".join(f"{its[k]:.1f}" for k in ("p_rgh", "U", "f")) if its else ""


def report(out: Path, w: dict, sc: dict | None) -> str:
    g, i = w["granular"], w["inter"]
    sp = w["species"]
    lines = [
        "# Benchmark results (bench/run, one run)",
        "",
        "## 1. Cost per step against interFoam (hopper wedge)",
        "",
        f"Hopper wedge, {w['cells']} cells ({w['cell'] * 1e3:g} mm), fixed step {DT:g} s, "
        f"serial. Cost per step = ({_measure(w)} of {w['steps']} steps - the same of "
        f"{w['steps'] // 4} steps) / {w['steps'] - w['steps'] // 4}, best of {w['repeats']}, "
        f"the configurations interleaved.",
        "",
        "| solver | per step [ms] | ratio to interFoam (glibc heap) | ratio to interFoam (same heap policy) | peak memory [MB] |",
        "|---|---|---|---|---|",
        f"| granularSegregationFoam (2 species, all mechanisms) | {1e3 * g:.3f} | {g / i:.2f} | "
        f"{g / w['interHeap']:.2f} | {w['granularMB']:.0f} |",
        f"| granularSegregationFoam, retainFreedMemory no | {1e3 * w['granularNoHeap']:.3f} | "
        f"{w['granularNoHeap'] / i:.2f} | {w['granularNoHeap'] / w['interHeap']:.2f} | "
        f"{w['granularNoHeapMB']:.0f} |",
        f"| granularSegregationFoam, no cache of grad(U) | {1e3 * w['granularNoCache']:.3f} | "
        f"{w['granularNoCache'] / i:.2f} | {w['granularNoCache'] / w['interHeap']:.2f} | |",
        f"| interFoam (built with -D__restrict__=), glibc heap | {1e3 * i:.3f} | 1 | "
        f"{i / w['interHeap']:.2f} | {w['interMB']:.0f} |",
        f"| interFoam, GLIBC_TUNABLES = the heap policy | {1e3 * w['interHeap']:.3f} | "
        f"{w['interHeap'] / i:.2f} | 1 | {w['interHeapMB']:.0f} |",
        "",
        "Effect of the switchable optimisations, this run: retaining freed memory "
        f"{w['granularNoHeap'] / g:.2f}x faster; caching grad(U) {w['granularNoCache'] / g:.2f}x.",
        "",
        "## 2a. Species count (hopper wedge)",
        "",
        "| species | per step [ms] | relative to 2 species | added per species (from 1) |",
        "|---|---|---|---|",
    ] + [f"| {n} | {1e3 * v:.3f} | {v / sp[2]:.3f} | "
         f"{'' if n == 1 else f'{((v / sp[1]) ** (1 / (n - 1)) - 1) * 100:.1f} %'} |"
         for n, v in sorted(sp.items())]
    a, b = fit_power(list(sp.keys()), list(sp.values())) if len(sp) > 1 else (0, 0)
    slope = np.polyfit(sorted(sp), [sp[n] for n in sorted(sp)], 1)[0]
    lines += ["", f"Linear fit: each species adds {1e3 * slope:.3f} ms per step = "
              f"{slope / sp[2] * 100:.1f} % of the 2-species cost "
              f"({slope / sp[1] * 100:.1f} % of the 1-species cost); power fit exponent "
              f"{b:.2f}.", ""]
    lines += ["## 4. Profile and optimisations", "",
              "The callgrind hot spots of this case are in [profile.md](profile.md) "
              "(`bench/profile`); what was optimised, with the effect of each change "
              "measured before and after, is in [optimisations.md](optimisations.md). "
              "The two switchable ones are measured again in the table of section 1.", ""]
    if sc:
        ser = sc["serial"]
        cells = np.array([s["cells"] for s in ser], float)
        cost = np.array([s["per_step"] for s in ser])
        mem = np.array([s["peak_mb"] for s in ser])
        _, be = fit_power(cells, cost)
        mslope, mint = np.polyfit(cells, mem, 1)
        lines += [
            "## 2b. Cells (3D hopper, snappyHexMesh)",
            "",
            f"tutorials/hopper3D meshed at each cell size; every size starts from the 5 mm "
            f"run's flow at t = 0.5 s (mapFields) and takes fixed steps of "
            f"{sc['dtRef']:.3g} s x cell/5 mm (the same Courant number). Serial.",
            "",
            "| cell [mm] | cells | steps (short, long) | per step [s] | per cell per step [us] | "
            "peak memory [MB] | memory per cell [kB] | iterations per step: p_rgh / U / f |",
            "|---|---|---|---|---|---|---|---|",
        ] + [f"| {s['cell'] * 1e3:g} | {s['cells']} | {s['steps'][0]}, {s['steps'][1]} | "
             f"{s['per_step']:.4g} | {1e6 * s['per_step'] / s['cells']:.2f} | "
             f"{s['peak_mb']:.0f} | {1024 * s['peak_mb'] / s['cells']:.2f} | "
             f"{_iters(s)} |" for s in ser] + [
            "",
            f"Fitted exponent: cost per step ~ cells^{be:.3f} (target <= 1.1). "
            f"Memory: {mint:.0f} MB + {mslope * 1024 * 1024:.0f} bytes per cell (linear fit).",
            "",
        ]
        solv = _solvers_exponent()
        if solv is not None:
            lines += [f"The linear-solver study (`gsf benchsolvers`, [solvers.md](solvers.md)) "
                      f"measured the tutorial's current setting at cells^{solv[0]:.3f}; "
                      f"summary.json's cellsExponent is that one.", ""]
        par = sc["parallel"]
        if len(par) == 2:
            s1, s2 = par
            lines += [
                "## 3. Parallel",
                "",
                f"{s1['cells']} cells ({s1['cell'] * 1e3:g} mm), hierarchical decomposition "
                f"(2 1 1): 1 rank {s1['per_step']:.4g} s per step, 2 ranks "
                f"{s2['per_step']:.4g} s; speed-up {s1['per_step'] / s2['per_step']:.2f} "
                f"(target >= 1.8). Peak memory {s1['peak_mb']:.0f} MB serial, "
                f"{s2['peak_mb']:.0f} MB over both ranks.",
                "",
            ]
        o = sc["outlet"]
        lines += [
            f"Whole 3D discharge at {o['cell'] * 1e3:g} mm, serial against 2 ranks (the "
            f"tutorial's tolerances, adjustable step): outlet fines fraction in 20 bins "
            f"max |diff| {o['segregationMaxDiff']:.2g}, RMS {o['segregationRmsDiff']:.2g}; "
            f"discharged fraction max |diff| {o['dischargedMaxDiff']:.2g}; mass balance "
            f"{o['balance1']:.1g} / {o['balance2']:.1g}; wall {o['wall1']:.0f} s serial, "
            f"{o['wall2']:.0f} s on 2 ranks (meshing included).",
            "",
        ]
    return "\n".join(lines)


# -- the machine-readable summary (issue 16) ---------------------------------

#: where the summary's values that bench/run does not measure come from
FROZEN_CSV = PROJECT / "validation" / "bulkFlow" / "frozenSpeedup.csv"
WEDGEMESH_JSON = PROJECT / "validation" / "hopper3D" / "wedgeMesh" / "wedgeMesh.json"
STABILITY_CSV = PROJECT / "validation" / "stability" / "stability.csv"
SOLVERS_JSON = PROJECT / "bench" / "solvers.json"


def _frozen_speedup() -> tuple[float | None, str]:
    """The speed-up of the frozen flow over solving it on the scene of
    validation/bulkFlow (gsf frozenspeedup): per setting the fastest frozen
    run whose answer is within the stated tolerance (frozenAnswer.json),
    the smallest of these over the settings; without frozenAnswer.json, or
    when a setting has none within it, the frozen run at the solved run's
    step (frozenSpeedup.csv)."""
    if not FROZEN_CSV.is_file():
        return None, "validation/bulkFlow/frozenSpeedup.csv missing"
    rows = list(csv.DictReader(open(FROZEN_CSV)))
    at_dt = {r["setting"]: float(r["speedup"]) for r in rows}
    answer = FROZEN_CSV.with_name("frozenAnswer.json")
    best = {}
    if answer.is_file():
        for name, a in json.loads(answer.read_text())["settings"].items():
            if "best" in a:
                best[name] = a["best"]
    if best and set(best) == set(at_dt):
        v = min(b["speedup"] for b in best.values())
        return v, ("validation/bulkFlow/frozenAnswer.json (gsf frozenspeedup), the smallest "
                   "over its settings of the fastest frozen run within the tolerance (a tenth "
                   "of the solved run's mesh error added to the frozen run's difference at the "
                   "solved step): " + ", ".join(
                       f"{n} {b['speedup']:.2f} ({b['variant']})" for n, b in best.items()))
    v = min(at_dt.values())
    return v, ("validation/bulkFlow/frozenSpeedup.csv (gsf frozenspeedup), at the solved "
               "run's step, the smallest over its settings: "
               + ", ".join(f"{n} {x:.2f}" for n, x in at_dt.items()))


def _wedge_steps() -> tuple[float | None, str]:
    """The tutorial's blockMesh wedge over the 3D mesh at 2.5 mm (gsf
    wedgemesh), with the answer's change against the setting before."""
    if not WEDGEMESH_JSON.is_file():
        return None, "validation/hopper3D/wedgeMesh/wedgeMesh.json missing"
    d = json.loads(WEDGEMESH_JSON.read_text())
    w, before = d["blockMesh"], d.get("blockMesh3")
    v = w["steps"] / d["3D"]["steps"]
    src = (f"validation/hopper3D/wedgeMesh/wedgeMesh.json (gsf wedgemesh): the short hopper "
           f"at 2.5 mm, {w['steps']} steps of the tutorial's blockMesh wedge against "
           f"{d['3D']['steps']} in 3D")
    if before:
        c = d["curves"]
        src += (f"; with three PISO correctors, the setting before, {before['steps']} "
                f"steps; outflow curve {c['blockMesh_vs_blockMesh3']['rms']:.2g} RMS from that "
                f"run's and {c['blockMesh_vs_blockMesh3SmallStep']['rms']:.2g} from three "
                f"correctors' at a stable small step")
    return v, src


def _species_co() -> tuple[float | None, str]:
    """The largest species Courant number per step at which every stability
    scene, mesh and scheme stays bounded and conservative without
    sub-cycling: the explicit transport at Co <= maxSubCycleCo 1 and in the
    '2, no sub-cycling' column, the semi-implicit transport (MULESCorr) in
    its columns."""
    if not STABILITY_CSV.is_file():
        return None, "validation/stability/stability.csv missing"
    rows = list(csv.DictReader(open(STABILITY_CSV)))
    best, how = None, ""
    for co in sorted({r["courant"] for r in rows}):
        semi = "semi-implicit" in co
        unsub = semi or "no sub-cycling" in co or float(co.split(",")[0]) <= 1
        if not unsub:
            continue
        rs = [r for r in rows if r["courant"] == co]
        ok = all(r["finished"] == "True" and r["bounded"] == "True"
                 and r["conserved"] == "True" for r in rs)
        c = float(co.split(",")[0])
        if ok and (best is None or c > best):
            best, how = c, "semi-implicit (MULESCorr yes)" if semi else "explicit"
    top = max(float(co.split(",")[0]) for co in {r["courant"] for r in rows})
    return best, ("validation/stability/stability.csv (gsf stability): every scene, mesh and "
                  f"scheme bounded and conservative without sub-cycling, {how} transport"
                  + (" (the largest Courant number the map runs)" if best == top else "") + "; "
                  "the explicit default is bounded up to Co 1 and sub-cycles above "
                  "(maxSubCycleCo 1)")


def _solvers_exponent() -> tuple[float, str] | None:
    """cellsExponent from bench/solvers.json (gsf benchsolvers), the rows
    of the tutorial's p_rgh / U setting, when it has at least four sizes:
    the scaling part of bench/run (scaling.json) is older than the
    tutorial's solver settings when it was reused."""
    from gsf.bench.solvers import TUTORIAL_DEFAULT, fit_exponent, label
    path = SOLVERS_JSON
    if not path.exists():
        return None
    rows = [r for r in json.loads(path.read_text())["rows"]
            if label(r) == TUTORIAL_DEFAULT]
    if len(rows) < 4:
        return None
    cells = sorted(r["cells"] for r in rows)
    return fit_exponent(rows, TUTORIAL_DEFAULT), (
        f"bench/solvers.json (gsf benchsolvers): cost per step against cells, "
        f"{cells[0]}-{cells[-1]} cells, 3D hopper, the tutorial's setting "
        f"({TUTORIAL_DEFAULT}); scaling.json's rows are plain GAMG on snappyHexMesh's "
        f"cell order")


def summary(w: dict, sc: dict | None, reused: dict[str, bool]) -> dict:
    """bench/summary.json: the keys issue 16 names, each with its source."""
    sp = w["species"]
    slope = np.polyfit(sorted(sp), [sp[n] for n in sorted(sp)], 1)[0]
    out: dict = {}
    src: dict = {}
    wedge_src = "bench/wedge.json" + (" (reused from an earlier run)" if reused["wedge"]
                                      else " (this run)")
    out["perStepRatioToInterFoam"] = w["granular"] / w["interHeap"]
    src["perStepRatioToInterFoam"] = (wedge_src + ": granularSegregationFoam (2 species, every "
                                      "mechanism, its default heap policy) over interFoam with "
                                      "the same heap policy (GLIBC_TUNABLES), CPU per step")
    out["addedPerSpecies"] = float(slope / sp[2])
    src["addedPerSpecies"] = wedge_src + ": linear fit over 1-5 species, per 2-species cost"
    if sc:
        ser = sc["serial"]
        _, be = fit_power([s["cells"] for s in ser], [s["per_step"] for s in ser])
        out["cellsExponent"] = be
        scale_src = "bench/scaling.json" + (" (reused from an earlier run)"
                                            if reused["scaling"] else " (this run)")
        src["cellsExponent"] = (scale_src + f": cost per step against cells, "
                                f"{ser[0]['cells']}-{ser[-1]['cells']} cells, 3D hopper")
        par = sc["parallel"]
        if len(par) == 2:
            out["parallelSpeedup2"] = par[0]["per_step"] / par[1]["per_step"]
            src["parallelSpeedup2"] = scale_src + f": {par[0]['cells']} cells, 1 against 2 ranks"
    solv = _solvers_exponent()
    if solv is not None:
        out["cellsExponent"], src["cellsExponent"] = solv
    for key, fn in (("frozenSpeedup", _frozen_speedup), ("wedgeStepsOver3D", _wedge_steps),
                    ("speciesCoStable", _species_co)):
        out[key], src[key] = fn()
    out["sources"] = src
    return out
