"""pytest configuration: the project's Python helpers on the path, and a
folder per test case under tests/.run/ (git-ignored, kept for inspection)."""
from __future__ import annotations

import re
import shutil
import sys
from pathlib import Path

import pytest

TESTS = Path(__file__).resolve().parent
sys.path.insert(0, str(TESTS.parent / "python"))
sys.path.insert(0, str(TESTS))


@pytest.fixture
def case_dir(request) -> Path:
    """An empty folder for this test's case, tests/.run/<test name>."""
    name = re.sub(r"[^A-Za-z0-9_.-]+", "_", request.node.name)
    root = TESTS / ".run" / name
    if root.exists():
        shutil.rmtree(root)
    root.mkdir(parents=True)
    return root
