"""Performance benchmark (bench/run): cost per time step of
granularSegregationFoam against interFoam (built from source with the
project's flags by bench/build-interFoam) on the same hopper wedge mesh,
with the same fixed time step, number of steps and pressure-velocity
settings; the cost of each extra species; peak memory per cell.

granularSegregationFoam runs the shortHopper6040 tutorial's case (two
species, every mechanism on); interFoam runs the same hopper filled with
one liquid of the bulk density and viscosity (alpha = 1 where the solids
are), free surface against air, laminar.  All run serially, the
configurations interleaved within each repeat; the cost per step is the
difference of the CPU time (user + system) of a long and a short run (so
start-up cancels), best of the repeats; the ratios are what to read.

Usage: /usr/bin/python3 -m gsf.bench OUTDIR [--cell 0.0025] [--steps 2000]
       [--repeats 3]
"""
from __future__ import annotations

import argparse
import json
import re
import shutil
import subprocess
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np

from gsf.foamcase import PROJECT, Case, copy_inputs, foam_env

DT = 1e-4
HEADER = """FoamFile
{{
    version 2.0; format ascii; class {cls}; location "{loc}"; object {obj};
}}
"""


def _fixed_steps(case: Case, steps: int) -> None:
    cd = case.root / "system" / "controlDict"
    text = cd.read_text()
    for key, val in (("endTime", f"{steps * DT:.10g}"), ("deltaT", f"{DT:g}"),
                     ("adjustTimeStep", "no"), ("writeInterval", "1e9"),
                     ("writeControl", "runTime")):
        text = re.sub(rf"\n{key}\s+[^;]*;", f"\n{key} {val};", text)
    text = re.sub(r"\nfunctions\s*\{.*", "\n", text, flags=re.S)
    cd.write_text(text)


def granular_case(root: Path, cell: float, steps: int, species: int = 2,
                  heap: bool = True, cache: bool = True) -> Case:
    """The shortHopper6040 case at a cell size, fixed steps; species != 2
    changes the species (_split_species).  heap False: glibc's allocator
    defaults (retainFreedMemory no); cache False: no cached grad(U) (the
    state before those optimisations)."""
    case = copy_inputs(PROJECT / "tutorials" / "shortHopper6040", root)
    subprocess.run(["/usr/bin/python3", "-m", "gsf.hopper", str(root),
                    "--cylinder-height", "0.079", "--cell-size", f"{cell}"],
                   check=True, env=foam_env(), capture_output=True)
    case.run("blockMesh")
    shutil.copytree(root / "0.orig", root / "0")
    if species != 2:
        _split_species(case, species)
    case.run("setFields")
    _fixed_steps(case, steps)
    if not heap:
        cd = case.root / "system" / "controlDict"
        cd.write_text(cd.read_text().replace("\nstartFrom", "\nretainFreedMemory no;\nstartFrom", 1))
    if not cache:
        fvs = case.root / "system" / "fvSolution"
        fvs.write_text(re.sub(r"\ncache\s*\{[^}]*\}", "\n", fvs.read_text()))
    return case


def _one_species(case: Case) -> None:
    """A monodisperse bed: the coarse species alone at the mixture's total
    solids fraction (shear-induced drift and diffusion still computed;
    percolation has no partner)."""
    gp = case.root / "constant" / "granularProperties"
    text = gp.read_text()
    text = text.replace("species         (fines coarse);", "species         (coarse);")
    text = text.replace("fines           { d 0.5e-3; rho 2100; }", "")
    for key in ("fines 6.5e-8;", "fines 2.1e-7;", "fines 1e-10;"):
        text = text.replace(key, "")
    gp.write_text(text)
    (case.root / "0" / "f.fines").unlink()
    sf = case.root / "system" / "setFieldsDict"
    t = sf.read_text()
    t = re.sub(r"volScalarFieldValue f\.fines\s+\S+\n", "", t)
    t = re.sub(r"volScalarFieldValue f\.coarse 0\.1808", "volScalarFieldValue f.coarse 0.452", t)
    sf.write_text(t)


def _split_species(case: Case, n: int) -> None:
    """n species: the fines split into n - 1 equal sizes between 0.5 and
    0.9 mm, each with the fines' coefficients (the coarse stays); n = 1:
    the coarse alone (_one_species)."""
    if n == 1:
        _one_species(case)
        return
    gp = case.root / "constant" / "granularProperties"
    text = gp.read_text()
    names = ["fines"] + [f"s{k}" for k in range(1, n - 1)]
    diam = np.linspace(0.5e-3, 0.9e-3, n - 1)
    text = text.replace("species         (fines coarse);",
                        f"species         ({' '.join(names)} coarse);")
    text = text.replace("fines           { d 0.5e-3; rho 2100; }",
                        "\n".join(f"{s} {{ d {d:.6g}; rho 2100; }}" for s, d in zip(names, diam)))
    for key in ("fines 6.5e-8;", "fines 2.1e-7;", "fines 1e-10;"):
        val = key.split()[1]
        text = text.replace(key, " ".join(f"{s} {val}" for s in names))
    gp.write_text(text)
    src = (case.root / "0" / "f.fines").read_text()
    for s in names[1:]:
        (case.root / "0" / f"f.{s}").write_text(src.replace("f.fines", f"f.{s}"))
    sf = case.root / "system" / "setFieldsDict"
    t = sf.read_text()
    frac = 0.2712 / (n - 1)
    t = re.sub(r"volScalarFieldValue f\.fines\s+0\.2712",
               " ".join(f"volScalarFieldValue f.{s} {frac:.6g}" for s in names), t)
    t = t.replace("volScalarFieldValue f.fines 0",
                  " ".join(f"volScalarFieldValue f.{s} 0" for s in names))
    sf.write_text(t)


