"""Solver check 3: a closed box with every mechanism on (diffusion,
shear-induced segregation, percolation) and a flowing bulk (lid-driven, with
gravity).  Over 1000 steps each species' mass is conserved to 1e-9 relative,
f_i >= 0 holds to round-off and f <= fMax to the continuity error of the
pressure solution (1e-11 measured with p_rgh tolerance 1e-10: the explicit
advection of a packed cell by a flux with div(phi) != 0 overshoots by
fMax dt div(phi)), and the mixture has segregated
(percolation fills the bottom up to fMax, so the packing limiter is active).
"""
import re

import numpy as np

from builders import ALL_MECHANISMS, lid_driven_box

F_MAX = 0.55


def test_closed_box_all_mechanisms(case_dir):
    case = lid_driven_box(case_dir, ALL_MECHANISMS, f_max=F_MAX)
    V = case.cell_volumes()
    f0 = {s: case.read_field(f"f.{s}", "0") for s in ("fines", "coarse")}
    proc = case.run("granularSegregationFoam")
    t_end = case.times()[-1]
    assert abs(float(t_end) - 1.0) < 1e-9
    total = 0
    for s, a0 in f0.items():
        a = case.read_field(f"f.{s}", t_end)
        m0, m = np.sum(a0 * V), np.sum(a * V)
        print(f"{s}: relative mass change {abs(m - m0) / m0:.2e}, "
              f"min {a.min():.3e}")
        assert abs(m - m0) / m0 < 1e-9
        assert a.min() >= -1e-12
        total = total + a
    print(f"max f {total.max():.15f} (fMax {F_MAX})")
    assert total.max() <= F_MAX + 1e-9
    # something happened: fines moved down and the bottom packed
    fines = case.read_field("f.fines", t_end)
    z = case.cell_centres()[:, 2]
    assert np.sum((fines - f0["fines"])[z < 0.025] * V[z < 0.025]) > 0.01 * np.sum(f0["fines"] * V)
    assert total.max() > F_MAX - 1e-3
    assert "Packing limiter active" in proc.stdout
    U = case.read_field("U", t_end)
    assert np.all(np.isfinite(U)) and np.linalg.norm(U, axis=1).max() < 0.1


def test_initial_flux_projected(case_dir):
    """A packed bed (f = fMax everywhere) in the closed box with an initial
    velocity that is not divergence-free (uniform 0.1 m/s towards a wall, as
    a set or mapped U gives): the flux computed from it would pack the cells
    at the right wall by fMax dt div(phi) = 4 % beyond fMax in the first
    step (the solver stops with a bounds error).  The solver projects the
    initial flux first (initCorrectPhi.H): bounds, mass, and the log line
    with max |div phi| dt below 1e-10.  A restart reads phi and leaves it."""
    case = lid_driven_box(case_dir, "model none;", n=20, steps=5, lid_speed=0.0,
                          f_max=F_MAX)
    bc = "    lid { type zeroGradient; }\n    walls { type zeroGradient; }\n    frontAndBack { type empty; }"
    case.write_scalar_field("f.fines", 0.30, bc)
    case.write_scalar_field("f.coarse", F_MAX - 0.30, bc)
    case.write_vector_field(
        "U", (0.1, 0.0, 0.0),
        "    lid { type noSlip; }\n    walls { type noSlip; }\n    frontAndBack { type empty; }")
    V = case.cell_volumes()
    proc = case.run("granularSegregationFoam")
    m = re.search(r"Initial flux made divergence-free: max \|div\(phi\)\| deltaT "
                  r"(\S+) -> (\S+)", proc.stdout)
    assert m, "no initial flux projection in the log"
    before, after = float(m.group(1)), float(m.group(2))
    print(f"max |div phi| dt {before:.3g} -> {after:.3g}")
    assert before > 0.03 and after < 1e-10
    t_end = case.times()[-1]
    total = sum(case.read_field(f"f.{s}", t_end) for s in ("fines", "coarse"))
    print(f"max f - fMax {total.max() - F_MAX:.3g}, mass change "
          f"{abs(np.sum(total * V) / (F_MAX * V.sum()) - 1):.3g}")
    assert total.max() <= F_MAX + 1e-9
    assert abs(np.sum(total * V) / (F_MAX * V.sum()) - 1) < 1e-12
    # restart from the written time: phi is read, no projection
    T_cd = case.root / "system" / "controlDict"
    T_cd.write_text(re.sub(r"\nendTime\s+[^;]+;", "\nendTime 0.01;", T_cd.read_text()))
    proc = case.run("granularSegregationFoam", log="log.restart")
    assert f"Create mesh for time = {t_end}" in proc.stdout
    assert abs(float(case.times()[-1]) - 0.01) < 1e-12
    assert "Initial flux made divergence-free" not in proc.stdout
