"""Region matching against LAMMPS: lattice atoms (many exactly on region boundaries, so the
<= / < of each style's inside test shows) counted per region with count(all,R), grouped with
``group region`` and removed with ``delete_atoms region``; every style, side out, open faces,
units lattice, INF/EDGE, variable shape arguments, union/intersect of mixed styles, and
moving, rotating and variable-shape regions step by step during a run."""

import re

import pytest
from setup_harness import assert_same_output, lammps_runs, pylmp_run

pytestmark = pytest.mark.lammps

ATOMS = ("units lj\natom_style sphere\nlattice sc 1.0\nregion box block 0 10 0 10 0 10\n"
         "create_box 1 box\ncreate_atoms 1 box\n")


def counting(regions: dict[str, str]) -> str:
    """Define the regions, then print each one's atom count."""
    lines = [f"region {rid} {spec}" for rid, spec in regions.items()]
    lines += [f'print "{rid} $(count(all,{rid}))"' for rid in regions]
    return "\n".join(lines) + "\n"


STATIC = {
    "b": "block 2 5 2 5 2 5", "bo": "block 2 5 2 5 2 5 side out",
    "binf": "block INF 3 EDGE 4 2 INF", "bflat": "block 3 3 0 9 0 9",
    "bopen": "block 2 5 2 5 2 5 open 1", "s": "sphere 5 5 5 3", "so": "sphere 4 4 4 3 side out",
    "s0": "sphere 5 5 5 0", "cx": "cylinder x 5 5 3 1 7", "cy": "cylinder y 4 5 2 INF 6",
    "cz": "cylinder z 5 4 3 2 EDGE side out", "kz": "cone z 5 5 0 4 1 5",
    "kx": "cone x 5 5 4 2 1 7", "ky": "cone y 5 5 1 3 2 8 side out",
    "p": "prism 1 6 1 6 1 6 1 1 1", "pn": "prism 2 7 2 7 2 7 -1 2 -2",
    "po": "prism 1 6 1 6 1 6 2 0 1 side out", "pinf": "prism INF 6 1 6 1 6 0 0 0",
    "l": "plane 5 5 5 1 1 1", "lz": "plane 5 5 5 0 0 -1", "lo": "plane 5 5 5 1 -2 0 side out",
    "u": "union 3 b s kx", "i": "intersect 2 cz s", "ui": "union 2 i p",
    "uo": "union 2 so cx side out", "io": "intersect 3 bo l cy",
}
LATTICE = {"lb": "block 1 3 1 3 1 3", "ls": "sphere 3 3 3 2", "lc": "cylinder z 3 3 2 1 5",
           "lk": "cone y 3 3 2 1 1 5", "lp": "prism 1 4 1 4 1 4 1 1 1",
           "ll": "plane 3 3 3 1 0 1", "lbox": "block 2 5 2 5 2 5 units box",
           "lrot": "block 1 3 1 3 1 3 rotate v_th 2 2 2 0 0 1"}
VARIABLE = {"vb": "block v_lo 5 v_lo v_hi 2 5", "vs": "sphere v_hi 5 v_lo v_r",
            "vc": "cylinder x v_lo v_hi v_r 1 8", "vk": "cone z v_hi 5 v_r v_lo v_lo v_hi",
            "vp": "prism 1 v_hi 1 6 v_lo 6 v_r 1 v_lo", "vl": "plane 5 v_lo 5 v_r v_r v_r"}
MOTION = ("variable d equal 0.25*step\nvariable th equal 0.1*step\n"
          "variable rad equal 2+0.2*step\nvariable c1 equal 3+0.3*step\n")
