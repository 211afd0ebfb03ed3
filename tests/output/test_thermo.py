"""Thermo output against LAMMPS: the tables print identically, character for character, for
thermo_style one/multi/yaml/custom with many keywords, user formats, column names, norm,
thermo every N / v_name, and several runs; "-0" for KinEng with no atoms and dynamic dof."""

import pytest
from output_harness import SCENE, both, thermo_blocks

pytestmark = pytest.mark.lammps

# grains far apart and slow: no contacts in these short runs, the pressure is kinetic only
DILUTE = """\
atom_style sphere
boundary p p fm
newton off
comm_modify vel yes
region reg block 0 10 0 10 0 10 units box
create_box 1 reg
create_atoms 1 random 40 4 NULL overlap 1.5
velocity all create 0.3 17 loop geom
timestep 0.001
pair_style gran/hooke/history 2000.0 NULL 50.0 NULL 0.5 0
pair_coeff * *
fix 1 all nve/sphere
fix 2 all gravity 1.0 vector 0 0 -1
fix 3 all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 0 zplane 0.0 10.0
"""

KEYWORDS = ("step atoms temp ke etotal pe evdwl ecoul epair ebond eangle edihed eimp emol "
            "elong etail ecouple econserve vol density lx ly lz xlo xhi ylo yhi zlo "
            "zhi xy xz yz avecx avecy avecz bvecx bvecy bvecz cvecx cvecy cvecz xlat ylat zlat bonds angles dihedrals impropers dt time elapsed "
            "elaplong part fmax fnorm nbuild ndanger cella cellb cellc cellalpha cellbeta "
            "cellgamma")


def _same_tables(ref, ours):
    expected = thermo_blocks(ref.stdout)
    assert expected, "LAMMPS printed no thermo table"
    assert thermo_blocks(ours.stdout) == expected


def test_custom_keywords_formats_and_norm(tmp_path):
    deck = SCENE + f"""
compute rot all erotate/sphere
compute k all ke
variable twice equal 2*step
thermo_style custom {KEYWORDS} c_rot c_k c_thermo_temp[1] v_twice
thermo 40
run 100
thermo_modify norm no format float %.15g format int %8d
run 60
thermo_modify norm yes format none format 3 %12.6e format step %-7d colname ke KE \
colname -1 last
run 50
thermo_style custom step atoms temp ke
thermo_modify format line "%d %d %.3f %.4f"
run 30
"""
    _same_tables(*both(tmp_path, deck))


def test_one_multi_yaml_and_line_styles(tmp_path):
    deck = SCENE + """
thermo 7
run 14
thermo_style multi
run 10
thermo_style yaml
run 10
thermo_style custom step temp ke atoms
thermo_modify line multi
run 5
thermo_modify line yaml format float %10.3f
run 5
thermo_modify line one
run 5
"""
    _same_tables(*both(tmp_path, deck))


def test_thermo_every_variable_and_default(tmp_path):
    """thermo 0 prints the first and last step; thermo v_name at the steps it returns."""
    deck = SCENE + """
thermo_style custom step temp
run 25
variable next equal 3*(1+floor(step/3))+1
thermo v_next
run 25
thermo 10
run 25 start 0 stop 100
"""
    _same_tables(*both(tmp_path, deck))


def test_si_units_do_not_normalize(tmp_path):
    deck = """
units si
atom_style sphere
boundary p p p
comm_modify vel yes
region reg block 0 0.01 0 0.01 0 0.01 units box
create_box 1 reg
create_atoms 1 random 20 7 NULL
set type 1 diameter 0.0005
velocity all create 1.0e20 99 loop geom
pair_style gran/hooke 2000.0 NULL 50.0 NULL 0.5 0
pair_coeff * *
fix 1 all nve/sphere
compute k all ke
thermo_style custom step temp ke c_k vol density
thermo_modify format float %.12g
run 10
thermo_modify norm yes
run 10
"""
    _same_tables(*both(tmp_path, deck))


def test_pour_prints_minus_zero(tmp_path):
    """in.pour's first row: no atoms yet, dynamic dof: KinEng = 0 * 0.5 * -3 = -0."""
    deck = open("/work/shared/decks/in.pour").read()
    deck = deck.replace("run\t\t25000", "run\t\t1500").replace("thermo\t\t1000", "thermo\t\t500")
    ref, ours = both(tmp_path, deck)
    _same_tables(ref, ours)
    assert "         0           0  -0              0              6600         " \
        in ours.stdout.splitlines()


def test_pressure_with_contacts(tmp_path):
    deck = SCENE + """
compute p all pressure thermo_temp
thermo_style custom step press pxx pyy pzz pxy pxz pyz c_p[1] enthalpy
thermo_modify format float %.15g
thermo 20
run 60
"""
    _same_tables(*both(tmp_path, deck))


def test_kinetic_pressure_without_contacts(tmp_path):
    """No contacts: the pressure is the kinetic part only, in both engines."""
    deck = DILUTE + """
compute pk all pressure thermo_temp ke
compute pv all pressure NULL virial
thermo_style custom step temp press pxx pyy pzz pxy pxz pyz c_pk c_pk[4] c_pv
thermo_modify format float %.15g
run 5
"""
    _same_tables(*both(tmp_path, deck))


def test_keywords_in_variables_between_runs(tmp_path):
    """Between runs a thermo keyword in a variable uses the value its compute has (stale
    after velocities change), computing it only if it has none since the run's setup."""
    deck = SCENE + """
run 0
velocity all set 1 1 1
variable t equal temp
variable p equal pxx
variable e equal etotal
variable s equal step
print "VALUES $t $p $e $s $(vol) $(atoms) $(lx) $(dt) $(time)"
run 3
print "VALUES $t $p $e $s"
"""
    ref, ours = both(tmp_path, deck)

    def printed(text):
        return [line for line in text.splitlines() if line.startswith("VALUES")]

    assert printed(ours.stdout) == printed(ref.stdout)


def test_warning_limit(tmp_path):
    """thermo_modify warn: past 100 warnings LAMMPS suppresses them and says so at the next
    thermo output; reset, N, always and ignore change the limit."""
    warn = "thermo_modify temp t1\n"
    deck = SCENE + "group g1 id 1\ncompute t1 g1 temp\nthermo_style custom step temp\n" + \
        warn * 103 + "run 2\n" + warn + "thermo_modify warn reset\n" + warn + \
        "thermo_modify warn 3\n" + warn * 2 + "run 2\n" + warn * 2 + \
        "thermo_modify warn always\n" + warn + "run 1\nthermo_modify warn ignore\n" + warn + \
        "run 1\nthermo_modify warn default\n" + warn + "run 1\n"
    ref, ours = both(tmp_path, deck)
    _same_tables(ref, ours)

    def warnings(text):
        return [line.split(" (")[0] for line in text.splitlines() if line.startswith("WARNING")]

    assert warnings(ours.stdout) == warnings(ref.stdout)
