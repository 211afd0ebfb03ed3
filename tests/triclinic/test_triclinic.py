"""Triclinic boxes against LAMMPS (22 Jul 2025): create_box on a prism, read_data/write_data
with tilts, the tilt and cell thermo keywords, triclinic dump headers and scaled/unwrapped
columns, ghosts and newton/tri neighbor lists of a Hertzian pack in a tilted periodic box, and
a sheared pack (fix deform xy erate, remap v, box flips, compute temp/deform); per atom
bit-identical (every lamda round trip LAMMPS makes is made here too), thermo digits identical;
LAMMPS's ERROR texts."""

import numpy as np
import pytest
from error_decks import lammps_errors, pylmp_error

pytestmark = pytest.mark.lammps

TILTED = """units lj
atom_style sphere
boundary p p p
comm_modify vel yes
region box prism 0 10 0 8 0 6 2.0 1.0 -1.5 units box
create_box 1 box
create_atoms 1 random 200 1234 NULL overlap 1.0 maxtry 100
set type 1 diameter 1.0
set type 1 density 1.0
velocity all create 1.0 4928 loop geom
pair_style gran/hertz/history 2000.0 NULL 50.0 NULL 0.5 0
pair_coeff * *
fix 1 all nve/sphere
thermo_style custom step ke xy xz yz xlat cella cellb cellc cellalpha cellbeta cellgamma vol
thermo 50
dump 1 all custom 50 a.dump id x y z vx vy vz fx fy fz omegax omegay omegaz ix iy iz
dump_modify 1 sort id format float %.17g
dump 2 all custom 100 b.dump id xs ys zs xu yu zu xsu ysu zsu ix iy iz
dump_modify 2 sort id
run 100
"""

SHEARED = """units lj
atom_style sphere
boundary p p p
comm_modify vel yes
region box prism 0 8 0 8 0 8 0 0 0 units box
create_box 1 box
create_atoms 1 random 150 5151 NULL units box overlap 1.0 maxtry 200
velocity all create 1.0 4321 loop geom
pair_style gran/hertz/history 2000 NULL 50 NULL 0.5 1
pair_coeff * *
fix 1 all nve/sphere
timestep 0.001
fix d all deform 1 {deform}
compute td all temp/deform
thermo_style custom step ke c_td c_td[4] xy xz yz cellgamma press
thermo 50
dump 1 all custom 100 a.dump id x y z vx vy vz ix iy iz
dump_modify 1 sort id format float %.17g
run 200
"""


def frames(path):
    """Per snapshot: its header lines and the atom table."""
    out = {}
    for block in path.read_text().split("ITEM: TIMESTEP\n")[1:]:
        lines = block.splitlines()
        out[int(lines[0])] = (lines[:8], np.array([[float(v) for v in line.split()]
                                                   for line in lines[9:]]))
    return out


def assert_dumps_agree(ref_path, got_path, int_columns, tolerance=0.0):
    ref, got = frames(ref_path), frames(got_path)
    assert sorted(ref) == sorted(got)
    for step in ref:
        (ref_head, a), (got_head, b) = ref[step], got[step]
        assert got_head == ref_head, step
        assert (b[:, int_columns] == a[:, int_columns]).all(), step
        scale = np.maximum(np.abs(a).max(axis=0), 1e-300)
        assert (np.abs(b - a) / scale).max() <= tolerance, step


def info_block(run):
    text = run.stdout
    block = text[text.index("Neighbor list info"):text.index("Setting up Verlet")]
    # pylmp's own contact-time line follows the block
    return "\n".join(ln for ln in block.splitlines() if not ln.startswith("Contact time"))


@pytest.mark.parametrize("newton, boundary", [("on", "p p p"), ("off", "p p p"),
                                              ("on", "p p s")])
