"""Shared fixtures: run a deck in LAMMPS and in pylmp, each in a scratch directory."""

from __future__ import annotations

import pytest

from pylmp.compare.engines import run_lammps, run_pylmp


@pytest.fixture
def lammps(tmp_path):
    """lammps(deck_text, **kw) -> EngineRun of real LAMMPS in tmp_path/lammps."""
    return lambda deck, **kw: run_lammps(deck, tmp_path / "lammps", **kw)


@pytest.fixture
def pylmp(tmp_path):
    """pylmp(deck_text, **kw) -> EngineRun of pylmp in tmp_path/pylmp."""
    return lambda deck, **kw: run_pylmp(deck, tmp_path / "pylmp", **kw)
