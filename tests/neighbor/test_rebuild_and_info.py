"""When lists are rebuilt (every/delay/check/once, fixes that force a rebuild, dangerous
builds), the neighbor statistics, and the "Neighbor list info" block, against LAMMPS."""

import re

import numpy as np
import pytest
from pair_harness import (Scene, in_process, lammps_frames, overlapping_pack, pair_commands,
                          scaled_errors)
from pylmp.hooks import END_OF_STEP
from pylmp.styles.base import Fix

pytestmark = pytest.mark.lammps


def scene(dimension=3, boundary="p p p", newton=False, n=80, dt=4e-4, **kw):
    x, rad, lo, hi = overlapping_pack(n, dimension, seed=9,
                                      periodic=[b == "p" for b in boundary.split()])
    return Scene(x, rad, lo, hi, dimension=dimension, boundary=boundary, newton=newton, dt=dt,
                 **kw)


def summary(stdout: str) -> dict:
    """The run summary's neighbor lines (last run)."""
    def last(pattern):
        found = re.findall(pattern, stdout)
        return found[-1] if found else None
    return {"builds": int(last(r"Neighbor list builds = (\d+)")),
            "dangerous": last(r"Dangerous builds = (\d+)") or "not checked",
            "neighbors": int(last(r"Total # of neighbors = (\d+)")),
            "ghosts": int(last(r"Nghost:\s+(\d+)"))}


SETTINGS = {
    "every step, small skin: dangerous builds": ["neighbor 0.003 bin"],
    "every 3 delay 6, no check": ["neighbor 0.1 bin", "neigh_modify every 3 delay 6 check no"],
    "every 2 delay 4, check": ["neighbor 0.05 bin", "neigh_modify every 2 delay 4 check yes"],
    "delay 10": ["neighbor 0.1 bin", "neigh_modify delay 10"],
    "once": ["neighbor 0.6 bin", "neigh_modify once yes"],
    "large skin": ["neighbor 0.3 bin"],
}


@pytest.mark.parametrize("name", sorted(SETTINGS))
def test_rebuilds_and_statistics_match_lammps(name, tmp_path):
    s = scene(boundary="p p m", newton=True)
    commands = SETTINGS[name] + pair_commands("gran/hooke/history", 1)
    ref, result = lammps_frames(s, commands, 100, tmp_path, every=50)
    lmp = in_process(s, ref[0], 50)
    for line in commands:
        lmp.command(line)
    lmp.run(100)
    theirs = summary(result.stdout)
    neighbor = lmp.neighbor
    ours = {"builds": neighbor.ncalls,
            "dangerous": str(neighbor.ndanger) if lmp.system.neighbor.check else "not checked",
            "neighbors": neighbor.total_neighbors(), "ghosts": neighbor.nghost}
    assert ours == theirs
    assert max(scaled_errors(ref, lmp.schedule.frames).values()) <= 1e-10


class ForcedRebuild(Fix):
    """A fix asking for a rebuild on chosen steps (as fix pour does when it inserts)."""

    hooks = (END_OF_STEP,)
    force_reneighbor = True

    def __init__(self, lmp, steps):
        super().__init__(lmp, "force", "all", [])
        self.steps = list(steps)
        self.next_reneighbor = self.steps.pop(0)

    def end_of_step(self):
        if self.system.ntimestep == self.next_reneighbor:
            self.next_reneighbor = self.steps.pop(0) if self.steps else -1


def test_fix_forces_rebuild_on_its_step(tmp_path):
    s = scene()
    commands = ["neighbor 0.3 bin", "neigh_modify every 1000 delay 1000"] + \
        pair_commands("gran/hooke", 1)
    ref, _ = lammps_frames(s, commands, 0, tmp_path)
    lmp = in_process(s, ref[0])
    for line in commands:
        lmp.command(line)
    lmp.system.fixes.append(ForcedRebuild(lmp, [7, 8, 31]))
    built = []
    build = lmp.neighbor.build

    def recording_build():
        built.append(lmp.system.ntimestep)
        build()

    lmp.neighbor.build = recording_build
    lmp.run(40)
    assert built == [0, 7, 8, 31]
    assert lmp.neighbor.ncalls == 3


INFO = {
    "3d newton off": (dict(), ["neighbor 0.2 bin"], "gran/hooke/history"),
    "3d newton on, pair/local": (dict(newton=True), ["compute pl all pair/local p1"],
                                 "gran/hooke/history"),
    "2d, no history, pair/local is a copy": (
        dict(dimension=2, boundary="p p p"), ["compute pl all pair/local p1 dist"],
        "gran/hooke"),
    "nsq, newton on": (dict(newton=True), ["neighbor 0.1 nsq"], "gran/hertz/history"),
    "binsize, every/delay, page/one": (
        dict(), ["neigh_modify binsize 0.33 every 2 delay 4 check no one 500 page 10000"],
        "gran/hooke"),
    "two types, frozen": (dict(ntypes=2, frozen=[1, 2]), [], "gran/hertz/history"),
}


def info_block(text: str) -> str:
    lines = text.splitlines()
    start = next(k for k, line in enumerate(lines) if line.startswith("Neighbor list info"))
    end = next(k for k in range(start + 1, len(lines)) if not lines[k].startswith("  "))
    return "\n".join(lines[start:end])


@pytest.mark.parametrize("name", sorted(INFO))
def test_info_block_matches_lammps(name, tmp_path):
    spec, extra, style = INFO[name]
    s = scene(**spec)
    commands = extra + pair_commands(style, 1, frozen=bool(spec.get("frozen")),
                                     dimension=s.dimension)
    ref, result = lammps_frames(s, commands, 0, tmp_path)
    lmp = in_process(s, ref[0])
    for line in commands:
        lmp.command(line)
    lmp.run(0)
    assert info_block(lmp.out.screen.getvalue()) == info_block(result.stdout)


def test_info_block_printed_again_only_when_lists_change(tmp_path):
    s = scene()
    commands = pair_commands("gran/hooke", 1)
    script = ["run 0", "run 0", "compute pl all pair/local p1", "run 0", "run 0",
              "neigh_modify one 1000", "run 0"]
    ref, result = lammps_frames(s, commands, 0, tmp_path, script=script)
    lmp = in_process(s, ref[0])
    for line in commands:
        lmp.command(line)
    for line in script:
        if line.startswith("run"):
            lmp.run(0)
        else:
            lmp.command(line)
    count = result.stdout.count("Neighbor list info")
    assert count == 3
    assert lmp.out.screen.getvalue().count("Neighbor list info") == count


def test_small_periodic_2d_box_with_many_images(tmp_path):
    """A 2d periodic box narrower than two cutoffs: several images per grain, every step."""
    x, rad, lo, hi = overlapping_pack(5, 2, radius=(0.5, 0.9), seed=2)
    s = Scene(x, rad, lo, hi, dimension=2, boundary="p p p", newton=True, dt=2e-4)
    assert (hi - lo)[:2].min() < 2 * (2 * rad.max())
    commands = ["neighbor 0.01 bin"] + pair_commands("gran/hertz/history", 1, dimension=2)
    ref, result = lammps_frames(s, commands, 100, tmp_path, every=20)
    lmp = in_process(s, ref[0], 20)
    for line in commands:
        lmp.command(line)
    lmp.run(100)
    assert max(scaled_errors(ref, lmp.schedule.frames).values()) <= 1e-10
    assert summary(result.stdout)["ghosts"] == lmp.neighbor.nghost > 3 * len(x)
    assert np.all(np.diff(lmp.neighbor.list.first) >= 0)
