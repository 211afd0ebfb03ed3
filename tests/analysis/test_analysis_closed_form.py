"""Closed forms for the analysis computes (pylmp alone): on a periodic simple cubic lattice of
touching grains (every distance exactly 1 = radi + radj) contact/atom counts the 6 touching
neighbors (rsq <= radsum^2 is inclusive) while coord/atom with cutoff 1 counts none (rsq <
cutoff^2 is strict); the group2 arguments count only neighbors in group2; property/local
lists each neighbor pair once and no interacting pair (interaction needs rsq < radsum^2);
displace/atom of grains drifting freely across periodic sides is v t, unwrapped."""

import numpy as np
import pytest
from setup_harness import pylmp_run

N = 4   # lattice points per side
LATTICE = f"""atom_style sphere
boundary p p p
newton {{newton}}
comm_modify vel yes
region box block 0 {N} 0 {N} 0 {N}
create_box 2 box
lattice sc 1.0
create_atoms 1 box
set type 1 type/fraction 2 0.5 4321
set group all diameter 1.0
set group all density 1.0
group two type 2
pair_style gran/hooke/history 2000.0 NULL 50.0 NULL 0.5 0
pair_coeff * *
compute ct all contact/atom
compute c2 all contact/atom two
compute ctwo two contact/atom two
compute cn all coord/atom cutoff 1.0
compute pl all property/local patom1 patom2 cutoff radius
compute pt all property/local patom1 patom2
compute nl all property/local natom1 natom2
run 0
"""


def _lattice_neighbors(x: np.ndarray) -> np.ndarray:
    """(n, 6) row indices of the 6 nearest lattice neighbors (periodic)."""
    index = {tuple(p): i for i, p in enumerate(np.rint(x).astype(int) % N)}
    steps = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]
    return np.array([[index[tuple((np.rint(p).astype(int) + s) % N)] for s in steps]
                     for p in x])


@pytest.mark.parametrize("newton", ["off", "on"])
def test_touching_lattice(newton, tmp_path):
    run = pylmp_run(LATTICE.format(newton=newton), tmp_path)
    assert run.error is None, run.error
    system = run.lmp.system
    computes = system.computes
    in_two = system.atoms.type == 2
    assert 0 < in_two.sum() < N ** 3
    neighbors = _lattice_neighbors(system.atoms.x)
    two_neighbors = in_two[neighbors].sum(axis=1)

    assert np.array_equal(computes["ct"].compute_peratom(), np.full(N ** 3, 6.0))
    assert np.array_equal(computes["c2"].compute_peratom(), two_neighbors)
    assert np.array_equal(computes["ctwo"].compute_peratom(), np.where(in_two, two_neighbors, 0))
    assert np.array_equal(computes["cn"].compute_peratom(), np.zeros(N ** 3))
    # pairs interact closer than radi + radj (strictly): none here, by either cutoff; the
    # neighbor pairs (within radi + radj + skin, skin 0.3) are the 3 N^3 lattice bonds, once
    assert len(computes["pl"].compute_local()) == 0
    assert len(computes["pt"].compute_local()) == 0
    bonds = computes["nl"].compute_local().astype(np.int64)
    assert len(bonds) == 3 * N ** 3
    assert len({tuple(sorted(b)) for b in bonds.tolist()}) == 3 * N ** 3


DRIFT = """atom_style sphere
boundary p p p
region box block 0 2 0 2 0 2
create_box 1 box
create_atoms 1 single 0.5 0.5 0.5
create_atoms 1 single 1.5 1.5 1.5
set group all diameter 0.2
set group all density 1.0
group first id 1
compute d all displace/atom
compute df first displace/atom
velocity all set 3.0 -1.25 0.5
fix 1 all nve/sphere
timestep 0.001
run 1000
"""


def test_free_drift_across_periodic_sides(tmp_path):
    run = pylmp_run(DRIFT, tmp_path)
    assert run.error is None, run.error
    system = run.lmp.system
    d = system.computes["d"].compute_peratom()
    expected = np.array([3.0, -1.25, 0.5])
    assert np.abs(d[:, :3] - expected).max() < 1e-12
    assert np.abs(d[:, 3] - np.linalg.norm(expected)).max() < 1e-12
    assert np.abs(system.atoms.image).max() >= 1      # the grains did wrap
    first = system.computes["df"].compute_peratom()
    assert np.array_equal(first[0], d[0]) and np.array_equal(first[1], np.zeros(4))


def test_redefined_compute_starts_from_now(tmp_path):
    run = pylmp_run(DRIFT + "uncompute d\ncompute d all displace/atom\n", tmp_path)
    assert run.error is None, run.error
    assert np.array_equal(run.lmp.system.computes["d"].compute_peratom(), np.zeros((2, 4)))


def test_atoms_created_later_start_from_where_they_are_made(tmp_path):
    run = pylmp_run(DRIFT + "create_atoms 1 single 1.0 0.2 1.0\nset atom 3 diameter 0.2\n"
                    "run 100\n", tmp_path)
    assert run.error is None, run.error
    d = run.lmp.system.computes["d"].compute_peratom()
    # at rest, no force: the new grain has not moved; the others drifted on 100 steps more
    assert np.array_equal(d[2], np.zeros(4))
    assert np.abs(d[:2, 0] - 3.3).max() < 1e-12
