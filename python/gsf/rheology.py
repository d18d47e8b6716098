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
    mu_max: float = 1000.0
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
                   n_correctors: int = 3, consistent: bool = False) -> Case:
    """Build the case: base is the U boundary text of the plane (noSlip for
    a rough plane, coulombWallFriction for a friction wall); the free surface
    at z = h is a slip wall at p = 0."""
    case = Case(root)
    t = math.radians(layer.theta)
    case.write("system/controlDict",
               T.control_dict(end_time, delta_t, write_interval=write_interval))
    case.write("system/fvSchemes", T.fv_schemes())
    # a Krylov solver for U: Gauss-Seidel stalls at the viscous numbers of a
    # capped (near-rigid) layer, mu dt/(rho dz^2) ~ 1e3
    fvs = T.fv_solution(n_correctors=n_correctors, n_outer=n_outer,
                        momentum_predictor=True, consistent=consistent)
    fvs = fvs.replace("solver          smoothSolver;\n        smoother        symGaussSeidel;",
                      "solver          PBiCGStab;\n        preconditioner  DILU;")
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
    case.write_scalar_field(
        "p_rgh", 0.0,
        cyc + "    base { type fixedFluxPressure; value uniform 0; }\n"
        "    surface { type prghPressure; p uniform 0; value uniform 0; }\n"
        + empty,
        dims="[1 -1 -2 0 0 0 0]")
    return case