MOVING = {"m": "block 2 5 2 5 2 5 move v_d NULL v_d",
          "r": "block 2 5 2 5 2 5 rotate v_th 5 5 5 1 1 0",
          "mr": "sphere 4 5 5 2.5 move NULL v_d NULL rotate v_th 6 6 6 0 1 1",
          "vs": "sphere 5 5 5 v_rad", "vc": "cylinder y 5 v_c1 2 0 10 rotate v_th 3 3 3 0 0 1",
          "k": "cone z 5 5 1 3 2 8 rotate v_th 4 4 4 1 0 0 side out",
          "p": "prism 1 6 1 6 1 6 1 1 0.5 move NULL NULL v_d",
          "u": "union 2 m vs", "i": "intersect 2 r k",
          "o": "block 2 5 2 5 2 5 open 2 move v_d NULL NULL"}

DECKS = {
    "static": ATOMS + counting(STATIC),
    "lattice_units": ("units lj\natom_style sphere\nlattice sc 0.3\n"
                      "region box block 0 6 0 6 0 6\ncreate_box 1 box\ncreate_atoms 1 box\n"
                      "variable th equal 0.3\n" + counting(LATTICE)),
    "variables": (ATOMS + "variable lo equal 2\nvariable hi equal 6\nvariable r equal 3\n"
                  + counting(VARIABLE)),
    "group_delete": (ATOMS + "region s sphere 5 5 5 3.5\nregion k cone x 5 5 3 1 2 8\n"
                     "region p prism 1 8 1 8 2 7 2 -1 1 side out\n"
                     "region u union 2 s p\nregion i intersect 2 k s\n"
                     "group gu region u\ngroup gi region i\ngroup gk region k\n"
                     "delete_atoms region p\nprint \"left $(count(all)) $(count(gu))\"\n"
                     "region u2 union 2 k s\ndelete_atoms region u2\n"
                     "print \"left $(count(all)) $(count(gi))\"\n"
                     "region k delete\nregion k block 0 3 0 3 0 3\n"
                     "print \"k $(count(all,k))\"\n"),
    "create_random": ("units lj\natom_style sphere\nregion box block 0 10 0 10 0 10\n"
                      "create_box 1 box\nvariable r equal 2\n"
                      "region s sphere 5 5 5 v_r\nregion m block 2 4 2 4 2 4 rotate v_r 3 3 3 0 1 1\n"
                      "create_atoms 1 random 60 4711 s\nvariable r equal 4\n"
                      "create_atoms 1 random 60 4712 s\ncreate_atoms 1 random 30 4713 m\n"
                      "print \"s $(count(all,s)) m $(count(all,m)) $(bound(all,xmax))\"\n"),
    "moving": (ATOMS + MOTION + "".join(f"region {k} {v}\n" for k, v in MOVING.items())
               + "".join(f"variable n{k} equal count(all,{k})\n" for k in MOVING)
               + "thermo_style custom step " + " ".join(f"v_n{k}" for k in MOVING)
               + "\nthermo 1\nrun 8\n"),
}


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    return lammps_runs(DECKS, tmp_path_factory.mktemp("match"))


def _thermo_rows(lines):
    return [ln.split() for ln in lines if re.fullmatch(r"\s*\d+(\s+[-\d.e+]+)+\s*", ln)]


@pytest.mark.parametrize("name", [n for n in DECKS if n != "moving"])
def test_counts_groups_and_deletions_match_lammps(name, reference, tmp_path):
    got = pylmp_run(DECKS[name], tmp_path)
    assert_same_output(reference[name], got)
    assert any(re.match(r"\w+ [1-9]\d* ?", ln) for ln in got.lines), "no region matched"


def test_moving_rotating_and_variable_regions_step_by_step(reference, tmp_path):
    ref = reference["moving"]
    assert ref.error is None
    got = pylmp_run(DECKS["moving"], tmp_path)
    assert got.error is None
    rows = _thermo_rows(ref.lines)
    assert len(rows) == 9
    assert _thermo_rows(got.lines) == rows
    # the counts change during the run (the motion is seen)
    assert any(rows[0][k] != rows[-1][k] for k in range(1, len(rows[0])))