def inter_case(root: Path, granular: Case, steps: int) -> Case:
    """interFoam on the granular case's mesh: alpha.water = solids region,
    rho 950, nu = 16/950 (the calibrated pseudo-viscosity), air 1.2."""
    if root.exists():
        shutil.rmtree(root)
    shutil.copytree(granular.root / "constant" / "polyMesh", root / "constant" / "polyMesh")
    case = Case(root)
    sysd = granular.root / "system"
    (root / "system").mkdir(parents=True)
    shutil.copy(sysd / "controlDict", root / "system" / "controlDict")
    cd = root / "system" / "controlDict"
    cd.write_text(re.sub(r"\napplication\s+[^;]*;", "\napplication interFoam;\nmaxAlphaCo 0.5;",
                         cd.read_text()).replace('libs            ("libgranularSegregation.so");', ""))
    shutil.copy(granular.root / "constant" / "g", root / "constant" / "g")
    case.write("constant/transportProperties", """phases (water air);
water { transportModel Newtonian; nu 0.016842; rho 950; }
air   { transportModel Newtonian; nu 1.5e-05; rho 1.2; }
sigma 0;
""")
    case.write("constant/turbulenceProperties", "simulationType laminar;\n")
    case.write("system/fvSchemes", """ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes
{
    default none;
    div(rhoPhi,U)   Gauss linearUpwind grad(U);
    div(phi,alpha)  Gauss vanLeer;
    div(phirb,alpha) Gauss linear;
    div(((rho*nuEff)*dev2(T(grad(U))))) Gauss linear;
}
laplacianSchemes { default Gauss linear uncorrected; }
interpolationSchemes { default linear; }
snGradSchemes { default uncorrected; }
""")
    gsol = (sysd / "fvSolution").read_text()
    p = re.search(r"\n    p_rgh\n    \{.*?\n    \}", gsol, re.S).group(0)
    u = re.search(r'\n    "?U[^\n]*\n    \{.*?\n    \}', gsol, re.S).group(0)
    pimple = re.search(r"\nPIMPLE\n\{.*?\n\}", gsol, re.S).group(0)
    pimple = re.sub(r"\n\s*frozenFlow[^;]*;", "", pimple)
    case.write("system/fvSolution", f"""solvers
{{
    "alpha.water.*"
    {{
        nAlphaCorr 1; nAlphaSubCycles 1; cAlpha 1; MULESCorr no;
        nLimiterIter 3; solver smoothSolver; smoother symGaussSeidel;
        tolerance 1e-8; relTol 0;
    }}{p}
    p_rghFinal {{ $p_rgh; relTol 0; }}
    "pcorr.*" {{ $p_rgh; relTol 0; }}{u}
}}
{pimple}
""")
    bnd = (granular.root / "0" / "U").read_text()
    ufield = re.sub(r"coulombWallFriction[^}]*", "noSlip;\n    ", bnd)
    (root / "0").mkdir()
    (root / "0" / "U").write_text(ufield)
    shutil.copy(granular.root / "0" / "p_rgh", root / "0" / "p_rgh")
    alpha = (granular.root / "0" / "f.fines").read_text().replace("f.fines", "alpha.water")
    fines = granular.read_field("f.fines", "0")
    vals = "\n".join("1" if v > 0 else "0" for v in fines)
    alpha = re.sub(r"internalField[^;]*;", f"internalField nonuniform List<scalar>\n{len(fines)}\n(\n{vals}\n);",
                   alpha, flags=re.S)
    (root / "0" / "alpha.water").write_text(alpha)
    return case


HEAP_TUNABLES = "glibc.malloc.mmap_max=0:glibc.malloc.trim_threshold=2147483647"


def timed(case: Case, app: str, tunables: str = "") -> tuple[float, float]:
    """CPU time [s, user + system] and peak resident memory [MB] of one
    run; tunables: GLIBC_TUNABLES for the run (HEAP_TUNABLES gives
    interFoam the heap policy granularSegregationFoam sets itself).  CPU
    time rather than wall time: on a shared virtual machine the wall time
    of the same run varied by up to 40 % between runs."""
    env = dict(foam_env())
    if tunables:
        env["GLIBC_TUNABLES"] = tunables
    proc = subprocess.run(["/usr/bin/time", "-v", app, "-case", str(case.root)],
                          env=env, capture_output=True, text=True)
    (case.root / f"log.{app}").write_text(proc.stdout + proc.stderr)
    if proc.returncode != 0:
        raise RuntimeError(f"{app} failed in {case.root}:\n{proc.stderr[-2000:]}")
    cpu = sum(float(re.search(rf"{k} time \(seconds\): ([\d.]+)", proc.stderr).group(1))
              for k in ("User", "System"))
    rss = float(re.search(r"Maximum resident set size \(kbytes\): (\d+)", proc.stderr).group(1))
    return cpu, rss / 1024


