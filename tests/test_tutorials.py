"""The paper's hopper scenes at coarse resolution (tutorials/*/Allrun -coarse).

hopperConsistency (Fig. 2): the fines-rich slice leaves whole.  Bounds:
- the slice's excess fines mass leaves the hopper to 1e-6 relative
  (measured 2e-10);
- 10-90 % rise and fall of its outflow signal, in units of the discharged
  fraction: measured 0.036 and 0.038 at default resolution (2.5 mm,
  vanLeer), 0.050 and 0.054 at coarse (5 mm).  The spread of a TVD-limited
  front after a given travel grows like the square root of the cell size, so
  the coarse run should give sqrt(2) x 0.037 = 0.052; the bound is that plus
  20 %, 0.062;
- its width at half height within 5 % of its initial width (0.0949 against
  0.0944 measured at coarse, 0.0943 at default): neither smeared nor lost;
- the signal reaches its plateau (peak above 0.9 of the jump; upwind, for
  comparison, reaches only 0.54 at coarse resolution).

shortHopper6040 (Fig. 5): the outflow starts at the mixture's composition
(first bin within 0.02 of 0.6) and is depleted of fines at the end of the
discharge: at default resolution the last bin is 0.08 below the peak (0.52
against 0.61 at coarse, 0.53 against 0.61 at default), so the test asks
for at least 0.04 below the peak, half the measured drop.
"""
import json
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from gsf.case.foamcase import foam_env
from gsf.post.discharge import read_discharge, segregation_in_time
from gsf.post.slice import measure

TUTORIALS = Path(__file__).resolve().parents[1] / "tutorials"


def run_tutorial(name: str, dst: Path, *args: str) -> Path:
    case = dst / name
    shutil.copytree(TUTORIALS / name, case,
                    ignore=shutil.ignore_patterns("0", "[1-9]*", "processor*",
                                                  "postProcessing", "log.*",
                                                  "constant/polyMesh"))
    proc = subprocess.run(["bash", "-c", f"./Allclean >/dev/null; ./Allrun {' '.join(args)}"],
                          cwd=case, env=foam_env(), capture_output=True, text=True,
                          timeout=900)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    return case


def test_consistency_slice_leaves_whole(case_dir):
    case = run_tutorial("hopperConsistency", case_dir, "-coarse")
    res = measure(case)
    print(json.dumps(res, indent=1))
    assert res["dischargedFraction"] > 0.999
    assert res["excessFinesRelError"] < 1e-6
    assert res["rise10to90"] < 0.062
    assert res["fall90to10"] < 0.062
    assert abs(res["sliceWidthAtHalf"] / res["initialSliceWidth"] - 1) < 0.05
    assert res["peak"] > 0.9


def test_short_hopper_segregation_in_time(case_dir):
    case = run_tutorial("shortHopper6040", case_dir, "-coarse")
    t = read_discharge(case)
    assert np.abs(t["balanceError"]).max() < 1e-12
    x, y = segregation_in_time(t, "fines", 20)
    print("segregation in time:", np.round(y, 4))
    assert abs(y[0] - 0.6) < 0.02
    assert y[-1] < np.nanmax(y) - 0.04
    # ParaView's reader file is there after Allrun, and the progress line
    # was printed
    assert (case / "shortHopper6040.foam").exists()
    log = (case / "log.granularSegregationFoam").read_text()
    assert "Progress: t = " in log and "left ~" in log


