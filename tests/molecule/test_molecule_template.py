"""The molecule command against LAMMPS: the lines it prints for template sets (offset, toff,
scale, several files), the mass, principal moments and orientation LAMMPS derives from a
template (seen through fix pour + fix rigid/small + compute rigid/local), jacobi3 and
exyz_to_q bit for bit against liblammps's own, and the ERROR texts of bad files."""

from __future__ import annotations

import ctypes
import os
import random
import re
from pathlib import Path

import numpy as np
import pytest
from error_decks import lammps_errors, pylmp_error
from shared_harness import run_deck

from pylmp.compare.diff import read_dump
from pylmp.compare.engines import run_lammps
from pylmp.compare.testing import run_both
from pylmp.math_eigen import exyz_to_q, jacobi3

pytestmark = pytest.mark.lammps

TEMPLATES = Path(__file__).parent / "templates"
FILES = [TEMPLATES / "molecule.vshape", TEMPLATES / "molecule.data"]
BOX = """units lj
atom_style sphere
region box block 0 10 0 10 0 10
create_box 3 box
"""
SETS = BOX + """
molecule a molecule.vshape
molecule b molecule.data scale 2.0 toff 1
molecule c molecule.vshape offset 2 0 0 0 0 molecule.data scale 0.5 mixed.mol
"""
MIXED = """# units = si mixed sections, comments and a set of molecules

3 atoms # three
# a comment line
1.5 mass

Coords

1 0 0 0
3 1 0 0   # out of order
2 0 1.5 0

Types

1 1
2 2
3 1

Molecules

1 4
2 0
3 7

Charges

1 0.5
2 -0.5
3 0

Diameters

1 1.0
2 0.5
3 1.2
"""


def test_printed_lines_of_template_sets(tmp_path):
    (tmp_path / "mixed.mol").write_text(MIXED)
    ref, cand = run_both(SETS, tmp_path, files=FILES + [tmp_path / "mixed.mol"])

    def block(text):
        lines = text.splitlines()
        return [re.sub(r" \(\S+:\d+\)$", "", line)
                for line in lines[lines.index("Read molecule template a:"):]
                if "wall time" not in line]
    assert block(cand.stdout) == block(ref.stdout)
    assert "WARNING: Inconsistent units in data file: current = lj, data file = si" in \
        cand.stdout


POUR = """units lj
atom_style sphere
atom_modify map array
boundary p p f
comm_modify vel yes cutoff 8.0
fix prop all property/atom mol ghost yes
region box block 0 20 0 20 0 20
create_box 1 box
pair_style gran/hooke 2000.0 NULL 50.0 NULL 0.5 0
pair_coeff * *
molecule m {file} {keywords}
fix g all gravity 1.0 vector 0 0 -1
fix r all rigid/small molecule mol m
region ins block 3 17 3 17 5 17
fix p all pour 3 0 4767 region ins mol m rigid r
compute rl all rigid/local r id mass x y z inertiax inertiay inertiaz quatw quati quatj quatk
dump d all local 1 rl.dump c_rl[1] c_rl[2] c_rl[3] c_rl[4] c_rl[5] c_rl[6] c_rl[7] c_rl[8] &
    c_rl[9] c_rl[10] c_rl[11] c_rl[12]
dump_modify d format float %.17g
dump a all custom 1 at.dump id mol x y z
dump_modify a format float %.17g sort id
run 1
"""


def _rotate(q, v):
    """v rotated by unit quaternion q (w, x, y, z)."""
    w, x, y, z = q
    m = np.array([[w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y)],
                  [2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x)],
                  [2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z]])
    return v @ m.T


@pytest.mark.parametrize("name, keywords", [("molecule.vshape", ""),
                                            ("molecule.data", ""),
                                            ("molecule.vshape", "scale 1.5")])
