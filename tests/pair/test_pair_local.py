"""compute pair/local (dist, dx..dz, eng, force, fx..fz, p1..p10) against LAMMPS's dump local
of the same compute, row by row (pair IDs from compute property/local), after 60 steps with
rebuilds, for each granular style, both cutoff kinds and newton on/off; and its errors."""

from pathlib import Path

import numpy as np
import pytest
from pair_harness import (
    STYLE_ARGS,
    Scene,
    in_process,
    lammps_error,
    lammps_frames,
    overlapping_pack,
    pair_commands,
    pylmp_error,
)

pytestmark = pytest.mark.lammps

VALUES = "dist dx dy dz eng force fx fy fz p1 p2 p3 p4 p5 p6 p7 p8 p9 p10"


def read_local(path: Path) -> np.ndarray:
    text = path.read_text().split("ITEM: ENTRIES")[-1].split("\n", 1)[1]
    return np.loadtxt(text.splitlines(), ndmin=2)


def local_rows_match_lammps(scene, commands, values, cutoff, nsteps, tmp_path):
    """compute pair/local ``values`` after ``nsteps``: pylmp's rows against LAMMPS's dump
    local (pair IDs from compute property/local) to 1e-12 of each column's scale; returns
    pylmp's rows."""
    compute = f"compute pl all pair/local {values} cutoff {cutoff}"
    ref, _ = lammps_frames(scene, commands + [
        compute, f"compute ids all property/local patom1 patom2 cutoff {cutoff}",
        f"dump l all local {nsteps} pairs.dump c_ids[1] c_ids[2] c_pl[*]",
        "dump_modify l format float %.17g"], nsteps, tmp_path, every=nsteps)
    lmp = in_process(scene, ref[0], nsteps)
    for line in commands + [compute]:
        lmp.command(line)
    lmp.run(nsteps)
    ours = lmp.system.computes["pl"]
    rows = ours.compute_local()
    theirs = read_local(tmp_path / "pairs.dump")
    assert len(rows) > 50 and theirs.shape == (len(rows), 2 + len(values.split()))
    assert np.array_equal(theirs[:, :2].astype(np.int64), ours.pairs)
    scale = np.maximum(np.abs(theirs[:, 2:]).max(axis=0), 1e-300)
    assert np.max(np.abs(rows - theirs[:, 2:]) / scale) <= 1e-12
    return rows


@pytest.mark.parametrize("style", sorted(STYLE_ARGS))
@pytest.mark.parametrize("cutoff,newton", [("type", False), ("radius", True)])
def test_pair_local_matches_lammps(style, cutoff, newton, tmp_path):
    x, rad, lo, hi = overlapping_pack(100, 3, seed=5)
    scene = Scene(x, rad, lo, hi, newton=newton, dt=4e-4, frozen=[3, 4])
    commands = ["neighbor 0.01 bin"] + pair_commands(style, 1, frozen=True)
    rows = local_rows_match_lammps(scene, commands, VALUES, cutoff, 60, tmp_path)
    p4 = rows[:, VALUES.split().index("p4")]
    assert np.count_nonzero(p4) > 20     # touching pairs carry a tangential force


def test_single_value_is_a_vector(tmp_path):
    x, rad, lo, hi = overlapping_pack(40, 2, seed=3)
    scene = Scene(x, rad, lo, hi, dimension=2)
    lmp = in_process(scene, _frame0(scene, tmp_path))
    for line in pair_commands("gran/hooke", 1, integrate=False) + [
            "compute pl all pair/local force"]:
        lmp.command(line)
    lmp.run(0)
    compute = lmp.system.computes["pl"]
    assert compute.size_local_cols == 0
    assert compute.compute_local().ndim == 1


def _frame0(scene, tmp_path):
    ref, _ = lammps_frames(scene, pair_commands("gran/hooke", 1, integrate=False), 0,
                           tmp_path / "frame0")
    return ref[0]


@pytest.mark.parametrize("commands", [
    ["compute pl all pair/local"],
    ["compute pl all pair/local p0"],
    ["compute pl all pair/local foo"],
    ["compute pl all pair/local p1 cutoff"],
    ["compute pl all pair/local p1 cutoff foo"],
    ["compute pl all pair/local p1 bar"],
    ["pair_style gran/hooke 2000.0 NULL 50.0 NULL 0.5 1", "pair_coeff * *",
     "compute pl all pair/local p11", "run 0"],
    ["compute pl all pair/local p1 p2", "run 0"],
])
def test_errors_match_lammps(commands, tmp_path):
    x, rad, lo, hi = overlapping_pack(10, 3, seed=1)
    scene = Scene(x, rad, lo, hi)
    assert pylmp_error(scene, commands) == lammps_error(tmp_path, scene, commands)
