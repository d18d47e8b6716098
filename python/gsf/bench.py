"""Performance benchmark (bench/run): cost per time step of
granularSegregationFoam against interFoam (built from source with the
project's flags by bench/build-interFoam) on the same hopper wedge mesh,
with the same fixed time step, number of steps and pressure-velocity
settings; the cost of each extra species; peak memory per cell.

granularSegregationFoam runs the shortHopper6040 tutorial's case (two
species, every mechanism on); interFoam runs the same hopper filled with
one liquid of the bulk density and viscosity (alpha = 1 where the solids
are), free surface against air, laminar.  Both run serially, one after the
other; the cost per step is the difference of a long and a short run (so
start-up cancels), best of the repeats; the ratios are what to read.

Usage: /usr/bin/python3 -m gsf.bench OUTDIR [--cell 0.0025] [--steps 2000]
       [--repeats 2]
"""
from __future__ import annotations

import argparse
import re
import shutil
import subprocess
import time
from pathlib import Path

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


def granular_case(root: Path, cell: float, steps: int, species: int = 2) -> Case:
    """The shortHopper6040 case at a cell size, fixed steps; species > 2
    adds absent-free extra species splitting the fines."""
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
    return case


def _split_species(case: Case, n: int) -> None:
    """n species: the fines split into n - 1 equal sizes between 0.5 and
    0.9 mm, each with the fines' coefficients (the coarse stays)."""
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


def timed(case: Case, app: str) -> tuple[float, float]:
    """Wall time [s] and peak resident memory [MB] of one run."""
    env = foam_env()
    t0 = time.perf_counter()
    proc = subprocess.run(["/usr/bin/time", "-v", app, "-case", str(case.root)],
                          env=env, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    (case.root / f"log.{app}").write_text(proc.stdout + proc.stderr)
    if proc.returncode != 0:
        raise RuntimeError(f"{app} failed in {case.root}:\n{proc.stderr[-2000:]}")
    rss = float(re.search(r"Maximum resident set size \(kbytes\): (\d+)", proc.stderr).group(1))
    return wall, rss / 1024


def per_step(make, app: str, steps: int, repeats: int) -> tuple[float, float, int]:
    """Cost per step [s] from two runs of the same case with steps/4 and
    steps steps (start-up and I/O cancel), best of the repeats; peak
    memory [MB] and cells of the longer run."""
    short, long_ = make(max(1, steps // 4)), make(steps)
    best = float("inf")
    mem = 0.0
    for _ in range(repeats):
        w1, _m = timed(short, app)
        w2, m2 = timed(long_, app)
        best = min(best, (w2 - w1) / (steps - max(1, steps // 4)))
        mem = max(mem, m2)
    return best, mem, long_.n_cells()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out", type=Path)
    ap.add_argument("--cell", type=float, default=0.0025)
    ap.add_argument("--steps", type=int, default=2000)
    ap.add_argument("--repeats", type=int, default=2)
    a = ap.parse_args()
    work = a.out / "cases"
    work.mkdir(parents=True, exist_ok=True)

    def gran(n_species: int):
        return lambda steps: granular_case(work / f"granular{n_species}_{steps}", a.cell,
                                           steps, n_species)

    def inter(steps: int) -> Case:
        g = granular_case(work / f"granularForInter_{steps}", a.cell, steps)
        return inter_case(work / f"interFoam_{steps}", g, steps)

    g2, gm, cells = per_step(gran(2), "granularSegregationFoam", a.steps, a.repeats)
    i1, im, _ = per_step(inter, "interFoamGsf", a.steps, a.repeats)
    species = {2: g2}
    for n in (3, 4, 5):
        species[n] = per_step(gran(n), "granularSegregationFoam", a.steps, a.repeats)[0]
    lines = [
        "# Benchmark results (python3 -m gsf.bench, one run)",
        "",
        f"Hopper wedge, {cells} cells ({a.cell * 1e3:g} mm), fixed step {DT:g} s, serial. "
        f"Cost per step = (wall of {a.steps} steps - wall of {a.steps // 4} steps) / "
        f"{a.steps - a.steps // 4}, best of {a.repeats}; the two solvers alternate.",
        "",
        "| solver | per step [ms] | ratio to interFoam | peak memory [MB] |",
        "|---|---|---|---|",
        f"| granularSegregationFoam (2 species, all mechanisms) | {1e3 * g2:.3f} | "
        f"{g2 / i1:.2f} | {gm:.0f} |",
        f"| interFoam (built with -D__restrict__=) | {1e3 * i1:.3f} | 1 | {im:.0f} |",
        "",
        "| species | per step [ms] | relative to 2 species | added per species |",
        "|---|---|---|---|",
    ] + [f"| {n} | {1e3 * w:.3f} | {w / g2:.3f} | "
         f"{'' if n == 2 else f'{(w / g2 - 1) / (n - 2) * 100:.1f} %'} |"
         for n, w in sorted(species.items())]
    (a.out / "results.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
