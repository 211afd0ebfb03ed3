"""A compute in a formula needs a run to have initialized it, as in LAMMPS 22 Jul 2025:
thermo_temp exists from the start but is usable only after a run; a compute defined after
the run is not usable until the next one. Same printed values, same ERROR as LAMMPS."""

from pathlib import Path

import pytest

from pylmp.compare.engines import run_lammps, run_pylmp

pytestmark = pytest.mark.lammps

DECKS = Path(__file__).resolve().parents[1] / "decks" / "script" / "engine"


def report(run) -> tuple[list[str], str]:
    """The deck's print output and its ERROR message without the location."""
    lines = run.stdout.splitlines()
    printed = [ln for ln in lines if ln.startswith(("T = ", "KE = "))]
    error = next(ln for ln in lines if ln.startswith("ERROR"))
    return printed, error.rsplit(" (", 1)[0]


@pytest.mark.parametrize("deck", ["in.compute_before_run", "in.compute_after_run"])
def test_same_values_and_error_as_lammps(deck, tmp_path):
    ref = run_lammps(DECKS / deck, tmp_path / "lammps")
    got = run_pylmp(DECKS / deck, tmp_path / "pylmp")
    assert (got.returncode, report(got)) == (ref.returncode, report(ref))
    assert "cannot be invoked before initialization by a run" in report(got)[1]
    if deck == "in.compute_after_run":
        assert report(got)[0] and report(got)[0][0].startswith("T = ")
