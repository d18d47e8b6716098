"""What a calibration writes: calibration.json, the granularProperties
fragment, chute.csv, report.md and its plots."""
from __future__ import annotations

import csv
import json
import time
from pathlib import Path

import numpy as np

from gsf.demcalibrate.fit import mu_of_i


def _iv(fit: dict, key: str) -> str:
    iv = (fit.get("intervals") or {}).get(key)
    return f"95 % [{iv[0]:.4g}, {iv[1]:.4g}]" if iv else "no interval"


def write_csv(path: Path, rows: list[dict]) -> None:
    keys = ["set", "angle", "mu", "I", "Ierr", "Ispread", "phi", "phiErr",
            "depthInD", "meanSpeedOverSqrtGd", "windowDrift", "state",
            "particles", "wallTimeS"]
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, keys, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{r[k]:.6g}" if isinstance(r.get(k), float) else r.get(k))
                        for k in keys})


def _ivs(iv) -> str:
    return f"95 % [{iv[0]:.4g}, {iv[1]:.4g}]" if iv else "no interval"


def fragment(cal: dict) -> str:
    """granularProperties entries of the continuum's set (the mixture), the
    wall friction and the shear-rate closures' coefficients."""
    use = cal["continuum"]["set"]
    lines = [
        "// granularProperties fragment written by gsf.demcalibrate",
        f"// material '{cal['material']}' ({cal['materialFile']}), {cal['date']}",
        "// every value with its 95 % interval; see report.md beside this file",
        ""]
    if use in cal.get("chute", {}):
        fm = cal["chute"][use]["mu"]
        fp = cal["chute"][use]["phi"]
        lines += [
            f"// mu(I): chute cells of the {use} ({fm.get('n', 0)} steady inclinations: "
            + ", ".join(f"{a:g}" for a in cal['chute'][use]['steadyAngles']) + " deg);",
            "// I uses the local volume-weighted mean diameter, as muI does.",
            "granularViscosity",
            "{",
            "    model       muI;",
            "    muICoeffs",
            "    {"]
        if "mus" in fm:
            for k in ("mus", "mu2", "I0"):
                lines.append(f"        {k:<8}{fm[k]:.4g};    // {_iv(fm, k)}")
        else:
            lines.append(f"        // no mu(I) fit: {fm.get('error', '')}")
        lines += ["    }", "}", ""]
        if "phiMax" in fp:
            lines.append(f"// packing of the flowing {use}: phi(I) = {fp['phiMax']:.4g} - "
                         f"{fp['b']:.4g} I (phiMax {_iv(fp, 'phiMax')});")
            lines.append(f"// fMax {fp['phiMax']:.4g};    // if the case's fMax is the "
                         "packing of the flowing bed at I -> 0")
            lines.append("")
    if "segregation" in cal:
        g = cal["segregation"]
        lines += [
            f"// shear-rate closures: {g['cells']} segregation cell(s), {g['method']}, "
            "along the normal to the base",
            "segregationFlux",
            "{",
            "    model       composite;",
            "    compositeCoeffs { mechanisms (shearRateSegregation shearRateDiffusion); }",
            f"    shearRateSegregationCoeffs {{ Cs {g['Cs']:.4g}; }}    // {_ivs(g['CsInterval'])}",
            f"    shearRateDiffusionCoeffs   {{ CD {g['CD']:.4g}; }}    // {_ivs(g['CDInterval'])}",
            "}",
            ""]
    if "wall" in cal:
        w = cal["wall"]
        lines += [
            f"// wall friction (0/U, patch type coulombWallFriction): sheared layer over "
            f"the wall material at {w['loadPa']:.0f} Pa, slip ratio {w['slipRatio']:.2f}",
            f"// muW {w['muW']:.4g};    // {_ivs(w['interval'])}"
            + ("" if w["sliding"] else "  (a lower bound: the layer did not slip)"),
            ""]
    return "\n".join(lines)


