"""Linear-solver settings of the 3D hopper against mesh size (issue 16
point 1): cost per step and iterations per step of p_rgh and U settings
from a few thousand to half a million cells, and how much each setting
changes the answer.

Every size starts from the same flowing state as the scaling part of the
benchmark (gsf benchscale: the 5 mm hopper at t = 0.5 s mapped onto each
mesh, fixed step at the same Courant number).  Each variant replaces the
p_rgh, p_rghFinal and U entries of the tutorial's system/fvSolution (the
species' entry is kept); the cost per step is the long run minus the
short run (best of the repeats below 30 000 cells; the long run writes
its last step, the same output in every variant).  The answer: the
fields after the long run against those of the first variant on the same
mesh (max |difference| of U, p_rgh and f.fines).  The meshes are
renumbered as the tutorial's Allrun does unless --no-renumber.

Usage: gsf benchsolvers OUTDIR [--cells 0.006 0.0026 ...]
       [--variants baseline pcgGamg ...] [--no-renumber] [--append]
Writes OUTDIR/solvers.json, solvers.csv, solvers.md and solvers.png.
"""
from __future__ import annotations

import argparse
import csv
import json
import re
import shutil
from dataclasses import asdict
from pathlib import Path

import numpy as np

from gsf.bench.scale import _set, flowing, reference, step_cost, steps_for
from gsf.case.foamcase import Case

# The p_rgh / U entries of system/fvSolution of each variant.  "baseline"
# is the tutorial's setting before issue 16 point 1.
_U_PBICG = """    "U.*"
    {
        solver          PBiCGStab;
        preconditioner  DILU;
        tolerance       1e-9;
        relTol          0;
    }
"""
_U_PBICG7 = _U_PBICG.replace("1e-9", "1e-7")
_U_GAMG = """    "U.*"
    {
        solver          GAMG;
        smoother        GaussSeidel;
        tolerance       1e-9;
        relTol          0;
    }
"""
_U_PBICG_GAMG7 = """    "U.*"
    {
        solver          PBiCGStab;
        preconditioner
        {
            preconditioner  GAMG;
            smoother        GaussSeidel;
            tolerance       1e-7;
            relTol          0;
        }
        tolerance       1e-7;
        relTol          0;
    }
"""
_U_SGS = """    "U.*"
    {
        solver          smoothSolver;
        smoother        symGaussSeidel;
        nSweeps         1;
        tolerance       1e-9;
        relTol          0;
    }
"""


def _p(body: str) -> str:
    return ("    p_rgh\n    {\n" + body + "    }\n\n"
            "    p_rghFinal\n    {\n        $p_rgh;\n        relTol          0;\n    }\n\n")


_GAMG = """        solver          GAMG;
        smoother        DIC;
        tolerance       1e-10;
        relTol          0.01;
"""
_PCG_GAMG = """        solver          PCG;
        preconditioner
        {
            preconditioner  GAMG;
            smoother        DIC;
            tolerance       1e-10;
            relTol          0;
        }
        tolerance       1e-10;
        relTol          0.01;
"""
_GAMG_GS = """        solver          GAMG;
        smoother        GaussSeidel;
        tolerance       1e-10;
        relTol          0.01;
"""
_GAMG_DICGS = """        solver          GAMG;
        smoother        DICGaussSeidel;
        nCellsInCoarsestLevel 100;
        mergeLevels     1;
        tolerance       1e-10;
        relTol          0.01;
"""


def _loose(body: str) -> str:
    """relTol 0.05 instead of 0.01 in the first two correctors."""
    return body.replace("relTol          0.01;", "relTol          0.05;")


def _v1(body: str) -> str:
    """One V-cycle per preconditioning (GAMGPreconditioner's default: 2)."""
    return body.replace("relTol          0;\n        }",
                        "relTol          0;\n            nVcycles        1;\n        }")


