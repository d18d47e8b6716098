"""Where methods fail: a stability map of the species transport over mesh
type, Courant number, scheme and hard scene.

Domain: the square box of gsf.mesh.testmeshes (L = 0.1 m, x-z plane) in the
prescribed cellular flow psi = U L/pi sin(pi x/L) sin(pi z/L), U = 0.1 m/s,
for half a turnover (t = L/(2U)).  s = sin(pi x/L) sin(pi z/L) labels the
streamlines; the pocket {s > 1/2} is bounded by a closed streamline.

Scenes (the paper's hard cases):
- ``pocket``: a pocket of mixture (0.3 fines, 0.25 coarse) in air, trapped
  in the vortex: exact answer steady; sharp solid/air edge, empty cells;
- ``step``: a fines-rich pocket (0.5/0.05) in a coarse-rich bed (0.05/0.5),
  total 0.55 against fMax 0.6: a species discontinuity in a packed bed;
- ``emptying``: a uniform mixture with strong percolation: the fines drain
  from the top cells to f = 0 and pack at the bottom (limiter at fMax);
- ``stagnation``: shear-induced drift with U0 = 1e-7 m/s, so 1/(|u| + U0)
  is large at the vortex centre and the corners, where |u| -> 0.

Each run is classified: finished (or stopped with a message), finite,
bounded (0 <= f_i, f <= fMax + 1e-9 in every step, from the log), no new
extrema (pocket, step: within the initial range), mass conserved (every
species to 1e-10 relative), and the interface width in cells (pocket,
step: cells between 10 and 90 % of the jump, per contour length).

Courant numbers 0.25, 0.5, 1, 2 are the solver's maxCo = maxSpeciesCo
(adjustable time step); above 1 the transport sub-cycles; ``2, no
sub-cycling`` switches that off (maxSubCycleCo 1e9) to show what it
prevents.

The semi-implicit transport (MULESCorr yes) runs at Co 2, 5 and 10 without
sub-cycling.  Every setting but the reference (Co 0.25) starts from the
step its Courant number gives with the reference run's largest Courant
rate, and its final fines field is compared with the reference's
(changeToReference: volume-weighted L1 change over the fines inventory).

--cost N: instead of the map, wall time against that change for explicit
sub-cycled and semi-implicit transport at Co 1-10 on the hexahedral mesh
with N x N cells (cost.csv, cost.md, cost.png).

Usage: gsf stability OUTDIR [--meshes ...] [--scenes ...] [--courants ...]
       gsf stability OUTDIR --cost N [--scenes ...]
"""
from __future__ import annotations

import argparse
import csv
import re
import time
from dataclasses import dataclass, asdict, fields
from pathlib import Path

import numpy as np

from gsf.mesh import testmeshes as meshes
from gsf.case import exact as V
from gsf.case.boxes import setup_system, write_granular
from gsf.case.foamcase import Case

L = 0.1
U = 0.1
F_MAX = 0.6
MESH_N = {"hex": 32, "graded": 32, "skewed": 32, "tet": 12, "poly": 16}
SCHEMES = {"upwind": ("Gauss upwind", 0.0), "vanLeer": ("Gauss vanLeer", 0.0),
           "limitedCubic": ("Gauss limitedCubic 1", 0.0),
           "vanLeer+compression": ("Gauss vanLeer", 1.0),
           "central": ("Gauss linear", 0.0)}
DEFAULT_SCHEME = "limitedCubic"  # the tutorials' div(phi,f) since issue 19
# Courant setting: (maxCo = maxSpeciesCo, maxSubCycleCo or None, MULESCorr)
COURANT = {"0.25": (0.25, 1.0, False), "0.5": (0.5, 1.0, False),
           "1": (1.0, 1.0, False), "2": (2.0, 1.0, False),
           "2, no sub-cycling": (2.0, 1e9, False),
           "2, semi-implicit": (2.0, None, True),
           "5, semi-implicit": (5.0, None, True),
           "10, semi-implicit": (10.0, None, True)}
