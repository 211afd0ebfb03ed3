"""pylmp-only restart checks: the format's integer packing, partner lists refiled by atom ID,
atomic replacement of restart and data files (a kill mid-write leaves the old file whole),
and lmp's -restart2data / -restart2dump switches against LAMMPS."""

import subprocess
import sys
import textwrap

import numpy as np
import pytest

from pylmp.compare.engines import pylmp_env, run_lammps, run_pylmp
from pylmp.restart import format as fmt
from pylmp.restart import state


def test_image_flags_round_trip():
    image = np.array([[0, 0, 0], [-1, 2, -511], [511, -512, 3]], np.int32)
    packed = fmt.pack_image(image)
    assert packed[0] == 512 | 512 << 10 | 512 << 20     # as LAMMPS stores an atom's image
    assert (fmt.unpack_image(packed) == image).all()
    tags = np.array([1, 7, 2 ** 40])
    assert (fmt.from_ubuf(fmt.as_ubuf(tags)) == tags).all()


def test_partners_refiled_by_tag():
    p = state.Partners([5, 3], [0, 2, 3], [3, 9, 5], [[1, 1, 1], [2, 2, 2], [-1, -1, -1]])
    q = p.for_tags(np.array([3, 4, 5]))
    assert list(np.diff(q.pfirst)) == [1, 0, 2]
    assert list(q.ptag) == [5, 3, 9]
    assert q.pvalue[0].tolist() == [-1, -1, -1]
    lengths, blocks = state.history_block(q)
    assert list(lengths) == [6, 2, 10]
    assert fmt.from_ubuf(blocks[2:3])[0] == 5 and blocks[6:8].tolist() == [2, 0]


KILL = """
import os, signal
from pylmp.interpreter import Interpreter
from pylmp.restart import format
lmp = Interpreter()
lmp.commands_string('''
atom_style sphere
lattice sc 1.0
region b block 0 40 0 40 0 20
create_box 1 b
create_atoms 1 box
velocity all set 1 0 0
{command}
velocity all set 2 0 0
''')
format._write_hook = lambda tmp: os.kill(os.getpid(), signal.SIGKILL)
lmp.command('{command}')
"""


@pytest.mark.parametrize("command", ["write_restart big.restart", "write_data big.data"])
def test_kill_mid_write_keeps_old_file(tmp_path, command):
    """32000 atoms written once, then the process is killed (SIGKILL) halfway through writing
    them again: the file keeps the first write's bytes, whole."""
    script = tmp_path / "kill.py"
    script.write_text(KILL.format(command=command))
    target = tmp_path / command.split()[1]
    proc = subprocess.run([sys.executable, str(script)], cwd=tmp_path, env=pylmp_env(),
                          capture_output=True, text=True, timeout=300, check=False)
    assert proc.returncode == -9, proc.stdout + proc.stderr
    data = target.read_bytes()
    if command.startswith("write_restart"):
        assert data.startswith(fmt.MAGIC_STRING) and data.endswith(fmt.MAGIC_STRING)
        assert fmt.as_ubuf(np.array([1])).tobytes() in data
    else:
        lines = data.decode().splitlines()
        assert "32000 atoms" in lines and lines[-1].split()[1:4] == ["1", "0", "0"]
    # the half-written temporary was never renamed over it
    leftovers = [p.name for p in tmp_path.iterdir() if p.name.startswith(f".{target.name}")]
    assert len(leftovers) == 1 and len(data) > (tmp_path / leftovers[0]).stat().st_size


MAKE = textwrap.dedent("""\
    atom_style sphere
    boundary p p f
    comm_modify vel yes
    region b block 0 4 0 4 0 4
    create_box 2 b
    create_atoms 1 single 1 1 1
    create_atoms 2 single 2.5 2 2
    velocity all set 0.1 0.2 0.3
    pair_style gran/hooke/history 2000.0 NULL 50.0 NULL 0.5 0
    pair_coeff * *
    write_restart in.restart
    """)


@pytest.fixture(scope="module")
def lammps_restart(tmp_path_factory):
    root = tmp_path_factory.mktemp("r2")
    made = run_lammps(MAKE, root)
    assert made.returncode == 0, made.stdout
    return root / "in.restart"


@pytest.mark.lammps
@pytest.mark.parametrize("switch", [
    ["-r2data", "in.restart", "out.data", "nocoeff"],
    ["-restart2dump", "in.restart", "all", "custom", "out.dump", "id", "x", "y", "z", "vx"],
])
def test_restart_conversion_switches(tmp_path, lammps_restart, switch):
    source = [lammps_restart]
    deck = "print never\n"   # the switches replace the deck
    ref = run_lammps(deck, tmp_path / "lammps", files=source, extra=switch)
    got = run_pylmp(deck, tmp_path / "pylmp", files=source, extra=switch)
    assert ref.returncode == got.returncode == 0, got.stdout
    out = switch[2] if "data" in switch[0] else switch[4]
    assert (tmp_path / "pylmp" / out).read_text() == (tmp_path / "lammps" / out).read_text()
    assert "never" not in got.stdout and "never" not in ref.stdout
