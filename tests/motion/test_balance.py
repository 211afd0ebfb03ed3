"""balance, fix balance and processors on one rank, against LAMMPS on one rank: the printed
lines (statistics, weight reports, warnings), fix balance's scalar and vector, and the
messages for bad arguments. Every LAMMPS deck runs in one batch process."""

import re

import pytest
from setup_harness import lammps_runs, pylmp_run

pytestmark = pytest.mark.lammps

HEAD = """units lj
atom_style sphere
lattice sc 1.0
region box block 0 4 0 4 0 4
create_box 1 box
create_atoms 1 box
set type 1 diameter 0.9
group half id 1:20
"""
HEAD_2D = """units lj
dimension 2
atom_style sphere
lattice sq 1.0
region box block 0 4 0 4 -0.5 0.5
create_box 1 box
create_atoms 1 box
"""
PAIR = """pair_style gran/hooke 1000 NULL 50 NULL 0.5 0
pair_coeff * *
comm_modify vel yes
"""
BOX = """units lj
atom_style sphere
region box block 0 4 0 4 0 4
create_box 1 box
"""

PRINTED = {
    "below threshold": HEAD + "balance 1.1 shift xyz 10 1.1\nbalance 2.5 x uniform\n",
    "uniform": HEAD + "balance 1.0 x uniform\nbalance 1.0 y uniform z uniform x uniform\n",
    "user cuts": HEAD + "balance 1.0 x y uniform\n",
    "shift": HEAD + "balance 1.0 shift xyz 10 1.0\nbalance 1.0 shift yx 3 1.5\n",
    "weights": HEAD + "balance 1.0 x uniform weight group 2 all 2.0 half 1.5 "
                      "weight time 1.0 weight neigh 0.5 sort yes\n",
    "weights only": HEAD + "balance 1.0 weight time 2.0\n",
    "rcb tiled": HEAD + "comm_style tiled\nbalance 1.0 rcb\n",
    "2d": HEAD_2D + "balance 1.0 shift xy 5 1.1\nbalance 0.5 x uniform y uniform\n",
    "pair before run": HEAD + PAIR + "balance 1.0 x uniform\nbalance 1.2 x uniform\n"
                       "run 0 post no\nbalance 1.0 shift x 5 1.0\n",
    "neighbor weights": HEAD + PAIR + "set type 1 diameter 1.05\n"
                        "balance 1.0 x uniform weight neigh 1.0\nrun 0 post no\n"
                        "balance 1.0 x uniform weight neigh 1.0\n"
                        "balance 1.0 x uniform weight neigh 0.5 weight group 1 all 2.0\n",
    "processors": "processors * * *\nprocessors 1 1 1 map xyz\nprocessors 0 * 1 grid onelevel "
                  "map cart\n" + BOX,
}

THERMO = {
    "fix balance": HEAD + """fix b all balance 0 0.9 shift x 5 1.05
fix c all balance 0 0.9 shift xyz 5 1.05
fix d all balance 10 1.1 shift xyz 5 1.05
fix f all balance 10 1.0 shift zy 5 1.05
fix g all balance 7 0.99 shift zy 5 1.05 weight group 1 half 3.0
thermo_style custom step f_b f_b[1] f_b[2] f_b[3] f_c f_c[2] f_d f_d[1] f_d[2] f_d[3] f_f f_f[2] f_g f_g[1] f_g[2] f_g[3]
thermo 5
run 20
""",
    "fix balance report rcb": HEAD + """comm_style tiled
fix r all balance 5 0.9 report weight group 1 all 2
fix e all balance 10 0.5 rcb
thermo_style custom step f_r f_r[1] f_r[2] f_r[3] f_e f_e[1] f_e[2] f_e[3]
thermo 5
run 10
""",
    "fix balance with grains": HEAD + PAIR + """velocity all create 1.0 87287 loop geom
fix 1 all nve/sphere
fix b all balance 3 0.95 shift xy 5 1.05 weight neigh 1.0
thermo_style custom step ke f_b f_b[1] f_b[2] f_b[3]
thermo 3
run 12
""",
}

OUT_FILES = {
    "balance": HEAD + "balance 1.0 x uniform out bal.txt\nbalance 1.5 x uniform out below.txt\n"
               "balance 1.0 shift x 5 1.0 out shift.txt\n",
    "balance 2d": HEAD_2D.replace("0 4 0 4", "0.5 4.25 0 4") + "balance 1.0 y uniform out bal.txt\n",
    "fix balance": HEAD + "fix b all balance 5 0.9 shift x 5 1.1 out bal.txt\n"
                   "fix c all balance 5 1.1 shift x 5 1.1 out below.txt\nrun 12\n",
}

