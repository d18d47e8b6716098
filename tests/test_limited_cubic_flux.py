"""The fused limitedCubic face flux (src/granularSegregation/limitedCubicFlux,
the species transport's div(phi,f) and div(phiDrift,f)) against OpenFOAM's
fvc::flux with the same scheme, and the vanLeer face values of the closures'
shares (limitedFaceValues) against the vanLeer scheme (Test-limitedCubicFlux):
the same values bit for bit on random fields of hexahedra, polyhedra, the short hopper's
wedge and two ranks, for k = 1 and k = 0.5; another scheme goes through
fvc::flux itself; the comparison must see a change of one part in 1e12
(negative control).
"""
import re

import pytest

from builders import decomposed_copy, prepared_coarse_hopper, run_test_app
from gsf.case.foamcase import Case
from gsf.mesh import testmeshes as meshes

ENTRIES = """    div(phi,psi)    Gauss limitedCubic 1;
    div(phi,psiHalf) Gauss limitedCubic 0.5;
    div(phi,psiVanLeer) Gauss vanLeer;
"""


def _add_schemes(case: Case) -> None:
    fs = case.root / "system" / "fvSchemes"
    text, n = re.subn(r"divSchemes\s*\{", "divSchemes\n{\n" + ENTRIES, fs.read_text(), count=1)
    assert n == 1
    fs.write_text(text)


def _run(case: Case, *args: str, mpi: bool = False, check: bool = True):
    return run_test_app(case, "Test-limitedCubicFlux", *args, mpi=mpi, check=check, log="log.flux")


@pytest.fixture(scope="module")
def flux_meshes(tmp_path_factory):
    """Hexahedra and polyhedra of a square; the short hopper's 5 mm wedge."""
    out = {}
    for kind, n in (("hex", 12), ("poly", 4)):
        case = Case(tmp_path_factory.mktemp(kind))
        meshes.build(case, kind, n)
        out[kind] = case
    out["wedge"] = prepared_coarse_hopper(tmp_path_factory.mktemp("wedge"))
    for case in out.values():
        _add_schemes(case)
    return out


@pytest.mark.parametrize("kind", ["hex", "poly", "wedge"])
@pytest.mark.parametrize("scheme", ["div(phi,psi)", "div(phi,psiHalf)", "div(phi,psiVanLeer)"])
def test_limited_cubic_flux_equals_fvc_flux(flux_meshes, kind, scheme):
    """Random psi and phi on every face: no face flux differs in any bit."""
    for fixed in ([], ["-fixedValue"]):
        _, r = _run(flux_meshes[kind], "-scheme", scheme, *fixed)
        print(kind, scheme, fixed, r)
        assert r["faces"] > 100
        assert r["differingFluxes"] == 0 and r["differingVanLeerValues"] == 0
        assert r["differingFaces"] == 0


def test_limited_cubic_flux_parallel(flux_meshes, tmp_path):
    """Two ranks: the processor faces' limiter from both sides' values and
    gradients."""
    case = decomposed_copy(flux_meshes["hex"], tmp_path / "parallel")
    _, r = _run(case, "-fixedValue", mpi=True)
    assert r["differingFaces"] == 0


def test_limited_cubic_flux_comparison_sees_a_change(flux_meshes):
    """Negative control: OpenFOAM's input changed by one part in 1e12
    (-perturb) must give differing faces and a non-zero exit."""
    proc, r = _run(flux_meshes["wedge"], "-perturb", check=False)
    assert proc.returncode != 0
    assert r["differingFluxes"] > 0 and r["differingVanLeerValues"] > 0
