"""The comparison functions on synthetic outputs: right step, column and atom reported."""

import math

import numpy as np

from pylmp.compare.diff import compare_dump, compare_lines, compare_thermo, read_dump

TABLE = """\
   Step        Atoms        KinEng          c_1           Volume    
         0           0  -0              0              6600         
      1000         402   {ke1}       0              6600         
      2000         402   1389.6785      {c1}      6600         
Loop time of 4.67841 on 1 procs for 25000 steps with 3000 atoms
"""


def test_identical_tables_agree():
    t = TABLE.format(ke1="753.1301", c1="0")
    d = compare_thermo(t, t)
    assert d.rows_compared == 3 and d.first_step is None
    assert max(d.worst.values()) == 0.0


def test_first_differing_step_and_worst_column():
    ref = TABLE.format(ke1="753.1301", c1="16.0")
    cand = TABLE.format(ke1="753.1302", c1="16.5")
    d = compare_thermo(ref, cand)
    assert d.first_step == 1000 and d.first_columns == ["KinEng"]
    assert math.isclose(d.worst["c_1"], 0.5 / 16.5)
    assert d.worst_step["c_1"] == 2000
    assert d.worst["Volume"] == 0.0


def test_missing_rows_counted():
    ref = TABLE.format(ke1="1", c1="2")
    cand = "\n".join(ref.splitlines()[:3])
    assert compare_thermo(ref, cand).rows_missing == 1


def _dump(path, step, rows):
    lines = ["ITEM: TIMESTEP", str(step), "ITEM: NUMBER OF ATOMS", str(len(rows)),
             "ITEM: BOX BOUNDS pp pp pp", "0 1", "0 1", "0 1", "ITEM: ATOMS id x fx"]
    lines += [" ".join(map(str, r)) for r in rows]
    with open(path, "a") as fh:
        fh.write("\n".join(lines) + "\n")


def test_dump_worst_error_names_column_and_atom(tmp_path):
    ref, cand = tmp_path / "ref", tmp_path / "cand"
    rows = [[3, 0.5, 2.0], [1, 0.25, -4.0], [2, 0.75, 1.0]]
    _dump(ref, 0, rows)
    _dump(cand, 0, [rows[1], rows[2], rows[0]])         # order differs: matched by id
    _dump(ref, 10, rows)
    _dump(cand, 10, [[3, 0.5, 2.0], [1, 0.25, -4.0], [2, 0.75, 1.0 + 4e-6]])
    frames = compare_dump(ref, cand)
    assert frames[0].worst_scaled_error == 0.0
    assert frames[1].column == "fx" and frames[1].atom_id == 2
    assert np.isclose(frames[1].worst_scaled_error, 4e-6 / 4.0)
    assert len(read_dump(ref)) == 2


def test_dump_with_different_atoms_is_infinite(tmp_path):
    ref, cand = tmp_path / "ref", tmp_path / "cand"
    _dump(ref, 0, [[1, 0.1, 0.0], [2, 0.2, 0.0]])
    _dump(cand, 0, [[1, 0.1, 0.0]])
    assert compare_dump(ref, cand)[0].worst_scaled_error == math.inf


def test_printed_lines_ignore_timings():
    ref = "hello 1\nLoop time of 1.2 on 1 procs\nTotal wall time: 0:00:03\nbye"
    cand = "hello 1\nLoop time of 9.9 on 1 procs\nTotal wall time: 0:01:03\nbye!"
    assert compare_lines(ref, cand) == [(1, "bye", "bye!")]


def test_nan_in_one_engine_only_is_infinite_error(tmp_path):
    ref, cand = tmp_path / "ref", tmp_path / "cand"
    _dump(ref, 0, [[1, "nan", 1.0], [2, 0.5, 2.0]])
    _dump(cand, 0, [[1, "nan", 1.0], [2, 0.5, "nan"]])
    frame = compare_dump(ref, cand)[0]
    assert frame.worst_scaled_error == math.inf
    assert (frame.column, frame.atom_id) == ("fx", 2)
    _dump(tmp_path / "same", 0, [[1, "nan", 1.0], [2, 0.5, 2.0]])
    assert compare_dump(ref, tmp_path / "same")[0].worst_scaled_error == 0.0


def test_an_extra_printed_line_counts_once():
    ref = "a\nb\nc\nd"
    cand = "a\nnote only pylmp prints\nb\nc\nd"
    assert compare_lines(ref, cand) == [(1, "<missing>", "note only pylmp prints")]


def test_warning_locations_are_not_differences():
    ref = "WARNING: Fewer insertions than requested (src/src/GRANULAR/fix_pour.cpp:691)"
    cand = "WARNING: Fewer insertions than requested (in.pour.2d:44)"
    assert compare_lines(ref, cand) == []
    assert compare_lines(ref, "WARNING: Other (in.pour.2d:44)") != []
