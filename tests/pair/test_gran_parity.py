"""gran/hooke, gran/hooke/history, gran/hertz/history against LAMMPS on overlapping
polydisperse packs: per-atom forces, torques and the trajectory (x, v, omega) of 100 steps,
with and without tangential damping and a frozen group, in 2d and 3d, periodic, fixed and
shrink-wrapped boundaries, newton on and off. The skin is small so lists are rebuilt many
times (shear history moves between lists) and the run is split in two (history survives)."""

import re

import numpy as np
import pytest
from pair_harness import (STYLE_ARGS, Scene, in_process, lammps_frames, overlapping_pack,
                          pair_commands, scaled_errors)

pytestmark = pytest.mark.lammps

SCENES = {
    "3d periodic, newton off": (3, "p p p", False),
    "3d fixed, newton on": (3, "f f f", True),
    "3d periodic x, fixed y, shrink-wrapped z, newton off": (3, "p f m", False),
    "2d periodic, newton on": (2, "p p p", True),
    "2d periodic x, fixed y, newton off": (2, "p f p", False),
}
STYLES = sorted(STYLE_ARGS)
# every style x dampflag x frozen, the scenes taken in turn so each style meets most of them
CASES = [(style, damp, frozen, sorted(SCENES)[(4 * k + 2 * damp + frozen) % len(SCENES)])
         for k, style in enumerate(STYLES) for damp in (0, 1) for frozen in (False, True)]


def pack_scene(name, n=120, seed=4, radius=(0.2, 0.6), **kw):
    dimension, boundary, newton = SCENES[name]
    periodic = [b == "p" for b in boundary.split()]
    x, rad, lo, hi = overlapping_pack(n, dimension, radius=radius, seed=seed,
                                      periodic=periodic)
    return Scene(x, rad, lo, hi, dimension=dimension, boundary=boundary, newton=newton,
                 dt=kw.pop("dt", 4.0e-4), **kw)


def run_both(scene, commands, workdir, script=("run 60", "run 40"), every=20):
    """LAMMPS and pylmp on the same scene: setup ``commands``, then ``script`` (runs and
    commands between them)."""
    ref, result = lammps_frames(scene, commands, 0, workdir, every, script)
    lmp = in_process(scene, ref[0], every)
    for line in commands:
        lmp.command(line)
    for line in script:
        if line.startswith("run "):
            lmp.run(int(line.split()[1]))
        else:
            lmp.command(line)
    return ref, result, lmp


@pytest.mark.parametrize("style,damp,frozen,scene_name", CASES)
def test_trajectory_matches_lammps(style, damp, frozen, scene_name, tmp_path):
    scene = pack_scene(scene_name, frozen=[2, 9, 17] if frozen else [])
    commands = ["neighbor 0.004 bin"] + pair_commands(style, damp, frozen=frozen,
                                                        dimension=scene.dimension)
    ref, result, lmp = run_both(scene, commands, tmp_path)
    ours = lmp.schedule.frames
    start = scaled_errors(ref, ours, steps=[0])
    assert start["f"] <= 1e-12 and start["torque"] <= 1e-12, start
    errors = scaled_errors(ref, ours)
    assert max(errors.values()) <= 1e-10, errors
    # the lists were rebuilt on the same steps (the last run's counts)
    builds = [int(b) for b in re.findall(r"Neighbor list builds = (\d+)", result.stdout)]
    assert builds[-1] == lmp.neighbor.ncalls > 5
    dangerous = [int(b) for b in re.findall(r"Dangerous builds = (\d+)", result.stdout)]
    assert dangerous[-1] == lmp.neighbor.ndanger


@pytest.mark.parametrize("style", STYLES)
def test_radii_spanning_twenty_fold_in_a_small_periodic_box(style, tmp_path):
    """Radii 0.05..1.0 in a box smaller than two neighbor cutoffs: several images of a grain
    interact with one atom; no contact may be missed."""
    x, rad, lo, hi = overlapping_pack(60, 3, radius=(0.05, 1.0), seed=8)
    scene = Scene(x, rad, lo, hi, newton=style != "gran/hooke", dt=2.0e-4)
    assert (hi - lo).min() < 2 * (2 * rad.max())
    commands = ["neighbor 0.01 bin"] + pair_commands(style, 1)
    ref, _, lmp = run_both(scene, commands, tmp_path)
    errors = scaled_errors(ref, lmp.schedule.frames)
    assert max(errors.values()) <= 1e-10, errors


