"""Pictures of a case with ParaView, headless: a PNG of each chosen field at
each chosen time (cell colours, a colour bar with the field's name, a
length scale from the axes grid) and, with --animate, an animated GIF of
the times.

Debian's ParaView 5.11 aborts with its offscreen flags here (pvbatch: "bad
X server connection", pvpython: a segfault); under a virtual X server
(xvfb-run -a pvbatch) it works.  So pvbatch runs under xvfb-run when
there is no display.  ParaView and xvfb are installed (etc/bootstrap
--render, apt) the first time this command needs them, and only then.

Usage: gsf render CASE [--field c.fines ...] [--time latest | all | T ...]
       [--out DIR] [--view -y] [--range LO HI] [--size 1200 800] [--animate]
"""
from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import tempfile
import time
from pathlib import Path

from gsf.case.foamcase import PROJECT, Case, foam_env

#: the script pvbatch runs (ParaView's own python): arguments as JSON
PVSCRIPT = r'''
import json, sys
from paraview.simple import (OpenFOAMReader, Show, Hide, GetActiveViewOrCreate,
                             ColorBy, GetColorTransferFunction, SaveScreenshot,
                             UpdatePipeline, Render, GetScalarBar, Threshold,
                             Outline, MergeBlocks)
a = json.loads(open(sys.argv[1]).read())
reader = OpenFOAMReader(FileName=a["foam"])
reader.MeshRegions = ["internalMesh"]
reader.SkipZeroTime = 0
reader.UpdatePipelineInformation()
reader.CellArrays = sorted(set(a["fields"] + ["f"]))
# one dataset (the axes grid of the reader's multiblock output had no bounds)
whole = MergeBlocks(Input=reader)
# the fields of the granular region only (granularFields sets them 0 in air)
bed = Threshold(Input=whole)
bed.Scalars = ["CELLS", "f"]
try:
    bed.LowerThreshold = a["threshold"]
    bed.UpperThreshold = 1.0
except AttributeError:
    bed.ThresholdRange = [a["threshold"], 1.0]
view = GetActiveViewOrCreate("RenderView")
view.ViewSize = a["size"]
view.Background = [1, 1, 1]
view.OrientationAxesVisibility = 0
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass
sign = -1.0 if a["view"].startswith("-") else 1.0
k = "xyz".index(a["view"][-1])
outline = Show(Outline(Input=whole), view)
outline.AmbientColor = outline.DiffuseColor = [0.5, 0.5, 0.5]
displays = {}
for src in (whole, bed):
    d = Show(src, view)
    grid = d.DataAxesGrid
    for axis in ("X", "Y", "Z"):
        setattr(grid, axis + "Title", "" if "XYZ".index(axis) == k else axis.lower() + " [m]")
    for key in ("XTitleColor", "YTitleColor", "ZTitleColor", "XLabelColor",
                "YLabelColor", "ZLabelColor"):
        setattr(grid, key, [0, 0, 0])
    Hide(src, view)
    displays[src] = d
written = []
for t in a["times"]:
    UpdatePipeline(time=t, proxy=reader)
    view.ViewTime = t
    for field in a["fields"]:
        src = bed if field in a["bedFields"] else whole
        src.UpdatePipeline(time=t)
        if src.CellData.GetArray(field) is None:
            print("skipped: no field %s at time %s" % (field, a["names"][a["times"].index(t)]),
                  file=sys.stderr)
            continue
        for other, d in displays.items():
            Hide(other, view)
            d.DataAxesGrid.GridAxesVisibility = 0
        display = displays[src]
        Show(src, view)
        display.DataAxesGrid.GridAxesVisibility = 1
        ColorBy(display, ("CELLS", field))
        lut = GetColorTransferFunction(field)
        if a["range"]:
            lut.RescaleTransferFunction(*a["range"])
        else:
            lo, hi = src.CellData[field].GetRange()
            lut.RescaleTransferFunction(lo, hi if hi > lo else lo + 1e-12)
        display.SetScalarBarVisibility(view, True)
        bar = GetScalarBar(lut, view)
        bar.Title = field
        bar.ComponentTitle = ""
        bar.TitleColor = [0, 0, 0]
        bar.LabelColor = [0, 0, 0]
        bar.TitleFontSize = 18
        bar.LabelFontSize = 16
        # the camera from the domain's bounds: parallel projection along
        # the view axis, the domain filling the picture's height
        b = whole.GetDataInformation().GetBounds()
        centre = [0.5 * (b[2 * i] + b[2 * i + 1]) for i in range(3)]
        extent = [b[2 * i + 1] - b[2 * i] for i in range(3)]
        up = 2 if k != 2 else 1
        across = [i for i in range(3) if i not in (k, up)][0]
        aspect = float(a["size"][0]) / a["size"][1]
        view.CameraParallelProjection = 1
        view.CameraFocalPoint = centre
        pos = list(centre)
        pos[k] += sign * 10 * max(extent)      # the camera on that side
        view.CameraPosition = pos
        view.CameraViewUp = [1.0 if i == up else 0.0 for i in range(3)]
        view.CameraParallelScale = 0.6 * max(extent[up], extent[across] / aspect)
        Render(view)
        out = a["out"] + "/%s_%s.png" % (field, a["names"][a["times"].index(t)])
        SaveScreenshot(out, view, ImageResolution=a["size"])
        written.append(out)
print(json.dumps(written))
'''


