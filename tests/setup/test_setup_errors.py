"""Bad (and borderline) arguments to every setup command, run in LAMMPS and pylmp: both fail with
the same ERROR message (location aside), or both accept and print the same lines. Names that
LAMMPS has and pylmp does not model fail in pylmp saying so. The decks came from probing the
22 Jul 2025 ``lmp`` for each command's errors."""

import pytest
from setup_harness import assert_same_output, lammps_runs, pylmp_run

S = "atom_style sphere\n"
REG = S + "region b block 0 4 0 4 0 4\n"
BOX1 = REG + "create_box 1 b\n"
BOX2 = REG + "create_box 2 b\n"
A1 = BOX1 + "create_atoms 1 single 1 1 1\n"
A2 = BOX2 + "create_atoms 1 single 1 1 1\ncreate_atoms 2 single 2 2 2\n"
D2 = (S + "dimension 2\nregion b block 0 4 0 4 -0.5 0.5\ncreate_box 2 b\n"
      "create_atoms 1 single 1 1 0\n")

# data files with one defect each (read_data cases below)
GOOD_DATA = """title line

3 atoms
2 atom types

0 4 xlo xhi
0 4 ylo yhi
0 4 zlo zhi

Atoms # sphere

1 1 1.0 1.0 1 1 1
2 2 0.5 2.0 2 2 2
3 1 1.0 1.0 3 3 3

Velocities

1 1 2 3 4 5 6
2 0 0 0 0 0 0
3 0 0 0 0 0 0
"""


def defect(old: str, new: str) -> str:
    assert old in GOOD_DATA
    return GOOD_DATA.replace(old, new)


DATA_FILES = {
    "good.data": GOOD_DATA,
    "short.data": defect("3 1 1.0 1.0 3 3 3", "3 1 1.0 1.0 3 3"),
    "images_later.data": defect("3 1 1.0 1.0 3 3 3", "3 1 1.0 1.0 3 3 3 1 0 0"),
    "type.data": defect("3 1 1.0 1.0 3 3 3", "3 3 1.0 1.0 3 3 3"),
    "density.data": defect("3 1 1.0 1.0 3 3 3", "3 1 1.0 0.0 3 3 3"),
    "duplicate.data": defect("3 1 1.0 1.0 3 3 3", "2 1 1.0 1.0 3 3 3"),
    "id0.data": defect("3 1 1.0 1.0 3 3 3", "0 1 1.0 1.0 3 3 3"),
    "outside.data": defect("3 1 1.0 1.0 3 3 3", "3 1 1.0 1.0 5 3 3"),
    "vshort.data": defect("2 0 0 0 0 0 0", "2 0 0 0 0 0"),
    "vid.data": defect("2 0 0 0 0 0 0", "7 0 0 0 0 0 0"),
    "bonds.data": defect("2 atom types", "2 atom types\n1 bonds"),
    "masses.data": defect("Velocities", "Masses\n\n1 1.0\n2 1.0\n\nVelocities"),
    "section.data": defect("Velocities", "Foo"),
    "header.data": defect("2 atom types", "2 atom types\nfoo bar"),
    "noblank.data": "title\n1 atoms\n1 atom types\n0 4 xlo xhi\n0 4 ylo yhi\n0 4 zlo zhi\n"
                    "Atoms\n1 1 1 1 1 1 1\n",
    "velocities_first.data": defect("Atoms # sphere", "Velocities\n\n1 0 0 0 0 0 0\n\n"
                                                     "Atoms # sphere"),
}
READ_DATA = {
    "rd_" + name.split(".")[0]: f"atom_style sphere\nread_data {name}\nwrite_data {{data}}\n"
    for name in DATA_FILES
}
READ_DATA.update({
    "rd_missing_file": "atom_style sphere\nread_data nofile.data",
    "rd_after_box": BOX1 + "read_data good.data",
    "rd_shift": "atom_style sphere\nread_data good.data shift 1 1 1",
    "rd_bond_keyword": "atom_style sphere\nread_data good.data extra/bond/per/atom 2",
    "rd_unknown_keyword": "atom_style sphere\nread_data good.data foo",
    "rd_group_missing": "atom_style sphere\nread_data good.data group",
    "rd_2d_straddle": "atom_style sphere\ndimension 2\nread_data good.data",
    "rd_fixed_outside": "atom_style sphere\nboundary f f f\nread_data outside.data",
    "rd_extra_types": "atom_style sphere\nread_data good.data extra/atom/types 2\n"
                      "write_data {data}",
})

