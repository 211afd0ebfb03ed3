"""Bad arguments to compute contact/atom, coord/atom, displace/atom, property/local, dump
local, dump cfg and write_dump, run in LAMMPS 22 Jul 2025 (all decks in one batch process) and
in pylmp: both stop with the same ERROR message, or both accept and print the same lines
(their warnings and neighbor totals too). The decks came from probing ``lmp`` for each
command's errors."""

import pytest
from setup_harness import lammps_runs, pylmp_run

pytestmark = pytest.mark.lammps

BASE = """atom_style sphere
boundary p p fm
comm_modify vel yes
region box block 0 4 0 4 0 6
create_box 2 box
lattice sc 1.0
region fill block 0 4 0 4 0.5 2.5
create_atoms 1 region fill
set type 1 type/fraction 2 0.5 12345
set type 1 diameter 1.0
set type 2 diameter 0.8
set group all density 1.0
group small type 2
variable e equal 1
"""
PAIR = "pair_style gran/hooke/history 2000.0 NULL 50.0 NULL 0.5 0\npair_coeff * *\n"
LOCAL = PAIR + "compute pl all property/local patom1 patom2\ncompute one all pair/local dist\n"

CASES = {
    # compute contact/atom
    "contact_args": "compute c all contact/atom small extra",
    "contact_group2": "compute c all contact/atom nogroup",
    "contact_no_pair": "compute c all contact/atom\nrun 0",
    "contact_twice": PAIR + "compute c all contact/atom\ncompute d all contact/atom small\nrun 0",
    # compute coord/atom
    "coord_none": "compute c all coord/atom",
    "coord_cutoff_only": "compute c all coord/atom cutoff",
    "coord_cstyle": "compute c all coord/atom foo 1.0",
    "coord_cutoff_value": "compute c all coord/atom cutoff x",
    "coord_type_bound": "compute c all coord/atom cutoff 1.0 3",
    "coord_type_range": "compute c all coord/atom cutoff 1.0 2*1",
    "coord_type_word": "compute c all coord/atom cutoff 1.0 1 foo",
    "coord_group2": "compute c all coord/atom cutoff 1.0 group nog",
    "coord_group_alone": "compute c all coord/atom cutoff 1.0 group",
    "coord_orient_args": "compute c all coord/atom orientorder x",
    "coord_orient_missing": "compute c all coord/atom orientorder x 0.5",
    "coord_orient_wrong": PAIR + "compute k all ke/atom\n"
                                 "compute c all coord/atom orientorder k 0.5",
    "coord_no_pair": "compute c all coord/atom cutoff 1.0\nrun 0",
    "coord_too_long": PAIR + "compute c all coord/atom cutoff 1.1\nrun 0",
    "coord_at_cutoff": PAIR + "compute c all coord/atom cutoff 1.0 group small 1 2\nrun 0",
    "coord_list_unused": PAIR + "compute c all coord/atom cutoff 0.9\nrun 0",
    "coord_list_used": PAIR + "compute c all coord/atom cutoff 0.9\n"
                              "compute s all reduce sum c_c\nthermo_style custom step c_s\nrun 0",
    # compute displace/atom
    "displace_word": "compute c all displace/atom foo",
    "displace_refresh_alone": "compute c all displace/atom refresh",
    "displace_refresh_missing": "compute c all displace/atom refresh nov",
    "displace_refresh_equal": "compute c all displace/atom refresh e",
    "displace_refresh_prefixed": "compute c all displace/atom refresh v_e",
    # compute property/local
    "plocal_none": "compute p all property/local",
    "plocal_word": "compute p all property/local foo",
    "plocal_after": "compute p all property/local patom1 foo",
    "plocal_mixed": "compute p all property/local patom1 natom1",
    "plocal_bond": "compute p all property/local batom1 batom2",
    "plocal_angle": "compute p all property/local aatom1",
    "plocal_dihedral": "compute p all property/local dtype",
    "plocal_improper": "compute p all property/local iatom4",
    "plocal_cutoff_alone": "compute p all property/local patom1 cutoff",
    "plocal_cutoff_word": "compute p all property/local patom1 cutoff foo",
    "plocal_no_pair": "compute p all property/local patom1\nrun 0",
    "plocal_neigh_no_pair": "compute p all property/local natom1 ntype2\nrun 0",
    # compute reduce over local rows
    "reduce_local_vector": LOCAL + "compute r all reduce sum c_pl inputs local",
    "reduce_local_array": LOCAL + "compute r all reduce sum c_one[1] inputs local",
    "reduce_local_range": LOCAL + "compute r all reduce sum c_pl[3] inputs local",
    "reduce_local_atom": LOCAL + "compute r all reduce sum x inputs local",
    "reduce_local_peratom": LOCAL + "compute k all ke/atom\n"
                                    "compute r all reduce sum c_k inputs local",
    "reduce_local_runs": LOCAL + "compute r all reduce ave c_pl[1] c_one inputs local\n"
                                 "thermo_style custom step c_r[*]\nrun 0",
    # dump local
    "local_no_args": "dump d all local 1 f.dump",
    "local_index_only": "dump d all local 1 f.dump index",
    "local_attribute": "dump d all local 1 f.dump foo",
    "local_compute_missing": "dump d all local 1 f.dump c_nope",
    "local_frequency": "dump d all local 0 f.dump c_nope",
    "local_bracket": LOCAL + "dump d all local 1 f.dump c_pl[1",
    "local_not_local": LOCAL + "compute k all ke/atom\ndump d all local 1 f.dump c_k",
    "local_not_vector": LOCAL + "dump d all local 1 f.dump c_pl",
    "local_not_array": LOCAL + "dump d all local 1 f.dump c_one[1]",
    "local_out_of_range": LOCAL + "dump d all local 1 f.dump c_pl[3]",
    "local_fix_missing": LOCAL + "dump d all local 1 f.dump f_nope",
    "local_sort_id": LOCAL + "dump d all local 1 f.dump c_one\ndump_modify d sort id\nrun 0",
    "local_label_alone": LOCAL + "dump d all local 1 f.dump c_one\ndump_modify d label",
    "local_format_column": LOCAL + "dump d all local 1 f.dump c_one\n"
                                   "dump_modify d format 2 %g",
    "local_format_int": LOCAL + "dump d all local 1 f.dump c_one index\n"
                                "dump_modify d format int %g",
    "local_format_line_short": LOCAL + "dump d all local 1 f.dump c_one index\n"
                                       "dump_modify d format line %g\nrun 0",
    "local_colname": LOCAL + "dump d all local 1 f.dump c_one\ndump_modify d colname 3 x",
    "local_inconsistent": LOCAL + "compute pls small property/local patom1\n"
                                  "dump d all local 1 f.dump c_one c_pls\nrun 0",
    # dump cfg
    "cfg_no_args": "dump d all cfg 1 f*.cfg",
    "cfg_short": "dump d all cfg 1 f*.cfg mass type xs ys",
    "cfg_start": "dump d all cfg 1 f*.cfg id type xs ys zs",
    "cfg_mix_y": "dump d all cfg 1 f*.cfg mass type xs ysu zs",
    "cfg_mix_x": "dump d all cfg 1 f*.cfg mass type xsu ys zs",
    "cfg_one_file": PAIR + "dump d all cfg 1 f.cfg mass type xs ys zs\nrun 0",
    "cfg_compute_missing": "dump d all cfg 1 f*.cfg mass type xs ys zs c_nope",
    "cfg_attribute": "dump d all cfg 1 f*.cfg mass type xs ys zs foo",
    "cfg_not_peratom": PAIR + "compute t all temp\ndump d all cfg 1 f*.cfg mass type xs ys zs c_t",
    "cfg_no_ids_warning": PAIR + "dump d all cfg 1 f*.cfg mass type xs ys zs\nrun 0",
    "custom_no_ids": PAIR + "dump a all custom 1 a.dump type x\nrun 0",
    "custom_no_ids_by_column": PAIR + "dump a all custom 1 a.dump type x\n"
                                      "dump_modify a sort 2\nrun 0",
    "custom_no_ids_by_id": PAIR + "dump a all custom 1 a.dump type x\n"
                                  "dump_modify a sort id\nrun 0",
    # write_dump
    "write_dump_short": "write_dump all local",
    "write_dump_local_args": "write_dump all local f.dump",
    "write_dump_cfg_args": "write_dump all cfg f.cfg",
    "write_dump_style": "write_dump all foo f.dump",
    "write_dump_local_sort": LOCAL + "write_dump all local f.dump c_one modify sort id",
    "write_dump_local_before_run": LOCAL + "write_dump all local f.dump c_one",
    "write_dump_custom_before_run": PAIR + "compute k all ke/atom\n"
                                           "write_dump all custom f.dump id c_k",
    "write_dump_cfg_before_run": PAIR + "compute c all contact/atom\n"
                                        "write_dump all cfg f.cfg mass type xs ys zs c_c",
    "write_dump_after_run": LOCAL + "compute k all ke/atom\nrun 0\n"
                                    "write_dump all custom f.dump id c_k\n"
                                    "write_dump all local g.dump c_one",
    "write_dump_cfg": PAIR + "write_dump all cfg f.cfg mass type xs ys zs id modify element A",
}


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    decks = {name: BASE + text + "\n" for name, text in CASES.items()}
    return lammps_runs(decks, tmp_path_factory.mktemp("analysis_errors"))


def _compared(lines):
    """The warnings and the neighbor totals (a run's other lines hold timings), without
    pylmp's own note on the timestep, which LAMMPS does not make."""
    return [line for line in lines
            if line.startswith(("WARNING", "FullNghs:", "Neighs:", "Total # of neighbors"))
            and not line.startswith("WARNING: Timestep")]


@pytest.mark.parametrize("name", CASES)
def test_same_error_as_lammps(name, reference, tmp_path):
    got = pylmp_run(BASE + CASES[name] + "\n", tmp_path)
    ref = reference[name]
    assert got.error == ref.error, f"error: LAMMPS {ref.error!r}, pylmp {got.error!r}"
    assert _compared(got.lines) == _compared(ref.lines)
    ran = "\nrun 0" in CASES[name] and ref.error is None
    assert not ran or any(line.startswith("Loop time") for line in ref.lines)


def test_orientorder_style_is_not_modelled(tmp_path):
    """With a compute orientorder/atom (which pylmp does not model) LAMMPS would count
    neighbors by bond-order similarity; pylmp says it does not model that."""
    got = pylmp_run(BASE + "compute o all orientorder/atom\n", tmp_path)
    assert "exists in LAMMPS but is not modelled by pylmp" in got.error
