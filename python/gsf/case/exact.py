"""Cases with known answers for the species transport (eq. 2 with the drift
fluxes of eqs. 3, 4a-4c), each run and compared with the exact answer:

1. ``slice``: a sharp slice carried once round a periodic channel by a
   prescribed uniform flow, all coefficients zero: exact translation.
2. ``column``: a closed column with percolation and diffusion (4a, 4c):
   the analytic steady state, and the transient against a converged
   (finest) reference.
3. ``shear``: plane shear u = gamma (z - H/2) e_x with shear-induced drift
   (4b) balanced by diffusion (4a); the steady profile is derived below.
4. ``mms``: a manufactured solution of eq. 2 with all three mechanisms on
   a smooth field in a prescribed cellular flow, on hexahedra, gmsh
   tetrahedra and polyhedra (polyDualMesh).
5. ``long``: mass and bounds over 10^5 steps of a small closed case.

Derivation of case 3.  Bulk u = gamma z' e_x, z' = z - H/2, walls at z = 0
and H; the fines (eta, D) drift with v_S = eta (grad(u_x + u_y + u_z))/
(|u| + U0) = eta gamma/(gamma |z'| + U0) e_z.  At steady state the drift
flux f (v_S - D f') vanishes (the walls let nothing through), so
f' = (eta/D) gamma/(gamma |z'| + U0) and

    f(z) = M + (eta/D) sign(z') ln(1 + gamma |z'|/U0),

the constant M being the mean fines fraction (the log term is odd about
the mid-plane).  Without the regularisation (U0 = 0) the profile has a log
singularity where the velocity vanishes; with U0 it is smooth on the scale
U0/gamma, which the mesh must resolve.

The manufactured solution (case 4): box [0, L]^2 in the x-z plane, cellular
flow psi = U L/pi sin(pi x/L) sin(pi z/L); fines f1 = A s^2 with
s = sin(pi x/L) sin(pi z/L), a function of psi, so the exact solution is
carried unchanged (u.grad f1 = 0) and vanishes with its normal gradient at
the walls; coarse f2 = F2 uniform (no drift).  The source S = div(f1 v_S +
f1 v_P - D f1 grad f1) is evaluated at the cell centres (sympy) and enters
through the scalarFieldSource fvOption.  The run starts from the exact
field and is compared with it after one time unit L/U.

The study that runs them and writes the tables is gsf.studies.verification
(``gsf verification``); the speed-accuracy and stability studies and the
tests build their cases from here.
"""
from __future__ import annotations

import math
import re
import shutil
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Sequence

import numpy as np

from gsf.case import templates as T
from gsf.case.boxes import (BINARY, EMPTY_SIDES, setup_system, slice_channel,
                       write_granular)
from gsf.case.foamcase import Case, block_mesh_box
from gsf.mesh import testmeshes as meshes

RATIO = BINARY["fines"][0] / BINARY["coarse"][0]
G = 9.81


# -- common ------------------------------------------------------------------

@dataclass
class Errors:
    """Volume-weighted error norms of a cell field against the exact one."""
    l1: float
    l2: float
    linf: float

    @staticmethod
    def of(value: np.ndarray, exact: np.ndarray, vol: np.ndarray) -> "Errors":
        e = np.abs(value - exact)
        w = vol / vol.sum()
        return Errors(float((w * e).sum()), float(np.sqrt((w * e * e).sum())),
                      float(e.max()))


def orders(h: Sequence[float], err: Sequence[float]) -> list[float]:
    """Observed orders between successive refinements."""
    return [math.log(err[i] / err[i + 1]) / math.log(h[i] / h[i + 1])
            for i in range(len(h) - 1)]


def prescribed(profile: str) -> str:
    """bulkFlow dictionary body for a prescribed profile's coefficients."""
    return f"bulkFlow\n{{\n    model prescribed;\n    prescribedCoeffs\n    {{\n{profile}\n    }}\n}}\n"


