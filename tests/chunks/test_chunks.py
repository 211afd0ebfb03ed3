"""compute chunk/atom and fix ave/chunk against LAMMPS: per-atom chunk IDs of every binning
style and keyword (dump custom c_ID byte-identical); fix ave/chunk files (every value kind,
norm all/sample/none, ave one/running/window, overwrite, format, titles, compress, adof/cdof)
byte-identical in a granular scene under gravity over 300 steps; LAMMPS's ERROR texts."""

from pathlib import Path

import pytest
from error_decks import lammps_errors, pylmp_error

pytestmark = pytest.mark.lammps

CHUNK_IDS = """atom_style sphere
atom_modify map array
boundary p p p
lattice sc 0.8
region box block 0 6 0 5 0 4 units box
create_box 3 box
create_atoms 1 random 60 123 NULL
create_atoms 2 random 60 321 NULL
create_atoms 3 random 30 99 NULL
set type 1 diameter 0.5
velocity all create 1.0 4928 loop geom
region half block 0 3 INF INF INF INF units box
compute b1 all chunk/atom bin/1d x lower 0.7
compute b1b all chunk/atom bin/1d y 0.3 0.45 units box bound y 0.5 4.2 discard mixed
compute b2 all chunk/atom bin/2d x center 0.9 z upper 0.8 units box discard yes
compute b3 all chunk/atom bin/3d x lower 1 y lower 1.3 z 0.2 1.1 units reduced discard no
compute b3r all chunk/atom bin/3d x lower 0.25 y lower 0.3 z lower 0.34 units reduced
compute bs all chunk/atom bin/sphere 3 2.5 2 0.5 2.2 4 units box discard yes
compute bs2 all chunk/atom bin/sphere 3 2.5 2 0.5 1.9 4 units box pbc yes
compute bc all chunk/atom bin/cylinder z lower 0.7 3 2.5 0.2 2.1 5 units box
compute bc2 all chunk/atom bin/cylinder y lower 1.0 3 2 0.2 1.9 3 units box discard yes
compute ty all chunk/atom type region half
compute tc all chunk/atom type compress yes region half
variable v atom "floor(x)*3+1"
compute vv all chunk/atom v_v compress yes
compute vl all chunk/atom v_v limit 7 max discard no
compute vl2 all chunk/atom v_v limit 9 exact
variable n1 equal c_b1
variable n2 equal c_bc
variable n3 equal c_vv
thermo_style custom step v_n1 v_n2 v_n3 c_b3r
dump 1 all custom 10 d.txt id c_b1 c_b1b c_b2 c_b3 c_b3r c_bs c_bs2 c_bc c_bc2 c_ty c_tc c_vv &
  c_vl c_vl2
timestep 0.01
fix 1 all nve/sphere
run 30
"""

AVERAGES = """atom_style sphere
boundary p p p
region box block 0 6 0 5 0 4 units box
create_box 3 box
create_atoms 1 random 60 123 NULL
set type 1 diameter 0.5
velocity all create 1.0 4928 loop geom
compute b1 all chunk/atom bin/1d x lower 0.7 units box
compute b2 all chunk/atom bin/2d x lower 2 y lower 2 units box compress yes
fix a all ave/chunk 2 3 10 b1 vx density/mass temp file a.txt
fix b all ave/chunk 2 3 10 b2 vx mass file b.txt title1 "hello" format %12.5f
fix 1 all nve/sphere
timestep 0.01
run 20
"""

