"""The periodic inclined chute: steady uniform flow on a rough base.

In a steady, uniform flow down a periodic chute inclined at theta the
momentum balance fixes the stress ratio everywhere in the layer,
mu = tau / p = tan(theta), and the pressure at height z is the weight above
it, p(z) = rho_s g cos(theta) int_z^inf phi dz' (GDR MiDi 2004, Eur. Phys. J.
E 14, 341; da Cruz et al. 2005).  The cell measures the velocity profile
u(z) and the packing profile phi(z) in time, and gives per inclination the
inertial number I = gamma_dot d / sqrt(p / rho_s) of the bulk of the layer
(its median between 4 grain diameters above the base and 4 below the
surface, with its standard error from four time blocks), tan(theta) and the
bulk packing fraction.  A flow that still accelerates or has stopped is
flagged and not used by the fit.

Geometry, in grain diameters d (the volume-weighted mean of the species in
the cell): a box ``length`` x ``width`` periodic in both, a base of frozen
grains of diameter d placed at random (random sequential adsorption, 0.8 d
apart, heights jittered by 0.3 d) on a flat wall, ``depth`` d of grains
poured at rest; gravity tilted by theta from the start.
"""
from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from gsf.demcalibrate import liggghts
from gsf.demcalibrate.material import Material

G = 9.81


@dataclass
class ChuteSpec:
    species: list[str]         # the species in the cell (their mass fractions renormalised)
    angle: float               # degrees
    depth: float = 20.0        # poured depth in d
    length: float = 10.0       # box, in d
    width: float = 10.0
    settle: float = 400.0      # time before the measurement, in sqrt(d/g)
    measure: float = 80.0      # measurement window, in sqrt(d/g)
    frames: int = 40           # dumps in the window
    seed: int = 1
    start: str = "rest"        # "rest", or "bagnold": poured under normal gravity, then
                               # given the Bagnold profile of the prior law below
    prior: tuple = (0.38, 0.64, 0.28)   # mu_s, mu_2, I_0 of the start profile (Jop 2005)

    @property
    def name(self) -> str:
        return f"chute_{'+'.join(self.species)}_{self.angle:g}deg"


def _fractions(m: Material, names: list[str]) -> list[tuple]:
    sp = [m.species_named(n) for n in names]
    tot = sum(s.mass_fraction for s in sp) or 1.0
    return [(s, (s.mass_fraction / tot) if len(sp) > 1 else 1.0) for s in sp]


def cell_diameter(m: Material, names: list[str]) -> float:
    fr = _fractions(m, names)
    v = [x / s.density for s, x in fr]
    return sum(vi * s.diameter for vi, (s, _) in zip(v, fr)) / sum(v)


def _base(d: float, lx: float, ly: float, rng) -> np.ndarray:
    pts: list[np.ndarray] = []
    box = np.array([lx, ly])
    misses = 0
    while misses < 4000:
        p = rng.random(2) * box
        if pts:
            dx = np.asarray(pts) - p
            dx -= np.round(dx / box) * box
            if (dx * dx).sum(1).min() < (0.8 * d) ** 2:
                misses += 1
                continue
        pts.append(p)
        misses = 0
    z = rng.random(len(pts)) * 0.3 * d
    return np.column_stack([np.asarray(pts), z])


