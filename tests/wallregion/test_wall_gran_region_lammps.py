"""fix wall/gran/region against LAMMPS: each classic model in each kind of region wall (a block
container, a funnel of a cone and a cylinder with open faces, a sphere, a block rotating by
v_theta, grains driven into a corner, convex side-out obstacles, a breathing sphere, a tilted
plane, a moving sphere), fast spinning grains colliding with the walls and with each other
(the matching gran pair style) under gravity for 200 steps. Every atom's position, velocity,
spin, force and torque every 20 steps, and the contacts array, agree within 1e-10 (scaled)."""

import math

import numpy as np
import pytest
from wallregion_harness import DUMP_COLUMNS, dump_error, grains_inside, run_pair

pytestmark = pytest.mark.lammps

STEPS = 200
MODELS = {"hooke": ("gran/hooke", "2000.0 NULL 50.0 NULL 0.4 1"),
          "hooke/history": ("gran/hooke/history", "2000.0 NULL 50.0 NULL 0.4 1"),
          "hertz/history": ("gran/hertz/history", "200000.0 NULL 50.0 NULL 0.4 1")}

# region name -> (its commands, the predicate a grain of radius r at p must meet to start
# inside it clear of the walls)
REGIONS = {
    "block": ("region W block -4 4 -4 4 0 9\n",
              lambda p, r: np.all(np.abs(p[:2]) < 4 - r) and r < p[2] < 9 - r),
    "funnel": ("region cyl cylinder z 0 0 4 5 10 side in open 1 open 2\n"
               "region cone cone z 0 0 1.5 4 1 5 side in open 1 open 2\n"
               "region W union 2 cyl cone\n",
               lambda p, r: math.hypot(p[0], p[1]) < (4 if p[2] >= 5 else
                                                     1.5 + 2.5 * (p[2] - 1) / 4) - 1.2 * r
               and p[2] > 1.5),
    "sphere": ("region W sphere 0 0 5 4.5\n",
               lambda p, r: np.linalg.norm(p - [0, 0, 5]) < 4.5 - r),
    "rotating": ("variable theta equal 20.0*step*dt\n"
                 "region W block -3 3 -3 3 0.5 9 rotate v_theta 0 0 0 0 0 1\n",
                 lambda p, r: np.all(np.abs(p[:2]) < 2.1 - r) and 0.5 + r < p[2] < 9 - r),
    # a small box with gravity into one corner: two and three faces per grain, contacts
    # made and broken face by face (the history slots' bookkeeping)
    "corner": ("region W block -2 2 -2 2 0 4\n",
               lambda p, r: np.all(-2 + r < p[:2]) and np.all(p[:2] < 0.5) and r < p[2] < 2.5),
    # convex obstacles: a side-out cylinder and cone inside a block (their curvature radii)
    "obstacles": ("region b block -4 4 -4 4 0 9\n"
                  "region p1 cylinder z -2 0 1 -1 11 side out\n"
                  "region p2 cone z 2 0 0.4 1.5 -1 7 side out\n"
                  "region W intersect 3 b p1 p2\n",
                  lambda p, r: np.all(np.abs(p[:2]) < 4 - r) and r < p[2] < 9 - r
                  and math.hypot(p[0] + 2, p[1]) > 1 + r and math.hypot(p[0] - 2, p[1]) > 1.6 + r),
    # a breathing sphere (variable radius: the wall moves with the shape, Region::
    # velocity_contact_shape)
    "breathing": ("variable rr equal 4.0+0.4*sin(2*PI*step*dt/0.2)\n"
                  "region W sphere 0 0 5 v_rr\n",
                  lambda p, r: np.linalg.norm(p - [0, 0, 5]) < 3.6 - r),
    # a tilted plane floor (region plane: one flat face, side in = above it)
    "plane": ("region W plane 0 0 0.5 0.3 0.1 1\n",
              lambda p, r: (0.3 * p[0] + 0.1 * p[1] + (p[2] - 0.5)) / math.sqrt(1.1) > r
              and p[2] < 2.5 and max(abs(p[0]), abs(p[1])) < 2.5),
    "moving": ("variable dx equal 0.8*sin(2*PI*step*dt/0.3)\n"
               "region W sphere 0 0 5 4 move v_dx NULL NULL side in\n",
               lambda p, r: np.linalg.norm(p - [0, 0, 5]) < 4 - r - 0.1),
}


GRAVITY = {"corner": "40.0 vector -1 -1 -1"}


def body(model: str, region: str) -> str:
    pair, coeffs = MODELS[model]
    return region_deck(region, f"pair_style {pair} {coeffs}\npair_coeff * *\n",
                       f"{model} {coeffs}")


def region_deck(region: str, pair_lines: str, wall_model: str) -> str:
    """The deck body: region W, the pair lines, gravity, fix w wall/gran/region with
    ``wall_model`` and its contacts, dumps every 20 steps, STEPS steps."""
    gravity = GRAVITY.get(region, "5.0 vector 0 0 -1")
    return (f"{REGIONS[region][0]}{pair_lines}"
            "neighbor 0.3 bin\nneigh_modify delay 0\ncomm_modify vel yes\n"
            f"fix 1 all nve/sphere\nfix 2 all gravity {gravity}\n"
            f"fix w all wall/gran/region {wall_model} region W contacts\n"
            f"dump d all custom 20 {{dir}}/grains.dump {DUMP_COLUMNS}\n"
            "dump_modify d format float %.17g sort id\n"
            f"dump c all custom 20 {{dir}}/contacts.dump id f_w[1] f_w[2] f_w[3] f_w[4] "
            "f_w[5] f_w[6] f_w[7] f_w[8]\n"
            "dump_modify c format float %.17g sort id\n"
            "thermo 50\n"
            f"run {STEPS}\n")


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    decks = {}
    for k, region in enumerate(REGIONS):
        scene = grains_inside(REGIONS[region][1], 8 if region == "corner" else 30,
                              seed=11 + k)
        for model in MODELS:
            decks[f"{region}-{model.replace('/', '_')}"] = (scene, body(model, region))
    return run_pair(decks, tmp_path_factory.mktemp("wallregion"))


@pytest.mark.parametrize("model", sorted(MODELS))
@pytest.mark.parametrize("region", list(REGIONS))
def test_grains_in_region_walls_match_lammps(region, model, runs, record_property):
    name = f"{region}-{model.replace('/', '_')}"
    lammps, ours = runs
    ref, got = lammps[name], ours[name]
    assert ref.error is None, ref.error
    assert got.error is None, got.error
    worst, frames = dump_error(ref.workdir / "grains.dump", got.workdir / "grains.dump")
    record_property("worst_scaled_error", worst)
    assert frames == STEPS // 20 + 1
    assert worst <= 1e-10, worst
    contacts, _ = dump_error(ref.workdir / "contacts.dump", got.workdir / "contacts.dump")
    record_property("contacts_worst_scaled_error", contacts)
    assert contacts <= 1e-10, contacts
    if region == "corner" and model == "hooke/history":
        # grains held by two or three faces at the end: several slots per atom were in use
        slots = next(v for k, v in got.atoms.extra.items() if k.endswith(" ncontact"))
        assert slots[: got.atoms.n].max() >= 2