def test_short_hopper_parallel_matches_serial(case_dir):
    """Allrun -parallel 2 (decomposePar, mpirun, reconstructPar) gives the
    serial outlet curves to within 1e-3 absolute (measured: 1.4e-4 in the
    segregation-in-time curve, 4e-5 in the discharged fraction)."""
    serial = run_tutorial("shortHopper6040", case_dir / "serial", "-coarse")
    par = run_tutorial("shortHopper6040", case_dir / "parallel", "-coarse", "-parallel", "2")
    a, b = read_discharge(serial), read_discharge(par)
    _, ya = segregation_in_time(a, "fines", 20)
    _, yb = segregation_in_time(b, "fines", 20)
    assert np.nanmax(np.abs(ya - yb)) < 1e-3
    fb = np.interp(a["time"], b["time"], b["dischargedFraction"])
    assert np.abs(fb - a["dischargedFraction"]).max() < 1e-3
    # reconstructPar wrote every time (the boundary conditions are loadable)
    assert "FATAL" not in (par / "log.reconstructPar").read_text()
    assert len([p for p in par.iterdir() if p.name.replace(".", "").isdigit()]) > 20


def test_short_hopper_unstructured_gmsh_mesh(case_dir):
    """The same case on the unstructured gmsh mesh (Allrun -coarse -gmsh):
    it runs, the mass balance closes, and the outflow starts at the mixture's
    composition, as on the blockMesh mesh."""
    case = run_tutorial("shortHopper6040", case_dir, "-coarse", "-gmsh")
    assert "axis" in (case / "constant/polyMesh/boundary").read_text()
    t = read_discharge(case)
    assert np.abs(t["balanceError"]).max() < 1e-12
    assert t["dischargedFraction"][-1] > 0.99
    _, y = segregation_in_time(t, "fines", 20)
    assert abs(y[0] - 0.6) < 0.02


def _drum_report(case: Path) -> dict[str, float]:
    out = (case / "log.drumReport").read_text()
    import re
    si = float(re.search(r"std\(c\)/mean\(c\): \S+ at t = 0 s, (\S+)", out).group(1))
    inner, outer = map(float, re.search(
        r"inner half \(r < R/2\) fines fraction (\S+), outer half (\S+)", out).groups())
    radial = read_table_csv(case / "postProcessing" / "drumReport" / "drumRadial.csv")
    return dict(si=si, inner=inner, outer=outer, rim=radial[-1][-1])


def read_table_csv(path: Path) -> list[list[float]]:
    import csv
    with open(path) as fh:
        rows = list(csv.reader(fh))[1:]
    return [[float(v) for v in r] for r in rows]


def test_rotating_drum_radial_segregation(case_dir):
    """rotatingDrum at 12 cells per quarter wall, 5 turns: the shear-
    activated percolation makes a fines-rich core and a coarse rim
    (measured at 24 cells: index 0.119, inner half 0.517, outer 0.496,
    outer ring 0.40);
    eq. (4c) as published (-paper) sends the fines to the wall instead;
    the frame-invariant closures (-shearRate, issue 13) make the radial core
    (measured at 24 cells: index 0.330, inner half 0.630, outer 0.456,
    outer ring 0.33).
    Solids mass (to round-off over the steps) and bounds are kept in all."""
    res = {}
    for variant in ("", "-paper", "-shearRate"):
        case = run_tutorial("rotatingDrum", case_dir / (variant or "activated"),
                            "-cells", "12", variant)
        log = (case / "log.granularSegregationFoam").read_text()
        import re
        for s in ("fines", "coarse"):
            m = [float(v) for v in re.findall(rf"Species {s}: mass = (\S+)", log)]
            # ~2500 steps of round-off (measured 1.5e-12)
            assert abs(m[-1] - m[0]) / m[0] < 1e-11
        mins = [float(v) for v in re.findall(r"min = (\S+)", log)]
        assert min(mins) >= -1e-15          # round-off (measured -5e-20)
        res[variant] = _drum_report(case)
        print(variant or "activated", res[variant])
    act, paper = res[""], res["-paper"]
    # measured at 12 cells: index 0.122, inner 0.504, outer 0.494, outer
    # ring 0.414; -paper: outer ring 0.613
    assert act["si"] > 0.05 and act["inner"] > act["outer"]
    assert act["rim"] < 0.45
    assert paper["rim"] > 0.55
    # measured at 12 cells (three cells across the flowing layer, so much
    # weaker than at 24): index 0.107, inner 0.528, outer 0.489, outer ring
    # 0.445
    sr = res["-shearRate"]
    assert sr["si"] > 0.08 and sr["inner"] > sr["outer"] + 0.02
    assert sr["rim"] < 0.47


