"""The input fuzzing suite (issue 17): mutations of every keyword of
constant/granularProperties, of the solver's controlDict and fvSolution
entries, of the fields, the mesh and the latest time, each with the class
of answer it must get:

- ``error``: a clear fatal error before anything is written: exit status
  non-zero (not a signal), FATAL in the output, the file and the keyword
  (or the field) named in the message; no new time folder;
- ``warning``: the run finishes (exit 0) and a warning names the keyword;
- ``valid``: the run finishes and writes its end time without a warning
  about its input.

For every mutation, whatever its class: no signal (SIGFPE, SIGSEGV, ...),
no hang (each run has a timeout), and no file written before the run is
changed.

The base case is the shortHopper6040 tutorial at 5 mm (every mechanism,
strictKeywords yes, the granularDischarge function object), run to its
first written time 0.001 s; each mutated run restarts from there to
0.002 s (about 10 steps).  tests/test_fuzz.py runs a fast subset in
./Alltest; tests/Allfuzz runs all of them and writes the table.
"""
from __future__ import annotations

import hashlib
import re
import shutil
import subprocess
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

from gsf.case import dictedit as D
from gsf.case.foamcase import PROJECT, foam_env

GP = "constant/granularProperties"
CD = "system/controlDict"
FS = "system/fvSolution"
T0 = "0.001"          # the written time every mutated run restarts from
END = "0.002"


@dataclass
class Mutation:
    """One change of the base case and the answer it must get."""
    id: str
    file: str                 # relative path of the file changed
    change: Callable[[Path], None]
    expect: str               # error, warning, valid
    names: tuple[str, ...]    # what the message must name (besides the file)
    fast: bool = False        # part of the subset in ./Alltest
    runtime: bool = False     # an error found while running: the times
                              # written before it are valid restart points


# -- changes -----------------------------------------------------------------

def _edit(rel: str, fn: Callable[[str], str]) -> Callable[[Path], None]:
    def change(case: Path) -> None:
        p = case / rel
        p.write_text(fn(p.read_text()))
    return change


def set_(rel: str, entry: str, value: str) -> Callable[[Path], None]:
    return _edit(rel, lambda t: D.set_entry(t, entry, value))


def remove(rel: str, entry: str) -> Callable[[Path], None]:
    return _edit(rel, lambda t: D.remove_entry(t, entry))


def rename(rel: str, entry: str, new: str) -> Callable[[Path], None]:
    """A typo: the keyword renamed, its value kept."""
    def fn(t: str) -> str:
        value = D.get(t, entry)
        t = D.remove_entry(t, entry)
        parent = entry.rpartition("/")[0]
        return D.set_entry(t, f"{parent}/{new}" if parent else new, value)
    return _edit(rel, fn)


def scale(rel: str, entry: str, factor: float) -> Callable[[Path], None]:
    return _edit(rel, lambda t: D.set_entry(t, entry, f"{float(D.get(t, entry)) * factor:.12g}"))


def replace(rel: str, old: str, new: str) -> Callable[[Path], None]:
    def fn(t: str) -> str:
        assert old in t, (rel, old)
        return t.replace(old, new, 1)
    return _edit(rel, fn)


def delete(rel: str) -> Callable[[Path], None]:
    def change(case: Path) -> None:
        (case / rel).unlink()
    return change


def truncate(rel: str) -> Callable[[Path], None]:
    def change(case: Path) -> None:
        (case / rel).write_text("")
    return change


def cells(rel: str, value: str, every: int = 5) -> Callable[[Path], None]:
    """Set every n-th value of a field's nonuniform internal list."""
    def fn(t: str) -> str:
        m = re.search(r"internalField\s+nonuniform List<scalar>\s*\n(\d+)\s*\n\(\n", t)
        assert m, rel
        n = int(m.group(1))
        body = t[m.end():].split("\n", n)
        vals = body[:n]
        for i in range(0, n, every):
            vals[i] = value
        return t[:m.end()] + "\n".join(vals) + "\n" + body[n]
    return _edit(rel, fn)


# -- the table ---------------------------------------------------------------

