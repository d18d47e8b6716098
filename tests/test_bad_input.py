"""Bad input: each is a clear fatal error that names the file and the
keyword, exits non-zero before the first time step, and leaves every file
already written in the case untouched.

Each case restarts from a written time (startFrom latestTime), so a solver
that overwrote results before failing would be caught.
"""
from __future__ import annotations

import hashlib
import re
from pathlib import Path

import pytest

from builders import periodic_slice, write_granular

GOOD_SEG = """model composite;
compositeCoeffs { mechanisms (diffusion shearInduced percolation); }
diffusionCoeffs { D { fines 1e-7; coarse 2e-7; } }
shearInducedCoeffs { eta { fines 1e-7; coarse 1e-6; } }
percolationCoeffs { coarse coarse; K { fines 1e-10; coarse 0; } }"""


def snapshot(root: Path) -> dict[str, str]:
    out = {}
    for p in sorted(root.rglob("*")):
        if p.is_file() and not p.name.startswith("log."):
            out[str(p.relative_to(root))] = hashlib.sha1(p.read_bytes()).hexdigest()
    return out


@pytest.fixture
def restarted_case(case_dir):
    """A small periodic case run for 4 steps, its results written."""
    case = periodic_slice(case_dir, n=20, steps=4)
    write_granular(case, segregation=GOOD_SEG, g=(0, 0, -9.81))
    case.run("granularSegregationFoam")
    assert len(case.times()) >= 2
    # extend the run so that a restart would take new steps
    cd = case.root / "system" / "controlDict"
    cd.write_text(re.sub(r"endTime\s+[^;]+;", "endTime 1;", cd.read_text()))
    return case


def fails_cleanly(case, *expect: str) -> str:
    before = snapshot(case.root)
    proc = case.run("granularSegregationFoam", check=False, log="log.bad")
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0, out[-2000:]
    assert "FATAL" in out
    assert "Time = " not in out.split("Starting time loop")[-1] or \
        "Starting time loop" not in out, "failed after a time step"
    msg = out[out.index("FATAL"):]
    for e in expect:
        assert e in msg, f"'{e}' not in error message:\n{msg[:1500]}"
    assert snapshot(case.root) == before, "written files were changed"
    return msg


def set_props(case, text: str) -> None:
    case.write("constant/granularProperties", text)


def props(seg: str = GOOD_SEG, fines_d="5e-4", coarse_d="1e-3", fmax="0.6") -> str:
    return f"""species (fines coarse);
fines {{ d {fines_d}; rho 2100; }}
coarse {{ d {coarse_d}; rho 2100; }}
air {{ rho 1.2; mu 1.8e-5; }}
fMax {fmax};
granularViscosity {{ model constant; constantCoeffs {{ mu 1; }} }}
segregationFlux
{{
{seg}
}}
"""


def test_unknown_model_lists_valid_ones(restarted_case):
    set_props(restarted_case, props(seg="model percolate;"))
    msg = fails_cleanly(restarted_case, "granularProperties", "percolate")
    for valid in ("composite", "diffusion", "none", "percolation", "shearInduced"):
        assert valid in msg


def test_unknown_viscosity_model(restarted_case):
    text = props().replace("model constant;", "model Bingham;")
    set_props(restarted_case, text)
    msg = fails_cleanly(restarted_case, "granularProperties", "Bingham")
    assert "constant" in msg


def test_missing_coefficient(restarted_case):
    seg = GOOD_SEG.replace("D { fines 1e-7; coarse 2e-7; }", "D { fines 1e-7; }")
    set_props(restarted_case, props(seg=seg))
    fails_cleanly(restarted_case, "granularProperties", "diffusionCoeffs", "coarse")


@pytest.mark.parametrize(
    "old,new,key",
    [
        ("D { fines 1e-7;", "D { fines -1e-7;", "fines"),
        ("eta { fines 1e-7; coarse 1e-6; }", "eta { fines 1e-7; coarse -1e-6; }", "coarse"),
        ("K { fines 1e-10;", "K { fines -1e-10;", "fines"),
    ],
    ids=["D", "eta", "K"],
)
def test_negative_coefficient(restarted_case, old, new, key):
    set_props(restarted_case, props(seg=GOOD_SEG.replace(old, new)))
    fails_cleanly(restarted_case, "granularProperties", key, "must be in [0,")


def test_negative_diameter(restarted_case):
    set_props(restarted_case, props(coarse_d="-1e-3"))
    fails_cleanly(restarted_case, "granularProperties", "coarse", "'d'", "(0, 0.1]")


