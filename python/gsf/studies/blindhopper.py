"""The blind prediction of issue 14: the paper's short hopper discharging a
DEM-calibrated mixture, predicted by the continuum with the coefficients of
a gsf.demcalibrate calibration and nothing else.

From the calibration (calibration.json and its material file) it builds
copies of tutorials/shortHopper6040 with
- the species of the material (diameter, density; the fill's volume
  fractions from the mass fractions);
- the fill: level to the top of the 6.3 cm cylinder at the packing of the
  flowing mixture at I -> 0 (phi(I) of the chute cells);
- mu(I) with the fitted mu_s, mu_2, I_0 of the continuum's chute set, the
  full (Newtonian deviatoric) stress, the cap muMax;
- the Coulomb wall (coulombWallFriction) with the wall cell's mu_w;
- the shear-rate closures (shearRateSegregation + shearRateDiffusion) with
  the segregation cells' Cs and CD;
runs the nominal case and the cases at the ends of the calibration
intervals (at least mu_s and Cs), two at a time, and writes into OUT:

- segregationInTime.csv   dischargedFraction,finesMassFraction,finesLow,
                          finesHigh (20 bins; the band is the envelope of
                          the interval-end runs and the nominal)
- segregationInSpace.csv  dischargedFraction,central,annulus (the orifice's
                          disc r < R0/sqrt(2) and the annulus outside it)
- segregationInSpaceBand.csv  the same with the band (Low/High columns)
- discharge.csv           time,dischargedFraction,massRateKgPerS (full hopper)
- freeSurfaceDrop.csv     time,axis,wall: free-surface height above the
                          cylinder-cone switch point (as validation/paper2002)
- freeSurfaceDropBand.csv the same with the band
- variants.csv            one row per run: coefficients, rate, wall time,
                          mass balance, bounds
- summary.json            dischargeRateKgPerS (full hopper, 10-90 %
                          discharged), wallTimeS (the nominal run),
                          calibrationWallTimeS (the DEM cells)
- PNGs of the above.

Usage: gsf blindhopper CALIBRATION_JSON OUT [--work DIR] [--cell 0.0025]
       [--refine-orifice N] [--max-dt 1e-4] [--variants nominal musLow ...] [--jobs 2]
       [--post-only] [--prepare] [--reuse]
"""
from __future__ import annotations

import argparse
import json
import math
import re
import subprocess
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

from gsf.case import dictedit
from gsf.case.foamcase import PROJECT, Case, copy_inputs, foam_env
from gsf.demcalibrate import material as materials
from gsf.mesh.hopper import FULL_SCALE, Hopper
from gsf.post.discharge import measured_rate, read_discharge, segregation_in_time
from gsf.post.paper2002 import segregation_in_space, surface_profiles, write_csv

TUTORIAL = PROJECT / "tutorials" / "shortHopper6040"

#: the runs: name -> (coefficient, which end of its interval)
VARIANTS = {
    "nominal": (None, None),
    "musLow": ("mus", 0), "musHigh": ("mus", 1),
    "CsLow": ("Cs", 0), "CsHigh": ("Cs", 1),
    "CDLow": ("CD", 0), "CDHigh": ("CD", 1),
    "muWLow": ("muW", 0), "muWHigh": ("muW", 1),
}
DEFAULT_VARIANTS = list(VARIANTS)


class CalibrationError(ValueError):
    """A calibration.json that cannot drive a prediction (names the file
    and the key)."""


def _need(d: dict, key: str, where: str, src: Path):
    if not isinstance(d, dict) or key not in d or d[key] is None:
        raise CalibrationError(f"{src}: no '{where}{key}' (run gsf demcalibrate "
                               f"with the chute, wall and segregation cells)")
    return d[key]