def test_limit_damping_matches_lammps(tmp_path):
    """limit_damping: no attractive normal force when damping outweighs the spring (the
    scene has such contacts: without the keyword the trajectory differs)."""
    scene = pack_scene("3d periodic, newton off")
    style = "pair_style gran/hooke/history 2000.0 NULL 1000.0 NULL 0.5 1"
    commands = [style + " limit_damping", "pair_coeff * *", "fix 1 all nve/sphere"]
    ref, _, lmp = run_both(scene, commands, tmp_path)
    errors = scaled_errors(ref, lmp.schedule.frames)
    assert max(errors.values()) <= 1e-10, errors
    plain = in_process(scene, ref[0], 20)
    for line in [style] + commands[1:]:
        plain.command(line)
    plain.run(100)
    assert scaled_errors(ref, plain.schedule.frames, steps=[100])["v"] > 1e-6


def test_shear_history_survives_a_second_pair_style_command(tmp_path):
    """Re-issuing the same pair style changes its settings and keeps contacts' history;
    another style starts afresh."""
    scene = pack_scene("2d periodic, newton on")
    commands = ["neighbor 0.01 bin"] + pair_commands("gran/hooke/history", 1, dimension=2)
    script = ["run 50", "pair_style gran/hooke/history 3000.0 NULL 40.0 NULL 0.3 1", "run 30",
              "pair_style gran/hertz/history 20000.0 NULL 500.0 NULL 0.5 1", "pair_coeff * *",
              "run 20"]
    ref, _, lmp = run_both(scene, commands, tmp_path, script, every=10)
    errors = scaled_errors(ref, lmp.schedule.frames)
    assert max(errors.values()) <= 1e-10, errors


def test_two_types_and_exclusions_match_lammps(tmp_path):
    """Per-type cutoffs from each type's largest radius; neigh_modify exclude removes pairs
    from the list (and so their forces)."""
    scene = pack_scene("3d periodic, newton off", ntypes=3)
    scene.radius[scene.type == 3] *= 0.5
    scene.groups = {"small": list(np.flatnonzero(scene.type == 3) + 1)}
    commands = ["neighbor 0.01 bin",
                "neigh_modify exclude type 1 2 exclude group small small"] + \
        pair_commands("gran/hertz/history", 1)
    ref, _, lmp = run_both(scene, commands, tmp_path)
    errors = scaled_errors(ref, lmp.schedule.frames)
    assert max(errors.values()) <= 1e-10, errors
    nlist = lmp.neighbor.list
    ti = np.repeat(nlist.type[: nlist.nlocal], np.diff(nlist.first))
    tj = nlist.type[nlist.jlist]
    assert not np.any(((ti == 1) & (tj == 2)) | ((ti == 2) & (tj == 1)))
    assert not np.any((ti == 3) & (tj == 3))


@pytest.mark.parametrize("style", STYLES)
def test_omp_suffix_is_the_same_style(style, tmp_path):
    """gran/.../omp (LAMMPS needs package omp for it) computes the same contacts; LAMMPS's
    threaded loop sums in another order, so agreement is to round-off, not to the bit."""
    scene = pack_scene("3d periodic, newton off", prelude=["package omp 1"])
    commands = ["neighbor 0.004 bin"] + [line.replace(style, style + "/omp")
                                         for line in pair_commands(style, 1)]
    ref, result, lmp = run_both(scene, commands, tmp_path)
    errors = scaled_errors(ref, lmp.schedule.frames)
    assert max(errors.values()) <= 1e-10, errors
    block = lmp.neighbor.info_block()
    assert block in result.stdout and f"pair {style}/omp" in block