def test_tilted_pack_as_lammps(newton, boundary, lammps, pylmp):
    """Ghosts through tilted faces, newton/tri (or newtoff) lists, lamda wrapping (and
    shrink-wrapping through lamda coordinates), tilt thermo keywords and the triclinic dump
    header, over 100 steps."""
    deck = TILTED.replace("units lj\n", f"units lj\nnewton {newton}\n").replace(
        "boundary p p p", f"boundary {boundary}")
    ref, got = lammps(deck), pylmp(deck)
    assert ref.returncode == got.returncode == 0, got.stdout[-800:]
    assert "Created triclinic box = (0 0 0) to (10 8 6) with tilt (2 1 -1.5)" in got.stdout
    assert info_block(got) == info_block(ref)
    assert ("half/size/bin/atomonly/newton/tri" if newton == "on"
            else "half/size/bin/atomonly/newtoff") in info_block(got)
    assert got.thermo() == ref.thermo()
    for key in ("Nghost:", "Neighs:", "Neighbor list builds"):
        assert [ln for ln in got.stdout.splitlines() if ln.startswith(key)] == \
            [ln for ln in ref.stdout.splitlines() if ln.startswith(key)]
    assert_dumps_agree(ref.workdir / "a.dump", got.workdir / "a.dump", [0, 13, 14, 15])
    assert (got.workdir / "b.dump").read_text() == (ref.workdir / "b.dump").read_text()


@pytest.mark.parametrize("deform", [
    "xy erate 3.0 remap v",                       # flips once at xy = 4 (half of x)
    "xy erate 1.0 remap v flip no",
    "xz vel 2.0 yz wiggle 1.0 0.15 remap x",
    "xy final -2.5 y erate 0.3 remap v",
])
def test_sheared_pack_as_lammps(deform, lammps, pylmp):
    """The acceptance check: a Hertzian pack sheared by fix deform, compute temp/deform."""
    deck = SHEARED.format(deform=deform)
    ref, got = lammps(deck), pylmp(deck)
    assert ref.returncode == got.returncode == 0, got.stdout[-800:]
    assert got.thermo() == ref.thermo()
    assert [ln for ln in got.stdout.splitlines() if "builds" in ln] == \
        [ln for ln in ref.stdout.splitlines() if "builds" in ln]
    assert_dumps_agree(ref.workdir / "a.dump", got.workdir / "a.dump", [0, 7, 8, 9])


SHEARED_2D = """units lj
atom_style sphere
dimension 2
boundary p p p
comm_modify vel yes
region box prism 0 12 0 10 -0.5 0.5 3.0 0 0 units box
create_box 1 box
create_atoms 1 random 80 777 NULL overlap 1.0 maxtry 100
velocity all create 1.0 4928 loop geom
pair_style gran/hooke/history 2000.0 NULL 50.0 NULL 0.5 0
pair_coeff * *
fix 1 all nve/sphere
fix 2 all enforce2d
fix d all deform 1 xy erate 1.0 remap v
thermo 100
dump 1 all custom 100 a.dump id x y z vx vy vz ix iy iz
dump_modify 1 sort id format float %.17g
run 300
"""


def test_sheared_2d_pack_as_lammps(lammps, pylmp):
    """2d: half/bin/2d/tri stencils, an xy tilt that flips."""
    ref, got = lammps(SHEARED_2D), pylmp(SHEARED_2D)
    assert ref.returncode == got.returncode == 0, got.stdout[-800:]
    assert "stencil: half/bin/2d/tri" in got.stdout
    assert got.thermo() == ref.thermo()
    assert (got.workdir / "a.dump").read_text() == (ref.workdir / "a.dump").read_text()


def test_tilt_styles_as_lammps(lammps, pylmp):
    """trate (on a box tilted to start with), delta and variable tilts."""
    deck = SHEARED.replace("prism 0 8 0 8 0 8 0 0 0", "prism 0 8 0 8 0 8 0.4 0 0").format(
        deform="xy trate 0.8 yz delta 1.0 xz variable v_d v_r remap v").replace(
        "fix d all", "variable d equal 0.002*step\nvariable r equal 2.0\nfix d all")
    ref, got = lammps(deck), pylmp(deck)
    assert ref.returncode == got.returncode == 0, got.stdout[-800:]
    assert got.thermo() == ref.thermo()
    assert (got.workdir / "a.dump").read_text() == (ref.workdir / "a.dump").read_text()


