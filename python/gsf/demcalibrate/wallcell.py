"""The wall-friction cell: a layer of grains sheared over a flat plate of
the wall material.

A periodic box (``length`` x ``width`` grain diameters d): the floor is a
flat wall of the wall material (LIGGGHTS primitive wall, the file's wall
friction, restitution and stiffness), the lid a rigid rough plate of
frozen grains that moves at a constant speed V along x and is free along z
under a normal load P (``fix aveforce``); gravity acts on the grains only.
In steady sliding the x-momentum of the grains is constant, so the shear
force of the lid on the grains equals that of the floor, and the floor's
normal force is the load plus the grains' weight:

    mu_w = F_x(lid) / (P A + m g).

That is the effective wall friction the Coulomb wall condition of the
continuum (``coulombWallFriction``, keyword ``muW``) needs, provided the
layer slips on the floor: the cell reports the slip ratio u(first layer) /
V.  A slip ratio near 0 means the layer shears inside instead (the grains'
internal friction is the weaker), and the measured ratio is then a lower
bound of mu_w: the result says so.

Defaults: P = 20 rho_s g d (about the pressure near the outlet of a 6 cm
deep bin), V set for a bulk inertial number 0.01 across the layer if it
sheared, and a sliding distance of 30 d in the measurement window.
"""
from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from gsf.demcalibrate import liggghts
from gsf.demcalibrate.chute import _base, _fractions, cell_diameter
from gsf.demcalibrate.material import Material

G = 9.81


@dataclass
class WallSpec:
    species: list[str]
    depth: float = 10.0        # grains' layer, in d
    length: float = 10.0
    width: float = 10.0
    load: float = 20.0         # P in rho_s g d
    inertial: float = 0.01     # V = inertial * (depth) * sqrt(P / rho_s)
    settle: float = 10.0       # sliding distance before measuring, in d
    slide: float = 30.0        # sliding distance measured, in d
    samples: int = 200
    seed: int = 1

    @property
    def name(self) -> str:
        return f"wall_{'+'.join(self.species)}"


