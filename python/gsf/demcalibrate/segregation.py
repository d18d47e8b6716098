"""Segregation and diffusion coefficients from a binary chute cell.

In the steady window of a periodic chute of the mixture (chute.py) the
particles' vertical motion gives, in bins of one mean diameter across the
bulk (4 d above the base to 4 d below the surface):

- the volume share c of the small species among the solids, the shear
  rate gamma_dot = du/dz,
- the mean velocity normal to the base of each species relative to the
  solids' volume-weighted mean, w_s (the percolation velocity of Fan et al.
  2014, J. Fluid Mech. 741, 252, sec. 3),
- the diffusion coefficient normal to the base from the particles' mean
  square displacement, D = [MSD(2 t) - MSD(t)] / (2 t) (the difference
  removes the short ballistic part), t a lag of about 2 / gamma_dot.

The relative flux of the small species is c w_s = -S gamma_dot c (1 - c) -
D dc/dz (the shear-rate model of segregation plus Fickian remixing), so
S is the least-squares slope of -(c w_s + D dc/dz) against gamma_dot c (1 -
c) over the bulk bins, and C_s = S / (d_s ln(d_l / d_s)), C_D = D /
(gamma_dot d_bar^2) (their bulk mean), the coefficients of
``shearRateSegregation`` and ``shearRateDiffusion``.  Intervals are 95 %:
Student's t over four time blocks of the window.

The direction is the normal to the base (the chute's z), not gravity's:
the two differ by the inclination; the continuum's closures act along
gravity.
"""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
from scipy import stats

from gsf.demcalibrate.chute import read_frames


