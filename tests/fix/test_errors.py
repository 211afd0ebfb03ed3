"""Bad arguments to fix, unfix, fix_modify and each fix style: pylmp raises the message LAMMPS
prints for the same commands (taken from a LAMMPS run, not written down here)."""

import numpy as np
import pytest
from fix_harness import Scene, lammps_error, pylmp_error

from pylmp.compare.engines import run_lammps

WALL = "fix 1 all wall/gran"
CASES = [
    # fix
    ["fix"], ["fix 1"], ["fix 1 all"], ["fix 1 nogroup nve"], ["fix 1 nogroup foo"],
    ["fix 1 all foo"], ["fix 1+ all nve"], ["fix 1+ all foo"],
    ["fix 1 all nve", "fix 1 all nve/sphere"], ["fix 1 all nve", "fix 1 all foo"],
    # unfix
    ["unfix"], ["unfix 2"], ["unfix 1 2"], ["fix 1 all nve", "unfix 1", "unfix 1"],
    # fix_modify
    ["fix_modify"], ["fix_modify 1"], ["fix_modify 2 energy yes"],
    ["fix 1 all nve", "fix_modify 1 energy yes"], ["fix 1 all nve", "fix_modify 1 energy"],
    ["fix 1 all nve", "fix_modify 1 energy maybe"], ["fix 1 all nve", "fix_modify 1 foo"],
    ["fix 1 all nve", "fix_modify 1 virial yes"], ["fix 1 all nve", "fix_modify 1 respa 1"],
    ["fix 1 all nve", "fix_modify 1 dynamic/dof"],
    ["fix 1 all nve", "fix_modify 1 dynamic/dof x"],
    ["fix 1 all gravity 1 vector 0 0 -1", "fix_modify 1 energy yes virial yes"],
    ["fix 1 all gravity 1 vector 0 0 -1", "fix_modify 1 respa"],
    ["fix 1 all gravity 1 vector 0 0 -1", "fix_modify 1 respa x"],
    ["fix 1 all gravity 1 vector 0 0 -1", "fix_modify 1 energy yes energy"],
    ["fix 1 all gravity 1 vector 0 0 -1", "fix_modify 1 colname 1 g"],
    # nve, nve/sphere
    ["fix 1 all nve extra"], ["fix 1 all nve/sphere update"],
    ["fix 1 all nve/sphere update dipole"], ["fix 1 all nve/sphere update dipole/dlm"],
    ["fix 1 all nve/sphere update foo"], ["fix 1 all nve/sphere disc"],
    ["fix 1 all nve/sphere foo"],
    # gravity
    ["fix 1 all gravity"], ["fix 1 all gravity 1"], ["fix 1 all gravity 1 chute"],
    ["fix 1 all gravity 1 chute 1 2"], ["fix 1 all gravity 1 spherical 0"],
    ["fix 1 all gravity 1 vector 0 0"], ["fix 1 all gravity 1 foo 0 0"],
    ["fix 1 all gravity x vector 0 0 1"], ["fix 1 all gravity 1 vector 0 y 1"],
    ["fix 1 all gravity 1 gradient 0 0 1 1"], ["fix 1 all gravity v_g vector 0 0 1"],
    ["fix 1 all gravity 1 spherical v_p 0"],
    # wall/gran
    [WALL], [f"{WALL} hooke"], [f"{WALL} hooke 1 1 1 1 0.5"], [f"{WALL} hooke 1 1 1 1 0.5 1"],
    [f"{WALL} foo 1 1 1 1 0.5 1 zplane 0 1"], [f"{WALL} hooke -1 1 1 1 0.5 1 zplane 0 1"],
    [f"{WALL} hooke 1 1 1 1 0.5 2 zplane 0 1"], [f"{WALL} hooke 1 1 1 1 20000 1 zplane 0 1"],
    [f"{WALL} hooke 1 1 1 1 0.5 1.5 zplane 0 1"], [f"{WALL} hooke x 1 1 1 0.5 1 zplane 0 1"],
    [f"{WALL} hooke 1 1 1 1 0.5 1 xplane 0"], [f"{WALL} hooke 1 1 1 1 0.5 1 zcylinder"],
    [f"{WALL} hooke 1 1 1 1 0.5 1 foo 1"], [f"{WALL} hooke 1 1 1 1 0.5 1 zplane x 1"],
    [f"{WALL} hooke 1 1 1 1 0.5 1 zplane 0 1 wiggle z 1"],
    [f"{WALL} hooke 1 1 1 1 0.5 1 zplane 0 1 wiggle q 1 1"],
    [f"{WALL} hooke 1 1 1 1 0.5 1 zplane 0 1 wiggle z 1 1 shear x 1"],
    [f"{WALL} hooke 1 1 1 1 0.5 1 zplane 0 1 shear z 1"],
    [f"{WALL} hooke 1 1 1 1 0.5 1 zplane 0 1 shear x"],
    [f"{WALL} hooke 1 1 1 1 0.5 1 zcylinder 4 wiggle x 1 1"],
    [f"{WALL} hooke 1 1 1 1 0.5 1 zplane 0 1 temperature 1"],
    [f"{WALL} hooke 1 1 1 1 0.5 1 zplane 0 1 temperature"],
    [f"{WALL} hooke 1 1 1 1 0.5 1 region r"], [f"{WALL} hooke 1 1 1 1 0.5 1 wiggle z 1 1"],
    [f"{WALL} hooke 1 1 1 1 0.5 1 zplane 0 1 foo"],
    [f"{WALL} hooke 1 1 1 1 0.5 1 zplane 0 1 limit_damping"],
    # freeze, enforce2d
    ["fix 1 all freeze extra"], ["fix 1 all freeze", "fix 2 all freeze"],
    ["fix 1 all enforce2d extra"], ["fix 1 all enforce2d"],
]