GRANULAR = """units lj
atom_style sphere
boundary p p f
comm_modify vel yes
region box block 0 8 0 8 0 12 units box
create_box 2 box
create_atoms 1 random 150 5151 NULL units box overlap 1.0 maxtry 200
create_atoms 2 random 80 777 NULL units box overlap 1.0 maxtry 200
set type 2 diameter 0.8
velocity all create 2.0 4321 loop geom
pair_style gran/hooke/history 2000 NULL 50 NULL 0.5 0
pair_coeff * *
neighbor 0.3 bin
fix 1 all nve/sphere
fix g all gravity 1.0 vector 0 0 -1
fix w all wall/gran hooke/history 2000 NULL 50 NULL 0.5 0 zplane 0 12
timestep 0.001
compute ke all ke/atom
variable speed atom "sqrt(vx*vx+vy*vy+vz*vz)"
variable hot atom "v_speed>1.5"
group hot variable hot
compute lay all chunk/atom bin/1d z lower 1.5 units box
compute cyl all chunk/atom bin/cylinder z lower 2.0 4 4 0.5 3.5 3 units box
compute sph all chunk/atom bin/sphere 4 4 3 0 4 4 units box discard yes
compute typ all chunk/atom type
compute vb all chunk/atom v_hot compress yes discard no
compute b2 all chunk/atom bin/2d x lower 2 z lower 3 units box compress yes
fix a1 all ave/chunk 10 5 100 lay vx vz density/number density/mass temp c_ke v_speed file lay.txt
fix a2 all ave/chunk 25 2 50 cyl mass fz temp norm sample ave running file cyl.txt format %14.7g
fix a3 all ave/chunk 25 1 50 sph density/number vy norm none ave window 3 file sph.txt title1 &
  "sphere bins" title3 "# cols"
fix a4 hot ave/chunk 10 10 100 typ vx vy temp adof 2 cdof 1 file typ.txt overwrite ave running
compute typ2 all chunk/atom type
fix a6 hot ave/chunk 10 5 50 typ2 temp norm sample cdof 2 file typ2.txt
fix a5 all ave/chunk 5 4 25 b2 density/mass c_ke file b2.txt
dump 1 all custom 100 d.txt id c_lay c_cyl c_sph c_typ c_vb c_b2 v_speed v_hot
dump_modify 1 format float %.17g
thermo 100
run 300
"""


# grains poured while chunk/atom (ids nfreq, compress yes), fix ave/atom and fix ave/chunk
# run: atoms added mid-run join their bins and start their averages at 0
POURING = """units lj
atom_style sphere
boundary p p f
comm_modify vel yes
region box block 0 10 0 10 0 20 units box
create_box 2 box
pair_style gran/hooke/history 2000 NULL 50 NULL 0.5 0
pair_coeff * *
neighbor 0.3 bin
timestep 0.001
fix 1 all nve/sphere
fix g all gravity 1.0 vector 0 0 -1
fix w all wall/gran hooke/history 2000 NULL 50 NULL 0.5 0 zplane 0 20
region ins block 1 9 1 9 12 19 units box
fix p all pour 200 1 4767 region ins diam one 1.0 vel 0 0 0 0 -1
compute lay all chunk/atom bin/1d z lower 2 units box ids nfreq
compute cmp all chunk/atom bin/2d x lower 2.5 z lower 2.5 units box compress yes
variable zz atom z
fix av all ave/atom 10 10 100 vz v_zz
fix a1 all ave/chunk 10 10 100 lay vz density/mass file pr1.txt
fix a4 all ave/chunk 100 1 100 cmp f_av[2] file pr4.txt
fix a3 all ave/chunk 50 2 100 cmp vx vz temp file pr3.txt norm sample ave running
dump 1 all custom 100 d.txt id c_lay c_cmp f_av[1] f_av[2]
dump_modify 1 format float %.17g
thermo 100
run 500
"""