def test_wrong_dimensions(restarted_case):
    seg = GOOD_SEG.replace("D { fines 1e-7;", "D { fines [0 2 0 0 0 0 0] 1e-7;")
    set_props(restarted_case, props(seg=seg))
    fails_cleanly(restarted_case, "granularProperties", "dimensions")


@pytest.mark.parametrize("fmax", ["1.2", "0", "1.0000001"])
def test_fmax_outside_unit_interval(restarted_case, fmax):
    set_props(restarted_case, props(fmax=fmax))
    fails_cleanly(restarted_case, "granularProperties", "fMax", "in (0, 1]")


def test_initial_fractions_above_fmax(restarted_case):
    # outside the slice the solids fraction is 0.45 > fMax 0.44
    set_props(restarted_case, props(fmax="0.44"))
    fails_cleanly(restarted_case, "granularProperties", "fMax", "f.<name>")


def test_percolating_fines_not_smaller(restarted_case):
    set_props(restarted_case, props(fines_d="2e-3"))
    fails_cleanly(restarted_case, "granularProperties", "percolationCoeffs",
                  "fines", "smaller")


def test_coarse_percolation_refused(restarted_case):
    seg = GOOD_SEG.replace("K { fines 1e-10; coarse 0; }", "K { fines 1e-10; coarse 1e-10; }")
    set_props(restarted_case, props(seg=seg))
    fails_cleanly(restarted_case, "granularProperties", "coarse", "K_coarse = 0")


def test_species_field_missing(case_dir):
    case = periodic_slice(case_dir, n=20, steps=4)
    (case.root / "0" / "f.coarse").unlink()
    fails_cleanly(case, "granularProperties", "species", "f.coarse")


MUI = "model constant; constantCoeffs { mu 1; }"


@pytest.mark.parametrize(
    "coeffs,key",
    [
        ("mus 0.6; mu2 0.5;", "mu2"),              # mu2 must exceed mus
        ("I0 0;", "I0"),
        ("muMax -1;", "muMax"),
        ("fDense 0.9;", "fDense"),                 # above fMax
        ("regularisation smooth;", "regularisation"),
    ],
    ids=["mu2_below_mus", "I0_zero", "muMax_negative", "fDense_above_fMax",
         "unknown_regularisation"],
)
def test_bad_mu_i_coefficient(restarted_case, coeffs, key):
    text = props().replace(MUI, f"model muI; muICoeffs {{ {coeffs} }}")
    assert "model muI" in text
    set_props(restarted_case, text)
    fails_cleanly(restarted_case, "granularProperties", "muICoeffs", key)


@pytest.mark.parametrize(
    "seg, expect",
    [
        ("model shearRateSegregation; shearRateSegregationCoeffs { Cs -0.2; }", ["Cs"]),
        ("model shearRateSegregation; shearRateSegregationCoeffs { scheme vanLeerr; }",
         ["scheme", "vanLeerr", "vanLeer"]),
        ("model shearRateSegregation; shearRateSegregationCoeffs { Cs [0 1 0 0 0 0 0] 0.26; }",
         ["Cs"]),
        ("model shearRateDiffusion; shearRateDiffusionCoeffs { CD 1e300; }", ["CD"]),
        ("model grayThornton; grayThorntonCoeffs { q 1e-3; S 1e-4; }", ["'q'", "'S'"]),
        ("model grayThornton; grayThorntonCoeffs { Dr 1e-6; }", ["'q'", "'S'"]),
        ("model grayThornton; grayThorntonCoeffs { q 1e-3; kappa 1; }", ["kappa"]),
        ("model grayThornton; grayThorntonCoeffs { q -1e-3; }", ["'q'"]),
        ("model grayThornton; grayThorntonCoeffs { S 1e-4; gammaDotMin -1; }",
         ["gammaDotMin"]),
    ],
)
def test_bad_closure_coefficient(restarted_case, seg, expect):
    """The flux-form closures (issue 13): a wrong value, dimension,
    keyword or combination is fatal before the first step, naming it."""
    set_props(restarted_case, props(seg=seg))
    fails_cleanly(restarted_case, "granularProperties", *expect)


def test_misspelt_closure_keyword_strict(restarted_case):
    set_props(restarted_case, props(
        seg="model shearRateSegregation; shearRateSegregationCoeffs { Cz 0.26; }")
        + "strictKeywords yes;\n")
    fails_cleanly(restarted_case, "granularProperties", "Cz")
