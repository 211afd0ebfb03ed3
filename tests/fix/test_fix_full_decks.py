"""Whole decks through ``python -m pylmp`` and ``lmp``: read_data, granular pair styles, every
fix of this area together, fix_modify energy, fix replacement and unfix between runs; thermo
must print the same digits and the per-atom dumps agree within 1e-10 (scaled)."""

from pathlib import Path

import numpy as np
import pytest
from fix_harness import Scene

from pylmp.compare.diff import compare_thermo, read_dump
from pylmp.compare.engines import run_lammps, run_pylmp

pytestmark = pytest.mark.lammps

DUMP = ("dump d all custom 10 grains.dump id type radius mass x y z vx vy vz "
        "omegax omegay omegaz fx fy fz tqx tqy tqz\n"
        "dump_modify d format float %.17g sort id\n")


def packed(n_side: int, dimension: int, seed: int) -> Scene:
    """Grains of diameter 1 on a jittered lattice of spacing 0.95 (so they touch), centred on
    the vertical axis, the lowest layer 0.02 into the floor (z = 0 in 3d, y = 0.5 in 2d);
    moving and spinning; box (-5, 5) across, (0, 10) up."""
    rng = np.random.default_rng(seed)
    grid = np.arange(n_side) * 0.95 - 0.95 * (n_side - 1) / 2
    up = grid - grid[0] + (0.48 if dimension == 3 else 0.98)
    if dimension == 3:
        gx, gy, gz = np.meshgrid(grid, grid, up, indexing="ij")
        x = np.stack([gx.ravel(), gy.ravel(), gz.ravel()], axis=1)
    else:
        gx, gy = np.meshgrid(grid, up, indexing="ij")
        x = np.stack([gx.ravel(), gy.ravel(), np.zeros(gx.size)], axis=1)
    n = len(x)
    x[:, :dimension] += rng.uniform(-0.02, 0.02, (n, dimension))
    v = rng.uniform(-0.5, 0.5, (n, 3))
    omega = rng.uniform(-2.0, 2.0, (n, 3))
    if dimension == 2:
        v[:, 2] = 0.0
        omega[:, :2] = 0.0
        return Scene(x, v, omega, 1.0, rng.uniform(1.0, 2.0, n), lo=(-5, 0, -0.5),
                     hi=(5, 10, 0.5), dimension=2, boundary="f f p", dt=0.001)
    return Scene(x, v, omega, 1.0, rng.uniform(1.0, 2.0, n), lo=(-5, -5, 0), hi=(5, 5, 10),
                 dt=0.001)


def run_both(scene: Scene, body: str, tmp_path: Path):
    deck = "\n".join(scene.head()).replace("scene.data", "grains.data") + "\n" + body
    data = tmp_path / "grains.data"
    data.write_text(scene.data_file())
    ref = run_lammps(deck, tmp_path / "lammps", files=[data])
    ours = run_pylmp(deck, tmp_path / "pylmp", files=[data])
    for r in (ref, ours):
        assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    return ref, ours


def assert_same(ref, ours, record_property):
    thermo = compare_thermo(ref.log or ref.stdout, ours.log or ours.stdout)
    assert thermo.rows_compared > 0 and thermo.rows_missing == 0
    assert thermo.first_step is None, (thermo.first_step, thermo.first_columns, thermo.worst)
    ref_frames = read_dump(ref.workdir / "grains.dump")
    our_frames = read_dump(ours.workdir / "grains.dump")
    assert [f.step for f in ref_frames] == [f.step for f in our_frames]
    a = np.stack([f.data for f in ref_frames])
    b = np.stack([f.data for f in our_frames])
    scale = np.abs(a).max(axis=(0, 1))
    scale[scale == 0.0] = 1.0
    worst = float((np.abs(b - a) / scale).max())
    record_property("worst_scaled_error", worst)
    assert worst <= 1e-10, worst