# chunk IDs frozen once and per Nfreq epoch. (LAMMPS 22 Jul 2025 corrupts its heap when an
# ids-once compute meets fix pour's insertions, so this scene creates its grains up front.)
FROZEN_IDS = """units lj
atom_style sphere
boundary p p f
comm_modify vel yes
region box block 0 8 0 8 0 12 units box
create_box 2 box
create_atoms 1 random 150 5151 NULL units box overlap 1.0 maxtry 200
create_atoms 2 random 80 777 NULL units box overlap 1.0 maxtry 200
set type 2 diameter 0.8
velocity all create 2.0 4321 loop geom
pair_style gran/hooke/history 2000 NULL 50 NULL 0.5 0
pair_coeff * *
neighbor 0.3 bin
fix 1 all nve/sphere
fix g all gravity 1.0 vector 0 0 -1
fix w all wall/gran hooke/history 2000 NULL 50 NULL 0.5 0 zplane 0 12
timestep 0.001
compute ke all ke/atom
compute once all chunk/atom bin/1d z lower 2 units box ids once nchunk once
compute nf all chunk/atom bin/2d x lower 2 z lower 2 units box ids nfreq
fix a2 all ave/chunk 50 2 100 once vz density/number file pr2.txt ave window 2
fix a5 all ave/chunk 25 4 100 nf vz vx file pr5.txt
dump 1 all custom 50 d.txt id c_once c_nf
thermo 100
run 300
"""


# fix ave/chunk's global array in thermo (f_ID[i][j], rows past Nchunk give 0) and in a
# formula with compute reduce/chunk's array (c_ID[i][j])
ARRAYS = """units lj
atom_style sphere
boundary p p f
comm_modify vel yes
region box block 0 8 0 8 0 12 units box
create_box 2 box
create_atoms 1 random 150 5151 NULL units box overlap 1.0 maxtry 200
velocity all create 2.0 4321 loop geom
pair_style gran/hooke/history 2000 NULL 50 NULL 0.5 0
pair_coeff * *
fix 1 all nve/sphere
fix g all gravity 1.0 vector 0 0 -1
fix w all wall/gran hooke/history 2000 NULL 50 NULL 0.5 0 zplane 0 12
timestep 0.001
compute lay all chunk/atom bin/1d z lower 2 units box
compute c2 all chunk/atom bin/2d x lower 4 z lower 3 units box compress yes
fix ac all ave/chunk 10 5 50 lay vz density/number
fix a2 all ave/chunk 10 5 50 c2 vx
compute ke all ke/atom
variable vz atom vz
compute ra all reduce/chunk lay sum c_ke v_vz
variable q equal f_ac[2][3]+f_a2[3][1]+c_ra[2][2]*1000+c_ra[3][1]
thermo_style custom step f_ac[1][1] f_ac[2][2] f_ac[3][3] f_ac[4][4] f_a2[2][1] f_a2[2][2] &
  f_a2[3][3] f_a2[5][4] f_ac[10][2] v_q
thermo_modify format float %.15g
thermo 50
run 200
"""


# reduced units: LAMMPS bins atoms by converting them to box fractions and back, which can
# move an atom by a rounding; pylmp's atoms take the same round trips (dump and fix paths)
REDUCED = """units lj
atom_style sphere
boundary p p f
comm_modify vel yes
region box block 0 8 0 8 0 12 units box
create_box 2 box
create_atoms 1 random 150 5151 NULL units box overlap 1.0 maxtry 200
create_atoms 2 random 80 777 NULL units box overlap 1.0 maxtry 200
set type 2 diameter 0.8
velocity all create 2.0 4321 loop geom
pair_style gran/hooke/history 2000 NULL 50 NULL 0.5 0
pair_coeff * *
neighbor 0.3 bin
fix 1 all nve/sphere
fix g all gravity 1.0 vector 0 0 -1
fix w all wall/gran hooke/history 2000 NULL 50 NULL 0.5 0 zplane 0 12
timestep 0.001
compute ke all ke/atom
compute r3 all chunk/atom bin/3d x lower 0.13 y lower 0.21 z lower 0.1 units reduced
compute r1 all chunk/atom bin/1d z lower 0.07 units reduced
fix ac all ave/chunk 1 1 1 r1 vz density/number file red.txt
dump 1 all custom 1 d.txt id x y z c_r3
dump_modify 1 format float %.17g
run 40
"""