def test_data_files_as_lammps(lammps, pylmp):
    """write_data writes the tilt line; read_data reads it back (and wraps atoms through
    tilted faces); a lattice filling the triclinic box."""
    deck = """units lj
atom_style sphere
boundary p p p
lattice sc 1.0
region box prism 0 5 0 4 0 3 1.5 -0.5 0.7
create_box 1 box
create_atoms 1 box
write_data one.data
clear
units lj
atom_style sphere
read_data one.data
displace_atoms all move 0.3 3.9 2.8 units box
write_data two.data
"""
    ref, got = lammps(deck), pylmp(deck)
    assert ref.returncode == got.returncode == 0, got.stdout[-800:]
    for name in ("one.data", "two.data"):
        ours = (got.workdir / name).read_text().splitlines()[1:]
        assert ours == (ref.workdir / name).read_text().splitlines()[1:]
    assert "1.5 -0.5 0.7 xy xz yz" in (got.workdir / "one.data").read_text()


SCENE = """units lj
atom_style sphere
boundary p p p
region box prism 0 4 0 3 0 5 0.5 0 0
create_box 1 box
create_atoms 1 single 1 1 1
fix 1 all nve/sphere
"""
ERRORS = [
    SCENE + "fix d all deform 1 xy scale 1.0\n",
    SCENE + "fix d all deform 1 xy volume\n",
    SCENE + "fix d all deform 1 xy final\n",
    SCENE + "fix d all deform 1 xz trate 0.1\nrun 1\n",
    SCENE.replace("p p p", "p s p") + "fix d all deform 1 xy erate 0.1\n",
    SCENE.replace("prism 0 4 0 3 0 5 0.5 0 0", "block 0 4 0 3 0 5")
    + "fix d all deform 1 xy erate 0.1\n",
    "units lj\natom_style sphere\ndimension 2\nregion box prism 0 4 0 3 -1 1 0.5 0.2 0\n"
    "create_box 1 box\n",
    SCENE + "change_box all ortho\n",
    SCENE + "compute c all chunk/atom bin/1d x lower 0.5\n",
    SCENE + "variable d equal 0.1\nfix d all deform 1 xy erate 0.1 yz variable v_d v_d\nrun 1\n",
    SCENE.replace("prism 0 4 0 3 0 5 0.5 0 0", "block 0 4 0 3 0 5") + "change_box all xy final 1\n",
]


@pytest.fixture(scope="module")
def lammps_messages(tmp_path_factory):
    return lammps_errors(ERRORS, tmp_path_factory.mktemp("lammps"))


@pytest.mark.parametrize("k", range(len(ERRORS)))
def test_errors_as_lammps(k, lammps_messages, tmp_path):
    assert lammps_messages[k] is not None
    assert pylmp_error(ERRORS[k], tmp_path) == lammps_messages[k]


def test_large_skew_warns_as_lammps(lammps, pylmp):
    deck = ("units lj\natom_style sphere\nregion box prism 0 10 0 8 0 6 4.5 0 0\n"
            "create_box 1 box\n")
    ref, got = lammps(deck), pylmp(deck)
    warning = "WARNING: Triclinic box skew is large. LAMMPS will run inefficiently."
    assert warning in ref.stdout and warning in got.stdout


def test_change_box_as_lammps(lammps, pylmp):
    """change_box triclinic, tilts final/delta with remap and units, x scale with a tilt,
    back to ortho with a boundary change: printed boxes and data files identical."""
    deck = """units lj
atom_style sphere
boundary p p p
lattice sc 1.0
region box block 0 5 0 4 0 3
create_box 1 box
create_atoms 1 box
change_box all triclinic
change_box all xy final 1.5 xz delta -0.5 yz final 0.7 remap units box
write_data one.data
change_box all x scale 1.2 xy delta 0.3 remap
change_box all boundary p f p yz final 0 xy final 0 xz final 0 ortho
write_data two.data
"""
    ref, got = lammps(deck), pylmp(deck)
    assert ref.returncode == got.returncode == 0, got.stdout[-800:]
    boxes = [ln for ln in ref.stdout.splitlines() if " box = " in ln]
    assert [ln for ln in got.stdout.splitlines() if " box = " in ln] == boxes
    assert any("triclinic box" in ln for ln in boxes)
    for name in ("one.data", "two.data"):
        assert (got.workdir / name).read_text().splitlines()[1:] == \
            (ref.workdir / name).read_text().splitlines()[1:]


