"""Why the species transport does not converge on gmsh tetrahedra, and the
route that does: the manufactured solution of gsf.case.exact (all three
mechanisms) on gmsh tetrahedra, gmsh tetrahedra from the HXT algorithm
with gmsh's optimiser (Debian's gmsh 4.8.4 has no Netgen), and their
polyDualMesh polyhedra, with the default Gauss linear gradient and
with a least-squares one; and OpenFOAM's stock scalarTransportFoam (built
with the project's flags, scalarTransportFoamGsf) on a linear
advection-diffusion manufactured solution on the same meshes (the same
cellular flow and flux, the same exact field, its own source).  Each mesh's
non-orthogonality and skewness from checkMesh.  Writes tet.csv, tet.md and
tet.png into OUTDIR.

Usage: gsf tetconvergence OUTDIR [--levels 8 12 16 24 32] [--work DIR]
"""
from __future__ import annotations

import argparse
import re
import shutil
from pathlib import Path

import numpy as np

from gsf.case import exact as V
from gsf.case import templates as T
from gsf.case.foamcase import PROJECT, Case
from gsf.mesh import testmeshes as meshes
from gsf.report import plot_convergence, write_csv

DT = 1e-3            # the stock case's diffusivity [m2/s]


def quality(case: Case) -> dict[str, float]:
    """Max and mean non-orthogonality [deg] and max skewness of checkMesh."""
    log = (case.root / "log.checkMesh").read_text()
    m = re.search(r"Mesh non-orthogonality Max: (\S+) average: (\S+)", log)
    s = re.search(r"Max skewness = (\S+)", log)
    return {"nonOrthoMax": float(m.group(1)), "nonOrthoMean": float(m.group(2)),
            "skewnessMax": float(s.group(1))}


def set_grad(case: Case, grad: str) -> None:
    fs = case.root / "system" / "fvSchemes"
    text, n = re.subn(r"gradSchemes \{ default [^;]*; \}",
                      f"gradSchemes {{ default {grad}; }}", fs.read_text())
    if n != 1:
        raise RuntimeError(f"{fs}: no gradSchemes default entry to set")
    fs.write_text(text)


def stock_case(ours: Case, root: Path, n: int) -> Case:
    """scalarTransportFoam on the mesh, U and phi of a run of ours: T = the
    exact fines field, its source -DT lap(T) (u.grad T = 0), through the
    project's scalarFieldSource option."""
    import sympy as sp

    case = V.fresh(root)
    shutil.copytree(ours.root / "constant" / "polyMesh", case.root / "constant" / "polyMesh")
    p = V.MMS
    end = p["L"] / p["U"]
    t = ours.times()[-1]
    case.write("system/controlDict",
               T.control_dict(end, 0.1 * 0.25 * p["L"] / n / p["U"]).replace(
                   "application     granularSegregationFoam;",
                   "application     scalarTransportFoamGsf;\nlibs (\"libgranularSegregation.so\");"))
    case.write("system/fvSchemes", """ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes { default none; div(phi,T) Gauss vanLeer; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
""")
    case.write("system/fvSolution", """solvers { T { solver PBiCGStab; preconditioner DILU; tolerance 1e-14; relTol 0; } }
SIMPLE { nNonOrthogonalCorrectors 1; }
""")
    case.write("constant/transportProperties", f"DT [0 2 -1 0 0 0 0] {DT};\n")
    case.write("constant/fvOptions", """mms
{
    type            scalarFieldSource;
    scalarFieldSourceCoeffs { fields (T); source S.T; }
}
""")
    (case.root / "0").mkdir()
    for f in ("U", "phi"):
        shutil.copy(ours.root / t / f, case.root / "0" / f)
    C = ours.cell_centres()
    x, z = sp.symbols("x z", real=True)
    k = sp.pi / p["L"]
    f1 = p["A"] * (sp.sin(k * x) * sp.sin(k * z)) ** 2
    S = -DT * (sp.diff(f1, x, 2) + sp.diff(f1, z, 2))
    fT = sp.lambdify((x, z), f1, "numpy")(C[:, 0], C[:, 2])
    fS = sp.lambdify((x, z), S, "numpy")(C[:, 0], C[:, 2])
    bc = "    walls { type zeroGradient; }\n    frontAndBack { type zeroGradient; }"
    case.write_scalar_field("T", fT, bc)
    case.write_scalar_field("S.T", fS, bc.replace("zeroGradient", "calculated; value uniform 0"),
                            dims="[0 0 -1 0 0 0 0]")
    return case


