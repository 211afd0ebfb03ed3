"""Every deck in inputs/ runs in LAMMPS and in pylmp (shortened with -var steps/every) and the
two print the same thermo table, digit for digit."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from pylmp.compare.engines import run_lammps, run_pylmp, thermo_tables

INPUTS = Path(__file__).resolve().parents[2] / "inputs"

SHORT = {
    "in.pour": {"steps": 3000, "every": 100},
    "in.pour.2d": {"steps": 3500, "every": 100},
    "in.chute": {"steps": 1500, "every": 100},
    "in.restitution": {},
    "in.compress": {"steps": 2000, "every": 200},
    "in.granregion.box": {"steps": 600},
    "in.granregion.funnel": {"nfill": 400, "nsettle": 100, "nflow": 100, "logfreq": 100},
    "in.granregion.mixer": {"npour": 400, "nmix": 200, "logfreq": 100},
    "in.rigid.block": {"steps": 1200, "every": 100},
    "in.pour.flatwall": {"steps": 1300, "every": 100},
    "in.pour.drum": {"nfill": 1500, "nrot": 500, "every": 100},
}


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """Each deck run once per engine: name -> (lammps run, pylmp run)."""
    done = {}

    def run(name):
        if name not in done:
            workdir = tmp_path_factory.mktemp(name.replace(".", "_"))
            done[name] = (run_lammps(INPUTS / name, workdir / "lammps", SHORT[name]),
                          run_pylmp(INPUTS / name, workdir / "pylmp", SHORT[name]))
        return done[name]

    return run


# decks whose thermo test_clump_examples.py compares (LAMMPS's own rank-to-rank agreement
# sets how far they must agree digit for digit)
CLUMP_DECKS = ("in.pour.2d.molecule", "in.rigid.gravity")


def test_every_deck_is_covered():
    assert sorted(p.name for p in INPUTS.glob("in.*")) == sorted([*SHORT, *CLUMP_DECKS])


@pytest.mark.lammps
@pytest.mark.parametrize("name", sorted(SHORT))
def test_deck_thermo_matches_lammps(name, runs):
    ref, ours = runs(name)
    assert ref.returncode == 0, ref.stdout[-2000:]
    assert ours.returncode == 0, ours.stdout[-2000:] + ours.stderr[-2000:]
    # a CPU column (the granregion decks print one) is the machine's, never the engine's
    ref_rows, our_rows = ([{k: v for k, v in row.items() if k != "CPU"} for row in
                           thermo_tables(run.log)] for run in (ref, ours))
    assert ref_rows, "LAMMPS printed no thermo"
    for r, o in zip(ref_rows, our_rows):
        assert o == r, f"first difference at step {r['Step']}: {o} vs {r}"
    assert len(our_rows) == len(ref_rows)


@pytest.mark.lammps
def test_restitution_closed_form(runs):
    """The kinetic energy after the collision is e^2 times the energy before, e from the
    damped linear spring (to the accuracy of the time step)."""
    _, ours = runs("in.restitution")
    assert ours.returncode == 0, ours.stdout[-2000:]
    rows = thermo_tables(ours.log)
    before, after = float(rows[0]["KinEng"]), float(rows[-1]["KinEng"])
    kn, gamman, mass = 2000.0, 50.0, math.pi / 6.0
    meff = mass / 2.0
    omega_d = math.sqrt(kn / meff - gamman * gamman / 4.0)
    e = math.exp(-gamman / 2.0 * math.pi / omega_d)
    assert after / before == pytest.approx(e * e, rel=0.01)


@pytest.mark.lammps
def test_chute_restarts_from_the_written_pack(runs):
    """Stage 2 starts from stage 1's last state: its first row repeats stage 1's last."""
    ref, ours = runs("in.chute")
    rows = thermo_tables(ours.log)
    stage1_last = rows[SHORT["in.chute"]["steps"] // SHORT["in.chute"]["every"]]
    stage2_first = rows[SHORT["in.chute"]["steps"] // SHORT["in.chute"]["every"] + 1]
    assert stage2_first["Step"] == "0"
    assert {k: v for k, v in stage2_first.items() if k != "Step"} == \
        {k: v for k, v in stage1_last.items() if k != "Step"}
