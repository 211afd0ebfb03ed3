"""compute rigid/local against LAMMPS (src/RIGID/compute_rigid_local.cpp): every attribute of
the bodies of a fix rigid/small and rigid/nve/small through dump local and compute reduce,
over 300 steps of colliding clumps; LAMMPS's ERROR texts."""

from __future__ import annotations

import pytest
from error_decks import lammps_errors, pylmp_error
from fix_rigid_harness import COLLIDING, Deck, run_both
from test_fix_rigid import MOLECULES, assert_same

pytestmark = pytest.mark.lammps

ATTRIBUTES = ("id mol mass x y z xu yu zu vx vy vz fx fy fz ix iy iz tqx tqy tqz omegax omegay "
              "omegaz angmomx angmomy angmomz quatw quati quatj quatk inertiax inertiay "
              "inertiaz").split()


def local_deck(style: str, group: str = "all", **kw) -> Deck:
    n = len(ATTRIBUTES)
    columns = " ".join(f"c_rl[{k}]" for k in range(1, n + 1))
    after = [f"compute rl {group} rigid/local r {' '.join(ATTRIBUTES)}",
             "compute vz all rigid/local r vz",
             f"dump loc all local 30 bodies.local index {columns}",
             "dump_modify loc format float %.17g",
             "compute top all reduce max c_rl[6] c_rl[27] inputs local",
             "compute low all reduce min c_vz inputs local"]
    settings = dict(clumps=COLLIDING, box=(7.0, 7.0, 8.0), nsteps=300, every=30,
                    before=MOLECULES, body_thermo=False,
                    thermo=("temp", "c_top[1]", "c_top[2]", "c_low"), after=after)
    settings.update(kw)
    return Deck(fix=f"{style} molecule", **settings)


@pytest.mark.parametrize("style, group", [("rigid/small", "all"), ("rigid/nve/small", "c2")])
def test_body_attributes(style, group, tmp_path):
    both = run_both(local_deck(style, group).text(), tmp_path)
    assert_same(both)
    text = (tmp_path / "lammps" / "bodies.local").read_text()
    frames = text.split("ITEM: TIMESTEP")[1:]
    assert len(frames) == 11
    nrows = 3 if group == "all" else 1
    assert all(frame.split("ITEM: NUMBER OF ENTRIES\n")[1].split()[0] == str(nrows)
               for frame in frames)
    assert (tmp_path / "pylmp" / "bodies.local").read_text() == text


BAD = ["compute rl all rigid/local r",
       "compute rl all rigid/local r id bogus",
       "compute rl all rigid/local nosuch id",
       "compute rl all rigid/local g id"]


def test_bad_arguments(tmp_path):
    decks = [Deck(fix="rigid/small molecule", clumps=COLLIDING, box=(7.0, 7.0, 8.0), nsteps=0,
                  before=MOLECULES, body_thermo=False, thermo=("c_ts",),
                  after=[line]).text() for line in BAD]
    expected = lammps_errors(decks, tmp_path / "lammps")
    assert None not in expected
    got = [pylmp_error(deck, tmp_path / "pylmp" / str(k)) for k, deck in enumerate(decks)]
    assert list(zip(BAD, got)) == list(zip(BAD, expected))