SAME = {
    'units_bad': 'units foo',
    'units_after_box': BOX1 + 'units si',
    'units_two': 'units lj si',
    'units_none': 'units',
    'dim_bad': 'dimension 4',
    'dim_after': BOX1 + 'dimension 2',
    'dim_noarg': 'dimension',
    'dim_2_z': ('dimension 2\natom_style sphere\nregion b block 0 4 0 4 -1 1\ncreate_box 1 b\n'
        'print ok'),
    'bound_bad': 'boundary p p x',
    'bound_bad_side': 'boundary p p fq',
    'bound_pf': 'boundary p pf p',
    'bound_short': 'boundary p p',
    'bound_after': BOX1 + 'boundary f f f',
    'bound_3': 'boundary fmx p p\nprint ok',
    'bound_4': 'boundary p p p p',
    'atom_style_bad': 'atom_style foo',
    'atom_style_after': BOX1 + 'atom_style sphere',
    'atom_style_sphere_arg': 'atom_style sphere 1\nprint ok',
    'atom_style_sphere_arg2': 'atom_style sphere 2',
    'newton_bad': 'newton maybe',
    'newton_two': 'newton on off\nprint ok',
    'newton_after': BOX1 + 'newton off',
    'newton_none': 'newton',
    'newton_three': 'newton on on on',
    'newton_pair_after': BOX2 + 'newton off on\nprint ok',
    'comm_bad': 'comm_modify foo yes',
    'comm_vel': 'comm_modify vel maybe',
    'comm_cut': 'comm_modify cutoff -1',
    'comm_mode': 'comm_modify mode multi',
    'comm_cut_noval': 'comm_modify cutoff',
    'comm_single': 'comm_modify mode single\nprint ok',
    'comm_bad_mode': 'comm_modify mode foo',
    'amod_map': 'atom_modify map array\nprint ok',
    'amod_map_after': BOX1 + 'atom_modify map hash',
    'amod_sort': 'atom_modify sort 0 0.0\nprint ok',
    'amod_sort_bad': 'atom_modify sort -1 0.0',
    'amod_bad': 'atom_modify foo',
    'amod_id_after': BOX2 + 'atom_modify id no',
    'amod_sort_after': BOX2 + 'atom_modify sort 100 1.0\nprint ok',
    'amod_sort_short': 'atom_modify sort 100',
    'amod_map_bad': 'atom_modify map foo',
    'amod_none': 'atom_modify',
    'ts_bad': 'timestep x',
    'ts_neg': 'timestep -1',
    'ts_zero': 'timestep 0\nprint ok',
    'ts_none': 'timestep',
    'ts_two': 'timestep 1 2',
    'rts_bad': 'reset_timestep -5',
    'rts_time': BOX1 + 'reset_timestep 10 time 2.0\nprint ok',
    'rts_time_bad': BOX1 + 'reset_timestep 10 foo 2.0',
    'rts_none': BOX2 + 'reset_timestep',
    'rts_x': BOX2 + 'reset_timestep x',
    'rts_time_noval': BOX2 + 'reset_timestep 5 time',
    'rts_time_x': BOX2 + 'reset_timestep 5 time x',
    'mass_sphere': BOX1 + 'mass 1 1.0',
    'mass_nobox': S + 'mass 1 1.0',
    'mass_noargs': BOX2 + 'mass',
    'lattice_bad': 'lattice foo 1.0',
    'lattice_neg': 'lattice fcc -1',
    'lattice_noscale': 'lattice fcc',
    'lattice_2d3d': 'dimension 2\nlattice fcc 1.0',
    'lattice_3dhex': 'lattice hex 1.0',
    'lattice_origin': 'lattice fcc 1.0 origin 1.0 0 0',
    'lattice_kw': 'lattice fcc 1.0 foo',
    'lattice_none': 'lattice none',
    'lattice_none0': 'lattice none 0',
    'lattice_spacing': 'lattice fcc 1.0 spacing 1 0 1',
    'lattice_a1': 'lattice fcc 1.0 a1 1 0 0',
    'reg_bad': 'region r foo 0 1',
    'reg_dup': 'region r block 0 1 0 1 0 1\nregion r block 0 1 0 1 0 1',
    'reg_short': 'region r block 0 1 0 1 0',
    'reg_num': 'region r block 0 x 0 1 0 1',
    'reg_lohi': 'region r block 1 0 0 1 0 1',
    'reg_inf_nobox': 'region r block INF 1 0 1 0 1',
    'reg_side': 'region r block 0 1 0 1 0 1 side foo',
    'reg_units': 'region r block 0 1 0 1 0 1 units foo',
    'reg_kw': 'region r block 0 1 0 1 0 1 foo bar',
    'reg_delete': 'region r block 0 1 0 1 0 1\nregion r delete\nregion r delete',
    'reg_cyl_axis': 'region r cylinder w 0 0 1 0 1',
    'reg_cyl_rad': 'region r cylinder z 0 0 -1 0 1',
    'reg_cyl_lohi': 'region r cylinder z 0 0 1 2 1',
    'reg_cyl_short': 'region r cylinder z 0 0 1 0',
    'reg_sph_rad': 'region r sphere 0 0 0 -1',
    'reg_plane_zero': 'region r plane 0 0 0 0 0 0',
    'reg_id': 'region a.b block 0 1 0 1 0 1',
    'reg_none': 'region',
    'reg_one': 'region r',
    'reg_units_noval': 'region r block 0 1 0 1 0 1 units',
    'reg_side_noval': 'region r block 0 1 0 1 0 1 side',
    'reg_sph0': 'region r sphere 0 0 0 0\nprint ok',
    'cb_nobox_region': S + 'create_box 1 q',
    'cb_twice': BOX1 + 'create_box 1 b',
    'cb_ntypes': REG + 'create_box 0 b',
    'cb_extra': REG + 'create_box 1 b bond/types 2',
    'cb_kw': REG + 'create_box 1 b foo 2',
    'cb_sphere': S + 'region b sphere 0 0 0 1\ncreate_box 1 b\nprint ok',
    'cb_out': S + 'region b block 0 1 0 1 0 1 side out\ncreate_box 1 b',
    'cb_plane': S + 'region b plane 0 0 0 0 0 1\ncreate_box 1 b',
    'cb_2d_z': S + 'dimension 2\nregion b block 0 1 0 1 0.1 1\ncreate_box 1 b',
    'cb_2d_nonp': (S + 'dimension 2\nboundary p p f\nregion b block 0 1 0 1 -0.5 0.5\n'
        'create_box 1 b'),
    'cb_noargs': S + 'create_box 1',
    'cb_m1': REG + 'create_box -1 b',
    'cb_x': REG + 'create_box x b',
    'cb_ang': REG + 'create_box 1 b angle/types 1',
    'cb_bond0': REG + 'create_box 1 b bond/types 0\nprint ok',
    'cb_extra_bond': REG + 'create_box 1 b extra/bond/per/atom 1',
    'cb_extra_special': REG + 'create_box 1 b extra/special/per/atom 1',
    'cb_bond_noval': REG + 'create_box 1 b bond/types',
    'cb_zero': S + 'region b block 0 0 0 4 0 4\ncreate_box 1 b',
    'ca_nobox': S + 'create_atoms 1 box',
    'ca_type': BOX1 + 'create_atoms 2 box',
    'ca_style': BOX1 + 'create_atoms 1 foo',
    'ca_nolattice': BOX1 + 'create_atoms 1 box',
    'ca_reg': BOX1 + 'create_atoms 1 region q',
    'ca_single_short': BOX1 + 'create_atoms 1 single 1 1',
    'ca_rand_seed': BOX1 + 'create_atoms 1 random 10 0 NULL',
    'ca_rand_n': BOX1 + 'create_atoms 1 random -1 5 NULL',
    'ca_kw': BOX1 + 'create_atoms 1 single 1 1 1 foo',
    'ca_units': BOX1 + 'create_atoms 1 single 1 1 1 units foo',
    'ca_overlap_single': BOX1 + 'create_atoms 1 single 1 1 1 overlap 0.5',
    'ca_overlap_neg': BOX1 + 'create_atoms 1 random 5 5 NULL overlap -0.5',
    'ca_maxtry': BOX1 + 'create_atoms 1 random 5 5 NULL maxtry 0',
    'ca_outside': BOX1 + 'create_atoms 1 single 5 5 5 units box',
    'ca_rand_fail': BOX1 + 'create_atoms 1 random 500 5 NULL overlap 1.0 maxtry 2 units box',
    'ca_2dz': (S + 'dimension 2\nregion b block 0 4 0 4 -0.5 0.5\ncreate_box 1 b\n'
        'create_atoms 1 single 1 1 0.2'),
    'ca_basis': BOX1 + 'lattice sc 1.0\ncreate_atoms 1 box basis 2 1',
    'ca_remap': BOX1 + 'create_atoms 1 single 5 1 1 units box remap yes\nprint ok',
    'set_nobox': S + 'set type 1 mass 1',
    'set_noatoms': BOX2 + 'set type 1 mass 1',
    'set_short': A2 + 'set type 1 mass',
    'set_short3': A2 + 'set type 1',
    'set_style': A2 + 'set foo 1 mass 1',
    'set_kw': A2 + 'set type 1 foo 1',
    'set_type_range': A2 + 'set type 3 mass 1',
    'set_type_star': A2 + 'set type * mass 2\nprint ok',
    'set_atom_range': A2 + 'set atom 1*5 mass 2\nprint ok',
    'set_group': A2 + 'set group g mass 1',
    'set_mass_neg': A2 + 'set type 1 mass -1',
    'set_diam_neg': A2 + 'set type 1 diameter -1',
    'set_newtype': A2 + 'set type 1 type 3',
    'set_charge': A2 + 'set type 1 charge 1',
    'set_omega_short': A2 + 'set type 1 omega 1 2',
    'set_image_nonp': (S + 'boundary p p f\nregion b block 0 4 0 4 0 4\ncreate_box 2 b\n'
        'create_atoms 1 single 1 1 1\nset type 1 image 1 1 1'),
    'set_num': A2 + 'set type 1 mass x',
    'set_var': A2 + 'set type 1 mass v_foo',
    'set_mass_0': A2 + 'set type 1 mass 0',
    'set_angmom': A2 + 'set type 1 angmom 1 1 1',
    'set_mol': A2 + 'set type 1 mol 1',
    'set_bond': A2 + 'set type 1 bond 1',
    'set_quat': A2 + 'set type 1 quat 1 1 1 1',
    'set_temp': A2 + 'set type 1 temperature 1',
    'set_shape': A2 + 'set type 1 shape 1 1 1',
    'set_dipole': A2 + 'set type 1 dipole 1 1 1',
    'set_custom': A2 + 'set type 1 i_foo 1',
    'set_typefrac': A2 + 'set type 1 type/fraction 2 0.5 1234',
    'set_typefrac_bad': A2 + 'set type 1 type/fraction 2 1.5 1234',
    'set_image_ok': A2 + 'set atom 1 image 2 -1 NULL\nwrite_data {data}',
    'set_atom_bad': A2 + 'set atom 0 mass 1',
    'set_atom_x': A2 + 'set atom x mass 1',
    'set_type_x': A2 + 'set type x mass 1',
    'set_many': A2 + 'set type 1 mass 2 diameter 3 omega 1 2 3 vx 1 vy 2 vz 3',
    'set_density_disc2d': (S + 'dimension 2\nregion b block 0 4 0 4 -1 1\ncreate_box 2 b\n'
        'create_atoms 1 single 1 1 0\nset type 1 density/disc 3'),
    'set_image_z2d': (S + 'dimension 2\nregion b block 0 4 0 4 -1 1\ncreate_box 2 b\n'
        'create_atoms 1 single 1 1 0\nset type 1 image 0 0 1\nprint ok'),
    'set_vz_2d': (S + 'dimension 2\nregion b block 0 4 0 4 -1 1\ncreate_box 2 b\n'
        'create_atoms 1 single 1 1 0\nset type 1 vz 1\nprint ok'),
    'set_sph': A2 + 'set type 1 sph/e 1',
    'set_diam0': A2 + 'set type 1 diameter 0\nset type 1 density 3\nwrite_data {data}',
    'grp_nobox': S + 'group g type 1',
    'grp_short': A2 + 'group g',
    'grp_kw': A2 + 'group g foo',
    'grp_reg': A2 + 'group g region q',
    'grp_del_all': A2 + 'group all delete',
    'grp_del_none': A2 + 'group g delete',
    'grp_clear_all': A2 + 'group all clear',
    'grp_clear_none': A2 + 'group g clear',
    'grp_sub_none': A2 + 'group g subtract all q',
    'grp_sub_short': A2 + 'group g subtract all',
    'grp_union_short': A2 + 'group g union',
    'grp_inter_short': A2 + 'group g intersect all',
    'grp_range': A2 + 'group g id 1:x',
    'grp_range_d': A2 + 'group g id 1:5:0',
    'grp_mol': A2 + 'group g molecule 1',
    'create_atoms_mol': A1 + 'create_atoms 1 single 1 1 1 mol foo 5',
    'atom_modify_first': A2 + 'group g type 1\natom_modify first g\nprint ok',
    'grp_cmp': A2 + 'group g type > 1\ngroup h id <> 1 2\nprint ok',
    'grp_cmp_bad': A2 + 'group g type > 1 2',
    'grp_var': A2 + 'group g variable foo',
    'grp_empty_x': A2 + 'group g empty x',
    'grp_region_x': BOX2 + 'group g region b x',
    'grp_include': A2 + 'group g include molecule',
    'grp_many': (A2 + 'group g0 type 1\ngroup g1 type 1\ngroup g2 type 1\ngroup g3 type 1\n'
        'group g4 type 1\ngroup g5 type 1\ngroup g6 type 1\ngroup g7 type 1\ngroup g8 type 1\n'
        'group g9 type 1\ngroup g10 type 1\ngroup g11 type 1\ngroup g12 type 1\n'
        'group g13 type 1\ngroup g14 type 1\ngroup g15 type 1\ngroup g16 type 1\n'
        'group g17 type 1\ngroup g18 type 1\ngroup g19 type 1\ngroup g20 type 1\n'
        'group g21 type 1\ngroup g22 type 1\ngroup g23 type 1\ngroup g24 type 1\n'
        'group g25 type 1\ngroup g26 type 1\ngroup g27 type 1\ngroup g28 type 1\n'
        'group g29 type 1\ngroup g30 type 1\ngroup g31 type 1\n'),
    'grp_type_noatoms': BOX2 + 'group g type 1\nprint ok',
    'grp_id_x': A2 + 'group g id x',
    'grp_id_star': A2 + 'group g type 1*2',
    'grp_id_neg': A2 + 'group g id -1:3\nprint ok',
    'grp_id_three': A2 + 'group g id 1:3:2:1',
    'grp_cmp_x': A2 + 'group g type < x',
    'grp_between_short': A2 + 'group g id <> 1',
    'grp_del_extra': A2 + 'group g type 1\ngroup g delete x',
    'grp_static': A2 + 'group g type 1\ngroup g static\nprint ok',
    'grp_static_x': A2 + 'group g static x',
    'grp_inc_x': A2 + 'group g include foo',
    'grp_fix': A2 + 'group g type 1\nfix 1 g nve/sphere\ngroup g delete',
    'grp_compute': A2 + 'group g type 1\ncompute 1 g ke\ngroup g delete',
    'grp_self': A2 + 'group g type 1\ngroup g subtract g all\nprint ok',
    'grp_err_cleanup': A2 + 'group g region q\n',
    'vel_nobox': S + 'velocity all create 1 1',
    'vel_noatoms': BOX2 + 'velocity all create 1 1',
    'vel_short': A2 + 'velocity all',
    'vel_group': A2 + 'velocity g create 1 1',
    'vel_style': A2 + 'velocity all foo 1 1',
    'vel_seed': A2 + 'velocity all create 1.0 0',
    'vel_seed_neg': A2 + 'velocity all create 1.0 -5',
    'vel_create_short': A2 + 'velocity all create 1.0',
    'vel_kw': A2 + 'velocity all create 1.0 5 foo yes',
    'vel_dist': A2 + 'velocity all create 1.0 5 dist foo',
    'vel_loop': A2 + 'velocity all create 1.0 5 loop foo',
    'vel_mom': A2 + 'velocity all create 1.0 5 mom maybe',
    'vel_temp': A2 + 'velocity all create 1.0 5 temp foo',
    'vel_set_short': A2 + 'velocity all set 1 2',
    'vel_set_2d': D2 + 'velocity all set 1 1 1',
    'vel_scale0': A2 + 'velocity all scale 1.0',
    'vel_zero_bad': A2 + 'velocity all zero foo',
    'vel_ramp_bad': A2 + 'velocity all ramp vx 0 1 foo 0 1',
    'vel_units': A2 + 'velocity all set 1 1 1 units foo',
    'vel_rigid': A2 + 'velocity all create 1 5 rigid foo',
    'vel_bias': A2 + 'velocity all create 1 5 bias yes',
    'vel_gapids': A2 + 'group g id 1\ndelete_atoms group g compress no\nvelocity all create 1 5',
    'vel_one_atom': BOX2 + 'create_atoms 1 single 1 1 1\nvelocity all create 1.0 5',
    'wd_nobox': S + 'write_data foo',
    'wd_kw': A2 + 'write_data foo bar',
    'wd_nocoeff': A2 + 'write_data foo nocoeff\nprint ok',
    'del_nobox': S + 'delete_atoms group all',
    'del_style': A2 + 'delete_atoms foo',
    'del_group': A2 + 'delete_atoms group g',
    'del_reg': A2 + 'delete_atoms region q',
    'del_kw': A2 + 'delete_atoms group all foo yes',
    'del_bond': A2 + 'delete_atoms group all bond yes',
    'del_mol': A2 + 'delete_atoms group all mol yes',
    'del_compress': A2 + 'delete_atoms group all compress maybe',
    'del_short': A2 + 'delete_atoms group',
    'del_none': A2 + 'delete_atoms',
    'disp_nobox': S + 'displace_atoms all move 1 1 1',
    'disp_style': A2 + 'displace_atoms all foo 1 1 1',
    'disp_group': A2 + 'displace_atoms g move 1 1 1',
    'disp_rand': A2 + 'displace_atoms all random 0.1 0.1 0.1 5\nprint ok',
    'disp_2d': D2 + 'displace_atoms all move 1 1 1',
    'disp_short': A2 + 'displace_atoms all move 1 1',
    'disp_units': A2 + 'displace_atoms all move 1 1 1 units foo',
    'disp_kw': A2 + 'displace_atoms all move 1 1 1 foo bar',
    'disp_lost': (S + 'boundary f f f\nregion b block 0 4 0 4 0 4\ncreate_box 2 b\n'
        'create_atoms 1 single 1 1 1\ndisplace_atoms all move 10 0 0'),
    'disp_none': A2 + 'displace_atoms',
    'disp_rand_seed': A2 + 'displace_atoms all random 1 1 1 0',
    'as_none': 'atom_style',
    'as_sphere_two': 'atom_style sphere 1 1',
    'lat_orient': 'lattice fcc 1.0 orient x 1 1 0 orient y 0 1 0',
    'lat_origin_short': 'lattice fcc 1.0 origin 0 0',
    'range_hi_out': A2 + 'set type 1*5 mass 1',
    'range_zero': A2 + 'set type 0 mass 1',
    'range_reversed': A2 + 'set type 2*1 mass 1',
    'range_star_zero': A2 + 'set type *0 mass 1',
    'range_lo_out': A2 + 'set type 3* mass 1',
    'range_ids_reversed': A2 + 'set atom 5*3 mass 1',
    'range_select_once': A2 + 'set type 1 type 2 mass 3\nwrite_data {data}',
    'range_negative': A2 + 'set type -1 mass 1',
    'range_garbage': A2 + 'set atom 2*x mass 1',
    'var_set_equal': A2 + 'variable x equal 1.0\nset type 1 mass v_x',
    'var_vel_equal': A2 + 'variable x equal 2.5*3\nvelocity all set v_x NULL 0 units box\n'
                          'write_data {data}',
    'var_vel_missing': A2 + 'velocity all set v_x NULL 0',
    'var_group_equal': A2 + 'variable x equal 1.0\ngroup g variable x',
    'units_after_timestep': 'timestep 0.1\nunits si\nprint ok',
    'units_same_after_timestep': 'units lj\ntimestep 0.1\nunits lj\nprint ok',
    'vel_zero_empty_group': A2 + 'group e empty\nvelocity e zero linear',
    'vel_temp_not_temperature': A2 + 'compute k all ke\nvelocity all create 1 5 temp k',
}