def write(m: Material, spec: ChuteSpec, case: Path) -> dict:
    """Write the LIGGGHTS input of one chute cell; returns its run facts."""
    case.mkdir(parents=True, exist_ok=True)
    d = cell_diameter(m, spec.species)
    fr = _fractions(m, spec.species)
    d_max = max(s.diameter for s, _ in fr)
    lx, ly = spec.length * d, spec.width * d
    h = spec.depth * d
    dt = m.step(spec.species)
    tau = math.sqrt(d / G)
    n_settle = int(round(spec.settle * tau / dt))
    n_measure = int(round(spec.measure * tau / dt))
    every = max(1, n_measure // spec.frames)
    n_measure = every * spec.frames
    rng = np.random.default_rng(spec.seed)
    seeds = liggghts.primes(spec.seed, 3 + len(fr))
    base = _base(d, lx, ly, rng)
    rho = sum(x for _, x in fr) / sum(x / s.density for s, x in fr)
    mass = 0.58 * lx * ly * h * rho
    th = math.radians(spec.angle)
    types = {s.name: 1 + i for i, (s, _) in enumerate(fr)}
    base_type = types[fr[0][0].name]
    L = [f"# chute cell {spec.name}: material '{m.name}' ({m.source})",
         "atom_style granular", "atom_modify map array",
         "boundary p p fm", "newton off", "communicate single vel yes",
         "units si", "processors * 1 1",
         f"region domain block 0 {lx:.8g} 0 {ly:.8g} {-d:.8g} {3 * h:.8g} units box",
         f"create_box {1 + len(fr)} domain",
         f"neighbor {0.25 * d_max:.8g} bin", "neigh_modify delay 0",
         liggghts.material_block(m, len(fr)).rstrip(),
         f"timestep {dt:.8g}",
         f"fix floor all wall/gran {liggghts.wall_model(m)} primitive type "
         f"{base_type} zplane 0.0"]
    for x, y, z in base:
        L.append(f"create_atoms {base_type} single {x:.8g} {y:.8g} {z + d / 2:.8g} units box")
    L += [f"set type {base_type} diameter {d:.8g} density {fr[0][0].density:.8g}",
          "group base type " + str(base_type),
          f"region fill block 0 {lx:.8g} 0 {ly:.8g} {1.5 * d:.8g} {2.8 * h:.8g} units box"]
    names = []
    for i, (s, x) in enumerate(fr):
        L.append(f"fix pts{i} all particletemplate/sphere {seeds[3 + i]} atom_type "
                 f"{types[s.name]} density constant {s.density:.8g} radius constant "
                 f"{s.diameter / 2:.8g}")
        names.append(f"pts{i} {x:.8g}")
    L += [f"fix pdd all particledistribution/discrete {seeds[0]} {len(fr)} "
          + " ".join(names),
          f"fix ins all insert/pack seed {seeds[1]} distributiontemplate pdd "
          f"vel constant 0 0 0 insert_every once overlapcheck yes all_in yes "
          f"mass_in_region {mass:.8g} region fill",
          ]
    n_pour = 0
    tilt = f"fix gravi all gravity {G} vector {math.sin(th):.12g} 0 {-math.cos(th):.12g}"
    common = ["group flow subtract all base", "fix integr flow nve/sphere",
              "compute ke flow ke", "thermo_style custom step atoms c_ke cpu",
              "thermo 1000", "thermo_modify lost ignore norm no flush yes"]
    if spec.start == "bagnold":
        # pour and settle under normal gravity, then the Bagnold profile of
        # the prior law at mu = tan(theta), then tilt
        mus, mu2, i0 = spec.prior
        mu = math.tan(th)
        i_guess = i0 * (mu - mus) / (mu2 - mu) if mus < mu < mu2 else 0.0
        hb = spec.depth * d
        amp = 2 / 3 * i_guess / d * math.sqrt(0.58 * G * math.cos(th))
        n_pour = int(round(40 * tau / dt))
        L += [f"fix gravi all gravity {G} vector 0 0 -1", "run 1"] + common + [
              f"run {n_pour}",
              f"variable zb atom z*(z<{hb:.8g})+{hb:.8g}*(z>={hb:.8g})",
              f"variable ub atom {amp:.10g}*({hb:.8g}^1.5-({hb:.8g}-v_zb)^1.5)",
              "velocity flow set v_ub 0.0 0.0 units box",
              "unfix gravi", tilt]
    else:
        L += [tilt, "run 1"] + common
    L += [f"run {n_settle}",
          f"dump frames flow custom {every} dump/frame.*.txt id type x y z vx vy vz radius",
          "dump_modify frames sort id",
          f"run {n_measure}", ""]
    (case / "dump").mkdir(exist_ok=True)
    (case / "in.liggghts").write_text("\n".join(L))
    facts = {"spec": asdict(spec), "d": d, "dt": dt, "tau": tau,
             "steps": 1 + n_pour + n_settle + n_measure, "settleSteps": n_settle,
             "pourSteps": n_pour,
             "measureSteps": n_measure, "dumpEvery": every,
             "baseGrains": int(len(base)), "material": m.name,
             "species": {s.name: {"diameter": s.diameter, "density": s.density,
                                  "massFraction": x, "type": types[s.name]}
                         for s, x in fr}}
    (case / "cell.json").write_text(json.dumps(facts, indent=1))
    return facts


# -- post-processing ---------------------------------------------------------
def read_frames(case: Path) -> list[tuple[int, np.ndarray]]:
    out = []
    for f in (case / "dump").glob("frame.*.txt"):
        step = int(f.name.split(".")[1])
        a = np.loadtxt(f, skiprows=9, ndmin=2)
        out.append((step, a))
    out.sort(key=lambda t: t[0])
    return out


def _slab_volume(zc, r, lo, hi):
    """Volume of each sphere (centres zc, radii r) between z = lo and hi."""
    a = np.clip(lo - zc, -r, r)
    b = np.clip(hi - zc, -r, r)
    return math.pi * (r * r * (b - a) - (b ** 3 - a ** 3) / 3)


def profiles(frames, facts: dict, dz_in_d: float = 0.5):
    """Time series of binned profiles: phi, u_x and, per species type, the
    solid volume fraction; bins of dz_in_d grain diameters from z = 0."""
    d = facts["d"]
    sp = facts["spec"]
    area = sp["length"] * sp["width"] * d * d
    zmax = max(a[:, 4].max() for _, a in frames) + d
    edges = np.arange(0, zmax + dz_in_d * d, dz_in_d * d)
    nb = len(edges) - 1
    types = sorted({int(t) for _, a in frames for t in a[:, 1]})
    phi = np.zeros((len(frames), nb))
    mom = np.zeros((len(frames), nb))
    phis = {t: np.zeros((len(frames), nb)) for t in types}
    for k, (_, a) in enumerate(frames):
        zc, r, ux, ty = a[:, 4], a[:, 8], a[:, 5], a[:, 1].astype(int)
        for j in range(nb):
            sel = (zc + r > edges[j]) & (zc - r < edges[j + 1])
            if not sel.any():
                continue
            v = _slab_volume(zc[sel], r[sel], edges[j], edges[j + 1])
            vol = area * (edges[j + 1] - edges[j])
            phi[k, j] = v.sum() / vol
            mom[k, j] = (v * ux[sel]).sum() / vol
            for t in types:
                phis[t][k, j] = v[ty[sel] == t].sum() / vol
    return edges, phi, mom, phis


def analyse(case: Path, material: Material | None = None) -> dict:
    """The bulk inertial number, stress ratio and packing of one cell."""
    facts = json.loads((case / "cell.json").read_text())
    frames = read_frames(case)
    if len(frames) < 8:
        raise RuntimeError(f"{case}: {len(frames)} frames, too few to analyse")
    d = facts["d"]
    th = math.radians(facts["spec"]["angle"])
    edges, phi, mom, phis = profiles(frames, facts)
    zc = 0.5 * (edges[1:] + edges[:-1])
    dz = edges[1] - edges[0]
    diam = {v["type"]: v["diameter"] for v in facts["species"].values()}
    rho = {v["type"]: v["density"] for v in facts["species"].values()}
    mean_u = np.array([m.sum() / max(p.sum(), 1e-300) for m, p in zip(mom, phi)])

    def block(sl):
        ph = phi[sl].mean(0)
        u = mom[sl].mean(0) / np.maximum(ph, 1e-12)
        # local mean diameter and density of the solids (volume-weighted)
        pv = {t: phis[t][sl].mean(0) for t in phis}
        dbar = sum(pv[t] * diam[t] for t in pv) / np.maximum(ph, 1e-12)
        rhos = sum(pv[t] * rho[t] for t in pv) / np.maximum(ph, 1e-12)
        # the weight above each bin centre: the bin's upper half and all above
        w = rhos * ph * dz
        above = np.cumsum(w[::-1])[::-1] - 0.5 * w
        p = G * math.cos(th) * above
        gd = np.gradient(u, zc)
        bulk_phi = np.median(ph[(zc > 4 * d) & (ph > 0.3)]) if (ph > 0.3).any() else 0.0
        surface = zc[ph > 0.5 * bulk_phi].max() if bulk_phi > 0 else 0.0
        inb = (zc > 4 * d) & (zc < surface - 4 * d)
        with np.errstate(divide="ignore", invalid="ignore"):
            i_loc = np.where((p > 0) & (ph > 1e-6),
                             gd * dbar / np.sqrt(p / np.maximum(rhos, 1e-300)), 0)
        return dict(I=float(np.median(i_loc[inb])) if inb.any() else float("nan"),
                    phi=float(np.mean(ph[inb])) if inb.any() else float("nan"),
                    surface=float(surface), u=u, ph=ph, i_loc=i_loc, inb=inb,
                    p=p, dbar=dbar)

    n = len(frames)
    whole = block(slice(0, n))
    blocks = [block(slice(k * n // 4, (k + 1) * n // 4)) for k in range(4)]
    bi = np.array([b["I"] for b in blocks])
    bp = np.array([b["phi"] for b in blocks])
    # the trend of the mean speed over the window (least squares), relative
    # to the mean speed: a flow that still accelerates or slows down
    tk = np.array([st for st, _ in frames], dtype=float)
    slope = np.polyfit(tk - tk.mean(), mean_u, 1)[0]
    window = (tk[-1] - tk[0]) * n / max(n - 1, 1)
    drift = slope * window / max(abs(mean_u.mean()), 1e-12)
    u_scale = math.sqrt(G * d)
    if not whole["inb"].any() or mean_u.mean() < 0.05 * u_scale:
        state = "stopped"
    elif abs(drift) > 0.05:
        state = "accelerating" if drift > 0 else "decelerating"
    else:
        state = "steady"
    h = whole["surface"]
    inb = whole["inb"]
    res = {
        "cell": case.name, "angle": facts["spec"]["angle"], "mu": math.tan(th),
        "I": whole["I"], "Ierr": float(bi.std(ddof=1) / 2),
        "Ispread": float(np.std(whole["i_loc"][inb]) if inb.any() else float("nan")),
        "phi": whole["phi"], "phiErr": float(bp.std(ddof=1) / 2),
        "depthInD": h / d, "meanSpeedOverSqrtGd": float(mean_u.mean() / u_scale),
        "windowDrift": float(drift), "state": state, "frames": n,
        "particles": int(frames[0][1].shape[0]),
        "profile": {"z": (zc / d).tolist(), "phi": whole["ph"].tolist(),
                    "uOverSqrtGd": (whole["u"] / u_scale).tolist(),
                    "I": whole["i_loc"].tolist(), "bulk": inb.tolist()},
    }
    (case / "result.json").write_text(json.dumps(res, indent=1))
    return res
