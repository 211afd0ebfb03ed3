"""pylmp.engine.walls.wall_contacts, the entry point of the wall contact law for any list of
contacts (fix wall/gran's one per atom, a region wall's one per surface in reach): contacts of
one atom with several walls add up as the walls would one by one, each on its own history
slot; a contact out of reach zeroes only its own slot."""

import numpy as np
import pytest

from pylmp.engine import law, walls

MODELS = {"hooke": (False, False), "hooke/history": (False, True),
          "hertz/history": (True, True)}


def _model(style):
    hertz, history = MODELS[style]
    kn = 200000.0 if hertz else 2000.0
    return law.ContactModel.classic(hertz, history, kn, kn * 2.0 / 7.0, 50.0, 25.0, 0.3, False)


def _atoms(rng, n):
    return (rng.uniform(-1.0, 1.0, (n, 3)), rng.uniform(-3.0, 3.0, (n, 3)),
            rng.uniform(0.4, 0.6, n), rng.uniform(0.5, 2.0, n))


@pytest.mark.parametrize("style", sorted(MODELS))
def test_contacts_with_several_walls_add_up(style):
    """Each atom touches a flat wall, a concave and a convex curved one (LAMMPS's rwall < 0 and
    > 0), each moving; the list of all contacts (history slot atom * 3 + wall) gives the forces,
    torques and histories of the three walls applied in turn."""
    model = _model(style)
    rng = np.random.default_rng(7)
    n = 5
    v, omega, radius, mass = _atoms(rng, n)
    nwall = 3
    atoms = np.repeat(np.arange(n), nwall)
    normals = rng.normal(size=(n * nwall, 3))
    normals /= np.linalg.norm(normals, axis=1)[:, None]
    gaps = radius[atoms] * rng.uniform(0.95, 0.99, n * nwall)
    dels = normals * gaps[:, None]
    rwalls = np.tile([0.0, -8.0, 8.0], n)
    vwalls = rng.uniform(-0.5, 0.5, (n * nwall, 3))
    slots = atoms * nwall + np.tile(np.arange(nwall), n)
    history = rng.uniform(-1e-3, 1e-3, (n * nwall, 3)) if model.history else np.zeros((0, 3))

    f_list, t_list, h_list = np.zeros((n, 3)), np.zeros((n, 3)), history.copy()
    walls.wall_contacts(model, atoms, dels, rwalls, vwalls, slots, h_list, v, omega, f_list,
                        t_list, radius, mass, 0.001, True)
    f_each, t_each, h_each = np.zeros((n, 3)), np.zeros((n, 3)), history.copy()
    for wall in range(nwall):
        pick = np.arange(wall, n * nwall, nwall)
        for c in pick:   # one wall at a time, its contacts in atom order as in the list
            one = slice(c, c + 1)
            walls.wall_contacts(model, atoms[one], dels[one], rwalls[one], vwalls[one],
                                slots[one], h_each, v, omega, f_each, t_each, radius, mass,
                                0.001, True)
    # the sums differ only in the order of the additions into f and torque
    assert np.allclose(f_list, f_each, rtol=1e-14, atol=0.0)
    assert np.allclose(t_list, t_each, rtol=1e-14, atol=0.0)
    assert np.array_equal(h_list, h_each)
    assert np.all(np.abs(f_list) > 0.0)
    if model.history:
        assert not np.array_equal(h_list, history)   # every contact's own slot advanced


def test_a_contact_out_of_reach_zeroes_only_its_slot():
    model = _model("hooke/history")
    rng = np.random.default_rng(3)
    v, omega, radius, mass = _atoms(rng, 1)
    dels = np.array([[0.0, 0.0, 0.9 * radius[0]], [2.0 * radius[0], 0.0, 0.0]])
    history = np.full((4, 3), 1e-4)
    f, t = np.zeros((1, 3)), np.zeros((1, 3))
    walls.wall_contacts(model, np.zeros(2, np.int64), dels, np.zeros(2), np.zeros((2, 3)),
                        np.array([1, 2]), history, v, omega, f, t, radius, mass, 0.001, True)
    assert np.all(history[2] == 0.0)
    assert np.all(history[[0, 3]] == 1e-4)
    assert not np.array_equal(history[1], np.full(3, 1e-4))