def test_rotating_drum_mu_i_rolling(case_dir):
    """rotatingDrum -muI -shearRate on a coarse layer-aligned mesh (12
    cells per quarter wall, 0.8 mm across the band; 978 cells): the flow
    solved with mu(I) and the turning wall is a rolling regime, the surface
    at the angle of a dense flow (between tan^-1 mu_s = 20.9 and tan^-1
    mu_2 = 32.7 degrees; measured 25.4, as at 0.2-0.4 mm across), the bed
    below the layer turning rigidly (within 10 %: measured 4.7 %; 24-28 %
    with the laplacian-only stress), its pressure positive (p <= 0 in less
    than 1 % of its volume: 40 % without the consistent correction on finer
    meshes), a layer of 8-20 mm at the centre (13 mm); the shear-rate
    closures put the fines in the core, and the solids mass and bounds are
    kept."""
    import re
    import numpy as np
    from gsf.case.foamcase import Case
    from gsf.post.drumflow import flow_metrics
    from gsf.studies.segregation import surface_angle
    case = run_tutorial("rotatingDrum", case_dir / "muI", "-cells", "12", "-muI",
                        "-shearRate", "-bandCell", "8e-4")
    log = (case / "log.granularSegregationFoam").read_text()
    for s in ("fines", "coarse"):
        m = [float(v) for v in re.findall(rf"Species {s}: mass = (\S+)", log)]
        assert abs(m[-1] - m[0]) / m[0] < 1e-11
    mins = [float(v) for v in re.findall(r"min = (\S+)", log)]
    assert min(mins) >= -1e-12
    c = Case(case)
    angles = [surface_angle(c, t) for t in c.times()[2:]]
    print("angles", np.round(angles, 1))
    assert 20.9 < min(angles) and max(angles) < 32.7, angles
    C, V = c.cell_centres(), c.cell_volumes()
    t = c.times()[-1]
    f = c.read_field("f.fines", t) + c.read_field("f.coarse", t)
    m = flow_metrics(C, V, f, c.read_field("U", t), c.read_field("p", t), 1.0, 0.05)
    print({k: v for k, v in m.items() if k != "profile"})
    assert m["bedShareNonPositiveP"] < 0.01, m
    assert m["deepRigidRMS"] < 0.1, m
    assert 0.008 < m["layerDepth"] < 0.02, m
    r = _drum_report(case)
    print(r)
    assert r["inner"] > r["outer"] and r["rim"] < 0.47, r


def test_hopper3d_snappy_smoke(case_dir):
    """tutorials/hopper3D at 8 mm: the STL surface meshed by snappyHexMesh
    passes checkMesh with the named patches, and 0.1 s of discharge on 2
    ranks (decomposePar, mpirun, reconstructPar) closes the mass balance
    and lets material out of the orifice only."""
    import re
    case = case_dir / "hopper3D"
    shutil.copytree(TUTORIALS / "hopper3D", case,
                    ignore=shutil.ignore_patterns("0", "[1-9]*", "processor*",
                                                  "postProcessing", "log.*",
                                                  "polyMesh", "triSurface"))
    cd = case / "system" / "controlDict"
    text = re.sub(r"\nendTime\s+[^;]*;", "\nendTime 0.1;", cd.read_text())
    cd.write_text(re.sub(r"\nwriteInterval\s+[^;]*;", "\nwriteInterval 0.05;", text))
    proc = subprocess.run(["bash", "-c", "./Allclean >/dev/null; ./Allrun -cell 0.008 -np 2"],
                          cwd=case, env=foam_env(), capture_output=True, text=True,
                          timeout=900)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    check = (case / "log.checkMesh").read_text()
    assert "Mesh OK." in check
    boundary = (case / "constant/polyMesh/boundary").read_text()
    for patch in ("walls", "orifice", "top"):
        assert re.search(rf"\n\s*{patch}\s*\n\s*\{{", boundary), patch
    t = read_discharge(case)
    assert np.abs(t["balanceError"]).max() < 1e-12
    assert t["dischargedFraction"][-1] > 0.001
    assert abs(t["outOther"][-1]) < 1e-12