def test_grains_in_a_cylinder_with_every_fix(tmp_path, record_property):
    scene = packed(4, 3, seed=21)
    scene.groups["base"] = [1, 2, 3, 4]
    scene.groups["pushed"] = [61, 62, 63, 64]
    body = f"""
comm_modify vel yes
neighbor 0.2 bin
neigh_modify delay 0
pair_style gran/hooke/history 2000.0 NULL 50.0 NULL 0.5 0
pair_coeff * *
fix 1 all nve/sphere
fix 2 all gravity 5.0 spherical 0.0 -180.0
fix_modify 2 energy yes
fix 3 all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.3 1 zcylinder 2.45 shear z 0.2
fix 4 all wall/gran hertz/history 200000.0 NULL 50.0 NULL 0.3 1 zplane 0.0 NULL
fix 5 base freeze
fix 6 pushed setforce NULL 0.5 NULL
compute r all erotate/sphere
thermo_style custom step ke c_r pe f_2 f_5[3] f_6[2]
thermo_modify norm no
thermo 10
{DUMP}
run 100
unfix 3
fix 2 all gravity 2.0 chute 20.0
fix 4 all wall/gran hooke 2000.0 NULL 50.0 NULL 0.3 1 zplane 0.0 NULL wiggle x 0.1 0.05
run 60
"""
    ref, ours = run_both(scene, body, tmp_path)
    assert_same(ref, ours, record_property)


def test_2d_box_with_moving_walls_and_variable_gravity(tmp_path, record_property):
    scene = packed(6, 2, seed=22)
    body = f"""
comm_modify vel yes
neighbor 0.2 bin
neigh_modify delay 0
pair_style gran/hertz/history 200000.0 NULL 50.0 NULL 0.5 1
pair_coeff * *
variable tilt equal 10.0+0.1*step
fix 1 all nve/sphere disc
fix 2 all gravity 3.0 chute v_tilt
fix 3 all wall/gran hooke 2000.0 NULL 50.0 NULL 0.5 1 xplane -3.0 3.0 wiggle x 0.2 0.04
fix 4 all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 1 yplane 0.5 NULL shear x 0.3
fix 5 all enforce2d
compute r all erotate/sphere
thermo_style custom step ke c_r f_2
thermo_modify norm no
thermo 10
{DUMP}
run 120
"""
    ref, ours = run_both(scene, body, tmp_path)
    assert_same(ref, ours, record_property)


def test_plain_nve_grains_on_a_floor(tmp_path, record_property):
    scene = packed(3, 3, seed=23)
    body = f"""
comm_modify vel yes
pair_style gran/hooke 2000.0 NULL 50.0 NULL 0.5 1
pair_coeff * *
fix 1 all nve
fix 2 all gravity 9.8 vector 0.3 0.0 -1.0
fix 3 all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 1 zplane 0.0 NULL
thermo_style custom step ke pe f_2
thermo_modify norm no
thermo 10
{DUMP}
run 100
"""
    ref, ours = run_both(scene, body, tmp_path)
    assert_same(ref, ours, record_property)


# wall style -> (arguments, normal axis; 3 = the cylinder); each gets still, wiggling and
# shearing copies, each acting on its own group of grains placed against it
WALLS = {"xplane": ("xplane -5.0 5.0", 0), "yplane": ("yplane -5.0 5.0", 1),
         "zplane": ("zplane -5.0 NULL", 2), "zcylinder": ("zcylinder 4.0", 3)}
MOTIONS = ("", "wiggle z 0.1 0.03", "shear {} 0.7")
MODELS = {"hooke": "2000.0 NULL 50.0 NULL", "hooke/history": "2000.0 NULL 50.0 NULL",
          "hertz/history": "200000.0 NULL 50.0 NULL"}


