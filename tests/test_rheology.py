"""mu(I) rheology and Coulomb wall friction on an inclined granular layer
(gsf.rheology has the exact answers and the case).

* Bagnold: steady flow down a rough plane, from rest, against the exact
  profile u(z) = 2/3 I_b/d sqrt(rho_b g cos/rho_s) (h^1.5 - (h - z)^1.5).
* Friction threshold: a mu(I) layer on a Coulomb wall (mu_w = 0.3 < mu_s)
  stays at rest below tan(theta) = mu_w (it only creeps at the rate the
  viscosity cap allows, rho_b g sin h^2 / (2 muMax), exactly a Newtonian
  film of viscosity muMax) and slides as a plug at g (sin - mu_w cos) above.
* The Barker-Gray branch joins the Jop law with a continuous value and slope.

Bounds are set from the measured errors (validation/rheology/report.md).
"""
from __future__ import annotations

import math
import re

import numpy as np
import pytest

from gsf.foamcase import Case
from gsf.rheology import (G, Layer, MuI, bagnold_velocity, inclined_layer,
                          plug_acceleration)

MU_W = 0.3


def test_bagnold_profile(case_dir):
    law = MuI()
    layer = Layer(theta=24.0, nz=20)
    case = inclined_layer(case_dir, layer, law.dictionary(), "type noSlip;",
                          end_time=4.0, delta_t=1e-3, write_interval=0.5)
    case.run("granularSegregationFoam")
    z = case.cell_centres()[:, 2]
    exact = bagnold_velocity(z, layer.h, layer.theta, layer.d, layer.rho_b,
                             layer.rho_s, law)
    u = case.read_field("U", "4")[:, 0]
    u_before = case.read_field("U", "3.5")[:, 0]
    err = np.abs(u - exact).max() / exact.max()
    drift = np.abs(u - u_before).max() / exact.max()
    print(f"Bagnold 24 deg, 20 cells: max error {err:.4f}, change over the "
          f"last 0.5 s {drift:.4f}")
    # measured at 4 s: 0.0060, changing by 0.0004 over the last 0.5 s (the
    # steady limit is 0.0057 at 20 cells, 0.0030 at 40)
    assert err < 0.008
    assert drift < 1e-3
    # the normal velocity stays zero: no spurious pressure mode
    assert np.abs(case.read_field("U", "4")[:, 2]).max() < 1e-12


def layer_on_wall(root, theta: float, end: float) -> tuple[Case, Layer, MuI]:
    law = MuI()
    layer = Layer(theta=theta, nz=10)
    wall = f"type coulombWallFriction; muW {MU_W}; value uniform (0 0 0);"
    case = inclined_layer(root, layer, law.dictionary(), wall, end_time=end,
                          delta_t=1e-3, write_interval=end / 2)
    case.run("granularSegregationFoam")
    return case, layer, law


@pytest.mark.parametrize("theta", [15.0, 16.0], ids=["15deg", "16deg"])
def test_layer_rests_below_wall_friction(case_dir, theta):
    assert math.tan(math.radians(theta)) < MU_W
    case, layer, law = layer_on_wall(case_dir, theta, 0.6)
    u = case.read_field("U")
    source = layer.rho_b * G * math.sin(math.radians(theta))
    creep = source * layer.h ** 2 / (2 * law.mu_max)
    print(f"{theta} deg: max u {u[:, 0].max():.4e} m/s, cap creep {creep:.4e}")
    # the wall sticks and the layer only creeps as a film of viscosity muMax
    assert u[:, 0].max() <= creep * 1.001     # measured: equal to 1e-4
    assert u[:, 0].max() >= creep * 0.99
    assert np.abs(u[:, 2]).max() < 1e-12


@pytest.mark.parametrize("theta", [17.5, 19.0], ids=["17.5deg", "19deg"])
def test_layer_slides_above_wall_friction(case_dir, theta):
    assert math.tan(math.radians(theta)) > MU_W
    case, layer, law = layer_on_wall(case_dir, theta, 0.4)
    a = plug_acceleration(theta, MU_W)
    u1 = case.read_field("U", "0.2")[:, 0]
    u2 = case.read_field("U", "0.4")[:, 0]
    slope = (u2.mean() - u1.mean()) / 0.2
    # mu_w < mu_s: no internal yield, the sliding plug only creeps inside at
    # the cap, under the stress mu_w rho_b g cos (h - z) of the wall traction
    shear = u2.max() - u2.min()
    creep = MU_W * layer.rho_b * G * math.cos(math.radians(theta)) \
        * layer.h ** 2 / (2 * law.mu_max)
    print(f"{theta} deg: plug acceleration {slope:.5f} vs exact {a:.5f} "
          f"({slope / a - 1:+.2e}), shear across the plug {shear:.3e} "
          f"(cap creep {creep:.3e})")
    assert abs(slope / a - 1) < 1e-6      # measured 2e-11
    assert shear <= creep


def test_barker_gray_branch_is_continuous(case_dir):
    law = MuI(barker_gray=True)
    layer = Layer(theta=24.0, nz=10)
    case = inclined_layer(case_dir, layer, law.dictionary(), "type noSlip;",
                          end_time=0.002, delta_t=1e-3)
    proc = case.run("granularSegregationFoam")
    m = re.search(r"I_1 ([0-9.eE+-]+), A ([0-9.eE+-]+)", proc.stdout)
    assert m, proc.stdout[-2000:]
    I1, A = float(m.group(1)), float(m.group(2))
    low = lambda I: math.sqrt(law.alpha / math.log(A / I))
    h = 1e-7 * I1
    d_low = (low(I1) - low(I1 - h)) / h
    d_jop = (law.mu_jop(I1 + h) - law.mu_jop(I1)) / h
    print(f"I_1 {I1:.5g}, A {A:.5g}: mu {low(I1):.6f} / {law.mu_jop(I1):.6f}, "
          f"slope {d_low:.5f} / {d_jop:.5f}")
    assert 0 < I1 < law.I0
    assert abs(low(I1) - law.mu_jop(I1)) < 1e-9
    assert abs(d_low / d_jop - 1) < 1e-4
    # below I_1 the regularised friction is lower and vanishes with I
    assert low(0.1 * I1) < law.mu_jop(0.1 * I1)