def run_level(work: Path, kind: str, n: int) -> list[dict]:
    rows = []
    for grad in ("Gauss linear", "leastSquares"):
        case = V.mms_case(work / f"{kind}_{grad.split()[0]}_{n}", kind, n,
                          drift_scheme=V.TVD_DRIFT)
        set_grad(case, grad)
        wall = V.run_timed(case)
        e = V.mms_error(case)
        h = meshes.mesh_size(case, kind)
        rows.append(dict(mesh=kind, solver="granularSegregationFoam", grad=grad, n=n,
                         cells=case.n_cells(), h=h, l1=e.l1, l2=e.l2, linf=e.linf,
                         wall=wall, **quality(case)))
    stock = stock_case(case, work / f"{kind}_stock_{n}", n)
    wall = V.run_timed_app(stock, "scalarTransportFoamGsf")
    C = stock.cell_centres()
    f1, _ = V.mms_functions()
    e = V.Errors.of(stock.read_field("T"), f1(C[:, 0], C[:, 2]), stock.cell_volumes())
    rows.append(dict(mesh=kind, solver="scalarTransportFoam (stock)", grad="Gauss linear",
                     n=n, cells=stock.n_cells(), h=rows[0]["h"], l1=e.l1, l2=e.l2,
                     linf=e.linf, wall=wall, **quality(case)))
    return rows


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out", type=Path)
    ap.add_argument("--levels", nargs="*", type=int, default=[8, 12, 16, 24, 32])
    ap.add_argument("--kinds", nargs="*", default=["tet", "tetopt", "poly"])
    ap.add_argument("--work", type=Path, default=None)
    a = ap.parse_args(argv)
    a.out.mkdir(parents=True, exist_ok=True)
    work = a.work or a.out / "cases"
    if not (PROJECT / "platforms" / "bin" / "scalarTransportFoamGsf").exists():
        import subprocess
        subprocess.run([str(PROJECT / "etc" / "build-stock"),
                        "applications/solvers/basic/scalarTransportFoam"], check=True)
    rows = []
    for kind in a.kinds:
        for n in a.levels:
            rows += run_level(work, kind, n)
            r = rows[-3:]
            print(f"{kind} {n}: " + ", ".join(f"{x['solver'].split()[0]}/{x['grad']} "
                                               f"L2 {x['l2']:.3e}" for x in r), flush=True)
    write_csv(a.out / "tet.csv", rows)
    series, lines = {}, []
    lines.append("| mesh | solver | gradient | cells | h [mm] | L2 (order) | non-ortho max/mean [deg] | skewness max |")
    lines.append("|---|---|---|---|---|---|---|---|")
    for kind in a.kinds:
        for solver, grad in (("granularSegregationFoam", "Gauss linear"),
                             ("granularSegregationFoam", "leastSquares"),
                             ("scalarTransportFoam (stock)", "Gauss linear")):
            rs = [r for r in rows if r["mesh"] == kind and r["solver"] == solver
                  and r["grad"] == grad]
            h = [r["h"] for r in rs]
            series[f"{kind}, {solver.split()[0]}, {grad}"] = (h, [r["l2"] for r in rs])
            o = [float("nan")] + V.orders(h, [r["l2"] for r in rs])
            for r, oo in zip(rs, o):
                lines.append(f"| {kind} | {solver} | {grad} | {r['cells']} | {r['h'] * 1e3:.2f} | "
                             f"{r['l2']:.3e} ({oo:.2f}) | {r['nonOrthoMax']:.1f}/{r['nonOrthoMean']:.1f} | "
                             f"{r['skewnessMax']:.2f} |")
    (a.out / "tet.md").write_text("\n".join(lines) + "\n")
    plot_convergence(a.out / "tet.png", series, "MMS on gmsh tetrahedra and their duals (L2)")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
