"""The packing limiter when the donors of a cell are limited more than the
cell itself.

Closed 1D column (10 cells of 1 cm, bulk at rest), percolation only, with a
drift Courant number of about 28 in the first step (K = 100 s; the step is
not sub-cycled, since the drift of a first step is not known before it is
computed): each cell can give at most its fines content, so every face
carries its donor's outflow limiter 1/28.  The bottom cell (coarse 0.59,
room 0.01 below fMax = 0.6) receives the 0.02 of fines of the cell above.
Its inflow limiter must act below the donor's: scaled on the donor-limited
inflow (0.5) it never does, and the cell packs to 0.61 (the solver stops on
the bounds check; this is what a 3D hopper mapped onto a 553k-cell mesh did,
to fMax + 0.048).  Asserted: f <= fMax + 1e-9, f_i >= 0, each species'
mass to 1e-13, and the bottom cell filled to fMax within 1e-5.
"""
import numpy as np

from builders import closed_column

F_MAX = 0.6
N = 10


def test_packing_limiter_with_limited_donors(case_dir):
    fines = np.full(N, 0.02)
    coarse = np.full(N, 0.40)
    fines[0], coarse[0] = 0.0, F_MAX - 0.01
    seg = """model percolation;
percolationCoeffs { coarse coarse; K { fines 100; coarse 0; } }"""
    case = closed_column(case_dir, N, 0.1, fines, coarse, seg, F_MAX,
                         end_time=1e-3, delta_t=1e-3)
    proc = case.run("granularSegregationFoam")
    assert "Packing limiter active" in proc.stdout
    t = case.times()[-1]
    assert abs(float(t) - 1e-3) < 1e-12
    f1, f2 = case.read_field("f.fines", t), case.read_field("f.coarse", t)
    total = f1 + f2
    z = case.cell_centres()[:, 2]
    bottom = int(np.argmin(z))
    print(f"max f - fMax {total.max() - F_MAX:.3g}, bottom {total[bottom]:.10f}, "
          f"fines mass change {abs(f1.sum() - fines.sum()) / fines.sum():.2e}")
    assert total.max() <= F_MAX + 1e-9
    assert f1.min() >= -1e-15 and f2.min() >= -1e-15
    assert abs(f1.sum() - fines.sum()) / fines.sum() < 1e-13
    assert abs(f2.sum() - coarse.sum()) / coarse.sum() < 1e-13
    # the limiter let in what fits, not nothing
    assert total[bottom] > F_MAX - 1e-5
