"""The packing limiter (src/granularSegregation/packingLimiter), alone on
random fields and fluxes (Test-packingLimiter) and inside the solver when
the donors of a cell are limited more than the cell itself.

Solver test:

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
import re

import numpy as np
import pytest

from builders import closed_column
from gsf.case.foamcase import Case
from gsf.mesh import testmeshes as meshes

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


def _limiter(case: Case, *args: str) -> dict[str, float]:
    proc = case.run("Test-packingLimiter", *args, log="log.limiter")
    keys = ("nLimited", "strict", "minFi", "maxExcess", "maxGainAboveCap",
            "massError", "badFluxes")
    if "-compareFull" in args:
        keys += ("fullDiffering", "fullSameResult")
    out = dict(re.findall(r"^(\w+) (\S+)$", proc.stdout, re.M))
    return {k: float(out[k]) for k in keys}


@pytest.fixture(scope="module")
def limiter_meshes(tmp_path_factory):
    """A uniform hexahedral and a polyhedral mesh of a square."""
    out = {}
    for kind, n in (("hex", 12), ("poly", 4)):
        case = Case(tmp_path_factory.mktemp(kind))
        meshes.build(case, kind, n)
        out[kind] = case
    return out


@pytest.mark.parametrize("kind", ["hex", "poly"])
@pytest.mark.parametrize("amplitude", [0.3, 3, 30])
def test_limiter_alone_keeps_bounds(limiter_meshes, kind, amplitude):
    """Random fractions of 3 species (a third of the cells packed to fMax,
    one in twenty 1e-9 above it) and random fluxes up to a Courant number
    of 30: after one limited step every species is >= 0, no cell below
    fMax exceeds it, none above it gains, the masses are conserved and
    each flux only shrinks (Test-packingLimiter exits 1 otherwise)."""
    r = _limiter(limiter_meshes[kind], "-amplitude", str(amplitude),
                 "-seed", "3")
    print(r)
    assert r["minFi"] >= -1e-15
    assert r["maxExcess"] <= 1e-12
    assert r["massError"] <= 1e-13
    assert r["badFluxes"] == 0
    # at a Courant number of 30 the packed cells must be limited
    if amplitude >= 30:
        assert r["nLimited"] > 0


def test_limiter_strict_fallback(limiter_meshes):
    """With no iterations the strict fallback acts and still holds every
    bound; an inactive species carries no flux."""
    r = _limiter(limiter_meshes["hex"], "-amplitude", "30", "-nIter", "0",
                 "-inactive", "-species", "4")
    assert r["strict"] == 1 and r["nLimited"] > 0
    assert r["minFi"] >= -1e-15 and r["maxExcess"] <= 1e-12
    assert r["badFluxes"] == 0


def test_limiter_checks_fail_without_the_limiter(limiter_meshes):
    """Negative control: the raw fluxes (-noLimit) break the bounds and
    Test-packingLimiter says so and exits non-zero."""
    case = limiter_meshes["hex"]
    proc = case.run("Test-packingLimiter", "-amplitude", "3", "-noLimit",
                    log="log.noLimit", check=False)
    assert proc.returncode != 0
    assert "Expected 0 <= f_i" in proc.stdout + proc.stderr


@pytest.mark.parametrize("kind", ["hex", "poly"])
@pytest.mark.parametrize("amplitude,n_iter", [(0.3, 200), (3, 200), (30, 5)])
def test_limiter_active_set_same_bits(limiter_meshes, kind, amplitude,
                                      n_iter):
    """The iterations on the active set (only the cells next to a changed
    inflow limiter balanced anew) give every limited flux bit for bit as
    a pass over all faces in every iteration (-compareFull), converged or
    through the strict fallback.  Leaving out the face neighbours of the
    changed cells makes 170-4425 fluxes differ on these meshes."""
    r = _limiter(limiter_meshes[kind], "-amplitude", str(amplitude),
                 "-seed", "3", "-species", "2", "-nIter", str(n_iter),
                 "-compareFull")
    print(r)
    assert r["nLimited"] > 0
    assert r["fullDiffering"] == 0
    assert r["fullSameResult"] == 1
    assert r["maxExcess"] <= 1e-12 and r["minFi"] >= -1e-15
