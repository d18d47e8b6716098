"""The parametric hopper (gsf.mesh.hopper.Hopper) in full 3D for snappyHexMesh:
a closed STL surface with three named solids (walls, orifice, top), a
blockMesh background box, and the snappyHexMesh and surfaceFeatureExtract
dictionaries.

The hopper axis is z, the orifice at z = 0 (as the wedge).  The surface is
triangulated with `segments` facets around the axis; its sharp edges (the
orifice rim, the cone-cylinder junction, the top rim) are extracted as
features so that snapping keeps them.

--refine-orifice L (issue 12, the 3D counterpart of gsf hopper
--refine-orifice): a refinement region, a cylinder of the orifice's radius
plus two background cells, from below the orifice to one orifice diameter
above it (the free-fall arch and the orifice's first rows of cells), at L
levels of snappyHexMesh's refinement (cells of cell-size / 2^L; the
orifice faces at the same level); snappyHexMesh grades the cells back to
the background size over nCellsBetweenLevels (2) cells per level.  L = 0
writes the uniform mesh's dictionaries byte for byte.

Usage: gsf hopper3d CASE [--cell-size 0.005]
       [--cylinder-height 0.079] [--segments 96] [--refine-orifice L]
"""
from __future__ import annotations

import argparse
import math
from pathlib import Path

from gsf.case.foamcase import HEADER
from gsf.mesh.hopper import Hopper


def _ring(r: float, z: float, n: int) -> list[tuple[float, float, float]]:
    return [(r * math.cos(2 * math.pi * k / n), r * math.sin(2 * math.pi * k / n), z)
            for k in range(n)]


def _solid(name: str, tris) -> str:
    out = [f"solid {name}"]
    for a, b, c in tris:
        ux, uy, uz = (b[i] - a[i] for i in range(3))
        vx, vy, vz = (c[i] - a[i] for i in range(3))
        nx, ny, nz = uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx
        m = math.sqrt(nx * nx + ny * ny + nz * nz) or 1.0
        out.append(f"  facet normal {nx / m:.9g} {ny / m:.9g} {nz / m:.9g}")
        out.append("    outer loop")
        for p in (a, b, c):
            out.append(f"      vertex {p[0]:.9g} {p[1]:.9g} {p[2]:.9g}")
        out.append("    endloop")
        out.append("  endfacet")
    out.append(f"endsolid {name}")
    return "\n".join(out) + "\n"


def stl(h: Hopper, segments: int, cell: float) -> str:
    """Closed surface, normals outward: walls (cone + cylinder, split into
    bands of about one cell), orifice disk (z = 0), top disk."""
    r0, R = 0.5 * h.orifice_diameter, 0.5 * h.cylinder_diameter
    zc, zt = h.cone_height, h.height
    n = segments
    profile = []
    nc = max(2, round(math.hypot(R - r0, zc) / cell))
    profile += [(r0 + (R - r0) * k / nc, zc * k / nc) for k in range(nc + 1)]
    ny = max(2, round((zt - zc) / cell))
    profile += [(R, zc + (zt - zc) * k / ny) for k in range(1, ny + 1)]
    rings = [_ring(r, z, n) for r, z in profile]
    walls = []
    for lo, hi in zip(rings[:-1], rings[1:]):
        for k in range(n):
            a, b = lo[k], lo[(k + 1) % n]
            c, d = hi[(k + 1) % n], hi[k]
            walls += [(a, b, c), (a, c, d)]
    def disk(ring, z, down):
        centre = (0.0, 0.0, z)
        tris = []
        for k in range(n):
            a, b = ring[k], ring[(k + 1) % n]
            tris.append((centre, b, a) if down else (centre, a, b))
        return tris
    return (_solid("walls", walls) + _solid("orifice", disk(rings[0], 0.0, True))
            + _solid("top", disk(rings[-1], zt, False)))


def block_mesh_dict(h: Hopper, cell: float) -> str:
    R = 0.5 * h.cylinder_diameter
    m = 2 * cell
    x0, x1 = -R - m, R + m
    z0, z1 = -m, h.height + m
    nx = math.ceil((x1 - x0) / cell)
    nz = math.ceil((z1 - z0) / cell)
    v = [(x0, x0, z0), (x1, x0, z0), (x1, x1, z0), (x0, x1, z0),
         (x0, x0, z1), (x1, x0, z1), (x1, x1, z1), (x0, x1, z1)]
    verts = "\n".join(f"    ({a:.9g} {b:.9g} {c:.9g})" for a, b, c in v)
    return (HEADER.format(cls="dictionary", loc="system", obj="blockMeshDict")
            + f"scale 1;\nvertices\n(\n{verts}\n);\nblocks\n(\n"
            f"    hex (0 1 2 3 4 5 6 7) ({nx} {nx} {nz}) simpleGrading (1 1 1)\n);\n"
            "edges ();\nboundary\n(\n    background { type patch; faces ((0 3 2 1) (4 5 6 7)"
            " (0 1 5 4) (1 2 6 5) (2 3 7 6) (3 0 4 7)); }\n);\n")


