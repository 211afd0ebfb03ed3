"""The shared fixtures of conftest.py: a scene from parameters reads back through pylmp's
interpreter with exactly the numbers it was written with, and the in-process runner reports the
error a deck ends with."""

import math

import numpy as np


def test_scene_reads_back_exactly_through_the_interpreter(scene, inprocess):
    s = scene(12, boundary="p p f", ntypes=2, seed=3, groups={"pair": [1, 2]})
    run = inprocess("\n".join(s.head()) + "\n", files={"scene.data": s.data_file()})
    assert run.error is None, run.screen
    atoms = run.atoms
    order = np.argsort(atoms.id)
    for name in ("x", "v", "omega", "radius", "type"):
        assert np.array_equal(getattr(atoms, name)[order], getattr(s, name)), name
    # LAMMPS's mass of a sphere from the data file's diameter and density
    mass = 4.0 * math.pi / 3.0 * s.radius ** 3 * s.density
    assert np.max(np.abs(atoms.rmass[order] / mass - 1.0)) <= 4 * np.finfo(float).eps
    assert np.array_equal(run.system.box.lo, s.lo) and np.array_equal(run.system.box.hi, s.hi)
    assert "2 atoms in group pair" in run.screen
    assert run.system.dt == s.dt and not run.system.newton_pair and run.system.comm_vel


def test_inprocess_reports_the_error_a_deck_ends_with(inprocess):
    run = inprocess("units lj\nfix 1 all nve/sphere\n")
    assert run.error is not None and "before simulation box is defined" in run.error
    assert len(run.system.fixes) == 0
