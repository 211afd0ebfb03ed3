"""The half neighbor list against brute force over periodic images: every pair of grains
(or grain and image, itself included) within radi + radj + skin is listed, with the right
multiplicity (newton off: owned-ghost pairs by both owners), and nothing else; radii spanning
1:20, boxes smaller than the cutoff, 2d and 3d, exclusions."""

import itertools
from collections import Counter

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from pair_harness import InProcess, Scene


def brute_force(x, radius, lo, hi, periodic, skin, dimension, excluded):
    """Counter of unordered pairs {(i, 0), (j, image)} within radi + radj + skin."""
    prd = hi - lo
    cutmax = 2 * radius.max() + skin
    reach = [int(np.ceil(cutmax / prd[d])) if periodic[d] and d < dimension else 0
             for d in range(3)]
    found = Counter()
    n = len(x)
    for image in itertools.product(*[range(-r, r + 1) for r in reach]):
        shift = np.array(image) * prd
        for i in range(n):
            for j in range(n):
                if i == j and image == (0, 0, 0):
                    continue
                if excluded(i, j):
                    continue
                d = x[i] - (x[j] + shift)
                cut = radius[i] + radius[j] + skin
                if d @ d <= cut * cut:
                    found[_key(i, j, image)] += 1
    # each unordered pair was seen from both ends
    return Counter({k: v // 2 for k, v in found.items()})


def _key(i, j, image):
    back = tuple(-c for c in image)
    return min((i, j, tuple(image)), (j, i, back))


def listed(lmp):
    nlist = lmp.neighbor.list
    n = nlist.nlocal
    owner = np.concatenate([np.arange(n), _owners(nlist)])
    prd = lmp.system.box.prd
    x = lmp.system.atoms.x
    count = Counter()
    for i in range(n):
        for j in nlist.jlist[nlist.first[i]:nlist.first[i + 1]]:
            o = owner[j]
            image = tuple(int(c) for c in np.rint((nlist.xall[j] - x[o]) / prd))
            count[_key(i, int(o), image)] += 1
    return count


def _owners(nlist):
    from pylmp.engine.neighbor_kernels import owners
    return owners(nlist.src, nlist.nlocal)


@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(seed=st.integers(0, 10**6), n=st.integers(2, 40), dimension=st.sampled_from([2, 3]),
       periodic=st.tuples(st.booleans(), st.booleans(), st.booleans()),
       newton=st.booleans(), side=st.floats(1.5, 8.0), skin=st.floats(0.0, 0.5),
       exclude=st.booleans())
def test_list_matches_brute_force(seed, n, dimension, periodic, newton, side, skin, exclude):
    rng = np.random.default_rng(seed)
    lo = np.zeros(3)
    hi = np.array([side, side * rng.uniform(0.7, 1.3), side * rng.uniform(0.7, 1.3)])
    if dimension == 2:
        lo[2], hi[2] = -0.5, 0.5
    x = lo + rng.uniform(0, 1, (n, 3)) * (hi - lo)
    if dimension == 2:
        x[:, 2] = 0.0
    radius = 0.05 * rng.uniform(1.0, 20.0, n)       # radii spanning 1:20
    boundary = " ".join("p" if periodic[d] else "f" for d in range(3))
    if dimension == 2:
        boundary = boundary[:4] + "p"
    scene = Scene(x, radius, lo, hi, dimension=dimension, boundary=boundary, ntypes=2,
                  newton=newton)
    lmp = InProcess(scene, np.ones(n), radius)
    for line in [f"neighbor {skin!r} bin", "pair_style gran/hooke 1.0 NULL 0.0 NULL 0.5 0",
                 "pair_coeff * *"] + (["neigh_modify exclude type 1 2"] if exclude else []):
        lmp.command(line)
    lmp.run(0)
    atoms = lmp.system.atoms      # as the run left them (sorted spatially)

    def excluded(i, j):
        return exclude and atoms.type[i] != atoms.type[j]

    expected = brute_force(atoms.x, atoms.radius, lo, hi,
                           [b == "p" for b in boundary.split()], skin, dimension, excluded)
    got = listed(lmp)
    owned_ghost = {k for k in expected if k[2] != (0, 0, 0)}
    if not newton:     # both owners list an owned-ghost pair
        expected = Counter({k: v * (2 if k in owned_ghost else 1) for k, v in expected.items()})
    assert got == expected
