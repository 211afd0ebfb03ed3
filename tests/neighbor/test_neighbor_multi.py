"""neighbor SKIN multi (and multi/old) against LAMMPS on polydisperse packs (radii 1:5): collections by type,
by neigh_modify collection/type and collection/interval, newton on and off, 2d and 3d,
comm_modify mode multi (per-collection ghost cutoffs, reduce/multi, cutoff/multi). The pair
order of multi's lists decides the order forces are summed, so per-atom x, v, omega, f and
torque are bit-identical only with multi's own bins, stencils and loop order; the ghost count,
neighbor count and the info block are LAMMPS's too."""

import re

import numpy as np
import pytest
from pair_harness import (
    Scene,
    in_process,
    lammps_frames,
    overlapping_pack,
    scaled_errors,
)

from pylmp.compare.testing import assert_agrees

pytestmark = pytest.mark.lammps

HERTZ = ["pair_style gran/hertz/history 8000.0 NULL 200.0 NULL 0.5 1", "pair_coeff * *",
         "fix 1 all nve/sphere"]
HOOKE = ["pair_style gran/hooke 2000.0 NULL 50.0 NULL 0.5 1", "pair_coeff * *",
         "fix 1 all nve/sphere"]


def scene(newton, dimension=3, boundary="p p p", ntypes=3, n=160, seed=3):
    """Grains of radii 0.1..0.5, typed by size (type 1 the smallest)."""
    periodic = [b == "p" for b in boundary.split()]
    x, rad, lo, hi = overlapping_pack(n, dimension, radius=(0.1, 0.5), seed=seed,
                                      periodic=periodic)
    s = Scene(x, rad, lo, hi, dimension=dimension, boundary=boundary, newton=newton,
              ntypes=ntypes, dt=2.0e-4)
    s.type = 1 + np.minimum((rad - 0.1) / 0.4 * ntypes, ntypes - 1).astype(int)
    return s


CASES = {
    "by type, newton on": (dict(newton=True), [], HERTZ),
    "by type, newton off, 2d, fixed y": (
        dict(newton=False, dimension=2, boundary="p f p"), [], HERTZ + ["fix 2 all enforce2d"]),
    "by type, newton on, 2d, exclusions": (
        dict(newton=True, dimension=2), ["neighbor 0.05 multi", "neigh_modify exclude type 1 3"],
        HERTZ + ["fix 2 all enforce2d"]),
    "collection/type, comm multi, newton off": (
        dict(newton=False), ["neigh_modify collection/type 2 1 2*3",
                             "comm_modify mode multi vel yes"], HOOKE),
    "collection/interval, comm multi reduce/multi, fixed z": (
        dict(newton=True, boundary="p p f"),
        ["neigh_modify collection/interval 3 0.4 0.7 1.0",
         "comm_modify mode multi vel yes reduce/multi"], HERTZ),
    "hybrid sub-styles on skip lists of a multi list, newton off": (
        dict(newton=False), ["comm_modify mode multi vel yes"],
        ["pair_style hybrid gran/hooke 2000.0 NULL 50.0 NULL 0.5 1 "
         "gran/hertz/history 8000.0 NULL 200.0 NULL 0.5 1", "pair_coeff * * gran/hooke",
         "pair_coeff 2 3 gran/hertz/history", "pair_coeff 3 3 gran/hertz/history",
         "fix 1 all nve/sphere"]),
    "multi/old, newton on": (dict(newton=True), ["neighbor 0.2 multi/old"], HERTZ),
    "multi/old, newton off, 2d": (dict(newton=False, dimension=2),
                                  ["neighbor 0.15 multi/old"], HOOKE + ["fix 2 all enforce2d"]),
    "comm multi cutoff/multi, binsize": (
        dict(newton=True), ["neigh_modify binsize 0.17", "comm_modify mode multi vel yes",
                            "comm_modify cutoff/multi 1*2 1.6"], HOOKE),
}


def info_block(text: str) -> str:
    lines = text.splitlines()
    start = next(k for k, line in enumerate(lines) if line.startswith("Neighbor list info"))
    end = next((k for k in range(start + 1, len(lines)) if not lines[k].startswith("  ")),
               len(lines))
    return "\n".join(lines[start:end])


def last(pattern, text):
    return int(re.findall(pattern, text)[-1])