RESTART = """units lj
atom_style sphere
boundary p p p
comm_modify vel yes
region box prism 0 8 0 8 0 8 1.0 0.5 -0.5 units box
create_box 1 box
create_atoms 1 random 150 5151 NULL units box overlap 1.0 maxtry 200
velocity all create 1.0 4321 loop geom
pair_style gran/hertz/history 2000 NULL 50 NULL 0.5 1
pair_coeff * *
fix 1 all nve/sphere
timestep 0.001
write_restart zero.restart
run 50
write_restart one.restart
"""
CONTINUE = """read_restart {path}
comm_modify vel yes
fix 1 all nve/sphere
timestep 0.001
dump 1 all custom 50 r.dump id x y z vx vy vz ix iy iz
dump_modify 1 sort id format float %.17g
run 50
"""


def test_restart_files_as_lammps(lammps, pylmp):
    """A triclinic box in restart files: written byte-identical, and a run continued by pylmp
    from LAMMPS's file agrees with LAMMPS's continuation."""
    ref, got = lammps(RESTART), pylmp(RESTART)
    assert ref.returncode == got.returncode == 0, got.stdout[-800:]
    assert (got.workdir / "zero.restart").read_bytes() == \
        (ref.workdir / "zero.restart").read_bytes()
    deck = CONTINUE.format(path=ref.workdir / "one.restart")
    ref2, got2 = lammps(deck), pylmp(deck)
    assert ref2.returncode == got2.returncode == 0, got2.stdout[-800:]
    assert "  triclinic box = (0 0 0) to (8 8 8) with tilt (1 0.5 -0.5)" in got2.stdout
    assert_dumps_agree(ref2.workdir / "r.dump", got2.workdir / "r.dump", [0, 7, 8, 9])


def test_removed_box_command_as_lammps(lammps, pylmp):
    deck = "units lj\nbox tilt large\nprint done\n"
    ref, got = lammps(deck), pylmp(deck)
    assert ref.returncode == got.returncode == 0
    message = "\nThe 'box' command has been removed and will be ignored\n\n"
    assert message in ref.stdout and message in got.stdout


@pytest.mark.parametrize("extra", [
    "region r block 0 2 0 2 2 4\nfix g all gravity 1.0 vector 0 0 -1\n"
    "fix p all pour 10 1 1234 region r diam one 1.0",
    "neighbor 0.3 nsq",
    "fix m all move linear 1 0 0",
    "replicate 2 1 1",
])
def test_unmodelled_in_triclinic_say_so(extra, tmp_path):
    message = pylmp_error(SCENE + extra + "\nrun 1\n", tmp_path)
    assert message is not None and "exists in LAMMPS but is not modelled by pylmp" in message


def test_displacement_and_momentum_as_lammps(lammps, pylmp):
    """Unwrapped coordinates in a sheared triclinic box: compute displace/atom and velocity's
    zero angular (Domain::unmap with the tilts)."""
    deck = SHEARED.format(deform="xy erate 3.0 remap v").replace(
        "compute td all temp/deform", "compute td all temp/deform\ncompute dsp all displace/atom"
    ).replace("id x y z vx vy vz ix iy iz", "id x y z vx vy vz ix iy iz c_dsp[1] c_dsp[2] c_dsp[4]")
    deck += "velocity all zero angular\nwrite_dump all custom v.dump id vx vy vz modify sort id " \
            "format float %.17g\n"
    ref, got = lammps(deck), pylmp(deck)
    assert ref.returncode == got.returncode == 0, got.stdout[-800:]
    assert_dumps_agree(ref.workdir / "a.dump", got.workdir / "a.dump", [0, 7, 8, 9])
    assert (got.workdir / "v.dump").read_text() == (ref.workdir / "v.dump").read_text()


