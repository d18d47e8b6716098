"""Parametric axisymmetric hopper (cylinder over a cone) as a blockMesh
wedge mesh.

The hopper axis is z, the orifice at z = 0, the cylinder-cone switch point at
z = coneHeight.  The slice spans +-sliceAngle/2 about the x-z plane; its two
sides are OpenFOAM wedge patches (front, back).  Patches: orifice (bottom),
walls (cone and cylinder), top (open top of the cylinder), front, back.

With --gmsh the same hopper is written as a gmsh .geo (unstructured
triangles rotated into one layer of prisms), see gmsh_geo().  With --ogrid
the full 3D hopper is written as a blockMesh O-grid (patches orifice,
walls, top; the wall the true cone and cylinder, no axis), see
ogrid_block_mesh_dict().

Usage: gsf hopper CASE [--cylinder-height 0.063 ...] [--gmsh | --ogrid]
"""
from __future__ import annotations

import argparse
import math
from dataclasses import dataclass
from pathlib import Path

from gsf.case.foamcase import HEADER as FOAM_HEADER

HEADER = FOAM_HEADER.format(cls="dictionary", loc="system", obj="blockMeshDict")


@dataclass
class Hopper:
    """Dimensions in metres, angles in degrees."""

    cylinder_diameter: float = 0.105
    cylinder_height: float = 0.063
    orifice_diameter: float = 0.025
    half_angle: float = 30.0
    slice_angle: float = 5.0

    @property
    def cone_height(self) -> float:
        dr = 0.5 * (self.cylinder_diameter - self.orifice_diameter)
        return dr / math.tan(math.radians(self.half_angle))

    @property
    def height(self) -> float:
        return self.cone_height + self.cylinder_height

    def radius_at(self, z: float) -> float:
        """Wall radius at height z above the orifice."""
        r0 = 0.5 * self.orifice_diameter
        R = 0.5 * self.cylinder_diameter
        if z >= self.cone_height:
            return R
        return r0 + (R - r0) * max(z, 0.0) / self.cone_height

    def volume_2pi(self) -> float:
        """Volume of the full 360 degree hopper [m3]."""
        r0 = 0.5 * self.orifice_diameter
        R = 0.5 * self.cylinder_diameter
        hc = self.cone_height
        cone = math.pi * hc / 3 * (R * R + R * r0 + r0 * r0)
        return cone + math.pi * R * R * self.cylinder_height


#: wedge -> full hopper: the mass (and rate) of the default 5 degree slice
#: times FULL_SCALE is that of the whole hopper
FULL_SCALE = 360.0 / Hopper().slice_angle


def block_mesh_dict(h: Hopper, nr: int, nz_cone: int, nz_cyl: int,
                    cone_grading: float = 1.0) -> str:
    """blockMeshDict text of the wedge mesh: two collapsed-hex blocks;
    cone_grading: blockMesh's expansion ratio (top cell / orifice cell) of
    the cone block's axial cells."""
    t = math.radians(0.5 * h.slice_angle)
    c, s = math.cos(t), math.sin(t)
    r0 = 0.5 * h.orifice_diameter
    R = 0.5 * h.cylinder_diameter
    hc, H = h.cone_height, h.height
    pts = [
        (0, 0, 0), (r0 * c, -r0 * s, 0), (r0 * c, r0 * s, 0),          # 0 1 2
        (0, 0, hc), (R * c, -R * s, hc), (R * c, R * s, hc),           # 3 4 5
        (0, 0, H), (R * c, -R * s, H), (R * c, R * s, H),              # 6 7 8
    ]
    verts = "\n".join(f"    ({x:.12g} {y:.12g} {z:.12g})" for x, y, z in pts)
    return HEADER + f"""
scale 1;

vertices
(
{verts}
);

blocks
(
    hex (0 1 2 0 3 4 5 3) ({nr} 1 {nz_cone}) simpleGrading (1 1 {cone_grading:.12g})
    hex (3 4 5 3 6 7 8 6) ({nr} 1 {nz_cyl}) simpleGrading (1 1 1)
);

edges ();

boundary
(
    orifice {{ type patch; faces ((0 2 1 0)); }}
    top     {{ type patch; faces ((6 7 8 6)); }}
    walls   {{ type wall;  faces ((1 2 5 4) (4 5 8 7)); }}
    front   {{ type wedge; faces ((0 1 4 3) (3 4 7 6)); }}
    back    {{ type wedge; faces ((0 3 5 2) (3 6 8 5)); }}
);

mergePatchPairs ();
"""