def analyse(case: Path, result: dict) -> dict | None:
    facts = json.loads((case / "cell.json").read_text())
    sp = facts["species"]
    if len(sp) != 2:
        return None
    (n_s, s_s), (n_l, s_l) = sorted(sp.items(), key=lambda kv: kv[1]["diameter"])
    t_s, t_l = s_s["type"], s_l["type"]
    d_s, d_l = s_s["diameter"], s_l["diameter"]
    frames = read_frames(case)
    d = facts["d"]
    dt_frame = facts["dumpEvery"] * facts["dt"]
    h = result["depthInD"] * d
    edges = np.arange(4 * d, h - 4 * d + 1e-12, d)
    if len(edges) < 4:
        return None
    zc = 0.5 * (edges[1:] + edges[:-1])
    nb = len(zc)
    ids0 = frames[0][1][:, 0].astype(int)
    if any(not np.array_equal(f[:, 0].astype(int), ids0) for _, f in frames):
        raise RuntimeError(f"{case}: the frames do not hold the same particles")
    X = np.stack([f for _, f in frames])           # frame, particle, column
    typ = X[0, :, 1].astype(int)
    vol = 4 / 3 * math.pi * X[0, :, 8] ** 3
    z, ux, uz = X[:, :, 4], X[:, :, 5], X[:, :, 7]
    # shear rate of the mixture in the bins, from the window's mean profile
    def profile(sel_frames):
        cs = np.zeros(nb); us = np.zeros(nb); w_rel = np.zeros(nb)
        ux_b = np.zeros(nb)
        for j in range(nb):
            m = (z[sel_frames] >= edges[j]) & (z[sel_frames] < edges[j + 1])
            v = np.broadcast_to(vol, m.shape)
            ts = np.broadcast_to(typ, m.shape)
            vs, vl = (m & (ts == t_s)), (m & (ts == t_l))
            wsum = (v * m).sum()
            cs[j] = (v * vs).sum() / max(wsum, 1e-300)
            uzm = (v * m * uz[sel_frames]).sum() / max(wsum, 1e-300)
            us[j] = uz[sel_frames][vs].mean() if vs.any() else np.nan
            w_rel[j] = us[j] - uzm
            ux_b[j] = (v * m * ux[sel_frames]).sum() / max(wsum, 1e-300)
        return cs, w_rel, ux_b

    # diffusion: MSD normal to the base, by the bin of the start position
    n = len(frames)
    cs0, w0, ux0 = profile(slice(0, n))
    gd_all = np.gradient(ux0, zc)
    gmean = float(np.mean(np.abs(gd_all)))
    lag = max(1, int(round(2.0 / max(gmean, 1e-9) / dt_frame)))
    lag = min(lag, max(1, (n // 4 - 1) // 3))     # three lags fit in a block

    def diffusion(sel):
        lo, hi = sel.start, sel.stop
        dvals = np.zeros(nb)
        for j in range(nb):
            acc1, acc2 = [], []
            for k in range(lo, hi - 2 * lag):
                m = (z[k] >= edges[j]) & (z[k] < edges[j + 1])
                if m.any():
                    acc1.append(((z[k + lag, m] - z[k, m]) ** 2).mean())
                    acc2.append(((z[k + 2 * lag, m] - z[k, m]) ** 2).mean())
            dvals[j] = ((np.mean(acc2) - np.mean(acc1)) / (2 * lag * dt_frame)
                        if acc1 else np.nan)
        return dvals

    blocks = []
    for b in range(4):
        sl = slice(b * n // 4, (b + 1) * n // 4)
        cs, w_rel, uxb = profile(sl)
        dd = diffusion(sl)
        gd = np.abs(np.gradient(uxb, zc))
        dcdz = np.gradient(cs, zc)
        flux = cs * w_rel + dd * dcdz              # the segregation part of the flux
        xx = gd * cs * (1 - cs)
        ok = np.isfinite(flux) & np.isfinite(xx) & (xx > 0)
        S = float(-(flux[ok] * xx[ok]).sum() / (xx[ok] ** 2).sum()) if ok.any() else np.nan
        dbar = cs * d_s + (1 - cs) * d_l
        cd = dd / np.maximum(gd * dbar ** 2, 1e-300)
        blocks.append({"S": S, "CD": float(np.nanmean(cd[np.isfinite(cd)])),
                       "D": float(np.nanmean(dd)), "c": cs.tolist()})
    S = np.array([b["S"] for b in blocks])
    CD = np.array([b["CD"] for b in blocks])
    tq = float(stats.t.ppf(0.975, 3))
    norm = d_s * math.log(d_l / d_s)

    def est(x):
        m, se = float(np.mean(x)), float(np.std(x, ddof=1) / 2)
        return m, se, [m - tq * se, m + tq * se]

    s_m, s_se, s_iv = est(S)
    c_m, c_se, c_iv = est(S / norm)
    d_m, d_se, d_iv = est(CD)
    res = {"cell": case.name, "angle": result["angle"], "small": n_s, "large": n_l,
           "S": s_m, "SErr": s_se, "SInterval": s_iv,
           "Cs": c_m, "CsErr": c_se, "CsInterval": c_iv,
           "CD": d_m, "CDErr": d_se, "CDInterval": d_iv,
           "lagS": lag * dt_frame, "bins": nb,
           "cBottomTop": [float(cs0[0]), float(cs0[-1])],
           "blocks": [{k: v for k, v in b.items() if k != "c"} for b in blocks]}
    (case / "segregation.json").write_text(json.dumps(res, indent=1))
    return res


def pool(results: list[dict]) -> dict:
    """One Cs and one CD over the steady cells: the mean of every time
    block of every cell (the model's coefficients do not depend on the
    inclination), with Student's t on their number minus one."""
    cs = np.array([b["S"] for r in results for b in r["blocks"]])
    norm = np.array([r["S"] / r["Cs"] for r in results for _ in r["blocks"]])
    cs = cs / norm
    cd = np.array([b["CD"] for r in results for b in r["blocks"]])
    ok = np.isfinite(cs) & np.isfinite(cd)
    cs, cd = cs[ok], cd[ok]
    n = len(cs)
    tq = float(stats.t.ppf(0.975, max(n - 1, 1)))

    def est(x):
        m, se = float(x.mean()), float(x.std(ddof=1) / math.sqrt(n))
        return m, [m - tq * se, m + tq * se]

    c_m, c_iv = est(cs)
    d_m, d_iv = est(cd)
    return {"Cs": c_m, "CsInterval": c_iv, "CD": d_m, "CDInterval": d_iv,
            "cells": len(results), "blocks": n,
            "perCell": [{k: r[k] for k in ("cell", "angle", "Cs", "CsInterval", "CD",
                                           "CDInterval")} for r in results],
            "direction": "normal to the chute's base"}


def analyse_rise(case: Path) -> dict | None:
    """S and C_D from the rise of the centres of mass in a binary chute
    started well mixed on a Bagnold profile (a 'segregation' cell: dumps
    from the tilt on).  For the shear-rate model the large grains move up
    relative to the solids at S gamma_dot c_s and the small down at S
    gamma_dot c_l, so while the layer is mixed in its interior the centres
    of mass part at d(z_l - z_s)/dt = S <gamma_dot> whatever c (the
    volume-average of the shear rate over the layer).  The slope is fitted
    over the frames before the separation reaches a fifth of its complete
    value (H / 2); its interval is 95 %: the regression's or, if wider, that
    of the slopes of four time blocks (the frames are correlated)."""
    facts = json.loads((case / "cell.json").read_text())
    sp = facts["species"]
    if len(sp) != 2:
        return None
    (n_s, s_s), (n_l, s_l) = sorted(sp.items(), key=lambda kv: kv[1]["diameter"])
    frames = read_frames(case)
    X = np.stack([f for _, f in frames])
    ids0 = X[0, :, 0].astype(int)
    if any(not np.array_equal(X[k, :, 0].astype(int), ids0) for k in range(len(X))):
        raise RuntimeError(f"{case}: the frames do not hold the same particles")
    d = facts["d"]
    dt_frame = facts["dumpEvery"] * facts["dt"]
    typ = X[0, :, 1].astype(int)
    vol = 4 / 3 * math.pi * X[0, :, 8] ** 3
    z, ux = X[:, :, 4], X[:, :, 5]
    small, large = typ == s_s["type"], typ == s_l["type"]
    zs = (z[:, small] * vol[small]).sum(1) / vol[small].sum()
    zl = (z[:, large] * vol[large]).sum(1) / vol[large].sum()
    sep = zl - zs
    h = 2 * (z * vol).sum(1).mean() / vol.sum()          # twice the centre of mass
    t = np.arange(len(X)) * dt_frame
    lim = sep[0] + 0.2 * h / 2
    nfit = int(np.argmax(sep > lim)) if (sep > lim).any() else len(sep)
    nfit = max(nfit, min(8, len(sep)))
    # the shear rate, volume-averaged over the layer, over the fitted frames
    edges = np.arange(0, h + d, d)
    zc = 0.5 * (edges[1:] + edges[:-1])
    u = np.zeros(len(zc))
    w = np.zeros(len(zc))
    for j in range(len(zc)):
        m = (z[:nfit] >= edges[j]) & (z[:nfit] < edges[j + 1])
        vv = np.broadcast_to(vol, m.shape) * m
        w[j] = vv.sum()
        u[j] = (vv * ux[:nfit]).sum() / max(w[j], 1e-300)
    gd = np.abs(np.gradient(u, zc))
    inside = w > 0.3 * w.max()
    gmean = float((gd[inside] * w[inside]).sum() / w[inside].sum())
    tt, ss = t[:nfit], sep[:nfit]
    coef, cov = np.polyfit(tt, ss, 1, cov=True)
    slope, se = float(coef[0]), float(math.sqrt(cov[0, 0]))
    tq = float(stats.t.ppf(0.975, max(nfit - 2, 1)))
    # the frames are correlated: the slopes of four time blocks give the
    # honest spread when it is the larger
    if nfit >= 12:
        parts = np.array_split(np.arange(nfit), 4)
        bs = np.array([np.polyfit(tt[q], ss[q], 1)[0] for q in parts])
        if bs.std(ddof=1) / 2 * stats.t.ppf(0.975, 3) > se * tq:
            se, tq = float(bs.std(ddof=1) / 2), float(stats.t.ppf(0.975, 3))
    S = slope / gmean
    S_iv = [(slope - tq * se) / gmean, (slope + tq * se) / gmean]
    norm = s_s["diameter"] * math.log(s_l["diameter"] / s_s["diameter"])
    # diffusion normal to the base: particles in the layer's interior
    lag = max(1, min(nfit // 3, int(round(2.0 / max(gmean, 1e-9) / dt_frame))))
    interior = lambda k: (z[k] > 4 * d) & (z[k] < h - 4 * d)
    m1 = [((z[k + lag] - z[k])[interior(k)] ** 2).mean() for k in range(nfit - 2 * lag)]
    m2 = [((z[k + 2 * lag] - z[k])[interior(k)] ** 2).mean() for k in range(nfit - 2 * lag)]
    D = float((np.mean(m2) - np.mean(m1)) / (2 * lag * dt_frame)) if m1 else float("nan")
    c0 = float(vol[small].sum() / vol.sum())
    dbar = c0 * s_s["diameter"] + (1 - c0) * s_l["diameter"]
    # per-start spread of D: the lags' contributions split in halves
    halves = []
    for part in (slice(0, len(m1) // 2), slice(len(m1) // 2, len(m1))):
        a1, a2 = np.mean(m1[part]) if m1[part] else np.nan, np.mean(m2[part]) if m2[part] else np.nan
        halves.append((a2 - a1) / (2 * lag * dt_frame))
    res = {"cell": case.name, "angle": facts["spec"]["angle"], "small": n_s, "large": n_l,
           "S": S, "SInterval": S_iv, "Cs": S / norm, "CsInterval": [x / norm for x in S_iv],
           "CsErr": se / gmean / norm,
           "D": D, "CD": D / (gmean * dbar ** 2),
           "CDHalves": [float(x / (gmean * dbar ** 2)) for x in halves],
           "meanShearRate": gmean, "separationRate": slope,
           "separationIntercept": float(coef[1]),
           "fitFrames": nfit, "fitTime": float(tt[-1]), "layerDepth": float(h),
           "separation": sep.tolist(), "time": t.tolist(), "c0": c0}
    (case / "rise.json").write_text(json.dumps(res, indent=1))
    return res


def pool_rise(results: list[dict]) -> dict:
    """One Cs (inverse-variance mean of the cells, each's standard error from
    its interval) and one CD (mean of the cells' halves) over the
    segregation cells."""
    cs = np.array([r["Cs"] for r in results])
    se = np.array([r["CsErr"] for r in results])
    wgt = 1 / np.maximum(se, 1e-300) ** 2
    c_m = float((wgt * cs).sum() / wgt.sum())
    c_se = float(math.sqrt(1 / wgt.sum()))
    # the spread between the cells, if larger than their own errors
    if len(cs) > 1:
        c_se = max(c_se, float(cs.std(ddof=1) / math.sqrt(len(cs))))
    cd = np.array([x for r in results for x in r["CDHalves"] if np.isfinite(x)])
    n = len(cd)
    tq = float(stats.t.ppf(0.975, max(n - 1, 1)))
    d_m = float(cd.mean()) if n else float("nan")
    d_se = float(cd.std(ddof=1) / math.sqrt(n)) if n > 1 else float("nan")
    t3 = float(stats.t.ppf(0.975, 3))       # as the cells' block intervals
    return {"Cs": c_m, "CsInterval": [c_m - t3 * c_se, c_m + t3 * c_se],
            "CD": d_m, "CDInterval": [d_m - tq * d_se, d_m + tq * d_se],
            "cells": len(results), "blocks": n,
            "method": "rise of the centres of mass from a mixed start (Bagnold profile)",
            "perCell": [{"cell": r["cell"], "angle": r["angle"], "Cs": r["Cs"],
                         "CsInterval": r["CsInterval"], "CD": r["CD"],
                         "CDInterval": [min(r["CDHalves"]), max(r["CDHalves"])],
                         "meanShearRate": r["meanShearRate"],
                         "fitTime": r["fitTime"]} for r in results],
            "direction": "normal to the chute's base"}
