"""compute contact/atom, coord/atom, displace/atom, property/local (with pair/local), dump
local, dump cfg and write_dump of every dump style, against LAMMPS 22 Jul 2025 on a falling,
drifting pile of two grain sizes (216 grains, 400 steps, 44 neighbor rebuilds, grains crossing
the periodic sides): every dump file byte-identical (per-atom values at %.17g; sorting by a
column with ties in LAMMPS's merge-sort order), the thermo
rows (compute reduce over contact/atom and displace/atom, and with inputs local over
property/local and pair/local rows), the neighbor list info block and the neighbor totals
identical. Variants: newton off and on, nsq lists, a pair style without history (whose list
the computes share), a 2d Hertzian pile (60 grains), and 400 grains of two fix pour
insertions landing (4000 steps), then two grains made by create_atoms falling (1000 steps):
displace/atom measures grains created after it from where they were made."""

import numpy as np
import pytest
from setup_harness import lammps_runs, pylmp_run

pytestmark = pytest.mark.lammps

SCENE = """units lj
atom_style sphere
boundary p p fm
newton {newton}
comm_modify vel yes
region box block 0 6 0 6 0 10
create_box 2 box
lattice sc 1.0
region fill block 0 6 0 6 0.5 6.5
create_atoms 1 region fill
set type 1 type/fraction 2 0.4 12345
set type 1 diameter 0.95
set type 2 diameter 0.8
set group all density 1.0
velocity all create 1.0 4928 loop geom
velocity all set 2.0 NULL NULL sum yes
pair_style {pair} 2000.0 NULL 50.0 NULL 0.5 0
pair_coeff * *
neighbor 0.2 {neighbor}
fix 1 all nve/sphere
fix 2 all gravity 50.0 vector 0 0 -1
fix zl all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 0 zplane 0.0 NULL
timestep 0.001
group small type 2
group big type 1
compute ct all contact/atom
compute cs big contact/atom small
compute cn all coord/atom cutoff 0.95
compute cm small coord/atom cutoff 0.9 group big 1 2 1*2
compute cd all displace/atom
compute cdb big displace/atom
compute pl all property/local patom1 patom2 ptype1 ptype2
compute plr big property/local patom2 patom1 cutoff radius
compute nl all property/local natom1 natom2 ntype1 ntype2
compute pr all pair/local dist force p4
compute sc all reduce sum c_ct
compute mx all reduce max c_cd[4]
compute fa all reduce ave c_pr[2] inputs local
compute pm all reduce max c_pl[1] c_pr[3] inputs local
thermo_style custom step atoms ke c_sc c_mx c_fa c_pm[*]
thermo_modify format float %.15g
thermo 100
dump a all custom 100 atoms.dump id type c_ct c_cs c_cn c_cm[*] c_cd[*] c_cdb[4]
dump_modify a sort id format float %.17g
dump l all local 100 pairs.dump index c_pl[*] c_pr[*]
dump_modify l format float %.17g
dump r all local 100 radius.dump c_plr[*]
dump_modify r label CONTACTS colname 1 j colname 2 i sort -2 append yes header no
dump n all local 100 neigh.dump c_nl[*]
dump_modify n sort 3
dump b all custom 100 ties.dump id type c_ct c_cn
dump_modify b sort -3
dump c all cfg 200 snap.*.cfg mass type xs ys zs c_ct c_cd[4] id
dump_modify c element A B
dump u all cfg 200 wrap.*.cfg mass type xsu ysu zsu c_cm[*]
run 400
write_dump all atom final.atom
write_dump all custom final.custom id type c_ct c_cn modify sort id
write_dump all local final.local c_pl[1] c_pl[2] c_pr[1] modify label PAIRS format float %.17g
write_dump all cfg final.cfg mass type xs ys zs id modify element A B
write_dump all xyz final.xyz modify element A B
"""

