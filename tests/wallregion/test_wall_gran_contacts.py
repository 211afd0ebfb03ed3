"""fix wall/gran's ``contacts`` keyword against LAMMPS (the per-atom array fix wall/gran/region
shares): grains bouncing on each wall style with each model, the array dumped every 10 steps
along with the grains."""

import math

import pytest
from wallregion_harness import DUMP_COLUMNS, dump_error, grains_inside, run_pair

from pylmp.compare.diff import read_dump

pytestmark = pytest.mark.lammps

COEFFS = {"hooke": "2000.0 NULL 50.0 NULL 0.4 1", "hooke/history": "2000.0 NULL 50.0 NULL 0.4 1",
          "hertz/history": "200000.0 NULL 50.0 NULL 0.4 1"}
WALLS = {"zplane": "zplane 0.0 NULL", "xplane": "xplane -2 2", "zcylinder": "zcylinder 3.5"}


def body(model: str, wall: str) -> str:
    return ("fix 1 all nve/sphere\nfix 2 all gravity 10.0 vector 0 0 -1\n"
            f"fix w all wall/gran {model} {COEFFS[model]} {WALLS[wall]} contacts\n"
            f"fix f all wall/gran hooke 2000.0 NULL 50.0 NULL 0.4 1 zplane 0.0 NULL\n"
            f"dump d all custom 10 {{dir}}/grains.dump {DUMP_COLUMNS}\n"
            "dump_modify d format float %.17g sort id\n"
            "dump c all custom 10 {dir}/contacts.dump id f_w[1] f_w[2] f_w[3] f_w[4] f_w[5] "
            "f_w[6] f_w[7] f_w[8]\ndump_modify c format float %.17g sort id\nrun 150\n")


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    scene = grains_inside(lambda p, r: math.hypot(p[0], p[1]) < 3.5 - r and abs(p[0]) < 2 - r
                          and p[2] < 2.5, 12, seed=3)
    decks = {f"{wall}-{model.replace('/', '_')}": (scene, body(model, wall))
             for wall in WALLS for model in COEFFS}
    return run_pair(decks, tmp_path_factory.mktemp("wallgran_contacts"))


@pytest.mark.parametrize("model", sorted(COEFFS))
@pytest.mark.parametrize("wall", list(WALLS))
def test_contacts_array_matches_lammps(wall, model, runs, record_property):
    name = f"{wall}-{model.replace('/', '_')}"
    lammps, ours = runs
    assert lammps[name].error is None and ours[name].error is None
    worst, _ = dump_error(lammps[name].workdir / "grains.dump", ours[name].workdir / "grains.dump")
    contacts, _ = dump_error(lammps[name].workdir / "contacts.dump",
                             ours[name].workdir / "contacts.dump")
    record_property("worst_scaled_error", max(worst, contacts))
    assert worst <= 1e-10 and contacts <= 1e-10, (worst, contacts)
    frames = read_dump(lammps[name].workdir / "contacts.dump")
    assert sum(f.data[:, 1].sum() for f in frames) > 0      # some grain touches the wall
