"""The fused Gauss linear gradient (src/granularSegregation/fusedGaussGrad,
`gradSchemes { default fusedGauss linear; }` in the tutorials) against
OpenFOAM's Gauss linear (Test-fusedGaussGrad): the same cell and patch
values of the gradient of random scalar and vector fields, bit for bit, on
hexahedra, polyhedra, the short hopper's wedge (wedge patches, walls, the
outlet) and on two ranks (processor patches); the comparison must see a
change of one part in 1e12 (negative control); any interpolation but linear
is a fatal input error.
"""
import re

import pytest

from builders import decomposed_copy, prepared_coarse_hopper, run_test_app
from gsf.case.foamcase import Case
from gsf.mesh import testmeshes as meshes


def _run(case: Case, *args: str, mpi: bool = False, check: bool = True):
    return run_test_app(case, "Test-fusedGaussGrad", *args, mpi=mpi, check=check, log="log.grad")


@pytest.fixture(scope="module")
def grad_meshes(tmp_path_factory):
    """Hexahedra and polyhedra of a square; the short hopper's 5 mm wedge
    (tutorials/shortHopper6040 -coarse -prepare)."""
    out = {}
    for kind, n in (("hex", 12), ("poly", 4)):
        case = Case(tmp_path_factory.mktemp(kind))
        meshes.build(case, kind, n)
        out[kind] = case
    out["wedge"] = prepared_coarse_hopper(tmp_path_factory.mktemp("wedge"))
    return out


@pytest.mark.parametrize("kind", ["hex", "poly", "wedge"])
@pytest.mark.parametrize("fixed", [False, True])
def test_fused_gauss_equals_gauss_linear(grad_meshes, kind, fixed):
    """Scalar and vector gradients, zeroGradient or fixedValue patches:
    no value differs in any bit."""
    _, r = _run(grad_meshes[kind], *(["-fixedValue"] if fixed else []))
    print(r)
    assert r["cells"] > 100
    assert r["differing.scalar"] == 0 and r["differing.vector"] == 0
    assert r["differingValues"] == 0


def test_fused_gauss_parallel(grad_meshes, tmp_path):
    """Two ranks: the processor faces' interpolation with the patch weights."""
    case = decomposed_copy(grad_meshes["hex"], tmp_path / "parallel")
    _, r = _run(case, "-fixedValue", mpi=True)
    assert r["differingValues"] == 0


def test_fused_gauss_comparison_sees_a_change(grad_meshes):
    """Negative control: OpenFOAM's input changed by one part in 1e12
    (-perturb) must give differing values and a non-zero exit."""
    proc, r = _run(grad_meshes["wedge"], "-perturb", check=False)
    assert proc.returncode != 0
    assert r["differing.scalar"] > 0 and r["differing.vector"] > 0


def test_fused_gauss_takes_only_linear(tmp_path):
    """fusedGauss with another interpolation stops the solver before its
    first step, naming fvSchemes and the interpolation."""
    case = prepared_coarse_hopper(tmp_path)
    fs = case.root / "system" / "fvSchemes"
    text, n = re.subn(r"default fusedGauss linear;", "default fusedGauss upwind;",
                      fs.read_text())
    assert n == 1
    fs.write_text(text)
    proc = case.run("granularSegregationFoam", check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert "fusedGauss takes only linear interpolation, found 'upwind'" in out
    assert "fvSchemes" in out
    assert not re.search(r"^Time = ", out, re.M)