def coefficients(cal_path: Path) -> dict:
    """The prediction's inputs from a calibration.json: each coefficient
    with its 95 % interval, the fill's packing, the material."""
    cal_path = Path(cal_path)
    try:
        cal = json.loads(cal_path.read_text())
    except (OSError, json.JSONDecodeError) as e:
        raise CalibrationError(f"{cal_path}: {e}") from None
    cont = _need(cal, "continuum", "", cal_path)
    seg = _need(cal, "segregation", "", cal_path)
    wall = _need(cal, "wall", "", cal_path)
    cset = _need(cont, "set", "continuum.", cal_path)
    chute = _need(_need(cal, "chute", "", cal_path), cset, "chute.", cal_path)
    phi = _need(chute, "phi", f"chute.{cset}.", cal_path)
    out = {
        "mus": (_need(cont, "mus", "continuum.", cal_path),
                _need(_need(cont, "intervals", "continuum.", cal_path), "mus",
                      "continuum.intervals.", cal_path)),
        "mu2": (_need(cont, "mu2", "continuum.", cal_path), None),
        "I0": (_need(cont, "I0", "continuum.", cal_path), None),
        "Cs": (_need(seg, "Cs", "segregation.", cal_path),
               _need(seg, "CsInterval", "segregation.", cal_path)),
        "CD": (_need(seg, "CD", "segregation.", cal_path),
               _need(seg, "CDInterval", "segregation.", cal_path)),
        "muW": (_need(wall, "muW", "wall.", cal_path),
                _need(wall, "interval", "wall.", cal_path)),
        "fill": _need(phi, "phiMax", f"chute.{cset}.phi.", cal_path),
        "continuumSet": cset,
        "calibrationWallTimeS": _need(cal, "wallTimeS", "", cal_path),
        "materialName": cal.get("material", ""),
    }
    for k in ("mus", "Cs", "CD", "muW"):
        v, (lo, hi) = out[k]
        if not (lo <= v <= hi):
            raise CalibrationError(f"{cal_path}: {k} = {v} outside its interval [{lo}, {hi}]")
    if out["mu2"][0] <= out["mus"][1][1]:
        raise CalibrationError(f"{cal_path}: continuum.mu2 = {out['mu2'][0]} is not above "
                               f"the upper end of mu_s' interval")
    mfile = Path(_need(cal, "materialFile", "", cal_path))
    if not mfile.is_absolute():
        cands = [PROJECT / mfile, cal_path.parent / mfile, cal_path.parent / mfile.name]
        mfile = next((c for c in cands if c.is_file()), cands[0])
    out["material"] = materials.load(mfile)
    out["materialFile"] = mfile
    return out


def variant_values(coef: dict, name: str) -> dict:
    """Coefficients of one run: the nominal values, one of them at an end of
    its interval (mu_s alone: mu_2 and I_0 kept)."""
    if name not in VARIANTS:
        raise CalibrationError(f"unknown variant {name} (one of {', '.join(VARIANTS)})")
    vals = {k: coef[k][0] for k in ("mus", "mu2", "I0", "Cs", "CD", "muW")}
    key, end = VARIANTS[name]
    if key is not None:
        vals[key] = coef[key][1][end]
    return vals


GP = """\
// The blind prediction of issue 14 (gsf blindhopper): every coefficient from
// the DEM calibration {cal} (material '{mat}'), run '{variant}'

species         ({names});
strictKeywords  yes;

{species}
air             {{ rho 1.2; mu 1.8e-5; }}

// the fill is at the packing of the flowing mixture at I -> 0 ({fill:.4g});
// fMax only bounds the checks here (the shear-rate closures leave f unchanged)
fMax            {fmax:.4g};
solidsThreshold 1e-3;

// mu(I) solves the full deviatoric stress (validation/silo/report.md)
viscousStress   full;

granularViscosity
{{
    model       muI;
    muICoeffs
    {{
        mus     {mus:.6g};    // 95 % [{mus_lo:.4g}, {mus_hi:.4g}]
        mu2     {mu2:.6g};
        I0      {I0:.6g};
        muMax   {muMax:g};    // cap for vanishing shear rate (the default)
    }}
}}

segregationFlux
{{
    model       composite;
    compositeCoeffs {{ mechanisms (shearRateSegregation shearRateDiffusion); }}
    shearRateSegregationCoeffs {{ Cs {Cs:.6g}; }}    // 95 % [{Cs_lo:.4g}, {Cs_hi:.4g}]
    shearRateDiffusionCoeffs   {{ CD {CD:.6g}; }}    // 95 % [{CD_lo:.4g}, {CD_hi:.4g}]
}}
"""