def mutations() -> list[Mutation]:
    m: list[Mutation] = []

    def add(id_, file, change, expect, *names, fast=False, runtime=False):
        m.append(Mutation(id_, file, change, expect, names, fast, runtime))

    def bad_scalar(file, entry, values, fast_first=True, names=None):
        key = entry.split("/")[-1]
        for k, v in enumerate(values):
            add(f"{entry}={v}", file, set_(file, entry, v), "error",
                *(names or (key,)), fast=fast_first and k == 0)

    # granularProperties: species and their properties
    for s in ("fines", "coarse"):
        bad_scalar(GP, f"{s}/d", ["0", "-1e-3", "1e300", "abc"], s == "fines")
        bad_scalar(GP, f"{s}/rho", ["0", "-2100", "1e300", "1"], s == "coarse")
        add(f"{s}/d missing", GP, remove(GP, f"{s}/d"), "error", "d")
    add("fines/d x1.5", GP, scale(GP, "fines/d", 1.5), "valid", fast=True)
    # a density changed between restarts changes the inventory: the
    # discharge record no longer holds
    add("fines/rho x1.2 at a restart", GP, scale(GP, "fines/rho", 1.2), "error",
        "restartTolerance")
    bad_scalar(GP, "air/rho", ["0", "-1", "1e300", "2100"], names=("rho",))
    add("air/rho above the grains", GP, set_(GP, "air/rho", "3000"), "error",
        "rho", "air", fast=True)
    bad_scalar(GP, "air/mu", ["0", "-1", "1e300"])
    bad_scalar(GP, "fMax", ["0", "1.2", "-0.5", "0.44"], names=("fMax",))
    add("fMax 0.65", GP, set_(GP, "fMax", "0.65"), "valid")
    # allowed since issue 12 (grains without a packing fraction: the
    # dimensionless sandglass); the full suite still expected an error
    add("fMax 1", GP, set_(GP, "fMax", "1"), "valid")
    add("fMax missing", GP, remove(GP, "fMax"), "error", "fMax")
    bad_scalar(GP, "solidsThreshold", ["0", "0.6", "1e300", "-1"])
    add("solidsThreshold above the bed's f", GP, set_(GP, "solidsThreshold", "0.5"),
        "warning", "solidsThreshold", fast=True)
    add("viscousStress full", GP, set_(GP, "viscousStress", "full"), "valid")
    add("viscousStress abc", GP, set_(GP, "viscousStress", "abc"), "error",
        "viscousStress")
    add("faceViscosity harmonic", GP, set_(GP, "faceViscosity", "harmonic"), "valid")
    add("faceViscosity abc", GP, set_(GP, "faceViscosity", "abc"), "error",
        "faceViscosity", fast=True)
    add("species (coarse), f.fines present", GP, set_(GP, "species", "(coarse)"),
        "error", "f.fines", fast=True)
    add("species with air", GP, set_(GP, "species", "(fines coarse air)"),
        "error", "air")
    add("species (fines coarse gravel)", GP,
        set_(GP, "species", "(fines coarse gravel)"), "error", "gravel")
    # typos and strictKeywords
    add("typo solidThreshold", GP, rename(GP, "solidsThreshold", "solidThreshold"),
        "error", "solidThreshold", fast=True)
    add("typo fMaxx", GP, rename(GP, "fMax", "fMaxx"), "error", "fMax")
    add("typo solidThreshold, strictKeywords no", GP,
        lambda c: (rename(GP, "solidsThreshold", "solidThreshold")(c),
                   set_(GP, "strictKeywords", "no")(c)),
        "warning", "solidThreshold", fast=True)
    add("coefficient of an undeclared species", GP,
        set_(GP, "segregationFlux/diffusionCoeffs/D/gravel", "1e-7"),
        "error", "gravel", fast=True)
    add("typo in muICoeffs", GP,
        lambda c: (set_(GP, "granularViscosity/model", "muI")(c),
                   set_(GP, "granularViscosity/muICoeffs", "{ mus 0.38; muMaxx 100; }")(c)),
        "error", "muMaxx")
    # models and coefficients
    bad_scalar(GP, "granularViscosity/constantCoeffs/mu", ["0", "-1", "1e300", "abc"],
               names=("mu",))
    add("constant mu x2", GP, scale(GP, "granularViscosity/constantCoeffs/mu", 2), "valid")
    add("granularViscosity model abc", GP, set_(GP, "granularViscosity/model", "abc"),
        "error", "abc", "constant", fast=True)
    add("granularViscosity model muI", GP,
        lambda c: (set_(GP, "granularViscosity/model", "muI")(c),
                   set_(GP, "granularViscosity/muICoeffs", "{ }")(c)),
        "valid", fast=True)
    add("granularViscosity model muI, no muICoeffs", GP,
        set_(GP, "granularViscosity/model", "muI"), "error", "muICoeffs")
    add("segregationFlux model abc", GP, set_(GP, "segregationFlux/model", "abc"),
        "error", "abc", "composite")
    add("mechanisms (diffusion diffusion)", GP,
        set_(GP, "segregationFlux/compositeCoeffs/mechanisms", "(diffusion diffusion)"),
        "error", "mechanisms")
    for key, vals in (("D", ["-1e-7", "1e300", "1", "abc"]),
                      ("eta", ["-1e-7", "1e300", "1"]),
                      ("K", ["-1e-10", "1e300"])):
        sub = {"D": "diffusionCoeffs", "eta": "shearInducedCoeffs",
               "K": "percolationCoeffs"}[key]
        for v in vals:
            add(f"{key}/fines={v}", GP, set_(GP, f"segregationFlux/{sub}/{key}/fines", v),
                "error", "fines", sub, fast=(v == vals[0]))
        add(f"{key}/fines missing", GP, remove(GP, f"segregationFlux/{sub}/{key}/fines"),
            "error", "fines")
    add("D x2", GP, scale(GP, "segregationFlux/diffusionCoeffs/D/fines", 2), "valid")
    add("eta x2", GP, scale(GP, "segregationFlux/shearInducedCoeffs/eta/fines", 2), "valid")
    add("K x2", GP, scale(GP, "segregationFlux/percolationCoeffs/K/fines", 2), "valid")
    bad_scalar(GP, "segregationFlux/shearInducedCoeffs/U0", ["0", "-1", "1e300"],
               names=("U0",))
    add("K of the coarse species", GP,
        set_(GP, "segregationFlux/percolationCoeffs/K/coarse", "1e-10"), "error", "coarse")
    add("percolation coarse abc", GP,
        set_(GP, "segregationFlux/percolationCoeffs/coarse", "abc"), "error", "coarse")
    add("bulkFlow model abc", GP, set_(GP, "bulkFlow", "{ model abc; }"), "error", "abc")
    add("bulkFlow model frozen", GP, set_(GP, "bulkFlow", "{ model frozen; }"), "valid")

    # controlDict
    bad_scalar(CD, "deltaT", ["0", "-1e-4", "1e300"], names=("deltaT",))
    # as the issue found it: a fixed step far above the adjusted one, the
    # sub-cycles grow 9 -> 240 in a few steps (it was a SIGFPE).  With the
    # tutorial's three PISO correctors the species' sub-cycle limit
    # (maxSubCycles) stopped it first; with five (issue 16 point 5) the
    # flow's runaway check (burstCheck) does, at t = 0.301 s: either message
    # names the step, deltaT, that the user set
    add("deltaT fixed at 0.05", CD,
        lambda c: (set_(CD, "adjustTimeStep", "no")(c), set_(CD, "deltaT", "0.05")(c),
                   set_(CD, "endTime", "0.5")(c), set_(CD, "writeInterval", "0.1")(c)),
        "error", "deltaT", fast=True, runtime=True)
    add("deltaT fixed at 5e-3", CD,
        lambda c: (set_(CD, "adjustTimeStep", "no")(c), set_(CD, "deltaT", "5e-3")(c),
                   set_(CD, "writeInterval", "5e-3")(c), set_(CD, "endTime", "0.011")(c)),
        "valid")
    bad_scalar(CD, "endTime", ["-1", "0"], names=("endTime",))
    add("endTime at the start time", CD, set_(CD, "endTime", T0), "warning", "endTime")
    bad_scalar(CD, "writeInterval", ["0", "-1"])
    bad_scalar(CD, "writePrecision", ["0", "3"], names=("writePrecision",))
    add("writePrecision 17", CD, set_(CD, "writePrecision", "17"), "valid")
    bad_scalar(CD, "maxCo", ["0", "-1", "1e300"], names=("maxCo",))
    add("maxCo 0.3", CD, set_(CD, "maxCo", "0.3"), "valid")
    bad_scalar(CD, "maxSpeciesCo", ["0", "1e300"])
    bad_scalar(CD, "maxDeltaT", ["0", "-1"])
    add("minDeltaT 0", CD, set_(CD, "minDeltaT", "0"), "error", "minDeltaT")
    add("boundsTolerance 0", CD, set_(CD, "boundsTolerance", "0"), "error", "boundsTolerance")
    add("packingTolerance -1", CD, set_(CD, "packingTolerance", "-1"), "error",
        "packingTolerance")
    add("purgeWrite -1", CD, set_(CD, "purgeWrite", "-1"), "error", "purgeWrite")
    add("purgeWrite 2", CD, set_(CD, "purgeWrite", "2"), "valid")
    add("startFrom abc", CD, set_(CD, "startFrom", "abc"), "error", "abc")
    add("writeControl abc", CD, set_(CD, "writeControl", "abc"), "error", "abc")
    add("retainFreedMemory no", CD, set_(CD, "retainFreedMemory", "no"), "valid")
    add("function object type abc", CD, set_(CD, "functions/discharge/type", "abc"),
        "error", "abc", "granularDischarge", fast=True)
    add("function object library missing", CD,
        set_(CD, "functions/discharge/libs", '("libNoSuchLibrary.so")'),
        "error", "libNoSuchLibrary", fast=True)
    add("discharge patch abc", CD, set_(CD, "functions/discharge/patches", "(abc)"),
        "error", "abc", "discharge")
    for v in ("-1", "2", "0"):
        add(f"stopAtFraction {v}", CD, set_(CD, "functions/discharge/stopAtFraction", v),
            "error", "stopAtFraction", fast=(v == "-1"))
    add("stopAtFraction 0.5", CD, set_(CD, "functions/discharge/stopAtFraction", "0.5"),
        "valid")
    add("radii decreasing", CD, set_(CD, "functions/discharge/radii", "(0.01 0.005)"),
        "error", "radii")
    add("progressInterval -1", CD, set_(CD, "functions/discharge/progressInterval", "-1"),
        "error", "progressInterval")

    # fvSolution
    F = 'solvers/"f\\..*"'
    for key, vals in (("nLimiterIter", ["-1"]), ("nDriftLimiterIter", ["-1"]),
                      ("cAlpha", ["-1", "1e300"]), ("fCompression", ["0", "2"]),
                      ("maxSubCycleCo", ["0", "-1"]), ("maxSubCycles", ["0"]),
                      ("tolerance", ["0", "-1"]), ("nSpeciesCorr", ["0"]),
                      ("nDriftCorr", ["-1"]), ("crankNicolson", ["-1", "2"]),
                      ("timeScheme", ["RK4"]), ("nStages", ["3"])):
        for v in vals:
            add(f"f solver {key} {v}", FS, set_(FS, f"{F}/{key}", v), "error", key,
                fast=(key in ("cAlpha", "fCompression") and v == vals[0]))
    add("cAlpha 0", FS, set_(FS, f"{F}/cAlpha", "0"), "valid")
    # the semi-implicit transport
    add("f solver MULESCorr maybe", FS, set_(FS, f"{F}/MULESCorr", "maybe"), "error",
        "MULESCorr")
    add("f solver MULESCorr yes", FS, set_(FS, f"{F}/MULESCorr", "yes"), "valid", fast=True)
    # the explicit transport's SSPRK(s,2)
    add("f solver timeScheme SSPRK2", FS, set_(FS, f"{F}/timeScheme", "SSPRK2"), "valid")
    add("f solver SSPRK2 nStages 1", FS,
        set_(FS, f"{F}/timeScheme", "SSPRK2; nStages 1"), "error", "nStages")
    add("f solver SSPRK2 with MULESCorr", FS,
        set_(FS, f"{F}/timeScheme", "SSPRK2; MULESCorr yes"), "error", "timeScheme")
    for sub, key in (("solver PCG;", "solver"), ("relTol 0.1;", "relTol"),
                     ("tolerance 1e-3;", "tolerance")):
        add(f"f solver semiImplicitSolver {sub}", FS,
            set_(FS, f"{F}/MULESCorr", "yes; semiImplicitSolver { %s }" % sub[:-1]),
            "error", key, "semiImplicitSolver", fast=(key == "solver"))
    for key, vals in (("tolerance", ["0", "-1"]), ("relTol", ["-1", "1"])):
        for v in vals:
            add(f"U {key} {v}", FS, set_(FS, f'solvers/"U.*"/{key}', v), "error", key,
                fast=(v == "0"))
            add(f"p_rgh {key} {v}", FS, set_(FS, f"solvers/p_rgh/{key}", v), "error", key)
    for key, vals in (("nOuterCorrectors", ["-1", "0"]), ("nCorrectors", ["0", "-1"]),
                      ("nNonOrthogonalCorrectors", ["-1"])):
        for v in vals:
            add(f"PIMPLE {key} {v}", FS, set_(FS, f"PIMPLE/{key}", v), "error", key,
                fast=(v == "-1" and key == "nOuterCorrectors"))
    add("nOuterCorrectors 2", FS, set_(FS, "PIMPLE/nOuterCorrectors", "2"), "valid")

    # fields of the latest time
    f = f"{T0}/f.fines"
    add("f.fines negative in cells", f, cells(f, "-0.1"), "error", "f.fines", fast=True)
    add("f.fines above fMax in cells", f, cells(f, "0.7"), "error", "fMax")
    add("f.fines dimensions", f, set_(f, "dimensions", "[0 1 0 0 0 0 0]"), "error",
        "dimensions", "f.fines", fast=True)
    add("U dimensions", f"{T0}/U", set_(f"{T0}/U", "dimensions", "[0 2 -1 0 0 0 0]"),
        "error", "dimensions", "U")
    add("p_rgh dimensions", f"{T0}/p_rgh",
        set_(f"{T0}/p_rgh", "dimensions", "[0 0 0 0 0 0 0]"), "error", "dimensions", "p_rgh")
    add("f.fines empty file", f, truncate(f), "error", "f.fines", fast=True)
    add("f.fines missing", f, delete(f), "error", "f.fines")
    add("orifice inletValue 0.9", f, set_(f, "boundaryField/orifice/inletValue", "uniform 0.9"),
        "error", "orifice", fast=True)
    add("inflow sum 0.8 (> fMax)", f,
        lambda c: (set_(f, "boundaryField/top/inletValue", "uniform 0.4")(c),
                   set_(f"{T0}/f.coarse", "boundaryField/top/inletValue", "uniform 0.4")(c)),
        "error", "top")
    add("f.gravel in the latest time", f"{T0}/f.gravel",
        lambda c: shutil.copy(c / f, c / T0 / "f.gravel"), "error", "f.gravel")
    add("f.fines zeroed in cells (corrupt restart)", f, cells(f, "0", 7), "error",
        "restartTolerance", fast=True)
    add("phi missing (recomputed)", f"{T0}/phi", delete(f"{T0}/phi"), "valid")
    add("latest time left incomplete", f"{T0}/uniform/writeInProgress",
        lambda c: (c / T0 / "uniform" / "writeInProgress").write_text("// cut\n"),
        "warning", "incomplete", fast=True)
    # the mesh
    for mf in ("owner", "neighbour", "boundary", "faces"):
        add(f"{mf} file missing", f"constant/polyMesh/{mf}",
            delete(f"constant/polyMesh/{mf}"), "error", mf, fast=(mf == "owner"))
    add("points file truncated", "constant/polyMesh/points",
        truncate("constant/polyMesh/points"), "error", "points")
    return m


