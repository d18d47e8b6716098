"""Restart and parallel runs of the coarse hopper wedge.

- Restart: a run stopped at a written time and restarted gives the same
  fields and the same discharge table as an uninterrupted run.  The written
  fields (17 digits) re-enter the p_rgh solve, whose intermediate correctors
  stop at relTol 0.01: the first step after the restart differs from the
  continuous one at the 1e-10 level of the initial residual, and the
  limiters (MULES, packing) switch on such differences: by t = 0.6 s the
  fields differ by 1.8e-9 (U) and 6e-8 (f.fines) relative (measured).  An
  exact restart is not claimed; the bound is 1e-6 relative for the fields
  and 1e-7 absolute for the discharge columns, far below any physical
  difference and far above what the limiters' switching produces.
- Parallel: decomposePar + mpirun -np 2 gives the serial discharge curve to
  within 1e-3 absolute (the bound for outlet curves), with every segregation
  mechanism on (drift and limiter across processor faces), and the mass
  balance closes in parallel too.
"""
import re
import shutil

import numpy as np

from builders import ALL_MECHANISMS, hopper_wedge
from gsf.foamcase import Case


def set_entry(case: Case, key: str, value: str) -> None:
    cd = case.root / "system" / "controlDict"
    cd.write_text(re.sub(rf"\n{key}\s+[^;]+;", f"\n{key} {value};", cd.read_text()))


def table(case: Case) -> dict:
    rows = {}
    for t in sorted((case.root / "postProcessing" / "discharge").iterdir(),
                    key=lambda p: float(p.name)):
        d = case.read_table(f"postProcessing/discharge/{t.name}/granularDischarge.dat")
        for k, v in d.items():
            rows.setdefault(k, []).append(v)
    return {k: np.concatenate(v) for k, v in rows.items()}


def test_restart_reproduces_continuous_run(case_dir):
    full = hopper_wedge(case_dir / "full", end_time=0.6, mu=3.0)
    set_entry(full, "writeInterval", "0.3")
    split = Case(case_dir / "split")
    shutil.copytree(full.root, split.root)
    full.run("granularSegregationFoam")
    set_entry(split, "endTime", "0.3")
    split.run("granularSegregationFoam")
    assert split.times()[-1] == "0.3"
    set_entry(split, "endTime", "0.6")
    split.run("granularSegregationFoam", log="log.restart")
    for name in ("U", "f.fines", "f.coarse", "p_rgh"):
        a, b = full.read_field(name, "0.6"), split.read_field(name, "0.6")
        scale = max(np.abs(a).max(), 1e-30)
        assert np.abs(a - b).max() <= 1e-6 * scale, name
    ta, tb = table(full), table(split)
    assert len(ta["time"]) == len(tb["time"])
    for k in ("dischargedFraction", "cum.fines", "balanceError"):
        assert np.allclose(ta[k], tb[k], rtol=0, atol=1e-7), k


def test_parallel_matches_serial(case_dir):
    serial = hopper_wedge(case_dir / "serial", end_time=1.0, mu=3.0,
                          segregation=ALL_MECHANISMS)
    par = Case(case_dir / "parallel")
    shutil.copytree(serial.root, par.root)
    serial.run("granularSegregationFoam")
    # Debian's libscotchDecomp.so is the dummy stub: decompose along z
    par.write("system/decomposeParDict",
              "numberOfSubdomains 2;\nmethod simple;\ncoeffs { n (1 1 2); }\n")
    par.run("decomposePar")
    par.run("mpirun", "-np", "2", "granularSegregationFoam", "-parallel",
            log="log.parallel", mpi=True)
    ts, tp = table(serial), table(par)
    # compare on the serial times (both adjust dt independently)
    for k in ("dischargedFraction", "cum.fines", "inst.fines"):
        yp = np.interp(ts["time"], tp["time"], tp[k])
        err = np.abs(yp - ts[k]).max()
        print(f"{k}: max |parallel - serial| = {err:.2e}")
        assert err < 1e-3, k
    assert np.abs(tp["balanceError"]).max() < 1e-12