def plot(out: Path, cal: dict, rows: list[dict]) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    sets = list(cal["chute"])
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    for k, s in enumerate(sets):
        col = f"C{k}"
        pts = [r for r in rows if r["set"] == s]
        ok = [r for r in pts if r["state"] == "steady"]
        bad = [r for r in pts if r["state"] != "steady" and np.isfinite(r["I"])]
        ax[0].errorbar([r["I"] for r in ok], [r["mu"] for r in ok],
                       xerr=[2 * r["Ierr"] for r in ok], fmt="o", color=col,
                       label=f"{s} (steady)")
        if bad:
            ax[0].plot([r["I"] for r in bad], [r["mu"] for r in bad], "x",
                       color=col, label=f"{s} (not steady, unused)")
        fm = cal["chute"][s]["mu"]
        if "mus" in fm:
            ii = np.logspace(-3, 0.3, 200)
            ax[0].plot(ii, mu_of_i(ii, fm["mus"], fm["mu2"], fm["I0"]), "-",
                       color=col, lw=1)
        ax[1].errorbar([r["I"] for r in ok], [r["phi"] for r in ok],
                       yerr=[2 * r["phiErr"] for r in ok], fmt="o", color=col,
                       label=s)
        fp = cal["chute"][s]["phi"]
        if "phiMax" in fp:
            ii = np.linspace(0, max([r["I"] for r in ok] + [0.1]) * 1.1, 50)
            ax[1].plot(ii, fp["phiMax"] - fp["b"] * ii, "-", color=col, lw=1)
    ax[0].set_xscale("log")
    ax[0].set_xlabel("inertial number I (bulk median)")
    ax[0].set_ylabel("mu = tan(theta)")
    ax[0].legend(fontsize=7)
    ax[0].set_title("mu(I) from the chute cells (error bars: 2 s.e.)")
    ax[1].set_xlabel("inertial number I")
    ax[1].set_ylabel("bulk packing fraction phi")
    ax[1].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "chute_fit.png", dpi=110)
    plt.close(fig)
    # profiles
    fig, ax = plt.subplots(1, 3, figsize=(12, 4), sharey=True)
    for r in rows:
        if "profile" not in r:
            continue
        k = sets.index(r["set"])
        pr = r["profile"]
        z = np.array(pr["z"])
        lab = f"{r['set']} {r['angle']:g}"
        ls = "-" if r["state"] == "steady" else ":"
        ax[0].plot(pr["uOverSqrtGd"], z, ls, color=f"C{k}", lw=0.8, label=lab)
        ax[1].plot(pr["phi"], z, ls, color=f"C{k}", lw=0.8)
        b = np.array(pr["bulk"])
        ax[2].plot(np.array(pr["I"])[b], z[b], ls, color=f"C{k}", lw=0.8)
    ax[0].set_xlabel("u / sqrt(g d)")
    ax[0].set_ylabel("z / d")
    ax[1].set_xlabel("phi")
    ax[2].set_xlabel("I (bulk)")
    ax[2].set_xscale("log")
    ax[0].legend(fontsize=6, ncol=2)
    fig.suptitle("time-averaged profiles of the chute cells (dotted: not steady)")
    fig.tight_layout()
    fig.savefig(out / "chute_profiles.png", dpi=110)
    plt.close(fig)