def test_mass_inertia_and_body_frame_as_lammps_derives_them(tmp_path, name, keywords):
    """LAMMPS's bodies poured from the template carry its masstotal and principal moments
    (FixRigidSmall::set_molecule copies them); each body's atoms sit at the COM plus the
    body quaternion applied to the template's dxbody."""
    deck = POUR.format(file=name, keywords=keywords)
    ref = run_lammps(deck, tmp_path / "lammps", files=FILES)
    assert ref.returncode == 0, ref.stdout[-2000:]
    run = run_deck(BOX + f"molecule m {name} {keywords}", tmp_path / "pylmp",
                   files={f.name: f.read_text() for f in FILES})
    template = run.lmp.system.molecules["m"][0]
    template.compute_mass()
    template.compute_com()
    template.compute_inertia()
    text = (tmp_path / "lammps" / "rl.dump").read_text()
    bodies = np.loadtxt(text.rsplit("ITEM: ENTRIES", 1)[1].splitlines()[1:], ndmin=2)
    assert len(bodies) == 3
    for body in bodies:
        assert body[1] == template.masstotal
        assert list(body[5:8]) == template.inertia
    frame = read_dump(tmp_path / "lammps" / "at.dump")[-1]
    x = frame.data[:, [frame.columns.index(c) for c in ("x", "y", "z")]]
    mol = frame.data[:, frame.columns.index("mol")].astype(int)
    for k, body in enumerate(bodies):
        mine = x[mol == k + 1]
        expected = body[2:5] + _rotate(body[8:12], template.dxbody)
        assert np.abs(mine - expected).max() < 1e-12 * max(1.0, np.abs(x).max())
    run.lmp.release()


def _liblammps():
    from pylmp.compare.library import lammps_class
    lammps_class()
    import lammps
    return ctypes.CDLL(os.path.join(os.path.dirname(lammps.__file__), "liblammps.so"))


def test_jacobi3_and_exyz_to_q_bit_identical_to_liblammps():
    lib = _liblammps()
    ref_jacobi = getattr(lib, "_ZN9MathEigen7jacobi3EPA3_KdPdPA3_di")
    ref_q = getattr(lib, "_ZN9MathExtra9exyz_to_qEPdS0_S0_S0_")
    rng = random.Random(7)
    for _ in range(3000):
        a = [[0.0] * 3 for _ in range(3)]
        for i in range(3):
            for j in range(i, 3):
                a[i][j] = a[j][i] = rng.choice(
                    [rng.uniform(-5.0, 5.0), 0.0, 1.0, rng.uniform(0.0, 1e-9)])
        for sort in (-1, 0, 1):
            evals = (ctypes.c_double * 3)()
            evecs = (ctypes.c_double * 9)()
            failed = ref_jacobi((ctypes.c_double * 9)(*sum(a, [])), evals, evecs, sort)
            mine, vectors, my_failed = jacobi3(a, sort)
            assert list(evals) == mine and list(evecs) == sum(vectors, [])
            assert bool(failed) == my_failed
        axes = [[vectors[k][i] for k in range(3)] for i in range(3)]
        q = (ctypes.c_double * 4)()
        ref_q(*[(ctypes.c_double * 3)(*v) for v in axes], q)
        assert list(q) == exyz_to_q(*axes)


