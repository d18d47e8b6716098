"""Dictionary texts for small granularSegregationFoam cases (tests, self-test).

Each function returns the body of one dictionary; Case.write adds the header.
"""
from __future__ import annotations

from typing import Mapping, Sequence


def control_dict(
    end_time: float,
    delta_t: float,
    write_interval: float | None = None,
    adjust: bool = False,
    max_co: float = 0.5,
    max_species_co: float = 0.5,
    functions: str = "",
    extra: str = "",
) -> str:
    wi = write_interval if write_interval is not None else end_time
    return f"""application     granularSegregationFoam;
startFrom       latestTime;
startTime       0;
stopAt          endTime;
endTime         {end_time:.12g};
deltaT          {delta_t:.12g};
writeControl    {"adjustable" if adjust else "runTime"};
writeInterval   {wi:.12g};
purgeWrite      0;
writeFormat     ascii;
writePrecision  17;
writeCompression off;
timeFormat      general;
timePrecision   10;
runTimeModifiable false;
adjustTimeStep  {"yes" if adjust else "no"};
maxCo           {max_co:.6g};
maxSpeciesCo    {max_species_co:.6g};
maxDeltaT       1;
{extra}
functions
{{
{functions}
}}
"""


def discharge_function(patches: Sequence[str]) -> str:
    return f"""    discharge
    {{
        type        granularDischarge;
        libs        ("libgranularSegregation.so");
        patches     ({" ".join(patches)});
    }}
"""


#: the face values of the drift flux, div(phiDrift,f): the solver's default
DRIFT_SCHEME = "Gauss limitedCubic 1"


#: the species advection scheme, div(phi,f): the tutorials' default
ADVECTION_SCHEME = "Gauss limitedCubic 1"


def fv_schemes(f_scheme: str = ADVECTION_SCHEME,
               drift_scheme: str | None = DRIFT_SCHEME) -> str:
    """drift_scheme: div(phiDrift,f), the face values of the drift flux
    (None: no entry, the solver's default limitedCubic 1)."""
    drift = f"    div(phiDrift,f) {drift_scheme};\n" if drift_scheme else ""
    return f"""ddtSchemes {{ default Euler; }}
gradSchemes {{ default fusedGauss linear; }}  // Gauss linear, fused loops
divSchemes
{{
    default         none;
    div(rhoPhi,U)   Gauss linearUpwind grad(U);
    div(phi,f)      {f_scheme};
    div(phirb,f)    Gauss linear;
{drift}}}
// Balanced force: the face gradients of p_rgh and rho are discretised alike
// (uncorrected), so a fluid at rest stays at rest on non-orthogonal meshes
laplacianSchemes
{{
    default         Gauss linear corrected;
    laplacian(rAUf,p_rgh) Gauss linear uncorrected;
}}
interpolationSchemes {{ default linear; }}
snGradSchemes
{{
    default         corrected;
    snGrad(rho)     uncorrected;
    snGrad(p_rgh)   uncorrected;
}}
"""


def fv_solution(
    frozen: bool = False,
    n_correctors: int = 2,
    n_outer: int = 1,
    non_orth: int = 0,
    c_alpha: float = 0.0,
    momentum_predictor: bool = False,
    f_compression: float = 0.45,
    krylov_u: bool = False,
    consistent: bool = False,
) -> str:
    """krylov_u: PBiCGStab for U instead of Gauss-Seidel, which stalls at the
    viscous numbers mu dt/(rho dx^2) ~ 1e3 of a capped mu(I) static zone.
    consistent: the SIMPLEC pressure correction (PIMPLE consistent yes), for
    beds whose viscous diagonal dominates rho/dt (mu(I) at a high cap).
    frozen: kept for the callers' signature; a frozen flow is selected in
    granularProperties (bulkFlow { model frozen; }, see boxes)."""
    u_solver = ("solver          PBiCGStab;\n        preconditioner  DILU;"
                if krylov_u else
                "solver          smoothSolver;\n        smoother        symGaussSeidel;")
    return f"""solvers
{{
    "f\\..*"
    {{
        solver          PCG;          // implicit diffusion: symmetric
        preconditioner  DIC;
        tolerance       1e-14;
        relTol          0;
        nLimiterIter    5;
        cAlpha          {c_alpha:.6g};
        fCompression    {f_compression:.6g};
        nDriftLimiterIter 30;
    }}
    p_rgh
    {{
        solver          PCG;
        preconditioner  DIC;
        tolerance       1e-10;
        relTol          0.01;
    }}
    p_rghFinal
    {{
        $p_rgh;
        relTol          0;
    }}
    "U.*"
    {{
        {u_solver}
        tolerance       1e-10;
        relTol          0;
    }}
}}

PIMPLE
{{
    momentumPredictor {"yes" if momentum_predictor else "no"};
    nOuterCorrectors {n_outer};
    nCorrectors     {n_correctors};
    nNonOrthogonalCorrectors {non_orth};{chr(10) + "    consistent      yes;" if consistent else ""}
    pRefCell        0;
    pRefValue       0;
}}

cache
{{
    grad(U);
    "grad\\(share\\..*\\)";
    "grad\\(f\\..*\\)";
}}
"""


def gravity(g: Sequence[float] = (0.0, 0.0, -9.81)) -> str:
    return (
        "dimensions [0 1 -2 0 0 0 0];\n"
        f"value ({g[0]:.12g} {g[1]:.12g} {g[2]:.12g});\n"
    )


def granular_properties(
    species: Mapping[str, tuple[float, float]],
    f_max: float = 0.6,
    mu_gran: float = 1.0,
    segregation: str = "model none;",
    extra: str = "",
    air: tuple[float, float] = (1.2, 1.8e-5),
    viscosity: str | None = None,
) -> str:
    """species: name -> (diameter m, solids density kg/m3); viscosity: the
    body of the granularViscosity dictionary (default: constant mu_gran)."""
    lines = [f"species ({' '.join(species)});"]
    for name, (d, rho) in species.items():
        lines.append(f"{name} {{ d {d:.12g}; rho {rho:.12g}; }}")
    lines.append(f"air {{ rho {air[0]:.12g}; mu {air[1]:.12g}; }}")
    lines.append(f"fMax {f_max:.12g};")
    if viscosity is None:
        viscosity = f"model constant; constantCoeffs {{ mu {mu_gran:.12g}; }}"
    lines.append(f"granularViscosity\n{{\n{viscosity}\n}}")
    lines.append(f"segregationFlux\n{{\n{segregation}\n}}")
    lines.append(extra)
    return "\n".join(lines) + "\n"
