"""gsf.demcalibrate: the material file's checks (clear errors before any
DEM), the OpenFOAM-dictionary form, the chute cell's geometry and
post-processing pieces, the mu(I) fit and its intervals, and an end-to-end
smoke calibration with LIGGGHTS (a few hundred grains) against the longer
reference of validation/demCalibration."""
from __future__ import annotations

import json
import math
import subprocess
import sys

import numpy as np
import pytest

from gsf.case.dictedit import get
from gsf.case.foamcase import PROJECT
from gsf.demcalibrate import chute, fit
from gsf.demcalibrate.material import MaterialError, load

MATERIAL = PROJECT / "validation" / "demCalibration" / "material.yaml"

FOAM_MATERIAL = """
name blindHopper2mm4mm;
species
{
    fines  { diameter 2.0e-3; density 2100; massFraction 0.6; }
    coarse { diameter 4.0e-3; density 2100; massFraction 0.4; }
}
contact
{
    model hertz; youngsModulus 5.0e6; poissonsRatio 0.3; restitution 0.5;
    friction 0.5; rollingFriction 0.1; rollingModel cdt;   // constant directional torque
}
wall { youngsModulus 5.0e6; poissonsRatio 0.3; restitution 0.5; friction 0.5; }
timeStep auto;
"""


def cli(*args, **kw):
    return subprocess.run([sys.executable, "-m", "gsf.demcalibrate", *map(str, args)],
                          capture_output=True, text=True, cwd=PROJECT / "python", **kw)


def test_yaml_and_foam_dictionary_agree(case_dir):
    f = case_dir / "material"
    f.write_text(FOAM_MATERIAL)
    a, b = load(MATERIAL), load(f)
    assert a.species == b.species and a.contact == b.contact and a.wall == b.wall
    assert a.step() == pytest.approx(0.1 * a.rayleigh_time())
    # the Rayleigh time of 2 mm grains of 2100 kg/m3 at E = 5 MPa, nu = 0.3
    g = 5e6 / 2.6
    assert a.rayleigh_time() == pytest.approx(
        math.pi * 1e-3 * math.sqrt(2100 / g) / (0.1631 * 0.3 + 0.8766), rel=1e-12)
    # the coarse grains alone may take twice the step
    assert a.step(["coarse"]) == pytest.approx(2 * a.step(["fines"]))


@pytest.mark.parametrize("edit, keyword, words", [
    (("diameter: 2.0e-3", "diameter: -2.0e-3"), "species/fines/diameter", "outside"),
    (("friction: 0.5            # sliding, particle-particle", "friction: 2.5"),
     "contact/friction", "below about 1.5"),
    (("poissonsRatio: 0.3\n  restitution", "poissonsRatio: 0.5\n  restitution"),
     "contact/poissonsRatio", "0.5"),
    (("massFraction: 0.4", "massFraction: 0.5"), "species/*/massFraction", "sum to 1.1"),
    (("rollingModel: cdt", "rollingModel: cdtx"), "contact/rollingModel", "not one of"),
    (("timeStep: auto", "timeStep: 5e-5"), "timeStep", "Rayleigh time"),
    (("restitution: 0.5\n  friction: 0.5            # sliding, particle-wall",
      "restitution: 0.5"), "wall/friction", "missing"),
])
def test_bad_material_is_a_clear_error_before_any_dem(case_dir, edit, keyword, words):
    text = MATERIAL.read_text()
    assert edit[0] in text, edit[0]
    bad = case_dir / "bad.yaml"
    bad.write_text(text.replace(edit[0], edit[1], 1))
    with pytest.raises(MaterialError) as err:
        load(bad)
    msg = str(err.value)
    assert str(bad) in msg and f"'{keyword}'" in msg and words in msg, msg
    out = case_dir / "out"
    proc = cli(bad, out)
    assert proc.returncode == 2 and f"'{keyword}'" in proc.stderr, proc.stderr
    assert not out.exists()        # nothing written, no DEM started


def test_slab_volumes_add_up_to_the_sphere():
    zc = np.array([0.3, 1.7, 2.05])
    r = np.array([0.5, 0.9, 0.25])
    edges = np.linspace(-1, 4, 23)
    tot = sum(chute._slab_volume(zc, r, lo, hi) for lo, hi in zip(edges[:-1], edges[1:]))
    assert np.allclose(tot, 4 / 3 * math.pi * r ** 3, rtol=1e-13)


