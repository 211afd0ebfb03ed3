"""compute stress/atom against LAMMPS (22 Jul 2025) and against the pressure tensor.

A small overlapping pile (every lattice neighbour in contact) for each granular pair style,
newton on and off, periodic in z or bounded by fix wall/gran: the dump custom of c_ID[1..6]
(sorted by id, %.17g) is byte-identical to LAMMPS's, for the default terms, a group with a
temperature compute's ke plus pair, and ``NULL virial``; the fix ave/time and fix print values
of a reduce over it, due on steps no dump or thermo asks for, too, and of fixes whose variables
read it every step (addforce, setforce, gravity); and the kinetic term less
temp/deform's velocity bias in a deforming box. LAMMPS runs every deck in one process
(tests/setup/lammps_batch.py), pylmp in this one.

Closed form: the sum over atoms of stress/atom is minus the pressure tensor times the volume
(compute pressure with the same terms), the identity LAMMPS's documentation states. The pair
kernel tallies per-atom virials only on the steps the compute is due."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from error_decks import lammps_errors, pylmp_error
from shared_harness import run_deck

BATCH = Path(__file__).resolve().parent.parent / "setup" / "lammps_batch.py"

PAIRS = {"gran/hooke": "2000.0 NULL 50.0 NULL 0.5 1",
         "gran/hooke/history": "2000.0 NULL 50.0 NULL 0.5 0",
         "gran/hertz/history": "2000.0 NULL 50.0 NULL 0.5 1 limit_damping"}

OUTPUTS = ["stress.dump", "ave.txt", "print.txt"]


def pile(style: str, newton: str, walls: bool, steps: int = 200) -> str:
    """100 grains of diameter 1.04 on a unit lattice, random velocities; gravity onto a
    wall/gran floor (z fixed) or periodic in z."""
    floor = ("fix 2 all gravity 1.0 vector 0 0 -1\n"
             "fix 3 all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 1 zplane 0.0 NULL\n"
             if walls else "")
    return f"""units lj
