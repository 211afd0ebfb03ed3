"""Region.set_velocity / velocity_contact against LAMMPS: fix wall/gran/region (hooke, no
tangential force: xmu 0) on still atoms touching a moving, rotating or growing region gives
F = (kn overlap - gamman meff vn) n per contact, with vn the normal speed of the atom relative
to the wall; the wall's velocity is all that the damping term sees."""

import numpy as np
import pytest
from region_harness import BOX, lammps_wall_forces, pylmp_with

pytestmark = pytest.mark.lammps

KN, GAMMAN, RADIUS, STEPS = 1000.0, 50.0, 0.5, 3
FIX = f"fix w all wall/gran/region hooke {KN} NULL {GAMMAN} NULL 0.0 0 region R\n"
MOTION = ("variable d equal 0.002*step\nvariable t equal 0.003*step\n"
          "variable rr equal 3+0.001*step\nvariable zero equal 0\n")
CASES = {
    "moving_block": ("region R block 2 8 2 8 2 8 move v_d NULL v_d\n",
                     [[2.3, 5.0, 5.0], [5.0, 7.7, 5.0], [5.0, 5.0, 7.8], [7.6, 2.4, 5.0]]),
    "rotating_cylinder": ("region R cylinder z 5 5 3 0 10 rotate v_t 5 0 0 1 1 2\n",
                          [[7.6, 5.0, 5.0], [5.0, 2.4, 3.0], [3.0, 6.9, 6.0]]),
    "turning_prism": ("region R prism 2 8 2 8 2 8 1 0 0 rotate v_t 4 4 4 0 0 1 move NULL v_d NULL\n",
                      [[5.0, 5.0, 2.3], [5.5, 7.7, 5.0], [2.8, 5.0, 5.0]]),
    "growing_sphere": ("region R sphere 5 5 5 v_rr rotate v_zero 0 0 0 0 0 1\n",
                       [[5.0, 5.0, 7.6], [2.4, 5.0, 5.0]]),
    "growing_sphere_still": ("region R sphere 5 5 5 v_rr\n", [[5.0, 5.0, 7.6], [5.0, 2.4, 5.0]]),
    "growing_cylinder": ("region R cylinder y 5 5 v_rr 1 9 move v_d NULL NULL\n",
                         [[7.6, 5.0, 5.0], [5.0, 1.3, 5.0]]),
}


def _expected_forces(setup, points):
    lmp = pylmp_with(BOX + MOTION + setup)
    region = lmp.system.regions["R"]
    for step in range(STEPS + 1):
        lmp.system.ntimestep = step
        region.prematch()
        region.set_velocity()
    x = np.array(points, dtype=float)
    contacts = region.surface(x, RADIUS)
    vwall = region.velocity_contact(x, contacts)
    normal = contacts.delta / contacts.r[:, None]
    vn = np.einsum("ij,ij->i", -vwall, normal)
    meff = 4.0 / 3.0 * np.pi * RADIUS**3
    fn = KN * (RADIUS - contacts.r) - GAMMAN * meff * vn
    forces = np.zeros_like(x)
    np.add.at(forces, contacts.atom, fn[:, None] * normal)
    return forces, contacts


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    cases = {name: (MOTION + setup, np.array(points, dtype=float), STEPS)
             for name, (setup, points) in CASES.items()}
    return lammps_wall_forces(cases, tmp_path_factory.mktemp("velocity"), fix=FIX,
                              atoms_setup=f"set group all diameter {2 * RADIUS}\n")


@pytest.mark.parametrize("name", list(CASES))
def test_wall_velocity_as_lammps_fix_wall_gran_region_sees_it(name, reference):
    assert not isinstance(reference[name], str), f"LAMMPS failed: {reference[name]}"
    got, contacts = _expected_forces(*CASES[name])
    assert contacts.count(len(got)).min() >= 1
    np.testing.assert_allclose(got, reference[name], rtol=0, atol=1e-9)