def test_chute_input(case_dir):
    m = load(MATERIAL)
    spec = chute.ChuteSpec(["fines", "coarse"], 27.5, depth=12, length=6, width=6,
                           settle=10, measure=5, frames=5)
    facts = chute.write(m, spec, case_dir / "c")
    text = (case_dir / "c" / "in.liggghts").read_text()
    d = facts["d"]
    assert d == pytest.approx(0.6 * 2e-3 + 0.4 * 4e-3)   # equal densities
    th = math.radians(27.5)
    assert f"vector {math.sin(th):.12g} 0 {-math.cos(th):.12g}" in text
    assert "rolling_friction cdt" in text and "create_box 3 domain" in text
    # fines and coarse by mass 0.6 / 0.4, the wall type 3
    assert "pts0 0.6 pts1 0.4" in text
    assert "peratomtypepair 3 0.5 0.5 0.5 0.5 0.5 0.5 0.5 0.5 0.5" in text
    assert facts["dt"] == pytest.approx(m.step()) and facts["measureSteps"] % 5 == 0
    # the random base covers the floor: RSA at 0.8 d leaves no hole a grain falls through
    assert facts["baseGrains"] > 0.8 * 36 / (math.pi / 4 * 0.8 ** 2) * 0.5
    # seeds fixed: the same input twice
    chute.write(m, spec, case_dir / "c2")
    assert (case_dir / "c2" / "in.liggghts").read_text() == text


def test_mu_fit_recovers_a_known_law_and_covers_it():
    rng = np.random.default_rng(3)
    true = (0.38, 0.64, 0.28)
    i = np.array([0.02, 0.05, 0.1, 0.2, 0.35, 0.6])
    exact = fit.fit_mu([{"I": x, "Ierr": 1e-3 * x, "mu": float(fit.mu_of_i(x, *true))}
                        for x in i])
    assert [exact["mus"], exact["mu2"], exact["I0"]] == pytest.approx(true, rel=1e-4)
    covered = 0
    for trial in range(40):
        ierr = 0.05 * i
        pts = [{"I": float(x * (1 + 0.05 * rng.standard_normal())), "Ierr": float(e),
                "mu": float(fit.mu_of_i(x, *true))} for x, e in zip(i, ierr)]
        f = fit.fit_mu(pts)
        lo, hi = f["intervals"]["mus"]
        covered += lo <= true[0] <= hi
    assert covered >= 34            # a 95 % interval: 38 of 40 expected
    few = fit.fit_mu([{"I": 0.1, "Ierr": 0.01, "mu": 0.45}] * 2)
    assert "error" in few


def test_phi_fit_line():
    pts = [{"I": x, "phi": 0.6 - 0.2 * x} for x in (0.05, 0.1, 0.2, 0.3)]
    f = fit.fit_phi(pts)
    assert f["phiMax"] == pytest.approx(0.6) and f["b"] == pytest.approx(0.2)


SMOKE = PROJECT / "validation" / "demCalibration" / "smokeReference"
#: the smoke run: the reference's material in a 6 d box (about 550 grains),
#: 4 of its inclinations, started from a Bagnold profile (the reference
#: started from rest) and settled for half the reference's time
SMOKE_ARGS = ["--cells", "chute", "wall", "--sets", "mixture", "--start", "bagnold",
              "--angles", "26", "27", "28", "29", "--depth", "16", "--box", "6",
              "--settle", "200", "--measure", "50", "--frames", "20",
              "--wall-depth", "5", "--wall-box", "5", "--wall-slide", "10",
              "--jobs", "2", "--quiet"]