# a keyword whose values run out: LAMMPS names the command, or the command and keyword
SAME.update({
    'missing_reset_timestep_time': A1 + 'reset_timestep 0 time',
    'missing_run_start': A1 + 'run 1 start',
    'missing_run_every': A1 + 'run 1 every 5',
    'missing_lattice_orient': 'lattice sc 1 orient x 1 0',
    'missing_lattice_spacing': 'lattice sc 1 spacing 1 1',
    'missing_neigh_exclude_type': 'neigh_modify exclude type 1',
    'missing_neigh_exclude_group': A1 + 'neigh_modify exclude group all',
    'missing_velocity_dist': A2 + 'velocity all create 1 5 dist',
    'missing_print_screen': 'print hi screen',
    'missing_create_atoms_basis': A1 + 'create_atoms 1 box basis 1',
    'missing_create_box_bond_types': REG + 'create_box 1 b bond/types',
    'missing_set_omega': A2 + 'set group all omega 1 2',
    'missing_atom_modify_sort': 'atom_modify sort 1',
    'missing_delete_atoms_compress': A2 + 'delete_atoms group all compress',
    'missing_displace_atoms_units': A2 + 'displace_atoms all move 1 0 0 units',
    'missing_comm_modify_cutoff': 'comm_modify cutoff',
    'missing_fix_modify_energy': A1 + 'fix 1 all nve/sphere\nfix_modify 1 energy',
    'missing_compute_modify_extra': A1 + 'compute t all temp\ncompute_modify t extra/dof',
    'missing_thermo_modify_colname': 'thermo_modify colname 1',
    'bad_thermo_modify_lost': 'thermo_modify lost foo',
    'missing_dump_modify_format': A1 + 'dump 1 all atom 1 d.txt\ndump_modify 1 format int',
    'missing_dump_modify_scale': A1 + 'dump 1 all atom 1 d.txt\ndump_modify 1 scale',
    'missing_dump_modify_region': A1 + 'dump 1 all custom 1 d.txt id\ndump_modify 1 region',
    'missing_dump_modify_thresh': A1 + 'dump 1 all custom 1 d.txt id\ndump_modify 1 thresh x <',
    'missing_dump_modify_element': A2 + 'dump 1 all custom 1 d.txt id\ndump_modify 1 element Fe',
})