def _profile_geo(h: Hopper, cell_size: float, r_axis: float) -> str:
    """gmsh text of the hopper's r-z profile as Plane Surface(1) in the x-z
    plane, r_axis short of the axis."""
    r0 = 0.5 * h.orifice_diameter
    R = 0.5 * h.cylinder_diameter
    hc, H = h.cone_height, h.height
    return f"""lc = {cell_size};
Point(1) = {{{r_axis}, 0, 0, lc}};
Point(2) = {{{r0}, 0, 0, lc}};
Point(3) = {{{R}, 0, {hc}, lc}};
Point(4) = {{{R}, 0, {H}, lc}};
Point(5) = {{{r_axis}, 0, {H}, lc}};
Line(1) = {{1, 2}};   // orifice
Line(2) = {{2, 3}};   // cone wall
Line(3) = {{3, 4}};   // cylinder wall
Line(4) = {{4, 5}};   // top
Line(5) = {{5, 1}};   // axis
Curve Loop(1) = {{1, 2, 3, 4, 5}};
Plane Surface(1) = {{1}};
// quadrilaterals (Frontal-Delaunay triangles recombined by Blossom;
// the quad algorithm 8 segfaults in Debian's gmsh 4.8): the extrusion
// then gives hexahedra, on which the species transport is second order
// (validation/verification)
Mesh.Algorithm = 6;
Recombine Surface{{1}};"""


def gmsh_geo(h: Hopper, cell_size: float, r_axis: float = 2e-4) -> str:
    """gmsh .geo of the same hopper slice, unstructured: the r-z profile is
    meshed with quadrilaterals and rotated by the slice angle in one layer
    of hexahedra.  The profile stops r_axis short of the axis (a rotation of
    points on the axis would give degenerate cells); that sliver is a patch
    'axis' (slip for U).  Physical groups name the patches."""
    half = math.radians(0.5 * h.slice_angle)
    return f"""// Hopper slice: cylinder D={h.cylinder_diameter} H={h.cylinder_height}, cone
// half-angle {h.half_angle} deg, orifice {h.orifice_diameter}, slice {h.slice_angle} deg
{_profile_geo(h, cell_size, r_axis)}
Rotate {{{{0, 0, 1}}, {{0, 0, 0}}, {-half:.15g}}} {{ Surface{{1}}; }}
out[] = Extrude {{{{0, 0, 1}}, {{0, 0, 0}}, {2 * half:.15g}}} {{ Surface{{1}}; Layers{{1}}; Recombine; }};
// out[0] back, out[1] volume, out[2..6] from lines 1..5
Physical Surface("front") = {{1}};
Physical Surface("back") = {{out[0]}};
Physical Surface("orifice") = {{out[2]}};
Physical Surface("walls") = {{out[3], out[4]}};
Physical Surface("top") = {{out[5]}};
Physical Surface("axis") = {{out[6]}};
Physical Volume("hopper") = {{out[1]}};
Mesh.MshFileVersion = 2.2;
"""


