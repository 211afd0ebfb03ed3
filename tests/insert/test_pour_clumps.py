"""fix pour and fix deposit of molecules (clumps of spheres from a molecule template) insert
what LAMMPS inserts: ids, types, molecule IDs, positions (random orientations), velocities,
radii and masses to the last bit, the same counts (f_ID) and warnings; with fix rigid/small
the bodies then move as LAMMPS's do."""

from __future__ import annotations

from pathlib import Path

import pytest
from deposit_harness import assert_same_insertions, dump_lines
from error_decks import lammps_errors, pylmp_error

pytestmark = pytest.mark.lammps

FILES = {p.name: p.read_text() for p in (Path(__file__).parent / "files").iterdir()}
COLUMNS = "id type mol x y z vx vy vz radius mass"

HEAD_3D = """atom_style sphere
atom_modify map array
boundary p p f
comm_modify vel yes
fix prop all property/atom mol ghost yes
region reg block 0 20 0 20 0 30 units box
create_box 3 reg
timestep 0.001
fix g all gravity 1.0 vector 0 0 -1
molecule clump clump.mol
molecule mix clump.mol dimer.mol""".splitlines()

HEAD_2D = """dimension 2
atom_style sphere
atom_modify map array
boundary f fm p
comm_modify vel yes
fix prop all property/atom mol ghost yes
region reg block 0 100 0 50 -0.5 0.5 units box
create_box 1 reg
timestep 0.001
fix 2 all gravity 1.0 spherical 0.0 -180.0
molecule object vshape.mol""".splitlines()

TAIL = ["thermo 500", "thermo_style custom step atoms f_ins"]

CASES = {
    # the 2d example's pour, two insertions (the second among the first, nothing moves)
    "2d vshape": (HEAD_2D + ["region slab block 3.0 97.0 30 34.5 -0.5 0.5 units box",
                             "fix ins all pour 500 0 4767548 vol 0.8 10 region slab mol object"],
                  [1400]),
    # two templates by molfrac: LAMMPS counts the molecules by the size of the last one
    "3d molfrac": (HEAD_3D + ["region slab block 2 18 2 18 15 28 units box",
                              "fix ins all pour 200 0 8812 region slab mol mix molfrac 0.3 0.7 "
                              "vol 0.25 20"], [2000]),
    "3d cylinder id next": (HEAD_3D + ["region cyl cylinder z 10 10 7 12 28 units box",
                                       "fix ins all pour 60 0 991 region cyl mol clump "
                                       "vol 0.2 30 id next vel -0.5 0.5 -0.2 0.2 -1"], [1200]),
    "deposit 3d near": (HEAD_3D + ["region slab block 3 17 3 17 12 26 units box",
                                   "fix ins all deposit 12 0 40 5151 region slab mol mix "
                                   "near 3.0 vz -1 -0.5 units box attempt 30"], [480]),
    "deposit 3d orient local": (
        HEAD_3D + ["region slab block 3 17 3 17 12 26 units box",
                   "fix ins all deposit 10 0 50 42 region slab mol clump orient 0 1 1 "
                   "local 1.0 2.0 3.0 near 2.5 target 10 10 0 vz -1 -1 units box"], [500]),
    "3d rate dens ignored": (HEAD_3D + ["region slab block 2 18 2 18 10 16 units box",
                                        "fix ins all pour 40 0 4242 region slab mol clump "
                                        "vol 0.1 40 rate 0.8 dens 2 3"], [3000]),
    "deposit id next var rate": (
        HEAD_3D + ["create_atoms 1 single 10 10 1 units box", "set atom 1 mol 7",
                   "region slab block 3 17 3 17 12 20 units box",
                   "variable xx internal 0", "variable keep equal v_xx>8",
                   "fix ins all deposit 8 0 30 99 region slab mol mix id next var keep "
                   "set x xx near 2.5 rate 0.5 vx -0.2 0.2 units box"], [240]),
    "deposit 2d": (HEAD_2D + ["region slab block 5 95 20 40 -0.5 0.5 units box",
                              "fix ins all deposit 20 0 25 77 region slab mol object near 3.5 "
                              "vy -1 -0.5 units box"], [500]),
}


@pytest.mark.parametrize("name", CASES)
def test_clump_insertions_match_lammps(name, tmp_path):
    lines, runs = CASES[name]
    deck = lines + TAIL + dump_lines(sum(runs), columns=COLUMNS) + [f"run {n}" for n in runs]
    assert_same_insertions("\n".join(deck) + "\n", tmp_path, files=FILES)


def test_pair_cutoffs_cover_the_template_radii(inprocess):
    """fix pour's and fix deposit's radius of each type to come (the gran pair's cutoffs):
    the largest radius among the templates' atoms of that type (types offset by the fix's)."""
    run = inprocess(HEAD_3D + ["region slab block 2 18 2 18 15 28 units box",
                               "fix ins all pour 200 0 8812 region slab mol mix",
                               "fix dep all deposit 5 1 10 3 region slab mol mix"],
                    files=FILES)
    assert run.error is None
    pour, deposit = run.system.fixes[-2:]
    assert [pour.max_insert_radius(t) for t in (1, 2, 3)] == [0.6, 0.3, 0.0]
    assert [deposit.max_insert_radius(t) for t in (1, 2, 3)] == [0.0, 0.6, 0.3]


