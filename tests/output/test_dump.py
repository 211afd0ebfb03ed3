"""Dump files against LAMMPS, byte for byte: dump atom (scaled, unscaled, image flags, user
line format, sort, pad, delay and one file per step), dump custom with every attribute pylmp has,
per-atom computes, formats, colname, thresh, region, element, units/time headers, every, first,
undump between runs and write_dump. Snapshots come at multiples of N and at each run's setup."""

import pytest
from output_harness import SCENE, both

pytestmark = pytest.mark.lammps

ATTRIBUTES = ("id type proc procp1 mass radius diameter x y z xs ys zs xu yu zu xsu ysu zsu "
              "ix iy iz vx vy vz fx fy fz omegax omegay omegaz tqx tqy tqz")


def _same_files(tmp_path, deck, names):
    both(tmp_path, deck)
    for name in names:
        expected = (tmp_path / "lammps" / name).read_bytes()
        assert expected, f"LAMMPS wrote an empty {name}"
        assert (tmp_path / "pylmp" / name).read_bytes() == expected, name


def test_dump_atom_variants(tmp_path):
    deck = SCENE + """
dump a1 all atom 25 a1.txt
dump a2 all atom 25 a2.txt
dump_modify a2 scale no image yes sort id
dump a3 small atom 20 a3.*.txt
dump_modify a3 pad 4 sort -1 first yes
dump a4 big atom 30 a4.txt
dump_modify a4 format line "%d %d %10.4f %10.4f %10.4f" sort id
dump a5 all atom 10 a5.txt
dump_modify a5 delay 25 first yes every 7 sort id
run 60
"""
    names = ["a1.txt", "a2.txt", "a4.txt", "a5.txt"] + [f"a3.{s:04d}.txt" for s in (0, 20, 40, 60)]
    _same_files(tmp_path, deck, names)


def test_dump_custom_attributes_and_modify(tmp_path):
    deck = SCENE + f"""
region upper block INF INF INF INF 3 INF units box
compute ke all ke/atom
compute rot all erotate/sphere/atom
compute pa all property/atom radius vz
dump c1 all custom 20 c1.txt {ATTRIBUTES} c_ke c_rot c_pa[1] c_pa[2]
dump_modify c1 sort id format float %.17g
dump c2 all custom 15 c2.txt id type element x vx ix c_ke
dump_modify c2 element Fe Cu sort 4 format int %5d format 4 %8.3f colname 4 X colname vx VX \
thresh vx > 0 units yes time yes
dump c3 big custom 25 c3.txt id z fz
dump_modify c3 region upper sort -2 format line "%d %12.6e %g" every 10 first yes
run 50
undump c3
run 30
"""
    _same_files(tmp_path, deck, ["c1.txt", "c2.txt", "c3.txt"])


def test_dump_modify_file_and_header_keywords(tmp_path):
    """header no, colname on dump atom (forgotten by a later scale), pbc yes (coordinates
    remapped into the periodic box between neighbor builds), skip v_name, maxfiles, a per-rank
    file name, buffer, every v_name."""
    deck = SCENE.replace("velocity all create 1.5", "velocity all create 40.0") + """
variable odd equal step%2
dump h all custom 10 h.txt id x vx
dump_modify h header no sort id buffer no colname -1 VX colname x X
dump n all atom 10 n.txt
dump_modify n colname 1 ID colname -5 Y colname -1 IZ sort id
dump c all atom 10 c.txt
dump_modify c colname 1 ID scale no sort id
dump p all custom 1 p%.txt id x y xu ix iy
dump_modify p pbc yes sort id format float %.12g nfile 1
dump s all custom 1 s.txt id
dump_modify s skip v_odd sort id
dump m all custom 5 m.*.txt id
dump_modify m maxfiles 2 sort id
variable next equal 4*(1+floor(step/4))+3
dump v all custom 100 v.txt id vz
dump_modify v every v_next sort id
run 30
"""
    _same_files(tmp_path, deck, ["h.txt", "n.txt", "c.txt", "p0.txt", "s.txt", "m.25.txt",
                                 "m.30.txt", "v.txt"])
    assert sorted(f.name for f in (tmp_path / "pylmp").glob("m.*.txt")) == \
        sorted(f.name for f in (tmp_path / "lammps").glob("m.*.txt"))


def test_dump_between_runs_and_write_dump(tmp_path):
    """A dump is not written twice at the step one run ends and the next begins; a dump
    defined between runs writes at the next run's setup; write_dump writes now."""
    deck = SCENE + """
dump d1 all custom 10 d1.txt id x y z
dump_modify d1 sort id
run 20
dump d2 all atom 7 d2.txt
dump_modify d2 sort id append yes
run 20
write_dump small custom w.txt id type vx modify sort id format float %.10g
run 5 pre no post no
"""
    _same_files(tmp_path, deck, ["d1.txt", "d2.txt", "w.txt"])
