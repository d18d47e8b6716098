"""Solver check 2: closed 1D column with percolation and diffusion only,
against the analytic steady state of eqs. 2-4.

Derivation.  Column z in [0, H], gravity -g e_z, bulk at rest, species 1 the
fines (percolation K, diffusion D1) and 2 the coarse (diffusion D2, K2 = 0,
paper eq. 4c).  The walls let nothing through, so at steady state the drift
flux J_i = f_i (v_D + v_P) vanishes everywhere.
  Coarse: J2 = -D2 f2 f2' = 0  ->  f2 uniform, equal to its mean.
  Fines: J1 = f1 (-D1 f1' - K (1 - d1/d2) g (1 - f1 - f2)) = 0, so with
         a = K (1 - d1/d2) g / D1 and c = 1 - f2:
         f1' = -a (c - f1)  ->  c - f1 = B exp(a z)
         f1(z) = c - B exp(a z),  B = a (c H - M1) / (exp(a H) - 1)
  where M1 = int_0^H f1 dz is fixed by the initial fines content.
Parameters: H = 0.1 m, a H = 1, mean fines 0.4, coarse 0.1 (so f1 runs
from 0.61 at the bottom to 0.11 at the top and f stays below fMax = 0.75).
"""
import math

import numpy as np

from builders import closed_column

H = 0.1
N = 100
D1 = 1e-3
D2 = 1e-3
RATIO = 0.5           # d_fines/d_coarse of builders.BINARY
G = 9.81
A = 1.0 / H
K = A * D1 / ((1 - RATIO) * G)
F1_MEAN, F2 = 0.4, 0.1


def exact(z: np.ndarray) -> np.ndarray:
    c = 1 - F2
    B = A * (c * H - F1_MEAN * H) / (math.exp(A * H) - 1)
    return c - B * np.exp(A * z)


def test_percolation_diffusion_column_steady_state(case_dir):
    seg = f"""model composite;
compositeCoeffs {{ mechanisms (diffusion percolation); }}
diffusionCoeffs {{ D {{ fines {D1}; coarse {D2}; }} }}
percolationCoeffs {{ coarse coarse; K {{ fines {K}; coarse 0; }} }}"""
    # drift speed K(1-r) g eps ~ 5e-3 m/s: dt 0.1 s gives Co ~ 0.5 on 1 mm
    case = closed_column(case_dir, N, H, F1_MEAN, F2, seg, f_max=0.75,
                         end_time=300.0, delta_t=0.1)
    case.run("granularSegregationFoam")
    z = case.cell_centres()[:, 2]
    f1 = case.read_field("f.fines")
    f2 = case.read_field("f.coarse")
    ref = exact(z)
    l2 = np.sqrt(np.mean((f1 - ref) ** 2)) / np.sqrt(np.mean(ref ** 2))
    print(f"L2 relative error of the steady fines profile: {l2:.3e}")
    assert l2 < 0.02
    assert np.allclose(f2, F2, atol=1e-10)
    # fines mass conserved, bounds held
    assert abs(f1.mean() - F1_MEAN) < 1e-10
    assert (f1 + f2).max() <= 0.75 + 1e-12
    assert f1.min() >= 0
