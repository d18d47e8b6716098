"""Solver check 1: a sharp slice carried by a uniform prescribed velocity,
all transport coefficients zero (frozen bulk flow, periodic channel).

Asserts each species' mass is conserved to 1e-10 relative and no new maximum
or minimum appears beyond 1e-8, after one full period (200 steps, Co 0.5).
"""
import numpy as np

from builders import periodic_slice


def test_slice_translation_conserves_and_bounds(case_dir):
    case = periodic_slice(case_dir)
    V = case.cell_volumes()
    f0 = {s: case.read_field(f"f.{s}", "0") for s in ("fines", "coarse")}
    case.run("granularSegregationFoam")
    t_end = case.times()[-1]
    assert float(t_end) > 0.999
    for s, a0 in f0.items():
        a = case.read_field(f"f.{s}", t_end)
        m0, m = np.sum(a0 * V), np.sum(a * V)
        assert abs(m - m0) / m0 < 1e-10, (s, m, m0)
        assert a.max() <= a0.max() + 1e-8, (s, a.max(), a0.max())
        assert a.min() >= a0.min() - 1e-8, (s, a.min(), a0.min())
    # the slice has come back to where it started, not smeared away
    fines = case.read_field("f.fines", t_end)
    x = case.cell_centres()[:, 0]
    inside = (x > 0.33) & (x < 0.47)
    assert fines[inside].min() > 0.35