# -- running -----------------------------------------------------------------

def prepare(root: Path) -> Path:
    """The base case run to T0 (once per session)."""
    case = root / "base"
    if case.exists():
        shutil.rmtree(case)
    shutil.copytree(PROJECT / "tutorials" / "shortHopper6040", case,
                    ignore=shutil.ignore_patterns("0", "[1-9]*", "processor*",
                                                  "postProcessing", "log.*",
                                                  "polyMesh"))
    env = foam_env()
    subprocess.run(["bash", "-c", "./Allclean > /dev/null; ./Allrun -coarse -prepare"],
                   cwd=case, env=env, check=True, capture_output=True, timeout=600)
    cd = case / CD
    t = cd.read_text()
    for key, value in (("endTime", T0), ("writeInterval", T0)):
        t = D.set_entry(t, key, value)
    cd.write_text(t)
    subprocess.run(["granularSegregationFoam"], cwd=case, env=dict(env, PWD=str(case)),
                   check=True, capture_output=True, timeout=600)
    assert (case / T0).is_dir()
    cd.write_text(D.set_entry(cd.read_text(), "endTime", END))
    return case


def _snapshot(root: Path) -> dict[str, str]:
    return {str(p.relative_to(root)): hashlib.sha1(p.read_bytes()).hexdigest()
            for p in root.rglob("*") if p.is_file() and not p.name.startswith("log.")}