SETFIELDS = """\
// Fill the hopper to the top of its 6.3 cm cylinder (z = cone height + 0.063)
// with the calibrated mixture at f = {fill:.4g}, well mixed; air above.

defaultFieldValues
(
{defaults}
);

regions
(
    boxToCell
    {{
        box (-1 -1 -1) (1 1 {ztop:.6f});
        fieldValues
        (
{values}
        );
    }}
);
"""


def prepare(dst: Path, coef: dict, variant: str, cell: float, max_dt: float,
            mu_max: float = 100.0, cal_name: str = "calibration.json") -> dict:
    """Write one run's case (a copy of the tutorial's inputs); returns its
    coefficients."""
    vals = variant_values(coef, variant)
    mat = coef["material"]
    copy_inputs(TUTORIAL, dst)
    fill = float(coef["fill"])
    fmax = max(0.6, round(fill + 0.005, 3))
    vf = mat.volume_fractions()
    names = [s.name for s in mat.species]
    # the fields: one f.<species> per species of the material
    template = (dst / "0.orig" / "f.fines").read_text()
    for p in (dst / "0.orig").glob("f.*"):
        p.unlink()
    for n in names:
        (dst / "0.orig" / f"f.{n}").write_text(template.replace("f.fines", f"f.{n}"))
    species = "\n".join(f"{s.name:<15} {{ d {s.diameter:g}; rho {s.density:g}; }}"
                        for s in mat.species)
    (dst / "constant" / "granularProperties").write_text(
        case_header("constant", "granularProperties") + GP.format(
            cal=cal_name, mat=mat.name, variant=variant, names=" ".join(names),
            species=species, fill=fill, fmax=fmax, muMax=mu_max,
            mus=vals["mus"], mus_lo=coef["mus"][1][0], mus_hi=coef["mus"][1][1],
            mu2=vals["mu2"], I0=vals["I0"],
            Cs=vals["Cs"], Cs_lo=coef["Cs"][1][0], Cs_hi=coef["Cs"][1][1],
            CD=vals["CD"], CD_lo=coef["CD"][1][0], CD_hi=coef["CD"][1][1]))
    h = Hopper()
    (dst / "system" / "setFieldsDict").write_text(
        case_header("system", "setFieldsDict") + SETFIELDS.format(
            fill=fill, ztop=h.cone_height + h.cylinder_height,
            defaults="\n".join(f"    volScalarFieldValue f.{n} 0" for n in names),
            values="\n".join(f"            volScalarFieldValue f.{n} {fill * v:.6g}"
                             for n, v in zip(names, vf))))
    u = dst / "0.orig" / "U"
    u.write_text(dictedit.set_entry(u.read_text(), "boundaryField/walls/muW",
                                    f"{vals['muW']:.6g}").replace(
        "// glass on steel, order of magnitude", "// the DEM wall cell"))
    fv = dst / "system" / "fvSolution"
    text = fv.read_text()
    if "fCompression    0.452;" not in text:
        raise RuntimeError(f"{TUTORIAL}/system/fvSolution: no 'fCompression    0.452;' to set")
    fv.write_text(text.replace("fCompression    0.452;", f"fCompression    {fill:.6g};"))
    cd = dst / "system" / "controlDict"
    text = cd.read_text()
    r0 = 0.5 * h.orifice_diameter
    for path, value in (("maxDeltaT", f"{max_dt:g}"), ("deltaT", f"{min(1e-4, max_dt):g}"),
                        ("endTime", "12"), ("writeInterval", "0.1"),
                        ("functions/discharge/radii", f"({r0 / math.sqrt(2):.7g} {r0:.7g})")):
        text = dictedit.set_entry(text, path, value)
    text = re.sub(r"// segregation in space: the orifice.*?near-wall [^\n]*\n",
                  "// segregation in space: the orifice's disc r < R0/sqrt(2) and the\n"
                  "        // annulus outside it\n", text, flags=re.S)
    cd.write_text(text)
    return vals


def case_header(loc: str, obj: str) -> str:
    return ("FoamFile\n{\n    version     2.0;\n    format      ascii;\n"
            f"    class       dictionary;\n    location    \"{loc}\";\n"
            f"    object      {obj};\n}}\n\n")


