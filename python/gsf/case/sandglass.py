"""The planar sandglass of Staron, Lagrée and Popinet (2012) as in Basilisk's
mu(I) sandbox (P.-Y. Lagrée, sandbox/M1EMN/Exemples/granular_sandglass.c),
in its dimensionless form: lengths in units of the silo's length unit L,
g = 1, grain density 1, time in sqrt(L/g).

A box 5 wide and 5 tall (x horizontal, z up, one cell deep in y), grains
(f = 1, no packing fraction) filled to 4.5, an orifice of half-width W
centred in the floor; no-slip floor and side walls, p = 0 at the top and in
the orifice.  mu(I) with mu_s 0.32, Delta mu 0.28, I_0 0.4, d = 1/30, the
viscosity capped at 1e4 and floored at sqrt(d^3); air of density 1e-4 and
viscosity 1e-5.  The flow rate Q is the largest -dV/dt (V the grain volume
per unit depth) sampled every 0.05 over t <= 4, as the reference computes it.

The mesh is three blocks across the floor, split at the orifice edges so
that the orifice is exactly 2W wide: `n` cells across the box (the
reference's resolution is 128).  `refine` > 1 grades the cells towards the
orifice and its arch: the cells at the orifice are `refine` times smaller
than `5/n`, growing geometrically away from it in x and z.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Sequence

import numpy as np

from gsf.case import templates as T
from gsf.case.foamcase import Case

#: The reference points (W, Q) of Basilisk's REFCASES/outWQ_granular_sandglass.dat
#: (computed at 128 cells across the box, air density 1e-4, viscosity 1e-5)
REFERENCE = (
    (0.157, 0.297743),
    (0.235125, 0.515287),
    (0.31325, 0.775618),
    (0.391375, 1.067071),
    (0.4695, 1.384521),
    (0.547625, 1.723369),
)

#: The box and the fill
WIDTH = 5.0
HEIGHT = 5.0
FILL = 4.5

#: Sampling interval and window of the rate, as the reference's event debit
SAMPLE = 0.05
T_END = 4.0


@dataclass
class Sandglass:
    """One sandglass case."""

    W: float                     # orifice half-width
    n: int = 64                  # cells across the box (uniform part)
    refine: float = 1.0          # cell size ratio box/orifice (1: uniform)
    d: float = 1.0 / 30          # grain diameter
    mus: float = 0.32
    dmu: float = 0.28
    I0: float = 0.4
    mu_max: float = 1e4
    mu_min: float | None = None  # None: sqrt(d^3)
    rho_air: float = 1e-4
    mu_air: float = 1e-5
    stress: str = "full"         # viscousStress: full | paper
    end_time: float = T_END
    max_co: float = 0.5
    max_delta_t: float = 0.01    # the reference's DT
    write_interval: float = 0.5
    face_viscosity: str = "linear"  # faceViscosity: linear | harmonic
    extra_solution: dict = field(default_factory=dict)

    @property
    def floor(self) -> float:
        return math.sqrt(self.d ** 3) if self.mu_min is None else self.mu_min


def _graded(length: float, h_far: float, h_near: float, near_end: bool
            ) -> tuple[int, float]:
    """Cells and blockMesh expansion ratio (last cell over first) of an edge
    of `length` whose cells grow geometrically from h_near at one end
    (near_end True: the end, False: the start) to h_far at the other."""
    if h_near >= h_far * (1 - 1e-9):
        return max(1, round(length / h_far)), 1.0
    big = h_far / h_near
    best = None
    for n in range(2, 100000):
        r = big ** (1.0 / (n - 1))
        h1 = length * (r - 1) / (r ** n - 1)
        if best is None or abs(h1 - h_near) < abs(best[1] - h_near):
            best = (n, h1)
        if h1 < h_near:
            break
    n = best[0]
    return n, (1.0 / big if near_end else big)


def block_mesh_dict(s: Sandglass) -> str:
    """Three columns of blocks (left wall, orifice, right wall) in two rows
    (near the floor, above), graded towards the orifice when refine > 1."""
    h = WIDTH / s.n
    hn = h / s.refine
    a, b = WIDTH / 2 - s.W, WIDTH / 2 + s.W
    xs = [0.0, a, b, WIDTH]
    n_orifice = max(2, round(2 * s.W / hn))
    # the left and right blocks: fine at the orifice edge
    nl, gl = _graded(a, h, hn, near_end=True)
    nr, gr = _graded(WIDTH - b, h, hn, near_end=False)
    if s.refine > 1:
        # the row above the floor: fine at the floor, the arch's height ~ 2W
        z1 = min(HEIGHT / 2, max(4 * s.W, 10 * hn))
        nz1, gz1 = _graded(z1, h, hn, near_end=False)
        nz2 = max(1, round((HEIGHT - z1) / h))
        zs = [0.0, z1, HEIGHT]
        rows = [(nz1, gz1), (nz2, 1.0)]
    else:
        zs = [0.0, HEIGHT]
        rows = [(max(1, round(HEIGHT / h)), 1.0)]
    depth = h
    verts = []
    for z in zs:
        for y in (0.0, depth):
            for x in xs:
                verts.append((x, y, z))
    nx = len(xs)

    def vid(i: int, j: int, k: int) -> int:
        return k * 2 * nx + j * nx + i

    cols = [(nl, gl), (n_orifice, 1.0), (nr, gr)]
    blocks = []
    for k, (nz, gz) in enumerate(rows):
        for i, (ncx, gx) in enumerate(cols):
            v = [vid(i, 0, k), vid(i + 1, 0, k), vid(i + 1, 1, k), vid(i, 1, k),
                 vid(i, 0, k + 1), vid(i + 1, 0, k + 1), vid(i + 1, 1, k + 1),
                 vid(i, 1, k + 1)]
            blocks.append(
                f"    hex ({' '.join(map(str, v))}) ({ncx} 1 {nz}) "
                f"simpleGrading ({gx:.12g} 1 {gz:.12g})")

    nrow = len(rows)
    floor_wall = [f"({vid(i, 0, 0)} {vid(i, 1, 0)} {vid(i + 1, 1, 0)} {vid(i + 1, 0, 0)})"
                  for i in (0, 2)]
    orifice = f"({vid(1, 0, 0)} {vid(1, 1, 0)} {vid(2, 1, 0)} {vid(2, 0, 0)})"
    top = [f"({vid(i, 0, nrow)} {vid(i + 1, 0, nrow)} {vid(i + 1, 1, nrow)} {vid(i, 1, nrow)})"
           for i in range(3)]
    sides = []
    for k in range(nrow):
        sides.append(f"({vid(0, 0, k)} {vid(0, 0, k + 1)} {vid(0, 1, k + 1)} {vid(0, 1, k)})")
        sides.append(f"({vid(3, 0, k)} {vid(3, 1, k)} {vid(3, 1, k + 1)} {vid(3, 0, k + 1)})")
    fb = []
    for k in range(nrow):
        for i in range(3):
            fb.append(f"({vid(i, 0, k)} {vid(i + 1, 0, k)} {vid(i + 1, 0, k + 1)} {vid(i, 0, k + 1)})")
            fb.append(f"({vid(i, 1, k)} {vid(i, 1, k + 1)} {vid(i + 1, 1, k + 1)} {vid(i + 1, 1, k)})")
    vtext = "\n".join(f"    ({x:.12g} {y:.12g} {z:.12g})" for x, y, z in verts)
    return (
        f"scale 1;\nvertices\n(\n{vtext}\n);\nblocks\n(\n" + "\n".join(blocks)
        + "\n);\nedges ();\nboundary\n(\n"
        f"    orifice {{ type patch; faces ({orifice}); }}\n"
        f"    top {{ type patch; faces ({' '.join(top)}); }}\n"
        f"    walls {{ type wall; faces ({' '.join(floor_wall + sides)}); }}\n"
        f"    frontAndBack {{ type empty; faces ({' '.join(fb)}); }}\n"
        ");\nmergePatchPairs ();\n"
    )


def granular_properties(s: Sandglass) -> str:
    viscosity = (
        "model muI;\nmuICoeffs\n{\n"
        f"    mus {s.mus:.12g};\n    mu2 {s.mus + s.dmu:.12g};\n"
        f"    I0 {s.I0:.12g};\n    muMax {s.mu_max:.12g};\n"
        f"    muMin {s.floor:.12g};\n}}"
    )
    return T.granular_properties(
        {"grains": (s.d, 1.0)}, f_max=1.0, viscosity=viscosity,
        air=(s.rho_air, s.mu_air),
        extra=f"viscousStress {s.stress};\n" + (
            f"faceViscosity {s.face_viscosity};\n"
            if s.face_viscosity != "linear" else ""),
    )


def build(root: Path, s: Sandglass) -> Case:
    """Write and mesh the case (fields set, ready to run)."""
    case = Case(root)
    functions = T.discharge_function(["orifice"])
    case.write("system/controlDict",
               T.control_dict(s.end_time, 1e-3, write_interval=s.write_interval,
                              adjust=True, max_co=s.max_co,
                              max_species_co=s.max_co, functions=functions
                              ).replace("maxDeltaT       1;",
                                        f"maxDeltaT       {s.max_delta_t:.12g};"))
    case.write("system/fvSchemes", T.fv_schemes())
    sol = dict(n_correctors=3, momentum_predictor=True, krylov_u=True,
               c_alpha=1.0)
    sol.update(s.extra_solution)
    case.write("system/fvSolution", T.fv_solution(**sol))
    case.write("constant/g", T.gravity((0.0, 0.0, -1.0)),
               cls="uniformDimensionedVectorField")
    case.write("constant/granularProperties", granular_properties(s))
    case.write("system/blockMeshDict", block_mesh_dict(s))
    case.run("blockMesh")
    z = case.cell_centres()[:, 2]
    open_f = "{ type inletOutlet; inletValue uniform 0; value uniform 0; }"
    sides = "    frontAndBack { type empty; }"
    case.write_scalar_field(
        "f.grains", np.where(z < FILL, 1.0, 0.0),
        f"    orifice {open_f}\n    top {open_f}\n"
        f"    walls {{ type zeroGradient; }}\n{sides}")
    open_u = "{ type pressureInletOutletVelocity; value uniform (0 0 0); }"
    case.write_vector_field(
        "U", (0.0, 0.0, 0.0),
        f"    orifice {open_u}\n    top {open_u}\n    walls {{ type noSlip; }}\n{sides}")
    open_p = "{ type totalPressure; p0 uniform 0; value uniform 0; }"
    case.write_scalar_field(
        "p_rgh", 0.0,
        f"    orifice {open_p}\n    top {open_p}\n"
        f"    walls {{ type fixedFluxPressure; value uniform 0; }}\n{sides}",
        dims="[1 -1 -2 0 0 0 0]")
    return case


#: The orifice's boundary conditions once it is closed (a no-slip wall)
CLOSED = {
    "U": "orifice { type noSlip; }",
    "p_rgh": "orifice { type fixedFluxPressure; value uniform 0; }",
    "f.grains": "orifice { type zeroGradient; }",
}


def close_orifice(case: Case, time: str) -> None:
    """Close the orifice in the fields of a written time (the restart
    point): the bed comes to rest on a floor without a hole."""
    from gsf.case import dictedit

    for name, entry in CLOSED.items():
        path = case.root / time / name
        text = path.read_text()
        e = dictedit.find(text, "boundaryField/orifice")
        if e is None:
            raise KeyError(f"{path}: no boundaryField/orifice")
        path.write_text(text[:e.start] + entry + text[e.end:])


def rate(time: Sequence[float], volume: Sequence[float],
         sample: float = SAMPLE, t_end: float = T_END) -> tuple[float, np.ndarray, np.ndarray]:
    """The reference's Q: the largest -(V(t_k) - V(t_k-1))/sample over the
    samples t_k = k sample <= t_end (V interpolated linearly in time between
    the solver's steps).  Returns Q and the sampled (t, V)."""
    t = np.asarray(time, float)
    v = np.asarray(volume, float)
    tk = np.arange(0.0, min(t_end, t[-1]) + 1e-9, sample)
    vk = np.interp(tk, t, v)
    q = -np.diff(vk) / sample
    return (float(q.max()) if q.size else 0.0), tk, vk


def depth(case: Case) -> float:
    """The mesh's depth (y extent): volumes per unit depth divide by it."""
    pts = case.cell_centres()
    return float(2 * pts[:, 1].mean())
