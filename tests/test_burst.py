"""Issue 12, point 8: a run that throws material out of its open top or
runs away stops with a message naming the time and the patch (or the
place), before it writes, and the last written time stays a restart point.

The eruption is made physical: the coarse hopper wedge of the discharge
test with gravity pointing up, so the bed "falls" through its 16 mm
headspace out of the open top (granularDischarge lists only the orifice,
so the top is a burst patch by default).
"""
import re

import numpy as np

from builders import hopper_wedge
from gsf.case import templates as T


#: the runaway message: time, speed, place, ratio, reference speed
RUNAWAY = re.compile(r"Runaway flow at time (\S+): speed (\S+) m/s at \(([^)]*)\), "
                     r"(\S+) times the reference speed (\S+) m/s")


def _upside_down_hopper(case_dir, end_time=0.5, write_interval=0.05,
                        burst=""):
    case = hopper_wedge(case_dir, end_time=end_time, mu=1.0)
    case.write("constant/g", T.gravity((0.0, 0.0, 9.81)),
               cls="uniformDimensionedVectorField")
    cd = case.root / "system" / "controlDict"
    text = cd.read_text()
    text = re.sub(r"writeInterval\s+[^;]+;", f"writeInterval {write_interval};",
                  text)
    if burst:
        text = text.replace("functions", f"burstCheck {{ {burst} }}\n\nfunctions", 1)
    cd.write_text(text)
    return case


def _times(case):
    out = []
    for p in case.root.iterdir():
        try:
            out.append(float(p.name))
        except ValueError:
            pass
    return sorted(out)


def test_material_out_of_the_top_stops_the_run(case_dir):
    case = _upside_down_hopper(case_dir)
    proc = case.run("granularSegregationFoam", check=False, timeout=120)
    log = proc.stdout + proc.stderr
    assert proc.returncode != 0
    m = re.search(r"Burst at time (\S+): solids were thrown out of patch "
                  r"'(\w+)', (\S+) of the solids", log)
    assert m, log[-3000:]
    t_burst, patch, lost = float(m.group(1)), m.group(2), float(m.group(3))
    assert patch == "top"
    assert 1e-4 < lost < 1e-2
    # The bed's surface is 16 mm below the top: free fall takes 57 ms
    assert 0.03 < t_burst < 0.2
    # Nothing at or after the burst time was written; the last written time
    # is complete (no in-progress marker) and named in the message
    times = _times(case)
    assert times and max(times) < t_burst
    last = case.root / f"{max(times):g}"
    assert not (last / "uniform" / "writeInProgress").exists()
    assert f"last written time {max(times):g} stays" in log


def test_burst_limit_and_patches_are_controls(case_dir):
    # A larger allowance lets more out before stopping
    case = _upside_down_hopper(case_dir, burst="maxLostFraction 0.05;")
    proc = case.run("granularSegregationFoam", check=False, timeout=120)
    log = proc.stdout + proc.stderr
    m = re.search(r"thrown out of patch 'top', (\S+) of the solids", log)
    assert m, log[-3000:]
    assert 0.05 < float(m.group(1)) < 0.1


def test_unknown_burst_patch_is_fatal_before_any_step(case_dir):
    case = _upside_down_hopper(case_dir, burst="patches (lid);")
    proc = case.run("granularSegregationFoam", check=False, timeout=60)
    log = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert "Keyword 'patches'" in log and "no patch lid" in log
    assert "controlDict" in log
    assert "Time = " not in log


def test_runaway_speed_stops_the_run(case_dir):
    # The same eruption judged by speed: a ratio below the free-fall speed
    # over the domain height (the bed reaches about 0.7 of it before it
    # leaves) must stop the run with the place, not the patch
    case = _upside_down_hopper(case_dir, burst="maxLostFraction 1; maxSpeedRatio 0.3;")
    proc = case.run("granularSegregationFoam", check=False, timeout=120)
    log = proc.stdout + proc.stderr
    m = RUNAWAY.search(log)
    assert m, log[-3000:]
    speed, ratio, uref = float(m.group(2)), float(m.group(4)), float(m.group(5))
    where = np.array([float(x) for x in m.group(3).split()])
    assert ratio > 0.3 and abs(speed / uref - ratio) < 1e-3 * ratio
    # sqrt(2 g H) for the 0.063 + 0.016 m cylinder over the cone
    assert 1.0 < uref < 2.5
    assert np.all(np.isfinite(where))
    assert max(_times(case)) < float(m.group(1))


def test_normal_discharge_does_not_trip(case_dir):
    case = hopper_wedge(case_dir, end_time=0.3, mu=3.0)
    proc = case.run("granularSegregationFoam", timeout=120)
    log = proc.stdout + proc.stderr
    assert "Burst check: patches 1(top)" in log
    assert "Burst at" not in log and "Runaway" not in log


def test_slipping_walls_do_not_raise_the_reference_speed(case_dir):
    # The shortHopper6040 tutorial at 5 mm (Coulomb walls) at a fixed step
    # of 0.05 s, about eight times the Courant number's: the flow runs away
    # along the walls.  Their slip velocity is the flow's, so the reference
    # is the free fall alone (sqrt(2 g H) over the 0.079 m cylinder and the
    # cone: 1.7 m/s); counting the slipping walls made it 6759 m/s.  The
    # solids it throws out of the top and the species' sub-cycles do not
    # stop it first (maxLostFraction 1, maxSubCycles 1e6)
    from builders import prepared_coarse_hopper
    from gsf.case import dictedit
    case = prepared_coarse_hopper(case_dir)
    cd = case.root / "system" / "controlDict"
    text = cd.read_text()
    for key, value in (("adjustTimeStep", "no"), ("deltaT", "0.05"), ("endTime", "0.5"),
                       ("writeInterval", "0.1")):
        text = dictedit.set_entry(text, key, value)
    cd.write_text(text.replace("\nfunctions", "\nburstCheck { maxLostFraction 1; }\n\nfunctions", 1))
    fvs = case.root / "system" / "fvSolution"
    fvs.write_text(dictedit.set_entry(fvs.read_text(), 'solvers/"f\\..*"/maxSubCycles', "1000000"))
    proc = case.run("granularSegregationFoam", check=False, timeout=120)
    log = proc.stdout + proc.stderr
    m = RUNAWAY.search(log)
    assert proc.returncode != 0 and m, log[-3000:]
    assert 1.0 < float(m.group(5)) < 2.5, m.group(0)
    assert float(m.group(4)) > 100
    assert max(_times(case)) < float(m.group(1))