def plane_fields(case: Case, kind: str, fines, coarse) -> None:
    """f.fines, f.coarse, U, p_rgh on a meshes.build() box (walls +
    frontAndBack); U is overwritten by the prescribed flow."""
    side = (EMPTY_SIDES if meshes.is_planar(kind)
            else "    frontAndBack { type zeroGradient; }")
    side_u = (EMPTY_SIDES if meshes.is_planar(kind)
              else "    frontAndBack { type fixedValue; value uniform (0 0 0); }")
    bc = "    walls { type zeroGradient; }\n" + side
    case.write_scalar_field("f.fines", fines, bc)
    case.write_scalar_field("f.coarse", coarse, bc)
    case.write_vector_field(
        "U", (0.0, 0.0, 0.0),
        "    walls { type fixedValue; value uniform (0 0 0); }\n" + side_u)
    case.write_scalar_field("p_rgh", 0.0, bc, dims="[1 -1 -2 0 0 0 0]")


def fresh(root: Path) -> Case:
    """An empty case folder (a previous run's times would be restarted)."""
    if root.exists():
        shutil.rmtree(root)
    root.mkdir(parents=True)
    return Case(root)


def run_timed(case: Case) -> float:
    """Run the solver; wall time in seconds."""
    return run_timed_app(case, "granularSegregationFoam")


def run_timed_app(case: Case, app: str) -> float:
    """Run an application in the case; wall time in seconds."""
    t0 = time.perf_counter()
    case.run(app)
    return time.perf_counter() - t0


def last_time(case: Case) -> str:
    return case.times()[-1]


#: the species advection scheme of these cases: vanLeer, the TVD scheme
#: validation/verification measured them with (the tutorials' default is
#: limitedCubic 1 since issue 19; validation/speedAccuracy runs both)
SCHEME = "Gauss vanLeer"


# -- 1. slice translation ----------------------------------------------------

SLICE = (0.3, 0.5)


def slice_case(root: Path, n: int, scheme: str = SCHEME,
               co: float = 0.5, c_alpha: float = 0.0) -> Case:
    """Periodic channel x in [0, 1], prescribed U = 1 m/s, one period."""
    case = fresh(root)
    dt = co / n
    setup_system(case, 1.0, dt, frozen=False, f_scheme=scheme, c_alpha=c_alpha)
    write_granular(case, g=(0, 0, 0), extra=prescribed(
        "        profile uniform;\n        value (1 0 0);"))
    slice_channel(case, n)
    return case


def slice_exact(n: int) -> np.ndarray:
    """Cell averages of the slice after one period (= the initial ones:
    the slice edges lie on faces for n a multiple of 10)."""
    edges = np.linspace(0, 1, n + 1)
    lo = np.clip(edges[:-1], *SLICE)
    hi = np.clip(edges[1:], *SLICE)
    frac = (hi - lo) * n
    return 0.05 + 0.35 * frac


def slice_error(case: Case, n: int) -> dict[str, float]:
    f = case.read_field("f.fines")
    f0 = case.read_field("f.fines", "0")
    e = Errors.of(f, slice_exact(n), np.ones(n))
    return dict(l1=e.l1, l2=e.l2, linf=e.linf,
                mass=abs(f.sum() - f0.sum()) / f0.sum(),
                fmin=float(f.min()), fmax=float(f.max()))


# -- 2. percolation + diffusion column --------------------------------------

COLUMN = dict(H=0.1, D=1e-3, F1=0.4, F2=0.1, aH=1.0)


def column_K() -> float:
    a = COLUMN["aH"] / COLUMN["H"]
    return a * COLUMN["D"] / ((1 - RATIO) * G)


def column_exact(z: np.ndarray) -> np.ndarray:
    """Analytic steady state (tests/test_column_steady.py derives it)."""
    H, F1, F2 = COLUMN["H"], COLUMN["F1"], COLUMN["F2"]
    a = COLUMN["aH"] / H
    c = 1 - F2
    B = a * (c * H - F1 * H) / (math.exp(a * H) - 1)
    return c - B * np.exp(a * z)