atom_style sphere
boundary p p {'fm' if walls else 'p'}
newton {newton}
comm_modify vel yes
region box block 0 5 0 5 0 {8 if walls else 4}
create_box 1 box
lattice sc 1.0 origin 0.5 0.5 0.5
region fill block 0 5 0 5 0 4
create_atoms 1 region fill
set type 1 diameter 1.04
group low id <= 40
velocity all create 0.5 4928 loop geom
pair_style {style} {PAIRS[style]}
pair_coeff * *
neighbor 0.2 bin
fix 1 all nve/sphere
{floor}timestep 0.001
compute s all stress/atom NULL
compute t low temp
compute s2 low stress/atom t ke pair
compute s3 all stress/atom NULL virial
compute r all reduce sum c_s3[1] c_s3[2] c_s3[6]
variable r1 equal c_r[1]
fix av all ave/time 7 2 21 c_r[1] c_r[2] c_r[3] file ave.txt format %.17g
fix pr all print 13 "${{r1}}" file print.txt screen no
thermo 100
dump d all custom 50 stress.dump id c_s[1] c_s[2] c_s[3] c_s[4] c_s[5] c_s[6] c_s2[*] c_s3[*]
dump_modify d sort id format float %.17g
run {steps}
"""


SCENES = [(style, newton, walls) for style in PAIRS for newton in ("on", "off")
          for walls in (True, False)]
# fixes whose variables read the compute each step (after the forces): due on every step
FORCED = pile("gran/hooke/history", "on", True).replace(
    "variable r1 equal c_r[1]\n",
    "variable r1 equal c_r[1]\nvariable fz equal 1.0e-4*c_r[1]\n"
    "fix af all addforce 0.0 0.0 v_fz\nfix sf low setforce NULL v_fz NULL\n"
    "fix gv all gravity v_fz vector 1 0 0\n")

# the kinetic term less a temperature's velocity bias: temp/deform's streaming velocity,
# directly and through temp/sphere's bias; the bias is removed from and restored to each
# atom's velocity in place, so the velocities dumped afterwards carry LAMMPS's rounding
SHEARED = """units lj
atom_style sphere
boundary p p p
comm_modify vel yes
region box block 0 5 0 5 0 4
create_box 1 box
lattice sc 1.0 origin 0.5 0.5 0.5
create_atoms 1 box
set type 1 diameter 1.04
velocity all create 0.5 4928 loop geom
pair_style gran/hooke/history 2000.0 NULL 50.0 NULL 0.5 1
pair_coeff * *
neighbor 0.2 bin
fix 1 all nve/sphere
fix d all deform 1 x erate 0.5 z erate -0.2 remap x
timestep 0.001
compute td all temp/deform
compute ts all temp/sphere bias td
compute s1 all stress/atom td
compute s2 all stress/atom ts ke
compute s3 all stress/atom thermo_temp ke
thermo_style custom step c_td c_ts
thermo 50
dump d all custom 50 stress.dump id c_s1[*] c_s2[*] c_s3[*]
dump_modify d sort id format float %.17g
dump v all custom 50 v.dump id vx vy vz
dump_modify v sort id format float %.17g
run 200
"""


def lammps_outputs(decks: list[str], root: Path) -> list[Path]:
    """Run each deck in LAMMPS (one batch process), each in its own directory."""
    entries = []
    for k, deck in enumerate(decks):
        workdir = root / f"lammps{k}"
        workdir.mkdir(parents=True)
        entries.append([str(k), str(workdir), deck])
    manifest = root / "manifest.json"
    manifest.write_text(json.dumps(entries))
    subprocess.run([sys.executable, str(BATCH), str(manifest)], capture_output=True,
                   env=dict(os.environ, OMP_NUM_THREADS="1"), check=False)
    for _, workdir, _ in entries:
        error = Path(workdir) / "error.txt"
        assert not error.exists(), error.read_text()
    return [Path(workdir) for _, workdir, _ in entries]


@pytest.mark.lammps
def test_dumps_and_averages_are_lammps_bytes(tmp_path):
    decks = [pile(*scene) for scene in SCENES] + [FORCED, SHEARED]
    outputs = [OUTPUTS] * (len(SCENES) + 1) + [["stress.dump", "v.dump"]]
    theirs = lammps_outputs(decks, tmp_path)
    for k, (scene, deck) in enumerate(zip([*SCENES, "forced", "sheared"], decks)):
        run = run_deck(deck, tmp_path / f"pylmp{k}")
        assert run.error is None, (scene, run.error)
        for name in outputs[k]:
            ours = (tmp_path / f"pylmp{k}" / name).read_bytes()
            assert ours == (theirs[k] / name).read_bytes(), (scene, name)
        frames = (tmp_path / f"pylmp{k}" / "stress.dump").read_text().split("ITEM: TIMESTEP")
        last = np.loadtxt(frames[-1].split("ITEM: ATOMS")[1].splitlines()[1:])
        assert len(last) == 100 and np.count_nonzero(last[:, 1:]) > 1000, scene


@pytest.mark.parametrize("style", sorted(PAIRS))
@pytest.mark.parametrize("newton", ["on", "off"])
def test_sum_is_minus_pressure_times_volume(style, newton, tmp_path):
    deck = pile(style, newton, walls=True, steps=60) + "\n".join([
        "compute pv all pressure NULL virial",
        "compute pk all pressure thermo_temp",
        "compute sk all stress/atom thermo_temp",
        "run 0"]) + "\n"
    run = run_deck(deck, tmp_path)
    assert run.error is None, run.error
    system = run.lmp.system
    volume = float(np.prod(system.box.prd))
    for stress_id, pressure_id in (("s3", "pv"), ("sk", "pk")):
        per_atom = system.computes[stress_id].compute_peratom()
        tensor = system.computes[pressure_id].compute_vector()
        total = per_atom.sum(axis=0)
        expected = -tensor * volume
        assert np.abs(total).max() > 1.0
        assert np.max(np.abs(total - expected)) <= 1e-12 * np.abs(expected).max()


def test_tallied_only_on_steps_that_use_it(tmp_path):
    base = pile("gran/hooke/history", "on", walls=False, steps=0).replace(
        "fix av all ave/time 7 2 21 c_r[1] c_r[2] c_r[3] file ave.txt format %.17g\n", "").replace(
        'fix pr all print 13 "${r1}" file print.txt screen no\n', "").replace(
        "dump d all custom 50", "dump d all custom 1000")
    run = run_deck(base + "thermo 10\nrun 25\n", tmp_path / "unused")
    assert run.error is None, run.error
    system = run.lmp.system
    # only the setup step (the first thermo may use any compute) tallied
    assert system.vflag_atom == 0 and system.pair.vatom is None
    run = run_deck(base + "dump e all custom 10 e.dump c_s3[1]\nthermo 7\nrun 25\n",
                   tmp_path / "used")
    system = run.lmp.system
    assert run.error is None, run.error
    assert system.vflag_atom == 20 and system.pair.vatom is None


def test_an_untallied_step_is_refused(tmp_path):
    deck = pile("gran/hooke", "on", walls=False, steps=5)
    run = run_deck(deck, tmp_path)
    assert run.error is None
    run.lmp.system.ntimestep += 1   # as if a step ran without the compute being due
    with pytest.raises(Exception, match="Per-atom virial was not tallied on needed timestep"):
        run.lmp.system.computes["s"].compute_peratom()


ERROR_DECKS = [
    "compute s all stress/atom",
    "compute s all stress/atom nosuch",
    "compute s all stress/atom thermo_pe",
    "compute s all stress/atom NULL bogus",
    "compute s all stress/atom thermo_temp ke pair nope",
    "compute t all temp\ncompute s all stress/atom t\nuncompute t\nrun 0",
    # fix wall/gran has no virial in LAMMPS: its fix term is empty
    "fix_modify 3 virial yes",
]


@pytest.mark.lammps
def test_errors_match_lammps(tmp_path):
    head = pile("gran/hooke", "on", walls=True, steps=0).split("compute s all")[0]
    decks = [head + tail + "\n" for tail in ERROR_DECKS]
    theirs = lammps_errors(decks, tmp_path / "lammps")
    for k, deck in enumerate(decks):
        ours = pylmp_error(deck, tmp_path / f"pylmp{k}")
        assert theirs[k] is not None and ours == theirs[k], (ERROR_DECKS[k], ours, theirs[k])
