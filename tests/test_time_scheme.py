"""The explicit species transport's time integration (timeScheme in the
species' solver entry): SSPRK(s,2), second order in time, bounded and
conservative up to Courant number s - 1 without sub-cycling; Euler (the
default) untouched (its own tests)."""
from __future__ import annotations

import numpy as np

from gsf.case import exact as V

N = 32


def _run(case_dir, name, co, scheme="Euler", stages=None):
    case = V.stirred_blob_case(case_dir / name, N, co, scheme, stages)
    proc = case.run("granularSegregationFoam")
    f = case.read_field("f.fines")
    f0 = case.read_field("f.fines", "0")
    return case, f, f0, proc.stdout


def test_ssprk2_is_second_order_bounded_and_conservative(case_dir):
    """The blob in the cellular flow, half a turnover on 32 x 32 cells,
    against the same transport at Courant number 0.05 (Euler): at Co 0.9
    SSPRK2 is at least 4 times closer to it than Euler (measured 2.0 %
    against 10.7 % of the L1 change), SSPRK(3,2) at Co 1.8 needs no
    sub-cycles (Euler there sub-cycles) and is closer than Euler at Co 0.5
    (4.5 % against 5.7 %); every run inside the initial range [0.1, 0.5],
    mass to round-off."""
    _, ref, f0, _ = _run(case_dir, "ref", 0.05)
    vol = np.full(N * N, 1.0)
    change = np.sum(np.abs(ref - f0) * vol)

    def err(f):
        return np.sum(np.abs(f - ref) * vol) / change

    runs = {}
    for name, co, scheme, stages in (("euler05", 0.5, "Euler", None),
                                     ("euler09", 0.9, "Euler", None),
                                     ("rk2_09", 0.9, "SSPRK2", None),
                                     ("rk32_18", 1.8, "SSPRK2", 3),
                                     ("euler18", 1.8, "Euler", None)):
        _, f, _, out = _run(case_dir, name, co, scheme, stages)
        runs[name] = (err(f), "sub-cycles" in out)
        print(f"{name}: L1 error {runs[name][0]:.4f} of the change, "
              f"sub-cycled {runs[name][1]}")
        assert f.min() >= 0.1 - 1e-12 and f.max() <= 0.5 + 1e-12
        assert abs(f.sum() - f0.sum()) / f0.sum() < 1e-14
    assert runs["rk2_09"][0] < 0.25 * runs["euler09"][0]
    assert not runs["rk2_09"][1] and not runs["rk32_18"][1]
    assert runs["euler18"][1]
    assert runs["rk32_18"][0] < runs["euler05"][0]


def test_ssprk2_with_every_mechanism_keeps_mass_and_bounds(case_dir):
    """The long run's closed box (every mechanism: diffusion, shear-induced
    drift, percolation) with SSPRK(3,2) for 400 steps: each species' mass
    to 1e-12, 0 <= f_i and f <= fMax in every step's log line."""
    case = V.long_case(case_dir, 400, 16)
    fs = case.root / "system" / "fvSolution"
    fs.write_text(fs.read_text().replace(
        "nDriftLimiterIter 30;", "nDriftLimiterIter 30;\n        timeScheme SSPRK2; nStages 3;", 1))
    case.run("granularSegregationFoam")
    hist = V.log_history(case)
    for sp in ("fines", "coarse"):
        m = hist[f"mass.{sp}"]
        assert np.abs(m - m[0]).max() / m[0] < 1e-12
        assert hist[f"min.{sp}"].min() >= 0
    assert hist["fmax"].max() <= 0.6 * (1 + 1e-12)
