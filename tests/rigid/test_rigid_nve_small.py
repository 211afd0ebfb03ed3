"""fix rigid/nve/small against LAMMPS (src/RIGID/fix_rigid_nve_small.cpp,
fix_rigid_nh_small.cpp): fix rigid/small's molecule bodies integrated by NO_SQUISH, per-atom
x, v, omega, f over contacts between bodies and with the wall."""

from __future__ import annotations

import pytest
from error_decks import lammps_errors, pylmp_error
from fix_rigid_harness import COLLIDING, Deck, run_both
from test_fix_rigid import FREE, MOLECULES, assert_same, rigid_lines

pytestmark = pytest.mark.lammps


def small_deck(fix: str, **kw) -> Deck:
    settings = dict(clumps=COLLIDING, box=(7.0, 7.0, 8.0), nsteps=400, every=40,
                    before=MOLECULES, body_thermo=False, thermo=("c_ts", "ke", "press"))
    settings.update(kw)
    return Deck(fix=fix, **settings)


@pytest.mark.parametrize("keywords", ["", "langevin 0.8 0.8 1.5 771"])
def test_colliding_molecule_bodies(keywords, tmp_path):
    """Also the bodies' kinetic energies (compute ke/rigid, erotate/rigid) of rigid/small
    bodies."""
    deck = small_deck(f"rigid/nve/small molecule {keywords}",
                      thermo=("c_ts", "ke", "press", "c_kr", "c_er"),
                      after=["compute kr all ke/rigid r", "compute er all erotate/rigid r"])
    both = run_both(deck.text(), tmp_path)
    assert_same(both)
    lines = [ln for ln in both.lammps_text.splitlines() if "rigid bodies with" in ln]
    assert lines and all(ln in both.pylmp_run.screen for ln in lines)


def test_free_body(tmp_path):
    deck = small_deck("rigid/nve/small molecule", clumps=FREE, pair=False, wall=False,
                      gravity=None, boundary="p p p", box=(10.0, 10.0, 10.0), nsteps=500,
                      every=100, before=["fix prop all property/atom mol ghost yes",
                                         "set group all mol 4", "comm_modify cutoff 3.0"])
    assert_same(run_both(deck.text(), tmp_path))


BAD = ["rigid/nve/small molecule temp 1 1 1", "rigid/nve/small molecule langevin 1 1 0 5",
       "rigid/nve/small molecule iso 0 0 1", "rigid/nve/small bogus"]


def test_bad_arguments(tmp_path):
    decks = [small_deck(fix, nsteps=0).text() for fix in BAD]
    expected = lammps_errors(decks, tmp_path / "lammps")
    assert None not in expected
    got = [pylmp_error(deck, tmp_path / "pylmp" / str(k)) for k, deck in enumerate(decks)]
    assert [(f, g) for f, g in zip(BAD, got)] == [(f, e) for f, e in zip(BAD, expected)]


def test_velocity_warning_once_bodies_are_set_up(tmp_path):
    """The velocity command warns about atoms in bodies only after the bodies' first setup."""
    deck = small_deck("rigid/nve/small molecule", nsteps=20, every=10, run=[
        "velocity c1 set 0 0 0", "run 10", "velocity c1 set 0 0 0", "run 10"])
    both = run_both(deck.text(), tmp_path)
    assert_same(both)
    assert sum("Changing velocities" in line for line in rigid_lines(both.lammps_text)) == 1
