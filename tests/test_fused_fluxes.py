"""Two fused loops of the species transport against the OpenFOAM field
expressions they replace (Test-fusedFluxes): shearInduced's drift flux of
eq. (4b) and netOutflow (fvc::surfaceIntegrate's sums), the same values bit
for bit on random fields of hexahedra, polyhedra, the short hopper's wedge
and two ranks (processor patches); the comparison must see a change of one
part in 1e12 (negative control).
"""
import pytest

from builders import decomposed_copy, prepared_coarse_hopper, run_test_app
from gsf.case.boxes import write_granular
from gsf.case.foamcase import Case
from gsf.mesh import testmeshes as meshes

SHEAR_INDUCED = """model shearInduced;
shearInducedCoeffs { eta { fines 2.1e-7; coarse 2.5e-6; } U0 1e-4; }"""


def _run(case: Case, *args: str, mpi: bool = False, check: bool = True):
    return run_test_app(case, "Test-fusedFluxes", *args, mpi=mpi, check=check,
                        log="log.fusedFluxes")


def _box(root, kind: str, n: int) -> Case:
    case = Case(root)
    meshes.build(case, kind, n)
    write_granular(case, segregation=SHEAR_INDUCED)
    boundary = (case.root / "constant" / "polyMesh" / "boundary").read_text()
    lines = ["    walls { type zeroGradient; }"]
    if "frontAndBack" in boundary:
        empty = "empty" in boundary.split("frontAndBack", 1)[1].split("}", 1)[0]
        lines.append(f"    frontAndBack {{ type {'empty' if empty else 'zeroGradient'}; }}")
    for species, f in (("fines", 0.3), ("coarse", 0.2)):
        case.write_scalar_field(f"f.{species}", f, "\n".join(lines))
    return case


@pytest.fixture(scope="module")
def flux_meshes(tmp_path_factory):
    """Hexahedra and polyhedra of a square; the short hopper's 5 mm wedge."""
    return {
        "hex": _box(tmp_path_factory.mktemp("hex"), "hex", 12),
        "poly": _box(tmp_path_factory.mktemp("poly"), "poly", 4),
        "wedge": prepared_coarse_hopper(tmp_path_factory.mktemp("wedge")),
    }


@pytest.mark.parametrize("kind", ["hex", "poly", "wedge"])
def test_fused_fluxes_equal_field_expressions(flux_meshes, kind):
    """Random U and face flux: no face or cell differs in any bit."""
    for seed in ("1", "2"):
        _, r = _run(flux_meshes[kind], "-seed", seed)
        print(kind, seed, r)
        assert r["faces"] > 100 and r["driftingSpecies"] == 2
        assert r["differingDriftFaces"] == 0 and r["differingOutflowCells"] == 0


def test_fused_fluxes_parallel(flux_meshes, tmp_path):
    """Two ranks of the wedge: the processor faces' direction from the
    neighbours' patch values."""
    case = decomposed_copy(flux_meshes["wedge"], tmp_path / "parallel")
    _, r = _run(case, mpi=True)
    assert r["differingDriftFaces"] == 0 and r["differingOutflowCells"] == 0


def test_fused_fluxes_comparison_sees_a_change(flux_meshes):
    """Negative control: OpenFOAM's input changed by one part in 1e12
    (-perturb) must give differing faces and cells and a non-zero exit."""
    proc, r = _run(flux_meshes["wedge"], "-perturb", check=False)
    assert proc.returncode != 0
    assert r["differingDriftFaces"] > 0 and r["differingOutflowCells"] > 0