BAD_FILES = {
    "t1.mol": "title\n\n2 atoms\n\nCoords\n\n1 0 0 0\n2 1 0 0\n\nTypes\n\n1 1\n2 4\n",
    "t2.mol": "title\n\n2 atoms\n1 bonds\n\nCoords\n\n1 0 0 0\n2 1 0 0\n\nBonds\n\n1 1 1 2\n",
    "t3.mol": "title\n\n2 atoms\n\nCoords\n\n1 0 0 0\n2 1 0 0.5\n",
    "t4.mol": "title\n\n2 atoms\n\nCoords\n\n1 0 0 0\n2 1 0\n",
    "t5.mol": "title\n\n2 atoms\n\nCoords\n\n1 0 0 0\n1 1 0 0\n",
    "t6.mol": "title\n\n2 atoms\n\nCoordz\n\n1 0 0 0\n2 1 0 0\n",
    "t7.mol": "title\n\n2 atoms\n3.0 masss\n\nCoords\n\n1 0 0 0\n2 1 0 0\n",
    "t8.mol": "title\n\n\nCoords\n\n1 0 0 0\n2 1 0 0\n",
    "t9.mol": "title\n\n2 atoms\n\nDiameters\n\n1 1\n2 -1\n",
    "t10.mol": "title\n\n2 atoms\n\nMasses\n\n1 1\n2 0\n",
    "t11.mol": "title\n\n2 atoms\n\nMolecules\n\n1 1\n2 -2\n",
    "t12.mol": "title\n\n2 atoms\n\nCoords\n\n1 0 0 0\n2 1 0 0\n\nAtoms\n\n",
    "t14.mol": "title\n\n2 atoms\n\nTypes\n\n1 1\n2 0\n",
    "t15.mol": "title\n\n2 atoms\n1 2 3 4 5 x inertia\n",
    "t16.mol": "title\n\n2 atoms\n\nCoords\n\n1 0 0 x\n2 1 0 0\n",
    "t18.mol": "title\n\n2 atoms\n2 atom types\n",
    "t19.mol": "title\n\n2 atoms\n\nCoords\n\n1 0 0 0\nMasses\n",
    "t20.mol": "title\n\n2 atoms\n\nCharges\n\n1 0.5\n7 1\n",
    "t21.mol": "title\n\n2 atoms\n\nFragments\n\nf 1\n",
    "t22.mol": "title\n\n2 atoms\n1 fragments\n\nFragments\n\nf 1 3\n",
    "t23.mol": "title\n\n2 atoms\n1 fragments\n\nCoords\n\n1 0 0 0\n2 1 0 0\n",
    "t24.mol": "title\n\n2 atoms\n\nTypes\n\n1 1\n2 a\n",
    "t25.mol": "title\n\n2 atoms\n\n3 4\n\n",
    "t26.mol": "title\n\n2 atoms\n1 2 3 com\n",
    "t27.mol": "title\n\n2 atoms\n",
    "t28.mol": "title\n\n2 atoms\n\nMolecules\n\n1 1\n2 1.5\n",
}
ERROR_DECKS = [BOX + line for line in (
    "molecule a molecule.vshape\nmolecule a molecule.vshape",
    "molecule a-b molecule.vshape", "molecule a", "molecule a nofile.txt",
    "molecule a molecule.vshape toff -1", "molecule a molecule.vshape scale 0",
    "molecule a molecule.vshape offset 1 2", "molecule a molecule.vshape toff",
    "molecule a molecule.vshape boff -2", "molecule a molecule.vshape foo",
    "molecule a molecule.vshape toff 3",
)] + [
    "units lj\natom_style sphere\nmolecule a t2.mol",
    "units lj\ndimension 2\natom_style sphere\nregion box block 0 10 0 10 -0.5 0.5\n"
    "create_box 1 box\nmolecule a t3.mol",
    "units lj\ndimension 2\natom_style sphere\nregion box block 0 10 0 10 -0.5 0.5\n"
    "create_box 1 box\nmolecule a t26.mol",
] + [BOX + f"molecule a {name}" for name in BAD_FILES if name not in ("t3.mol", "t26.mol")]


def test_error_texts(tmp_path):
    roots = {"lammps": tmp_path / "lammps", "pylmp": tmp_path / "pylmp"}
    for k in range(len(ERROR_DECKS)):
        for work in (roots["lammps"] / f"deck{k}", roots["pylmp"] / str(k)):
            work.mkdir(parents=True, exist_ok=True)
            for name, text in BAD_FILES.items():
                (work / name).write_text(text)
            for f in FILES:
                (work / f.name).write_text(f.read_text())
    expected = lammps_errors(ERROR_DECKS, roots["lammps"])
    got = [pylmp_error(deck, roots["pylmp"] / str(k)) for k, deck in enumerate(ERROR_DECKS)]
    assert [e and e.splitlines()[0] for e in expected] == got
    assert all(e is not None for e in expected)