def orifice_region(h: Hopper, cell: float, level: int) -> tuple[str, str, str]:
    """The geometry entry, the refinementRegions entry and the orifice's
    surface level of a refined orifice (empty and (0 0) for level 0)."""
    if level <= 0:
        return "", "", "(0 0)"
    r = 0.5 * h.orifice_diameter + 2 * cell
    z0, z1 = -2 * cell, h.orifice_diameter
    geometry = f"""    orificeRegion
    {{
        // the orifice and its free-fall arch: refined {level} levels
        type    searchableCylinder;
        point1  (0 0 {z0:.9g});
        point2  (0 0 {z1:.9g});
        radius  {r:.9g};
    }}
"""
    region = f"orificeRegion {{ mode inside; levels ((1e15 {level})); }}"
    return geometry, region, f"({level} {level})"


def snappy_dict(h: Hopper, cell: float = 0.005, refine_level: int = 0) -> str:
    geometry, region, orifice_level = orifice_region(h, cell, refine_level)
    regions = f"refinementRegions {{ {region} }}" if region else "refinementRegions { }"
    return HEADER.format(cls="dictionary", loc="system", obj="snappyHexMeshDict") + f"""
castellatedMesh true;
snap            true;
addLayers       false;

geometry
{{
    hopper.stl
    {{
        type    triSurfaceMesh;
        name    hopper;
        // patch names as the wedge case: walls, orifice, top
        regions {{ walls {{ name walls; }} orifice {{ name orifice; }} top {{ name top; }} }}
    }}
{geometry}}}

castellatedMeshControls
{{
    maxLocalCells   1000000;
    maxGlobalCells  4000000;
    minRefinementCells 0;
    nCellsBetweenLevels 2;
    features ( {{ file "hopper.eMesh"; level 0; }} );
    refinementSurfaces
    {{
        hopper
        {{
            level (0 0);
            regions
            {{
                walls   {{ level (0 0); patchInfo {{ type wall; }} }}
                orifice {{ level {orifice_level}; patchInfo {{ type patch; }} }}
                top     {{ level (0 0); patchInfo {{ type patch; }} }}
            }}
        }}
    }}
    resolveFeatureAngle 30;
    {regions}
    locationInMesh (1e-4 2e-4 {0.5 * h.height:.6g});
    allowFreeStandingZoneFaces true;
}}

snapControls
{{
    nSmoothPatch    3;
    tolerance       2.0;
    nSolveIter      50;
    nRelaxIter      5;
    nFeatureSnapIter 10;
    implicitFeatureSnap false;
    explicitFeatureSnap true;
    multiRegionFeatureSnap true;
}}

addLayersControls
{{
    relativeSizes true;
    layers {{ }}
    expansionRatio 1.0;
    finalLayerThickness 0.3;
    minThickness 0.1;
    nGrow 0;
    featureAngle 60;
    nRelaxIter 3;
    nSmoothSurfaceNormals 1;
    nSmoothNormals 3;
    nSmoothThickness 10;
    maxFaceThicknessRatio 0.5;
    maxThicknessToMedialRatio 0.3;
    minMedianAxisAngle 90;
    nBufferCellsNoExtrude 0;
    nLayerIter 50;
}}

meshQualityControls
{{
    #includeEtc "caseDicts/meshQualityDict"
    nSmoothScale    4;
    errorReduction  0.75;
}}

mergeTolerance 1e-6;
"""


def feature_dict() -> str:
    return HEADER.format(cls="dictionary", loc="system", obj="surfaceFeatureExtractDict") + """
hopper.stl
{
    extractionMethod    extractFromSurface;
    includedAngle       150;
    writeObj            no;
}
"""


def write(case: Path, h: Hopper, cell: float, segments: int, refine_level: int = 0) -> None:
    tri = case / "constant" / "triSurface"
    tri.mkdir(parents=True, exist_ok=True)
    (tri / "hopper.stl").write_text(stl(h, segments, cell))
    sysd = case / "system"
    sysd.mkdir(parents=True, exist_ok=True)
    (sysd / "blockMeshDict").write_text(block_mesh_dict(h, cell))
    (sysd / "snappyHexMeshDict").write_text(snappy_dict(h, cell, refine_level))
    (sysd / "surfaceFeatureExtractDict").write_text(feature_dict())


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("case", type=Path)
    ap.add_argument("--cell-size", type=float, default=0.005)
    ap.add_argument("--cylinder-height", type=float, default=0.079)
    ap.add_argument("--segments", type=int, default=96,
                    help="facets around the axis")
    ap.add_argument("--refine-orifice", type=int, default=0, metavar="L",
                    help="refinement levels of the orifice region (cells of "
                         "cell-size / 2^L there; 0: uniform)")
    a = ap.parse_args()
    if a.refine_orifice < 0:
        ap.error(f"--refine-orifice {a.refine_orifice}: must be 0 or more")
    h = Hopper(cylinder_height=a.cylinder_height)
    write(a.case, h, a.cell_size, a.segments, a.refine_orifice)
    print(f"wrote {a.case}/constant/triSurface/hopper.stl and the blockMesh, "
          "snappyHexMesh and surfaceFeatureExtract dictionaries")


if __name__ == "__main__":
    main()
