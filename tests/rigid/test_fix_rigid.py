"""fix rigid against LAMMPS (src/RIGID/fix_rigid.cpp): clumps of spheres under gravity, with the
granular pair style and a wall, per-atom x, v, omega, f and the bodies' f_ID values."""

from __future__ import annotations

import pytest
from fix_rigid_harness import Deck, run_both, worst_dump_error, worst_thermo_error

pytestmark = pytest.mark.lammps

TOL = 1e-10


def assert_same(both):
    err, step, col = worst_dump_error(both)
    assert err <= TOL, f"dump: scaled error {err:.3g} at step {step} in {col}"
    err, col = worst_thermo_error(both)
    assert err <= TOL, f"thermo: scaled error {err:.3g} in {col}"


def test_group_bodies_fall(tmp_path):
    assert_same(run_both(Deck().text(), tmp_path))
