"""neighbor multi's keywords (neigh_modify collection/type, collection/interval; comm_modify
mode multi, cutoff/multi, reduce/multi, group all) with bad and borderline arguments, run in
LAMMPS and pylmp in one batch: the same ERROR text, or the same printed lines (the neighbor
info block's lists among them)."""

import pytest
from setup_harness import lammps_runs, pylmp_run

pytestmark = pytest.mark.lammps

BASE = """atom_style sphere
region b block 0 6 0 6 0 6 units box
create_box 3 b
create_atoms 1 single 1 1 1 units box
create_atoms 2 single 3 3 3 units box
create_atoms 3 single 5 5 5 units box
set type 2 diameter 0.8
set type 3 diameter 0.6
"""
RUN = ("pair_style gran/hooke 2000 NULL 50 NULL 0.5 1\npair_coeff * *\n"
       "fix 1 all nve/sphere\ntimestep 0.001\nrun 0\n")
DECKS = {
    "type without multi": "neigh_modify collection/type 2 1 2*3",
    "interval without multi": "neigh_modify collection/interval 2 0.5 1",
    "type missing count": "neighbor 0.2 multi\nneigh_modify collection/type",
    "type short": "neighbor 0.2 multi\nneigh_modify collection/type 2 1",
    "type twice": "neighbor 0.2 multi\nneigh_modify collection/type 2 1,2 2*3",
    "type missing": "neighbor 0.2 multi\nneigh_modify collection/type 2 1 2",
    "type zero": "neighbor 0.2 multi\nneigh_modify collection/type 0",
    "type bad range": "neighbor 0.2 multi\nneigh_modify collection/type 2 1 2*5",
    "interval nonsequential": "neighbor 0.2 multi\nneigh_modify collection/interval 2 1.0 0.5",
    "interval short": "neighbor 0.2 multi\nneigh_modify collection/interval 3 1.0 2.0",
    "interval zero": "neighbor 0.2 multi\nneigh_modify collection/interval 0",
    "interval too small": "neighbor 0.2 multi\ncomm_modify vel yes\n"
                          "neigh_modify collection/interval 2 0.3 0.6\n" + RUN,
    "interval not a number": "neighbor 0.2 multi\nneigh_modify collection/interval 1 x",
    "comm multi with bin": "comm_modify mode multi",
    "comm multi then bin": "neighbor 0.2 multi\ncomm_modify mode multi vel yes\n"
                           "neighbor 0.2 bin\n" + RUN,
    "cutoff/multi in single mode": "neighbor 0.2 multi\ncomm_modify cutoff/multi 1 2.0",
    "cutoff/multi short": "neighbor 0.2 multi\ncomm_modify mode multi cutoff/multi 1",
    "cutoff/multi negative": "neighbor 0.2 multi\ncomm_modify mode multi cutoff/multi 1 -2",
    "cutoff/multi bad range": "neighbor 0.2 multi\ncomm_modify mode multi cutoff/multi 4 2",
    "cutoff/multi raises ghost cutoff": "neighbor 0.2 multi\n"
                                        "comm_modify mode multi cutoff/multi * 2.0 vel yes\n"
                                        + RUN,
    "cutoff/multi before the box": "NO_BOX neighbor 0.2 multi\ncomm_modify mode multi "
                                   "cutoff/multi 1 2.0",
    "reduce/multi in single mode": "neighbor 0.2 multi\ncomm_modify reduce/multi",
    "vel/multi": "neighbor 0.2 multi\ncomm_modify mode multi vel/multi",
    "group all": "comm_modify group all\nprint ok",
    "mode single again": "neighbor 0.2 multi\ncomm_modify mode multi\n"
                         "comm_modify mode single\nprint ok",
    "multi with binsize": "neighbor 0.2 multi\nneigh_modify binsize 0.2\ncomm_modify vel yes\n"
                          + RUN,
    "nsq with collections": "neighbor 0.2 nsq\nneigh_modify collection/type 1 *",
    "multi/old warns": "neighbor 0.2 multi/old\nprint ok",
    "full list of coord/atom with multi": "neighbor 0.2 multi\ncomm_modify vel yes\n"
                                          "compute c all coord/atom cutoff 0.5\n" + RUN,
    "full list of coord/atom with multi/old": "neighbor 0.2 multi/old\ncomm_modify vel yes\n"
                                              "compute c all coord/atom cutoff 0.5\n" + RUN,
}


def deck_text(name: str) -> str:
    deck = DECKS[name]
    if deck.startswith("NO_BOX "):
        return "atom_style sphere\n" + deck[len("NO_BOX "):] + "\n"
    return BASE + deck + "\n"


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    decks = {name: deck_text(name) for name in DECKS}
    return lammps_runs(decks, tmp_path_factory.mktemp("multi_errors"))


@pytest.mark.parametrize("name", DECKS)
def test_same_as_lammps(name, reference, tmp_path):
    ref = reference[name]
    got = pylmp_run(deck_text(name), tmp_path)
    assert got.error == ref.error
    if ref.error is None:
        starts = ("  ghost", "  binsize", "ok", "WARNING", "Please", "For more", "  (",
                  "      pair build", "      stencil", "      bin", "      attributes")
        wanted = [line for line in ref.lines
                  if "Neighbor list info" in line or line.startswith(starts)]
        shown = [line for line in got.lines
                 if "Neighbor list info" in line or line.startswith(starts)]
        assert shown == wanted