RIGID_2D = HEAD_2D + [
    "comm_modify vel yes cutoff 2.5",
    "neighbor 0.2 bin", "neigh_modify delay 0",
    "pair_style gran/hertz/history 4000.0 NULL 100.0 NULL 0.5 0", "pair_coeff * *",
    "fix xwalls all wall/gran hertz/history 4000.0 NULL 100.0 NULL 0 1 xplane 0 100",
    "fix ywalls all wall/gran hertz/history 4000.0 NULL 100.0 NULL 0 1 yplane 0 NULL",
    "fix 3 all rigid/small molecule mol object",
    "region slab block 3.0 97.0 30 34.5 -0.5 0.5 units box",
    "fix ins all pour 500 0 4767548 vol 0.8 10 region slab mol object rigid 3",
    "fix 4 all enforce2d",
    "compute 1 all erotate/sphere", "compute Tsphere all temp/sphere",
    "thermo_style custom step atoms ke c_1 vol",
    "thermo_modify lost ignore norm no temp Tsphere format float %.15g",
    "compute_modify Tsphere dynamic/dof yes", "thermo 100"]


def test_poured_rigid_clumps_fall_as_in_lammps(tmp_path):
    """in.pour.2d.molecule's first 700 steps: the clumps of the first insertion fall as rigid
    bodies; every atom and every thermo digit as LAMMPS's. (Not z and vz: LAMMPS's 2d rigid
    bodies keep them 0.0, pylmp's fix rigid/small leaves round-off of 1e-16 there.)"""
    deck = RIGID_2D + dump_lines(700, columns="id type mol x y vx vy omegaz") + ["run 700"]
    assert_same_insertions("\n".join(deck) + "\n", tmp_path, files=FILES)


def test_deposited_rigid_clumps_as_in_lammps(tmp_path):
    deck = HEAD_3D + [
        "comm_modify vel yes cutoff 3",
        "neighbor 0.3 bin", "neigh_modify delay 0",
        "pair_style gran/hooke/history 4000.0 NULL 100.0 NULL 0.5 0", "pair_coeff * *",
        "fix z all wall/gran hooke/history 4000.0 NULL 100.0 NULL 0.5 0 zplane 0.1 NULL",
        "fix rb all rigid/small molecule mol clump",
        "region slab block 3 17 3 17 12 26 units box",
        "fix ins all deposit 6 0 100 5151 region slab mol clump rigid rb near 3.0 "
        "vz -1 -0.5 units box",
        "thermo 100", "thermo_style custom step atoms ke f_ins",
        "thermo_modify format float %.15g",
    ] + dump_lines(600, columns="id type mol x y z vx vy vz") + ["run 600"]
    assert_same_insertions("\n".join(deck) + "\n", tmp_path, files=FILES)


POUR = "fix ins all pour 10 0 4767548 region slab"
BAD_POUR = [
    f"{POUR} mol nope",
    f"{POUR} mol",
    f"{POUR} molfrac 1",
    f"{POUR} mol two molfrac 0.5",
    f"{POUR} mol two molfrac 0.5 0.2",
    f"{POUR} mol two molfrac 0.5 0.5015",
    f"{POUR} mol object rigid",
    f"{POUR} mol object rigid 3\nrun 1",
    f"{POUR} mol object shake 3\nrun 1",
    f"{POUR} mol object rigid 3 shake 4",
    "fix ins all pour 10 2 4767548 region slab mol object",
    "fix ins all pour 10 -1 4767548 region slab mol object",
    f"fix 3 all nve/sphere\n{POUR} mol object rigid 3\nrun 1",
    f"fix 3 all nve/sphere\n{POUR} mol object shake 3\nrun 1",
    f"{POUR} mol object vol 0.0001 10\nrun 1",
]
DEPOSIT = "fix ins all deposit 10 0 100 4767548 region slab"
BAD_DEPOSIT = [
    f"{DEPOSIT} mol nope",
    f"{DEPOSIT} mol",
    f"{DEPOSIT} mol two molfrac 0.5",
    f"{DEPOSIT} mol object rigid 3\nrun 1",
    f"{DEPOSIT} mol object shake 3\nrun 1",
    f"{DEPOSIT} mol object rigid 3 shake 4",
    "fix ins all deposit 10 2 100 4767548 region slab mol object",
    f"fix 3 all nve/sphere\n{DEPOSIT} mol object rigid 3\nrun 1",
    f"fix 3 all nve/sphere\n{DEPOSIT} mol object shake 3\nrun 1",
    f"{DEPOSIT} mol object orient 1 0 0",
]


def test_bad_clump_insertions_get_lammps_errors(tmp_path):
    head = HEAD_2D + ["molecule two vshape.mol vshape.mol",
                      "region slab block 3.0 97.0 30 34.5 -0.5 0.5 units box"]
    decks = ["\n".join(head + [line]) + "\n" for line in BAD_POUR + BAD_DEPOSIT]
    root = tmp_path / "lammps"
    for k in range(len(decks)):
        for name, text in FILES.items():
            (root / f"deck{k}").mkdir(parents=True, exist_ok=True)
            (root / f"deck{k}" / name).write_text(text)
    expected = lammps_errors(decks, root)
    got = []
    for k, deck in enumerate(decks):
        workdir = tmp_path / f"pylmp{k}"
        workdir.mkdir()
        for name, text in FILES.items():
            (workdir / name).write_text(text)
        got.append(pylmp_error(deck, workdir))
    assert got == expected
    assert None not in expected