SCENE_2D = """units lj
atom_style sphere
dimension 2
boundary p fm p
newton off
comm_modify vel yes
region box block 0 10 0 12 -0.5 0.5
create_box 2 box
lattice sq 1.0
region fill block 0 10 0.5 6.5 -0.5 0.5
create_atoms 1 region fill
set type 1 type/fraction 2 0.4 12345
set type 1 diameter 0.95
set type 2 diameter 0.8
set group all density 1.0
velocity all create 1.0 4928 loop geom
velocity all set 2.0 NULL NULL sum yes
pair_style gran/hertz/history 2000.0 NULL 50.0 NULL 0.5 1
pair_coeff * *
neighbor 0.2 bin
fix 1 all nve/sphere
fix 2 all gravity 50.0 vector 0 -1 0
fix yl all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 0 yplane 0.0 NULL
fix 3 all enforce2d
timestep 0.001
compute ct all contact/atom
compute cn all coord/atom cutoff 0.95 * 2
compute cd all displace/atom
compute pl all property/local patom1 patom2 ptype1 ptype2 cutoff radius
compute pr all pair/local dist force p4
compute sc all reduce sum c_ct
thermo_style custom step atoms ke c_sc
thermo 100
dump a all custom 100 atoms.dump id type c_ct c_cn[*] c_cd[*]
dump_modify a sort id format float %.17g
dump l all local 100 pairs.dump index c_pl[*] c_pr[*]
dump c all cfg 200 snap.*.cfg mass type xsu ysu zsu c_ct id
run 400
"""

POUR = """atom_style	sphere
boundary	p p fm
newton		off
comm_modify	vel yes
region		reg block -5 5 -5 5 -0.5 16 units box
create_box	1 reg
neighbor	0.2 bin
neigh_modify	delay 0
pair_style      gran/hooke/history 2000.0 NULL 50.0 NULL 0.5 0
pair_coeff	* *
timestep	0.001
fix		1 all nve/sphere
fix		2 all gravity 1.0 spherical 0.0 -180.0
fix		zlower all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 0 zplane 0.0 2000.0
region		slab block -4.0 4.0 -4.0 4.0 1.0 7.0 units box
fix		ins all pour 400 1 300719 vol 0.3 50 diam range 0.5 1.0 region slab
compute ct all contact/atom
compute cd all displace/atom
compute cn all coord/atom cutoff 0.9
compute pl all property/local patom1 patom2 cutoff radius
compute pr all pair/local force p4 cutoff radius
compute nc all reduce ave c_ct
thermo_style	custom step atoms ke c_nc
thermo		500
thermo_modify	lost ignore norm no
dump a all custom 1000 atoms.dump id type radius c_ct c_cn c_cd[*]
dump_modify a format float %.17g
dump_modify a sort id
dump l all local 1000 contacts.dump c_pl[*] c_pr[*]
dump_modify l format float %.17g
dump c all cfg 4000 pour.*.cfg mass type xs ys zs c_ct
run 4000
create_atoms 1 single 0.5 0.5 10.0
create_atoms 1 single 1.5 1.5 11.0
set atom 401*402 diameter 0.8
write_dump all custom w.dump id c_cd[*] modify sort id format float %.17g
run 1000
"""

VARIANTS = {
    "newton_off": {"newton": "off", "neighbor": "bin", "pair": "gran/hooke/history"},
    "newton_on": {"newton": "on", "neighbor": "bin", "pair": "gran/hooke/history"},
    "nsq": {"newton": "off", "neighbor": "nsq", "pair": "gran/hooke/history"},
    "no_history": {"newton": "on", "neighbor": "bin", "pair": "gran/hooke"},
}
DECKS = {name: SCENE.format(**v) for name, v in VARIANTS.items()}
DECKS["hertz_2d"] = SCENE_2D
DECKS["pour"] = POUR
FILES = {"hertz_2d": 5, "pour": 5}
HARNESS_FILES = {"screen.txt", "error.txt", "done"}


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    return lammps_runs(DECKS, tmp_path_factory.mktemp("analysis"))


def _block(lines, start, stop):
    """The lines from the one starting with ``start`` up to the one starting with ``stop``."""
    i = next(k for k, line in enumerate(lines) if line.startswith(start))
    j = next(k for k in range(i, len(lines)) if lines[k].startswith(stop))
    return lines[i:j]


