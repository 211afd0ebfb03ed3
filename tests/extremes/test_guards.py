"""Where LAMMPS goes on with NaN or ends in a cryptic error, pylmp stops with an ERROR naming
the atoms, the step and the likely cause, exit status 1, and outputs free of NaN/inf that keep
everything written before the stop."""

from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from pylmp.compare.engines import run_lammps, run_pylmp

HEAD = """atom_style sphere
boundary p p f
comm_modify vel yes
region box block -5 5 -5 5 -5 5
create_box 1 box
create_atoms 1 single 0 0 0
create_atoms 1 single 2 0 0
create_atoms 1 single 0 2 0
pair_style gran/hooke/history 2000 NULL 50 NULL 0.5 0
pair_coeff * *
timestep 0.001
fix 1 all nve/sphere
fix w all wall/gran hooke/history 2000 NULL 50 NULL 0.5 0 zplane -5 5
thermo_style custom step atoms ke
thermo 10
dump d all custom 10 out.dump id x y z vx vy vz fx fy fz
run 20
"""
REPO = Path(__file__).resolve().parents[2]
NONFINITE = re.compile(r"\b-?(nan|inf)\b", re.I)


def outputs_clean(run) -> None:
    """Log and dump hold no NaN or inf, and the dump's frames are complete."""
    assert not NONFINITE.search(run.log), run.log
    text = (run.workdir / "out.dump").read_text()
    assert not NONFINITE.search(text)
    frames = text.split("ITEM: TIMESTEP")[1:]
    assert frames
    for frame in frames:
        lines = frame.strip().splitlines()
        natoms = int(lines[lines.index("ITEM: NUMBER OF ATOMS") + 1])
        assert len(lines) == lines.index(next(ln for ln in lines if ln.startswith(
            "ITEM: ATOMS"))) + 1 + natoms


def both(tmp_path: Path, deck: str):
    return run_lammps(deck, tmp_path / "lammps"), run_pylmp(deck, tmp_path / "pylmp")


def error_line(run) -> str:
    return next(line for line in run.stdout.splitlines() if line.startswith("ERROR"))


@pytest.mark.lammps
def test_coincident_centres(tmp_path):
    deck = HEAD + "set atom 2 x 0 y 0 z 0\nrun 20\n"
    ref, ours = both(tmp_path, deck)
    assert ref.returncode == 0 and NONFINITE.search((ref.workdir / "out.dump").read_text())
    assert ours.returncode == 1
    assert error_line(ours).startswith(
        "ERROR: Non-finite force on atoms 1 2 at step 20: atoms 1 and 2 have coincident "
        "centres (a contact with no normal direction) (in.deck:19)")
    outputs_clean(ours)
    assert [r["Step"] for r in ours.thermo()] == ["0", "10", "20"]


@pytest.mark.lammps
def test_centre_on_a_wall_plane(tmp_path):
    deck = HEAD + "set atom 3 z -5\nrun 20\n"
    ref, ours = both(tmp_path, deck)
    assert ref.returncode == 0 and NONFINITE.search(ref.log)
    assert ours.returncode == 1
    assert "ERROR: Non-finite force/torque on atom 3 at step 20: atom 3 has its centre on the " \
           "wall of fix w (a contact with no normal direction)" in ours.stdout
    outputs_clean(ours)


@pytest.mark.lammps
def test_wall_without_normal_damping(tmp_path):
    """gamma_n = 0 on fix wall/gran: LAMMPS's classic wall computes gamma_t/gamma_n = 0/0."""
    deck = HEAD.replace(
        "fix w all wall/gran hooke/history 2000 NULL 50", "fix w all wall/gran hooke/history "
        "2000 NULL 0") + "set atom 3 z -4.6\nrun 20\n"
    ref, ours = both(tmp_path, deck)
    assert ref.returncode == 0 and NONFINITE.search(ref.log)
    assert ours.returncode == 1
    assert "on atom 3 at step 20: fix w wall/gran has gamma_n = 0" in error_line(ours)
    outputs_clean(ours)


