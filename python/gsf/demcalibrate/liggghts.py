"""Writing and running LIGGGHTS-PUBLIC inputs: seeds, materials, the run
with its progress and an estimate of the time left."""
from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

from gsf.demcalibrate.material import Material

PROJECT = Path(__file__).resolve().parents[3]



def primes(seed: int, n: int) -> list[int]:
    """``n`` primes above 10000 (LIGGGHTS' seeds) fixed by ``seed``."""
    out, k = [], 10007 + 7919 * (seed % 1000)
    while len(out) < n:
        k += 1
        if k > 1 and all(k % q for q in range(2, int(k ** 0.5) + 1)):
            out.append(k)
            k += 97
    return out


def ensure() -> str:
    """The liggghts executable; installed with the bootstrap if missing."""
    exe = shutil.which("liggghts")
    if exe and shutil.which("mpirun"):
        return exe
    boot = PROJECT / "etc" / "bootstrap"
    subprocess.run(["bash", str(boot), "--dem"], check=True)
    exe = shutil.which("liggghts")
    if not exe or not shutil.which("mpirun"):
        raise RuntimeError("liggghts or mpirun not found after the bootstrap "
                           "(etc/bootstrap --dem)")
    return exe


def material_block(m: Material, n_species: int) -> str:
    """LIGGGHTS material properties of a cell with ``n_species`` species:
    types 1..n_species the grains (LIGGGHTS wants the types of a granular
    run to start at 1), type n_species + 1 the wall."""
    n = 1 + n_species
    c, w = m.contact, m.wall
    e = [c.youngs_modulus] * n_species + [w.youngs_modulus]
    nu = [c.poissons_ratio] * n_species + [w.poissons_ratio]
    w_roll = c.rolling_friction if w.rolling_friction is None else w.rolling_friction
    wall = n - 1

    def pair(ww, pw, pp):
        rows = []
        for i in range(n):
            for j in range(n):
                rows.append(ww if i == j == wall else (pw if wall in (i, j) else pp))
        return " ".join(f"{x:.10g}" for x in rows)

    lines = [
        f"fix m1 all property/global youngsModulus peratomtype "
        + " ".join(f"{x:.10g}" for x in e),
        f"fix m2 all property/global poissonsRatio peratomtype "
        + " ".join(f"{x:.10g}" for x in nu),
        f"fix m3 all property/global coefficientRestitution peratomtypepair {n} "
        + pair(w.restitution, w.restitution, c.restitution),
        f"fix m4 all property/global coefficientFriction peratomtypepair {n} "
        + pair(w.friction, w.friction, c.friction),
    ]
    pair_style = f"pair_style gran model {c.model} tangential history"
    if c.rolling_model != "off":
        lines.append(f"fix m5 all property/global coefficientRollingFriction "
                     f"peratomtypepair {n} "
                     + pair(w_roll, w_roll, c.rolling_friction))
        if c.rolling_model.startswith("epsd"):
            lines.append(f"fix m6 all property/global coefficientRollingViscousDamping "
                         f"peratomtypepair {n} " + pair(0.0, 0.0, 0.0))
        pair_style += f" rolling_friction {c.rolling_model}"
    lines += [pair_style, "pair_coeff * *"]
    return "\n".join(lines) + "\n"


def wall_model(m: Material) -> str:
    """The model keywords of a fix wall/gran, as the pair style's."""
    c = m.contact
    s = f"model {c.model} tangential history"
    if c.rolling_model != "off":
        s += f" rolling_friction {c.rolling_model}"
    return s


_STEP = re.compile(r"^\s*(\d+)\s+\d+\s")


def run(case: Path, nprocs: int, total_steps: int, label: str,
        quiet: bool = False) -> float:
    """Run ``case/in.liggghts`` on ``nprocs`` ranks; print the progress
    and the time left every 15 s (to stderr); return the wall time (s).
    Raises RuntimeError with the log's last lines if LIGGGHTS fails."""
    exe = ensure()
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1",
               OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMPI_MCA_btl_vader_single_copy_mechanism="none")
    cmd = ["mpirun", "-np", str(nprocs), "--bind-to", "none", exe,
           "-in", "in.liggghts", "-echo", "none", "-log", "log.liggghts",
           "-nocite"]  # -screen none crashes fix insert/pack (NULL screen)
    log = case / "log.liggghts"
    t0 = time.monotonic()
    with open(case / "mpirun.out", "w") as out:
        p = subprocess.Popen(cmd, cwd=case, stdout=out, stderr=subprocess.STDOUT,
                             env=env)
        last = t0
        while p.poll() is None:
            time.sleep(1.0)
            now = time.monotonic()
            if quiet or now - last < 15:
                continue
            last = now
            step = 0
            if log.exists():
                for line in log.read_text(errors="replace").splitlines()[-50:]:
                    mt = _STEP.match(line)
                    if mt:
                        step = int(mt.group(1))
            frac = step / max(total_steps, 1)
            el = now - t0
            left = el * (1 - frac) / frac if frac > 0.02 else float("nan")
            print(f"  {label}: {100 * frac:5.1f} %  {el / 60:5.1f} min, "
                  f"about {left / 60:.1f} min left", file=sys.stderr, flush=True)
    wall = time.monotonic() - t0
    text = log.read_text(errors="replace") if log.exists() else ""
    if p.returncode != 0 or "ERROR" in text:
        tail = "\n".join((text or (case / "mpirun.out").read_text()).splitlines()[-15:])
        raise RuntimeError(f"LIGGGHTS failed in {case} (exit {p.returncode}):\n{tail}")
    return wall