@dataclass
class Outcome:
    cls: str
    returncode: int
    message: str


def run(base: Path, work: Path, mut: Mutation, timeout: float = 120) -> Outcome:
    """Apply a mutation to a copy of the base case, run it, check the
    universal properties and classify the answer."""
    case = work / re.sub(r"[^A-Za-z0-9_.=-]+", "_", mut.id)
    if case.exists():
        shutil.rmtree(case)
    shutil.copytree(base, case)
    mut.change(case)
    before = _snapshot(case)
    try:
        proc = subprocess.run(["granularSegregationFoam"], cwd=case,
                              env=dict(foam_env(), PWD=str(case)),
                              capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        raise AssertionError(f"{mut.id}: no answer within {timeout} s (a hang)")
    out = proc.stdout + proc.stderr
    (case / "log.fuzz").write_text(out)
    assert proc.returncode >= 0 and proc.returncode < 128, \
        f"{mut.id}: ended by a signal (exit {proc.returncode}):\n{out[-1500:]}"
    after = _snapshot(case)
    changed = [k for k, v in before.items() if k in after and after[k] != v]
    lost = [k for k in before if k not in after and not k.startswith(T0)]
    assert not changed and not lost, f"{mut.id}: files changed {changed} or lost {lost}"
    if proc.returncode != 0:
        assert "FATAL" in out, f"{mut.id}: exit {proc.returncode} without FATAL:\n{out[-1500:]}"
        new_times = [p.name for p in case.iterdir() if p.is_dir() and _is_time(p.name)
                     and p.name not in ("0", T0)]
        assert mut.runtime or not new_times, f"{mut.id}: wrote {new_times} before failing"
        assert mut.runtime or "\nTime = " not in out.split("Starting time loop")[-1], \
            f"{mut.id}: failed after a time step, not before the first"
        return Outcome("error", proc.returncode, out[out.index("FATAL"):])
    warnings = [w for w in out.split("--> FOAM Warning")[1:]]
    if warnings:
        return Outcome("warning", 0, "\n".join(warnings))
    end = D.get((case / CD).read_text(), "endTime")
    assert (case / end).is_dir(), f"{mut.id}: exit 0 without reaching {end}"
    return Outcome("valid", 0, "")


def first_line(message: str) -> str:
    """The sentence that says what is wrong."""
    for line in message.splitlines():
        s = line.strip()
        if s and not s.startswith(("FATAL", "-->", "From function", "in file")) \
                and not s.startswith("[") and len(s) > 12:
            return s[:220]
    return ""


def _is_time(name: str) -> bool:
    try:
        float(name)
        return True
    except ValueError:
        return False


def check(mut: Mutation, outcome: Outcome) -> None:
    """The answer is the expected class and names what it must."""
    assert outcome.cls == mut.expect, \
        f"{mut.id}: expected {mut.expect}, got {outcome.cls}:\n{outcome.message[:1500]}"
    if outcome.cls == "error":
        msg = outcome.message
        assert Path(mut.file).name in msg or Path(mut.file).parent.name in msg, \
            f"{mut.id}: the message does not name {mut.file}:\n{msg[:1500]}"
    for name in mut.names:
        assert name in outcome.message, \
            f"{mut.id}: the message does not name '{name}':\n{outcome.message[:1500]}"
