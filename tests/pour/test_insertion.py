"""fix pour inserts the same grains as LAMMPS: same ids, places, velocities, radii, masses
(compared exactly), the same schedule message and the same shortfall warnings."""

from __future__ import annotations

import numpy as np
import pytest
from inprocess import atom_table, lammps_pour, pylmp_pour

HEAD_3D = """atom_style sphere
boundary p p fm
comm_modify vel yes
region reg block -10 10 -10 10 -0.5 16 units box
create_box 1 reg
timestep 0.001
fix 2 all gravity 1.0 spherical 0.0 -180.0
region slab block -9.0 9.0 -9.0 9.0 10.0 15.0 units box""".splitlines()

HEAD_CYLINDER = """atom_style sphere
boundary p p f
comm_modify vel yes
region reg block -5 5 -5 5 0 12 units box
create_box 2 reg
timestep 0.001
fix 2 all gravity 2.0 vector 0 0 -1
region cyl cylinder z 0.5 -0.5 4.5 6.0 11.0 units box""".splitlines()

HEAD_2D = """dimension 2
atom_style sphere
boundary f fm p
comm_modify vel yes
region reg block 0 100 0 50 -0.5 0.5 units box
create_box 1 reg
timestep 0.001
fix 2 all gravity 1.0 spherical 0.0 -180.0
region slab block 1.0 99.0 30 34.5 -0.5 0.5 units box""".splitlines()

HEAD_POLY = """atom_style sphere
boundary p p fm
comm_modify vel yes
region reg block 0 8 0 8 0 10 units box
create_box 1 reg
timestep 0.002
fix 2 all gravity 1.0 spherical 0.0 -180.0
region slab block 0 8 0 8 6 9.5 units box""".splitlines()

CASES = {
    # in.pour's fix: the first insertion, then the second into the first (nothing moves)
    "in.pour": (HEAD_3D, "fix ins all pour 3000 1 300719 vol 0.13 50 region slab", 3163, ()),
    "in.pour two runs": (HEAD_3D, "fix ins all pour 3000 1 300719 vol 0.13 50 region slab",
                         5, (2, 3)),
    "cylinder range dens vel rate id-next": (
        HEAD_CYLINDER,
        "fix ins all pour 500 2 12345 vol 0.3 20 region cyl diam range 0.6 1.2 dens 1.0 3.0 "
        "vel -1 1 -0.5 0.5 -0.3 rate 0.5 id next", 1873, ()),
    "2d range": (HEAD_2D, "fix ins all pour 1000 1 4767548 vol 0.4 10 diam range 0.5 1.0 "
                 "region slab", 3001, ()),
    "poly": (HEAD_POLY, "fix ins all pour 300 1 777 vol 0.4 30 diam poly 3 0.5 0.3 1.0 0.5 "
             "0.8 0.2 region slab", 1, ()),
}


@pytest.mark.lammps
@pytest.mark.parametrize("name", CASES)
def test_insertions_match_lammps(name, tmp_path):
    head, pour, nsteps, runs = CASES[name]
    lines = head + [pour]
    frame, log = lammps_pour(lines, nsteps, tmp_path / "lammps", runs)
    lmp = pylmp_pour(lines, nsteps, runs)
    ours = atom_table(lmp.system)
    assert frame.columns == "id type x y z vx vy vz radius mass".split()
    assert ours.shape == frame.data.shape
    mismatch = np.argwhere(ours != frame.data)
    assert mismatch.size == 0, f"first differing (row, column): {mismatch[0]}"

    def notes(text):
        return [ln.split(" (")[0] for ln in text.splitlines()
                if ln.startswith(("Particle insertion", "WARNING: Fewer"))]

    assert notes(lmp.text()) == notes(log)


def test_max_insert_radius_counts_only_the_poured_type():
    lmp = pylmp_pour(HEAD_CYLINDER + [CASES["cylinder range dens vel rate id-next"][1]], 0)
    pour = lmp.system.fixes[-1]
    assert pour.max_insert_radius(2) == 0.6
    assert pour.max_insert_radius(1) == 0.0


def test_free_fall_velocity_and_schedule():
    """Closed form: a grain inserted at height z falls from the region top, vz = -sqrt(2 g
    (zhi - z)); insertions every round(sqrt(2 dz / g) / dt) steps."""
    lmp = pylmp_pour(HEAD_3D + ["fix ins all pour 3000 1 300719 vol 0.13 50 region slab"], 1)
    a = lmp.system.atoms
    assert a.n == 402
    assert np.allclose(a.v[:, 2], -np.sqrt(2.0 * 1.0 * (15.0 - a.x[:, 2])), rtol=0, atol=1e-13)
    assert np.all((a.x[:, 2] >= 10.0) & (a.x[:, 2] <= 15.0))
    pour = lmp.system.fixes[-1]
    assert pour.nfreq == round(np.sqrt(2 * 5.0 / 1.0) / 0.001)
    assert pour.next_reneighbor == 1 + pour.nfreq
    assert pour.compute_scalar() == 402.0


@pytest.mark.lammps
def test_first_insertion_through_both_engines(tmp_path):
    """in.pour's first step end to end (the CLI, integration, walls, dump): the same dump file,
    character for character, with the grains' state after step 1 at full precision."""
    from pylmp.compare.engines import run_lammps, run_pylmp

    deck = "\n".join(HEAD_3D + [
        "pair_style gran/hooke/history 2000.0 NULL 50.0 NULL 0.5 0",
        "pair_coeff * *",
        "neighbor 0.2 bin",
        "neigh_modify delay 0",
        "fix 1 all nve/sphere",
        "fix zlower all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 0 zplane 0.0 2000.0",
        "fix ins all pour 3000 1 300719 vol 0.13 50 region slab",
        "dump d all custom 1 first.dump id type x y z vx vy vz radius mass",
        "dump_modify d format float %.17g sort id",
        "run 2",
    ]) + "\n"
    run_lammps(deck, tmp_path / "lammps")
    ours = run_pylmp(deck, tmp_path / "pylmp")
    assert ours.returncode == 0, ours.stdout[-2000:] + ours.stderr[-2000:]
    expected = (tmp_path / "lammps" / "first.dump").read_text()
    assert expected.count("ITEM: TIMESTEP") == 3
    assert (tmp_path / "pylmp" / "first.dump").read_text() == expected
