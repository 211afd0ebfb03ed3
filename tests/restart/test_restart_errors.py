"""read_restart, write_restart and restart against LAMMPS: bad, truncated, byte-swapped and
future-revision files, bad arguments; each fails in pylmp with LAMMPS's ERROR text (location
aside), and a good file prints the same lines. LAMMPS runs in one batch process (see
tests/setup/setup_harness.py), pylmp in-process."""

import struct
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parents[1] / "setup"))
from setup_harness import assert_same_output, lammps_runs, pylmp_run

pytestmark = pytest.mark.lammps

MAKE = """atom_style sphere
boundary p p f
comm_modify vel yes
region b block 0 4 0 4 0 4
create_box 2 b
create_atoms 1 single 1 1 1
create_atoms 2 single 2 2 2
group two type 2
pair_style gran/hooke/history 2000.0 NULL 50.0 NULL 0.5 0
pair_coeff * *
velocity all set 0.1 0.2 0.3
write_restart good.restart
"""

BOX = "atom_style sphere\nregion b block 0 4 0 4 0 4\ncreate_box 1 b\n"


def _variants(good: bytes) -> dict[str, bytes]:
    def with_int(offset: int, value: int) -> bytes:
        return good[:offset] + struct.pack("<i", value) + good[offset + 4:]

    return {
        "junk.restart": b"not a restart file at all",
        "short.restart": b"Lammp",
        "truncated.restart": good[: len(good) // 2],
        "swapped.restart": with_int(16, 0x1000),
        "endian.restart": with_int(16, 7),
        "future.restart": with_int(20, 4),
        "old.restart": with_int(20, 2),
        "step.200.restart": good,
        "step.1000.restart": good,
    }


DECKS = {
    "good": "read_restart good.restart\n",
    "old_revision": "read_restart old.restart\n",
    "junk": "read_restart junk.restart\n",
    "short": "read_restart short.restart\n",
    "truncated": "read_restart truncated.restart\n",
    "swapped": "read_restart swapped.restart\n",
    "endian": "read_restart endian.restart\n",
    "future": "read_restart future.restart\n",
    "missing": "read_restart nowhere.restart\n",
    "star": "read_restart step.*.restart\n",
    "star_none": "read_restart none.*.restart\n",
    "mpiio": "read_restart good.mpiio\n",
    "keyword": "read_restart good.restart junk\n",
    "noremap": "read_restart good.restart noremap\n",
    "three_args": "read_restart good.restart remap extra\n",
    "after_box": BOX + "read_restart good.restart\n",
    "multiproc_mismatch": "read_restart good.%.restart\n",
    "write_before_box": "write_restart x.restart\n",
    "write_no_args": BOX + "write_restart\n",
    "write_mpiio": BOX + "write_restart x.mpiio\n",
    "write_fileper": BOX + "write_restart x.restart fileper 2\n",
    "write_nfile": BOX + "write_restart x.restart nfile 2\n",
    "write_keyword": BOX + "write_restart x.restart junk\n",
    "restart_zero_args": BOX + "restart 0 x.restart\n",
    "restart_missing": BOX + "restart 100\n",
    "write_unopenable": BOX + "write_restart /nonexistent/dir/x.restart\n",
    "empty_round_trip": BOX + "write_restart e.restart\nclear\nread_restart e.restart\n",
    "restart_options": BOX + "restart 10 a b c\n",
    "write_fileper_zero": BOX + "write_restart x.%.restart fileper 0\n",
    "write_nfile_zero": BOX + "write_restart x.%.restart nfile 0\n",
    "write_fileper_missing": BOX + "write_restart x.%.restart fileper\n",
    "restart_fileper": BOX + "restart 100 x.restart fileper 2\n",
}


@pytest.fixture(scope="module")
def results(tmp_path_factory):
    root = tmp_path_factory.mktemp("restart_errors")
    maker = pylmp_run(MAKE, root / "make")
    assert maker.error is None, maker.error
    good = (root / "make" / "good.restart").read_bytes()
    files = {"good.restart": good, **_variants(good)}
    for engine in ("lammps", "pylmp"):
        for name in DECKS:
            workdir = root / engine / name
            workdir.mkdir(parents=True, exist_ok=True)
            for fname, data in files.items():
                (workdir / fname).write_bytes(data)
    ref = lammps_runs(DECKS, root)
    got = {name: pylmp_run(deck, root / "pylmp" / name) for name, deck in DECKS.items()}
    return ref, got


@pytest.mark.parametrize("name", sorted(DECKS))
def test_same_error_and_lines(results, name):
    ref, got = results
    assert_same_output(ref[name], got[name])


def test_good_file_restores_the_state(results):
    """The file pylmp wrote and read back holds what the deck set up."""
    _, got = results
    system = got["good"].lmp.system
    assert system.atoms.n == 2 and system.atoms.ntypes == 2
    assert system.groups.find("two") == 1
    assert system.pair.style_name == "gran/hooke/history" and system.pair.kn == 2000.0
    assert system.comm_vel and system.box.boundary[2] == ["f", "f"]
    assert (system.atoms.v == [0.1, 0.2, 0.3]).all()