def _alg(body: str) -> str:
    """The GAMG V-cycle agglomerated on the matrix coefficients."""
    return body.replace("smoother        DIC;",
                        "smoother        DIC;\n            agglomerator    algebraicPair;")


def _coarse(body: str, finest_sweeps: bool = False) -> str:
    """Fewer, coarser GAMG levels: two pairings per level (mergeLevels 2,
    about four cells per coarse cell), at most 100 cells in the coarsest
    level (default 10); with finest_sweeps one smoothing sweep on the finest
    level (nFinestSweeps, default 2)."""
    extra = "\n            nCellsInCoarsestLevel 100;\n            mergeLevels     2;"
    if finest_sweeps:
        extra += "\n            nFinestSweeps   1;"
    return body.replace("agglomerator    algebraicPair;",
                        "agglomerator    algebraicPair;" + extra)


def _ic(body: str) -> str:
    """The coarse correction interpolated on each finer level through the
    matrix's own coefficients (interpolateCorrection yes; default no: the
    correction is constant over each agglomerate)."""
    return body.replace("agglomerator    algebraicPair;",
                        "agglomerator    algebraicPair;\n            interpolateCorrection yes;")


VARIANTS: dict[str, tuple[str, str]] = {
    # name: (fvSolution text of p_rgh, p_rghFinal and U, description)
    "baseline": (_p(_GAMG) + _U_PBICG,
                 "GAMG (DIC smoother), tolerance 1e-10, relTol 0.01 / final 0; "
                 "U PBiCGStab DILU 1e-9"),
    "pcgGamg": (_p(_PCG_GAMG) + _U_PBICG,
                "PCG with a GAMG V-cycle preconditioner (DIC smoother), "
                "tolerances as baseline"),
    "gamgGS": (_p(_GAMG_GS) + _U_PBICG, "GAMG with the GaussSeidel smoother"),
    "gamgDICGS": (_p(_GAMG_DICGS) + _U_PBICG,
                  "GAMG, DICGaussSeidel smoother, 100 cells in the coarsest "
                  "level, mergeLevels 1"),
    "pcgGamgUsgs": (_p(_PCG_GAMG) + _U_SGS,
                    "pcgGamg, U with smoothSolver symGaussSeidel 1e-9"),
    "pcgGamgLoose": (_p(_loose(_PCG_GAMG))
                     + _U_PBICG,
                     "pcgGamg with relTol 0.05 in the first two correctors "
                     "(final corrector unchanged: 1e-10 absolute)"),
    "pcgGamgU7": (_p(_PCG_GAMG) + _U_PBICG7,
                  "pcgGamg, U PBiCGStab DILU with tolerance 1e-7 (normalised residual)"),
    "pcgGamgU7V1": (_p(_v1(_PCG_GAMG))
                    + _U_PBICG7,
                    "pcgGamgU7 with one V-cycle per preconditioning (GAMGPreconditioner's "
                    "default: 2)"),
    "pcgGamgU7Loose": (_p(_loose(_PCG_GAMG))
                       + _U_PBICG7,
                       "pcgGamgU7 with relTol 0.05 in the first two correctors (final "
                       "corrector unchanged: 1e-10 absolute)"),
    "pcgGamgU7V1Loose": (_p(_loose(_v1(_PCG_GAMG)))
                         + _U_PBICG7,
                         "pcgGamgU7V1 and pcgGamgU7Loose together: one V-cycle per "
                         "preconditioning, relTol 0.05 in the first two correctors"),
    "pcgGamgU7Alg": (_p(_alg(_PCG_GAMG))
                     + _U_PBICG7,
                     "pcgGamgU7 with the GAMG V-cycle agglomerated on the p_rgh matrix's "
                     "coefficients (agglomerator algebraicPair; faceAreaPair, the default, "
                     "pairs cells by face area)"),
    "pcgGamgU7AlgLoose": (_p(_loose(_alg(_PCG_GAMG)))
                          + _U_PBICG7,
                          "pcgGamgU7Alg and pcgGamgU7Loose together"),
    "pcgGamgU7AlgC100": (_p(_coarse(_alg(_PCG_GAMG))) + _U_PBICG7,
                         "pcgGamgU7Alg with fewer, coarser levels: mergeLevels 2 (about "
                         "four cells per coarse cell), 100 cells in the coarsest level"),
    "pcgGamgU7AlgC100F1": (_p(_coarse(_alg(_PCG_GAMG), finest_sweeps=True)) + _U_PBICG7,
                           "pcgGamgU7AlgC100 with one smoothing sweep on the finest "
                           "level (nFinestSweeps 1; default 2)"),
    "pcgGamgU7AlgC100Ic": (_p(_ic(_coarse(_alg(_PCG_GAMG)))) + _U_PBICG7,
                           "pcgGamgU7AlgC100 with the coarse correction interpolated "
                           "(interpolateCorrection yes)"),
    "pcgGamgU7AlgC100F1Ic": (_p(_ic(_coarse(_alg(_PCG_GAMG), finest_sweeps=True)))
                             + _U_PBICG7,
                             "pcgGamgU7AlgC100F1 with the coarse correction interpolated "
                             "(interpolateCorrection yes)"),
    "pcgGamgUpbicgGamg7": (_p(_PCG_GAMG) + _U_PBICG_GAMG7,
                           "pcgGamgU7 with U preconditioned by a GAMG V-cycle "
                           "(GaussSeidel smoother)"),
    "pcgGamgUgamg": (_p(_PCG_GAMG) + _U_GAMG,
                     "pcgGamg, U with GAMG (GaussSeidel smoother) 1e-9"),
}

