"""create_atoms ... mol ID seed against LAMMPS: single (with rotate), random (region,
overlap, maxtry), region and box lattices, in 3d and 2d, periodic and shrink-wrapped: atom IDs,
types, molecule IDs, positions, image flags, radii and masses byte-identical in dumps and data
files; delete_atoms mol yes taking whole molecules; compute chunk/atom molecule; and the
ERROR texts of bad uses."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from error_decks import lammps_errors, pylmp_error

from pylmp.compare.testing import run_both

pytestmark = pytest.mark.lammps

TEMPLATES = Path(__file__).parent / "templates"
FILES = [TEMPLATES / "molecule.vshape", TEMPLATES / "molecule.data"]
TRIMER = """trimer with its own molecule IDs and sizes

3 atoms

Coords

1 0 0 0
2 1 0 0.3
3 0 1.2 0

Types

1 1
2 2
3 1

Charges

1 0.5
2 -0.5
3 0

Diameters

1 1
2 0.5
3 1.2

Molecules

1 1
2 3
3 3
"""
DUMP = """
dump d all custom 1 c.dump id type mol x y z radius mass ix iy iz q
dump_modify d format float %.17g sort id
run 0
write_data c.data
"""
SCENE_3D = """units lj
atom_style sphere
boundary p p {zboundary}
fix prop all property/atom mol q ghost yes
lattice sc 0.2
region box block 0 10 0 10 0 10 units box
create_box 3 box
molecule v molecule.vshape
molecule d molecule.data
molecule t trimer.mol
create_atoms 0 single 2 2 2 mol v 1234 units box
create_atoms 1 single 5 5 5 mol t 99 units box rotate 30 1 1 0
create_atoms 0 random 6 321 NULL mol d 777 overlap 1.0 maxtry 50 units box
region r block 0 8 0 8 6 10 units box
create_atoms 1 region r mol t 4242
create_atoms 0 random 40 55 NULL mol v 8 overlap 0.3 maxtry 20
create_atoms 0 random 3 56 NULL mol t 9 units box
region cut block 0 2 0 10 0 10 units box
delete_atoms region cut mol yes compress no
"""
SCENE_2D = """units lj
dimension 2
atom_style sphere
boundary p s p
fix prop all property/atom mol q ghost yes
lattice sq 0.05
region box block 0 30 0 20 -0.5 0.5 units box
create_box 2 box
molecule v molecule.vshape
create_atoms 0 random 30 4767 NULL mol v 3456 overlap 0.5 maxtry 100 units box
region low block 0 30 0 8 -0.5 0.5 units box
create_atoms 1 region low mol v 17
create_atoms 0 single 15 15 0 mol v 4 units box rotate 90 0 0 1
"""


def _compare(tmp_path, deck):
    (tmp_path / "trimer.mol").write_text(TRIMER)
    ref, cand = run_both(deck + DUMP, tmp_path, files=FILES + [tmp_path / "trimer.mol"])
    assert (cand.workdir / "c.dump").read_text() == (ref.workdir / "c.dump").read_text()
    data = [(r.workdir / "c.data").read_text().splitlines()[1:] for r in (ref, cand)]
    assert data[0] == data[1]
    created = [[re.sub(r" \(\S+:\d+\)$", "", line) for line in r.stdout.splitlines()
                if line.startswith(("Created", "Deleted", "WARNING: Only"))] for r in (ref, cand)]
    assert created[0] == created[1]


@pytest.mark.parametrize("zboundary", ["p", "s"])
def test_molecules_created_as_lammps_creates_them_3d(tmp_path, zboundary):
    _compare(tmp_path, SCENE_3D.format(zboundary=zboundary))


def test_molecules_created_as_lammps_creates_them_2d(tmp_path):
    _compare(tmp_path, SCENE_2D)


BASE = """units lj
atom_style sphere
region box block 0 10 0 10 0 10
create_box 2 box
molecule v molecule.vshape
"""
ERROR_DECKS = [BASE + line for line in (
    "create_atoms 0 single 1 1 1 mol nope 5",
    "create_atoms 0 single 1 1 1 mol v",
    "create_atoms 2 single 1 1 1 mol v 5",
    "create_atoms -1 single 1 1 1 mol v 5",
    "create_atoms 0 single 1 1 1 mol v 0",
    "create_atoms 0 single 1 1 1 mol v 5 rotate 10 0 0 0",
    "create_atoms 0 single 1 1 1 mol v 5 rotate 10 0 0",
    "molecule n nocoords.mol\ncreate_atoms 0 single 1 1 1 mol n 5",
    "molecule n notypes.mol\ncreate_atoms 0 single 1 1 1 mol n 5",
)] + ["units lj\ndimension 2\natom_style sphere\nregion box block 0 10 0 10 -0.5 0.5\n"
      "create_box 1 box\nmolecule v molecule.vshape\n"
      "create_atoms 0 single 1 1 0 mol v 5 rotate 10 1 0 0"]
BAD = {"nocoords.mol": "t\n\n1 atoms\n\nTypes\n\n1 1\n",
       "notypes.mol": "t\n\n1 atoms\n\nCoords\n\n1 0 0 0\n"}


def test_error_texts(tmp_path):
    roots = [tmp_path / "lammps", tmp_path / "pylmp"]
    for k in range(len(ERROR_DECKS)):
        for work in (roots[0] / f"deck{k}", roots[1] / str(k)):
            work.mkdir(parents=True, exist_ok=True)
            for name, text in BAD.items():
                (work / name).write_text(text)
            for f in FILES:
                (work / f.name).write_text(f.read_text())
    expected = lammps_errors(ERROR_DECKS, roots[0])
    got = [pylmp_error(deck, roots[1] / str(k)) for k, deck in enumerate(ERROR_DECKS)]
    assert [e and e.splitlines()[0] for e in expected] == got
    assert all(e is not None for e in expected)


CHUNKS = """units lj
atom_style sphere
fix prop all property/atom mol ghost yes
region box block 0 10 0 10 0 10 units box
create_box 3 box
molecule d molecule.data
create_atoms 0 random 8 321 NULL mol d 777 units box
create_atoms 1 single 5 5 5 units box
region half block 0 5 0 10 0 10 units box
compute c all chunk/atom molecule
compute c2 all chunk/atom molecule region half compress yes
fix a all ave/chunk 1 1 1 c density/number mass vx file mol.chunk
fix b all ave/chunk 1 1 1 c2 mass vx file mol2.chunk
run 0
"""


def test_chunks_by_molecule(tmp_path):
    """compute chunk/atom molecule over the created molecules: fix ave/chunk files
    identical."""
    ref, cand = run_both(CHUNKS, tmp_path, files=FILES)
    for name in ("mol.chunk", "mol2.chunk"):
        assert (cand.workdir / name).read_text() == (ref.workdir / name).read_text()
