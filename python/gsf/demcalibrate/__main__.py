"""Calibrate the continuum on small LIGGGHTS cells: mu(I), phi(I), the
segregation and diffusion coefficients from periodic inclined chutes, the
wall friction from a sheared layer (``python3 -m gsf.demcalibrate MATERIAL OUT``).

Every cell's LIGGGHTS input is written under OUT/runs/<cell>/ beside its
dumps (git-ignored), run with ``mpirun -np N liggghts``, and post-processed
with numpy; OUT gets calibration.json (every fitted value with its 95 %
interval), granularProperties.calibrated (the fragment the continuum reads),
chute.csv, report.md and its plots.  ``--check`` only reads and checks the
material file and prints the DEM time step; a bad file is an error naming
the file and the keyword before any DEM starts.
"""
from __future__ import annotations

import argparse
import json
import os
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from gsf.demcalibrate import chute, fit, liggghts, output, segregation, wallcell
from gsf.demcalibrate.material import MaterialError, load


def parse(argv=None):
    # "gsf demcalibrate" through the gsf command, else the module's own name
    prog = sys.argv[0] if sys.argv[0].startswith("gsf ") else "python3 -m gsf.demcalibrate"
    ap = argparse.ArgumentParser(prog=prog,
                                 description=__doc__.split("\n\n")[0])
    ap.add_argument("material", help="material file (YAML or OpenFOAM dictionary)")
    ap.add_argument("out", nargs="?", help="output folder (not needed with --check)")
    ap.add_argument("--np", type=int, default=None,
                    help="MPI ranks per cell (default: all cores / --jobs)")
    ap.add_argument("--jobs", type=int, default=1, help="cells run at once (default 1)")
    ap.add_argument("--sets", nargs="+", default=None,
                    help="chute sets: species names and/or 'mixture' "
                         "(default: each species and the mixture)")
    ap.add_argument("--angles", nargs="+", type=float,
                    default=[25, 26, 27, 28, 29, 30],
                    help="inclinations in degrees (default 25-30)")
    ap.add_argument("--depth", type=float, default=16, help="poured depth in d (16)")
    ap.add_argument("--box", type=float, default=10, help="periodic box side in d (10)")
    ap.add_argument("--settle", type=float, default=400,
                    help="time before measuring, in sqrt(d/g) (400: the flows of "
                         "16 d approach their steady speed with a time constant "
                         "of about 100)")
    ap.add_argument("--measure", type=float, default=80,
                    help="measurement window, in sqrt(d/g) (80)")
    ap.add_argument("--frames", type=int, default=40, help="dumps in the window (40)")
    ap.add_argument("--start", choices=["rest", "bagnold"], default="rest",
                    help="chute start: 'rest' (poured under the tilted gravity) or "
                         "'bagnold' (poured under normal gravity for 40 sqrt(d/g), "
                         "then given the Bagnold profile of --prior at tan(theta))")
    ap.add_argument("--prior", nargs=3, type=float, default=[0.38, 0.64, 0.28],
                    metavar=("MUS", "MU2", "I0"),
                    help="mu(I) of the 'bagnold' start (default Jop et al. 2005's glass beads)")
    ap.add_argument("--seed", type=int, default=1, help="seed of every random choice (1)")
    ap.add_argument("--cells", nargs="+", default=["chute", "wall", "segregation"],
                    choices=["chute", "wall", "segregation"],
                    help="cells to run (default all three; segregation needs two species)")
    ap.add_argument("--seg-angles", nargs="+", type=float, default=[27, 28],
                    help="segregation cells: inclinations (default 27 28)")
    ap.add_argument("--seg-time", type=float, default=100,
                    help="segregation cells: time after the tilt, in sqrt(d/g) (100)")
    ap.add_argument("--wall-depth", type=float, default=8,
                    help="wall cell: layer depth in d (8)")
    ap.add_argument("--wall-box", type=float, default=8, help="wall cell: box side in d (8)")
    ap.add_argument("--wall-slide", type=float, default=60,
                    help="wall cell: sliding distance measured, in d (60; 30 before it)")
    ap.add_argument("--continuum", default="mixture",
                    help="the set whose fit goes to the fragment (default mixture)")
    ap.add_argument("--post-only", action="store_true",
                    help="re-analyse the runs in OUT/runs without running LIGGGHTS")
    ap.add_argument("--check", action="store_true",
                    help="check the material file, print the DEM facts, run nothing")
    ap.add_argument("--quiet", action="store_true", help="no progress lines")
    return ap.parse_args(argv)