# The variant tutorials/hopper3D/system/fvSolution has (tests/test_bench_solvers.py)
TUTORIAL_DEFAULT = "pcgGamgU7AlgC100F1Ic+renumbered"

_BLOCK = re.compile(r"\n    p_rgh\n    \{.*?\n    \"U\.\*\"\n    \{.*?\n    \}\n", re.S)


def apply_variant(case: Case, name: str) -> None:
    """Replace the p_rgh, p_rghFinal and U entries of the case's
    system/fvSolution by those of a variant."""
    fvs = case.root / "system" / "fvSolution"
    text = fvs.read_text()
    if not _BLOCK.search(text):
        raise RuntimeError(f"{fvs}: p_rgh ... \"U.*\" entries not found")
    fvs.write_text(_BLOCK.sub("\n" + VARIANTS[name][0].replace("\\", "\\\\"), text, count=1))


def _answer(case: Case) -> dict[str, np.ndarray]:
    """The fields the long run wrote at its last step (removed after
    reading)."""
    t = case.times()[-1]
    out = {k: case.read_field(k, t) for k in ("U", "p_rgh", "f.fines")}
    shutil.rmtree(case.root / t)
    return out


def mesh_of(row: dict) -> str:
    """A row's cell order: 'renumbered' (renumberMesh) or 'snappy order'
    (rows of the first run, before the tutorial renumbered, have none)."""
    return row.get("mesh", "snappy order")