BAD_BALANCE = [
    "balance", "balance 1.0", "balance x x uniform", "balance 1.0 x 0.5", "balance 1.0 x", "balance 1.0 foo",
    "balance 1.0 shift xyz 10", "balance 1.0 shift xyq 10 1.1", "balance 1.0 shift xx 10 1.1",
    "balance 1.0 shift xyzx 10 1.0", "balance 1.0 shift xy 0 1.1",
    "balance 1.0 shift xy 10 0.9", "balance 1.0 shift xy 10 1.1 x uniform",
    "balance 1.0 x uniform shift xy 10 1.1", "balance 1.0 x uniform foo",
    "balance 1.0 x uniform weight foo", "balance 1.0 x uniform weight time",
    "balance 1.0 x uniform weight time -1", "balance 1.0 x uniform weight time 0",
    "balance 1.0 x uniform weight neigh 0", "balance 1.0 x uniform weight group 0",
    "balance 1.0 x uniform weight group 1 all 0", "balance 1.0 x uniform weight group x all 2",
    "balance 1.0 x uniform weight group 1 nogroup 2.0", "balance 1.0 x uniform weight var v",
    "variable v equal 1\nbalance 1.0 x uniform weight var v",
    "balance 1.0 x uniform weight store foo", "balance 1.0 x uniform out",
    "balance 1.0 x uniform out /nonexistent/dir/bal.txt",
    "balance 1.0 x uniform sort", "balance 1.0 rcb",
    "fix b all balance 0 0.9", "fix b all balance -1 0.9 shift x 5 1.05",
    "fix b all balance 0 x shift x 5 1.1", "fix b all balance 0 0.9 foo",
    "fix b all balance 0 0.9 shift x 5", "fix b all balance 0 0.9 shift xq 5 1.1",
    "fix b all balance 0 0.9 shift xxyz 5 1.1", "fix b all balance 0 0.9 shift x 0 1.1",
    "fix b all balance 0 0.9 shift x 5 0.9", "fix b all balance 0 0.9 shift x 5 1.1 foo",
    "fix b all balance 0 0.9 rcb", "fix b all balance 0 0.9 shift x 5 1.1 weight var v",
]
BAD_2D = ["balance 1.0 shift xz 10 1.0", "balance 1.0 z uniform",
          "fix b all balance 0 0.9 shift xz 5 1.1"]
BAD_PROCESSORS = [
    "processors * *", "processors 2 1 1", "processors -1 * *", "processors x * *",
    "processors * * * foo", "processors * * * map", "processors * * * map foo",
    "processors * * * grid", "processors * * * grid foo", "processors * * * grid twolevel 1 * *",
    "processors * * * grid twolevel 4 * * *",
    "processors * * * grid custom", "processors * * * grid numa map xyz",
    "processors * * * file", "processors * * * part 1 2",
    "processors * * * part 1 2 multiple", "processors * * 2",
]


def _decks():
    decks = {f"printed {k}": v for k, v in PRINTED.items()}
    decks.update({f"thermo {k}": v for k, v in THERMO.items()})
    decks.update({f"out {k}": v for k, v in OUT_FILES.items()})
    decks.update({f"bad {c}": HEAD + c + "\nrun 0\n" for c in BAD_BALANCE})
    decks.update({f"bad2d {c}": HEAD_2D + c + "\nrun 0\n" for c in BAD_2D})
    decks.update({f"badp {c}": c + "\n" + BOX for c in BAD_PROCESSORS})
    decks["bad processors after box"] = BOX + "processors * * *\n"
    decks["bad balance before box"] = "units lj\nbalance 1.0 x uniform\n"
    return decks


@pytest.fixture(scope="module")
def lammps(tmp_path_factory):
    return lammps_runs(_decks(), tmp_path_factory.mktemp("balance"))


# pylmp's own lines (the note for comm_style, the contact time estimate at a run's setup) and
# the engines' memory and timing
PYLMP_ONLY = ("pylmp: ", "Contact time estimate", "Per MPI rank memory", "Loop time")


def _printed(lines):
    return [re.sub(r"rebalancing time: \d+\.\d+", "rebalancing time: <t>", line)
            for line in lines if not line.startswith(PYLMP_ONLY)]


def _thermo(lines):
    rows, inside = [], False
    for line in lines:
        if line.split()[:1] == ["Step"]:
            inside = True
        elif line.startswith("Loop time"):
            inside = False
        if inside:
            rows.append(line)
    return rows


@pytest.mark.parametrize("name", PRINTED)
def test_printed_lines_are_lammps_own(name, lammps, tmp_path):
    ref = lammps[f"printed {name}"]
    got = pylmp_run(_decks()[f"printed {name}"], tmp_path)
    assert ref.error is None and got.error is None, (ref.error, got.error)
    assert _printed(got.lines) == _printed(ref.lines)


@pytest.mark.parametrize("name", THERMO)
def test_fix_balance_outputs_are_lammps_own(name, lammps, tmp_path):
    ref = lammps[f"thermo {name}"]
    got = pylmp_run(_decks()[f"thermo {name}"], tmp_path)
    assert ref.error is None and got.error is None, (ref.error, got.error)
    assert _thermo(ref.lines) and _thermo(got.lines) == _thermo(ref.lines)


@pytest.mark.parametrize("name", OUT_FILES)
def test_out_files_are_lammps_own(name, lammps, tmp_path):
    ref = lammps[f"out {name}"]
    got = pylmp_run(_decks()[f"out {name}"], tmp_path)
    assert ref.error is None and got.error is None, (ref.error, got.error)
    files = sorted(p.name for p in ref.workdir.glob("*.txt") if p.name != "screen.txt")
    assert files and files == sorted(p.name for p in tmp_path.glob("*.txt"))
    for fname in files:
        assert (tmp_path / fname).read_text() == (ref.workdir / fname).read_text(), fname


@pytest.mark.parametrize("name", [f"bad {c}" for c in BAD_BALANCE]
                         + [f"bad2d {c}" for c in BAD_2D]
                         + [f"badp {c}" for c in BAD_PROCESSORS]
                         + ["bad processors after box", "bad balance before box"])
def test_bad_arguments_give_lammps_message(name, lammps, tmp_path):
    ref = lammps[name]
    got = pylmp_run(_decks()[name], tmp_path)
    assert ref.error is not None
    # LAMMPS's first line (some messages go on with a "For more information" line)
    assert got.error.splitlines()[0] == ref.error
