"""Formulas that read the engine (thermo keywords, c_ID, f_ID, group functions, per-atom
values, time functions) print what LAMMPS prints, to all 20 digits of $(...), after a short
granular pour (tests/decks/script/in.references)."""

from __future__ import annotations

import re

import pytest
from script_harness import DECKS, run_pylmp, run_reference

pytestmark = pytest.mark.lammps

DECK = "in.references"


def _labelled(stdout: str, labels: list[str]) -> list[str]:
    return [line for line in stdout.splitlines() if line.split(":")[0] in labels]


def test_engine_values_in_formulas_match_lammps(tmp_path):
    labels = re.findall(r'^print "([^:$"]+):', (DECKS / DECK).read_text(), re.MULTILINE)
    ref = run_reference(DECK, tmp_path / "lammps")
    got = run_pylmp(DECK, tmp_path / "pylmp")
    assert ref.returncode == 0, ref.stdout[-2000:]
    expected = _labelled(ref.stdout, labels)
    assert len(expected) == len(labels) >= 8
    assert _labelled(got.stdout, labels) == expected
    assert got.returncode == 0
