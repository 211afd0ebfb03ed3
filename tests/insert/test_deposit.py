"""fix deposit of single atoms inserts what LAMMPS inserts: the same ids, positions and
velocities to the last bit (the dump files are compared as text at %.17g), the same counts in
thermo (f_ID), the same warnings; restart files carry its state as LAMMPS's do."""

from __future__ import annotations

import pytest
from deposit_harness import assert_same_insertions, dump_lines
from error_decks import lammps_errors, pylmp_error

pytestmark = pytest.mark.lammps

HEAD_3D = """atom_style sphere
boundary p p f
region box block 0 10 0 10 0 20 units box
create_box 2 box
timestep 0.005""".splitlines()

HEAD_2D = """dimension 2
atom_style sphere
boundary p f p
lattice sq 0.8
region box block 0 12 0 20 -0.5 0.5
create_box 1 box
timestep 0.005""".splitlines()

# a bed of atoms to deposit onto (global/local heights, near tests against existing atoms)
BED = ["region bed block 0 10 0 10 0 3 units box",
       "create_atoms 2 random 60 4411 bed"]

TAIL = ["thermo 10", "thermo_style custom step atoms f_d"]

CASES = {
    "near velocities attempt": (
        HEAD_3D + BED + ["region slab block 1 9 1 9 10 15 units box",
                         "fix d all deposit 30 1 5 12345 region slab near 1.0 vx -1 1 "
                         "vy -0.5 0.5 vz -2 -1 units box attempt 20"], [80]),
    "global": (HEAD_3D + BED + ["region slab block 0 10 0 10 12 18 units box",
                                "fix d all deposit 8 1 4 777 region slab global 1.0 2.0 "
                                "near 0.8 units box"], [40]),
    "local": (HEAD_3D + BED + ["region slab block 0 10 0 10 12 18 units box",
                               "fix d all deposit 25 1 4 778 region slab local 0.5 1.5 2.0 "
                               "near 0.9 units box"], [100]),
    "gaussian sphere target": (
        HEAD_3D + ["region ball sphere 5 5 12 3 units box",
                   "fix d all deposit 40 1 2 4242 region ball gaussian 5 5 12 1.5 "
                   "vz -1 -0.5 vx 0.1 0.3 target 5 5 0 near 0.5 units box"], [80]),
    "rate id next in two runs": (
        HEAD_3D + BED + ["region slab block 2 8 2 8 5 6 units box",
                         "fix d all deposit 50 1 3 991 region slab rate 0.5 id next near 0.3 "
                         "units box"], [37, 41]),
    "2d lattice units": (
        HEAD_2D + ["region slab block 1 11 12 16 -0.5 0.5",
                   "fix d all deposit 30 1 3 5151 region slab near 1.0 vx -0.5 0.5 "
                   "vy -1 0 rate 0.2 attempt 50"], [90]),
    "var and set": (
        HEAD_3D + ["region slab block 0 10 0 10 10 15 units box",
                   "variable xx internal 0.0", "variable zz internal 0.0",
                   "variable keep equal \"v_xx < 5.0 && v_zz > 12\"",
                   "fix d all deposit 20 1 2 3131 region slab var keep set x xx set z zz "
                   "near 1.0 units box"], [40]),
    "unsuccessful": (
        HEAD_3D + BED + ["region slab block 1 9 1 9 1 2 units box",
                         "fix d all deposit 30 1 2 5 region slab near 3.0 attempt 3 units box"],
        [20, 20]),
}


@pytest.mark.parametrize("name", CASES)
def test_deposit_matches_lammps(name, tmp_path):
    lines, runs = CASES[name]
    deck = lines + TAIL + dump_lines(sum(runs)) + [f"run {n}" for n in runs]
    assert_same_insertions("\n".join(deck) + "\n", tmp_path)


def test_deposited_atoms_fall_and_collide_as_in_lammps(tmp_path):
    """Deposits under gravity onto a Hookean bed: every atom's state and thermo after the
    run, the deposited ones moving (pair forces, walls, integration act on them)."""
    deck = HEAD_3D + BED + [
        "pair_style gran/hooke/history 2000.0 NULL 50.0 NULL 0.5 0",
        "pair_coeff * *",
        "neighbor 0.2 bin",
        "neigh_modify delay 0",
        "comm_modify vel yes",
        "timestep 0.001",
        "fix 1 all nve/sphere",
        "fix 2 all gravity 1.0 vector 0 0 -1",
        "fix w all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 0 zplane 0.0 NULL",
        "region slab block 1 9 1 9 8 12 units box",
        "fix d all deposit 20 1 10 2024 region slab near 1.2 vz -1 -1 units box",
        "thermo 20", "thermo_style custom step atoms ke f_d",
        "thermo_modify format float %.15g",
    ] + dump_lines(200, columns="id type x y z vx vy vz omegax omegay omegaz") + ["run 200"]
    assert_same_insertions("\n".join(deck) + "\n", tmp_path)


