"""fix property/atom (mol, q, temperature, heatflow, i_/d_ vectors, i2_/d2_ arrays) against
LAMMPS: values set by ``set`` (constants, atom-style variables, mol selection), carried
through sorting, deletion, restart and read_data, seen by dump custom, compute property/atom,
group molecule and write_data; and the ERROR texts of bad uses."""

from __future__ import annotations

from pathlib import Path

import pytest
from error_decks import lammps_errors, pylmp_error

from pylmp.compare.testing import run_both

pytestmark = pytest.mark.lammps

SCENE = """
units lj
atom_style sphere
fix pa all property/atom mol i_flag d_val i2_arr 2 d2_darr 3 ghost yes
fix pb all property/atom q temperature heatflow
region box block 0 6 0 6 0 6
create_box 2 box
create_atoms 1 random 60 4821 NULL overlap 1.0 maxtry 200
set type 1 diameter 1.0 density 1.0
variable m atom 1+(id%7)
variable fl atom id*3.7
set group all mol v_m i_flag v_fl d_val 0.125 charge 0.5
set mol 2*3 type 2 i2_arr[2] 4 d2_darr[3] -1.5e-7 temperature 3.25
set atom 5*9 mol 11 d2_darr[1] v_fl
set region box d_val 1e20
group m23 molecule 2:3
group m5 molecule <> 5 6
group top region box
group inc id 1 2
group inc include molecule
pair_style gran/hooke 2000.0 NULL 50.0 NULL 0.5 0
pair_coeff * *
comm_modify vel yes
atom_modify sort 5 1.0
fix g all gravity 1.0 vector 0 0 -1
fix i all nve/sphere
compute p all property/atom mol i_flag d2_darr[3] q temperature
compute s all reduce sum c_p[1] c_p[2] c_p[3] c_p[4] c_p[5]
thermo_style custom step atoms c_s[1] c_s[2] c_s[3] c_s[4] c_s[5]
thermo 10
dump d all custom 20 mol.dump id type mol i_flag d_val i2_arr[2] d2_darr[3] q
dump_modify d sort id
run 30
region cut block 0 6 0 6 0 1.5
delete_atoms region cut
run 20
write_data out.data
write_restart out.restart
clear
units lj
atom_style sphere
fix pa all property/atom mol i_flag d_val i2_arr 2 d2_darr 3 ghost yes
fix pb all property/atom q temperature heatflow
read_restart out.restart
write_data restart.data
clear
units lj
atom_style sphere
fix pa all property/atom mol i_flag d_val i2_arr 2 d2_darr 3 ghost yes
fix pb all property/atom q temperature heatflow
read_data out.data fix pa NULL pa fix pb NULL pb
fix pm all property/atom i_only
set atom 3 i_only 8
write_data reread.data
write_data nofix.data nofix
"""


def _same_file(ref: Path, cand: Path, name: str) -> None:
    a = (ref / name).read_text().splitlines()[1:]   # the first line names the engine's time
    b = (cand / name).read_text().splitlines()[1:]
    assert a == b, f"{name} differs"


def test_columns_through_set_run_restart_and_data_files(tmp_path):
    ref, cand = run_both(SCENE, tmp_path)
    assert cand.thermo() == ref.thermo()
    for name in ("mol.dump", "out.data", "restart.data", "reread.data", "nofix.data"):
        _same_file(ref.workdir, cand.workdir, name)
    for line in ref.stdout.splitlines():
        if "settings made for" in line or "atoms in group" in line:
            assert line in cand.stdout


MOLECULES_ONLY = """
units lj
atom_style sphere
region box block 0 4 0 4 0 4
create_box 1 box
create_atoms 1 single 1 1 1
create_atoms 1 single 2 2 2
fix pm all property/atom mol ghost yes
set atom 2 mol 12
write_data m.data
clear
units lj
atom_style sphere
fix pm all property/atom mol ghost yes
read_data m.data fix pm NULL Molecules
set mol 12 mol 4
write_data m2.data
fix pm all property/atom mol ghost yes
write_data m3.data
"""


def test_molecules_section(tmp_path):
    ref, cand = run_both(MOLECULES_ONLY, tmp_path)
    for name in ("m.data", "m2.data", "m3.data"):
        _same_file(ref.workdir, cand.workdir, name)
    assert "\nMolecules\n\n1 0\n2 4\n" in (cand.workdir / "m2.data").read_text()
    # a fix redefined under its ID starts from zeros, as LAMMPS deletes the old one first
    assert "\nMolecules\n\n1 0\n2 0\n" in (cand.workdir / "m3.data").read_text()


