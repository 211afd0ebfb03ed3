"""Region.surface and Region.velocity_contact against closed forms: distances, directions and
radii of curvature per style, per-atom cutoffs, open faces, the moved/rotated frame, and the
wall velocity of moving, rotating and growing regions."""

import math

import numpy as np
import pytest
from region_harness import BOX, pylmp_with

RNG = np.random.default_rng(3)


def region(spec: str, extra: str = "", step: int = 0):
    lmp = pylmp_with(BOX + extra + f"region R {spec}\n")
    lmp.system.ntimestep = step
    reg = lmp.system.regions["R"]
    reg.prematch()
    return lmp, reg


def one(reg, point, cutoff):
    c = reg.surface(np.array([point], dtype=float), cutoff)
    return [(float(c.r[k]), c.delta[k].tolist(), float(c.radius[k]), int(c.iwall[k]))
            for k in range(len(c))]


def test_block_faces_in_lammps_order_with_their_distances():
    _, reg = region("block 2 8 3 7 4 6")
    got = one(reg, (2.5, 6.75, 5.0), 1.0)        # the z faces are 1.0 away: not < cutoff
    assert got == [(0.5, [0.5, 0.0, 0.0], 0.0, 0), (0.25, [0.0, -0.25, 0.0], 0.0, 3)]
    corner = one(region("block 2 8 3 7 4 6 side out")[1], (1.0, 2.0, 7.0), 2.0)
    assert corner == [(pytest.approx(math.sqrt(3.0)), [-1.0, -1.0, 1.0], 0.0, 0)]
    # x-lo open: the nearest closed faces are the y-lo and z-lo edges (a tie: y-lo, first)
    opened = one(region("block 2 8 3 7 4 6 side out open 1")[1], (1.5, 4.0, 5.0), 2.0)
    assert opened == [(pytest.approx(math.hypot(0.5, 1.0)), [-0.5, 1.0, 0.0], 0.0, 0)]
    closed = one(region("block 2 8 3 7 4 6 side out")[1], (1.5, 4.0, 5.0), 2.0)
    assert closed == [(0.5, [-0.5, 0.0, 0.0], 0.0, 0)]


def test_sphere_and_its_outside():
    _, reg = region("sphere 5 5 5 3")
    (r, d, rad, iw), = one(reg, (5.0, 5.0, 7.5), 1.0)
    assert (r, d, rad, iw) == (0.5, pytest.approx([0.0, 0.0, -0.5]), -3.0, 0)
    (r, d, rad, _), = one(region("sphere 5 5 5 3 side out")[1], (5.0, 9.0, 5.0), 1.5)
    assert (r, d, rad) == (1.0, [0.0, 1.0, 0.0], 3.0)


def test_cylinder_side_caps_and_open_side():
    _, reg = region("cylinder z 5 5 2 1 9")
    got = one(reg, (6.5, 5.0, 1.25), 1.0)
    assert got == [(0.5, pytest.approx([-0.5, 0.0, 0.0]), -4.0, 2),
                   (0.25, [0.0, 0.0, 0.25], 0.0, 0)]
    assert one(region("cylinder z 5 5 2 1 9 open 3")[1], (6.5, 5.0, 1.25), 1.0) == [got[1]]
    (r, d, rad, _), = one(region("cylinder x 5 5 2 1 9 side out")[1], (9.5, 5.0, 8.0), 2.0)
    assert r == pytest.approx(math.hypot(0.5, 1.0)) and d == pytest.approx([0.5, 0.0, 1.0])
    assert rad == 4.0      # LAMMPS's crad: twice the radius on the curved side


def test_cone_side_is_the_nearest_point_of_the_slant_line():
    _, reg = region("cone z 5 5 1 3 2 6")            # radius 1 + (z-2)/2
    x = np.array([[5.0 + 1.5, 5.0, 4.0]])            # radius there 2: 0.5 inside
    c = reg.surface(x, 1.0)
    side = c.iwall == 2
    slope = math.atan(0.5)                            # the slant's angle to the axis
    assert c.r[side][0] == pytest.approx(0.5 * math.cos(slope))
    normal = c.delta[side][0] / c.r[side][0]
    assert normal == pytest.approx([-math.cos(slope), 0.0, math.sin(slope)])
    out = region("cone z 5 5 1 3 2 6 side out")[1].surface(np.array([[5.0, 5.0, 1.5]]), 1.0)
    assert np.isnan(out.r).all() or len(out) == 0   # on the axis LAMMPS finds no contact


def test_prism_faces_are_planes_through_the_tilted_edges():
    _, reg = region("prism 0 4 0 4 0 4 2 0 0")
    # the x-lo face passes through (0,0) and (2,4) in the xy plane
    p = np.array([[1.5, 2.0, 2.0]])
    c = reg.surface(p, 0.6)
    normal = np.array([4.0, -2.0, 0.0]) / math.sqrt(20.0)
    dist = (p[0] - [0.0, 0.0, 0.0]) @ normal
    assert c.iwall.tolist() == [4]
    assert c.r[0] == pytest.approx(dist) and c.delta[0] == pytest.approx(dist * normal)