REFERENCE_CO = "0.25"  # the answer the others are compared with
# The cost study (--cost N): explicit sub-cycled against semi-implicit at the
# same Courant numbers, on a finer hexahedral mesh
COST = {REFERENCE_CO: COURANT[REFERENCE_CO], "1": COURANT["1"], "2": COURANT["2"],
        "5": (5.0, 1.0, False), "10": (10.0, 1.0, False),
        "2, semi-implicit": COURANT["2, semi-implicit"],
        "5, semi-implicit": COURANT["5, semi-implicit"],
        "10, semi-implicit": COURANT["10, semi-implicit"]}
SETTINGS = {**COURANT, **COST}
SCENES = ("pocket", "step", "emptying", "stagnation")
POCKET = 0.5

_SEG = {
    "pocket": "model none;",
    "step": "model none;",
    "emptying": """model composite;
compositeCoeffs { mechanisms (diffusion percolation); }
diffusionCoeffs { D { fines 1e-6; coarse 1e-6; } }
percolationCoeffs { coarse coarse; K { fines 0.05; coarse 0; } }""",
    "stagnation": """model composite;
compositeCoeffs { mechanisms (diffusion shearInduced); }
diffusionCoeffs { D { fines 1e-6; coarse 1e-6; } }
shearInducedCoeffs { eta { fines 1e-5; coarse 0; } U0 1e-7; }""",
}


@dataclass
class Result:
    mesh: str
    scene: str
    scheme: str
    courant: str
    cells: int
    finished: bool
    finite: bool
    bounded: bool
    noNewExtrema: bool
    conserved: bool
    widthCells: float
    errorToExact: float
    changeToReference: float
    minF: float
    maxFminusFMax: float
    massError: float
    steps: int
    wall: float
    message: str


