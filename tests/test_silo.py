"""Issue 12's fast subset: the planar sandglass of Basilisk's mu(I) sandbox
(gsf.case.sandglass; Staron, Lagrée and Popinet 2012) at 32 cells across
the box, largest orifice of the reference (W = 0.547625, Q_ref = 1.723369
at 128 cells).

Measured (validation/silo/report.md): Q = 1.626, 5.7 % below the
reference, steady to 0.1 % over the last second; with the `paper` stress
(no transpose part) 1.811, 5.1 % above.  The bound, 7 %, is the measured
error plus the spread of this VM's runs; the plateau, the mass balance
and the bounds of f are checked as well.  With `viscousStress
fullCompact` (the transpose part's face gradient with the compact normal
row) the same case gives 1.6066, 6.8 % below (at 64 cells, W = 0.31325, it
is within 0.2 % of `full`); its bound is 8 % on the same reasoning.
`fullDivFree` (the transpose part as (grad U) & grad(mu)) gives 1.6224,
5.9 % below: bound 7 %; `faceViscosity harmonic` with `full` 1.6595,
3.7 % below: bound 5 %.
"""
import numpy as np
import pytest

from gsf.case import sandglass as S

W, QREF = S.REFERENCE[-1]


@pytest.mark.parametrize("stress,face,bound", [
    ("full", "linear", 0.07), ("fullCompact", "linear", 0.08),
    ("fullDivFree", "linear", 0.07), ("full", "harmonic", 0.05)])
def test_sandglass_rate_against_reference(case_dir, stress, face, bound):
    s = S.Sandglass(W=W, n=32, max_delta_t=0.01, extra_solution={"n_outer": 3},
                    stress=stress, face_viscosity=face)
    case = S.build(case_dir, s)
    case.run("granularSegregationFoam", timeout=300)
    d = case.read_table("postProcessing/discharge/0/granularDischarge.dat")
    V = d["mass.grains"] / S.depth(case)
    Q, tk, vk = S.rate(d["time"], V)
    q = -np.diff(vk) / S.SAMPLE
    err = Q / QREF - 1
    print(f"Q {Q:.4f} against {QREF} ({100 * err:+.2f} %)")
    assert abs(d["time"][-1] - S.T_END) < 1e-9
    assert abs(err) < bound
    # a steady discharge over the last second (t 3-4): no stick-slip
    late = q[tk[1:] > 3.0]
    assert late.max() - late.min() < 0.01 * Q
    assert np.abs(d["balanceError"]).max() < 1e-9 * d["mass.grains"][0]
    assert np.abs(d["outOther"]).max() < 1e-9 * d["mass.grains"][0]
    f = case.read_field("f.grains")
    assert f.min() > -1e-12 and f.max() < 1 + 1e-4


def test_sandglass_mapped_start(case_dir):
    """gsf silo --start-from N: the case starts from the flow of the N-cell
    case at t = 0.5 (mapFields), not from rest: its first inventory is the
    coarse case's at t = 0.5 (grains already gone), its first rates are
    not the from-rest start's, and its mass balance holds."""
    from gsf.studies import silo
    row = silo.run_one(case_dir, W, 32, outer=1, max_dt=0.01, refine=1.0,
                       start_from=16)
    assert row["startFrom"] == 16 and row["exitCode"] == 0
    from gsf.case.foamcase import Case
    case = Case(row["case"])
    d = case.read_table("postProcessing/discharge/0/granularDischarge.dat")
    V0 = d["mass.grains"][0] / S.depth(case)
    full = S.WIDTH * S.FILL               # the grains at rest
    assert V0 < full - 0.3, (V0, full)    # t = 0.5 at Q ~ 1.6: ~0.5 gone
    q = np.loadtxt(case.root / "rate.csv", delimiter=",", skiprows=1)
    # flowing from the start: measured 0.42 Q; from rest the first sample
    # is below 0.05 Q in every sweep (rates.png)
    assert q[0, 1] > 0.25 * row["Q"]
    assert row["massBalance"] < 1e-9


def test_sandglass_converged_setting(case_dir):
    """The setting the summary's sweep uses (the consistent pressure
    correction, `faceViscosity harmonic`, maxDeltaT 1e-3, one outer
    corrector), largest orifice, 32 and 64 cells: Q 1.657 and 1.676
    (validation/silo/report.md, "The reference's time step"), 3.8 % and
    2.7 % below the reference.  Bounds: within 5 % of the reference, the
    two meshes within 2 % of each other (measured 1.1 %), a steady
    plateau, conservation and bounds."""
    rates = {}
    for n in (32, 64):
        s = S.Sandglass(W=W, n=n, max_delta_t=1e-3, face_viscosity="harmonic",
                        extra_solution={"n_outer": 1, "consistent": True})
        case = S.build(case_dir / f"n{n}", s)
        case.run("granularSegregationFoam", timeout=600)
        d = case.read_table("postProcessing/discharge/0/granularDischarge.dat")
        Q, tk, vk = S.rate(d["time"], d["mass.grains"] / S.depth(case))
        q = -np.diff(vk) / S.SAMPLE
        print(f"{n} cells: Q {Q:.4f} against {QREF} ({100 * (Q / QREF - 1):+.2f} %)")
        assert abs(d["time"][-1] - S.T_END) < 1e-9
        assert abs(Q / QREF - 1) < 0.05
        late = q[tk[1:] > 3.0]
        assert late.max() - late.min() < 0.01 * Q
        assert np.abs(d["balanceError"]).max() < 1e-9 * d["mass.grains"][0]
        f = case.read_field("f.grains")
        assert f.min() > -1e-12 and f.max() < 1 + 1e-4
        rates[n] = Q
    assert abs(rates[64] / rates[32] - 1) < 0.02, rates


def test_sandglassref_compares_by_orifice():
    """gsf sandglassref pairs each reference orifice with Basilisk's runs
    at 128 cells per time step and with the sweep's finest mesh, whatever
    the rounding of W in the CSVs."""
    from gsf.post import sandglassref as R

    basilisk = [{"W": 0.157, "cells": 128, "DT": 0.01, "Q": 0.30},
                {"W": 0.157, "cells": 128, "DT": 0.005, "Q": 0.26},
                {"W": 0.157, "cells": 64, "DT": 0.01, "Q": 0.9},
                {"W": 0.547625, "cells": 128, "DT": 0.01, "Q": 1.72}]
    sweep = [{"W": 0.157, "n": 64, "Q": 0.2634}, {"W": 0.157, "n": 128, "Q": 0.2626},
             {"W": 0.547625, "n": 128, "Q": 1.6848}]
    rows = {r["W"]: r for r in R.compare(basilisk, sweep)}
    r = rows[0.157]
    assert r["Q128"] == 0.2626 and r["Q64"] == 0.2634
    assert abs(r["fineOverBasilisk_dt0.005"] - (0.2626 / 0.26 - 1)) < 1e-12
    assert abs(r["fineOverRef"] - (0.2626 / 0.297743 - 1)) < 1e-12
    assert np.isnan(rows[0.547625]["basilisk128_dt0.005"])
    assert np.isnan(rows[0.31325]["Q128"])