def run(case: Path, cell: float, refine: float = 1.0) -> float:
    """./Allrun -cell CELL [-refineOrifice N] in the case; its wall time [s]."""
    t0 = time.perf_counter()
    opts = ["-cell", f"{cell:g}"] + (["-refineOrifice", f"{refine:g}"] if refine != 1 else [])
    with open(case / "log.Allrun", "w") as log:
        proc = subprocess.run(["./Allrun", *opts], cwd=case,
                              env=dict(foam_env(), PWD=str(case)),
                              stdout=log, stderr=subprocess.STDOUT)
    wall = time.perf_counter() - t0
    if proc.returncode != 0:
        raise RuntimeError(f"{case}: Allrun failed (see {case}/log.Allrun and log.*)")
    (case / "wallTime").write_text(f"{wall:.3f}\n")
    return wall


# -- post-processing ----------------------------------------------------------

def rate_series(table: dict, dt: float = 0.05) -> np.ndarray:
    """(time, dischargedFraction, massRateKgPerS) every dt: the slope of the
    cumulative outflow of the full hopper over dt."""
    out = sum(v for k, v in table.items() if k.startswith("out.") and k.count(".") == 2)
    t, frac = table["time"], table["dischargedFraction"]
    grid = np.arange(0.0, t[-1] + 0.5 * dt, dt)
    m = np.interp(grid, t, out) * FULL_SCALE
    rate = np.gradient(m, grid)
    return np.column_stack([grid, np.interp(grid, t, frac), rate])


def bounds(case: Case, names: list[str]) -> tuple[float, float]:
    """Smallest species fraction and largest solids fraction over the
    written times."""
    lo, hi = math.inf, -math.inf
    for t in case.times():
        try:
            fs = [case.read_field(f"f.{n}", t) for n in names]
        except FileNotFoundError:
            continue
        lo = min(lo, min(float(f.min()) for f in fs))
        hi = max(hi, float(sum(fs).max()))
    return lo, hi


def analyse(case_dir: Path, coef: dict, fill: float) -> dict:
    """Every output of one run."""
    table = read_discharge(case_dir)
    mat = coef["material"]
    fines = min(mat.species, key=lambda s: s.diameter).name
    names = [s.name for s in mat.species]
    x, y = segregation_in_time(table, fines, 20)
    _, _, cols = segregation_in_space(table, bins=20)
    case = Case(case_dir)
    rc, profiles = surface_profiles(case, Hopper(), nbins=10, threshold=0.5 * fill)

    def wall_height(hs):
        fin = np.nonzero(np.isfinite(hs))[0]
        return hs[fin[-1]] if len(fin) else np.nan

    drop = np.array([(t, hs[0], wall_height(hs)) for t, hs in profiles], dtype=float)
    lo, hi = bounds(case, names)
    wt = case_dir / "wallTime"
    return {
        "x": x, "inTime": y, "space": cols, "drop": drop,
        "rates": rate_series(table),
        "rate": measured_rate(table, 0.1, 0.9) * FULL_SCALE,
        "wallTimeS": float(wt.read_text()) if wt.exists() else math.nan,
        "endTime": float(table["time"][-1]),
        "discharged": float(table["dischargedFraction"][-1]),
        "maxBalanceError": float(np.abs(table["balanceError"]).max()),
        "minSpecies": lo, "maxSolids": hi,
    }