def write(m: Material, spec: WallSpec, case: Path) -> dict:
    case.mkdir(parents=True, exist_ok=True)
    fr = _fractions(m, spec.species)
    d = cell_diameter(m, spec.species)
    d_max = max(s.diameter for s, _ in fr)
    rho = sum(x for _, x in fr) / sum(x / s.density for s, x in fr)
    lx, ly, h = spec.length * d, spec.width * d, spec.depth * d
    area = lx * ly
    p = spec.load * rho * G * d
    v = spec.inertial * spec.depth * math.sqrt(p / rho)
    dt = m.step(spec.species)
    n_fill = int(round(40 * math.sqrt(d / G) / dt))       # pour and settle
    n_load = int(round(40 * math.sqrt(d / G) / dt))       # lid lowered, at rest
    n_settle = int(round(spec.settle * d / v / dt))
    n_slide = int(round(spec.slide * d / v / dt))
    every = max(1, n_slide // spec.samples)
    n_slide = every * spec.samples
    rng = np.random.default_rng(spec.seed)
    seeds = liggghts.primes(spec.seed + 17, 3 + len(fr))
    lid = _base(d, lx, ly, rng)
    mass = 0.58 * area * h * rho
    n_types = len(fr) + 2          # the species, the lid's grains, the wall
    lid_type = len(fr) + 1
    wall_type = len(fr) + 2
    z_lid = h / 0.58 * 0.58 / 0.55 + 1.0 * d     # above the poured layer (phi ~ 0.55)
    types = {s.name: 1 + i for i, (s, _) in enumerate(fr)}
    mat = liggghts.material_block(m, len(fr) + 1)   # the lid's grains are grains
    L = [f"# wall-friction cell {spec.name}: material '{m.name}' ({m.source})",
         "atom_style granular", "atom_modify map array", "boundary p p fm",
         "newton off", "communicate single vel yes", "units si", "processors * 1 1",
         f"region domain block 0 {lx:.8g} 0 {ly:.8g} {-d:.8g} {z_lid + 4 * d:.8g} units box",
         f"create_box {n_types} domain",
         f"neighbor {0.25 * d_max:.8g} bin", "neigh_modify delay 0",
         mat.rstrip(), f"timestep {dt:.8g}",
         f"fix floor all wall/gran {liggghts.wall_model(m)} primitive type "
         f"{wall_type} zplane 0.0"]
    for x, y, z in lid:
        L.append(f"create_atoms {lid_type} single {x:.8g} {y:.8g} "
                 f"{z_lid + d / 2 + 0.3 * d - z:.8g} units box")
    L += [f"set type {lid_type} diameter {d:.8g} density {fr[0][0].density:.8g}",
          f"group lid type {lid_type}",
          f"region fill block 0 {lx:.8g} 0 {ly:.8g} {0.5 * d_max:.8g} "
          f"{z_lid - 0.6 * d:.8g} units box"]
    names = []
    for i, (s, x) in enumerate(fr):
        L.append(f"fix pts{i} all particletemplate/sphere {seeds[3 + i]} atom_type "
                 f"{types[s.name]} density constant {s.density:.8g} radius constant "
                 f"{s.diameter / 2:.8g}")
        names.append(f"pts{i} {x:.8g}")
    n_lid = len(lid)
    L += [f"fix pdd all particledistribution/discrete {seeds[0]} {len(fr)} " + " ".join(names),
          f"fix ins all insert/pack seed {seeds[1]} distributiontemplate pdd "
          f"vel constant 0 0 0 insert_every once overlapcheck yes all_in yes "
          f"mass_in_region {mass:.8g} region fill",
          "run 1",
          "group grains subtract all lid",
          f"fix gravi grains gravity {G} vector 0 0 -1",
          "fix integr grains nve/sphere",
          "compute ke grains ke",
          "variable lidz equal xcm(lid,z)",
          "thermo_style custom step atoms c_ke v_lidz cpu",
          "thermo 1000", "thermo_modify lost ignore norm no flush yes",
          f"run {n_fill}",
          # the lid: rigid, no rotation (nve), x and y forces removed, the load on z
          "fix lidxy lid setforce 0.0 0.0 NULL",
          f"fix lidload lid aveforce NULL NULL {-p * area / n_lid:.10g}",
          "fix lidmove lid nve",
          "fix lidvisc lid viscous 1e-3",
          f"run {n_load}",
          "unfix lidvisc",
          f"velocity lid set {v:.10g} 0.0 NULL units box",
          f"run {n_settle}",
          f"fix out all ave/time 1 {every} {every} f_lidxy[1] f_lidxy[3] v_lidz "
          f"c_ke file lid.txt",
          f"dump frames grains custom {n_slide // 20} dump/frame.*.txt id type x y z vx vy vz radius",
          f"run {n_slide}", ""]
    (case / "dump").mkdir(exist_ok=True)
    (case / "in.liggghts").write_text("\n".join(L))
    facts = {"spec": asdict(spec), "d": d, "dt": dt, "load": p, "speed": v,
             "area": area, "mass": mass, "lidGrains": n_lid,
             "steps": 1 + n_fill + n_load + n_settle + n_slide,
             "slideSteps": n_slide, "every": every,
             "species": {s.name: {"diameter": s.diameter, "density": s.density,
                                  "massFraction": x, "type": types[s.name]}
                         for s, x in fr}}
    (case / "cell.json").write_text(json.dumps(facts, indent=1))
    return facts


def analyse(case: Path) -> dict:
    facts = json.loads((case / "cell.json").read_text())
    a = np.loadtxt(case / "lid.txt", comments="#", ndmin=2)
    fx = a[:, 1]
    from gsf.demcalibrate.chute import read_frames
    frames = read_frames(case)
    m_grains = sum(float(((4 / 3) * math.pi * (fr[1][:, 8] ** 3)).sum())
                   for fr in frames[:1]) * 0 + 0.0
    # grains' mass from the dump (radius and the species' density)
    dens = {v["type"]: v["density"] for v in facts["species"].values()}
    f0 = frames[0][1]
    m_grains = float(sum(dens[int(t)] * 4 / 3 * math.pi * r ** 3
                         for t, r in zip(f0[:, 1], f0[:, 8])))
    normal = facts["load"] * facts["area"] + m_grains * G
    mu_t = -fx / normal
    n = len(mu_t)
    blocks = np.array_split(mu_t, 8)
    bm = np.array([b.mean() for b in blocks])
    mu_w = float(mu_t.mean())
    se = float(bm.std(ddof=1) / math.sqrt(len(bm)))
    from scipy import stats
    tq = float(stats.t.ppf(0.975, len(bm) - 1))
    # slip: speed of the grains in the lowest 1.5 d against the lid's
    d, v = facts["d"], facts["speed"]
    low = np.concatenate([fr[:, 5][fr[:, 4] < 1.5 * d] for _, fr in frames])
    top_z = float(np.median([fr[:, 4].max() for _, fr in frames]))
    high = np.concatenate([fr[:, 5][fr[:, 4] > top_z - 1.5 * d] for _, fr in frames])
    slip = float(low.mean() / v)
    half = mu_t[: n // 2].mean(), mu_t[n // 2:].mean()
    res = {"cell": case.name, "muW": mu_w, "muWErr": se,
           "interval": [mu_w - tq * se, mu_w + tq * se],
           "slipRatio": slip, "topLayerSpeedRatio": float(high.mean() / v),
           "halvesChange": float(half[1] - half[0]),
           "loadPa": facts["load"], "speed": v, "samples": n,
           "particles": int(f0.shape[0]),
           "sliding": bool(slip > 0.5),
           "note": ("the layer slips on the wall: mu_w is the wall's"
                    if slip > 0.5 else
                    "the layer shears inside rather than slipping on the wall: "
                    "mu_w is a lower bound of the wall friction")}
    (case / "result.json").write_text(json.dumps(res, indent=1))
    return res
