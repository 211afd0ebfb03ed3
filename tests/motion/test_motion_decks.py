"""Whole decks through ``lmp`` and ``python -m pylmp``: granular grains in a periodic box with
fix move wiggling, rotating and sliding groups through the periodic boundaries (remap_near,
image flags, the per-atom original positions f_ID[1..3]), a fix move defined after a first run
(its time origin), fix viscous and fix momentum beside them, compute temp/sphere as the thermo
temperature. Thermo digits and dumps must agree (scaled error <= 1e-10)."""

import pytest
from setup_harness import lammps_runs, pylmp_run

from pylmp.compare.engines import run_pylmp
from pylmp.compare.testing import assert_agrees

pytestmark = pytest.mark.lammps

HEAD = """units lj
atom_style sphere
boundary p p f
comm_modify vel yes
lattice sc 1.0
region box block 0 6 0 6 0 6
create_box 2 box
region lower block INF INF INF INF 0.5 2.5
create_atoms 1 region lower
region upper block INF INF INF INF 3 5.5
create_atoms 2 region upper
set type 1 diameter 0.9
set type 2 diameter 0.8
velocity all create 0.5 4928 loop geom
pair_style gran/hooke/history 2000.0 NULL 50.0 NULL 0.5 1
pair_coeff * *
timestep 0.002
group bottom type 1
group top type 2
region slab block 0 3 INF INF INF INF
group slab region slab
"""


def test_moving_groups_through_periodic_box(tmp_path):
    deck = HEAD + """
fix walls all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 1 zplane 0 6
fix integrate top nve/sphere
fix shake bottom move wiggle 0.3 0.2 NULL 0.05 units box
fix drag top viscous 0.2 scale 2 1.5
fix zero top momentum 5 linear 1 1 0 angular rescale
compute ts all temp/sphere
thermo_modify temp ts
thermo_style custom step temp c_ts[1] c_ts[4] ke pe
thermo 20
dump d all custom 20 grains.dump id x y z vx vy vz omegax omegay omegaz ix iy iz
dump_modify d format float %.17g sort id
dump o bottom custom 20 origins.dump id f_shake[1] f_shake[2] f_shake[3]
dump_modify o format float %.17g sort id
run 60
undump o
unfix shake
fix spin bottom move rotate 3 3 1 0 0 1 0.4
run 60
unfix spin
fix slide bottom move linear 20.0 -15.0 0.0
run 60
fix slide bottom move wiggle 0.1 0.2 0.0 0.07
run 30
"""
    assert_agrees(deck, tmp_path)


def test_variable_and_transrot_moves(tmp_path):
    deck = HEAD + """
variable dx equal 0.2*sin(0.5*step*dt)
variable vy equal 3.0
fix walls all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 1 zplane 0 6
fix integrate top nve/sphere
fix carry bottom move variable v_dx NULL NULL NULL v_vy NULL
compute ts top temp/sphere dof rotate
thermo_style custom step c_ts ke
thermo 20
dump d all custom 20 grains.dump id x y z vx vy vz omegax omegay omegaz ix iy iz
dump_modify d format float %.17g sort id
run 60
unfix carry
fix turn bottom move transrot 20.0 10.0 0.0 3 3 1 0 0 1 0.5 units lattice
run 60
"""
    assert_agrees(deck, tmp_path)


def test_timestep_reset_after_a_run_is_refused(tmp_path):
    deck = HEAD + "fix m all move linear 1 0 0\nrun 0\ntimestep 0.01\n"
    before = HEAD + "fix m all move linear 1 0 0\ntimestep 0.01\nrun 0\n"
    ref = lammps_runs({"after": deck, "before": before}, tmp_path)
    assert ref["after"].error == "Resetting timestep size is not allowed with fix move"
    assert pylmp_run(deck, tmp_path / "after").error == ref["after"].error
    assert ref["before"].error is None and pylmp_run(before, tmp_path / "before").error is None


def test_temp_sphere_drives_velocity_and_thermo(tmp_path):
    """velocity create/scale through temp/sphere (translation and spin counted), the thermo
    temperature from it, 2d discs."""
    deck = """units lj
dimension 2
atom_style sphere
boundary p p p
comm_modify vel yes
lattice sq 0.8
region box block 0 8 0 8 -0.5 0.5
create_box 1 box
create_atoms 1 box
set type 1 diameter 1.0
set type 1 mass 1.0
pair_style gran/hertz/history 2000.0 NULL 50.0 NULL 0.5 1
pair_coeff * *
compute ts all temp/sphere
compute tr all temp/sphere dof rotate
velocity all create 1.5 3487 loop geom temp ts
velocity all scale 1.2 temp ts
thermo_modify temp ts
thermo_style custom step temp c_tr c_ts[3] ke
thermo 25
fix 1 all nve/sphere disc
fix 2 all enforce2d
run 100
"""
    assert_agrees(deck, tmp_path)


