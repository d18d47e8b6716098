"""The solved bulk flow of a drum case (tutorials/rotatingDrum -muI): is
it a rolling regime?  At every written time (the fields f.<species>, U and
p), from the cell volumes:

- the surface angle (a line through the heights where f crosses half
  its largest value in 13 columns of cells, |x| <= 3 cm, as gsf
  drumreport and the drum tests measure it),
- the flowing layer at the centre: the velocity along the surface at
  depths below it (bed cells within 4 mm of the normal through the axis), the
  layer depth (the shallowest depth where that velocity turns from
  downhill to uphill, interpolated) and the surface speed,
- the deep bed (more than 2 cm below the surface, inside 0.9 R): the
  volume-weighted RMS of |U - omega x r| / (omega r), 0 for rigid rotation,
- the share of the bed's volume (f above 0.8 of its largest value) where
  the pressure p is <= 0 (mu(I) gives no stress there),
- the largest speed in the air (f < 0.01) and in the bed, against the
  wall speed omega R.

Writes postProcessing/drumFlow/drumFlow.csv and prints one line per time
and the means over the times from --from on.

Usage: gsf drumflow CASE [--omega 1] [--radius 0.05] [--from 6.28]
"""
from __future__ import annotations

import argparse
from pathlib import Path

#: depth bins of the centre profile [m]: from above the surface to 4 cm
DEPTHS = (-0.002, 0.0, 0.002, 0.004, 0.006, 0.008, 0.010, 0.012, 0.014,
          0.016, 0.020, 0.025, 0.030, 0.040)

COLUMNS = ("time", "angle", "layerDepth", "surfaceSpeed", "deepRigidRMS",
           "bedShareNonPositiveP", "airSpeedMax", "bedSpeedMax")


def flow_metrics(C, V, f, U, p, omega: float, radius: float) -> dict:
    """The rolling-regime measures of one written time (see the module's
    docstring); C (N, 2+) cell centres about the axis, V volumes, f the
    solids fraction, U (N, 2+) velocity, p pressure.  Counter-clockwise
    rotation for omega > 0."""
    import numpy as np

    from gsf.post.drumreport import surface_line

    x, y = C[:, 0], C[:, 1]
    r = np.hypot(x, y)
    fmax = f.max()
    # the surface as gsf drumreport and the drum tests find it
    slope, y0 = surface_line(C, f, radius)
    ang = np.arctan(slope)
    tang = np.array([np.cos(ang), np.sin(ang)])
    nrm = np.array([-np.sin(ang), np.cos(ang)])
    X = np.stack([x, y - y0], 1)
    along = X @ tang
    depth = -(X @ nrm)
    ut = U[:, :2] @ tang
    rigid = omega * np.stack([-y, x], 1)

    centre = np.abs(along) < 0.004
    prof = []
    for lo, hi in zip(DEPTHS[:-1], DEPTHS[1:]):
        # below the surface only the bed's cells (not the air of a cell
        # whose centre lies under the fitted line)
        m = centre & (depth >= lo) & (depth < hi) & ((f > 0.5 * fmax) | (hi <= 0))
        prof.append((0.5 * (lo + hi), float(np.average(ut[m], weights=V[m]))
                     if m.any() else float("nan")))
    below = [(d, u) for d, u in prof if d > 0 and np.isfinite(u)]
    layer = float("nan")
    # downhill is negative along the surface for counter-clockwise rotation
    sign = 1.0 if omega > 0 else -1.0
    for (d0, u0), (d1, u1) in zip(below[:-1], below[1:]):
        if sign * u0 < 0 <= sign * u1:
            layer = d0 + (d1 - d0) * (-u0) / (u1 - u0)
            break
    if below and sign * below[0][1] >= 0:
        layer = 0.0
    surface_speed = -sign * below[0][1] if below else float("nan")

    bed = f > 0.8 * fmax
    deep = bed & (depth > 0.02) & (r < 0.9 * radius)
    dev = np.linalg.norm(U[deep, :2] - rigid[deep], axis=1) / (abs(omega) * r[deep])
    rms = float(np.sqrt(np.average(dev ** 2, weights=V[deep]))) if deep.any() else float("nan")
    share = float(V[bed & (p <= 0)].sum() / V[bed].sum())
    speed = np.linalg.norm(U[:, :2], axis=1)
    air = f < 0.01
    return dict(angle=float(np.degrees(ang)), layerDepth=layer,
                surfaceSpeed=float(surface_speed), deepRigidRMS=rms,
                bedShareNonPositiveP=share,
                airSpeedMax=float(speed[air].max()) if air.any() else 0.0,
                bedSpeedMax=float(speed[bed].max()), profile=prof)


def report(case_dir: Path, omega: float, radius: float, start: float) -> list[dict]:
    """Measure every written time of the case; write drumFlow.csv."""
    import csv

    from gsf.case.foamcase import Case

    case = Case(case_dir)
    C = case.cell_centres()
    V = case.cell_volumes()
    species = sorted(p.name[2:] for p in (case.root / "0").glob("f.*"))
    rows = []
    for t in case.times():
        if float(t) <= 0 or not (case.root / t / "p").exists():
            continue
        f = sum(case.read_field(f"f.{s}", t) for s in species)
        m = flow_metrics(C, V, f, case.read_field("U", t), case.read_field("p", t),
                         omega, radius)
        m["time"] = float(t)
        rows.append(m)
        print(f"t = {t}: angle {m['angle']:.1f} deg, layer {1e3 * m['layerDepth']:.1f} mm, "
              f"surface speed {m['surfaceSpeed']:.3f} m/s, deep bed off rigid "
              f"{m['deepRigidRMS']:.3f}, bed at p <= 0 {m['bedShareNonPositiveP']:.3f}, "
              f"max speed air {m['airSpeedMax']:.2f} bed {m['bedSpeedMax']:.2f} m/s "
              f"(wall {abs(omega) * radius:.3f})")
    out = case.root / "postProcessing" / "drumFlow"
    out.mkdir(parents=True, exist_ok=True)
    with open(out / "drumFlow.csv", "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(COLUMNS)
        for m in rows:
            w.writerow([f"{m[k]:.6g}" for k in COLUMNS])
    late = [m for m in rows if m["time"] >= start]
    if late:
        import numpy as np
        a = np.array([m["angle"] for m in late])
        print(f"over t >= {start:g} ({len(late)} times): angle {a.mean():.1f} +- {a.std():.1f} "
              f"deg ({a.min():.1f}-{a.max():.1f}), layer "
              f"{1e3 * np.nanmean([m['layerDepth'] for m in late]):.1f} mm, deep bed off rigid "
              f"{np.mean([m['deepRigidRMS'] for m in late]):.3f}, bed at p <= 0 "
              f"{np.mean([m['bedShareNonPositiveP'] for m in late]):.3f}, max air speed "
              f"{max(m['airSpeedMax'] for m in late):.2f} m/s")
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(prog="gsf drumflow", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case", type=Path)
    ap.add_argument("--omega", type=float, default=1.0, help="drum speed [rad/s]")
    ap.add_argument("--radius", type=float, default=0.05, help="drum radius [m]")
    ap.add_argument("--from", dest="start", type=float, default=6.28,
                    help="the means over the written times from this on [s]")
    a = ap.parse_args()
    report(a.case, a.omega, a.radius, a.start)


if __name__ == "__main__":
    main()
