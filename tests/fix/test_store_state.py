"""fix store/state against LAMMPS: atom attributes stored at definition (every keyword granular
atoms have, com yes), c_/v_/f_ inputs stored every N steps for a group, a fix defined between
runs, restart files that keep the values and give them back to the fix defined again; its ERROR
texts; the closed form (stored x minus current x is the displacement since definition)."""

import pytest
from error_decks import errors_as_lammps
from granular_pack import falling_pack

from pylmp.compare.testing import assert_agrees, run_both

SCENE = falling_pack() + "compute ke all ke/atom\n"
ORIG = ("x y z xu yu zu id type mass radius diameter vx vy vz omegaz ix iy iz xs ys zs "
        "xsu ysu zsu")
NORIG = len(ORIG.split())
# N a multiple of the thermo interval: LAMMPS's store/state never clears its computes'
# invoked flags itself (cfv_any is not set), so between outputs it would reuse the values
# of its previous call
DECK = SCENE + f"""variable drop atom z-f_orig[3]
fix orig all store/state 0 {ORIG}
fix every small store/state 5 c_ke v_drop zu f_orig[3] xu com yes
fix one all store/state 3 vz
thermo_style custom step ke
thermo_modify format float %.17g norm no
thermo 5
dump 1 all custom 10 first.dump id {" ".join(f"f_orig[{k}]" for k in range(1, NORIG + 1))} &
  f_every[1] f_every[2] f_every[3] f_every[4] f_every[5] f_one
dump_modify 1 format float %.17g sort id
run 40
fix later small store/state 0 fx tqz x
dump 2 all custom 10 later.dump id f_later[1] f_later[2] f_later[3] f_every[1]
dump_modify 2 format float %.17g sort id
run 20
write_restart kept.restart
"""
REREAD = """read_restart kept.restart
comm_modify vel yes
fix orig all store/state 0 {ORIG}
fix later small store/state 0 fx tqz x
dump 3 all custom 1 reread.dump id f_orig[1] f_orig[7] f_orig[15] f_later[1] f_later[3]
dump_modify 3 format float %.17g sort id
run 0
""".replace("{ORIG}", ORIG)

pytestmark = pytest.mark.lammps


def test_store_state_matches_lammps(tmp_path):
    """Dumps identical; then each engine reads LAMMPS's restart file, and pylmp its own too,
    and the fixes defined again get back the same values."""
    assert_agrees(DECK, tmp_path / "run", rtol=0.0)
    dumps = []
    for writer in ("lammps", "pylmp"):
        kept = tmp_path / "run" / writer / "kept.restart"
        lammps_run, pylmp_run = run_both(REREAD, tmp_path / f"from_{writer}", files=[kept])
        assert "Resetting peratom fix info from restart file" in pylmp_run.stdout
        for run in (lammps_run, pylmp_run):
            dumps.append((run.workdir / "reread.dump").read_text())
    assert len(set(dumps)) == 1


ERRORS = [
    "fix 4 all store/state 0", "fix 4 all store/state -1 x", "fix 4 all store/state 0 x bogus",
    "fix 4 all store/state 0 bogus", "fix 4 all store/state 0 x com",
    "fix 4 all store/state 0 x com maybe", "fix 4 all store/state 0 c_foo",
    "fix 4 all store/state 0 x c_foo[", "fix 4 all store/state 0 x c_foo[*]",
    "fix 4 all store/state 0 x c_foo[1][2]", "fix 4 all store/state 0 x c_",
    "fix 4 all store/state 0 d_foo", "fix 4 all store/state 0 i2_foo[1]",
    "fix 4 all store/state 0 mol", "fix 4 all store/state 0 q", "fix 4 all store/state 0 mux",
    "fix 4 all store/state 0 angmomz", "fix 4 all store/state 0 f_1",
    "fix 4 all store/state 0 f_4", "fix 4 all store/state 0 v_foo",
    "variable e equal 1\nfix 4 all store/state 0 v_e",
    "fix 4 all store/state 0 c_ke[1]", "compute p all property/atom x y\n"
    "fix 4 all store/state 0 c_p", "compute p all property/atom x y\n"
    "fix 4 all store/state 0 c_p[3]", "compute t all temp\nfix 4 all store/state 0 c_t",
    "fix p all property/atom d_dd i_ii d2_da 2\nfix 4 all store/state 0 d_ii",
    "fix p all property/atom d_dd i_ii d2_da 2\nfix 4 all store/state 0 i_dd",
    "fix p all property/atom d_dd i_ii d2_da 2\nfix 4 all store/state 0 d_da",
    "fix p all property/atom d_dd i_ii d2_da 2\nfix 4 all store/state 0 d2_da[3]",
    "fix p all property/atom d_dd i_ii d2_da 2\nfix 4 all store/state 0 d_dd[1]",
    "fix a all ave/atom 1 2 4 vx\nfix 4 all store/state 3 f_a",
    "fix 4 all store/state 5 c_ke\nuncompute ke",
]
lammps_messages, test_store_state_errors_as_lammps = errors_as_lammps(SCENE, ERRORS, "\nrun 0\n")


def test_stored_positions_give_the_displacement(inprocess):
    """Stored at definition and never again (N = 0), the values travel with their atoms:
    z minus the stored z is how far each grain fell, and the stored ids are the atoms'."""
    run = inprocess(SCENE + "fix s all store/state 0 z id\n")
    atoms = run.atoms
    start = dict(zip(atoms.id[: atoms.n].tolist(), atoms.x[: atoms.n, 2].tolist()))
    run.lmp.command("run 30")
    stored = run.system.find_fix("s").compute_peratom()
    assert (stored[:, 1] == atoms.id[: atoms.n]).all()
    assert stored[:, 0].tolist() == [start[i] for i in atoms.id[: atoms.n].tolist()]
    assert (atoms.x[: atoms.n, 2] - stored[:, 0]).min() < 0.0
