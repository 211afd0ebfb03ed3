"""Shared fixtures: run a deck in LAMMPS and in pylmp, each in a scratch directory; run a deck
through pylmp's interpreter in this process; build a small granular scene from parameters.
The machinery behind them, and behind the per-area harnesses, is tests/shared_harness.py.

Tests that need real LAMMPS carry the ``lammps`` marker (``pytestmark = pytest.mark.lammps`` in
a module, or ``@pytest.mark.lammps`` on a test); without the lammps package they are skipped
with one reason, and every other test still runs.
"""

from __future__ import annotations

import importlib.util
import shutil

import pytest
from shared_harness import packed_scene, run_deck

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


@pytest.fixture
def inprocess(tmp_path):
    """inprocess(deck, files=None) -> DeckRun: the deck text (or a list of commands) through
    pylmp's interpreter in this process, from tmp_path/inprocess holding ``files`` (name ->
    text); the run's .lmp, .system, .atoms, .screen (printed text) and .error (the message of
    the LammpsError it ended with, or None)."""
    return lambda deck, files=None: run_deck(deck, tmp_path / "inprocess", files)


@pytest.fixture
def scene():
    """scene(n, dimension=3, boundary="p p p", seed=1, **settings) -> Pack: n overlapping
    grains of random radii, velocities, spins and densities in a box fitted to them, as the
    pair and neighbor tests build them; .data_file() and .head() give LAMMPS its deck."""
    return packed_scene