def test_dump_cfg_and_atom_as_lammps(lammps, pylmp):
    """dump cfg's cell matrix with the tilts and its scaled (and unwrapped scaled) columns;
    dump atom's scaled coordinates and triclinic header."""
    deck = """units lj
atom_style sphere
boundary p p p
lattice sc 1.0
region box prism 0 5 0 4 0 3 1.5 -0.5 0.7
create_box 1 box
create_atoms 1 box
displace_atoms all move 0.2 0.3 0.4 units box
dump 1 all cfg 10 a.*.cfg mass type xs ys zs id
dump 2 all cfg 10 b.*.cfg mass type xsu ysu zsu
dump 3 all atom 10 c.dump
pair_style gran/hooke 2000.0 NULL 50.0 NULL 0.5 0
pair_coeff * *
comm_modify vel yes
run 0
"""
    ref, got = lammps(deck), pylmp(deck)
    assert ref.returncode == got.returncode == 0, got.stdout[-800:]
    for name in ("a.0.cfg", "b.0.cfg", "c.dump"):
        assert (got.workdir / name).read_text() == (ref.workdir / name).read_text(), name


def test_reduced_chunks_as_lammps(lammps, pylmp):
    """compute chunk/atom bins in reduced units of a tilted box, fix ave/chunk."""
    deck = SHEARED.replace("prism 0 8 0 8 0 8 0 0 0", "prism 0 8 0 8 0 8 2.0 1.0 0.5").format(
        deform="xy erate 0.5 remap v").replace("run 200", """compute c all chunk/atom bin/2d x lower 0.25 y lower 0.5 units reduced
fix a all ave/chunk 10 5 50 c density/number vx file ch.txt
dump 2 all custom 50 c.dump id c_c
dump_modify 2 sort id
run 100""")
    ref, got = lammps(deck), pylmp(deck)
    assert ref.returncode == got.returncode == 0, got.stdout[-800:]
    for name in ("ch.txt", "c.dump"):
        assert (got.workdir / name).read_text() == (ref.workdir / name).read_text(), name


def test_dump_image_as_lammps(lammps, pylmp):
    """dump image of a tilted box: framed by its bounding box, its edges and axes from the
    box corners; the frame pixel-identical."""
    deck = """units lj
atom_style sphere
boundary p p p
lattice sc 1.0
region box prism 0 5 0 4 0 3 1.5 -0.5 0.7
create_box 1 box
create_atoms 1 box
set type 1 diameter 0.5
dump 1 all image 10 a.*.ppm type diameter size 200 160 axes yes 0.8 0.03 view 60 30
pair_style gran/hooke 2000.0 NULL 50.0 NULL 0.5 0
pair_coeff * *
comm_modify vel yes
run 0
"""
    ref, got = lammps(deck), pylmp(deck)
    assert ref.returncode == got.returncode == 0, got.stdout[-800:]
    assert (got.workdir / "a.0.ppm").read_bytes() == (ref.workdir / "a.0.ppm").read_bytes()


def test_unwrapped_analysis_as_lammps(lammps, pylmp):
    """Unwrapped positions through flips (image flags remapped): compute msd, gyration and
    com, fix spring/self and fix addforce energies, in a sheared triclinic box."""
    deck = SHEARED.format(deform="xy erate 3.0 remap v").replace(
        "compute td all temp/deform\n", """compute td all temp/deform
compute m all msd
compute g all gyration
compute cm all com
fix s all spring/self 0.5
fix af all addforce 0.1 0.0 -0.1
fix_modify s energy yes
fix_modify af energy yes
""").replace("thermo_style custom step ke c_td c_td[4] xy xz yz cellgamma press",
             "thermo_style custom step ke pe c_m[4] c_g c_cm[1] c_cm[2] f_s f_af xy\n"
             "thermo_modify format float %.15g")
    ref, got = lammps(deck), pylmp(deck)
    assert ref.returncode == got.returncode == 0, got.stdout[-800:]
    assert got.thermo() == ref.thermo()
    assert (got.workdir / "a.dump").read_text() == (ref.workdir / "a.dump").read_text()