# LAMMPS accepts these (or names a feature pylmp lacks); pylmp says it does not model them
UNMODELLED = {
    "units real": "units real",
    "atom_style atomic": "atom_style atomic",
    "no atom_style": "region b block 0 4 0 4 0 4\ncreate_box 1 b",
    "atom_modify id no": "atom_modify id no",
    "comm_modify group": A2 + "group g type 1\ncomm_modify group g",
    "region ellipsoid": "region r ellipsoid 0 0 0 1 2 3",
    "set type/ratio": A2 + "set group all type/ratio 2 0.5 1234",
    "set type/subset": A2 + "set group all type/subset 2 1 1234",
    "delete_atoms overlap": A2 + "delete_atoms overlap 0.5 all all",
    "delete_atoms random": A2 + "delete_atoms random fraction 0.5 yes all NULL 1234",
    "displace_atoms rotate": A2 + "displace_atoms all rotate 0 0 0 0 0 1 90",
    "displace_atoms ramp": A2 + "displace_atoms all ramp x 0 1 y 0 4",
}


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    files = dict(DATA_FILES)
    decks = {**SAME, **READ_DATA, **UNMODELLED}
    return files, lammps_runs(decks, tmp_path_factory.mktemp("errors"), files)


@pytest.mark.lammps
@pytest.mark.parametrize("name", list(SAME) + list(READ_DATA))
def test_same_error_as_lammps(name, reference, tmp_path):
    files, runs = reference
    deck = SAME.get(name) or READ_DATA[name]
    ref = runs[name]
    got = pylmp_run(deck, tmp_path, files)
    assert_same_output(ref, got)
    assert got.data == ref.data


@pytest.mark.parametrize("name", UNMODELLED)
def test_unmodelled_names_say_so(name, reference, tmp_path):
    files, runs = reference
    error = runs[name].error
    assert error is None or not error.startswith(("Unknown", "Unrecognized", "Illegal")), error
    got = pylmp_run(UNMODELLED[name], tmp_path, files)
    assert got.error is not None and "exists in LAMMPS but is not modelled by pylmp" in got.error


def test_set_density_must_be_positive(tmp_path):
    """LAMMPS 22 Jul 2025 aborts without a message on ``set ... density -1``; pylmp reports
    the error LAMMPS's set command means to raise."""
    got = pylmp_run(A2 + "set type 1 density -1", tmp_path)
    assert got.error == "Invalid density in set command"
