"""Fits of the chute cells: mu(I) and phi(I), with confidence intervals.

mu(I) = mu_s + (mu_2 - mu_s) / (1 + I_0 / I) (Jop, Forterre and Pouliquen
2006, Nature 441, 727) through the steady inclinations' points (I_k,
tan theta_k).  tan(theta) is exact in a steady uniform flow; the error is
in I (the standard error of its time blocks), carried into mu by the local
slope (effective variance).  The intervals are 95 %: the parameters'
standard errors from the Jacobian, scaled by the reduced chi-square when
it exceeds 1, times Student's t with n - 3 degrees of freedom; with fewer
than 4 steady inclinations there is no interval and the fit says so.

phi(I) = phi_max - b I (Forterre and Pouliquen 2008, Annu. Rev. Fluid
Mech. 40, 1), a weighted straight line with the same kind of interval.
"""
from __future__ import annotations

import math

import numpy as np
from scipy import optimize, stats


def mu_of_i(i, mus, mu2, i0):
    i = np.asarray(i, dtype=float)
    return mus + (mu2 - mus) / (1 + i0 / np.maximum(i, 1e-300))


def _dmu_di(i, mus, mu2, i0):
    i = np.asarray(i, dtype=float)
    return (mu2 - mus) * i0 / (i + i0) ** 2


def fit_mu(points: list[dict]) -> dict:
    """points: {"I", "Ierr", "mu"} of the steady inclinations."""
    i = np.array([p["I"] for p in points])
    ierr = np.array([max(p["Ierr"], 1e-3 * p["I"]) for p in points])
    mu = np.array([p["mu"] for p in points])
    n = len(points)
    out = {"n": n, "I": i.tolist(), "mu": mu.tolist()}
    if n < 3:
        out["error"] = f"{n} steady inclinations: at least 3 are needed for a fit, 4 for intervals"
        return out
    x0 = [max(mu.min() - 0.05, 0.01), mu.max() + 0.1, float(np.median(i))]

    def resid(q):
        mus, dmu, i0 = q
        sig = np.sqrt((_dmu_di(i, mus, mus + dmu, i0) * ierr) ** 2 + 1e-8)
        return (mu - mu_of_i(i, mus, mus + dmu, i0)) / sig

    r = optimize.least_squares(resid, [x0[0], x0[1] - x0[0], x0[2]],
                               bounds=([0, 1e-4, 1e-5], [5, 5, 100]))
    mus, dmu, i0 = r.x
    q = np.array([mus, mus + dmu, i0])
    dof = n - 3
    chi2 = float((r.fun ** 2).sum())
    out.update(mus=float(q[0]), mu2=float(q[1]), I0=float(q[2]), chi2=chi2,
               dof=dof, residualRMS=float(np.sqrt(np.mean(
                   (mu - mu_of_i(i, *q)) ** 2))))
    if dof < 1:
        out["intervals"] = None
        out["note"] = "3 steady inclinations: the curve passes through them, no interval"
        return out
    jac = r.jac
    try:
        cov = np.linalg.inv(jac.T @ jac) * max(chi2 / dof, 1.0)
    except np.linalg.LinAlgError:
        cov = np.full((3, 3), np.inf)
    # (mus, dmu, i0) -> (mus, mu2, i0)
    t = np.array([[1, 0, 0], [1, 1, 0], [0, 0, 1]])
    cov = t @ cov @ t.T
    tq = stats.t.ppf(0.975, dof)
    se = np.sqrt(np.maximum(np.diag(cov), 0))
    out["intervals"] = {k: [float(v - tq * s), float(v + tq * s)]
                        for k, v, s in zip(("mus", "mu2", "I0"), q, se)}
    out["standardErrors"] = dict(zip(("mus", "mu2", "I0"), map(float, se)))
    out["t95"] = float(tq)
    return out


def fit_phi(points: list[dict]) -> dict:
    i = np.array([p["I"] for p in points])
    phi = np.array([p["phi"] for p in points])
    n = len(points)
    if n < 3:
        return {"n": n, "error": "fewer than 3 steady inclinations"}
    a = np.column_stack([np.ones(n), -i])
    coef, res, *_ = np.linalg.lstsq(a, phi, rcond=None)
    r = phi - a @ coef
    dof = n - 2
    s2 = float(r @ r) / dof
    cov = s2 * np.linalg.inv(a.T @ a)
    tq = stats.t.ppf(0.975, dof)
    se = np.sqrt(np.diag(cov))
    return {"n": n, "phiMax": float(coef[0]), "b": float(coef[1]),
            "intervals": {"phiMax": [float(coef[0] - tq * se[0]), float(coef[0] + tq * se[0])],
                          "b": [float(coef[1] - tq * se[1]), float(coef[1] + tq * se[1])]},
            "residualRMS": float(math.sqrt(np.mean(r ** 2)))}
