"""Bad fix pour commands fail with LAMMPS's own messages (checked against LAMMPS itself)."""

from __future__ import annotations

import pytest
from inprocess import lammps_error, pylmp_error
from test_insertion import HEAD_2D, HEAD_3D

GRAVITY = HEAD_3D[6]
NO_GRAVITY = HEAD_3D[:6] + HEAD_3D[7:]
POUR = "fix ins all pour 3000 1 300719"

BAD_3D = [
    f"{POUR} vol 0.13 50",
    f"{POUR} region nope",
    f"{POUR} region slab foo",
    "fix ins all pour 3000 1",
    "fix ins all pour 3000 1 0 region slab",
    "fix ins all pour 3000 1 5.5 region slab",
    "fix ins all pour 3000 2 300719 region slab",
    f"{POUR} region",
    f"{POUR} region slab diam",
    f"{POUR} region slab diam one",
    f"{POUR} region slab diam range 1",
    f"{POUR} region slab diam range 1.0 0.5",
    f"{POUR} region slab diam poly 0",
    f"{POUR} region slab diam poly 2 1 0.5",
    f"{POUR} region slab diam poly 1 -1 1",
    f"{POUR} region slab diam poly 2 1 -0.5 1 1.5",
    f"{POUR} region slab diam poly 2 1 0.5 1 0.4999999",
    f"{POUR} region slab diam foo 1",
    f"{POUR} region slab dens 1",
    f"{POUR} region slab dens 2.5 1.5",
    f"{POUR} region slab vol 0.1",
    f"{POUR} region slab vol 0.00001 50",
    f"{POUR} region slab rate",
    f"{POUR} region slab vel 1 2 3 4",
    f"{POUR} region slab id",
    f"{POUR} region slab id foo",
    f"{POUR} region slab rigid foo",
    f"{POUR} region slab shake foo",
    f"{POUR} region slab rigid",
]

BAD_REGIONS = [
    ("region big block -9 9 -9 9 10 17 units box", "big"),
    ("region ball sphere 0 0 12 2 units box", "ball"),
    ("region xcyl cylinder x 0 12 2 -5 5 units box", "xcyl"),
    ("region out block -9 9 -9 9 10 15 units box side out", "out"),
    ("region cyl cylinder z 0 0 12 10 15 units box", "cyl"),
]


def _same_error(lines, tmp_path):
    assert pylmp_error(lines) == lammps_error(lines, tmp_path)


@pytest.mark.lammps
@pytest.mark.parametrize("line", BAD_3D)
def test_bad_pour_command(line, tmp_path):
    _same_error(HEAD_3D + [line], tmp_path)


@pytest.mark.lammps
@pytest.mark.parametrize("region,region_id", BAD_REGIONS)
def test_bad_insertion_region(region, region_id, tmp_path):
    _same_error(HEAD_3D + [region, f"{POUR} region {region_id}"], tmp_path)


@pytest.mark.lammps
@pytest.mark.parametrize("extra", [
    [],                                                           # no gravity at all
    [GRAVITY, GRAVITY.replace("fix 2", "fix 3")],                 # two gravity fixes
    ["fix 2 all gravity 1.0 chute 26.0"],                         # not pointing down
    ["variable g equal 1.0", "fix 2 all gravity v_g spherical 0.0 -180.0"],  # not constant
])
def test_gravity_requirements(extra, tmp_path):
    _same_error(NO_GRAVITY + [f"{POUR} region slab"] + extra, tmp_path)


@pytest.mark.lammps
def test_2d_requirements(tmp_path):
    _same_error(HEAD_2D[:-1] + ["region cyl cylinder z 50 40 5 -0.5 0.5 units box",
                                f"{POUR} region cyl"], tmp_path)
    _same_error(HEAD_2D + [f"{POUR} region slab vel 0 1"], tmp_path)
    sideways = [ln.replace("spherical 0.0 -180.0", "vector 1 0 0") for ln in HEAD_2D]
    _same_error(sideways + [f"{POUR} region slab"], tmp_path)


@pytest.mark.lammps
def test_missing_molecule_template(tmp_path):
    """(the molecule keywords' other errors: tests/insert/test_pour_clumps.py)"""
    _same_error(HEAD_3D + [f"{POUR} region slab mol m"], tmp_path)


@pytest.mark.lammps
def test_pour_is_time_dependent(tmp_path):
    _same_error(HEAD_3D + [f"{POUR} region slab", "reset_timestep 10"], tmp_path)


@pytest.mark.lammps
def test_timestep_fixed_once_a_run_has_used_it(tmp_path):
    """timestep may change before the first run (the schedule uses it), not after."""
    from pylmp.compare.engines import run_lammps, run_pylmp

    def first_error(run):
        return next((ln.rsplit(" (", 1)[0] for ln in run.stdout.splitlines()
                     if ln.startswith("ERROR")), None)

    before = HEAD_3D + [f"{POUR} region slab", "timestep 0.002", "run 0"]
    after = HEAD_3D + [f"{POUR} region slab", "run 0", "timestep 0.002", "run 0"]
    for name, lines in (("before", before), ("after", after)):
        deck = "\n".join(lines) + "\n"
        ref = run_lammps(deck, tmp_path / name / "lammps")
        ours = run_pylmp(deck, tmp_path / name / "pylmp")
        assert first_error(ours) == first_error(ref)
        notes = [ln for ln in ref.stdout.splitlines() if ln.startswith("Particle insertion")]
        assert [ln for ln in ours.stdout.splitlines() if ln.startswith("Particle")] == notes
