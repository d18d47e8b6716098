"""Solver check 4: a coarse wedge of the paper's short hopper discharges
through its orifice.  The granularDischarge function object's mass balance
closes to 1e-6 (measured: 1e-15), the discharged fraction rises
monotonically, and a uniform 60/40 mixture without segregation leaves with
its own composition.  Wall friction (coulombWallFriction) and the open top
(air entering) are part of the case.  Run with the constant viscosity and
with mu(I).
"""
import numpy as np
import pytest

from builders import hopper_wedge


@pytest.mark.parametrize("viscosity", [None, "model muI; muICoeffs { }"],
                         ids=["constant", "muI"])
def test_coarse_hopper_discharge(case_dir, viscosity):
    case = hopper_wedge(
        case_dir, end_time=2.0, mu=3.0, viscosity=viscosity,
        wall="type coulombWallFriction; muW 0.3; value uniform (0 0 0);",
    )
    case.run("granularSegregationFoam", timeout=120)
    d = case.read_table("postProcessing/discharge/0/granularDischarge.dat")
    frac = d["dischargedFraction"]
    print(f"discharged fraction at t = {d['time'][-1]:.3f} s: {frac[-1]:.3f}; "
          f"max |balance error| {np.abs(d['balanceError']).max():.2e}")
    assert abs(d["time"][-1] - 2.0) < 1e-9
    assert np.abs(d["balanceError"]).max() < 1e-6
    assert np.all(np.diff(frac) >= -1e-14)
    # mu(I) at these 8 mm cells is on the slow, under-resolved branch of
    # validation/rheology (measured 2.9 % in 2 s, against 84 % for mu 3 Pa s)
    assert frac[-1] > (0.2 if viscosity is None else 0.02)
    assert np.allclose(d["cum.fines"][frac > 0.01], 0.6, atol=1e-9)
    assert np.abs(d["outOther"]).max() < 1e-9 * d["mass.fines"][0]
    f = case.read_field("f.fines") + case.read_field("f.coarse")
    assert f.min() >= -1e-15 and f.max() <= 0.6 + 1e-9
