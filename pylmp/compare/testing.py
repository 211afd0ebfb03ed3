"""One-line differential assertions for pytest: ``assert_agrees(deck, tmp_path)`` runs a deck
in LAMMPS and in pylmp and fails with the comparison table when they differ."""

from __future__ import annotations

from pathlib import Path

from .command import compare_runs, first_error, render
from .engines import run_lammps, run_pylmp


def run_both(deck, workdir: Path, variables=None, files=(), pylmp_variables=None, extra=()):
    """(LAMMPS run, pylmp run) of one deck in workdir/lammps and workdir/pylmp, pylmp with
    ``pylmp_variables`` on top of ``variables``; AssertionError naming the engine that
    failed."""
    workdir = Path(workdir)
    ref = run_lammps(deck, workdir / "lammps", variables, files, extra)
    cand = run_pylmp(deck, workdir / "pylmp", {**(variables or {}), **(pylmp_variables or {})},
                     files, extra)
    for r in (ref, cand):
        if r.returncode != 0:
            raise AssertionError(f"{r.engine} failed: {first_error(r)}")
    return ref, cand


def compare_deck(deck, workdir: Path, variables=None, files=(), rtol=1e-10, lines=False,
                 pylmp_variables=None) -> dict:
    """Run both engines; the comparison report (raises AssertionError if a run failed)."""
    ref, cand = run_both(deck, workdir, variables, files, pylmp_variables)
    return compare_runs(ref, cand, rtol, lines)


def assert_agrees(deck, workdir: Path, **kw) -> dict:
    report = compare_deck(deck, workdir, **kw)
    assert report["agree"], "engines differ:\n" + render(report)
    return report