def _same_files(lammps, pylmp, deck, names):
    ref, cand = lammps(deck), pylmp(deck)
    assert ref.returncode == 0 and cand.returncode == 0, (ref.stdout[-500:], cand.stdout[-500:])
    for name in names:
        a = (Path(ref.workdir) / name).read_bytes()
        b = (Path(cand.workdir) / name).read_bytes()
        assert a == b, name
    return ref, cand


def test_chunk_ids_identical(lammps, pylmp):
    ref, cand = _same_files(lammps, pylmp, CHUNK_IDS, ["d.txt"])
    assert ref.thermo() == cand.thermo()


def test_ave_chunk_files_identical(lammps, pylmp):
    _same_files(lammps, pylmp, AVERAGES, ["a.txt", "b.txt"])


def test_granular_scene_files_identical(lammps, pylmp):
    _same_files(lammps, pylmp, GRANULAR,
                ["d.txt", "lay.txt", "cyl.txt", "sph.txt", "typ.txt", "typ2.txt", "b2.txt"])


def _grammar_reads_array_elements() -> bool:
    """The formula grammar pylmp loads knows name[i][j] (an editable install of an older
    checkout serves its own grammar/ to every worktree)."""
    from pylmp.script.grammars import grammar_text

    return r"(\[[^\]]*\])?" in grammar_text("expression.lark")


def test_global_arrays_in_thermo_and_formulas(lammps, pylmp):
    if not _grammar_reads_array_elements():
        pytest.skip("the installed pylmp.grammar predates name[i][j] in formulas")
    ref, cand = _same_files(lammps, pylmp, ARRAYS, [])
    assert ref.thermo() == cand.thermo()


def test_global_arrays_in_thermo(lammps, pylmp):
    deck = ARRAYS[:ARRAYS.index("compute ke all ke/atom")]
    deck += "\nthermo_style custom step f_ac[1][1] f_ac[2][2] f_ac[3][3] f_a2[2][1] " \
            "f_a2[5][4] f_ac[10][2]\nthermo_modify format float %.15g\nrun 100\n"
    ref, cand = _same_files(lammps, pylmp, deck, [])
    assert ref.thermo() == cand.thermo()


def test_reduced_units_round_trips(lammps, pylmp):
    _same_files(lammps, pylmp, REDUCED, ["d.txt", "red.txt"])


def test_pouring_scene_files_identical(lammps, pylmp):
    _same_files(lammps, pylmp, POURING, ["d.txt", "pr1.txt", "pr3.txt", "pr4.txt"])


def test_frozen_chunk_ids(lammps, pylmp):
    _same_files(lammps, pylmp, FROZEN_IDS, ["d.txt", "pr2.txt", "pr5.txt"])