def gmsh_geo_3d(h: Hopper, cell_size: float, r_axis: float = 2e-4) -> str:
    """gmsh .geo of the full 3D hopper: the same r-z profile revolved in
    four quarter turns (gmsh extrudes at most half a turn at once), meshed
    with hexahedra (quadrilaterals swept, one layer per cell size of arc at
    the wall).  As for the
    slice, the profile stops r_axis short of the axis, which leaves a thin
    'axis' patch (slip for U)."""
    layers = max(4, round(0.25 * math.pi * h.cylinder_diameter / cell_size))
    return f"""// Full 3D hopper: cylinder D={h.cylinder_diameter} H={h.cylinder_height}, cone
// half-angle {h.half_angle} deg, orifice {h.orifice_diameter}
{_profile_geo(h, cell_size, r_axis)}
s = 1;
orifice[] = {{}}; walls[] = {{}}; top[] = {{}}; axis[] = {{}}; vol[] = {{}};
For q In {{0:3}}
  out[] = Extrude {{{{0, 0, 1}}, {{0, 0, 0}}, Pi/2}} {{ Surface{{s}}; Layers{{{layers}}}; Recombine; }};
  s = out[0];
  vol[] += out[1];
  orifice[] += out[2]; walls[] += {{out[3], out[4]}}; top[] += out[5]; axis[] += out[6];
EndFor
Coherence;
Physical Surface("orifice") = {{orifice[]}};
Physical Surface("walls") = {{walls[]}};
Physical Surface("top") = {{top[]}};
Physical Surface("axis") = {{axis[]}};
Physical Volume("hopper") = {{vol[]}};
Mesh.MshFileVersion = 2.2;
"""


def cells_for(h: Hopper, dr: float) -> tuple[int, int, int]:
    """Radial and axial cell counts for a target cell size dr [m]."""
    nr = max(2, round(0.5 * h.cylinder_diameter / dr))
    return nr, max(2, round(h.cone_height / dr)), max(2, round(h.cylinder_height / dr))


def orifice_grading(height: float, cell_size: float, refine: float) -> tuple[int, float]:
    """Axial cells and expansion ratio of a block of the given height whose
    first cell (at the orifice) is cell_size / refine and whose cells grow
    geometrically to cell_size at its top: the fewest cells for which the
    first one is no larger than cell_size / refine."""
    if refine < 1:
        raise ValueError(f"orifice refinement {refine} < 1")
    if refine == 1:
        return max(2, round(height / cell_size)), 1.0
    first = cell_size / refine
    n = max(2, math.ceil(height / cell_size))
    while True:
        q = refine ** (1.0 / (n - 1))
        dz0 = height * (q - 1) / (q ** n - 1)
        if dz0 <= first * (1 + 1e-9):
            return n, refine
        n += 1


def write_wedge(case: Path, h: Hopper, cell_size: float, refine: float = 1.0) -> Path:
    """Write the case's system/blockMeshDict of the wedge at a cell size;
    refine > 1: axial cells of the cone graded from cell_size / refine at
    the orifice to cell_size at the top of the cone (the orifice's region
    and its free-fall arch resolved, the cylinder unchanged)."""
    nr, _, nzy = cells_for(h, cell_size)
    nzc, grading = orifice_grading(h.cone_height, cell_size, refine)
    out = Path(case) / "system" / "blockMeshDict"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(block_mesh_dict(h, nr, nzc, nzy, grading))
    return out


#: O-grid: radius of the core square's corners, as a fraction of the wall
#: radius at the same height; its sides bulge to OGRID_BULGE times the
#: half-side (between the straight 1 and the circle sqrt(2))
OGRID_CORE = 0.6
OGRID_BULGE = 1.1


def ogrid_cells(h: Hopper, cell_size: float) -> tuple[int, int]:
    """Cells of the full 3D O-grid for a target cell size at the cylinder
    wall: n along each side of the core square (a quarter of the
    circumference), m radially across the ring."""
    R = 0.5 * h.cylinder_diameter
    n = max(4, round(0.5 * math.pi * R / cell_size))
    a = OGRID_CORE * R / math.sqrt(2.0)
    m = max(2, round((R - 0.5 * (a + OGRID_CORE * R)) / cell_size))
    return n, m



