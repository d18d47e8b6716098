"""The commands of the ``gsf`` entry point: name -> module (each with a
``main()`` and ``--help``)."""
from __future__ import annotations

import ast
import importlib
from pathlib import Path

#: command name -> module, grouped by job
COMMANDS: dict[str, str] = {
    # cases
    "dict": "gsf.case.dictedit",
    # meshes
    "hopper": "gsf.mesh.hopper",
    "hopper3d": "gsf.mesh.hopper3d",
    "drum": "gsf.mesh.drum",
    "heap": "gsf.mesh.heap",
    "meshes": "gsf.mesh.testmeshes",
    "mesh2foam": "gsf.mesh.mesh2foam",
    "meshio2foam": "gsf.mesh.meshio2foam",
    # post-processing
    "discharge": "gsf.post.discharge",
    "slice": "gsf.post.slice",
    "snapshots": "gsf.post.snapshots",
    "paper2002": "gsf.post.paper2002",
    "drumreport": "gsf.post.drumreport",
    "drumflow": "gsf.post.drumflow",
    "heapreport": "gsf.post.heapreport",
    "sandglassref": "gsf.post.sandglassref",
    "render": "gsf.post.render",
    # studies
    "verification": "gsf.studies.verification",
    "speedaccuracy": "gsf.studies.speedaccuracy",
    "stability": "gsf.studies.stability",
    "absentcost": "gsf.studies.absentcost",
    "frozenspeedup": "gsf.studies.frozenspeedup",
    "rheology": "gsf.studies.rheology",
    "beverloo": "gsf.studies.beverloo",
    "muihopper": "gsf.studies.muihopper",
    "blindhopper": "gsf.studies.blindhopper",
    "calibrate": "gsf.studies.calibrate",
    "hopper3dreport": "gsf.studies.hopper3dreport",
    "wedgemesh": "gsf.studies.wedgemesh",
    "consistency": "gsf.studies.consistency",
    "tetconvergence": "gsf.studies.tetconvergence",
    "hopperconvergence": "gsf.studies.hopperconvergence",
    "segregation": "gsf.studies.segregation",
    "tumblerscaling": "gsf.studies.tumblerscaling",
    "silo": "gsf.studies.silo",
    "siloaxi": "gsf.studies.siloaxi",
    "wedge3d": "gsf.studies.wedge3d",
    "costofanswer": "gsf.studies.costofanswer",
    # calibration
    "demcalibrate": "gsf.demcalibrate.__main__",
    # benchmark
    "bench": "gsf.bench.wedge",
    "benchscale": "gsf.bench.scale",
    "benchprofile": "gsf.bench.profile",
    "benchclosures": "gsf.bench.closures",
    "benchsolvers": "gsf.bench.solvers",
    # tools
    "selftest": "gsf.tools.selftest",
    "compare": "gsf.tools.compare",
}


def summary(name: str) -> str:
    """First line of the command module's docstring (read, not imported)."""
    spec = importlib.util.find_spec(COMMANDS[name])
    doc = ast.get_docstring(ast.parse(Path(spec.origin).read_text())) or ""
    first = doc.split("\n\n")[0].replace("\n", " ")
    return first if len(first) <= 100 else first[:97] + "..."


def load(name: str):
    """The command's module."""
    return importlib.import_module(COMMANDS[name])