def _wedge_steps_to(prepared, dst, end: float, n_correctors: str | None = None):
    """A copy of the PREPARED shortHopper6040 case (mesh and initial
    fields) run to END s (n_correctors: PIMPLE/nCorrectors changed in the
    copy): the time steps [s] from the log."""
    import re
    from gsf.case import dictedit
    from gsf.case.foamcase import Case
    shutil.copytree(prepared, dst)
    case = Case(dst)
    cd = case.root / "system" / "controlDict"
    cd.write_text(dictedit.set_entry(cd.read_text(), "endTime", f"{end:g}"))
    if n_correctors:
        fvs = case.root / "system" / "fvSolution"
        fvs.write_text(dictedit.set_entry(fvs.read_text(), "PIMPLE/nCorrectors", n_correctors))
    case.run("granularSegregationFoam")
    log = (case.root / "log.granularSegregationFoam").read_text()
    return np.array([float(v) for v in re.findall(r"\ndeltaT = (\S+)", log)])


def test_wedge_step_is_the_courant_numbers(case_dir):
    """shortHopper6040 at 2.5 mm (issue 16 point 5, validation/hopper3D/
    report.md): with three PISO correctors, the setting before, the
    momentum matrix's viscous coefficients over the cone's compressed cells
    (0.6 mm at the orifice) leave a velocity error that grows from step to
    step above about 1e-3 s, and the adjustable step hovers there from
    t = 0.1 s (measured 1.00e-3 - 1.01e-3 s up to 0.6 s); with the
    tutorial's five it is the Courant number's (measured 1.84e-3 -
    1.88e-3 s from 0.17 to 0.26 s).  Over the last 50 steps to 0.3 s the
    tutorial's step must stay above 1.5e-3 s, and three correctors' below
    1.2e-3 s (the measure tells the two settings apart)."""
    from gsf.case.foamcase import copy_inputs
    prepared = copy_inputs(TUTORIALS / "shortHopper6040", case_dir / "prepared").root
    subprocess.run(["bash", "-c", "./Allrun -prepare > log.Allrun 2>&1"], cwd=prepared,
                   env=foam_env(), check=True)
    five = _wedge_steps_to(prepared, case_dir / "five", 0.3)
    three = _wedge_steps_to(prepared, case_dir / "three", 0.3, "3")
    print("five: %.3g-%.3g s, three: %.3g-%.3g s" % (five[-50:].min(), five[-50:].max(),
                                                       three[-50:].min(), three[-50:].max()))
    assert len(five) > 100 and len(three) > 100
    assert five[-50:].min() > 1.5e-3
    assert three[-50:].max() < 1.2e-3


def _entry(text: str, key: str) -> str:
    from gsf.case import dictedit
    return dictedit.get(text, key) or ""