def test_plane_both_sides():
    _, reg = region("plane 5 5 5 0 3 4")
    (r, d, _, _), = one(reg, (1.0, 5.0 + 0.3, 5.0 + 0.4), 1.0)
    assert r == pytest.approx(0.5) and d == pytest.approx([0.0, 0.3, 0.4])
    assert one(reg, (1.0, 4.0, 4.0), 1.0) == []
    (r, d, _, _), = one(region("plane 5 5 5 0 3 4 side out")[1], (1.0, 4.7, 4.6), 1.0)
    assert r == pytest.approx(0.5) and d == pytest.approx([0.0, -0.3, -0.4])


def test_union_drops_contacts_inside_the_other_region_and_offsets_iwall():
    extra = "region a block 2 5 2 8 2 8\nregion b block 5 8 2 8 2 8\n"
    _, reg = region("union 2 a b", extra)
    got = one(reg, (5.2, 5.0, 2.1), 0.5)   # the shared face x = 5 is inside the union
    assert got == [(pytest.approx(0.1), [0.0, 0.0, pytest.approx(0.1)], 0.0, 6 + 4)]


def test_per_atom_cutoffs():
    _, reg = region("sphere 5 5 5 3")
    x = np.array([[5.0, 5.0, 7.5], [5.0, 5.0, 7.5]])
    c = reg.surface(x, np.array([0.4, 0.6]))
    assert c.atom.tolist() == [1]


def test_rotated_block_surface_equals_the_block_it_was_turned_into():
    extra = "variable t equal PI/2*step\n"
    _, turned = region("block 2 8 4 6 3 7 rotate v_t 5 5 5 0 0 1", extra, step=1)
    _, fixed = region("block 4 6 2 8 3 7")
    x = RNG.uniform(3.0, 7.0, size=(200, 3))
    x = x[fixed.match_points(x)]
    a, b = turned.surface(x, 0.8), fixed.surface(x, 0.8)
    assert len(a) == len(b) > 20
    order_a = np.lexsort((a.r, a.atom))
    order_b = np.lexsort((b.r, b.atom))
    np.testing.assert_allclose(a.delta[order_a], b.delta[order_b], atol=1e-12)


def test_moved_sphere_is_the_sphere_at_the_moved_centre():
    extra = "variable d equal 0.5*step\n"
    _, moved = region("sphere 4 5 5 2 move v_d NULL v_d", extra, step=2)
    _, fixed = region("sphere 5 5 6 2")
    x = RNG.uniform(2.0, 8.0, size=(300, 3))
    a, b = moved.surface(x, 1.0), fixed.surface(x, 1.0)
    assert a.atom.tolist() == b.atom.tolist() and len(a) > 10
    np.testing.assert_allclose(a.delta, b.delta, atol=1e-13)


def test_wall_velocity_of_moving_rotating_and_growing_regions():
    extra = ("variable d equal 0.01*step\nvariable t equal 0.02*step\n"
             "variable rr equal 2+0.03*step\n")
    lmp, reg = region("cylinder z 5 5 2 0 10 move v_d NULL NULL rotate v_t 5 5 0 0 0 1",
                      extra, step=0)
    reg.set_velocity()
    dt = lmp.system.dt
    lmp.system.ntimestep = 1
    reg.prematch()
    reg.set_velocity()
    x = np.array([[5.0 + 0.01 + 1.5, 5.0, 5.0]])
    c = reg.surface(x, 1.0)
    v = reg.velocity_contact(x, c)
    omega = 0.02 / dt
    contact_point = x[0] - c.delta[0]
    rel = contact_point - [5.01, 5.0, 0.0]
    expected = [0.01 / dt - omega * rel[1], omega * rel[0], 0.0]
    np.testing.assert_allclose(v[0], expected, rtol=1e-12)

    # a growing sphere: its surface moves outward at the radius' rate, (1 - rprev/r) r / dt,
    # when the region also rotates (LAMMPS: fix wall/gran/region forces agree with this) ...
    extra += "variable zero equal 0\n"
    for spec, centre_to_point in (("sphere 5 5 5 v_rr rotate v_zero 0 0 0 0 0 1", None),
                                  ("sphere 5 5 5 v_rr", np.zeros(3))):
        lmp, reg = region(spec, extra, step=0)
        reg.set_velocity()
        lmp.system.ntimestep = 1
        reg.prematch()
        reg.set_velocity()
        x = np.array([[5.0, 5.0, 5.0 + 1.5]])
        c = reg.surface(x, 1.0)
        assert c.varflag.all()
        point = x[0] - c.delta[0] if centre_to_point is None else centre_to_point
        # ... else LAMMPS takes the contact point as the origin (its unset value)
        expected = (point - [5.0, 5.0, 5.0]) * (1.0 - 2.0 / 2.03) / lmp.system.dt
        np.testing.assert_allclose(reg.velocity_contact(x, c)[0], expected, rtol=1e-12,
                                   atol=1e-12)