def _have(cmd: str) -> bool:
    return shutil.which(cmd) is not None


def ensure_paraview() -> None:
    """pvbatch and xvfb-run, installed with the bootstrap if missing."""
    if _have("pvbatch") and (_have("xvfb-run") or os.environ.get("DISPLAY")):
        return
    boot = PROJECT / "etc" / "bootstrap"
    proc = subprocess.run([str(boot), "--render"], text=True)
    if proc.returncode != 0 or not _have("pvbatch"):
        raise RuntimeError("ParaView (pvbatch) is not available and could not be "
                           "installed (etc/bootstrap --render)")


def times_of(case: Case, which: list[str]) -> list[str]:
    written = case.times()
    if not written:
        raise RuntimeError(f"{case.root} has no time folders")
    if which == ["all"]:
        return written
    which = [written[-1] if t == "latest" else t for t in which]
    missing = [t for t in which if t not in written]
    if missing:
        raise RuntimeError(f"no time {missing[0]} in {case.root} (times: {' '.join(written)})")
    return which


#: fields shown in the granular region only (f above the threshold)
BED_FIELDS = ("segregationIndex", "I")


def render(case_dir: Path, fields: list[str], times: list[str], out: Path,
           view: str = "-y", value_range: tuple[float, float] | None = None,
           size: tuple[int, int] = (1200, 800), threshold: float = 1e-3) -> list[Path]:
    """The PNGs written, one per field and time; c.<species>,
    segregationIndex and I are drawn where f > threshold (the granular
    region), the others in the whole domain, inside the domain's outline."""
    ensure_paraview()
    case = Case(case_dir)
    names = times_of(case, times)
    foam = sorted(case.root.glob("*.foam"))
    foam_file = foam[0] if foam else case.root / f"{case.root.resolve().name}.foam"
    foam_file.touch()
    out.mkdir(parents=True, exist_ok=True)
    args = {"foam": str(foam_file.resolve()), "fields": fields, "out": str(out.resolve()),
            "times": [float(t) for t in names], "names": names, "view": view,
            "range": list(value_range) if value_range else None, "size": list(size),
            "threshold": threshold,
            "bedFields": [f for f in fields if f.startswith("c.") or f in BED_FIELDS]}
    with tempfile.TemporaryDirectory() as tmp:
        script = Path(tmp) / "render.py"
        script.write_text(PVSCRIPT)
        (Path(tmp) / "args.json").write_text(json.dumps(args))
        cmd = ["pvbatch", str(script), str(Path(tmp) / "args.json")]
        if not os.environ.get("DISPLAY"):
            cmd = ["xvfb-run", "-a", "-s", "-screen 0 1920x1080x24"] + cmd
        env = dict(foam_env())
        env.pop("PYTHONPATH", None)          # ParaView's own python
        # a fresh virtual X server now and then fails to open its window
        # (vtkXOpenGLRenderWindow aborts; three attempts in a row did on a
        # machine whose two cores were both busy): try again after a pause
        for attempt in range(3):
            if attempt:
                time.sleep(5.0 * attempt)
            proc = subprocess.run(cmd, capture_output=True, text=True, env=env,
                                  timeout=1800)
            lines = [l for l in proc.stdout.splitlines() if l.startswith("[")]
            if proc.returncode == 0 and lines:
                break
        else:
            raise RuntimeError("pvbatch failed:\n" + (proc.stdout + proc.stderr)[-2000:])
    return [Path(p) for p in json.loads(lines[-1])]


def animate(pngs: list[Path], gif: Path, seconds_per_frame: float = 0.5) -> Path:
    from PIL import Image

    frames = [Image.open(p).convert("P", palette=Image.ADAPTIVE) for p in pngs]
    frames[0].save(gif, save_all=True, append_images=frames[1:],
                   duration=int(1000 * seconds_per_frame), loop=0)
    return gif


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("case", type=Path)
    ap.add_argument("--field", nargs="+", default=["c.fines"],
                    help="cell fields (default c.fines, of granularFields)")
    ap.add_argument("--time", nargs="+", default=["latest"],
                    help="latest (default), all, or time names")
    ap.add_argument("--out", type=Path, default=None,
                    help="output folder (default CASE/postProcessing/render)")
    ap.add_argument("--view", default="-y",
                    help="the side the camera looks from: x, -x, y, -y (default: the x-z "
                         "plane of the wedges and boxes), z, -z (the drum)")
    ap.add_argument("--range", nargs=2, type=float, default=None, metavar=("LO", "HI"))
    ap.add_argument("--size", nargs=2, type=int, default=[1200, 800])
    ap.add_argument("--animate", action="store_true",
                    help="also an animated GIF per field over the times")
    a = ap.parse_args(argv)
    if a.view.lstrip("-") not in ("x", "y", "z"):
        ap.error("--view must be one of x, -x, y, -y, z, -z")
    out = a.out or a.case / "postProcessing" / "render"
    try:
        pngs = render(a.case, a.field, a.time, out, a.view,
                      tuple(a.range) if a.range else None, tuple(a.size))
    except RuntimeError as err:
        print(f"gsf render: error: {err}")
        return 2
    for p in pngs:
        print(f"wrote {p}")
    if a.animate:
        for field in a.field:
            frames = [p for p in pngs if p.name.startswith(field + "_")]
            print(f"wrote {animate(frames, out / f'{field}.gif')}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
