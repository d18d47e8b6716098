"""The species advection's MULES limiter (src/granularSegregation/granularMULES)
against OpenFOAM's MULES::limit, alone on random fields and fluxes
(Test-granularMULES): the same limited fluxes bit for bit, serial and on two
ranks (processor patches), with fewer passes than nLimiterIter where the
limiters stop changing; the comparison itself must see a change of one part
in 1e12 (negative control).
"""
import pytest

from builders import decomposed_copy, run_test_app

from gsf.case.foamcase import Case
from gsf.mesh import testmeshes as meshes

N_LIMITER_ITER = 5


def _run(case: Case, *args: str, mpi: bool = False, check: bool = True):
    return run_test_app(case, "Test-granularMULES", *args, mpi=mpi, check=check,
                        log="log.mules")


@pytest.fixture(scope="module")
def mules_meshes(tmp_path_factory):
    """A hexahedral and a polyhedral mesh of a square, psi's MULES controls
    (nLimiterIter 5, the tutorials' value) in system/fvSolution."""
    out = {}
    for kind, n in (("hex", 12), ("poly", 4)):
        case = Case(tmp_path_factory.mktemp(kind))
        meshes.build(case, kind, n)
        fvs = case.root / "system" / "fvSolution"
        fvs.write_text(fvs.read_text().replace(
            "solvers\n{", f"solvers\n{{\n    psi {{ nLimiterIter {N_LIMITER_ITER}; }}", 1))
        out[kind] = case
    return out


@pytest.mark.parametrize("kind", ["hex", "poly"])
@pytest.mark.parametrize("amplitude", [0.3, 2, 20])
def test_granular_mules_equals_openfoam_mules(mules_meshes, kind, amplitude):
    """Random psi in [0, 0.6], fluxes up to a Courant number of 0.3-20: the
    limiter acts, and its fluxes (limited correction and limited flux) are
    those of MULES::limit in every bit."""
    _, r = _run(mules_meshes[kind], "-amplitude", str(amplitude), "-seed", "7")
    print(r)
    assert r["nLimiterIter"] == N_LIMITER_ITER
    assert r["differingFaces"] == 0
    assert r["limitedFaces"] > 0
    assert 1 <= r["passes"] <= N_LIMITER_ITER


def test_granular_mules_stops_at_the_fixed_point(mules_meshes):
    """At a Courant number of 0.3 the face limiters stop changing before the
    fifth pass: fewer passes, the same result."""
    _, r = _run(mules_meshes["hex"], "-amplitude", "0.3")
    assert r["differingFaces"] == 0 and r["limitedFaces"] > 0
    assert r["passes"] < N_LIMITER_ITER


def test_granular_mules_fixed_value_patches(mules_meshes):
    """fixedValue patches (their values enter the cells' bounds)."""
    _, r = _run(mules_meshes["poly"], "-amplitude", "2", "-fixedValue")
    assert r["differingFaces"] == 0 and r["limitedFaces"] > 0


def test_granular_mules_parallel(mules_meshes, tmp_path):
    """Two ranks: the processor faces' limiters synchronised, the same
    result as MULES::limit on each rank."""
    case = decomposed_copy(mules_meshes["hex"], tmp_path / "parallel")
    _, r = _run(case, "-amplitude", "2", mpi=True)
    assert r["differingFaces"] == 0 and r["limitedFaces"] > 0


def test_granular_mules_comparison_sees_a_change(mules_meshes):
    """Negative control: OpenFOAM's input changed by one part in 1e12
    (-perturb) must give differing faces and a non-zero exit."""
    proc, r = _run(mules_meshes["hex"], "-amplitude", "2", "-perturb", check=False)
    assert proc.returncode != 0
    assert r["differingFaces"] > 0