def test_smoke_calibration_recovers_the_reference_mu_s(case_dir):
    """End to end with LIGGGHTS: material file -> inputs -> runs -> dumps ->
    fits -> calibration.json and the fragment.  The reference is
    validation/demCalibration/smokeReference (the same material, 10 d box,
    6 inclinations, 400 + 80 sqrt(d/g): `gsf demcalibrate
    validation/demCalibration/smokeReference/material.yaml
    validation/demCalibration/smokeReference --cells chute --sets mixture`,
    started from rest: mu_s 0.4217, 95 % [0.4049, 0.4386], 6 steady points);
    the smoke's mu_s must fall inside the reference's 95 % interval, and its
    four cells must be steady (a 5 % trend of the speed at most)."""
    ref = json.loads((SMOKE / "calibration.json").read_text())
    lo, hi = ref["chute"]["mixture"]["mu"]["intervals"]["mus"]
    out = case_dir / "out"
    proc = cli(SMOKE / "material.yaml", out, *SMOKE_ARGS, timeout=300)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    cal = json.loads((out / "calibration.json").read_text())
    fm = cal["chute"]["mixture"]["mu"]
    assert fm["n"] >= 4, cal["cells"]
    assert lo <= fm["mus"] <= hi, (fm["mus"], lo, hi)
    # the fragment is a dictionary with the fitted values
    text = (out / "granularProperties.calibrated").read_text()
    assert float(get(text, "granularViscosity/muICoeffs/mus")) == pytest.approx(
        fm["mus"], rel=1e-3)
    assert get(text, "granularViscosity/model") == "muI"
    # the wall cell: the lid's load balanced by the grains, a friction
    # between 0 and the sliding friction of the contact
    w = cal["wall"]
    assert 0.05 < w["muW"] < 0.5 and w["interval"][0] < w["muW"] < w["interval"][1]
    # inputs kept beside the results, dumps out of git
    runs = sorted(p.name for p in (out / "runs").iterdir())
    assert "wall_mixture" in runs and "chute_mixture_26deg" in runs
    assert (out / "runs" / "chute_mixture_26deg" / "in.liggghts").is_file()
    ignored = subprocess.run(["git", "check-ignore", "-q",
                              str(SMOKE / "runs" / "x" / "dump" / "frame.0.txt")],
                             cwd=PROJECT)
    assert ignored.returncode == 0


def test_fragment_is_read_by_the_solver(case_dir):
    """The fragment's entries, as written for a calibrated binary, run the
    coarse hopper wedge: mu(I) with the fitted values, the shear-rate
    closures with Cs and CD, the wall with mu_w (a few steps; the log echoes
    the coefficients)."""
    from builders import hopper_wedge
    from gsf.case.dictedit import find
    from gsf.demcalibrate import output
    iv = {"mus": [0.40, 0.44], "mu2": [0.6, 0.9], "I0": [0.1, 0.5]}
    cal = {"material": "m", "materialFile": "m.yaml", "date": "today",
           "continuum": {"set": "mixture"},
           "chute": {"mixture": {"steadyAngles": [26, 27, 28, 29],
                                 "mu": {"n": 4, "mus": 0.42, "mu2": 0.75, "I0": 0.31,
                                        "intervals": iv},
                                 "phi": {"phiMax": 0.58, "b": 0.13,
                                         "intervals": {"phiMax": [0.57, 0.59]}}}},
           "segregation": {"Cs": 0.11, "CsInterval": [0.08, 0.14], "CD": 0.046,
                           "CDInterval": [0.04, 0.052], "cells": 2,
                           "method": "rise of the centres of mass"},
           "wall": {"muW": 0.23, "interval": [0.19, 0.26], "slipRatio": 0.7,
                    "sliding": True, "loadPa": 1648}}
    text = output.fragment(cal)

    def body(key):
        e = find(text, key)
        return text[e.value_start + 1:e.close]

    case = hopper_wedge(case_dir, end_time=0.003, viscosity=body("granularViscosity"),
                        segregation=body("segregationFlux"),
                        wall=f"type coulombWallFriction; muW {cal['wall']['muW']}; "
                             "value uniform (0 0 0);")
    log = case.run("granularSegregationFoam", timeout=120).stdout
    import re
    mu = re.search(r"mu\(I\): mu_s (\S+), mu_2 (\S+), I_0 (\S+),", log)
    assert mu, log[-3000:]
    assert [float(x) for x in mu.groups()] == pytest.approx([0.42, 0.75, 0.31], rel=1e-12)
    gp = (case.root / "constant" / "granularProperties").read_text()
    d_s, d_l = sorted(float(get(gp, f"{n}/d")) for n in ("fines", "coarse"))
    s_ab = re.search(r"shearRateSegregation: S_ab \[m\] .*?\(0 (-?[0-9.e+-]+)\)", log)
    assert s_ab and abs(float(s_ab.group(1))) == pytest.approx(
        0.11 * d_s * math.log(d_l / d_s), rel=1e-12)
    assert "mechanism shearRateDiffusion" in log