def report(out: Path, cal: dict, rows: list[dict]) -> None:
    L = [f"# DEM calibration of '{cal['material']}'", "",
         f"Written by `python3 -m gsf.demcalibrate` on {cal['date']} from "
         f"`{cal['materialFile']}` ({cal['ranks']} MPI rank(s) per cell, "
         f"{cal['jobs']} cell(s) at once). Raw LIGGGHTS runs: `runs/` (not in git); "
         "the inputs of every cell are written there beside its dumps.", "",
         "## Chute cells: mu(I) and phi(I)", "",
         "Steady uniform flow down a periodic chute on a rough base: mu = tan(theta) "
         "exactly, p from the weight above, I = gamma_dot d_bar / sqrt(p / rho_s) "
         "(d_bar the local volume-weighted mean diameter), the bulk median between "
         "4 d above the base and 4 d below the surface, its error the standard "
         "error over four time blocks. Cells whose mean speed changes by more "
         "than 5 % over the window (least-squares trend, column drift), or that "
         "stop, are not used.", "",
         "| set | angle | I | s.e. | phi | depth/d | u/sqrt(gd) | drift | state | particles | wall (s) |",
         "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        L.append(f"| {r['set']} | {r['angle']:g} | {r['I']:.4g} | {r['Ierr']:.2g} | "
                 f"{r['phi']:.4f} | {r['depthInD']:.1f} | {r['meanSpeedOverSqrtGd']:.3g} | "
                 f"{100 * r['windowDrift']:+.1f} % | {r['state']} | {r['particles']} | "
                 f"{r['wallTimeS']:.0f} |")
    L += ["", "| set | mu_s | mu_2 | I_0 | phi_max | b | points |", "|---|---|---|---|---|---|---|"]
    for s, c in cal["chute"].items():
        fm, fp = c["mu"], c["phi"]
        def cell(f, k):
            if k not in f:
                return "-"
            iv = (f.get("intervals") or {}).get(k)
            return f"{f[k]:.4g}" + (f" [{iv[0]:.3g}, {iv[1]:.3g}]" if iv else "")
        L.append(f"| {s} | {cell(fm, 'mus')} | {cell(fm, 'mu2')} | {cell(fm, 'I0')} | "
                 f"{cell(fp, 'phiMax')} | {cell(fp, 'b')} | {fm.get('n', 0)} |")
    L += ["", "Intervals are 95 % (Student's t on n - 3 degrees of freedom for mu(I)).",
          f"The continuum uses the fit of the **{cal['continuum']['set']}**: "
          "granularProperties.calibrated.", "",
          "![mu(I) and phi(I)](chute_fit.png)", "",
          "![profiles](chute_profiles.png)", "",
          ]
    for key, title, how in (
            ("segregation", "Segregation and diffusion: segregation cells (used)",
             "A binary chute poured under normal gravity, given a Bagnold profile, "
             "then tilted: while the interior is mixed the centres of mass of the "
             "two sizes part at d(z_l - z_s)/dt = S <gamma_dot> (the shear-rate "
             "model, whatever c); S is that slope over the frames before the "
             "separation reaches a fifth of H / 2, divided by the layer's mean shear "
             "rate; Cs = S / (d_s ln(d_l / d_s)); D from the mean square displacement "
             "normal to the base in the interior, CD = D / (gamma_dot d_bar^2). "
             "Intervals: the regression's or the four time blocks', the wider."),
            ("segregationSteadyWindow",
             "Segregation and diffusion: steady window of the chute cells (for comparison)",
             "From the steady window of the mixture's chute cells, after 400 sqrt(d/g) "
             "of flow (the layer is then mostly segregated: pure fines at the base, "
             "pure coarse at the surface): the small species' velocity normal to the "
             "base relative to the solids' mean in the interior, S the slope of "
             "-(c w + D dc/dz) against gamma_dot c (1 - c).")):
        if key not in cal:
            continue
        g = cal[key]
        if key == "segregation":
            how += "\n\n![separation](segregation_rise.png)"
        L += [f"## {title}", "", how, "",
              "| cell | angle | Cs | 95 % | CD | 95 % |", "|---|---|---|---|---|---|"]
        for r in g["perCell"]:
            L.append(f"| {r['cell']} | {r['angle']:g} | {r['Cs']:.3g} | "
                     f"[{r['CsInterval'][0]:.3g}, {r['CsInterval'][1]:.3g}] | {r['CD']:.3g} | "
                     f"[{r['CDInterval'][0]:.3g}, {r['CDInterval'][1]:.3g}] |")
        L += [f"| **pooled** | | **{g['Cs']:.3g}** | [{g['CsInterval'][0]:.3g}, "
              f"{g['CsInterval'][1]:.3g}] | **{g['CD']:.3g}** | [{g['CDInterval'][0]:.3g}, "
              f"{g['CDInterval'][1]:.3g}] |", ""]
    if "segregation" in cal:
        L += ["Published: Cs about 0.26 for equal densities (Schlick et al. 2015), "
              "CD about 0.042 (Fan et al. 2014).", ""]
    if "wall" in cal:
        w = cal["wall"]
        L += ["## Wall friction (sheared layer over the wall material)", "",
              f"Load {w['loadPa']:.0f} Pa, lid speed {w['speed']:.3g} m/s, "
              f"{w['particles']} grains: mu_w = {w['muW']:.4g}, 95 % "
              f"[{w['interval'][0]:.4g}, {w['interval'][1]:.4g}]; slip ratio "
              f"(lowest 1.5 d over the lid) {w['slipRatio']:.2f}: {w['note']}. "
              f"{w['wallTimeS']:.0f} s.", ""]
    L += ["## Cost", "", "| cell | wall time (s) |", "|---|---|"]
    L += [f"| {k} | {v:.0f} |" for k, v in cal["cellWallTimeS"].items()]
    run = ("the runs re-analysed (--post-only): the wall times are those of the runs"
           if cal.get("postOnly") else f"elapsed {cal['elapsedS']:.0f} s")
    L += ["", f"Total {cal['wallTimeS']:.0f} s of cell wall time ({cal['jobs']} cell(s) "
          f"at once, {cal['ranks']} rank(s) each; {run}).", ""]
    (out / "report.md").write_text("\n".join(L))


def plot_rise(out: Path, rises: list[dict]) -> None:
    """The separation of the centres of mass against time, the fitted part."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5.5, 4))
    for k, r in enumerate(rises):
        t = np.array(r["time"])
        sep = np.array(r["separation"]) * 1e3
        n = r["fitFrames"]
        ax.plot(t, sep, ".", color=f"C{k}", ms=3, label=f"{r['angle']:g} deg")
        ax.plot(t[:n], 1e3 * (r["separationIntercept"] + r["separationRate"] * t[:n]), "-",
                color=f"C{k}",
                lw=1, label=f"slope: Cs {r['Cs']:.3g}")
    ax.set_xlabel("time after the tilt (s)")
    ax.set_ylabel("z_large - z_small (mm)")
    ax.set_title("segregation cells: centres of mass parting")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "segregation_rise.png", dpi=110)
    plt.close(fig)


def write_all(out: Path, cal: dict, rows: list[dict], rises: list[dict] = ()) -> None:
    slim = [{k: v for k, v in r.items() if k not in ("profile", "segregation")}
            for r in rows]
    cal = dict(cal, cells=slim)
    (out / "calibration.json").write_text(json.dumps(cal, indent=1))
    (out / "granularProperties.calibrated").write_text(fragment(cal))
    if rows:
        write_csv(out / "chute.csv", rows)
        plot(out, cal, rows)
    if rises:
        plot_rise(out, list(rises))
    report(out, cal, rows)
