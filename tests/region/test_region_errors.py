"""Bad arguments to the region command, run in LAMMPS and pylmp: both fail with the same
ERROR message (location aside), or both accept. The cases came from probing the 22 Jul 2025
``lmp``."""

import pytest
from setup_harness import assert_same_output, lammps_runs, pylmp_run

pytestmark = pytest.mark.lammps

BOX = ("units lj\natom_style sphere\nregion box block 0 10 0 10 0 10\ncreate_box 1 box\n"
       "variable a equal 2\nvariable neg equal -1\nvariable zero equal 0\n"
       "variable big equal 6\nvariable s string 3\n")
SPHERE = "region a sphere 5 5 5 1\n"
POUR = "fix g all gravity 1.0 vector 0 0 -1\nfix p all pour 10 1 4767548 region r\n"

CASES = {
    # keywords (Region::options)
    "missing_args": "region r block 0 5 0 5 0",
    "units_missing": "region r block 0 5 0 5 0 5 units",
    "units_bad": "region r block 0 5 0 5 0 5 units foo",
    "side_missing": "region r block 0 5 0 5 0 5 side",
    "side_bad": "region r block 0 5 0 5 0 5 side up",
    "unknown_keyword": "region r block 0 5 0 5 0 5 foo",
    "move_missing": "region r block 0 5 0 5 0 5 move v_a v_a",
    "move_x_not_var": "region r block 0 5 0 5 0 5 move 1 2 3",
    "move_y_not_var": "region r block 0 5 0 5 0 5 move NULL 1 NULL",
    "move_z_not_var": "region r block 0 5 0 5 0 5 move NULL NULL 1",
    "move_x_missing_var": "region r block 0 5 0 5 0 5 move v_b NULL NULL",
    "move_x_string_var": "region r block 0 5 0 5 0 5 move v_s NULL NULL",
    "move_y_string_var": "region r sphere 5 5 5 1 move NULL v_s NULL",
    "rotate_missing": "region r block 0 5 0 5 0 5 rotate v_a 0 0 0 0 0",
    "rotate_not_var": "region r block 0 5 0 5 0 5 rotate 1 0 0 0 0 0 1",
    "rotate_zero_axis": "region r block 0 5 0 5 0 5 rotate v_a 0 0 0 0 0 0",
    "rotate_point_var": "region r block 0 5 0 5 0 5 rotate v_a v_a 0 0 0 0 1",
    "rotate_string_var": "region r block 0 5 0 5 0 5 rotate v_s 0 0 0 0 0 1",
    "open_missing": "region r block 0 5 0 5 0 5 open",
    "open_zero": "region r block 0 5 0 5 0 5 open 0",
    "open_seven": "region r block 0 5 0 5 0 5 open 7",
    "open_float": "region r block 0 5 0 5 0 5 open 1.5",
    "open_all_block": "region r block 0 5 0 5 0 5 open 1 open 2 open 3 open 4 open 5 open 6",
    "open_sphere": "region r sphere 5 5 5 1 open 3",
    "open_cylinder_4": "region r cylinder z 5 5 1 0 5 open 3 open 4",
    "open_cone_5": "region r cone z 5 5 1 2 0 5 open 5",
    "open_prism_6": "region r prism 0 5 0 5 0 5 0 0 0 open 6",
    "reuse": "region r block 0 5 0 5 0 5\nregion r sphere 1 1 1 1",
    "delete_missing": "region r delete",
    "delete_then_reuse": "region r block 0 5 0 5 0 5\nregion r delete\nregion r sphere 1 1 1 1",
    "move_var_deleted": "region r block 0 5 0 5 0 5 move v_a NULL NULL\nvariable a delete\nrun 0",
    "rotate_var_deleted": ("region r block 0 5 0 5 0 5 rotate v_a 0 0 0 0 0 1\n"
                           "variable a delete\nrun 0"),
    "shape_var_deleted": "region r sphere 5 5 5 v_a\nvariable a delete\nrun 0",
    # block
    "block_lo_gt_hi": "region r block 6 5 0 5 0 5",
    "block_flat": "region r block 5 5 0 5 0 5",
    "block_z_bad": "region r block 0 5 0 5 4 3",
    "block_not_number": "region r block 0 5 0 x 0 5",
    "block_missing_var": "region r block v_b 5 0 5 0 5",
    "block_string_var": "region r block 0 v_s 0 5 0 5",
    "block_var_lo_gt_hi": "region r block v_big 5 0 5 0 5",
    # sphere
    "sphere_negative": "region r sphere 5 5 5 -1",
    "sphere_zero": "region r sphere 5 5 5 0",
    "sphere_missing_var": "region r sphere 5 5 5 v_b",
    "sphere_string_var": "region r sphere v_s 5 5 1",
    "sphere_negative_var": "region r sphere 5 5 5 v_neg",
    # cylinder
    "cylinder_axis": "region r cylinder w 5 5 1 0 5",
    "cylinder_zero": "region r cylinder z 5 5 0 0 5",
    "cylinder_negative": "region r cylinder z 5 5 -1 0 5",
    "cylinder_lo_gt_hi": "region r cylinder z 5 5 1 6 5",
    "cylinder_lo_var": "region r cylinder z 5 5 2 v_a 5",
    "cylinder_missing_var": "region r cylinder z v_b 5 1 0 1",
    "cylinder_negative_var": "region r cylinder x 5 5 v_neg 0 1",
    "cylinder_zero_var": "region r cylinder y 5 5 v_zero 0 1",
    # cone
    "cone_axis": "region r cone w 1 1 1 1 0 5",
    "cone_missing": "region r cone z 5 5 2 1 0",
    "cone_lower": "region r cone z 1 1 -1 1 0 5",
    "cone_upper": "region r cone z 5 5 2 -1 0 5",
    "cone_both_zero": "region r cone z 1 1 0 0 0 5",
    "cone_length": "region r cone z 1 1 1 1 5 5",
    "cone_inverted": "region r cone z 1 1 1 1 6 5",
    "cone_missing_var": "region r cone z 5 5 v_b 1 0 5",
    "cone_negative_var": "region r cone z 5 5 v_neg 1 0 1",
    "cone_length_var": "region r cone x 5 5 1 1 v_a 2",
    # prism
    "prism_missing": "region r prism 0 5 0 5 0 5 0 0",
    "prism_x": "region r prism 5 5 0 5 0 5 0 0 0",
    "prism_z": "region r prism 0 5 0 5 6 5 0 0 0",
    "prism_xy_inf_x": "region r prism INF INF 0 5 0 5 1 0 0",
    "prism_xz_inf_x": "region r prism INF INF 0 5 0 5 0 1 0",
    "prism_xy_inf_y": "region r prism 0 5 INF INF 0 5 1 0 0",
    "prism_xz_inf_z": "region r prism 0 5 0 5 INF INF 0 1 0",
    "prism_yz_inf_y": "region r prism 0 5 INF INF 0 5 0 0 1",
    "prism_yz_inf_z": "region r prism 0 5 0 5 INF INF 0 0 1",
    "prism_half_inf": "region r prism INF 5 0 5 0 5 1 0 0",
    "prism_missing_var": "region r prism v_b 5 0 5 0 5 0 0 0",
    "prism_var_x": "region r prism v_big 5 0 5 0 5 0 0 0",
    # plane
    "plane_zero_normal": "region r plane 5 5 5 0 0 0",
    "plane_mixed_normal": "region r plane 5 5 5 v_a 0 1",
    "plane_var_normal": "region r plane 5 5 5 v_a v_a v_a",
    "plane_zero_var_normal": "region r plane 5 5 5 v_zero v_zero v_zero",
    "plane_missing_var": "region r plane v_b 5 5 0 0 1",
    # union / intersect
    "union_short": SPHERE + "region u union 2 a",
    "union_one": SPHERE + "region u union 1 a a",
    "union_zero": SPHERE + "region u union 0 a a",
    "union_not_int": "region u union x a b",
    "union_missing_sub": SPHERE + "region u union 2 a b",
    "union_dynamic": SPHERE + "region u union 2 a a move v_a NULL NULL",
    "union_keyword": SPHERE + "region u union 2 a a side out foo",
    "union_deleted_sub": SPHERE + "region u union 2 a a\nregion a delete\nrun 0",
    "intersect_one": SPHERE + "region u intersect 1 a a",
    "intersect_missing_sub": SPHERE + "region u intersect 2 a b",
    "intersect_rotate": SPHERE + "region u intersect 2 a a rotate v_a 0 0 0 0 0 1",
    "union_of_moving": SPHERE.replace("1\n", "1 move v_a NULL NULL\n")
    + "region u union 2 a a",
    # where regions are used
    "create_box_dynamic": "region r block 0 5 0 5 0 5 move v_a NULL NULL\n"
    "create_box 1 r",
    "create_atoms_missing": "create_atoms 1 region nope",
    "group_missing": "group g region nope",
    "delete_atoms_missing": "delete_atoms region nope",
    # fix pour takes a static block or z-axis cylinder only (fix_pour.cpp)
    "pour_sphere": "region r sphere 5 5 5 1\n" + POUR,
    "pour_cone": "region r cone z 5 5 1 2 2 8\n" + POUR,
    "pour_prism": "region r prism 2 8 2 8 2 8 0 0 0\n" + POUR,
    "pour_union": SPHERE + "region b block 1 2 1 2 1 2\nregion r union 2 a b\n" + POUR,
    "pour_side_out": "region r block 2 8 2 8 2 8 side out\n" + POUR,
    "pour_moving": "region r block 2 8 2 8 2 8 move v_a NULL NULL\n" + POUR,
    "pour_variable": "region r cylinder z 5 5 v_a 2 8\n" + POUR,
    "pour_cylinder_x": "region r cylinder x 5 5 1 2 8\n" + POUR,
    "pour_open_block": "region r block 2 8 2 8 2 8 open 6\n" + POUR + "print ok",
}


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    decks = {name: BOX + text + "\n" for name, text in CASES.items()}
    return lammps_runs(decks, tmp_path_factory.mktemp("region_errors"))


@pytest.mark.parametrize("name", list(CASES))
def test_same_error_as_lammps(name, reference, tmp_path):
    got = pylmp_run(BOX + CASES[name] + "\n", tmp_path)
    assert_same_output(reference[name], got)