BASE = """atom_style sphere
region box block 0 4 0 4 0 4
create_box 2 box
create_atoms 1 random 10 123 NULL
compute b all chunk/atom bin/1d x lower 0.5 units box
"""
ERRORS = [
    "compute c all chunk/atom bin/1d x lower",
    "compute c all chunk/atom bin/1d w lower 0.5",
    "compute c all chunk/atom bin/1d x lower -0.5",
    "compute c all chunk/atom bin/2d x lower 0.5 x lower 0.5",
    "compute c all chunk/atom molecule",
    "compute c all chunk/atom type discard mixed",
    "compute c all chunk/atom type region nope",
    "compute c all chunk/atom v_nope",
    "compute c all chunk/atom bin/sphere 2 2 2 1 0.5 3",
    "compute c all chunk/atom type nchunk sometimes",
    "compute c all chunk/atom type ids once compress yes\nrun 0",
    "fix a all ave/chunk 2 3 10 nope vx",
    "fix a all ave/chunk 3 3 10 b vx",
    "fix a all ave/chunk 2 3 10 b c_nope",
    "fix a all ave/chunk 2 3 10 b vx norm some",
    "fix a all ave/chunk 2 3 10 b temp bias nope",
    "compute t all temp\nfix a all ave/chunk 2 3 10 b temp bias t",
    "compute c all chunk/atom bin/1d x lower 0.5 units box limit 3 max",
    "compute c all chunk/atom type limit 3 sometimes",
    "compute c all chunk/atom bin/3d x lower 0.5 y lower 0.5 x lower 0.5",
    "compute c all chunk/atom bin/cylinder z lower 0.5 2 2 1 0.5 3",
    "compute c all chunk/atom type compress maybe",
    "compute c all chunk/atom type units parsecs",
    "compute c all chunk/atom bin/1d x lower 0.5 bound w 0 1",
    "compute c all chunk/atom type ids sometimes",
    "compute c all chunk/atom type discard maybe",
    "compute c all chunk/atom type pbc maybe",
    "compute c all chunk/atom type bogus 1",
    "compute c all chunk/atom type region",
    "compute c all chunk/atom type limit",
    "compute c all chunk/atom type limit -1",
    "compute c all chunk/atom bin/sphere 2 2 2 1 3",
    "compute c all chunk/atom bin/cylinder z lower 0.5 2 2 1",
    "compute c all chunk/atom bogus",
    "compute c all chunk/atom",
    "compute c all chunk/atom c_nope",
    "compute c all chunk/atom f_nope",
    "compute c all chunk/atom c_b[2]",
    "compute c all chunk/atom c_b[1][2]",
    "compute c all chunk/atom bin/1d x lower 0.5 units box nchunk",
    "fix a all ave/chunk 0 3 10 b vx",
    "fix a all ave/chunk 2 3 10 b vx ave sometimes",
    "fix a all ave/chunk 2 3 10 b vx ave window 0",
    "fix a all ave/chunk 2 3 10 b vx overwrite",
    "fix a all ave/chunk 2 3 10 b vx bogus 2",
    "fix a all ave/chunk 2 3 10 b bogus",
    "fix a all ave/chunk 2 3 10 b v_nope",
    "fix a all ave/chunk 2 3 10 b f_nope",
    "fix a all ave/chunk 2 3 10 b c_b[1]",
    "variable e equal 1\nfix a all ave/chunk 2 3 10 b v_e",
    "fix a all ave/chunk 2 3 10 b vx file",
    "fix a all ave/chunk 2 3 10 b vx adof",
    "fix a all ave/chunk 2 3 10 b vx ave window",
    "fix a all ave/chunk 2 3 10 b vx\nvariable q equal f_a[1]\nrun 0\nprint $q",
    "fix a all ave/chunk 2 3 10 b vx\nthermo_style custom step f_a[1][4]\nrun 0",
]
ARRAY_ERRORS = [
    "fix a all ave/chunk 2 3 10 b vx\nvariable q equal f_a[1][5]\nrun 0\nprint $q",
    "compute k all ke/atom\ncompute r all reduce/chunk b sum c_k c_k\n"
    "variable q equal c_r[1][3]\nrun 0\nprint $q",
    "compute k all ke/atom\ncompute r all reduce/chunk b sum c_k\n"
    "variable q equal c_r[1][1]\nrun 0\nprint $q",
]


def test_error_texts(tmp_path):
    decks = [BASE + body for body in ERRORS]
    expected = lammps_errors(decks, tmp_path / "lammps")
    got = [pylmp_error(deck, tmp_path / "pylmp" / str(k)) for k, deck in enumerate(decks)]
    mismatched = [(body, e, g) for body, e, g in zip(ERRORS, expected, got) if e != g]
    assert not mismatched, mismatched


def test_array_element_error_texts(tmp_path):
    if not _grammar_reads_array_elements():
        pytest.skip("the installed pylmp.grammar predates name[i][j] in formulas")
    decks = [BASE + body for body in ARRAY_ERRORS]
    expected = lammps_errors(decks, tmp_path / "lammps")
    got = [pylmp_error(deck, tmp_path / "pylmp" / str(k)) for k, deck in enumerate(decks)]
    mismatched = [(body, e, g) for body, e, g in zip(ARRAY_ERRORS, expected, got) if e != g]
    assert not mismatched, mismatched