def scene_fields(scene: str, C: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    s = np.sin(np.pi * C[:, 0] / L) * np.sin(np.pi * C[:, 2] / L)
    inside = s > POCKET
    if scene == "pocket":
        return np.where(inside, 0.3, 0.0), np.where(inside, 0.25, 0.0)
    if scene == "step":
        return np.where(inside, 0.5, 0.05), np.where(inside, 0.05, 0.5)
    n = len(C)
    return np.full(n, 0.25), np.full(n, 0.25)


def build(root: Path, mesh: str, scene: str, scheme: str, courant: str,
          rate: float | None = None, n: int | None = None) -> Case:
    """The case of one run.  rate: the largest species Courant number per
    unit time step of the reference run [1/s]; the first step is then
    maxCo/rate (else 1e-5 s, damped growth to maxCo).  n: cells across
    (default MESH_N)."""
    case = V.fresh(root)
    f_scheme, c_alpha = SCHEMES[scheme]
    co, sub, semi = SETTINGS[courant]
    end = 0.5 * L / U
    dt0 = co / rate if rate else 1e-5
    setup_system(case, end, dt0, frozen=False, adjust=True, max_co=co,
                 f_scheme=f_scheme, c_alpha=c_alpha, write_interval=end)
    sol = case.root / "system" / "fvSolution"
    extra = (f"\n        maxSubCycleCo {sub:g};" if sub is not None else "") + \
        ("\n        MULESCorr yes;" if semi else "")
    sol.write_text(sol.read_text().replace(
        "nDriftLimiterIter 30;", "nDriftLimiterIter 30;" + extra, 1))
    write_granular(case, segregation=_SEG[scene], f_max=F_MAX, extra=V.prescribed(
        "        profile cellular;\n        origin (0 0 0);\n"
        "        axis (0 -1 0);\n        direction (1 0 0);\n"
        f"        length {L};\n        speed constant {U};"))
    meshes.build(case, mesh, n or MESH_N[mesh], L)
    fines, coarse = scene_fields(scene, case.cell_centres())
    V.plane_fields(case, mesh, fines, coarse)
    return case


def contour_length() -> float:
    """Length of the streamline s = POCKET."""
    th = np.linspace(0, 2 * np.pi, 20001)
    # s = sin(a) sin(b) = c on a closed curve around the centre: solve for
    # the radius along each ray by bisection
    c = POCKET
    pts = []
    for t in th:
        lo, hi = 0.0, 0.5 * L * 1.5
        d = np.array([np.cos(t), np.sin(t)])
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            x, z = 0.5 * L + mid * d
            inside = (0 < x < L and 0 < z < L
                      and np.sin(np.pi * x / L) * np.sin(np.pi * z / L) > c)
            lo, hi = (mid, hi) if inside else (lo, mid)
        pts.append(0.5 * L + lo * d)
    p = np.array(pts)
    return float(np.sum(np.hypot(*np.diff(p, axis=0).T)))


_CO = re.compile(r"^Species Courant number max: (\S+)")
_DT = re.compile(r"^deltaT = (\S+)")


def courant_rate(case: Case, dt0: float) -> float:
    """Largest species Courant number per unit time step over a run [1/s],
    from its log (each Courant number is printed for the step before)."""
    dt, rate = dt0, 0.0
    with open(case.root / "log.granularSegregationFoam") as fh:
        for line in fh:
            m = _CO.match(line)
            if m:
                rate = max(rate, float(m.group(1)) / dt)
                continue
            m = _DT.match(line)
            if m:
                dt = float(m.group(1))
    return rate


def answer_change(case: Case, ref: Case) -> float:
    """Volume-weighted L1 change of the final fines field against the
    reference run, relative to the fines inventory."""
    try:
        f, g = case.read_field("f.fines"), ref.read_field("f.fines")
    except (OSError, ValueError):
        return float("nan")
    v = ref.cell_volumes()
    return float(np.sum(np.abs(f - g) * v) / np.sum(np.abs(g) * v))


_FATAL = re.compile(r"--> FOAM FATAL (?:IO )?ERROR:?\s*\n(.*?)\n\s*\n", re.S)


def classify(case: Case, mesh: str, scene: str, scheme: str, courant: str,
             wall: float, rc: int, clen: float) -> Result:
    log = (case.root / "log.granularSegregationFoam").read_text()
    msg = ""
    m = _FATAL.search(log)
    if m:
        msg = " ".join(m.group(1).split())[:160]
    hist = V.log_history(case)
    f0 = case.read_field("f.fines", "0")
    c0 = case.read_field("f.coarse", "0")
    nan_in_log = bool(re.search(r"\bnan\b|\binf\b", log, re.I))
    finished = rc == 0
    if hist:
        mins = min(hist["min.fines"].min(), hist["min.coarse"].min())
        over = hist["fmax"].max() - F_MAX
        mass = max(np.abs(hist[f"mass.{s}"] - hist[f"mass.{s}"][0]).max()
                   / hist[f"mass.{s}"][0] for s in ("fines", "coarse"))
        steps = len(hist["fmax"])
        new_ext = (hist["max.fines"].max() > f0.max() + 1e-9
                   or hist["min.fines"].min() < f0.min() - 1e-9
                   or hist["max.coarse"].max() > c0.max() + 1e-9
                   or hist["min.coarse"].min() < c0.min() - 1e-9)
    else:
        mins, over, mass, steps, new_ext = np.nan, np.nan, np.nan, 0, True
    finite = not nan_in_log and bool(np.isfinite([mins, over, mass]).all())
    width = exact_error = np.nan
    if finished and scene in ("pocket", "step"):
        f = case.read_field("f.fines")
        lo, hi = sorted((f0.min(), f0.max()))
        a, b = lo + 0.1 * (hi - lo), lo + 0.9 * (hi - lo)
        vol = case.cell_volumes()
        depth = meshes._depth(case)
        h = meshes.mesh_size(case, mesh)
        if not meshes.is_planar(mesh):
            h = float(np.sqrt(vol.sum() / depth / vol.size))
        mid = (f > a) & (f < b)
        width = float(vol[mid].sum() / depth / clen / h)
        # pocket and step: the exact answer is the initial field (the
        # pocket is bounded by a closed streamline)
        exact_error = float(np.sum(np.abs(f - f0) * vol) / np.sum(np.abs(f0) * vol))
    return Result(
        mesh=mesh, scene=scene, scheme=scheme, courant=courant,
        cells=case.n_cells(), finished=finished, finite=finite,
        bounded=bool(finite and mins >= -1e-12 and over <= 1e-9),
        noNewExtrema=bool(finite and not new_ext) if scene in ("pocket", "step") else True,
        conserved=bool(finite and mass <= 1e-10),
        widthCells=width, errorToExact=exact_error, changeToReference=float("nan"), minF=float(mins), maxFminusFMax=float(over),
        massError=float(mass), steps=steps, wall=wall, message=msg)


def grade(r: Result) -> int:
    """0 all good, 1 new extrema within bounds, 2 unbounded or not
    conserved, 3 stopped or non-finite."""
    if not (r.finished and r.finite):
        return 3
    if not (r.bounded and r.conserved):
        return 2
    return 0 if r.noNewExtrema else 1


def heatmap(path: Path, results: list[Result], mesh_list, scene_list) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import ListedColormap

    cols = [(s, c) for s in SCHEMES for c in COURANT]
    rows = [(sc, m) for sc in scene_list for m in mesh_list]
    Z = np.full((len(rows), len(cols)), np.nan)
    txt = {}
    for r in results:
        i = rows.index((r.scene, r.mesh))
        j = cols.index((r.scheme, r.courant))
        Z[i, j] = grade(r)
        if np.isfinite(r.widthCells):
            txt[i, j] = f"{r.widthCells:.1f}"
    cmap = ListedColormap(["#4caf50", "#ffd54f", "#ff8a65", "#d32f2f"])
    fig, ax = plt.subplots(figsize=(0.75 * len(cols) + 4, 0.62 * len(rows) + 4.5))
    ax.imshow(Z, cmap=cmap, vmin=-0.5, vmax=3.5, aspect="auto")
    for (i, j), t in txt.items():
        ax.text(j, i, t, ha="center", va="center", fontsize=9)
    ax.set_xticks(range(len(cols)))
    ax.set_xticklabels([f"{s}\nCo {c}" for s, c in cols], rotation=90, fontsize=10)
    ax.set_yticks(range(len(rows)))
    ax.set_yticklabels([f"{sc} / {m}" for sc, m in rows], fontsize=11)
    for k in range(1, len(SCHEMES)):
        ax.axvline(k * len(COURANT) - 0.5, color="k", lw=0.8)
    for k in range(1, len(scene_list)):
        ax.axhline(k * len(mesh_list) - 0.5, color="k", lw=0.8)
    handles = [plt.Rectangle((0, 0), 1, 1, color=cmap(k)) for k in range(4)]
    ax.legend(handles, ["bounded, conservative, finite", "new extrema inside bounds",
                        "unbounded or mass lost", "stopped / non-finite"],
              loc="upper center", bbox_to_anchor=(0.5, -0.28), ncol=4, fontsize=12)
    ax.set_title("Stability map (numbers: interface width in cells, 10-90 %)",
                 fontsize=14)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def table(results: list[Result]) -> str:
    head = ("| mesh | scene | scheme | Co | cells | finished | finite | bounded "
            "| no new extrema | conserved | width [cells] | min f_i | max f - fMax "
            "| mass error | steps | wall [s] | message |\n"
            "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n")
    yn = {True: "yes", False: "**no**"}
    lines = [f"| {r.mesh} | {r.scene} | {r.scheme} | {r.courant} | {r.cells} | "
             f"{yn[r.finished]} | {yn[r.finite]} | {yn[r.bounded]} | "
             f"{yn[r.noNewExtrema]} | {yn[r.conserved]} | "
             f"{'' if not np.isfinite(r.widthCells) else f'{r.widthCells:.2f}'} | "
             f"{r.minF:.1e} | {r.maxFminusFMax:.1e} | {r.massError:.1e} | "
             f"{r.steps} | {r.wall:.1f} | {r.message} |" for r in results]
    return head + "\n".join(lines) + "\n"


def summary(results: list[Result]) -> str:
    """Counts of the classes per Courant setting and scheme, the widths of
    the default scheme, and the runs that did not pass."""
    names = ["pass", "new extrema", "unbounded/mass", "stopped"]
    out = ["| Co | scheme | " + " | ".join(names) + " |",
           "|---|---|" + "---|" * len(names)]
    for c in COURANT:
        for sch in SCHEMES:
            g = [grade(r) for r in results if r.courant == c and r.scheme == sch]
            if g:
                out.append(f"| {c} | {sch} | " + " | ".join(str(g.count(k)) for k in range(4)) + " |")
    out.append("")
    out.append("Interface width in cells (10-90 %), default scheme, by mesh and Co:")
    out.append("")
    meshes_ = list(dict.fromkeys(r.mesh for r in results))
    out.append("| scene | mesh | " + " | ".join(COURANT) + " |")
    out.append("|---|---|" + "---|" * len(COURANT))
    for sc in ("pocket", "step"):
        for m in meshes_:
            w = {r.courant: r.widthCells for r in results
                 if r.scene == sc and r.mesh == m and r.scheme == DEFAULT_SCHEME}
            if w:
                out.append(f"| {sc} | {m} | " + " | ".join(
                    f"{w[c]:.2f}" if c in w and np.isfinite(w[c]) else "-" for c in COURANT) + " |")
    out.append("")
    out.append("Accuracy, default scheme, median over the mesh types [largest]: pocket "
               "and step the L1 error to the exact answer (the initial field), "
               "emptying and stagnation the L1 change to the Co 0.25 run "
               "(both over the fines inventory):")
    out.append("")
    out.append("| Co | pocket | step | emptying | stagnation |")
    out.append("|---|---|---|---|---|")
    for c in COURANT:
        cells = []
        for sc in SCENES:
            key = "errorToExact" if sc in ("pocket", "step") else "changeToReference"
            v = [getattr(r, key) for r in results if r.courant == c and r.scene == sc
                 and r.scheme == DEFAULT_SCHEME and np.isfinite(getattr(r, key))]
            cells.append(f"{np.median(v):.3f} [{max(v):.3f}]" if v else "-")
        if any(x != "-" for x in cells):
            out.append(f"| {c} | " + " | ".join(cells) + " |")
    out.append("")
    bad = [r for r in results if grade(r)]
    out.append(f"Runs that did not pass: {len(bad)} of {len(results)}.")
    for r in bad:
        out.append(f"- {r.mesh} / {r.scene} / {r.scheme} / Co {r.courant}: "
                   f"{names[grade(r)]}; min f_i {r.minF:.2e}, max f - fMax "
                   f"{r.maxFminusFMax:.2e}; {r.message[:110]}")
    return "\n".join(out) + "\n"


def cost_study(out: Path, work: Path, n: int, scenes, clen: float) -> None:
    """Wall time against the answer's change to the Co 0.25 run, explicit
    sub-cycled and semi-implicit, on the hexahedral mesh at n x n cells
    (cost.csv, cost.md, cost.png)."""
    rows = []
    for scene in scenes:
        ref, rate = None, None
        for courant in COST:
            tag = re.sub(r"[^A-Za-z0-9.]+", "", f"cost{n}_{scene}_{courant}")
            case = build(work / tag, "hex", scene, DEFAULT_SCHEME, courant, rate, n)
            t1 = time.perf_counter()
            proc = case.run("granularSegregationFoam", check=False)
            wall = time.perf_counter() - t1
            r = classify(case, "hex", scene, DEFAULT_SCHEME, courant, wall,
                         proc.returncode, clen)
            if ref is None:
                ref, rate = case, courant_rate(case, 1e-5)
            elif r.finished:
                r.changeToReference = answer_change(case, ref)
            subs = [int(k) for k in re.findall(r"^Species transport: (\d+) sub-cycles",
                                               proc.stdout, re.M)]
            rows.append(dict(scene=scene, courant=courant, cells=r.cells, steps=r.steps,
                             subSteps=r.steps + sum(k - 1 for k in subs), wall=wall,
                             grade=grade(r), errorToExact=r.errorToExact,
                             changeToReference=r.changeToReference,
                             minF=r.minF, maxFminusFMax=r.maxFminusFMax,
                             massError=r.massError))
            print(f"cost {scene:10s} Co {courant:18s} steps {r.steps:5d} wall {wall:7.2f} s "
                  f"change {r.changeToReference:.2e} grade {grade(r)}", flush=True)
    with open(out / "cost.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    cost_outputs(out, rows, n, scenes)


def cost_outputs(out: Path, rows: list[dict], n: int, scenes) -> None:
    """cost.md and cost.png of the cost study's rows."""
    lines = ["| scene | Co | steps | transport sub-steps | wall [s] | error to exact | "
             "change to Co 0.25 | class |", "|---|---|---|---|---|---|---|---|"]
    names = ["pass", "new extrema", "unbounded/mass", "stopped"]
    for r in rows:
        ch = r["changeToReference"]
        ex = r["errorToExact"]
        lines.append(f"| {r['scene']} | {r['courant']} | {r['steps']} | {r['subSteps']} | "
                     f"{r['wall']:.2f} | {'' if not np.isfinite(ex) else f'{ex:.2e}'} | "
                     f"{'' if not np.isfinite(ch) else f'{ch:.2e}'} | "
                     f"{names[r['grade']]} |")
    (out / "cost.md").write_text("\n".join(lines) + "\n")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(scenes), figsize=(4.2 * len(scenes), 4), squeeze=False)
    for ax, scene in zip(axes[0], scenes):
        key = "errorToExact" if scene in ("pocket", "step") else "changeToReference"
        for semi, mk, lab in ((False, "o-", "explicit, sub-cycled"),
                              (True, "s--", "semi-implicit")):
            pts = [(r["wall"], r[key], r["courant"]) for r in rows
                   if r["scene"] == scene and r["courant"] != REFERENCE_CO
                   and COST[r["courant"]][2] == semi and np.isfinite(r[key])]
            if pts:
                x, y, c = zip(*pts)
                ax.loglog(x, y, mk, label=lab)
                for xi, yi, ci in pts:
                    ax.annotate(ci.split(",")[0], (xi, yi), fontsize=8,
                                xytext=(3, 3), textcoords="offset points")
        ref = [r for r in rows if r["scene"] == scene and r["courant"] == REFERENCE_CO]
        if ref and np.isfinite(ref[0][key]):
            ax.loglog([ref[0]["wall"]], [ref[0][key]], "k*", ms=10,
                      label=f"explicit Co {REFERENCE_CO}")
        elif ref:
            ax.axvline(ref[0]["wall"], color="grey", lw=0.8, ls=":",
                       label=f"explicit Co {REFERENCE_CO} (reference)")
        ax.set_title(f"{scene} ({n} x {n} cells)")
        ax.set_xlabel("wall time [s]")
        ax.set_ylabel("L1 error of f.fines to exact" if key == "errorToExact"
                      else "L1 change of f.fines to Co 0.25")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "cost.png", dpi=110)
    plt.close(fig)