def wall_matrix(model: str, seed: int) -> tuple[Scene, str]:
    rng = np.random.default_rng(seed)
    xs, commands, groups = [], [], {}
    for wall, (wall_args, axis) in WALLS.items():
        for motion in MOTIONS:
            k = len(groups)
            diameter = 1.0
            overlap = rng.uniform(0.01, 0.05, 2)
            if axis == 3:
                angle = rng.uniform(0, 2 * np.pi, 2)
                r = 4.0 - diameter / 2 + overlap
                x = np.stack([r * np.cos(angle), r * np.sin(angle), rng.uniform(-3, 3, 2)], 1)
                toward = "-1 -1 0"
            else:
                x = rng.uniform(-3.0, 3.0, (2, 3))
                x[0, axis] = -5.0 + diameter / 2 - overlap[0]
                x[1, axis] = 5.0 - diameter / 2 + overlap[1]
                toward = " ".join("-1" if d == axis else "0" for d in range(3))
            groups[f"g{k}"] = [2 * k + 1, 2 * k + 2]
            xs.append(x)
            shear_axis = "x" if axis == 1 else "y"
            commands.append(f"fix g{k} g{k} gravity 5.0 vector {toward}")
            commands.append(f"fix w{k} g{k} wall/gran {model} {MODELS[model]} 0.3 1 {wall_args} "
                            + motion.format(shear_axis))
    x = np.concatenate(xs)
    n = len(x)
    scene = Scene(x, rng.uniform(-1.5, 1.5, (n, 3)), rng.uniform(-4, 4, (n, 3)), 1.0,
                  rng.uniform(1.0, 3.0, n), lo=(-5, -5, -5), hi=(5, 5, 5), dt=0.001)
    scene.groups = groups
    return scene, "\n".join(commands)


@pytest.mark.parametrize("model", sorted(MODELS))
def test_every_wall_style_and_motion(model, tmp_path, record_property):
    scene, walls = wall_matrix(model, seed=len(model))
    body = f"""
fix 1 all nve/sphere
{walls}
thermo_style custom step ke
thermo 10
{DUMP}
run 100
"""
    ref, ours = run_both(scene, body, tmp_path)
    assert_same(ref, ours, record_property)


GRAVITY = ("9.81 spherical 30.0 -160.0", "2.5 vector 1.0 -2.0 -3.0", "1.0 chute 26.0",
           "v_g spherical 0.0 -180.0", "3.0 spherical v_phi v_theta", "2.0 vector v_gx 0.5 v_gz",
           "1.5 chute v_angle")


def test_every_gravity_style_in_thermo_pe(tmp_path, record_property):
    """One group per form of fix gravity, all in pe through fix_modify energy yes."""
    rng = np.random.default_rng(31)
    n = 2 * len(GRAVITY)
    scene = Scene(rng.uniform(-2.0, 2.0, (n, 3)) + [0, 0, 5], rng.uniform(-1, 1, (n, 3)),
                  rng.uniform(-3, 3, (n, 3)), rng.uniform(0.5, 1.0, n), rng.uniform(1, 3, n),
                  lo=(-5, -5, 0), hi=(5, 5, 10), dt=0.002)
    lines = ["variable g equal 9.8*(1.0+0.5*sin(step*0.1))", "variable phi equal 2.0*step",
             "variable theta equal 120.0+0.5*step", "variable gx equal 0.01*step",
             "variable gz equal -1.0-0.02*step", "variable angle equal 10.0+0.2*step",
             "fix 1 all nve/sphere"]
    for k, args in enumerate(GRAVITY):
        scene.groups[f"g{k}"] = [2 * k + 1, 2 * k + 2]
        lines += [f"fix g{k} g{k} gravity {args}", f"fix_modify g{k} energy yes"]
    body = "\n".join(lines) + f"""
thermo_style custom step ke pe {' '.join(f'f_g{k}' for k in range(len(GRAVITY)))}
thermo_modify norm no
thermo 10
{DUMP}
run 100
"""
    ref, ours = run_both(scene, body, tmp_path)
    assert_same(ref, ours, record_property)