def run_pylmp(s, frame0, commands, nsteps, every):
    lmp = in_process(s, frame0, every)
    for line in commands:
        lmp.command(line)
    lmp.run(nsteps)
    return lmp


@pytest.mark.parametrize("name", CASES)
def test_multi_matches_lammps_bit_for_bit(name, tmp_path):
    spec, settings, pair = CASES[name]
    s = scene(**spec)
    neighbor = [] if settings and settings[0].startswith("neighbor") else ["neighbor 0.2 multi"]
    commands = [*neighbor, *settings, *pair]
    ref, result = lammps_frames(s, commands, 0, tmp_path, 10, ("run 60",))
    lmp = run_pylmp(s, ref[0], commands, 60, 10)
    errors = scaled_errors(ref, lmp.schedule.frames)
    assert max(errors.values()) == 0.0, errors
    assert info_block(lmp.out.screen.getvalue()) == info_block(result.stdout)
    assert last(r"Neighbor list builds = (\d+)", result.stdout) == lmp.neighbor.ncalls > 3
    assert last(r"Nghost:\s+(\d+)", result.stdout) == lmp.neighbor.nghost
    assert last(r"Total # of neighbors = (\d+)", result.stdout) == \
        lmp.neighbor.total_neighbors()


def test_bin_lists_do_not_sum_in_multi_order(tmp_path):
    """The measurement behind multi's own pair order: the same contacts found through bin's
    lists are summed in another order, which shows in the last bits of the forces."""
    s = scene(True)
    ref, _ = lammps_frames(s, ["neighbor 0.2 multi", *HERTZ], 0, tmp_path, 10, ("run 10",))
    binned = run_pylmp(s, ref[0], ["neighbor 0.2 bin", *HERTZ], 10, 10)
    errors = scaled_errors(ref, binned.schedule.frames, steps=[0])
    assert 0.0 < errors["f"] < 1e-13, errors


def test_comm_multi_sends_fewer_ghosts(tmp_path):
    """In comm mode multi small grains are sent as ghosts only within their collection's
    reach: fewer ghosts than comm mode single, as LAMMPS counts them."""
    s = scene(True, boundary="p p p")
    counts = {}
    for mode in ("single", "multi"):
        comm = ("comm_modify mode multi vel yes reduce/multi" if mode == "multi"
                else "comm_modify vel yes")
        commands = ["neighbor 0.2 multi", comm, *HOOKE]
        ref, result = lammps_frames(s, commands, 0, tmp_path / mode, 1, ("run 0",))
        lmp = run_pylmp(s, ref[0], commands, 0, 1)
        counts[mode] = last(r"Nghost:\s+(\d+)", result.stdout)
        assert counts[mode] == lmp.neighbor.nghost
    assert counts["multi"] < counts["single"]


POUR = """atom_style sphere
boundary p p f
region box block 0 8 0 8 0 12
create_box 2 box
pair_style gran/hertz/history 100000 NULL 600 NULL 0.5 1
pair_coeff * *
neighbor 0.3 multi
neigh_modify collection/interval 2 0.7 1.2
comm_modify mode multi vel yes reduce/multi
timestep 0.001
fix grav all gravity 1.0 vector 0 0 -1
fix 1 all nve/sphere
fix wall all wall/gran hertz/history 100000 NULL 600 NULL 0.5 1 zplane 0 12
region ins block 0.5 7.5 0.5 7.5 6 11.5
fix ins all pour 150 1 4242 region ins diam range 0.3 1.1 dens 1 1
fix ins2 all pour 60 2 977 region ins diam one 0.4
compute_modify thermo_temp dynamic/dof yes
thermo_style custom step atoms ke press
thermo 500
run 5000
"""


def test_pouring_into_interval_collections_agrees(tmp_path):
    """fix pour adds grains of many sizes while lists are rebuilt: each new grain joins the
    collection of its diameter; every thermo digit (kinetic energy, pressure) agrees, and
    so does every printed line but pylmp's own contact-time advice (the info block's bins
    come from both pours' radii; the citation notice of neighbor multi)."""
    report = assert_agrees(POUR, tmp_path)
    differing = [d["pylmp"] for d in report["printed_lines"]["first"]]
    assert all(line.startswith(("Contact time", "WARNING: Timestep")) for line in differing), \
        differing