def ogrid_block_mesh_dict(h: Hopper, n: int, m: int, nz_cone: int, nz_cyl: int,
                          cone_grading: float = 1.0) -> str:
    """blockMeshDict text of the full 3D hopper as an O-grid: per axial
    segment (cone, cylinder) a core block of n x n cells and four ring
    blocks of n x m, the wall edges arcs, so the cone and the cylinder
    walls are the true surfaces (not a staircase) and there is no axis
    (no collapsed cells).  The same axial cells as the wedge (cells_for,
    orifice_grading): the cone's cells graded by cone_grading from the
    orifice."""
    r0 = 0.5 * h.orifice_diameter
    R = 0.5 * h.cylinder_diameter
    levels = [(0.0, r0), (h.cone_height, R), (h.height, R)]
    pts, edges = [], []
    for k, (z, rw) in enumerate(levels):
        rc = OGRID_CORE * rw
        for j in range(4):                                   # core corners
            t = math.radians(45 + 90 * j)
            pts.append((rc * math.cos(t), rc * math.sin(t), z))
        for j in range(4):                                   # wall points
            t = math.radians(45 + 90 * j)
            pts.append((rw * math.cos(t), rw * math.sin(t), z))
        b = 8 * k
        rb = OGRID_BULGE * rc / math.sqrt(2.0)
        for j in range(4):
            t = math.radians(90 + 90 * j)
            j1 = (j + 1) % 4
            edges.append(f"    arc {b + j} {b + j1} ({rb * math.cos(t):.12g} "
                         f"{rb * math.sin(t):.12g} {z:.12g})")
            edges.append(f"    arc {b + 4 + j} {b + 4 + j1} ({rw * math.cos(t):.12g} "
                         f"{rw * math.sin(t):.12g} {z:.12g})")
    verts = "\n".join(f"    ({x:.12g} {y:.12g} {z:.12g})" for x, y, z in pts)

    def c(k, j):
        return 8 * k + j % 4

    def o(k, j):
        return 8 * k + 4 + j % 4

    blocks, orifice, top, walls = [], [], [], []
    for k, (nz, g) in enumerate([(nz_cone, cone_grading), (nz_cyl, 1.0)]):
        lo, hi = k, k + 1
        core = [c(lo, j) for j in range(4)] + [c(hi, j) for j in range(4)]
        blocks.append(f"    hex ({' '.join(map(str, core))}) ({n} {n} {nz}) "
                      f"simpleGrading (1 1 {g:.12g})")
        for j in range(4):
            ring = [c(lo, j + 1), c(lo, j), o(lo, j), o(lo, j + 1),
                    c(hi, j + 1), c(hi, j), o(hi, j), o(hi, j + 1)]
            blocks.append(f"    hex ({' '.join(map(str, ring))}) ({n} {m} {nz}) "
                          f"simpleGrading (1 1 {g:.12g})")
            walls.append(f"({o(lo, j)} {o(lo, j + 1)} {o(hi, j + 1)} {o(hi, j)})")
    orifice.append(f"({c(0, 0)} {c(0, 3)} {c(0, 2)} {c(0, 1)})")
    top.append(f"({c(2, 0)} {c(2, 1)} {c(2, 2)} {c(2, 3)})")
    for j in range(4):
        orifice.append(f"({c(0, j + 1)} {o(0, j + 1)} {o(0, j)} {c(0, j)})")
        top.append(f"({c(2, j + 1)} {c(2, j)} {o(2, j)} {o(2, j + 1)})")
    nl = "\n"
    return HEADER + f"""
scale 1;

vertices
(
{verts}
);

blocks
(
{nl.join(blocks)}
);

edges
(
{nl.join(edges)}
);

boundary
(
    orifice {{ type patch; faces ({' '.join(orifice)}); }}
    top     {{ type patch; faces ({' '.join(top)}); }}
    walls   {{ type wall;  faces ({' '.join(walls)}); }}
);

mergePatchPairs ();
"""