def column_case(root: Path, n: int, end_time: float, co: float = 0.5,
                scheme: str = SCHEME,
                drift_scheme: str | None = T.DRIFT_SCHEME) -> Case:
    """Closed 1D column, bulk at rest (prescribed zero flow)."""
    H, D = COLUMN["H"], COLUMN["D"]
    case = fresh(root)
    seg = f"""model composite;
compositeCoeffs {{ mechanisms (diffusion percolation); }}
diffusionCoeffs {{ D {{ fines {D}; coarse {D}; }} }}
percolationCoeffs {{ coarse coarse; K {{ fines {column_K():.12g}; coarse 0; }} }}"""
    # drift speed at most K (1 - r) g ~ 5e-3 m/s
    vmax = column_K() * (1 - RATIO) * G
    dt = co * (H / n) / vmax
    setup_system(case, end_time, dt, frozen=False, f_scheme=scheme,
                 write_interval=end_time, drift_scheme=drift_scheme)
    write_granular(case, segregation=seg, f_max=0.75, extra=prescribed(
        "        profile uniform;\n        value (0 0 0);"))
    patches = """    walls { type wall; faces (bottom top); }
    frontAndBack { type empty; faces (left right front back); }"""
    block_mesh_box(case, (0.01, 0.01, H), (1, 1, n), patches)
    bc = "    walls { type zeroGradient; }\n" + EMPTY_SIDES
    case.write_scalar_field("f.fines", COLUMN["F1"], bc)
    case.write_scalar_field("f.coarse", COLUMN["F2"], bc)
    case.write_vector_field("U", (0.0, 0.0, 0.0),
                            "    walls { type noSlip; }\n" + EMPTY_SIDES)
    case.write_scalar_field("p_rgh", 0.0, "    walls { type zeroGradient; }\n"
                            + EMPTY_SIDES, dims="[1 -1 -2 0 0 0 0]")
    return case


def coarsen(f: np.ndarray, n: int) -> np.ndarray:
    """Cell averages of a uniform 1D field onto n cells (nested meshes)."""
    return f.reshape(n, -1).mean(axis=1)


# -- 3. plane shear: shear-induced drift against diffusion --------------------

SHEAR = dict(H=0.1, gamma=1.0, U0=1e-3, D=1e-3, eta=2e-5, M=0.3, F2=0.2)


def shear_exact(z: np.ndarray, U0: float | None = None) -> np.ndarray:
    p = SHEAR
    u0 = p["U0"] if U0 is None else U0
    zp = z - p["H"] / 2
    return p["M"] + p["eta"] / p["D"] * np.sign(zp) * np.log1p(
        p["gamma"] * np.abs(zp) / u0)


def shear_case(root: Path, n: int, end_time: float = 300.0,
               co: float = 0.5, drift_scheme: str | None = T.DRIFT_SCHEME) -> Case:
    p = SHEAR
    case = fresh(root)
    seg = f"""model composite;
compositeCoeffs {{ mechanisms (diffusion shearInduced); }}
diffusionCoeffs {{ D {{ fines {p['D']}; coarse 0; }} }}
shearInducedCoeffs {{ eta {{ fines {p['eta']}; coarse 0; }} U0 {p['U0']}; }}"""
    vmax = p["eta"] * p["gamma"] / p["U0"]
    dt = co * (p["H"] / n) / vmax
    setup_system(case, end_time, dt, frozen=False, write_interval=end_time,
                 f_scheme=SCHEME, drift_scheme=drift_scheme)
    write_granular(case, segregation=seg, g=(0, 0, 0), extra=prescribed(
        f"        profile simpleShear;\n        origin (0 0 {p['H'] / 2});\n"
        "        normal (0 0 1);\n        direction (1 0 0);\n"
        f"        shearRate constant {p['gamma']};"))
    patches = """    walls { type wall; faces (bottom top); }
    frontAndBack { type empty; faces (left right front back); }"""
    block_mesh_box(case, (0.01, 0.01, p["H"]), (1, 1, n), patches)
    bc = "    walls { type zeroGradient; }\n" + EMPTY_SIDES
    case.write_scalar_field("f.fines", p["M"], bc)
    case.write_scalar_field("f.coarse", p["F2"], bc)
    case.write_vector_field(
        "U", (0.0, 0.0, 0.0),
        "    walls { type fixedValue; value uniform (0 0 0); }\n" + EMPTY_SIDES)
    case.write_scalar_field("p_rgh", 0.0, bc, dims="[1 -1 -2 0 0 0 0]")
    return case


# -- 4. manufactured solution ------------------------------------------------

MMS = dict(L=0.1, U=0.1, A=0.3, F2=0.2, D=1e-3, eta=2e-4, U0=0.02, K=4e-3)