def write_outputs(out: Path, results: list[Result], mesh_list, scene_list) -> None:
    (out / "table.md").write_text(table(results))
    (out / "summary.md").write_text(summary(results))
    heatmap(out / "stabilityMap.png", results, mesh_list, scene_list)


def read_results(path: Path) -> list[Result]:
    """The runs of a stability.csv (a column missing in an older file: nan)."""
    types = {f.name: f.type for f in fields(Result)}
    out = []
    for row in csv.DictReader(open(path)):
        kw = {}
        for name, typ in types.items():
            v = row.get(name, "nan")
            if typ in (bool, "bool"):
                kw[name] = v == "True"
            elif typ in (int, "int"):
                kw[name] = int(v)
            elif typ in (float, "float"):
                kw[name] = float(v)
            else:
                kw[name] = v
        out.append(Result(**kw))
    return out


def merge_results(old: list[Result], new: list[Result]) -> list[Result]:
    """The runs of `new` in place of the same runs (mesh, scene, scheme,
    Courant setting) of `old`, new runs appended; the reference runs of
    `new` dropped (rerun only to start the others from their Courant rate:
    the file's are kept)."""
    def key(r: Result) -> tuple[str, str, str, str]:
        return r.mesh, r.scene, r.scheme, r.courant
    fresh = {key(r): r for r in new if r.courant != REFERENCE_CO}
    return [fresh.pop(key(r), r) for r in old] + list(fresh.values())


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out", type=Path)
    ap.add_argument("--meshes", nargs="*", default=list(MESH_N), choices=list(MESH_N))
    ap.add_argument("--scenes", nargs="*", default=list(SCENES), choices=list(SCENES))
    ap.add_argument("--schemes", nargs="*", default=list(SCHEMES), choices=list(SCHEMES))
    ap.add_argument("--courants", nargs="*", default=list(COURANT), choices=list(COURANT),
                    help="Courant settings (the reference %s always runs)" % REFERENCE_CO)
    ap.add_argument("--work", type=Path, default=None)
    ap.add_argument("--post-only", action="store_true",
                    help="rewrite table.md, summary.md and the map from OUT/stability.csv "
                    "(with --cost N: cost.md and cost.png from OUT/cost.csv)")
    ap.add_argument("--merge", action="store_true",
                    help="replace the runs of the chosen meshes, scenes, schemes and "
                    "Courant settings in OUT/stability.csv, keep the others (the "
                    "reference runs are rerun but kept from the file)")
    ap.add_argument("--cost", type=int, default=None, metavar="N",
                    help="instead of the map: the cost study on the hexahedral mesh "
                    "with N x N cells (explicit sub-cycled against semi-implicit)")
    a = ap.parse_args()
    a.out.mkdir(parents=True, exist_ok=True)
    work = a.work or a.out / "cases"
    clen = contour_length()
    if a.cost and a.post_only:
        rows = []
        for r in csv.DictReader(open(a.out / "cost.csv")):
            rows.append({k: (v if k in ("scene", "courant") else
                             int(v) if k in ("cells", "steps", "subSteps", "grade")
                             else float(v)) for k, v in r.items()})
        cost_outputs(a.out, rows, a.cost, list(dict.fromkeys(r["scene"] for r in rows)))
        return
    if a.cost:
        cost_study(a.out, work, a.cost, a.scenes, clen)
        return
    if a.post_only:
        results = read_results(a.out / "stability.csv")
        write_outputs(a.out, results, list(dict.fromkeys(r.mesh for r in results)),
                      list(dict.fromkeys(r.scene for r in results)))
        return
    results = []
    t0 = time.perf_counter()
    for mesh in a.meshes:
        for scene in a.scenes:
            for scheme in a.schemes:
                # The reference first: its Courant rate sets the first step
                # of the others, so that they run at their Courant number
                # from the start
                order = [REFERENCE_CO] + [c for c in a.courants if c != REFERENCE_CO]
                ref, rate = None, None
                for courant in order:
                    tag = re.sub(r"[^A-Za-z0-9.]+", "", f"{mesh}_{scene}_{scheme}_{courant}")
                    case = build(work / tag, mesh, scene, scheme, courant, rate)
                    t1 = time.perf_counter()
                    proc = case.run("granularSegregationFoam", check=False)
                    wall = time.perf_counter() - t1
                    r = classify(case, mesh, scene, scheme, courant, wall,
                                 proc.returncode, clen)
                    if ref is None:
                        ref, rate = case, courant_rate(case, 1e-5)
                    elif r.finished:
                        r.changeToReference = answer_change(case, ref)
                    results.append(r)
                    print(f"{mesh:7s} {scene:10s} {scheme:20s} Co {courant:18s} "
                          f"grade {grade(r)} width {r.widthCells:.2f} "
                          f"change {r.changeToReference:.1e} "
                          f"min {r.minF:.1e} over {r.maxFminusFMax:.1e} "
                          f"mass {r.massError:.1e} steps {r.steps} {r.message}",
                          flush=True)
    if a.merge:
        results = merge_results(read_results(a.out / "stability.csv"), results)
        a.meshes = list(dict.fromkeys(r.mesh for r in results))
        a.scenes = list(dict.fromkeys(r.scene for r in results))
        a.schemes = list(dict.fromkeys(r.scheme for r in results))
    results.sort(key=lambda r: (a.meshes.index(r.mesh), a.scenes.index(r.scene),
                                a.schemes.index(r.scheme), list(COURANT).index(r.courant)))
    a.courants = [c for c in COURANT if c in a.courants or c == REFERENCE_CO]
    with open(a.out / "stability.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(asdict(results[0])))
        w.writeheader()
        for r in results:
            w.writerow(asdict(r))
    write_outputs(a.out, results, a.meshes, a.scenes)
    print(f"{len(results)} runs in {time.perf_counter() - t0:.0f} s")


if __name__ == "__main__":
    main()