def test_mu_i_option_sets_the_validated_numerics(case_dir):
    """shortHopper6040 -muI and hopper3D -muI (caseSetMuI, issue 12): the muI
    model with the cap 100, the full stress, maxCo 0.5 and maxDeltaT 1e-4 s,
    three PISO correctors (the wedge's default is five since issue 16
    point 5), and the orifice refined by default (the wedge's cone graded 8
    times, the 3D orifice region at level 2); -refineOrifice still
    chooses; the paper's constant stays the default."""
    from gsf.case.foamcase import Case

    def prepare(name, sub, *args):
        case = case_dir / sub / name
        shutil.copytree(TUTORIALS / name, case,
                        ignore=shutil.ignore_patterns("0", "[1-9]*", "processor*",
                                                      "postProcessing", "log.*",
                                                      "polyMesh", "triSurface"))
        proc = subprocess.run(["bash", "-c", f"./Allrun {' '.join(args)} -prepare"],
                              cwd=case, env=foam_env(), capture_output=True,
                              text=True, timeout=600)
        assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
        return case

    wedge = prepare("shortHopper6040", "muI", "-muI", "-coarse")
    gp = (wedge / "constant/granularProperties").read_text()
    cd = (wedge / "system/controlDict").read_text()
    assert _entry(gp, "granularViscosity/model") == "muI", gp
    assert "muMax 100" in gp
    assert _entry(gp, "viscousStress") == "full"
    assert float(_entry(cd, "maxDeltaT")) == 1e-4
    assert float(_entry(cd, "maxCo")) == 0.5
    assert _entry((wedge / "system/fvSolution").read_text(), "PIMPLE/nCorrectors") == "3"
    uniform = prepare("shortHopper6040", "muI1", "-muI", "-coarse", "-refineOrifice", "1")
    plain = prepare("shortHopper6040", "paper", "-coarse")
    n8, n1, n0 = (Case(c).n_cells() for c in (wedge, uniform, plain))
    assert n8 > n1 == n0, (n8, n1, n0)
    gp0 = (plain / "constant/granularProperties").read_text()
    assert _entry(gp0, "viscousStress") == "paper" and "constantCoeffs" in gp0
    assert float(_entry((plain / "system/controlDict").read_text(), "maxDeltaT")) == 0.01
    assert _entry((plain / "system/fvSolution").read_text(), "PIMPLE/nCorrectors") == "5"

    fine = prepare("shortHopper6040", "muIfine", "-muI", "-fine")
    assert float(_entry((fine / "system/controlDict").read_text(), "maxDeltaT")) == 5e-5

    h3 = prepare("hopper3D", "muI", "-muI", "-cell", "0.01", "-np", "1")
    assert _entry((h3 / "constant/granularProperties").read_text(), "viscousStress") == "full"
    assert float(_entry((h3 / "system/controlDict").read_text(), "maxDeltaT")) == 1e-4
    assert "levels ((1e15 2))" in (h3 / "system/snappyHexMeshDict").read_text()


def _one_step_drum(case_dir, options: str = ""):
    """tutorials/rotatingDrum run for one step of 1 ms (its Allrun with
    these options), every step written: the case folder."""
    from gsf.case import dictedit
    from gsf.case.foamcase import copy_inputs
    case = case_dir / "rotatingDrum"
    copy_inputs(TUTORIALS / "rotatingDrum", case)
    cd = case / "system" / "controlDict"
    text = cd.read_text()
    for key, value in (("endTime", "0.001"), ("adjustTimeStep", "no"),
                       ("writeControl", "timeStep"), ("writeInterval", "1")):
        text = dictedit.set_entry(text, key, value)
    cd.write_text(text)
    subprocess.run(["bash", "-c", f"./Allrun {options} > log.Allrun 2>&1"], cwd=case,
                   env=foam_env(), check=True)
    return case