def mms_functions() -> tuple[Callable, Callable]:
    """Exact fines fraction and its source S(x, z) as numpy functions."""
    import sympy as sp

    x, z = sp.symbols("x z", real=True)
    p = MMS
    k = sp.pi / p["L"]
    U = p["U"]
    s = sp.sin(k * x) * sp.sin(k * z)
    f1 = p["A"] * s**2
    f = f1 + p["F2"]
    ux = U * sp.sin(k * x) * sp.cos(k * z)
    uz = -U * sp.cos(k * x) * sp.sin(k * z)
    speed = sp.sqrt(ux**2 + uz**2)
    w = ux + uz                      # u_x + u_y + u_z
    vS = [p["eta"] * sp.diff(w, c) / (speed + p["U0"]) for c in (x, z)]
    vP = [0, -p["K"] * (1 - f) * (1 - RATIO) * G]
    J = [f1 * (vS[i] + vP[i]) - p["D"] * f1 * sp.diff(f1, c)
         for i, c in enumerate((x, z))]
    S = sp.diff(J[0], x) + sp.diff(J[1], z)
    return (sp.lambdify((x, z), f1, "numpy"), sp.lambdify((x, z), S, "numpy"))


def mms_case(root: Path, kind: str, n: int, scheme: str = SCHEME,
             co: float = 0.25, c_alpha: float = 0.0,
             drift_scheme: str | None = T.DRIFT_SCHEME) -> Case:
    p = MMS
    case = fresh(root)
    end = p["L"] / p["U"]
    setup_system(case, end, 0.1 * co * p["L"] / n / p["U"], frozen=False,
                 adjust=True, max_co=co, f_scheme=scheme, write_interval=end,
                 c_alpha=c_alpha, drift_scheme=drift_scheme)
    seg = f"""model composite;
compositeCoeffs {{ mechanisms (diffusion shearInduced percolation); }}
diffusionCoeffs {{ D {{ fines {p['D']}; coarse 0; }} }}
shearInducedCoeffs {{ eta {{ fines {p['eta']}; coarse 0; }} U0 {p['U0']}; }}
percolationCoeffs {{ coarse coarse; K {{ fines {p['K']}; coarse 0; }} }}"""
    write_granular(case, segregation=seg, f_max=0.6, extra=prescribed(
        "        profile cellular;\n        origin (0 0 0);\n"
        "        axis (0 -1 0);\n        direction (1 0 0);\n"
        f"        length {p['L']};\n        speed constant {p['U']};"))
    case.write("constant/fvOptions", """mmsFines
{
    type            scalarFieldSource;
    scalarFieldSourceCoeffs
    {
        fields      (f.fines);
        source      S.fines;
    }
}
""")
    # the explicit sink takes wall cells below zero where the exact fines
    # vanish (down to -0.01 with upwind advection at 16 cells): the source's
    # doing, not a transport failure, so the bounds check is off
    cd = case.root / "system" / "controlDict"
    cd.write_text(cd.read_text().replace("maxDeltaT", "boundsTolerance 1;\nmaxDeltaT", 1))
    meshes.build(case, kind, n, p["L"])
    C = case.cell_centres()
    f1, S = mms_functions()
    plane_fields(case, kind, f1(C[:, 0], C[:, 2]), p["F2"])
    side = (EMPTY_SIDES if meshes.is_planar(kind)
            else "    frontAndBack { type calculated; value uniform 0; }")
    case.write_scalar_field("S.fines", S(C[:, 0], C[:, 2]),
                            "    walls { type calculated; value uniform 0; }\n"
                            + side, dims="[0 0 -1 0 0 0 0]")
    return case


def mms_error(case: Case) -> Errors:
    C = case.cell_centres()
    f1, _ = mms_functions()
    return Errors.of(case.read_field("f.fines"), f1(C[:, 0], C[:, 2]),
                     case.cell_volumes())


MMS_LEVELS = {"hex": (16, 32, 64, 128), "tet": (8, 12, 16, 24, 32),
              "poly": (8, 12, 16, 24, 32), "gmsh": (8, 12, 16, 24, 32)}
TVD_DRIFT = "Gauss vanLeer"
UPWIND_DRIFT = "Gauss upwind"

