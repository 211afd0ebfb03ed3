"""The progress line shows on an interactive terminal only and never reaches the log or a
redirected screen."""

import os
import pty
import subprocess
import sys

from pylmp.compare.engines import pylmp_env

# three free grains: cheap steps, a run of a few seconds
DECK = """\
atom_style sphere
boundary p p p
comm_modify vel yes
region box block 0 10 0 10 0 10 units box
create_box 1 box
create_atoms 1 single 2 2 5 units box
create_atoms 1 single 5 5 5 units box
create_atoms 1 single 8 8 5 units box
pair_style gran/hooke 2000 NULL 50 NULL 0.5 0
pair_coeff * *
timestep 0.001
fix 1 all nve/sphere
thermo 50000
run 150000
"""


def on_terminal(argv, cwd) -> str:
    """Run argv with stdin, stdout and stderr on a pseudo-terminal; what the terminal showed."""
    master, slave = pty.openpty()
    proc = subprocess.Popen(argv, cwd=cwd, env=pylmp_env(), stdin=slave, stdout=slave,
                            stderr=slave)
    os.close(slave)
    chunks = []
    while True:
        try:
            data = os.read(master, 65536)
        except OSError:   # the child closed the terminal
            break
        if not data:
            break
        chunks.append(data)
    proc.wait()
    os.close(master)
    assert proc.returncode == 0
    return b"".join(chunks).decode(errors="replace")


def test_progress_on_terminal_not_in_log(tmp_path):
    (tmp_path / "in.free").write_text(DECK)
    shown = on_terminal([sys.executable, "-m", "pylmp", "-in", "in.free"], tmp_path)
    assert "step/s, 3 atoms]" in shown          # tqdm's line: rate and atom count
    assert "Loop time of" in shown
    log = (tmp_path / "log.lammps").read_text()
    assert "atoms]" not in log and "\r" not in log
    assert "Loop time of" in log


def test_no_progress_on_redirected_screen(tmp_path):
    (tmp_path / "in.free").write_text(DECK)
    proc = subprocess.run([sys.executable, "-m", "pylmp", "-in", "in.free", "-log", "none"],
                          cwd=tmp_path, env=pylmp_env(), capture_output=True, text=True)
    assert proc.returncode == 0
    assert "atoms]" not in proc.stdout + proc.stderr and "\r" not in proc.stdout
