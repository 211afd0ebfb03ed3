"""Region::surface against LAMMPS: fix wall/region (harmonic) forces reveal each contact's
distance and direction, for every style, side, open faces, union/intersect and moving or
rotating regions (after a few steps)."""

import numpy as np
import pytest
from region_harness import (
    BOX,
    CUTOFF,
    lammps_wall_forces,
    pylmp_with,
    wall_region_forces,
)

pytestmark = pytest.mark.lammps

MOTION = ("variable d equal 0.2*step\nvariable t equal 0.07*step\n"
          "variable rr equal 2.0+0.1*step\n")
CASES = {
    "block": ("region R block 2 8 3 7 2.5 7.5\n", 0),
    "block_out": ("region R block 3 7 3 7 3 7 side out\n", 0),
    "block_open": ("region R block 2 8 3 7 2.5 7.5 open 1 open 4 open 6\n", 0),
    "block_out_open": ("region R block 3 7 3 7 3 7 side out open 2 open 5\n", 0),
    "sphere": ("region R sphere 5 5 5 3.5\n", 0),
    "sphere_out": ("region R sphere 5 5 5 2.5 side out\n", 0),
    "cylinder_z": ("region R cylinder z 5 5 3 2 8\n", 0),
    "cylinder_x": ("region R cylinder x 5 5 3 2 8\n", 0),
    "cylinder_y": ("region R cylinder y 5 5 3 2 8\n", 0),
    "cylinder_x_out": ("region R cylinder x 5 5 2 3 7 side out\n", 0),
    "cylinder_y_open": ("region R cylinder y 5 5 3 2 8 open 1 open 3\n", 0),
    "cylinder_out_open": ("region R cylinder z 5 5 2 3 7 side out open 2\n", 0),
    "cone_z": ("region R cone z 5 5 1 3.5 2 8\n", 0),
    "cone_x": ("region R cone x 5 5 1 3.5 2 8\n", 0),
    "cone_y": ("region R cone y 5 5 3.5 1 2 8\n", 0),
    "cone_x_out": ("region R cone x 5 5 2.5 0.5 3 7 side out\n", 0),
    "cone_y_open": ("region R cone y 5 5 3.5 1 2 8 open 2\n", 0),
    "cone_out_open": ("region R cone z 5 5 1 2.5 3 7 side out open 3\n", 0),
    "prism": ("region R prism 2 7 2 7 2 7 1 0.5 -0.5\n", 0),
    "prism_out": ("region R prism 3 6 3 6 3 6 1 0.5 0.5 side out\n", 0),
    "prism_open": ("region R prism 2 7 2 7 2 7 1 0.5 -0.5 open 1 open 6\n", 0),
    "plane": ("region R plane 5 5 5 1 2 -1\n", 0),
    "plane_out": ("region R plane 5 5 5 0 0 1 side out\n", 0),
    "union": ("region a sphere 4 5 5 2.5\nregion b block 5 8 3 7 3 7\nregion R union 2 a b\n",
              0),
    "union_out": (("region a sphere 4 5 5 2\nregion b cylinder z 6 5 1.5 3 7\n"
                   "region R union 2 a b side out\n"), 0),
    "intersect": (("region a sphere 5 5 5 3.5\nregion b block 2 8 2 8 3 6.5\n"
                   "region R intersect 2 a b\n"), 0),
    "intersect_out": (("region a sphere 5 5 5 3\nregion b cylinder x 5 5 2 0 10\n"
                       "region R intersect 2 a b side out\n"), 0),
    "union_open_sub": (("region a block 2 6 2 8 2 8 open 2\nregion b sphere 6 5 5 2.5\n"
                        "region R union 2 a b\n"), 0),
    "intersect_open_sub": (("region a block 2 8 2 8 2 6 open 6\nregion b sphere 5 5 5 3.5\n"
                            "region R intersect 2 a b\n"), 0),
    "nested": (("region a sphere 4 5 5 2\nregion b block 4 8 3 7 3 7\n"
                "region c cylinder x 5 5 1.5 1 9 side out\nregion u union 2 a b\n"
                "region R intersect 2 u c\n"), 0),
    "cone_x_open": ("region R cone x 5 5 3.5 1 2 8 open 1 open 3\n", 0),
    "prism_rotate_open": (MOTION + ("region R prism 2 7 2 7 2 7 1 0.5 -0.5 open 3 "
                                    "rotate v_t 5 5 5 1 1 1\n"), 4),
    "block_move_rotate": (MOTION + ("region R block 3 7 3 7 3 7 move v_d NULL v_d "
                                    "rotate v_t 5 5 5 1 2 3\n"), 5),
    "cylinder_rotate": (MOTION + "region R cylinder z 5 5 3 2 8 rotate v_t 4 5 5 1 0 0\n", 5),
    "cone_rotate_out": (MOTION + ("region R cone z 5 5 1 2.5 3 7 side out "
                                  "rotate v_t 5 5 5 0 1 1\n"), 5),
    "sphere_variable": (MOTION + "region R sphere v_rr 5 5 v_rr move NULL v_d NULL\n", 5),
}


def _points(lmp, region, steps, seed=7, n=40):
    """Random points the region matches at every step up to ``steps`` (fix wall/region
    requires it) that are not on its surface at the last."""
    rng = np.random.default_rng(seed)
    x = rng.uniform(1.0, 9.0, size=(600, 3))
    for step in range(steps + 1):
        lmp.system.ntimestep = step
        x = x[region.inside(x)]
    contacts = region.surface(x, CUTOFF)
    on_surface = np.zeros(len(x), dtype=bool)
    on_surface[contacts.atom[contacts.r < 1e-6]] = True
    x = x[~on_surface][:n]
    assert len(x) >= 10
    return x


@pytest.fixture(scope="module")
def probes(tmp_path_factory):
    built = {}
    for name, (setup, steps) in CASES.items():
        lmp = pylmp_with(BOX + setup)
        region = lmp.system.regions["R"]
        built[name] = (region, _points(lmp, region, steps), steps)
    cases = {name: (CASES[name][0], x, steps) for name, (_, x, steps) in built.items()}
    return built, lammps_wall_forces(cases, tmp_path_factory.mktemp("surface"))


@pytest.mark.parametrize("name", list(CASES))
def test_surface_forces_match_lammps(name, probes):
    built, reference = probes
    region, x, _ = built[name]
    assert not isinstance(reference[name], str), f"LAMMPS failed: {reference[name]}"
    got, contacts = wall_region_forces(region, x)
    assert len(contacts) > 0
    scale = max(np.abs(reference[name]).max(), 1.0)
    np.testing.assert_allclose(got, reference[name], rtol=0, atol=1e-12 * scale)
