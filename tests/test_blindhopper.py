"""gsf blindhopper: the blind prediction's case is built from the
calibration alone (the committed calibration.json of validation/
demCalibration), its bad inputs are clear errors, and the case it writes
runs: the solver reads the calibrated mu(I), shear-rate closures and wall
friction, and the fill holds the material's mass fractions at the
calibrated packing."""
from __future__ import annotations

import copy
import json
import math
import re
import subprocess

import numpy as np
import pytest

from gsf.case.dictedit import get, set_entry
from gsf.case.foamcase import PROJECT, Case, foam_env
from gsf.studies import blindhopper as bh

CAL = PROJECT / "validation" / "demCalibration" / "calibration.json"


def test_coefficients_and_interval_ends():
    coef = bh.coefficients(CAL)
    cal = json.loads(CAL.read_text())
    assert coef["mus"][0] == cal["continuum"]["mus"]
    assert coef["Cs"][1] == cal["segregation"]["CsInterval"]
    assert coef["fill"] == cal["chute"][cal["continuum"]["set"]]["phi"]["phiMax"]
    nom = bh.variant_values(coef, "nominal")
    low = bh.variant_values(coef, "musLow")
    high = bh.variant_values(coef, "CsHigh")
    assert low["mus"] == coef["mus"][1][0] < nom["mus"]
    # mu_s alone moves: mu_2 and I_0 stay at their fitted values
    assert (low["mu2"], low["I0"], low["Cs"]) == (nom["mu2"], nom["I0"], nom["Cs"])
    assert high["Cs"] == coef["Cs"][1][1] > nom["Cs"]
    assert high["mus"] == nom["mus"]
    with pytest.raises(bh.CalibrationError, match="unknown variant"):
        bh.variant_values(coef, "everything")


@pytest.mark.parametrize("edit, message", [
    (lambda c: c.pop("segregation"), "'segregation'"),
    (lambda c: c["wall"].pop("muW"), "'wall.muW'"),
    (lambda c: c["continuum"]["intervals"].pop("mus"), "'continuum.intervals.mus'"),
    (lambda c: c["chute"]["mixture"].pop("phi"), "'chute.mixture.phi'"),
    (lambda c: c["segregation"].update(Cs=1.0), "Cs = 1.0 outside its interval"),
    (lambda c: c["continuum"].update(mu2=0.3), "mu2 = 0.3 is not above"),
])
def test_bad_calibration_is_a_clear_error(tmp_path, edit, message):
    cal = json.loads(CAL.read_text())
    cal["materialFile"] = str(PROJECT / cal["materialFile"])
    bad = copy.deepcopy(cal)
    edit(bad)
    path = tmp_path / "calibration.json"
    path.write_text(json.dumps(bad))
    with pytest.raises(bh.CalibrationError) as e:
        bh.coefficients(path)
    assert str(path) in str(e.value) and message in str(e.value)


def test_prediction_case_runs_with_the_calibration(case_dir):
    """The musLow case at 5 mm cells: mesh, fill, a few steps."""
    coef = bh.coefficients(CAL)
    vals = bh.prepare(case_dir, coef, "musLow", cell=0.005, max_dt=1e-4)
    env = dict(foam_env(), PWD=str(case_dir))
    proc = subprocess.run(["./Allrun", "-cell", "0.005", "-prepare"], cwd=case_dir,
                          env=env, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    case = Case(case_dir)
    fines = case.read_field("f.fines", "0")
    coarse = case.read_field("f.coarse", "0")
    vol = case.cell_volumes()
    full = fines + coarse > 0
    # the fill: the calibrated packing, the material's 60/40 by mass
    assert np.allclose((fines + coarse)[full], coef["fill"], rtol=1e-5)
    assert (fines * vol).sum() / ((fines + coarse) * vol).sum() == pytest.approx(0.6, rel=1e-5)
    cd = case_dir / "system" / "controlDict"
    cd.write_text(set_entry(cd.read_text(), "endTime", "0.002"))
    log = case.run("granularSegregationFoam", timeout=300).stdout
    mu = re.search(r"mu\(I\): mu_s (\S+), mu_2 (\S+), I_0 (\S+),", log)
    assert mu, log[-3000:]
    assert [float(x) for x in mu.groups()] == pytest.approx(
        [vals["mus"], vals["mu2"], vals["I0"]], rel=1e-5)
    assert vals["mus"] == pytest.approx(coef["mus"][1][0])
    s_ab = re.search(r"shearRateSegregation: S_ab \[m\] .*?\(0 (-?[0-9.e+-]+)\)", log)
    assert s_ab and abs(float(s_ab.group(1))) == pytest.approx(
        vals["Cs"] * 2e-3 * math.log(2.0), rel=1e-5)
    assert "mechanism shearRateDiffusion" in log
    u = (case_dir / "0" / "U").read_text()
    assert float(get(u, "boundaryField/walls/muW")) == pytest.approx(vals["muW"], rel=1e-5)
    radii = get(cd.read_text(), "functions/discharge/radii")
    r = [float(x) for x in radii.strip("()").split()]
    assert r == pytest.approx([0.0125 / math.sqrt(2), 0.0125], rel=1e-6)
