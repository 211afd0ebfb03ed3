"""A restart file read and written again, against LAMMPS (gran/hooke/history, newton on and
off).

LAMMPS pours a pile onto a wall/gran floor and writes ``end.restart``; each engine then reads
that file and writes it again at once (FixNeighHistory is re-created at the first init and
takes its partners from ``atom->extra``; its ``maxsize_restart`` comes from ``maxpartner``),
and again after a short run. The pour tests in test_restart_runs.py write and continue with
``newton off`` and re-state the pair and settings, so they never wrote a file straight from one
just read.

LAMMPS's FixNeighHistory::write_restart runs pre_exchange on the pair's list before packing:
with no list built since read_restart every atom's partner count is zeroed, so the file
carries no shear history (maximum size 2) and the run after it starts without any; after the
run, write_restart's borders has renumbered some ghosts and the list's pairs with them are
filed under the atoms that now hold those rows (partner IDs and the maximum size change).
After delete_atoms the list's rows are stale too; the partners write_restart files are the
ones the next run starts from (its setup does not call pre_exchange). pylmp used to write
back the partners it had read, and to file pairs by atom ID.
"""

import pytest

from pylmp.compare.engines import run_lammps, run_pylmp

pytestmark = pytest.mark.lammps

POUR = """atom_style	sphere
boundary	p p fm
newton		{newton}
comm_modify	vel yes
region		reg block -3 3 -3 3 -0.5 12 units box
create_box	1 reg
neighbor	0.2 bin
neigh_modify	delay 0
timestep	0.001
{pair}
fix		2 all gravity 1.0 spherical 0.0 -180.0
fix		1 all nve/sphere
fix		zlower all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 0 zplane 0.0 2000.0
region		slab block -2.5 2.5 -2.5 2.5 3.0 11.0 units box
fix		ins all pour 200 1 5189 vol 0.4 50 diam range 0.5 1.0 region slab
run		3000
write_restart	end.restart
"""

REREAD = """read_restart	{source}
newton		{newton}
neighbor	0.2 bin
neigh_modify	delay 0
fix		2 all gravity 1.0 chute 26.0
fix		1 all nve/sphere
fix		zlower all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 0 zplane 0.0 2000.0
write_restart	again.restart
thermo_style	custom step atoms ke vol
thermo_modify	format float %20.15g
thermo		100
run		200
write_restart	after.restart
region		hole block -1 1 -1 1 INF INF units box
delete_atoms	region hole
write_restart	deleted.restart
run		100
write_restart	last.restart
"""


HOOKE = "pair_style	gran/hooke/history 2000.0 NULL 50.0 NULL 0.5 0\npair_coeff	* *"
CASES = {"hooke-newton-on": (HOOKE, "on"), "hooke-newton-off": (HOOKE, "off")}


@pytest.fixture(scope="module", params=sorted(CASES))
def reread(tmp_path_factory, request):
    pair, newton = CASES[request.param]
    root = tmp_path_factory.mktemp("restart_reread")
    runs = [run_lammps(POUR.format(pair=pair, newton=newton), root / "source")]
    deck = REREAD.format(source=root / "source" / "end.restart", newton=newton)
    runs += [run_lammps(deck, root / "lammps"), run_pylmp(deck, root / "pylmp")]
    for run in runs:
        assert run.returncode == 0, run.stdout[-2000:]
    return root, runs[1], runs[2]


@pytest.mark.parametrize("name", ["again.restart", "after.restart", "deleted.restart",
                                  "last.restart"])
def test_rewritten_file_byte_identical(reread, name):
    root, _, _ = reread
    ours = (root / "pylmp" / name).read_bytes()
    theirs = (root / "lammps" / name).read_bytes()
    assert ours == theirs


def test_history_dropped_and_run_agrees(reread):
    root, theirs, ours = reread
    # the NEIGH_HISTORY record's maximum size per atom: (3 + 1) * 0 partners + 2
    data = (root / "lammps" / "again.restart").read_bytes()
    record = data.index(b"NEIGH_HISTORY\x00", data.index(b"NEIGH_HISTORY\x00") + 1)
    assert int.from_bytes(data[record + 14:record + 18], "little") == 2
    assert ours.thermo() == theirs.thermo()
    assert len(ours.thermo()) == 5
