"""The thread count: ``package omp N`` (in the deck, or -pk omp N), -sf omp (package omp 0)
and pylmp's --threads set it; the run summary prints it as LAMMPS does ("on N procs", "x N
OpenMP threads"), and package's errors are LAMMPS's (src/input.cpp, src/OPENMP/fix_omp.cpp)."""

from __future__ import annotations

import re

import pytest
from error_decks import lammps_errors, pylmp_error

from pylmp.compare.engines import run_lammps, run_pylmp
from pylmp.engine import jit

pytestmark = pytest.mark.lammps

BAD = ["package", "package bogus", "package omp", "package omp -1", "package omp x",
       "package omp 2 neigh", "package omp 2 neigh maybe", "package omp 2 bogus 1",
       "atom_style sphere\nregion b block 0 1 0 1 0 1\ncreate_box 1 b\npackage omp 2"]


def test_package_errors_are_lammps_s(tmp_path):
    ours = [pylmp_error(deck, tmp_path / f"p{k}") for k, deck in enumerate(BAD)]
    assert all(ours)
    assert ours == lammps_errors(BAD, tmp_path / "lammps")


DECK = """atom_style sphere
comm_modify vel yes
region box block 0 4 0 4 0 4
create_box 1 box
create_atoms 1 single 1 1 1
create_atoms 1 single 1.5 1 1
pair_style gran/hooke 2000.0 NULL 50.0 NULL 0.5 0
pair_coeff * *
fix 1 all nve/sphere
run 2
"""
_SUMMARY = re.compile(r"^(set \d+ OpenMP thread|using \S+ neighbor list|Loop time of \S+ on "
                      r"\d+ procs|\S+% CPU use with 1 MPI tasks x \d+ OpenMP threads)")


def _summary(stdout: str) -> list[str]:
    """The thread-count lines, without the times."""
    lines = [line for line in stdout.splitlines() if _SUMMARY.match(line)]
    return [re.sub(r"^(Loop time of )\S+|^\S+(% CPU)", r"\1\2", line) for line in lines]


@pytest.mark.skipif(jit.pool_size() < 2, reason="needs 2 cores")
@pytest.mark.parametrize("deck_prefix, flags", [
    ("", ("-sf", "omp", "-pk", "omp", "2")),
    ("", ("-sf", "omp")),
    ("", ("-pk", "omp", "2", "neigh", "no")),
    ("", ("-pk", "omp", "3")),   # more threads than cores: LAMMPS takes them too
    ("package omp 2\n", ()),
])
def test_thread_count_is_printed_as_lammps_prints_it(deck_prefix, flags, tmp_path):
    deck = deck_prefix + DECK
    ours = run_pylmp(deck, tmp_path / "pylmp", extra=flags)
    theirs = run_lammps(deck, tmp_path / "lammps", extra=flags)
    assert ours.returncode == 0, ours.stdout[-2000:]
    assert theirs.returncode == 0, theirs.stdout[-2000:]
    assert _summary(ours.stdout) == _summary(theirs.stdout)
    assert len(_summary(ours.stdout)) >= 2


@pytest.mark.skipif(jit.pool_size() < 2, reason="needs 2 cores")
def test_threads_option_sets_the_count_and_package_omp_overrides_it(tmp_path):
    two = run_pylmp(DECK, tmp_path / "two", extra=("--threads", "2"))
    # (a deck this small runs its passes serially: below jit.MIN_THREADED_ATOMS threads cost
    # more than they save, so its CPU use is not above 100%)
    assert "x 2 OpenMP threads" in two.stdout
    assert "on 2 procs for 2 steps" in two.stdout
    one = run_pylmp("package omp 1\n" + DECK, tmp_path / "one", extra=("--threads", "2"))
    assert "set 1 OpenMP thread(s) per MPI task" in one.stdout
    assert "x 1 OpenMP threads" in one.stdout and "on 1 procs for 2 steps" in one.stdout