BASE = """
units lj
atom_style sphere
region box block 0 4 0 4 0 4
create_box 2 box
create_atoms 1 single 1 1 1
"""
DATA = """LAMMPS data

1 atoms
1 atom types
0 4 xlo xhi
0 4 ylo yhi
0 4 zlo zhi

Atoms

1 1 1 1 1 1 1

Molecules

{}
"""
ERROR_DECKS = [BASE + tail for tail in (
    "dump d all custom 1 d.dump id i_nope",
    "compute p all property/atom i_nope",
    "fix p all property/atom d_x\ndump d all custom 1 d.dump i_x",
    "fix p all property/atom d2_x 2\ndump d all custom 1 d.dump d_x",
    "fix p all property/atom d2_x 2\ndump d all custom 1 d.dump d2_x[3]",
    "fix p all property/atom d2_x 2\ncompute p all property/atom d_x",
    "fix p all property/atom d_x\ndump d all custom 1 d.dump d2_x[1]",
    "fix p all property/atom d_x\ncompute p all property/atom d2_x[1]",
    "fix p all property/atom d2_x 2\ncompute p all property/atom d2_x",
    "compute p all property/atom mol",
    "compute p all property/atom q",
    "dump d all custom 1 d.dump mol",
    "set atom 1 temperature 1",
    "set atom 1 mol 1",
    "set mol 1 type 1",
    "set atom 1 charge 1",
    "fix p all property/atom temperature\nset atom 1 temperature -1",
    "fix p all property/atom mol\nset atom 1 mol -1",
    "fix p all property/atom mol\nset atom 1 mol 1.5",
    "fix p all property/atom rmass",
    "fix p all property/atom mol ghost maybe",
    "fix p all property/atom mol foo",
    "fix p all property/atom",
    "fix p all property/atom foo",
    "fix Atoms all property/atom i_a",
    "fix p all property/atom i2_a 0",
    "fix p all property/atom i2_a",
    "fix p all property/atom i_a d_a",
    "fix p all property/atom i2_a 2 d2_a 3",
    "fix p all property/atom i_a\nfix p2 all property/atom i_a",
    "fix p all property/atom mol\nfix p2 all property/atom mol",
    "fix p all property/atom q q",
    "group g molecule 1",
    "group g include molecule",
    "fix p all property/atom i_a\nset atom 1 d_a 1",
    "fix p all property/atom d_a\nset atom 1 i_a 1",
    "fix p all property/atom i2_a 2\nset atom 1 i_a 1",
    "fix p all property/atom i2_a 2\nset atom 1 i2_a[3] 1",
    "fix p all property/atom i_a\nset atom 1 i2_a[1] 1",
    "fix p all property/atom i_a\nset atom 1 i_a 1.5",
    "set atom 1 i_a 1",
)] + [
    "units lj\natom_style sphere\nread_data m.data fix nope NULL Molecules",
    "units lj\natom_style sphere\nfix pm all property/atom mol\nread_data m.data fix pm NULL",
] + ["units lj\natom_style sphere\nfix pm all property/atom mol\n"
     f"read_data {name} fix pm NULL Molecules"
     for name in ("bad1.data", "bad2.data", "bad3.data")]
BAD_DATA = {"bad1.data": "1 3 4", "bad2.data": "1 3.5", "bad3.data": "2 3"}


def test_error_texts(tmp_path):
    decks = []
    for deck in ERROR_DECKS:
        decks.append(deck)
    roots = [tmp_path / "lammps", tmp_path / "pylmp"]
    for root in roots:
        for k in range(len(decks)):
            work = root / f"deck{k}" if root.name == "lammps" else root / str(k)
            work.mkdir(parents=True, exist_ok=True)
            for name, line in BAD_DATA.items():
                (work / name).write_text(DATA.format(line))
    expected = lammps_errors(decks, roots[0])
    got = [pylmp_error(deck, roots[1] / str(k)) for k, deck in enumerate(decks)]
    assert all(e is not None for e in expected)
    assert [e.splitlines()[0] for e in expected] == got


VARIABLES = """units lj
atom_style sphere
atom_modify map array
fix prop all property/atom mol q ghost yes
region box block 0 10 0 10 0 10 units box
create_box 3 box
molecule d molecule.data
create_atoms 0 random 4 321 NULL mol d 777 units box
set atom 3 charge 0.25
variable m atom mol%3+q*2
variable one equal mol[7]+q[3]
variable g atom mol==2
group two variable g
compute s all reduce sum v_m
thermo_style custom step c_s v_one
dump d all custom 1 v.dump id v_m
dump_modify d sort id
run 0
"""


def test_mol_and_q_in_variables(tmp_path):
    """mol and q in atom-style formulas and as mol[ID], q[ID]: thermo and dump identical."""
    template = Path(__file__).parent / "templates" / "molecule.data"
    ref, cand = run_both(VARIABLES, tmp_path, files=[template])
    assert cand.thermo() == ref.thermo()
    assert (cand.workdir / "v.dump").read_text() == (ref.workdir / "v.dump").read_text()
    assert "5 atoms in group two" in cand.stdout
