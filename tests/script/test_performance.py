"""Commands that only tune LAMMPS's parallel performance are accepted with a one-line note,
and the deck goes on."""

from __future__ import annotations

import pytest
from script_harness import printed, run_pylmp


@pytest.mark.parametrize("line", [
    "package gpu 1", "comm_style tiled", "suffix omp", "timer off",
])
def test_accepted_with_a_note(line, tmp_path):
    name = line.split()[0]
    run = run_pylmp(f"{line}\nprint after", tmp_path)
    assert run.returncode == 0, run.stdout
    assert printed(run.stdout) == [
        f"pylmp: '{name}' tunes LAMMPS's parallel performance only; pylmp runs one engine on "
        "one core and goes on without it", "after"]


@pytest.mark.parametrize("line, message", [
    ("comm_style bogus", "Unknown comm_style argument: bogus"),
    ("partition maybe 1 print x", "Unknown partition keyword: maybe"),
    ("partition yes 1", "Illegal partition command: missing argument(s)"),
])
def test_bad_arguments(line, message, tmp_path):
    run = run_pylmp(line, tmp_path)
    assert run.returncode == 1
    assert f"ERROR: {message} (in.deck:1)" in run.stdout
