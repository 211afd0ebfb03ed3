"""Grains bouncing off a fix wall/gran plane (the wall is an immovable partner, m_eff = m),
the run_style command's errors, and the accurate mode in a poured pack."""

from __future__ import annotations

import math

import numpy as np
import pytest
from collisions import MASS, last_frame

from pylmp.api import lammps
from pylmp.compare.engines import run_lammps, run_pylmp
from pylmp.contact_time import hooke_time
from pylmp.errors import LammpsError

KN, GAMMA, SPEED, NGRAINS = 2000.0, 50.0, 1.0, 16


def wall_deck(steps_per_contact: float, extra: str = "") -> tuple[str, float, np.ndarray]:
    t_c, _, _ = hooke_time(KN, GAMMA, MASS)
    dt = t_c / steps_per_contact
    heights = 0.5 + SPEED * dt * (1.0 + (np.arange(NGRAINS) + 0.5) / NGRAINS)
    nsteps = int(math.ceil(2.0 + 1.6 * steps_per_contact)) + 2
    lines = ["atom_style sphere", "boundary p p f", "comm_modify vel yes",
             "region box block 0 40 0 4 0 10", "create_box 1 box"]
    for k, z in enumerate(heights):
        lines.append(f"create_atoms 1 single {2.0 * k + 1.0} 2 {z:.17g}")
    lines += ["set group all vz -1.0", "pair_style gran/hooke 2000 NULL 50 NULL 0 0",
              "pair_coeff * *", f"timestep {dt:.17g}", "fix 1 all nve/sphere",
              "fix w all wall/gran hooke 2000 NULL 50 NULL 0 0 zplane 0 NULL", extra,
              "thermo 0", f"dump d all custom {nsteps} final.dump id z vz",
              "dump_modify d format float %.17g sort id", f"run {nsteps}"]
    return "\n".join(lines) + "\n", t_c, heights


@pytest.mark.parametrize("extra, bound", [pytest.param("", 0.05, marks=pytest.mark.lammps),
                                          ("run_style pylmp/accurate", 1e-4)])
def test_wall_restitution(tmp_path, extra, bound):
    deck, t_c, _ = wall_deck(20, extra)
    run = run_pylmp(deck, tmp_path)
    assert run.returncode == 0, run.stdout[-2000:]
    e = last_frame(tmp_path / "final.dump")[:, 2] / SPEED
    error = np.max(np.abs(e / math.exp(-0.5 * GAMMA * t_c) - 1.0))
    if extra:
        assert error < bound
    else:   # velocity Verlet misses by several percent, as LAMMPS does
        assert error > bound
        run_lammps(deck, tmp_path / "lammps")
        assert np.array_equal(last_frame(tmp_path / "lammps" / "final.dump"),
                              last_frame(tmp_path / "final.dump"))


@pytest.mark.lammps
def test_accurate_mode_in_a_poured_pack(tmp_path):
    """Pour, walls, gravity, shear history, grains inserted mid-run: the accurate mode runs
    through and its kinetic energy follows LAMMPS's within what velocity Verlet's own
    timestep error allows (the pour is chaotic, so only the rough course can agree)."""
    deck = """atom_style sphere
boundary p p fm
newton off
comm_modify vel yes
region reg block -5 5 -5 5 -0.5 12 units box
create_box 1 reg
neighbor 0.2 bin
neigh_modify delay 0
pair_style gran/hooke/history 2000.0 NULL 50.0 NULL 0.5 0
pair_coeff * *
timestep 0.001
fix 1 all nve/sphere
fix 2 all gravity 1.0 spherical 0.0 -180.0
fix zlower all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 0 zplane 0.0 2000.0
region slab block -4.0 4.0 -4.0 4.0 8.0 11.0 units box
fix ins all pour 150 1 300719 vol 0.2 50 region slab
thermo_style custom step atoms ke
thermo 500
thermo_modify norm no
compute_modify thermo_temp dynamic/dof yes
{style}
run 4000
"""
    ref = run_lammps(deck.format(style=""), tmp_path / "lammps")
    ours = run_pylmp(deck.format(style="run_style pylmp/accurate"), tmp_path / "pylmp")
    assert ours.returncode == 0, ours.stdout[-2000:]
    ke_ref = np.array([float(r["KinEng"]) for r in ref.thermo()])
    ke = np.array([float(r["KinEng"]) for r in ours.thermo()])
    assert [r["Atoms"] for r in ours.thermo()] == [r["Atoms"] for r in ref.thermo()]
    assert np.all(np.isfinite(ke))
    assert np.max(np.abs(ke - ke_ref)) < 0.02 * np.max(ke_ref)


BOX = "atom_style sphere\nregion b block 0 1 0 1 0 1\ncreate_box 1 b\n"


@pytest.mark.parametrize("line, message", [
    ("run_style", "ERROR: Illegal run_style command: missing argument(s)"),
    ("run_style foo", "ERROR: Unknown integrate style foo"),
    ("run_style respa 2 2 2", "ERROR: Run style respa exists in LAMMPS but is not modelled"),
    ("run_style pylmp/accurate sub 2",
     "ERROR: Unknown run_style pylmp/accurate keyword: sub"),
    ("run_style pylmp/accurate corrections",
     "ERROR: Illegal run_style pylmp/accurate corrections command: missing argument(s)"),
    ("run_style pylmp/accurate corrections 11",
     "ERROR: Illegal run_style pylmp/accurate corrections value: 11 (0 to 10)"),
    ("run_style pylmp/accurate corrections 1.5",
     "ERROR: Expected integer parameter instead of '1.5'"),
    ("run_style pylmp/accurate reintegrate some",
     "ERROR: Illegal run_style pylmp/accurate reintegrate value: some"),
])
def test_run_style_errors(line, message):
    instance = lammps(cmdargs=["-log", "none", "-screen", "none"])
    with pytest.raises(LammpsError) as caught:
        instance.commands_string(BOX + line + "\n")
    instance.close()
    assert message in caught.value.format()


@pytest.mark.lammps
def test_run_style_before_box_and_verlet(tmp_path):
    """LAMMPS's own messages; verlet ignores arguments as LAMMPS does, with a warning."""
    deck = "atom_style sphere\nrun_style verlet\n"
    ours, ref = run_pylmp(deck, tmp_path / "p"), run_lammps(deck, tmp_path / "l")
    message = "ERROR: Run_style command before simulation box is defined"
    assert message in ours.stdout and message in ref.stdout
    ours = run_pylmp(BOX + "run_style verlet extra\nrun 0\n", tmp_path / "p2")
    assert ours.returncode == 0
    assert "WARNING: Run style verlet ignores its arguments: extra" in ours.stdout