def envelope(arrays: list[np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """Per point, the smallest and largest of the runs (NaN where none has
    a value)."""
    import warnings
    a = np.vstack(arrays)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)     # all-NaN columns
        return np.nanmin(a, axis=0), np.nanmax(a, axis=0)


def drop_on(drop: np.ndarray, times: np.ndarray, col: int) -> np.ndarray:
    """A run's free-surface height at the nominal run's times (NaN outside
    its own record)."""
    if not len(drop):
        return np.full(times.shape, np.nan)
    ok = np.isfinite(drop[:, col])
    t, z = drop[ok, 0], drop[ok, col]
    if not len(t):
        return np.full(times.shape, np.nan)
    v = np.interp(times, t, z)
    v[(times < t[0]) | (times > t[-1])] = np.nan
    return v


def write_outputs(out: Path, res: dict, coef: dict, vals: dict) -> dict:
    nom = res["nominal"]
    others = list(res.values())
    out.mkdir(parents=True, exist_ok=True)
    lo, hi = envelope([r["inTime"] for r in others])
    write_csv(out / "segregationInTime.csv",
              "dischargedFraction,finesMassFraction,finesLow,finesHigh",
              zip(nom["x"], nom["inTime"], lo, hi))
    central, annulus = nom["space"][0], nom["space"][1]
    write_csv(out / "segregationInSpace.csv", "dischargedFraction,central,annulus",
              zip(nom["x"], central, annulus))
    clo, chi = envelope([r["space"][0] for r in others])
    alo, ahi = envelope([r["space"][1] for r in others])
    write_csv(out / "segregationInSpaceBand.csv",
              "dischargedFraction,central,centralLow,centralHigh,annulus,annulusLow,annulusHigh",
              zip(nom["x"], central, clo, chi, annulus, alo, ahi))
    write_csv(out / "discharge.csv", "time,dischargedFraction,massRateKgPerS", nom["rates"])
    d = nom["drop"]
    write_csv(out / "freeSurfaceDrop.csv", "time,axis,wall", d)
    tt = d[:, 0] if len(d) else np.zeros(0)
    axl, axh = envelope([drop_on(r["drop"], tt, 1) for r in others])
    wll, wlh = envelope([drop_on(r["drop"], tt, 2) for r in others])
    write_csv(out / "freeSurfaceDropBand.csv",
              "time,axis,axisLow,axisHigh,wall,wallLow,wallHigh",
              zip(tt, d[:, 1] if len(d) else tt, axl, axh, d[:, 2] if len(d) else tt, wll, wlh))
    cols = ["variant", "mus", "mu2", "I0", "Cs", "CD", "muW", "dischargeRateKgPerS",
            "lastBinFines", "endTimeS", "dischargedFraction", "wallTimeS",
            "maxBalanceError", "minSpeciesFraction", "maxSolidsFraction"]
    with (out / "variants.csv").open("w") as fh:
        fh.write(",".join(cols) + "\n")
        for name, r in res.items():
            v = vals[name]
            row = [v["mus"], v["mu2"], v["I0"], v["Cs"], v["CD"], v["muW"], r["rate"],
                   r["inTime"][-1], r["endTime"], r["discharged"], r["wallTimeS"],
                   r["maxBalanceError"], r["minSpecies"], r["maxSolids"]]
            fh.write(name + "," + ",".join(f"{x:.6g}" for x in row) + "\n")
    summary = {
        "dischargeRateKgPerS": nom["rate"],
        "wallTimeS": nom["wallTimeS"],
        "calibrationWallTimeS": float(coef["calibrationWallTimeS"]),
    }
    (out / "summary.json").write_text(json.dumps(summary, indent=1) + "\n")
    plots(out, res)
    return summary


def plots(out: Path, res: dict) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    nom = res["nominal"]
    others = list(res.values())
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11.5, 4))
    lo, hi = envelope([r["inTime"] for r in others])
    a1.fill_between(nom["x"], lo, hi, color="C0", alpha=0.25, label="calibration band")
    for name, r in res.items():
        if name != "nominal":
            a1.plot(r["x"], r["inTime"], "-", lw=0.8, alpha=0.7, label=name)
    a1.plot(nom["x"], nom["inTime"], "ko-", ms=4, label="nominal")
    a1.set_title("Outflow fines mass fraction (blind prediction)")
    for k, (lab, st) in enumerate((("central r < R0/sqrt(2)", "o-"), ("annulus", "s-"))):
        l2, h2 = envelope([r["space"][k] for r in others])
        a2.fill_between(nom["x"], l2, h2, color=f"C{k}", alpha=0.25)
        a2.plot(nom["x"], nom["space"][k], st, color=f"C{k}", ms=4, label=lab)
    a2.set_title("Orifice disc and annulus (nominal, band)")
    for a in (a1, a2):
        a.set_xlabel("fraction of the initial inventory discharged [-]")
        a.set_ylabel("fines mass fraction [-]")
        a.axhline(0.6, color="grey", lw=0.8)
        a.grid(alpha=0.3)
        a.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "segregation.png", dpi=110)
    plt.close(fig)

    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11.5, 4))
    for name, r in res.items():
        st = "k-" if name == "nominal" else "-"
        a1.plot(r["rates"][:, 0], r["rates"][:, 2], st, lw=1.5 if name == "nominal" else 0.8,
                label=f"{name} ({r['rate']:.3f} kg/s)")
        d = r["drop"]
        if len(d):
            a2.plot(d[:, 0], d[:, 1] * 1e2, st, lw=1.5 if name == "nominal" else 0.8,
                    label=f"{name} axis")
            a2.plot(d[:, 0], d[:, 2] * 1e2, "--", color=a2.lines[-1].get_color(),
                    lw=1.5 if name == "nominal" else 0.8)
    a1.set_xlabel("time [s]"); a1.set_ylabel("mass rate, full hopper [kg/s]")
    a1.set_title("Discharge rate (10-90 % rate in the legend)")
    a2.set_xlabel("time [s]")
    a2.set_ylabel("free surface above the switch point [cm]")
    a2.set_title("Free surface: axis (solid) and wall (dashed)")
    a2.axhline(0, color="k", lw=0.8)
    for a in (a1, a2):
        a.grid(alpha=0.3); a.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "discharge.png", dpi=110)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("calibration", type=Path, help="calibration.json of gsf demcalibrate")
    ap.add_argument("out", type=Path, help="output folder (the CSVs, PNGs, summary.json)")
    ap.add_argument("--work", type=Path, default=None, help="cases (default OUT/runs)")
    ap.add_argument("--cell", type=float, default=0.0025, help="cell size [m]")
    ap.add_argument("--refine-orifice", type=float, default=1.0, metavar="N",
                    help="the cone's axial cells graded from CELL/N at the orifice "
                         "(tutorials/shortHopper6040 -refineOrifice)")
    ap.add_argument("--max-dt", type=float, default=1e-4,
                    help="maxDeltaT [s]: below 0.25 rho dx^2/eta of the flowing zone "
                         "(validation/silo/report.md)")
    ap.add_argument("--mu-max", type=float, default=100.0, help="muI cap [Pa s]")
    ap.add_argument("--variants", nargs="+", default=DEFAULT_VARIANTS,
                    choices=list(VARIANTS))
    ap.add_argument("--jobs", type=int, default=2, help="runs at once")
    ap.add_argument("--prepare", action="store_true", help="write the cases only")
    ap.add_argument("--reuse", action="store_true",
                    help="keep a finished run whose inputs (coefficients, cell, "
                         "maxDeltaT, cap) are those of this call")
    ap.add_argument("--post-only", action="store_true", help="analyse existing runs")
    a = ap.parse_args(argv)
    if "nominal" not in a.variants:
        ap.error("--variants must include nominal")
    try:
        coef = coefficients(a.calibration)
    except (CalibrationError, materials.MaterialError) as e:
        raise SystemExit(f"gsf blindhopper: {e}")
    work = a.work or a.out / "runs"
    vals, todo = {}, []
    for v in a.variants:
        vals[v] = variant_values(coef, v)
        inputs = {"values": vals[v], "cell": a.cell, "maxDeltaT": a.max_dt,
                  "muMax": a.mu_max}
        if a.refine_orifice != 1:
            inputs["refineOrifice"] = a.refine_orifice
        key = json.dumps(inputs, sort_keys=True)
        done = work / v / "wallTime"
        stamp = work / v / "inputs.json"
        if a.post_only or (a.reuse and done.exists() and stamp.exists()
                           and stamp.read_text() == key):
            continue
        prepare(work / v, coef, v, a.cell, a.max_dt, a.mu_max, cal_name=str(a.calibration))
        stamp.write_text(key)
        todo.append(v)
    if a.prepare:
        print(f"wrote {len(vals)} case(s) in {work}")
        return 0
    if not a.post_only:
        t0 = time.perf_counter()

        def one(v):
            w = run(work / v, a.cell, a.refine_orifice)
            print(f"  {v}: {w:.0f} s", flush=True)
            return w

        print(f"running {len(todo)} case(s), {a.jobs} at a time, in {work}"
              f" ({len(vals) - len(todo)} reused)", flush=True)
        with ThreadPoolExecutor(max_workers=a.jobs) as pool:
            list(pool.map(one, todo))
        print(f"all runs: {time.perf_counter() - t0:.0f} s elapsed")
    res = {v: analyse(work / v, coef, float(coef["fill"])) for v in a.variants}
    summary = write_outputs(a.out, res, coef, vals)
    print(json.dumps(summary))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
