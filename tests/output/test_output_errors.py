"""Bad arguments to run, thermo, thermo_style, thermo_modify, dump, dump_modify, undump,
write_dump, compute, compute_modify, uncompute and the compute styles: pylmp prints the ERROR
(and WARNING) lines LAMMPS prints for the same deck (taken from a LAMMPS run each time)."""

import pytest
from output_harness import lammps_messages, pylmp_messages

pytestmark = pytest.mark.lammps

PREFIX = """\
atom_style sphere
boundary p p fm
newton off
comm_modify vel yes
region reg block 0 10 0 10 0 10 units box
create_box 2 reg
create_atoms 1 random 5 12345 NULL
velocity all create 1.0 4928 loop geom
pair_style gran/hooke/history 2000.0 NULL 50.0 NULL 0.5 0
pair_coeff * *
timestep 0.001
fix 1 all nve/sphere
compute 1 all erotate/sphere
compute t all temp
compute pa all property/atom radius
compute pa2 all property/atom radius mass
variable a string hello
variable e equal step
"""

RUN = """run | run x | run -1 | run 10 start | run 10 start 5 | run 10 stop 5 | run 10 stop x |
run 10 pre | run 10 pre maybe | run 10 post maybe | run 10 every | run 10 every 0 NULL |
run 10 every x NULL | run 10 foo | run 10 start -1 | run 3000000000 | run 4 upto ;; run 2 upto
"""
THERMO = """thermo | thermo x | thermo -1 | thermo 10 20 | thermo v_nope ;; run 0 |
thermo v_a ;; run 0 | thermo_style | thermo_style foo | thermo_style custom |
thermo_style custom step foo | thermo_style custom step c_nope | thermo_style custom step c_pa |
thermo_style custom step c_1[2] | thermo_style custom step c_t[7] |
thermo_style custom step c_t[1][1] | thermo_style custom step f_1 |
thermo_style custom step f_nope | thermo_style custom step v_nope |
thermo_style custom step v_a | thermo_style custom step v_e[1] |
thermo_style custom step c_1 c_t[2] v_e f_1[1] | thermo_style custom step v_e[1][2] |
thermo_style custom step c_[1] | thermo_modify | thermo_modify foo | thermo_modify norm |
thermo_modify norm maybe | thermo_modify lost | thermo_modify lost maybe |
thermo_modify lost/bond maybe | thermo_modify flush maybe | thermo_modify line maybe |
thermo_modify format | thermo_modify format line | thermo_modify format int %f |
thermo_modify format 0 %g | thermo_modify format 99 %g | thermo_modify format foo %g |
thermo_modify temp | thermo_modify temp nope | thermo_modify temp 1 | thermo_modify press t |
thermo_style custom step ;; thermo_modify temp t | thermo_modify every 10 |
thermo_modify norm yes ;; thermo_style one | thermo_modify colname 0 X |
compute g all temp ;; group g1 id 1 ;; compute t1 g1 temp ;; thermo_modify temp t1
"""
DUMP = """dump | dump 1 all atom | dump 1 all atom 10 | dump 1 nope atom 10 d.txt |
dump 1 all foo 10 d.txt | dump 1 all atom 0 d.txt | dump 1 all atom x d.txt |
dump 1 all atom 10 d.txt extra | dump 1 all custom 10 d.txt | dump 1 all custom 10 d.txt id foo |
dump 1 all custom 10 d.txt id c_nope | dump 1 all custom 10 d.txt id c_1 |
dump 1 all custom 10 d.txt id c_pa[1] | dump 1 all custom 10 d.txt id v_e |
dump 1 all custom 10 d.txt id v_nope | dump 1 all custom 10 d.txt id f_1 |
dump 1 all custom 10 d.txt id f_nope | dump 1 all custom 10 d.txt id q |
dump 1 all custom 10 d.txt id mol | dump 1 all custom 10 d.txt id c_pa2 |
dump 1 all custom 10 d.txt id c_pa2[3] | dump 1 all custom 10 d.txt id c_pa[*] |
dump 1 all atom 10 d.txt ;; dump 1 all atom 10 e.txt | dump_modify | dump_modify 1 |
dump_modify nope sort id | D ;; dump_modify 1 | D ;; dump_modify 1 foo | D ;; dump_modify 1 sort |
D ;; dump_modify 1 sort foo | D ;; dump_modify 1 sort 0 | D ;; dump_modify 1 sort 99 ;; run 0 |
D ;; dump_modify 1 every 0 | D ;; dump_modify 1 every v_nope ;; run 0 |
D ;; dump_modify 1 every v_a ;; run 0 | D ;; dump_modify 1 first maybe |
D ;; dump_modify 1 pad -1 | D ;; dump_modify 1 format | D ;; dump_modify 1 format float |
D ;; dump_modify 1 format 9 %g | D ;; dump_modify 1 format int %g |
D ;; dump_modify 1 thresh x > 1 | D ;; dump_modify 1 scale maybe | D ;; dump_modify 1 image maybe |
D ;; dump_modify 1 append maybe | C ;; dump_modify 1 thresh foo > 1 |
C ;; dump_modify 1 thresh x ? 1 | C ;; dump_modify 1 thresh x > foo | C ;; dump_modify 1 thresh |
C ;; dump_modify 1 element C | C ;; dump_modify 1 region nope | C ;; dump_modify 1 scale yes |
C ;; dump_modify 1 colname 5 foo | C ;; dump_modify 1 colname foo bar |
C ;; dump_modify 1 format 5 %g | C ;; dump_modify 1 format int %g | C ;; dump_modify 1 sort 3 ;; run 0 |
C ;; dump_modify 1 region | C ;; dump_modify 1 units maybe |
C ;; dump_modify 1 format line "%d" ;; run 0 | undump | undump nope | undump 1 2 |
D ;; undump 1 ;; undump 1 | D ;; dump_modify 1 skip e | D ;; dump_modify 1 skip v_nope ;; run 0 |
D ;; dump_modify 1 skip v_a ;; run 0 | D ;; dump_modify 1 colname xs X |
D ;; dump_modify 1 colname 9 X | D ;; dump_modify 1 colname -9 X | C ;; dump_modify 1 colname -3 X |
C ;; dump_modify 1 colname 0 X | D ;; dump_modify 1 colname | D ;; dump_modify 1 maxfiles 2 |
D ;; dump_modify 1 nfile 2 | D ;; dump_modify 1 fileper 2 | D ;; dump_modify 1 header maybe |
D ;; dump_modify 1 pbc maybe | D ;; dump_modify 1 buffer maybe | write_dump | write_dump all atom | write_dump all atom w.txt modify |
write_dump all atom w.txt foo | write_dump nope atom w.txt
"""
COMPUTE = """compute | compute 2 all | compute 2 nope ke | compute 2 all foo | compute 2 all ke extra |
compute 2 all temp extra | compute 2 all erotate/sphere extra | compute 1 all ke |
compute 1+ all ke | compute thermo_temp all temp | compute 2 all ke/atom extra |
compute 2 all erotate/sphere/atom extra | compute 2 all reduce | compute 2 all reduce sum |
compute 2 all reduce foo x | compute 2 all reduce sum foo | compute 2 all reduce sum c_nope |
compute 2 all reduce sum c_1 | compute 2 all reduce sum c_pa[1] | compute 2 all reduce sum v_e |
compute 2 all reduce sum v_nope | compute 2 all reduce sum f_1 | compute 2 all reduce sum f_nope |
compute 2 all reduce sum x replace 1 2 | compute 2 all reduce max x y replace 1 3 |
compute 2 all reduce max x y replace 3 1 | compute 2 all reduce max x y replace 1 1 |
compute 2 all reduce max x y replace 1 | compute 2 all reduce sum x[1] |
compute 2 all reduce sum c_pa[1][2] | compute 2 all reduce sum c_pa2 |
compute 2 all reduce sum c_pa2[3] | compute 2 all reduce sum c_pa[*] |
compute 2 all reduce sum x inputs local | compute 2 all reduce sum d_foo |
compute 2 all reduce sum i_foo | compute 2 all property/atom | compute 2 all property/atom foo |
compute 2 all property/atom q | compute 2 all property/atom mol |
compute 2 all property/atom angmomx | compute_modify | compute_modify 1 |
compute_modify nope extra/dof 1 | compute_modify t foo 1 | compute_modify t extra/dof |
compute_modify t extra/dof x | compute_modify t dynamic/dof maybe | compute_modify t dynamic maybe |
uncompute | uncompute nope | uncompute 1 2 | uncompute thermo_temp ;; run 0 |
compute p all pressure | compute p 1 pressure t | compute p all pressure nope |
compute p all pressure 1 | compute p all pressure t foo | compute p all pressure NULL |
compute p all pe foo | compute p 1 pe | group g1 id 1 ;; compute p g1 pressure t |
group g1 id 1 ;; compute p g1 pe
"""
# D and C stand for a dump atom and a dump custom defined first
SHORTHAND = {"D": "dump 1 all atom 10 d.txt", "C": "dump 1 all custom 10 d.txt id x"}


def _cases(table: str) -> list[str]:
    return [c.strip() for c in table.replace("\n", " ").split(" | ") if c.strip()]


CASES = _cases(RUN) + _cases(THERMO) + _cases(DUMP) + _cases(COMPUTE)


def _deck(case: str) -> str:
    lines = [SHORTHAND.get(part.strip(), part.strip()) for part in case.split(";;")]
    return PREFIX + "\n".join(lines) + "\n"


@pytest.mark.parametrize("case", CASES)
def test_same_messages_as_lammps(tmp_path, case):
    deck = _deck(case)
    expected = lammps_messages(tmp_path, deck)
    assert expected, f"LAMMPS prints no error or warning for {case!r}"
    assert pylmp_messages(tmp_path, deck) == expected


NO_BOX = """thermo_style custom step | run 0 | write_dump all atom w.txt"""


@pytest.mark.parametrize("case", _cases(NO_BOX))
def test_commands_before_the_box(tmp_path, case):
    deck = case + "\n"
    assert pylmp_messages(tmp_path, deck) == lammps_messages(tmp_path, deck)
