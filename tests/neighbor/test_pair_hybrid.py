"""pair_style hybrid and hybrid/overlay over gran/hooke, gran/hooke/history and
gran/hertz/history against LAMMPS: each sub-style on its own list (the master list when it
covers every type pair, else a skip list in the master list's order), its own shear history,
forces summed sub-style by sub-style with ghost forces returned once. Per-atom forces, torques
and the trajectory are bit-identical; the neighbor info block (skip lists and their parents)
is LAMMPS's; bad pair_style/pair_coeff arguments fail with LAMMPS's ERROR text."""

import re

import numpy as np
import pytest
from pair_harness import (
    Scene,
    in_process,
    lammps_error,
    lammps_frames,
    overlapping_pack,
    pylmp_error,
    scaled_errors,
)

from pylmp.compare.testing import assert_agrees

pytestmark = pytest.mark.lammps

HOOKE = "gran/hooke 2000.0 NULL 50.0 NULL 0.5 1"
HISTORY = "gran/hooke/history 2000.0 NULL 50.0 NULL 0.5 1"
HERTZ = "gran/hertz/history 8000.0 NULL 200.0 NULL 0.5 1"


def scene(newton, dimension=3, boundary="p p p", ntypes=3, n=120, seed=4):
    periodic = [b == "p" for b in boundary.split()]
    x, rad, lo, hi = overlapping_pack(n, dimension, radius=(0.2, 0.6), seed=seed,
                                      periodic=periodic)
    return Scene(x, rad, lo, hi, dimension=dimension, boundary=boundary, newton=newton,
                 ntypes=ntypes, dt=4.0e-4)


CASES = {
    # one sub-style over every pair: its list is the master list (in.granregion.box's form)
    "one sub-style, newton on": (True, [f"pair_style hybrid {HOOKE}", "pair_coeff * * gran/hooke"]),
    "one history sub-style, newton off": (
        False, [f"pair_style hybrid {HISTORY}", "pair_coeff * * gran/hooke/history"]),
    # per-type-pair sub-styles: skip lists, each history sub-style keeping its own history
    "history and hertz by type pair, newton on": (
        True, [f"pair_style hybrid {HISTORY} {HERTZ}", "pair_coeff * * gran/hooke/history",
               "pair_coeff 2 3 gran/hertz/history", "pair_coeff 3 3 gran/hertz/history"]),
    "hooke and history, newton off": (
        False, [f"pair_style hybrid {HOOKE} {HISTORY}", "pair_coeff * * gran/hooke",
                "pair_coeff 1 3 gran/hooke/history", "pair_coeff 2 2 gran/hooke/history"]),
    "mixing an unset pair, none": (
        True, [f"pair_style hybrid {HOOKE} {HERTZ}", "pair_coeff 1 1 gran/hooke",
               "pair_coeff 2 2 gran/hooke", "pair_coeff 3 3 gran/hertz/history",
               "pair_coeff 1 3 gran/hertz/history", "pair_coeff 2 3 none"]),
    "hooke twice everywhere: a copy list": (
        True, [f"pair_style hybrid/overlay {HOOKE} gran/hooke 1000.0 NULL 20.0 NULL 0.3 1",
               "pair_coeff * * gran/hooke 1", "pair_coeff * * gran/hooke 2"]),
    "a sub-style listed twice": (
        False, [f"pair_style hybrid {HISTORY} gran/hooke/history 3000.0 NULL 20.0 NULL 0.3 1",
                "pair_coeff * * gran/hooke/history 1", "pair_coeff 3 3 gran/hooke/history 2"]),
    "overlay: hooke everywhere, hertz on top for 2-3": (
        True, [f"pair_style hybrid/overlay {HOOKE} {HERTZ}", "pair_coeff * * gran/hooke",
               "pair_coeff 2 3 gran/hertz/history"]),
    # LAMMPS makes the first list a copy of the second; the first sub-style's history fix
    # clears the shared history bits, so the second forgets its contacts at each build
    "overlay: two history styles everywhere, 2d": (
        False, [f"pair_style hybrid/overlay {HISTORY} {HERTZ}",
                "pair_coeff * * gran/hooke/history", "pair_coeff * * gran/hertz/history"]),
}


def info_block(text: str) -> str:
    lines = text.splitlines()
    start = next(k for k, line in enumerate(lines) if line.startswith("Neighbor list info"))
    end = next((k for k in range(start + 1, len(lines)) if not lines[k].startswith("  ")),
               len(lines))
    return "\n".join(lines[start:end])


@pytest.mark.parametrize("name", CASES)
def test_hybrid_matches_lammps_bit_for_bit(name, tmp_path):
    newton, pair_lines = CASES[name]
    two_d = "2d" in name
    s = scene(newton, dimension=2 if two_d else 3)
    commands = ["neighbor 0.01 bin", *pair_lines, "fix 1 all nve/sphere"]
    if two_d:
        commands.append("fix 2 all enforce2d")
    script = ("run 50", "run 30")
    ref, result = lammps_frames(s, commands, 0, tmp_path, 10, script)
    lmp = in_process(s, ref[0], 10)
    for line in commands:
        lmp.command(line)
    lmp.run(50)
    lmp.run(30)
    errors = scaled_errors(ref, lmp.schedule.frames)
    assert max(errors.values()) == 0.0, errors
    assert info_block(lmp.out.screen.getvalue()) == info_block(result.stdout)
    builds = [int(b) for b in re.findall(r"Neighbor list builds = (\d+)", result.stdout)]
    assert builds[-1] == lmp.neighbor.ncalls > 2
    # the run summary counts the first list that is no skip list (none: 0)
    neighbors = [int(b) for b in re.findall(r"Total # of neighbors = (\d+)", result.stdout)]
    assert neighbors[-1] == lmp.neighbor.total_neighbors()