def scene(**kw):
    return Scene([[5.0, 5.0, 5.0], [6.0, 6.0, 6.0]], np.zeros((2, 3)), np.zeros((2, 3)), 1.0,
                 1.0, **kw)


@pytest.mark.lammps
@pytest.mark.parametrize("commands", CASES, ids=lambda c: " | ".join(c))
def test_message_is_lammps_own(commands, tmp_path):
    s = scene()
    assert pylmp_error(s, commands) == lammps_error(tmp_path, s, commands)


@pytest.mark.lammps
def test_periodic_wall_and_2d_disc(tmp_path):
    periodic = scene(boundary="f f p")
    commands = [f"{WALL} hooke 1 1 1 1 0.5 1 zplane 0 1"]
    assert pylmp_error(periodic, commands) == lammps_error(tmp_path, periodic, commands)
    cylinder = [f"{WALL} hooke 1 1 1 1 0.5 1 zcylinder 4"]
    periodic_x = scene(boundary="p f f")
    assert pylmp_error(periodic_x, cylinder) == lammps_error(tmp_path, periodic_x, cylinder)


@pytest.mark.lammps
def test_point_particles_cannot_spin(tmp_path):
    s = scene()
    s.diameter[1] = 0.0
    commands = ["fix 1 all nve/sphere"]
    assert pylmp_error(s, commands) == lammps_error(tmp_path, s, commands)


@pytest.mark.lammps
def test_gravity_variable_of_another_style(tmp_path):
    s = scene()
    message = lammps_error(tmp_path, s, ["variable g atom 1.0",
                                         "fix 1 all gravity v_g vector 0 0 1"])
    assert pylmp_error(s, ["fix 1 all gravity v_g vector 0 0 1"], other_styles={"g"}) == message


def _lammps_deck_error(tmp_path, lines) -> str:
    result = run_lammps("\n".join(lines) + "\n", tmp_path / "deck")
    line = next(ln for ln in result.stdout.splitlines() if ln.startswith("ERROR"))
    return line.split(": ", 1)[1].rsplit(" (", 1)[0]


@pytest.mark.lammps
@pytest.mark.parametrize("style", ["nve/sphere", "freeze",
                                   "wall/gran hooke 1 1 1 1 0.5 1 zplane 0 1"])
def test_styles_needing_spheres(style, tmp_path):
    expected = _lammps_deck_error(tmp_path, [
        "atom_style atomic", "region b block 0 10 0 10 0 10", "create_box 1 b",
        f"fix 1 all {style}"])
    s = scene()
    assert pylmp_error(s, [f"fix 1 all {style}"], atom_style="atomic") == expected


@pytest.mark.lammps
def test_fix_before_box(tmp_path):
    expected = _lammps_deck_error(tmp_path, ["atom_style sphere", "fix 1 all nve"])
    assert pylmp_error(scene(), ["fix 1 all nve"], box_defined=False) == expected


@pytest.mark.parametrize("commands", [
    ["fix 1 all wall/gran granular hooke 1 1 tangential linear_nohistory 1 0.5 heat radius 1 "
     "zplane 0 1 temperature 1"],
])
def test_lammps_features_pylmp_does_not_model(commands):
    assert "exists in LAMMPS but is not modelled by pylmp" in pylmp_error(scene(), commands)
