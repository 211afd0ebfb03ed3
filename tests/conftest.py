"""Shared fixtures: run a deck in LAMMPS and in pylmp, each in a scratch directory.

Tests that need real LAMMPS carry the ``lammps`` marker (``pytestmark = pytest.mark.lammps`` in
a module, or ``@pytest.mark.lammps`` on a test); without the lammps package they are skipped
with one reason, and every other test still runs.
"""

from __future__ import annotations

import importlib.util
import shutil

import pytest

from pylmp.compare.engines import run_lammps, run_pylmp

NO_LAMMPS = "needs real LAMMPS: pip install 'lammps[mpi]' (the test extra)"


def have_lammps() -> bool:
    """The lammps package and its lmp executable are installed."""
    return importlib.util.find_spec("lammps") is not None and shutil.which("lmp") is not None


def pytest_configure(config):
    config.addinivalue_line("markers", "lammps: runs real LAMMPS (skipped without it)")


def pytest_collection_modifyitems(config, items):
    if have_lammps():
        return
    skip = pytest.mark.skip(reason=NO_LAMMPS)
    for item in items:
        if item.get_closest_marker("lammps") is not None:
            item.add_marker(skip)


@pytest.fixture
def lammps(tmp_path):
    """lammps(deck_text, **kw) -> EngineRun of real LAMMPS in tmp_path/lammps."""
    return lambda deck, **kw: run_lammps(deck, tmp_path / "lammps", **kw)


@pytest.fixture
def pylmp(tmp_path):
    """pylmp(deck_text, **kw) -> EngineRun of pylmp in tmp_path/pylmp."""
    return lambda deck, **kw: run_pylmp(deck, tmp_path / "pylmp", **kw)