def run(out: Path, cells: list[float], variants: list[str], repeats: int,
        append: bool = False, renumber: bool = True) -> dict:
    work = out.resolve() / "cases" / "solvers"
    work.mkdir(parents=True, exist_ok=True)
    ref, dt_ref = reference(work / "ref")
    rows = []
    old = json.loads((out / "solvers.json").read_text()) if append else None
    for h in sorted(cells, reverse=True):
        case = flowing(work / f"h{h * 1e4:.0f}", h, ref, dt_ref, renumber)
        mesh = "renumbered" if renumber else "snappy order"
        n = case.n_cells()
        steps = steps_for(n)
        # the long run writes its last step (the short one writes nothing):
        # the same output cost in every variant
        _set(case, "writeInterval", f"{steps[1]}")
        base = None
        for v in variants:
            apply_variant(case, v)
            s = step_cost(case, h, 1, steps, repeats if n < 3e4 else 1)
            ans = _answer(case)
            if base is None:
                base = ans
            diff = {k: float(np.abs(ans[k] - base[k]).max()) for k in ans}
            row = {"variant": v, "mesh": mesh, **asdict(s), "diff": diff,
                   "diffAgainst": variants[0]}
            print(json.dumps(row), flush=True)
            rows.append(row)
        shutil.rmtree(case.root, ignore_errors=True)
    result = {"dtRef": dt_ref, "variants": {v: VARIANTS[v][1] for v in variants},
              "rows": rows}
    if old is not None:
        # an earlier run's rows, those measured again replaced
        new = {(r["variant"], mesh_of(r), r["cell"]) for r in rows}
        result["rows"] = [r for r in old["rows"]
                          if (r["variant"], mesh_of(r), r["cell"]) not in new] + rows
        result["variants"] = {**old["variants"], **result["variants"]}
    (out / "solvers.json").write_text(json.dumps(result, indent=1))
    return result


def label(row: dict) -> str:
    """A row's setting: the variant, '+renumbered' on a renumbered mesh."""
    return row["variant"] + ("+renumbered" if mesh_of(row) == "renumbered" else "")


def describe(result: dict, setting: str) -> str:
    v, _, renumbered = setting.partition("+")
    return result["variants"][v] + ("; mesh renumbered (renumberMesh)" if renumbered
                                    else "; snappyHexMesh's cell order")


def fit_exponent(rows: list[dict], setting: str) -> float | None:
    """Exponent b of cost per step ~ cells^b (least squares in log-log)."""
    r = [x for x in rows if label(x) == setting]
    if len(r) < 2:
        return None
    return float(np.polyfit(np.log([x["cells"] for x in r]),
                            np.log([x["per_step"] for x in r]), 1)[0])