def _info_block(lines):
    """LAMMPS's "Neighbor list info ..." block (its lines after the first are indented)."""
    i = lines.index("Neighbor list info ...")
    j = i + 1
    while j < len(lines) and lines[j].startswith("  "):
        j += 1
    return lines[i:j]


def _neighbor_totals(lines):
    return [line for line in lines if line.startswith(
        ("Neighs:", "FullNghs:", "Total # of neighbors", "Ave neighs", "Neighbor list builds",
         "Dangerous builds"))]


@pytest.mark.parametrize("variant", DECKS)
def test_dumps_and_thermo_match_lammps(variant, reference, tmp_path):
    ref = reference[variant]
    assert ref.error is None, ref.error
    got = pylmp_run(DECKS[variant], tmp_path)
    assert got.error is None, got.error
    files = sorted(p.name for p in ref.workdir.iterdir() if p.name not in HARNESS_FILES)
    assert len(files) == FILES.get(variant, 16)
    for name in files:
        theirs = (ref.workdir / name).read_bytes()
        ours = (tmp_path / name).read_bytes()
        assert ours == theirs, f"{name} differs"
    assert _block(got.lines, "   Step", "Loop time") == _block(ref.lines, "   Step", "Loop time")
    assert _info_block(got.lines) == _info_block(ref.lines)
    assert _neighbor_totals(got.lines) == _neighbor_totals(ref.lines)
    assert any(line.startswith("FullNghs:") for line in got.lines)

    # the scene exercises what it claims: contacts, rebuilds, periodic crossings
    system = got.lmp.system
    contacts = system.computes["ct"].compute_peratom()
    assert got.lmp.neighbor.ncalls > 20
    if variant == "pour":   # grains still raining in: a few contacts, on the floor
        assert system.atoms.n == 402 and contacts.sum() > 50
        return
    assert contacts.mean() > 3 and contacts.max() >= 5
    assert np.count_nonzero(system.atoms.image[:, 0]) >= 2


RESTART = """atom_style sphere
boundary p p fm
comm_modify vel yes
region box block 0 5 0 5 0 8
create_box 2 box
lattice sc 1.0
region fill block 0 5 0 5 1 4
create_atoms 1 region fill
set type 1 type/fraction 2 0.3 12345
set type 1 diameter 0.95
set type 2 diameter 0.9
set group all density 1.0
velocity all create 1.0 4928 loop geom
pair_style gran/hooke 2000.0 NULL 50.0 NULL 0.5 0
pair_coeff * *
fix 1 all nve/sphere
fix 2 all gravity 1.0 vector 0 0 -1
compute cd all displace/atom
fix zl all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 0 zplane 0.0 NULL
timestep 0.001
run 100
write_restart a.restart
clear
read_restart a.restart
comm_modify vel yes
fix 1 all nve/sphere
fix 2 all gravity 1.0 vector 0 0 -1
fix zl all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 0 zplane 0.0 NULL
compute cd all displace/atom
timestep 0.001
dump a all custom 50 a.dump id c_cd[*]
dump_modify a sort id format float %.17g
run 100
undump a
uncompute cd
write_restart b.restart
"""


def test_displace_atom_origins_in_restart_files(tmp_path):
    """compute displace/atom's fix STORE/ATOM sits in the fix order where LAMMPS puts it, so
    restart files are byte-identical with it (and without it after uncompute), and the compute
    defined again after read_restart measures from the stored origins."""
    ref = lammps_runs({"restart": RESTART}, tmp_path / "ref")["restart"]
    got = pylmp_run(RESTART, tmp_path / "pylmp")
    assert ref.error is None and got.error is None, (ref.error, got.error)
    for name in ("a.restart", "b.restart", "a.dump"):
        assert (tmp_path / "pylmp" / name).read_bytes() == (ref.workdir / name).read_bytes(), name
    reset = "  fix style: STORE/ATOM, fix ID: cd_COMPUTE_STORE"
    assert reset in got.lines and reset in ref.lines
    assert got.lmp.system.find_fix("cd_COMPUTE_STORE") is None
