"""bench/summary.json (issue 16): the keys other tools read, computed from a
benchmark run's data (synthetic here, with known answers) and the studies'
committed results."""
from __future__ import annotations

import csv
import json

import pytest

from gsf.bench import report as R

KEYS = {"cellsExponent", "perStepRatioToInterFoam", "addedPerSpecies",
        "parallelSpeedup2", "frozenSpeedup", "wedgeStepsOver3D", "speciesCoStable"}


def _wedge(per_species: float = 0.1) -> dict:
    base = 0.005
    return {"granular": 0.006, "interHeap": 0.005, "inter": 0.012,
            "species": {n: base * (1 + per_species * (n - 2)) for n in range(1, 6)}}


def _scaling(exponent: float) -> dict:
    cells = [5e3, 2e4, 8e4, 3.2e5]
    return {"serial": [{"cells": c, "per_step": 1e-6 * c ** exponent} for c in cells],
            "parallel": [{"cells": 2e5, "per_step": 2.0, "ranks": 1},
                         {"cells": 2e5, "per_step": 1.25, "ranks": 2}]}


def test_summary_keys_and_values(monkeypatch, tmp_path):
    monkeypatch.setattr(R, "SOLVERS_JSON", tmp_path / "none.json")
    s = R.summary(_wedge(0.1), _scaling(1.3), {"wedge": False, "scaling": True})
    assert KEYS <= set(s), s
    assert s["cellsExponent"] == pytest.approx(1.3, abs=1e-9)
    assert s["perStepRatioToInterFoam"] == pytest.approx(1.2)
    assert s["addedPerSpecies"] == pytest.approx(0.1)
    assert s["parallelSpeedup2"] == pytest.approx(1.6)
    assert "reused" in s["sources"]["cellsExponent"]
    assert "this run" in s["sources"]["perStepRatioToInterFoam"]


def test_summary_from_the_studies():
    s = R.summary(_wedge(), _scaling(1.0), {"wedge": False, "scaling": False})
    # the frozen flow: per setting the fastest larger-step run within the
    # stated tolerance (frozenAnswer.json), the smallest over the settings
    answer = json.loads(R.FROZEN_CSV.with_name("frozenAnswer.json").read_text())
    bests = [a["best"] for a in answer["settings"].values()]
    assert s["frozenSpeedup"] == min(b["speedup"] for b in bests)
    for a in answer["settings"].values():
        assert a["best"]["added"] <= a["tolerance"]
        assert a["best"]["speedup"] == max(v["speedup"] for v in a["variants"].values()
                                           if v["added"] <= a["tolerance"])
    # the tutorial's wedge against the 3D mesh at 2.5 mm (wedgeMesh.json)
    wm = json.loads(R.WEDGEMESH_JSON.read_text())
    assert s["wedgeStepsOver3D"] == wm["blockMesh"]["steps"] / wm["3D"]["steps"]
    assert str(wm["blockMesh3"]["steps"]) in s["sources"]["wedgeStepsOver3D"]
    # the largest Courant number without sub-cycling at which every run of
    # the stability map is bounded and conservative: the semi-implicit
    # transport's, beyond the explicit limit of 1
    rows = list(csv.DictReader(open(R.STABILITY_CSV)))
    co = s["speciesCoStable"]
    assert co > 1 and "semi-implicit" in s["sources"]["speciesCoStable"]
    at = [r for r in rows if r["courant"] == f"{co:g}, semi-implicit"]
    assert at and all(r["bounded"] == "True" and r["conserved"] == "True" for r in at)
    unsub = [r for r in rows if r["courant"] == "2, no sub-cycling"]
    assert unsub and not all(r["bounded"] == "True" for r in unsub)


def test_cells_exponent_from_the_solver_study(monkeypatch, tmp_path):
    """With a solver study of four sizes or more, cellsExponent is the fit of
    the tutorial's setting there, not the (older) scaling part's."""
    import json
    from gsf.bench.solvers import TUTORIAL_DEFAULT
    variant, _, renumbered = TUTORIAL_DEFAULT.partition("+")
    mesh = "renumbered" if renumbered else "snappy order"
    rows = [{"variant": v, "mesh": m, "cell": 0.001 * i, "cells": c,
             "per_step": 1e-6 * c ** e}
            for i, c in enumerate([5e3, 2e4, 8e4, 3.2e5, 6e5])
            for v, m, e in ((variant, mesh, 1.07), ("baseline", "snappy order", 1.25))]
    path = tmp_path / "solvers.json"
    path.write_text(json.dumps({"rows": rows}))
    monkeypatch.setattr(R, "SOLVERS_JSON", path)
    s = R.summary(_wedge(0.1), _scaling(1.3), {"wedge": False, "scaling": False})
    assert s["cellsExponent"] == pytest.approx(1.07, abs=1e-9)
    assert "solvers.json" in s["sources"]["cellsExponent"]
    # fewer than four sizes: the scaling part's
    path.write_text(json.dumps({"rows": rows[:6]}))
    s = R.summary(_wedge(0.1), _scaling(1.3), {"wedge": False, "scaling": False})
    assert s["cellsExponent"] == pytest.approx(1.3, abs=1e-9)


def test_frozen_speedup_falls_back_to_the_solved_step(monkeypatch, tmp_path):
    """Without a run within the tolerance in every setting, frozenSpeedup is
    the speed-up at the solved run's step (frozenSpeedup.csv), the smallest
    over the settings."""
    (tmp_path / "frozenSpeedup.csv").write_text(
        "setting,solve_s,frozen_s,speedup\na,2,1,2.0\nb,3,1,3.0\n")
    (tmp_path / "frozenAnswer.json").write_text(json.dumps({"settings": {
        "a": {"best": {"variant": "x", "speedup": 12.0}}, "b": {}}}))
    monkeypatch.setattr(R, "FROZEN_CSV", tmp_path / "frozenSpeedup.csv")
    v, src = R._frozen_speedup()
    assert v == 2.0 and "solved run's step" in src
    (tmp_path / "frozenAnswer.json").write_text(json.dumps({"settings": {
        "a": {"best": {"variant": "x", "speedup": 12.0}},
        "b": {"best": {"variant": "y", "speedup": 11.0}}}}))
    v, src = R._frozen_speedup()
    assert v == 11.0 and "within the tolerance" in src