def test_skip_list_keeps_the_master_order(tmp_path):
    """A sub-style's skip list is the master list with other type pairs dropped, in order."""
    s = scene(True)
    commands = ["neighbor 0.01 bin", f"pair_style hybrid {HOOKE} {HISTORY}",
                "pair_coeff * * gran/hooke", "pair_coeff 1 2 gran/hooke/history",
                "fix 1 all nve/sphere"]
    ref, _ = lammps_frames(s, commands, 0, tmp_path)
    lmp = in_process(s, ref[0])
    for line in commands:
        lmp.command(line)
    lmp.run(0)
    master = lmp.neighbor.list
    pair = lmp.system.pair
    hooke, history = pair.sublists(master)
    ti = np.repeat(master.type[: master.nlocal], np.diff(master.first))
    tj = master.type[master.jlist]
    cross = ((ti == 1) & (tj == 2)) | ((ti == 2) & (tj == 1))
    assert np.array_equal(history.jlist, master.jlist[cross])
    assert np.array_equal(hooke.jlist, master.jlist[~cross])
    assert history.npairs + hooke.npairs == master.npairs > 0


ERRORS = {
    "no sub-style": ["pair_style hybrid"],
    "hybrid in hybrid": ["pair_style hybrid hybrid"],
    "hybrid/overlay in hybrid": ["pair_style hybrid hybrid/overlay"],
    "hybrid in hybrid/overlay": ["pair_style hybrid/overlay hybrid"],
    "none as the first sub-style": ["pair_style hybrid none"],
    "re-issued pair_style drops the coefficients": [
        f"pair_style hybrid {HOOKE}", "pair_coeff * * gran/hooke", f"pair_style hybrid {HOOKE}",
        "run 0"],
    "bad sub-style settings": ["pair_style hybrid gran/hooke 1 2"],
    "unknown sub-style": ["pair_style hybrid foo 1 2"],
    "pair_coeff without sub-style": [f"pair_style hybrid {HOOKE}", "pair_coeff * *"],
    "pair_coeff with an unknown sub-style": [f"pair_style hybrid {HOOKE}",
                                             "pair_coeff * * foo"],
    "pair_coeff with extra args": [f"pair_style hybrid {HOOKE}", "pair_coeff * * gran/hooke 1"],
    "index not a number": [f"pair_style hybrid {HOOKE} {HOOKE}", "pair_coeff * * gran/hooke x"],
    "index out of range": [f"pair_style hybrid {HOOKE} {HOOKE}", "pair_coeff * * gran/hooke 3"],
    "sub-style unused": [f"pair_style hybrid {HOOKE} {HISTORY}", "pair_coeff * * gran/hooke",
                         "run 0"],
    "only none": [f"pair_style hybrid/overlay {HOOKE}", "pair_coeff * * none", "run 0"],
    "three identical lists": [f"pair_style hybrid/overlay {HOOKE} {HOOKE} {HOOKE}",
                              "pair_coeff * * gran/hooke 1", "pair_coeff * * gran/hooke 2",
                              "pair_coeff * * gran/hooke 3", "run 0"],
    "unset pair that cannot mix": [f"pair_style hybrid {HOOKE} {HISTORY}",
                                   "pair_coeff 1 1 gran/hooke", "pair_coeff 3 3 gran/hooke",
                                   "pair_coeff 2 2 gran/hooke/history", "run 0"],
}


@pytest.mark.parametrize("name", ERRORS)
def test_errors_as_lammps(name, tmp_path):
    s = scene(True, n=10)
    expected = lammps_error(tmp_path, s, ERRORS[name])
    got = pylmp_error(s, ERRORS[name])
    assert got.splitlines()[0] == expected.splitlines()[0]


STRESS = """atom_style sphere
boundary p p p
comm_modify vel yes
region b block 0 6 0 6 0 6 units box
create_box 3 b
create_atoms 1 random 90 1234 NULL units box overlap 0.3
set type 1 diameter 0.5
set atom 30*60 type 2
set atom 61*90 type 3
set type 2 diameter 0.8
set type 3 diameter 0.6
velocity all create 1.0 77
pair_style hybrid gran/hooke 2000 NULL 50 NULL 0.5 1 gran/hertz/history 2000 NULL 50 NULL 0.5 1
pair_coeff * * gran/hooke
pair_coeff 2 3 gran/hertz/history
fix 1 all nve/sphere
timestep 0.0005
compute s all stress/atom NULL pair
compute r all reduce sum c_s[1] c_s[2] c_s[4]
thermo_style custom step ke press c_r[1] c_r[2] c_r[3]
thermo 20
run 100
"""


def test_per_atom_virial_is_the_sub_styles_sum(tmp_path):
    """compute stress/atom with hybrid: each sub-style tallies its own pairs' per-atom virial,
    hybrid adds them up; every thermo digit of their sums agrees with LAMMPS."""
    assert_agrees(STRESS, tmp_path)
