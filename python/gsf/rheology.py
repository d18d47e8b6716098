"""mu(I) rheology: exact answers and the inclined-layer case.

Exact answers used by the tests and by validation/rheology:

* the friction law mu(I) of Jop, Forterre and Pouliquen (2006), with the
  Barker and Gray (2017) low-I branch (same matching as the C++ model);
* the Bagnold profile of steady flow down a rough inclined plane: with
  tan(theta) = mu(I_b) the inertial number is uniform, I_b = I0 (tan - mu_s)
  / (mu_2 - tan), and with p = rho_b g cos(theta) (h - z)
      u(z) = 2/3 I_b/d sqrt(rho_b g cos(theta)/rho_s) (h^1.5 - (h - z)^1.5);
* a rigid layer on a Coulomb wall: at rest for tan(theta) <= mu_w, otherwise
  the plug accelerates at a = g (sin(theta) - mu_w cos(theta));
* the Beverloo correlation W = C rho_b sqrt(g) (D - k d)^2.5.

The inclined layer is a one-column periodic mesh.  p_rgh = p - rho g.x is not
periodic along a tilted slope, so g keeps only its normal component and the
downslope component enters U as a vectorSemiImplicitSource rho_b g sin(theta)
(the layer is uniform, so rho_b is a constant).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from gsf import templates as T
from gsf.foamcase import Case, block_mesh_box

G = 9.81


@dataclass(frozen=True)
class MuI:
    """Coefficients of the muI model; defaults: glass beads of Jop et al."""

    mus: float = math.tan(math.radians(20.9))
    mu2: float = math.tan(math.radians(32.76))
    I0: float = 0.279
    mu_max: float = 100.0
    barker_gray: bool = False
    alpha: float = 1.9

    def dictionary(self, extra: str = "") -> str:
        """Body of the granularViscosity dictionary."""
        reg = "BarkerGray" if self.barker_gray else "none"
        return (
            "model muI;\nmuICoeffs\n{\n"
            f"    mus {self.mus:.12g};\n    mu2 {self.mu2:.12g};\n"
            f"    I0 {self.I0:.12g};\n    muMax {self.mu_max:.12g};\n"
            f"    regularisation {reg};\n    alpha {self.alpha:.12g};\n"
            f"{extra}}}"
        )

    def mu_jop(self, I: np.ndarray | float) -> np.ndarray | float:
        return (self.mus * self.I0 + self.mu2 * I) / (self.I0 + I)

    def inertial_number(self, tan_theta: float) -> float:
        """I with mu(I) = tan(theta) on the Jop branch (flowing range)."""
        if not self.mus < tan_theta < self.mu2:
            raise ValueError(f"tan(theta) = {tan_theta} outside ({self.mus}, {self.mu2})")
        return self.I0 * (tan_theta - self.mus) / (self.mu2 - tan_theta)


def bagnold_velocity(z: np.ndarray, h: float, theta_deg: float, d: float,
                     rho_b: float, rho_s: float, law: MuI) -> np.ndarray:
    """Exact steady velocity of a layer of depth h on a rough plane."""
    t = math.radians(theta_deg)
    Ib = law.inertial_number(math.tan(t))
    c = 2.0 / 3.0 * Ib / d * math.sqrt(rho_b * G * math.cos(t) / rho_s)
    return c * (h ** 1.5 - np.clip(h - z, 0.0, None) ** 1.5)


def plug_acceleration(theta_deg: float, mu_w: float) -> float:
    """Acceleration of a rigid layer on a Coulomb wall (0: at rest)."""
    t = math.radians(theta_deg)
    return max(G * (math.sin(t) - mu_w * math.cos(t)), 0.0)


def beverloo(D: np.ndarray | float, d: float, rho_b: float, C: float = 0.58,
             k: float = 1.5) -> np.ndarray | float:
    """Beverloo, Leniger and van de Velde (1961) discharge rate [kg/s];
    C = 0.58, k = 1.5 as in Nedderman (1992), Statics and kinematics of
    granular materials, ch. 10."""
    return C * rho_b * math.sqrt(G) * np.power(np.asarray(D) - k * d, 2.5)


@dataclass
class Layer:
    """A uniform granular layer of depth h on an inclined plane."""

    theta: float                 # inclination [deg]
    h: float = 0.01              # depth [m]
    nz: int = 40
    d: float = 5e-4              # particle diameter [m]
    rho_s: float = 2450.0        # solids density [kg/m3]
    f: float = 0.55              # solids fraction
    f_max: float = 0.6
    rho_air: float = 1.2
    mu_air: float = 1.8e-5

    @property
    def rho_b(self) -> float:
        return self.f * self.rho_s + (1 - self.f) * self.rho_air


def inclined_layer(root: Path, layer: Layer, viscosity: str, base: str,
                   end_time: float, delta_t: float,
                   write_interval: float | None = None, n_outer: int = 1,
                   n_correctors: int = 3) -> Case:
    """Build the case: base is the U boundary text of the plane (noSlip for
    a rough plane, coulombWallFriction for a friction wall); the free surface
    at z = h is a slip wall at p = 0."""
    case = Case(root)
    t = math.radians(layer.theta)
    case.write("system/controlDict",
               T.control_dict(end_time, delta_t, write_interval=write_interval))
    case.write("system/fvSchemes", T.fv_schemes())
    fvs = T.fv_solution(n_correctors=n_correctors, n_outer=n_outer,
                        momentum_predictor=True, krylov_u=True)
    case.write("system/fvSolution", fvs)
    source = layer.rho_b * G * math.sin(t)
    case.write(
        "system/fvOptions",
        "downslopeGravity\n{\n    type vectorSemiImplicitSource;\n"
        "    selectionMode all;\n    volumeMode specific;\n"
        f"    injectionRateSuSp {{ U (({source:.12g} 0 0) 0); }}\n}}\n",
    )
    case.write("constant/g", T.gravity((0.0, 0.0, -G * math.cos(t))),
               cls="uniformDimensionedVectorField")
    case.write(
        "constant/granularProperties",
        T.granular_properties({"glass": (layer.d, layer.rho_s)},
                              f_max=layer.f_max, viscosity=viscosity,
                              air=(layer.rho_air, layer.mu_air)),
    )
    patches = """    left  { type cyclic; neighbourPatch right; faces (left); }
    right { type cyclic; neighbourPatch left;  faces (right); }
    base { type wall; faces (bottom); }
    surface { type wall; faces (top); }
    frontAndBack { type empty; faces (front back); }"""
    dz = layer.h / layer.nz
    block_mesh_box(case, (dz, dz, layer.h), (1, 1, layer.nz), patches)
    cyc = "    left { type cyclic; }\n    right { type cyclic; }\n"
    empty = "    frontAndBack { type empty; }"
    case.write_scalar_field(
        "f.glass", layer.f,
        cyc + "    base { type zeroGradient; }\n    surface { type zeroGradient; }\n"
        + empty)
    case.write_vector_field(
        "U", (0.0, 0.0, 0.0),
        cyc + f"    base {{ {base} }}\n    surface {{ type slip; }}\n" + empty)
    # hydrostatic start: p_rgh = p - rho g.x is uniform, rho_b g cos h (a
    # zero start would leave the wall without normal stress for a moment)
    p0 = layer.rho_b * G * math.cos(t) * layer.h
    case.write_scalar_field(
        "p_rgh", p0,
        cyc + f"    base {{ type fixedFluxPressure; value uniform {p0:.12g}; }}\n"
        f"    surface {{ type prghPressure; p uniform 0; value uniform {p0:.12g}; }}\n"
        + empty,
        dims="[1 -1 -2 0 0 0 0]")
    return case


# -- validation runs (validation/rheology) ------------------------------------

def _steady_bagnold(root: Path, theta: float, nz: int, law: MuI,
                    end: float = 6.0) -> dict[str, float]:
    """Run a layer from rest to steady state; error against Bagnold."""
    import time
    layer = Layer(theta=theta, nz=nz)
    dt = min(1e-3, 20e-3 / nz)
    case = inclined_layer(root, layer, law.dictionary(), "type noSlip;",
                          end_time=end, delta_t=dt, write_interval=0.5)
    t0 = time.time()
    case.run("granularSegregationFoam", timeout=3600)
    wall = time.time() - t0
    z = case.cell_centres()[:, 2]
    exact = bagnold_velocity(z, layer.h, theta, layer.d, layer.rho_b,
                             layer.rho_s, law)
    times = case.times()
    u = case.read_field("U", times[-1])[:, 0]
    u0 = case.read_field("U", times[-2])[:, 0]
    return {
        "theta": theta, "nz": nz, "muMax": law.mu_max,
        "I_b": law.inertial_number(math.tan(math.radians(theta))),
        "u_surface_exact": float(exact.max()),
        "u_surface": float(u.max()),
        "max_rel_error": float(np.abs(u - exact).max() / exact.max()),
        "l2_rel_error": float(np.sqrt(np.mean((u - exact) ** 2)) / exact.max()),
        "last_change": float(np.abs(u - u0).max() / exact.max()),
        "wall_s": wall,
        "_z": z, "_u": u, "_exact": exact,
    }


def _plane(root: Path, theta: float, mu_w: float, law: MuI) -> dict[str, float]:
    layer = Layer(theta=theta, nz=10)
    wall = f"type coulombWallFriction; muW {mu_w}; value uniform (0 0 0);"
    case = inclined_layer(root, layer, law.dictionary(), wall, end_time=0.4,
                          delta_t=1e-3, write_interval=0.2)
    case.run("granularSegregationFoam")
    u1 = case.read_field("U", "0.2")[:, 0]
    u2 = case.read_field("U", "0.4")[:, 0]
    creep = layer.rho_b * G * math.sin(math.radians(theta)) * layer.h ** 2 \
        / (2 * law.mu_max)
    return {"theta": theta, "tan_theta": math.tan(math.radians(theta)),
            "mu_w": mu_w, "a_exact": plug_acceleration(theta, mu_w),
            "a": (u2.mean() - u1.mean()) / 0.2, "u_max": float(u2.max()),
            "creep_bound": creep}


def _write_csv(path: Path, rows: list[dict]) -> None:
    keys = [k for k in rows[0] if not k.startswith("_")]
    lines = [",".join(keys)]
    for r in rows:
        lines.append(",".join(f"{r[k]:.6g}" if isinstance(r[k], float) else str(r[k])
                              for k in keys))
    path.write_text("\n".join(lines) + "\n")


def main() -> None:
    import argparse
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ap = argparse.ArgumentParser(
        description="Inclined-plane verification of the muI model and the "
        "Coulomb wall: Bagnold profiles at three inclinations and four "
        "resolutions, the cap's effect, the wall-friction threshold.")
    ap.add_argument("out", type=Path, help="output folder (CSV, PNG)")
    ap.add_argument("--work", type=Path, default=None,
                    help="case folder (default OUT/cases, git-ignored)")
    ap.add_argument("--quick", action="store_true",
                    help="two resolutions only (10, 20 cells)")
    a = ap.parse_args()
    work = a.work or a.out / "cases"
    work.mkdir(parents=True, exist_ok=True)
    law = MuI()

    # 1. Bagnold: 3 inclinations x 4 resolutions
    nzs = [10, 20] if a.quick else [10, 20, 40, 80]
    rows = [_steady_bagnold(work / f"bagnold_{th:g}_{nz}", th, nz, law)
            for th in (22.0, 24.0, 26.0) for nz in nzs]
    _write_csv(a.out / "bagnold.csv", rows)
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    for th in (22.0, 24.0, 26.0):
        r = [x for x in rows if x["theta"] == th]
        fine = r[-1]
        ax[0].plot(fine["_exact"], fine["_z"] * 1e3, "k-", lw=1)
        ax[0].plot(fine["_u"], fine["_z"] * 1e3, "o", ms=3,
                   label=f"{th:g} deg, {fine['nz']} cells")
        ax[1].loglog([x["nz"] for x in r], [x["max_rel_error"] for x in r],
                     "o-", label=f"{th:g} deg")
    ax[0].set_xlabel("u [m/s]"); ax[0].set_ylabel("z [mm]")
    ax[0].set_title("Bagnold profile (lines exact)"); ax[0].legend(fontsize=8)
    ax[1].set_xlabel("cells across the layer"); ax[1].set_ylabel("max error / u_s")
    ax[1].set_title("error against resolution"); ax[1].legend(fontsize=8)
    ax[1].grid(True, which="both", alpha=0.3)
    fig.tight_layout(); fig.savefig(a.out / "bagnold.png", dpi=110)

    # 2. the cap: Bagnold at 24 deg, 20 cells, four caps
    caps = [_steady_bagnold(work / f"cap_{mm:g}", 24.0, 20, MuI(mu_max=mm))
            for mm in (3.0, 10.0, 100.0, 1000.0, 10000.0)]
    _write_csv(a.out / "cap.csv", caps)

    # 3. wall friction threshold, mu_w = 0.3 (tan = 0.3 at 16.7 deg)
    planes = [_plane(work / f"plane_{th:g}", th, 0.3, law)
              for th in (14.0, 15.0, 16.0, 16.5, 17.0, 17.5, 18.0, 19.0, 20.0)]
    _write_csv(a.out / "friction.csv", planes)
    fig, ax = plt.subplots(figsize=(5, 4))
    tt = np.linspace(13.5, 20.5, 200)
    ax.plot(tt, [plug_acceleration(t, 0.3) for t in tt], "k-", label="exact")
    ax.plot([p["theta"] for p in planes], [p["a"] for p in planes], "o",
            label="granularSegregationFoam")
    ax.axvline(math.degrees(math.atan(0.3)), color="grey", ls=":")
    ax.set_xlabel("inclination [deg]"); ax.set_ylabel("plug acceleration [m/s2]")
    ax.set_title("mu(I) layer on a Coulomb wall, mu_w = 0.3"); ax.legend()
    fig.tight_layout(); fig.savefig(a.out / "friction.png", dpi=110)
    for r in rows + caps:
        print(f"Bagnold {r['theta']:g} deg {r['nz']} cells cap {r['muMax']:g}: "
              f"max err {r['max_rel_error']:.4f}, wall {r['wall_s']:.1f} s")
    for p in planes:
        print(f"plane {p['theta']:g} deg: a {p['a']:.5f} exact {p['a_exact']:.5f}"
              f" u_max {p['u_max']:.3e} creep bound {p['creep_bound']:.3e}")


if __name__ == "__main__":
    main()