def write_ogrid(case: Path, h: Hopper, cell_size: float, refine: float = 1.0) -> Path:
    """Write the case's system/blockMeshDict of the full 3D O-grid at a cell
    size, the cone graded to the orifice as write_wedge's."""
    n, m = ogrid_cells(h, cell_size)
    _, _, nzy = cells_for(h, cell_size)
    nzc, grading = orifice_grading(h.cone_height, cell_size, refine)
    out = Path(case) / "system" / "blockMeshDict"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(ogrid_block_mesh_dict(h, n, m, nzc, nzy, grading))
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="Write a hopper wedge blockMeshDict (or the full 3D O-grid, or a gmsh .geo).")
    ap.add_argument("case", type=Path, help="case folder (system/ is written)")
    ap.add_argument("--cylinder-diameter", type=float, default=0.105)
    ap.add_argument("--cylinder-height", type=float, default=0.063)
    ap.add_argument("--orifice-diameter", type=float, default=0.025)
    ap.add_argument("--half-angle", type=float, default=30.0, help="cone half-angle [deg]")
    ap.add_argument("--slice-angle", type=float, default=5.0, help="wedge angle [deg]")
    ap.add_argument("--cell-size", type=float, default=0.005, help="target cell size [m]")
    ap.add_argument("--refine-orifice", type=float, default=1.0, metavar="N",
                    help="blockMesh wedge: axial cells of the cone graded from "
                         "cell-size/N at the orifice to cell-size at its top")
    ap.add_argument("--gmsh", action="store_true",
                    help="write system/hopper.geo (unstructured) instead of blockMeshDict")
    ap.add_argument("--full3d", action="store_true",
                    help="with --gmsh: the full 3D hopper instead of the wedge slice")
    ap.add_argument("--ogrid", action="store_true",
                    help="the full 3D hopper as a blockMesh O-grid (true cone and "
                         "cylinder walls, no axis; the wedge's axial cells and "
                         "--refine-orifice)")
    args = ap.parse_args(argv)

    h = Hopper(args.cylinder_diameter, args.cylinder_height, args.orifice_diameter,
               args.half_angle, args.slice_angle)
    if args.gmsh and args.refine_orifice != 1.0:
        ap.error("--refine-orifice is for the blockMesh wedge (gmsh: set the cell size)")
    if args.refine_orifice < 1.0:
        ap.error(f"--refine-orifice {args.refine_orifice}: must be at least 1")
    if args.gmsh:
        out = args.case / "system" / "hopper.geo"
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(gmsh_geo_3d(h, args.cell_size) if args.full3d
                       else gmsh_geo(h, args.cell_size))
        print(f"{out}: cone height {h.cone_height:.4f} m, cell size {args.cell_size}")
        return 0
    if args.ogrid and args.gmsh:
        ap.error("--ogrid is a blockMesh mesh: not with --gmsh")
    nr, _, nzy = cells_for(h, args.cell_size)
    nzc, grading = orifice_grading(h.cone_height, args.cell_size, args.refine_orifice)
    if args.ogrid:
        n, m = ogrid_cells(h, args.cell_size)
        out = write_ogrid(args.case, h, args.cell_size, args.refine_orifice)
        print(f"{out}: cone height {h.cone_height:.4f} m, O-grid core {n} x {n}, ring "
              f"4 x {n} x {m}, axial {nzc} + {nzy}, {(n * n + 4 * n * m) * (nzc + nzy)} cells"
              + (f", cone graded {grading:g}" if grading != 1 else ""))
        return 0
    out = write_wedge(args.case, h, args.cell_size, args.refine_orifice)
    print(f"{out}: cone height {h.cone_height:.4f} m, cells {nr} x ({nzc} + {nzy})"
          + (f", cone graded {grading:g} (orifice cell {args.cell_size / grading:g} m)"
             if grading != 1 else ""))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