def test_restart_continues_the_schedule_and_the_random_stream(tmp_path):
    """write_restart mid-deposition, then read_restart and the same fix again: the
    continuation deposits what LAMMPS's does (FixDeposit::write_restart / restart)."""
    first = HEAD_3D + BED + [
        "region slab block 1 9 1 9 10 15 units box",
        "fix d all deposit 30 1 3 8080 region slab near 0.9 vz -1 0 units box",
        "run 31", "write_restart dep.restart"]
    second = ["read_restart dep.restart",
              "region slab block 1 9 1 9 10 15 units box",
              "fix d all deposit 30 1 3 8080 region slab near 0.9 vz -1 0 units box",
              ] + TAIL + dump_lines(40) + ["run 40"]
    deck = "\n".join(first + ["clear"] + second) + "\n"
    assert_same_insertions(deck, tmp_path)
    restart = (tmp_path / "lammps" / "dep.restart").read_bytes()
    assert (tmp_path / "pylmp" / "dep.restart").read_bytes() == restart


def test_restart_refuses_a_reset_timestep(tmp_path):
    deck = HEAD_3D + ["region slab block 1 9 1 9 10 15 units box",
                      "fix d all deposit 30 1 3 8080 region slab units box",
                      "run 5", "write_restart dep.restart", "clear",
                      "read_restart dep.restart", "reset_timestep 3",
                      "region slab block 1 9 1 9 10 15 units box",
                      "fix d all deposit 30 1 3 8080 region slab units box"]
    deck = "\n".join(deck) + "\n"
    assert pylmp_error(deck, tmp_path / "pylmp") == lammps_errors([deck], tmp_path)[0]
    assert pylmp_error(deck, tmp_path / "pylmp") == (
        "Must not reset timestep when restarting this fix")


DEPOSIT = "fix d all deposit 10 1 5 123"
BAD = [
    "fix d all deposit 10 1 5",
    f"{DEPOSIT}",
    "fix d all deposit 10 1 5 0 region slab",
    "fix d all deposit 10 3 5 12 region slab",
    "fix d all deposit 10 0 5 12 region slab",
    "fix d all deposit 10 x 5 12 region slab",
    f"{DEPOSIT} region nope",
    f"{DEPOSIT} region",
    f"{DEPOSIT} region slab foo",
    f"{DEPOSIT} region slab near",
    f"{DEPOSIT} region slab global 1",
    f"{DEPOSIT} region slab local 1 2",
    f"{DEPOSIT} region slab attempt 2.5",
    f"{DEPOSIT} region slab rate",
    f"{DEPOSIT} region slab vx 1",
    f"{DEPOSIT} region slab vz 1",
    f"{DEPOSIT} region slab id foo",
    f"{DEPOSIT} region slab units foo",
    f"{DEPOSIT} region slab gaussian 1 2 3",
    f"{DEPOSIT} region slab target 1 2",
    f"{DEPOSIT} region slab orient 0 0 0",
    f"{DEPOSIT} region slab orient 1 2",
    f"{DEPOSIT} region slab mol nope",
    f"{DEPOSIT} region slab molfrac 0.5 0.5",
    f"{DEPOSIT} region slab rigid r1",
    f"{DEPOSIT} region slab shake s1",
    f"{DEPOSIT} region slab var",
    f"{DEPOSIT} region slab set x",
    f"{DEPOSIT} region slab set w xx",
    f"{DEPOSIT} region slab var nope set x xx",
    f"{DEPOSIT} region slab var keep",
    f"{DEPOSIT} region slab set x xx",
    f"{DEPOSIT} region slab var xx set x xx",
    f"{DEPOSIT} region slab var keep set x keep",
    f"{DEPOSIT} region slab var keep set y nope",
    f"{DEPOSIT} region slab var keep set z keep",
    f"{DEPOSIT} region slab var av set x xx",
    f"{DEPOSIT} region big",
    f"{DEPOSIT} region out",
    f"{DEPOSIT} region moving",
    f"{DEPOSIT} region slab units lattice",
]
REGIONS = ["region slab block 1 9 1 9 10 15 units box",
           "region big block 1 9 1 9 10 25 units box",
           "region out block 1 9 1 9 10 15 units box side out",
           "variable dz equal 0.1*step",
           "region moving block 1 9 1 9 10 15 units box move NULL NULL v_dz",
           "variable xx internal 0.0", "variable keep equal v_xx<5", "variable av atom x"]


def test_bad_deposit_commands_get_lammps_errors(tmp_path):
    decks = ["\n".join(HEAD_3D + REGIONS + [line]) + "\n" for line in BAD]
    expected = lammps_errors(decks, tmp_path / "lammps")
    got = [pylmp_error(deck, tmp_path / f"pylmp{k}") for k, deck in enumerate(decks)]
    assert got == expected
    assert expected.count(None) == 3


def test_deposit_warns_once_per_run_of_a_near_setting_below_the_radii(tmp_path):
    deck = HEAD_3D + BED + ["region slab block 1 9 1 9 10 15 units box",
                            "fix d all deposit 3 1 5 12345 region slab near 0.7 units box",
                            ] + TAIL + dump_lines(10) + ["run 5", "run 5"]
    assert_same_insertions("\n".join(deck) + "\n", tmp_path)