def test_no_memory_growth_per_step(case_dir):
    """The solver's memory does not grow with the steps: rotatingDrum
    -shearRate (the flux-form closures, their cached shear rates) run for
    1 and for 3 s (about 370 and 1100 steps, 3600 cells): the same peak
    resident memory to 4 MB.  Before the fix, segregationFluxFields lost
    the two shear-rate fields of every step (HashPtrTable::set of v1912
    does not delete what it replaces): +70 MB from 1100 to 3300 steps
    here, 20 GB before the OOM killer stopped a 96-cell tumbler."""
    import sys

    from gsf.case import dictedit
    from gsf.case.foamcase import copy_inputs

    code = ("import resource, subprocess, sys; subprocess.run(['granularSegregationFoam', "
            "'-case', sys.argv[1]], check=True, stdout=subprocess.DEVNULL); "
            "print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)")
    peak = {}
    for end in (1, 3):
        case = case_dir / f"drum{end}"
        copy_inputs(TUTORIALS / "rotatingDrum", case)
        subprocess.run(["bash", "-c", "./Allrun -shearRate -prepare > log.Allrun 2>&1"],
                       cwd=case, env=foam_env(), check=True)
        cd = case / "system" / "controlDict"
        cd.write_text(dictedit.set_entry(cd.read_text(), "endTime", str(end)))
        out = subprocess.run([sys.executable, "-c", code, str(case)], env=foam_env(),
                             capture_output=True, text=True, check=True)
        peak[end] = int(out.stdout.split()[-1])     # kB
    print(peak)
    assert peak[3] - peak[1] < 4096, peak


def test_tumbler_band_mesh(case_dir):
    """The layer-aligned drum mesh (rotatingDrum -bandCell, gsf drum
    --band-cell; issue 13, the tumbler's front): the O-grid turned to the
    surface (30 degrees), cells of 0.2 mm across the band -14..3 mm of the
    surface normal, growing by at most 1.1 to the core's 1.67 mm (24 cells);
    checkMesh passes, the drum's area is kept to the arcs' 1e-3, and the
    layer probe of gsf tumblerscaling reads the prescribed 10 mm layer
    within one band cell and the surface within 0.2 degrees."""
    from gsf.case.foamcase import Case
    from gsf.mesh.drum import band_grading
    from gsf.studies import tumblerscaling as T

    parts, n = band_grading(0.02, -0.014, 0.003, 2e-4, 0.04 / 24, 1.1)
    assert sum(f for f, _, _ in parts) == pytest.approx(1.0, abs=1e-12)
    assert n == sum(k for _, k, _ in parts)
    # a band reaching to 1 mm of the core's edge (the mu(I) layer's): the
    # segment too short to grow in gets uniform cells near the band's
    parts, n = band_grading(0.02, -0.019, 0.004, 4e-4, 0.04 / 48, 1.1)
    assert sum(f for f, _, _ in parts) == pytest.approx(1.0, abs=1e-12)
    below = parts[0][0] * 0.04 / parts[0][1]          # its cell [m]
    assert parts[0][2] == 1.0 and 4e-4 / 1.5 < below < 4e-4 * 1.5, parts

    case = _one_step_drum(case_dir, "-bandCell 2e-4")
    assert "Mesh OK." in (case / "log.checkMesh").read_text()
    c = Case(case)
    C, V = c.cell_centres(), c.cell_volumes()
    assert V.sum() == pytest.approx(np.pi * 0.05 ** 2 * 0.04 / 24, rel=1e-3)
    # one column of cells along the turned normal, next to the centre
    th = np.radians(30)
    along = C[:, :2] @ np.array([np.cos(th), np.sin(th)])
    y = C[:, :2] @ np.array([-np.sin(th), np.cos(th)])
    h = 0.04 / 24
    ys = np.sort(y[np.abs(along - 0.5 * h) < 0.25 * h])
    d = np.diff(ys)
    band = (ys[:-1] > -0.014) & (ys[1:] < 0.003)
    assert band.sum() >= 80 and np.allclose(d[band], 2e-4, rtol=0.05), d[band]
    core = (ys[:-1] > -0.02) & (ys[1:] < 0.02)
    ratio = np.maximum(d[1:] / d[:-1], d[:-1] / d[1:])[core[1:] & core[:-1]]
    assert ratio.max() < 1.1 + 1e-3, ratio.max()
    assert d[core].max() < 1.01 * h
    r = T.layer(c, c.times()[-1], C)
    print(r)
    assert abs(r["depth"] - 0.010) < 2e-4, r
    assert abs(r["angle"] - 30) < 0.2, r