#: (label, mesh kind, drift scheme): the drift flux with vanLeer face
#: values on every mesh, and the default (upwind drift) on hexahedra
MMS_RUNS = [("hex", "hex", TVD_DRIFT), ("tet", "tet", TVD_DRIFT),
            ("poly", "poly", TVD_DRIFT), ("gmsh", "gmsh", TVD_DRIFT),
            ("hex, upwind drift", "hex", UPWIND_DRIFT)]


# -- 5. long run -------------------------------------------------------------

def long_case(root: Path, steps: int, n: int = 8) -> Case:
    """Closed box in the cellular flow with every mechanism, fixed step at
    Co ~ 0.5, a blob of fines in coarse: mass and bounds over many steps."""
    p = MMS
    case = fresh(root)
    dt = 0.5 * p["L"] / n / p["U"]
    setup_system(case, steps * dt, dt, frozen=False, f_scheme=SCHEME,
                 write_interval=steps * dt, drift_scheme=TVD_DRIFT)
    seg = f"""model composite;
compositeCoeffs {{ mechanisms (diffusion shearInduced percolation); }}
diffusionCoeffs {{ D {{ fines 1e-5; coarse 2e-5; }} }}
shearInducedCoeffs {{ eta {{ fines 2e-4; coarse 1e-4; }} U0 1e-3; }}
percolationCoeffs {{ coarse coarse; K {{ fines 2e-2; coarse 0; }} }}"""
    write_granular(case, segregation=seg, f_max=0.6, extra=prescribed(
        "        profile cellular;\n        origin (0 0 0);\n"
        "        axis (0 -1 0);\n        direction (1 0 0);\n"
        f"        length {p['L']};\n        speed constant {p['U']};"))
    meshes.build(case, "hex", n, p["L"])
    C = case.cell_centres()
    blob = (np.hypot(C[:, 0] - 0.03, C[:, 2] - 0.05) < 0.02)
    plane_fields(case, "hex", np.where(blob, 0.5, 0.1), np.where(blob, 0.05, 0.45))
    return case


# -- 6. stirred blob: the transport's time integration ------------------------

def stirred_blob_case(root: Path, n: int, co: float, time_scheme: str = "Euler",
                      n_stages: int | None = None, turnovers: float = 0.5) -> Case:
    """The long run's blob of fines in the cellular flow, advection only (no
    drift: the species Courant number is the bulk flow's), for a fraction of
    a turnover L/U at a fixed step of Courant number co; the species'
    timeScheme (and nStages) in fvSolution.  Its time-step error: against
    the same case at a small step."""
    p = MMS
    case = long_case(root, 1, n)
    end = turnovers * p["L"] / p["U"]
    steps = max(1, round(end / (co * p["L"] / n / p["U"])))
    setup_system(case, end, end / steps, frozen=False, f_scheme=SCHEME,
                 write_interval=end, drift_scheme=TVD_DRIFT)
    gp = case.root / "constant" / "granularProperties"
    gp.write_text(re.sub(r"segregationFlux\n\{.*?\n\}", "segregationFlux\n{\nmodel none;\n}",
                         gp.read_text(), flags=re.S))
    extra = f"timeScheme {time_scheme};" + (f" nStages {n_stages};" if n_stages else "")
    fs = case.root / "system" / "fvSolution"
    t = fs.read_text()
    if "nDriftLimiterIter 30;" not in t:
        raise KeyError(f"{fs}: no nDriftLimiterIter entry")
    fs.write_text(t.replace("nDriftLimiterIter 30;", f"nDriftLimiterIter 30;\n        {extra}", 1))
    return case


_SPECIES = re.compile(r"Species (\w+): mass = (\S+)\s+min = (\S+)\s+max = (\S+)")
_SOLIDS = re.compile(r"Solids: max f = (\S+)")


def log_history(case: Case) -> dict[str, np.ndarray]:
    """Per step: mass, min, max of each species and max f from the log."""
    out: dict[str, list[float]] = {}
    with open(case.root / "log.granularSegregationFoam") as fh:
        for line in fh:
            m = _SPECIES.search(line)
            if m:
                name = m.group(1)
                for key, v in zip(("mass", "min", "max"), m.groups()[1:]):
                    out.setdefault(f"{key}.{name}", []).append(float(v))
                continue
            m = _SOLIDS.search(line)
            if m:
                out.setdefault("fmax", []).append(float(m.group(1)))
    return {k: np.array(v) for k, v in out.items()}