def main(argv=None) -> int:
    a = parse(argv)
    try:
        m = load(a.material)
    except MaterialError as err:
        print(f"gsf.demcalibrate: ERROR: {err}", file=sys.stderr)
        return 2
    print(f"material '{m.name}': {len(m.species)} species, time step {m.step():.4g} s "
          f"({m.step() / m.rayleigh_time():.0%} of the Rayleigh time "
          f"{m.rayleigh_time():.4g} s; Hertz contact at 1 m/s {m.hertz_time(1.0):.3g} s)")
    if a.check:
        return 0
    if not a.out:
        print("gsf.demcalibrate: ERROR: an output folder is needed", file=sys.stderr)
        return 2
    names = [s.name for s in m.species]
    sets = a.sets or (names + (["mixture"] if len(names) > 1 else []))
    for s in sets:
        if s != "mixture" and s not in names:
            print(f"gsf.demcalibrate: ERROR: --sets: '{s}' is not a species of "
                  f"{a.material} ({', '.join(names)}) nor 'mixture'", file=sys.stderr)
            return 2
    if a.continuum not in sets:
        a.continuum = sets[-1]
    if any(not (0 < x < 60) for x in a.angles):
        print("gsf.demcalibrate: ERROR: --angles must be in (0, 60) degrees", file=sys.stderr)
        return 2
    out = Path(a.out)
    runs = out / "runs"
    runs.mkdir(parents=True, exist_ok=True)
    if not a.post_only:
        liggghts.ensure()
    ncores = os.cpu_count() or 1
    nprocs = a.np or max(1, ncores // max(a.jobs, 1))
    jobs = []
    # the costliest cells first, so that two jobs end together
    order = sorted(sets, key=lambda s: s != "mixture")
    if "chute" in a.cells:
        for s in order:
            members = names if s == "mixture" else [s]
            for th in a.angles:
                spec = chute.ChuteSpec(members, th, depth=a.depth, length=a.box,
                                       width=a.box, settle=a.settle, measure=a.measure,
                                       frames=a.frames, seed=a.seed, start=a.start,
                                       prior=tuple(a.prior))
                jobs.append(("chute", s, spec, runs / f"chute_{s}_{th:g}deg"))
    if "segregation" in a.cells and len(names) == 2:
        for th in a.seg_angles:
            spec = chute.ChuteSpec(names, th, depth=a.depth, length=a.box, width=a.box,
                                   settle=0.0, measure=a.seg_time, frames=50,
                                   seed=a.seed, start="bagnold", prior=tuple(a.prior))
            jobs.insert(0, ("segregation", "mixture", spec,
                            runs / f"segregation_mixture_{th:g}deg"))
    if "wall" in a.cells:
        s = a.continuum
        members = names if s == "mixture" else [s]
        spec = wallcell.WallSpec(members, depth=a.wall_depth, length=a.wall_box,
                                 width=a.wall_box, slide=a.wall_slide, settle=a.wall_slide / 2,
                                 seed=a.seed)
        jobs.insert(0, ("wall", s, spec, runs / f"wall_{s}"))

    def one(job):
        kind, s, spec, case = job
        mod = wallcell if kind == "wall" else chute
        if a.post_only:
            wall = json.loads((case / "wall.json").read_text())["wallTimeS"]
        else:
            facts = mod.write(m, spec, case)
            for f in (case / "dump").glob("frame.*.txt"):
                f.unlink()
            wall = liggghts.run(case, nprocs, facts["steps"], case.name, a.quiet)
            (case / "wall.json").write_text(json.dumps({"wallTimeS": wall}))
        if kind == "segregation":
            r = segregation.analyse_rise(case)
            r.update(set=s, wallTimeS=wall, kind=kind)
            print(f"  {case.name}: Cs {r['Cs']:.4g} [{r['CsInterval'][0]:.3g}, "
                  f"{r['CsInterval'][1]:.3g}], CD {r['CD']:.4g}, {wall:.0f} s", flush=True)
            return r
        r = mod.analyse(case)
        r.update(set=s, wallTimeS=wall, kind=kind)
        if kind == "wall":
            print(f"  {case.name}: mu_w {r['muW']:.4g} [{r['interval'][0]:.3g}, "
                  f"{r['interval'][1]:.3g}], slip ratio {r['slipRatio']:.2f}, {wall:.0f} s",
                  flush=True)
            return r
        if r["state"] == "steady" and len(members_of(s)) == 2:
            r["segregation"] = segregation.analyse(case, r)
        print(f"  {case.name}: I {r['I']:.4g} +- {r['Ierr']:.2g}, phi {r['phi']:.4f}, "
              f"{r['state']} (drift {100 * r['windowDrift']:+.1f} %), {wall:.0f} s",
              flush=True)
        return r

    def members_of(s):
        return names if s == "mixture" else [s]

    t0 = time.monotonic()
    print(f"{len(jobs)} cells, {nprocs} rank(s) each, {a.jobs} at once", flush=True)
    with ThreadPoolExecutor(max_workers=max(a.jobs, 1)) as ex:
        done = list(ex.map(one, jobs))
    rows = [r for r in done if r["kind"] == "chute"]
    walls = [r for r in done if r["kind"] == "wall"]
    cal = {"material": m.name, "materialFile": str(a.material),
           "date": time.strftime("%Y-%m-%d %H:%M"), "ranks": nprocs, "jobs": a.jobs,
           "seed": a.seed, "options": {k: v for k, v in vars(a).items()
                                       if k not in ("material", "out")},
           "timeStepS": {s: m.step(members_of(s)) for s in sets},
           "chute": {}, "continuum": {"set": a.continuum},
           "cellWallTimeS": {r["cell"]: r["wallTimeS"] for r in done},
           "wallTimeS": float(sum(r["wallTimeS"] for r in done)),
           "elapsedS": None if a.post_only else time.monotonic() - t0,
           "postOnly": a.post_only}
    for s in (sets if rows else []):
        ok = [r for r in rows if r["set"] == s and r["state"] == "steady"]
        cal["chute"][s] = {"steadyAngles": [r["angle"] for r in ok],
                           "mu": fit.fit_mu(ok), "phi": fit.fit_phi(ok)}
    if rows and a.continuum in cal["chute"]:
        fm = cal["chute"][a.continuum]["mu"]
        cal["continuum"].update({k: fm.get(k) for k in ("mus", "mu2", "I0")},
                                intervals=fm.get("intervals"))
    segs = [r["segregation"] for r in rows if r.get("segregation")]
    if segs:
        cal["segregationSteadyWindow"] = segregation.pool(segs)
    rises = [r for r in done if r["kind"] == "segregation"]
    if rises:
        cal["segregation"] = segregation.pool_rise(rises)
    if walls:
        w = walls[0]
        cal["wall"] = {k: w[k] for k in ("muW", "muWErr", "interval", "slipRatio",
                                         "sliding", "note", "loadPa", "speed",
                                         "particles", "wallTimeS")}
    output.write_all(out, cal, rows, [r for r in done if r["kind"] == "segregation"])
    if "wall" in cal:
        print(f"wall: mu_w {cal['wall']['muW']:.4g} {cal['wall']['interval']}")
    if "segregationSteadyWindow" in cal:
        g = cal["segregationSteadyWindow"]
        print(f"segregation (steady window): Cs {g['Cs']:.4g} {g['CsInterval']}, "
              f"CD {g['CD']:.4g} {g['CDInterval']}")
    if "segregation" in cal:
        g = cal["segregation"]
        print(f"segregation: Cs {g['Cs']:.4g} {g['CsInterval']}, CD {g['CD']:.4g} "
              f"{g['CDInterval']} ({g['cells']} cells)")
    for s, c in cal["chute"].items():
        f = c["mu"]
        if "mus" in f:
            print(f"{s}: mu_s {f['mus']:.4g}, mu_2 {f['mu2']:.4g}, I_0 {f['I0']:.4g} "
                  f"({f['n']} points; intervals {f.get('intervals')})")
        else:
            print(f"{s}: {f.get('error')}")
    print(f"wrote {out}/calibration.json, granularProperties.calibrated, report.md")
    return 0


if __name__ == "__main__":
    sys.exit(main())
