"""fix rigid against LAMMPS (src/RIGID/fix_rigid.cpp): clumps of spheres under gravity, with the
granular pair style and a wall, per-atom x, v, omega, f and the bodies' f_ID values."""

from __future__ import annotations

import pytest
from fix_rigid_harness import Clump, Deck, run_both, worst_dump_error, worst_thermo_error

pytestmark = pytest.mark.lammps

TOL = 1e-10


def assert_same(both):
    err, step, col = worst_dump_error(both)
    assert err <= TOL, f"dump: scaled error {err:.3g} at step {step} in {col}"
    err, col = worst_thermo_error(both)
    assert err <= TOL, f"thermo: scaled error {err:.3g} in {col}"


def test_group_bodies_fall(tmp_path):
    assert_same(run_both(Deck().text(), tmp_path))


FREE = (Clump((9.5, 5.0, 5.0), [((0.0, 0.0, 0.0), 1.0, 1.0), ((0.8, 0.1, 0.0), 1.0, 1.0),
                                 ((0.3, 0.7, 0.4), 0.8, 2.0)], v=(2.0, -0.3, 0.2),
              spin=(3.0, -1.0, 2.0)),)


def free_deck(style: str, **kw) -> Deck:
    """One tumbling body crossing the periodic x boundary, no forces."""
    return Deck(fix=f"{style} single", clumps=FREE, pair=False, wall=False, gravity=None,
                boundary="p p p", nsteps=500, every=100, **kw)


@pytest.mark.parametrize("style", ["rigid", "rigid/nve"])
def test_free_body(style, tmp_path):
    assert_same(run_both(free_deck(style).text(), tmp_path))


SCENES = {
    # the bodies' x motion switched off, body 2 may not turn about z
    "force_torque_flags": Deck(fix="rigid group 3 c1 c2 c3 force 1*2 off on on "
                                   "torque 2 on on off force 3 on off on",
                               gravity="fix g all gravity 1.0 vector 1 0.5 -1", nsteps=250),
    # gravity on the centers of mass only (fix gravity disable)
    "gravity_keyword": Deck(fix="rigid group 3 c1 c2 c3 gravity g",
                            gravity="fix g all gravity 2.0 vector 0.3 0 -1 disable",
                            nsteps=250),
    "langevin": Deck(fix="rigid group 3 c1 c2 c3 langevin 0.5 1.5 0.7 4321", nsteps=250),
    "nve_langevin": Deck(fix="rigid/nve group 3 c1 c2 c3 langevin 1.0 1.0 2.0 87",
                         nsteps=250),
    "bodyforces_early": Deck(fix="rigid group 3 c1 c2 c3", after=[
        "fix_modify r bodyforces early"], nsteps=250),
    "custom_variable": Deck(fix="rigid custom v_clump", before=[
        "variable clump atom 1+(id>=4)+(id>=8)"], nsteps=250),
    # a second run with reinit no keeps the bodies; new velocities are not seen
    "reinit_no": Deck(fix="rigid group 3 c1 c2 c3 reinit no", nsteps=100, run=[
        "run 100", "velocity c1 set 0 0 0", "run 100"]),
    "reinit_yes": Deck(fix="rigid/nve group 3 c1 c2 c3 reinit yes", nsteps=100, run=[
        "run 100", "velocity c1 set 0.5 0 0", "set atom 1 omega 0 0 3", "run 100"]),
}


@pytest.mark.parametrize("name", list(SCENES))
def test_scene(name, tmp_path):
    assert_same(run_both(SCENES[name].text(), tmp_path))