def report(out: Path, result: dict) -> str:
    rows = result["rows"]
    settings = list(dict.fromkeys(label(r) for r in rows))
    with open(out / "solvers.csv", "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["setting", "cell", "cells", "perStep", "itersP", "itersU", "itersF",
                    "diffU", "diffP", "diffF"])
        for r in rows:
            it = r["iterations"]
            w.writerow([label(r), r["cell"], r["cells"], f"{r['per_step']:.6g}",
                        f"{it['p_rgh']:.2f}", f"{it['U']:.2f}", f"{it['f']:.2f}",
                        f"{r['diff']['U']:.3g}", f"{r['diff']['p_rgh']:.3g}",
                        f"{r['diff']['f.fines']:.3g}"])
    lines = ["# Linear-solver settings against cells (3D hopper, gsf benchsolvers)", "",
             "Every size starts from the 5 mm hopper's flow at t = 0.5 s (mapFields), fixed "
             "steps at the same Courant number; cost per step = long minus short run, serial, "
             "wall time. Answer: max |difference| of the fields after the long run against "
             "the first setting of the same run on the same mesh order (named in the last "
             "column). Rows of different runs (--append) differ by the machine's run-to-run "
             "noise (about 10 %) and their mapped states by the flow's amplified round-off.",
             "",
             f"The tutorial's setting: {TUTORIAL_DEFAULT}.", "",
             "| setting | what | exponent (all sizes measured) |", "|---|---|---|"]
    for v in settings:
        e = fit_exponent(rows, v)
        lines.append(f"| {v} | {describe(result, v)} | {'' if e is None else f'{e:.3f}'} |")
    lines += ["", "| setting | cells | per step [s] | per cell and step [us] | ratio to "
              "baseline (snappy order) | iterations per step p_rgh / U / f | max diff U [m/s] "
              "/ p_rgh [Pa] / f.fines | against |", "|---|---|---|---|---|---|---|---|"]
    base = {r["cells"]: r["per_step"] for r in rows if label(r) == "baseline"}
    for r in sorted(rows, key=lambda x: (x["cells"], settings.index(label(x)))):
        it, d = r["iterations"], r["diff"]
        ratio = f"{r['per_step'] / base[r['cells']]:.3f}" if r["cells"] in base else ""
        lines.append(f"| {label(r)} | {r['cells']} | {r['per_step']:.4g} | "
                     f"{r['per_step'] / r['cells'] * 1e6:.2f} | {ratio} | "
                     f"{it['p_rgh']:.1f} / {it['U']:.1f} / {it['f']:.1f} | "
                     f"{d['U']:.2g} / {d['p_rgh']:.2g} / {d['f.fines']:.2g} | "
                     f"{r.get('diffAgainst', 'baseline')} |")
    later = [r for r in rows if r.get("sameRun")]
    if later:
        # rows merged from a run whose reference setting was not kept (its
        # rows of the reference replaced nothing): the ratio within that run
        lines += ["", "Rows merged from a later run, against the reference measured in that "
                  "same run (not in the table above):", "",
                  "| setting | cells | per step [s] | reference | its per step [s] | ratio | "
                  "U iterations / reference's |", "|---|---|---|---|---|---|---|"]
        for r in sorted(later, key=lambda x: (label(x), x["cells"])):
            for k, v in r["sameRun"].items():
                lines.append(f"| {label(r)} | {r['cells']} | {r['per_step']:.4g} | {k} | "
                             f"{v['per_step']:.4g} | {r['per_step'] / v['per_step']:.3f} | "
                             f"{r['iterations']['U']:.1f} / {v['iterations']['U']:.1f} |")
    text = "\n".join(lines) + "\n"
    (out / "solvers.md").write_text(text)
    _plot(out, rows, settings)
    return text


def _plot(out: Path, rows: list[dict], settings: list[str]) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 3, figsize=(14, 4))
    for v in settings:
        r = sorted((x for x in rows if label(x) == v), key=lambda x: x["cells"])
        n = [x["cells"] for x in r]
        ax[0].loglog(n, [x["per_step"] / x["cells"] * 1e6 for x in r], "o-", label=v)
        ax[1].semilogx(n, [x["iterations"]["p_rgh"] for x in r], "o-", label=v)
        ax[2].semilogx(n, [x["iterations"]["U"] for x in r], "o-", label=v)
    ax[0].set_ylabel("cost per cell and step [us]")
    ax[1].set_ylabel("p_rgh iterations per step")
    ax[2].set_ylabel("U iterations per step (all components)")
    for a in ax:
        a.set_xlabel("cells")
    ax[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "solvers.png", dpi=110)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out", type=Path)
    ap.add_argument("--cells", type=float, nargs="+",
                    default=[0.006, 0.004, 0.0026, 0.0016, 0.0012])
    ap.add_argument("--variants", nargs="+", choices=list(VARIANTS),
                    default=["baseline", "pcgGamg", "gamgDICGS", "pcgGamgUsgs", "pcgGamgLoose"])
    ap.add_argument("--repeats", type=int, default=2)
    ap.add_argument("--no-renumber", action="store_true",
                    help="keep snappyHexMesh's cell order (Allrun -no-renumber)")
    ap.add_argument("--append", action="store_true",
                    help="merge into OUTDIR/solvers.json (rows of the same variant and "
                         "cell size replaced)")
    ap.add_argument("--report-only", action="store_true",
                    help="rewrite the tables and plot from OUTDIR/solvers.json")
    a = ap.parse_args(argv)
    if a.report_only:
        result = json.loads((a.out / "solvers.json").read_text())
    else:
        result = run(a.out, a.cells, a.variants, a.repeats, a.append, not a.no_renumber)
    print(report(a.out, result))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