@dataclass
class Config:
    """One measured configuration: case factory (steps -> Case), solver,
    GLIBC_TUNABLES."""
    make: Callable[[int], Case]
    app: str = "granularSegregationFoam"
    tunables: str = ""


def per_step(configs: dict[str, Config], steps: int,
             repeats: int) -> dict[str, tuple[float, float, int]]:
    """Cost per step [s] of each configuration from two runs of the same
    case with steps/4 and steps steps (start-up and I/O cancel), best of
    the repeats, the configurations interleaved within each repeat (slow
    phases of the machine hit all of them); peak memory [MB] and cells of
    the longer run."""
    n_short = max(1, steps // 4)
    cases = {k: (c.make(n_short), c.make(steps)) for k, c in configs.items()}
    best = {k: float("inf") for k in configs}
    mem = {k: 0.0 for k in configs}
    for _ in range(repeats):
        for k, c in configs.items():
            short, long_ = cases[k]
            t1, _m = timed(short, c.app, c.tunables)
            t2, m2 = timed(long_, c.app, c.tunables)
            best[k] = min(best[k], (t2 - t1) / (steps - n_short))
            mem[k] = max(mem[k], m2)
    return {k: (best[k], mem[k], cases[k][1].n_cells()) for k in configs}


def wedge(out: Path, cell: float, steps: int, repeats: int) -> dict:
    """Part 1 (against interFoam, with and without the optimisations that
    have switches) and the species count on the hopper wedge."""
    work = out / "cases"
    work.mkdir(parents=True, exist_ok=True)

    def gran(n_species: int, heap: bool = True, cache: bool = True):
        tag = f"{n_species}{'' if heap else 'h'}{'' if cache else 'c'}"
        return lambda n: granular_case(work / f"granular{tag}_{n}", cell, n, n_species,
                                       heap, cache)

    def inter(n: int) -> Case:
        g = granular_case(work / f"granularForInter_{n}", cell, n)
        return inter_case(work / f"interFoam_{n}", g, n)

    configs = {
        "granular": Config(gran(2)),
        "granularNoHeap": Config(gran(2, heap=False)),
        "granularNoCache": Config(gran(2, cache=False)),
        "inter": Config(inter, "interFoamGsf"),
        "interHeap": Config(inter, "interFoamGsf", HEAP_TUNABLES),
    }
    configs.update({f"species{n}": Config(gran(n)) for n in (1, 3, 4, 5)})
    res = per_step(configs, steps, repeats)
    r: dict = {"cell": cell, "steps": steps, "repeats": repeats, "measure": "cpu",
               "cells": res["granular"][2]}
    for k in ("granular", "granularNoHeap", "granularNoCache", "inter", "interHeap"):
        r[k], r[k + "MB"] = res[k][0], res[k][1]
    r["species"] = {2: r["granular"]}
    for n in (1, 3, 4, 5):
        r["species"][n] = res[f"species{n}"][0]
    return r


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


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out", type=Path)
    ap.add_argument("--cell", type=float, default=0.0025)
    ap.add_argument("--steps", type=int, default=2000)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--no-scaling", action="store_true",
                    help="skip the 3D cell and parallel scaling (about 15 min)")
    ap.add_argument("--scale-cells", type=float, nargs="+",
                    default=[0.006, 0.004, 0.0026, 0.0016, 0.0012])
    ap.add_argument("--parallel-cell", type=float, default=0.0016)
    ap.add_argument("--reuse-wedge", action="store_true",
                    help="take part 1 and the species count from OUT/wedge.json of an "
                         "earlier run instead of measuring them again")
    ap.add_argument("--reuse-scaling", action="store_true",
                    help="take the 3D scaling from OUT/scaling.json of an earlier run")
    a = ap.parse_args()
    a.out = a.out.resolve()
    if a.reuse_wedge:
        w = json.loads((a.out / "wedge.json").read_text())
        w["species"] = {int(k): v for k, v in w["species"].items()}
    else:
        w = wedge(a.out, a.cell, a.steps, a.repeats)
        (a.out / "wedge.json").write_text(json.dumps(w, indent=1))
    sc = None
    if a.reuse_scaling:
        sc = json.loads((a.out / "scaling.json").read_text())
    elif not a.no_scaling:
        from gsf import benchscale
        sc = benchscale.run(a.out, a.scale_cells, a.parallel_cell, benchscale.REF_CELL)
    text = report(a.out, w, sc)
    if sc:
        text += "\n" + "\n".join(f"![{n}]({n})" for n in plots(a.out, w, sc)) + "\n"
    (a.out / "results.md").write_text(text)
    print(text)


if __name__ == "__main__":
    main()
