"""The material file of a DEM calibration: species, contact model, wall.

A material file is YAML (``.yaml``/``.yml``) or an OpenFOAM dictionary
(anything else) with the same keywords::

    name        glassBeads;          // names the calibration run
    species
    {
        fines  { diameter 2e-3; density 2100; massFraction 0.6; }
        coarse { diameter 4e-3; density 2100; massFraction 0.4; }
    }
    contact
    {
        model            hertz;      // LIGGGHTS normal model
        youngsModulus    5e6;        // Pa
        poissonsRatio    0.3;
        restitution      0.5;
        friction         0.5;        // sliding, particle-particle
        rollingFriction  0.1;
        rollingModel     cdt;        // LIGGGHTS rolling model (cdt, epsd, epsd2, epsd3)
    }
    wall
    {
        youngsModulus    5e6;
        poissonsRatio    0.3;
        restitution      0.5;
        friction         0.5;        // sliding, particle-wall
        rollingFriction  0.1;        // optional, default the particles'
    }
    timeStep         auto;           // or a value (s), checked against the contact time

Every value is checked before any DEM starts: a bad one is a ``MaterialError``
naming the file and the keyword.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

from gsf.case.dictedit import _entries, tokens

#: LIGGGHTS-PUBLIC 3.8.0's rolling friction models
ROLLING_MODELS = ("off", "cdt", "epsd", "epsd2", "epsd3")
#: LIGGGHTS normal contact models this tool writes
NORMAL_MODELS = ("hertz", "hooke")
#: fraction of the Rayleigh time a time step may take (LIGGGHTS' own warning
#: is at 20 %; 10 % keeps the Hertz contact resolved by about 30 steps)
RAYLEIGH_FRACTION = 0.1


class MaterialError(ValueError):
    """A bad material file: the message names the file and the keyword."""


@dataclass
class Species:
    name: str
    diameter: float        # m
    density: float         # kg/m3
    mass_fraction: float

    @property
    def mass(self) -> float:
        return self.density * math.pi / 6 * self.diameter ** 3


@dataclass
class Contact:
    model: str = "hertz"
    youngs_modulus: float = 5e6
    poissons_ratio: float = 0.3
    restitution: float = 0.5
    friction: float = 0.5
    rolling_friction: float = 0.0
    rolling_model: str = "off"


@dataclass
class Wall:
    youngs_modulus: float = 5e6
    poissons_ratio: float = 0.3
    restitution: float = 0.5
    friction: float = 0.5
    rolling_friction: float | None = None


@dataclass
class Material:
    name: str
    species: list[Species]
    contact: Contact
    wall: Wall
    time_step: float | None = None     # None: auto
    source: str = ""
    raw: dict = field(default_factory=dict, repr=False)

    # -- derived -------------------------------------------------------------
    def species_named(self, name: str) -> Species:
        for s in self.species:
            if s.name == name:
                return s
        raise KeyError(name)

    @property
    def d_min(self) -> float:
        return min(s.diameter for s in self.species)

    @property
    def density(self) -> float:
        """Solid density of the mixture (volume-weighted)."""
        vols = [s.mass_fraction / s.density for s in self.species]
        return sum(s.mass_fraction for s in self.species) / sum(vols)

    def volume_fractions(self) -> list[float]:
        v = [s.mass_fraction / s.density for s in self.species]
        return [x / sum(v) for x in v]

    @property
    def d_mean(self) -> float:
        """Volume-weighted mean diameter of the mixture."""
        return sum(c * s.diameter for c, s in zip(self.volume_fractions(),
                                                   self.species))

    def rayleigh_time(self, names: list[str] | None = None) -> float:
        """Rayleigh wave time of the smallest grain (of the species
        ``names``, default all) (s)."""
        c = self.contact
        g_shear = c.youngs_modulus / (2 * (1 + c.poissons_ratio))
        sp = [x for x in self.species if names is None or x.name in names]
        s = min(sp, key=lambda s: s.diameter * math.sqrt(s.density))
        r = s.diameter / 2
        return (math.pi * r * math.sqrt(s.density / g_shear)
                / (0.1631 * c.poissons_ratio + 0.8766))

    def hertz_time(self, speed: float) -> float:
        """Hertz contact duration of two of the smallest grains meeting at
        ``speed`` (m/s)."""
        c = self.contact
        s = min(self.species, key=lambda s: s.diameter)
        m_eff = s.mass / 2
        r_eff = s.diameter / 4
        e_eff = c.youngs_modulus / (2 * (1 - c.poissons_ratio ** 2))
        return 2.87 * (m_eff ** 2 / (r_eff * e_eff ** 2 * max(speed, 1e-3))) ** 0.2

    def step(self, names: list[str] | None = None) -> float:
        """The DEM time step: the file's, or RAYLEIGH_FRACTION of the
        Rayleigh time of the smallest grain of ``names`` (default all)."""
        return self.time_step or RAYLEIGH_FRACTION * self.rayleigh_time(names)


# -- reading -----------------------------------------------------------------
def _foam_dict(text: str) -> dict:
    toks = tokens(text)

    def build(lo: int, hi: int) -> dict:
        entries, ranges = _entries(toks, lo, hi)
        out, it = {}, iter(ranges)
        for e in entries:
            if e.is_dict:
                a, b = next(it)
                out[e.keyword] = build(a, b)
            else:
                v = text[e.value_start:e.end].rstrip().rstrip(";").strip()
                out[e.keyword] = v
        return out

    return build(0, len(toks))


def _read_raw(path: Path) -> dict:
    text = path.read_text()
    if path.suffix in (".yaml", ".yml"):
        import yaml
        try:
            raw = yaml.safe_load(text)
        except yaml.YAMLError as err:
            raise MaterialError(f"{path}: not valid YAML: {err}") from None
        if not isinstance(raw, dict):
            raise MaterialError(f"{path}: expected a mapping at the top")
        return raw
    text = "\n".join(l.split("//")[0] for l in text.splitlines())
    return _foam_dict(text)


class _Reader:
    def __init__(self, path: Path, raw: dict):
        self.path, self.raw = path, raw

    def fail(self, key: str, msg: str):
        raise MaterialError(f"{self.path}: keyword '{key}': {msg}")

    def sub(self, d: dict, key: str, optional: bool = False) -> dict:
        v = d.get(key.split("/")[-1])
        if v is None and optional:
            return {}
        if not isinstance(v, dict):
            self.fail(key, "missing or not a dictionary")
        return v

    def number(self, d: dict, key: str, lo: float, hi: float, default=None,
               open_lo: bool = False, why: str = "") -> float:
        name = key.split("/")[-1]
        if name not in d:
            if default is None:
                self.fail(key, "missing")
            return default
        try:
            x = float(d[name])
        except (TypeError, ValueError):
            self.fail(key, f"'{d[name]}' is not a number")
        if not math.isfinite(x) or x < lo or (open_lo and x == lo) or x > hi:
            lo_b = "(" if open_lo else "["
            self.fail(key, f"{x:g} is outside {lo_b}{lo:g}, {hi:g}]"
                      + (f" ({why})" if why else ""))
        return x

    def word(self, d: dict, key: str, allowed, default=None) -> str:
        name = key.split("/")[-1]
        v = d.get(name, default)
        if v is None:
            self.fail(key, "missing")
        v = str(v)
        if v not in allowed:
            self.fail(key, f"'{v}' is not one of {', '.join(allowed)}")
        return v


def load(path: str | Path) -> Material:
    """Read and check a material file."""
    path = Path(path)
    if not path.is_file():
        raise MaterialError(f"{path}: no such material file")
    raw = _read_raw(path)
    r = _Reader(path, raw)
    name = str(raw.get("name", path.stem))
    sp = r.sub(raw, "species")
    if len(sp) < 1:
        r.fail("species", "no species")
    species = []
    for sname, sd in sp.items():
        if not isinstance(sd, dict):
            r.fail(f"species/{sname}", "not a dictionary")
        k = f"species/{sname}/"
        species.append(Species(
            sname,
            r.number(sd, k + "diameter", 0, 1, open_lo=True,
                     why="a grain diameter in metres"),
            r.number(sd, k + "density", 0, 3e4, open_lo=True,
                     why="kg/m3"),
            r.number(sd, k + "massFraction", 0, 1)))
    total = sum(s.mass_fraction for s in species)
    if abs(total - 1) > 1e-6:
        r.fail("species/*/massFraction", f"the mass fractions sum to {total:g}, not 1")
    cd = r.sub(raw, "contact")
    contact = Contact(
        r.word(cd, "contact/model", NORMAL_MODELS, "hertz"),
        r.number(cd, "contact/youngsModulus", 0, 1e12, open_lo=True, why="Pa"),
        r.number(cd, "contact/poissonsRatio", 0, 0.5, open_lo=False,
                 why="an isotropic solid has 0 <= nu < 0.5"),
        r.number(cd, "contact/restitution", 0, 1, open_lo=True),
        r.number(cd, "contact/friction", 0, 1.5,
                 why="sliding friction of dry grains is below about 1.5"),
        r.number(cd, "contact/rollingFriction", 0, 1, default=0.0),
        r.word(cd, "contact/rollingModel", ROLLING_MODELS, "off"))
    if contact.poissons_ratio >= 0.5:
        r.fail("contact/poissonsRatio", "must be below 0.5")
    if contact.rolling_friction > 0 and contact.rolling_model == "off":
        r.fail("contact/rollingModel", "rollingFriction > 0 needs a rolling model")
    wd = r.sub(raw, "wall")
    wall = Wall(
        r.number(wd, "wall/youngsModulus", 0, 1e12, open_lo=True, why="Pa"),
        r.number(wd, "wall/poissonsRatio", 0, 0.499),
        r.number(wd, "wall/restitution", 0, 1, open_lo=True),
        r.number(wd, "wall/friction", 0, 1.5,
                 why="sliding friction of dry grains is below about 1.5"),
        (r.number(wd, "wall/rollingFriction", 0, 1)
         if "rollingFriction" in wd else None))
    m = Material(name, species, contact, wall, None, str(path), raw)
    ts = raw.get("timeStep", "auto")
    if str(ts) != "auto":
        limit = 0.2 * m.rayleigh_time()
        dt = r.number(raw, "timeStep", 0, 1, open_lo=True, why="s")
        if dt > limit:
            r.fail("timeStep", f"{dt:g} s is above 20 % of the Rayleigh time "
                   f"of the smallest grain ({limit:g} s): contacts would not be "
                   f"resolved")
        m.time_step = dt
    return m
