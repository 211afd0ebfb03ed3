"""fix wall/gran/region granular against LAMMPS: sub-models with up to 10 history values per
contact (mindlin_rescale, rolling, twisting) and JKR's touch flag, in a block corner (two and
three faces per grain: the slots' bookkeeping), a funnel with open faces and a rotating block,
grains colliding through pair_style granular under gravity for 200 steps. Every atom's x, v,
omega, force and torque every 20 steps and the contacts array are bit-identical."""

import pytest
from test_wall_gran_region_lammps import REGIONS, STEPS, region_deck
from wallregion_harness import dump_error, grains_inside, run_pair

pytestmark = pytest.mark.lammps

MODELS = {
    "mindlin_rescale rolling twisting": "hertz/material 1e5 0.4 0.3 tangential mindlin_rescale "
                                        "NULL 1.0 0.4 rolling sds 500 20 0.3 twisting marshall",
    "jkr mindlin": "jkr 1e5 0.4 0.3 5.0 tangential mindlin NULL 1.0 0.4",
    "hooke linear_history tsuji": "hooke 2000 0.5 damping tsuji tangential linear_history 1000 "
                                  "1.0 0.4 twisting sds 100 5 0.2",
}
# each model in one kind of wall
CASES = {"corner": "mindlin_rescale rolling twisting", "funnel": "jkr mindlin",
         "rotating": "hooke linear_history tsuji"}


def body(model: str, region: str) -> str:
    return region_deck(region, "pair_style granular\npair_coeff * * hooke 2000 50 tangential "
                       "linear_history 1000 1.0 0.4 damping mass_velocity\n",
                       f"granular {MODELS[model]}")


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    scenes = {region: grains_inside(REGIONS[region][1], 8 if region == "corner" else 20,
                                    seed=31 + k) for k, region in enumerate(CASES)}
    return run_pair({region: (scenes[region], body(model, region))
                     for region, model in CASES.items()},
                    tmp_path_factory.mktemp("wallregion_granular"))


@pytest.mark.parametrize("region", sorted(CASES))
def test_granular_region_walls_match_lammps(region, runs):
    lammps, ours = runs
    ref, got = lammps[region], ours[region]
    assert ref.error is None, ref.error
    assert got.error is None, got.error
    worst, frames = dump_error(ref.workdir / "grains.dump", got.workdir / "grains.dump")
    assert frames == STEPS // 20 + 1
    assert worst == 0.0, worst
    contacts, _ = dump_error(ref.workdir / "contacts.dump", got.workdir / "contacts.dump")
    assert contacts == 0.0, contacts
    if region == "corner":
        slots = next(v for k, v in got.atoms.extra.items() if k.endswith(" ncontact"))
        assert slots[: got.atoms.n].max() >= 2