def test_tumbler_layer_probe(case_dir):
    """The flowing-layer probe of gsf tumblerscaling (the depth delta_0 of
    Lambda Pe, issue 13) on the prescribed rolling layer of rotatingDrum:
    one step, the layer 10 mm deep at the centre under a surface at 30
    degrees; measured 9.82 mm and 29.7 degrees at 24 cells per quarter
    wall (cells about 1.5 mm): the bound is half a cell and one degree.
    The study's case carries the scaled coefficients of its run."""
    from gsf.case import dictedit
    from gsf.case.foamcase import Case
    from gsf.studies import tumblerscaling as T
    case = _one_step_drum(case_dir)
    c = Case(case)
    r = T.layer(c, c.times()[-1], c.cell_centres())
    print(r)
    assert abs(r["depth"] - 0.010) < 0.75e-3, r
    assert abs(r["angle"] - 30) < 1, r
    assert r["surfaceSpeed"] > 0, r
    prepared = T.prepare(case_dir / "study", "same0.5", 2)
    gp = (prepared / "constant" / "granularProperties").read_text()
    assert float(dictedit.get(gp, "segregationFlux/shearRateSegregationCoeffs/Cs")) \
        == pytest.approx(0.13)
    assert float(dictedit.get(gp, "segregationFlux/shearRateDiffusionCoeffs/CD")) \
        == pytest.approx(0.021)
    end = dictedit.get((prepared / "system" / "controlDict").read_text(), "endTime")
    assert float(end) == pytest.approx(4 * np.pi, rel=1e-6)


def test_drum_flow_metrics_on_a_known_rolling_flow():
    """gsf drumflow's measures on a constructed flow: a half-filled drum
    (R 5 cm) at 25 degrees turning rigidly at 1 rad/s, with a layer in
    which the velocity along the surface is omega d - U0 (1 - d/delta)
    (U0 0.1 m/s, delta 10 mm, so it turns uphill at d = U0/(omega +
    U0/delta) = 9.09 mm) and p <= 0 in a known part of the bed: the angle,
    the layer depth, the surface speed, the rigid deep bed and the
    non-positive share are recovered."""
    import numpy as np
    from gsf.post.drumflow import flow_metrics
    R, omega, U0, delta, a = 0.05, 1.0, 0.1, 0.01, np.radians(25)
    h = 5e-4
    g = np.arange(-R + h / 2, R, h)
    X, Y = np.meshgrid(g, g)
    inside = np.hypot(X, Y) < R
    x, y = X[inside], Y[inside]
    C = np.stack([x, y, np.zeros_like(x)], 1)
    V = np.full(len(x), h * h * 1e-3)
    tang = np.array([np.cos(a), np.sin(a)])
    nrm = np.array([-np.sin(a), np.cos(a)])
    depth = -(np.stack([x, y], 1) @ nrm)
    f = np.where(depth > 0, 0.55, 0.0)
    U = omega * np.stack([-y, x, np.zeros_like(x)], 1)
    layer = (depth > 0) & (depth < delta)
    U[layer, :2] -= np.outer(U0 * (1 - depth[layer] / delta), tang)
    p = np.where(depth > 0, 1000 * depth, 0.0)
    neg = (depth > 0) & (x > 0.02)
    p[neg] = -1.0
    m = flow_metrics(C, V, f, U, p, omega, R)
    assert abs(m["angle"] - 25) < 0.3, m["angle"]
    assert abs(m["layerDepth"] - U0 / (omega + U0 / delta)) < 5e-4, m["layerDepth"]
    # the first bin below the surface is 0-2 mm: mean depth 1 mm
    assert abs(m["surfaceSpeed"] - (U0 * (1 - 0.1) - omega * 0.001)) < 3e-3, m["surfaceSpeed"]
    assert m["deepRigidRMS"] < 1e-9
    share = V[neg].sum() / V[depth > 0].sum()
    assert abs(m["bedShareNonPositiveP"] - share) < 1e-12
    assert m["airSpeedMax"] <= omega * R * (1 + 1e-9)