@pytest.mark.parametrize("move", ["linear 2.0 1.0 0.0", "wiggle 0.2 0.1 NULL 0.03",
                                  "transrot 1.0 0.5 0.0 3 3 3 0 0 1 2.0"])
def test_atoms_created_after_the_fix_move_back_to_its_time_origin(move, tmp_path):
    """FixMove::set_arrays: an atom created after the fix gets the origin it would have had
    (atoms created between runs belong to group all only when it is made)."""
    deck = HEAD + f"""
fix walls all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 1 zplane 0 6
fix m all move {move}
run 20
create_atoms 1 single 2.5 2.5 1.5 units box
create_atoms 2 single 2.5 2.5 4.5 units box
dump o all custom 10 origins.dump id x y z vx vy vz f_m[1] f_m[2] f_m[3]
dump_modify o format float %.17g sort id
run 20
"""
    assert_agrees(deck, tmp_path)


def test_atoms_added_to_a_variable_move_are_refused(tmp_path):
    deck = HEAD + """variable dx equal 0.1*step
fix carry all move variable v_dx NULL NULL NULL NULL NULL
run 5
create_atoms 1 single 2.5 2.5 1.5 units box
run 5
"""
    ref = lammps_runs({"added": deck}, tmp_path)["added"]
    assert ref.error is not None
    assert pylmp_run(deck, tmp_path / "pylmp").error == ref.error


def test_poured_grains_get_origins_on_their_insertion_step(tmp_path):
    """fix pour inserts grains in pre_exchange; a fix move on their group gives them the origin
    LAMMPS's set_arrays gives at insertion (backed up along the motion)."""
    deck = """units lj
atom_style sphere
boundary p p f
comm_modify vel yes
region box block 0 10 0 10 0 10
create_box 1 box
pair_style gran/hooke/history 2000.0 NULL 50.0 NULL 0.5 1
pair_coeff * *
timestep 0.001
region slab block 1 9 1 9 6 9
fix g all gravity 1.0 vector 0 0 -1
fix ins all pour 20 1 4767548 vol 0.2 10 diam one 0.8 region slab
fix m all move wiggle 0.05 0.1 NULL 0.3 units box
fix walls all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 1 zplane 0 10
dump o all custom 50 origins.dump id x y z vx vy vz f_m[1] f_m[2] f_m[3]
dump_modify o format float %.17g sort id
thermo 50
run 150
"""
    assert_agrees(deck, tmp_path)


def test_move_state_survives_a_restart(tmp_path):
    """write_restart keeps the time origin and the original positions; the fix defined again
    after read_restart takes them (Resetting ... fix info lines) and moves on exactly as the
    same two runs without the restart in between.

    This is checked within pylmp: LAMMPS's own continuation of this deck after clear and
    read_restart is not repeatable (the same lmp on the same deck wrote two different dumps
    over six runs, pylmp always the same one), so it cannot be the reference here."""
    # the pair keeps no history: after clear and read_restart its history goes unused (the
    # "Unused restart file" lines), as in LAMMPS, which a straight run would not lose
    first = HEAD.replace("pair_style gran/hooke/history", "pair_style gran/hooke") + """
fix walls all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 1 zplane 0 6
fix integrate top nve/sphere
fix m bottom move wiggle 0.2 0.1 NULL 0.05 units box
run 30
"""
    second = """
dump d all custom 10 grains.dump id x y z vx vy vz ix iy iz
dump_modify d format float %.17g sort id
run 30
"""
    restarted = first + """write_restart moved.restart
clear
read_restart moved.restart
comm_modify vel yes
fix walls all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 1 zplane 0 6
fix integrate top nve/sphere
fix m bottom move wiggle 0.2 0.1 NULL 0.05 units box
""" + second
    ours = run_pylmp(restarted, tmp_path / "restarted")
    straight = run_pylmp(first + second, tmp_path / "straight")
    assert ours.returncode == straight.returncode == 0, ours.stdout[-2000:]
    assert "Resetting peratom fix info from restart file:" in ours.stdout
    dump = (ours.workdir / "grains.dump").read_text()
    assert dump.count("ITEM: TIMESTEP") == 4
    assert dump == (straight.workdir / "grains.dump").read_text()
