# Shared by the Python package's tests (run by ctest: tests/CMakeLists.txt sets CARRY_EXE,
# CARRY_SOURCE_DIR and PYTHONPATH=build/python).
import json
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(os.environ.get("CARRY_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
EXE = os.environ.get("CARRY_EXE", str(ROOT / "build" / "carry"))
N6 = ROOT / "assets" / "scenarios" / "paper_n6.yaml"


def carry_cli(*args, check=True, **kw):
    """The carry executable, as a user runs it."""
    return subprocess.run([EXE, *map(str, args)], capture_output=True, text=True, check=check, **kw)


def read_json(path):
    return json.loads(pathlib.Path(path).read_text())


# What differs between two runs of the same scenario: their wall time and what follows from it.
TIMING = {"wall_seconds", "realtime_factor"}


def without_timing(summary):
    return {k: v for k, v in summary.items() if k not in TIMING}


@pytest.fixture
def n6():
    return N6
