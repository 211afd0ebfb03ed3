"""The extraction API (pylmp.api.lammps) gives what LAMMPS's Python module gives, for the same
deck run in both: per-atom columns, atom count, thermo values and globals."""

import os

import numpy as np
import pytest

from pylmp.api import lammps as pylmp_lammps
from pylmp.compare.library import lammps_class

pytestmark = pytest.mark.lammps

DECK = """\
atom_style sphere
boundary p p fm
newton off
comm_modify vel yes
region box block 0 4 0 4 0 6 units box
create_box 2 box
lattice sc 1.0 origin 0.5 0.5 0.5
region fill block 0 4 0 4 0 3 units box
create_atoms 1 region fill
set type 1 diameter 1.1
set group all type/fraction 2 0.5 7
set type 2 diameter 0.9
velocity all create 1.0 4928 loop geom
pair_style gran/hooke/history 2000.0 NULL 50.0 NULL 0.5 1
pair_coeff * *
timestep 0.001
fix 1 all nve/sphere
fix 2 all gravity 1.0 vector 0 0 -1
fix 3 all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 1 zplane 0.0 NULL
thermo_style custom step atoms ke pe press
run 50
"""

COLUMNS = ("id", "type", "x", "v", "f", "radius", "rmass", "omega", "torque", "image")


@pytest.fixture(scope="module")
def both(tmp_path_factory):
    cwd = os.getcwd()
    os.chdir(tmp_path_factory.mktemp("api"))
    try:
        ref = lammps_class()(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
        ref.commands_string(DECK)
        cand = pylmp_lammps(cmdargs=["-log", "none", "-screen", "none"])
        cand.commands_string(DECK)
        yield ref, cand
        ref.close()
        cand.close()
    finally:
        os.chdir(cwd)


def by_id(lmp, name):
    """The owned atoms' values in atom-id order (LAMMPS's arrays may run on into ghosts)."""
    n = lmp.extract_global("nlocal")
    ids = np.asarray(lmp.numpy.extract_atom("id")).ravel()[:n]
    values = np.array(lmp.numpy.extract_atom(name))[:n]
    return values[np.argsort(ids)]


@pytest.mark.parametrize("name", COLUMNS)
def test_per_atom_columns_identical(both, name):
    ref, cand = both
    n = ref.get_natoms()
    assert cand.get_natoms() == n == 48
    np.testing.assert_array_equal(by_id(cand, name), by_id(ref, name))


@pytest.mark.parametrize("keyword", ["step", "atoms", "ke", "pe", "press", "vol"])
def test_thermo_values_identical(both, keyword):
    ref, cand = both
    assert cand.get_thermo(keyword) == ref.get_thermo(keyword)


@pytest.mark.parametrize("name", ["ntimestep", "dt", "boxlo", "boxhi", "natoms", "units",
                                  "nlocal", "atime"])
def test_globals_identical(both, name):
    ref, cand = both
    expected = ref.extract_global(name)
    if isinstance(expected, (list, tuple)) or hasattr(expected, "__len__") and \
            not isinstance(expected, str):
        expected = [float(v) for v in expected]
    assert cand.extract_global(name) == expected