@pytest.mark.lammps
def test_timestep_far_above_the_contact_time(tmp_path):
    """LAMMPS: 'Lost atoms' two steps after the contact blew up; pylmp names the runaway."""
    deck = HEAD.replace("timestep 0.001", "timestep 0.4").replace(
        "run 20\n", "set atom 2 x 1.05\nset atom 1 vx 1.0\nset atom 2 vx -1.0\n"
        "dump_modify d every 1\nrun 10\n")
    ref, ours = both(tmp_path, deck)
    assert "ERROR: Lost atoms" in ref.stdout
    assert ours.returncode == 1
    line = error_line(ours)
    assert re.match(r"ERROR: Atoms 1 2 moved \S+ in one step at step 2, more than the radius "
                    r"\(0\.5\) and half the neighbor skin \(0\.15\): the timestep is too large "
                    r"for the contact \(dt = 0\.4, shortest contact time t_c = 0\.03751", line)
    assert "WARNING: Timestep 0.4 is too large for the shortest contact" in ours.stdout
    outputs_clean(ours)


@pytest.mark.lammps
def test_stale_neighbor_list(tmp_path):
    """neigh_modify every 10 check no with a small skin misses a contact in LAMMPS (which goes
    on); pylmp finds the contact missing from the list and stops."""
    deck = HEAD.replace("run 20\n", "").replace(
        "timestep 0.001", "timestep 0.001\nneighbor 0.01 bin\nneigh_modify every 10 check no")
    deck += "set atom 2 x 1.13\nset atom 2 vx -10\nrun 20\n"
    ref, ours = both(tmp_path, deck)
    assert ref.returncode == 0
    assert ours.returncode == 1
    assert re.search(r"ERROR: Atom 2 moved \S+ since the neighbor list was built at step 10, "
                     r"more than half the skin \(0\.005\), and its contact with atom 1 is "
                     r"missing from the list at step 13: use neigh_modify every 1 delay 0 "
                     r"check yes or a larger neighbor skin", ours.stdout)
    outputs_clean(ours)


@pytest.mark.lammps
def test_fast_grains_with_a_tiny_skin_are_fine(tmp_path):
    """Moving more than half the skin per step is safe when the list is checked every step
    (and less than the radius): no guard fires and the run is LAMMPS's."""
    deck = HEAD.replace("timestep 0.001", "timestep 0.001\nneighbor 0.002 bin").replace(
        "run 20\n", "set atom 2 vx -20\nrun 60\n")
    ref, ours = both(tmp_path, deck)
    assert ours.returncode == 0, ours.stdout[-1500:]
    assert ours.thermo() == ref.thermo()
    assert (ours.workdir / "out.dump").read_text() == (ref.workdir / "out.dump").read_text()


def test_ctrl_c_ends_the_step_and_keeps_the_outputs(tmp_path):
    deck = HEAD.replace("thermo 10", "thermo 100").replace("custom 10", "custom 100").replace(
        "run 20\n", "run 100000000\n")
    (tmp_path / "in.deck").write_text(deck)
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(
        [str(REPO)] + ([os.environ["PYTHONPATH"]] if "PYTHONPATH" in os.environ else [])))
    proc = subprocess.Popen([sys.executable, "-m", "pylmp", "-in", "in.deck"], cwd=tmp_path,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    dump = tmp_path / "out.dump"
    deadline = time.time() + 600   # a cold kernel cache on a loaded machine compiles for minutes
    while time.time() < deadline and proc.poll() is None and (
            not dump.exists() or dump.read_text().count("ITEM: TIMESTEP") < 3):
        time.sleep(0.05)
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=60)
    assert proc.returncode == 1, err
    assert "Received interrupt (Ctrl-C): stopping" in out
    log = (tmp_path / "log.lammps").read_text()
    assert "Received interrupt (Ctrl-C): stopping" in log
    rows = [line.split()[0] for line in log.splitlines() if re.match(r"^\s+\d+\s+3\s", line)]
    assert len(rows) >= 3
    text = dump.read_text()
    assert not NONFINITE.search(text)
    assert text.count("ITEM: ATOMS") == text.count("ITEM: TIMESTEP") >= 3
    assert text.endswith("\n")


@pytest.mark.lammps
@pytest.mark.parametrize("n", [0])
def test_zero_atoms_run_zero(tmp_path, n):
    """No atoms and run 0: the guards have nothing to check and stay quiet."""
    deck = HEAD.split("create_atoms")[0] + HEAD[HEAD.index("pair_style"):].replace(
        "run 20", "run 0\nrun 5")
    ref, ours = both(tmp_path, deck)
    assert ours.returncode == 0
    assert ours.thermo() == ref.thermo()
