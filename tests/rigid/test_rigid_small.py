"""fix rigid/small against LAMMPS: clumps of overlapping spheres (bodystyle molecule) falling
onto fix wall/gran, colliding with each other through pair gran/hooke/history and crossing a
periodic boundary; per-atom x, v, omega, f, the bodies' centres of mass, velocities,
angular momenta and orientations, thermo with the degrees of freedom the bodies remove, the
printed lines and the ERROR texts."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from error_decks import lammps_errors, pylmp_error
from rigid_harness import (
    CLUMPS,
    DUMP_COLUMNS,
    HEAD,
    clump_deck,
    compare_dumps,
    dump_frames,
    run_both,
)

from pylmp.compare.engines import thermo_tables
from pylmp.engine.neighbor_kernels import owners

pytestmark = pytest.mark.lammps

WALL = "fix w all wall/gran hooke/history 2e5 NULL 50 NULL 0.5 1 zplane 0.0 NULL"


def fixes(gravity: str = "", rigid: str = "", neigh: str = "",
          bodystyle: str = "molecule") -> str:
    return f"""{neigh}
fix pb all property/atom i_body
set atom 1*3 i_body 30
set atom 4*7 i_body 10
set atom 8*10 i_body 20
fix g all gravity 9.81 vector 0 0 -1 {gravity}
fix r clumps rigid/small {bodystyle} {rigid}
fix n free nve/sphere
{WALL}
thermo 200
thermo_style custom step atoms
"""


INTRA = "neigh_modify exclude molecule/intra clumps"


@pytest.mark.parametrize("gravity, rigid, neigh, bodystyle", [
    ("", "", "", "molecule"),                                  # gravity on every atom
    ("disable", "gravity g", "", "molecule"),                  # gravity on the COM only
    ("disable", "gravity g", INTRA, "molecule"),               # no contacts within a body
    ("disable", "gravity g", "", "custom i_body"),             # bodies from a property
    ("disable", "gravity g langevin 1e20 3e20 0.05 4321", "", "molecule"),  # thermostat
], ids=["atom-gravity", "gravity-keyword", "exclude-intra", "custom-i", "langevin"])
def test_clumps_fall_collide_and_cross_bit_identical(tmp_path, gravity, rigid, neigh,
                                                     bodystyle):
    deck = clump_deck(fixes(gravity, rigid, neigh, bodystyle), 800)
    lammps, ours = run_both(deck, tmp_path)
    error, step, column = compare_dumps(lammps, ours)
    assert error == 0.0, (error, step, column)
    if "langevin" in rigid:
        return
    # the scene does what it is for: clump 1 ends straddling the periodic x boundary, the
    # clumps rest on the floor, clump 3 (atoms 8, 9) has hit clump 2 (atoms 4-7)
    frames = dump_frames(lammps.workdir / "dump.atoms")
    last = frames[800]
    assert last[:3, 1].max() - last[:3, 1].min() > 5.0
    assert last[:9, 3].min() < 0.5
    radius = np.array([atom[3] for atom in CLUMPS]) / 2
    gaps = [np.linalg.norm(frame[7:9, None, 1:4] - frame[None, 3:7, 1:4], axis=2)
            - (radius[7:9, None] + radius[None, 3:7]) for frame in frames.values()]
    assert min(gap.min() for gap in gaps) < 0.0
    fix = ours.system.find_fix("r")
    assert np.any(fix.bodies.image != 0)
    # the pair list holds contacts within the bodies unless they are excluded
    nlist = ours.lmp.neighbor.list
    n = nlist.nlocal
    rows = np.concatenate([np.arange(n), owners(nlist.src, n)])
    mol = ours.system.atoms.molecule[rows]
    i = np.repeat(np.arange(n), np.diff(nlist.first))
    intra = (mol[i] == mol[nlist.jlist]) & (mol[i] > 0)
    assert intra.any() != bool(neigh)


def test_bodies_match_compute_rigid_local(tmp_path):
    """Centre of mass, velocity, angular momentum, quaternion and principal moments of every
    body against LAMMPS's compute rigid/local, after 400 steps."""
    columns = ("mol mass x y z vx vy vz angmomx angmomy angmomz quatw quati quatj quatk "
               "inertiax inertiay inertiaz")
    body = fixes() + (f"compute rl clumps rigid/local r {columns}\n"
                      "dump b all local 400 bodies.dump c_rl[*]\n"
                      "dump_modify b format float %.17g\n")
    lammps, ours = run_both(clump_deck(body, 400), tmp_path,
                            lammps_only=("compute rl", "dump b", "dump_modify b"))
    text = (lammps.workdir / "bodies.dump").read_text().split("ITEM: ENTRIES")[-1]
    rows = np.array([[float(v) for v in line.split()] for line in text.splitlines()[1:]])
    rows = rows[np.argsort(rows[:, 0])]
    fix = ours.system.find_fix("r")
    b = fix.bodies
    atoms = ours.system.atoms
    mol_of_body = {int(fix.bodyown[i]) - 1: int(atoms.molecule[i])
                   for i in np.flatnonzero(fix.bodyown)}
    order = np.argsort([mol_of_body[k] for k in range(b.n)])
    ours_rows = np.column_stack([
        [mol_of_body[k] for k in range(b.n)], b.mass, b.xcm, b.vcm, b.angmom, b.quat,
        b.inertia])[order]
    scale = np.maximum(np.abs(rows).max(axis=0), 1e-300)
    assert np.max(np.abs(ours_rows - rows) / scale) <= 1e-10
    assert np.array_equal(ours_rows, rows), ours_rows - rows   # to the last bit, in fact


def test_thermo_counts_rigid_degrees_of_freedom(tmp_path):
    """compute temp/sphere over all atoms (6 dof per body kept), compute temp over the free
    sphere, the fix's own body temperature, with dynamic/dof as in.pour.2d.molecule."""
    body = fixes().replace("thermo_style custom step atoms", "") + """compute ts all temp/sphere
compute tf free temp
compute te all erotate/sphere
compute_modify ts dynamic/dof yes
thermo_style custom step atoms temp ke c_ts c_tf f_r c_te
thermo_modify temp ts format float %.15g
"""
    lammps, ours = run_both(clump_deck(body, 400), tmp_path)
    rows = thermo_tables(lammps.stdout)
    assert len(rows) == 3 and thermo_tables(ours.screen) == rows
    fix = ours.system.find_fix("r")
    assert fix.dof(1) == (3 * 6 - 6) + (4 * 6 - 6) + (2 * 6 - 6)


def test_region_wall_uses_body_masses(tmp_path):
    """fix wall/gran/region (a cylinder with a floor) instead of the plane wall."""
    region = ("region c cylinder z 5 5 7 0 20 side in units box\n"
              "fix w all wall/gran/region hooke/history 2e5 NULL 50 NULL 0.5 1 region c")
    lammps, ours = run_both(clump_deck(fixes().replace(WALL, region), 400), tmp_path)
    error, step, column = compare_dumps(lammps, ours)
    assert error == 0.0, (error, step, column)
    last = dump_frames(lammps.workdir / "dump.atoms")[400]
    radius = np.array([atom[3] for atom in CLUMPS]) / 2
    assert np.min(last[:9, 3] - radius[:9]) < 0.0     # a clump presses on the floor


def test_bodyforces_early(tmp_path):
    """fix_modify bodyforces early: the bodies' forces summed at the rigid fix's post_force,
    before fix wall/gran adds its own (LAMMPS warns of that)."""
    body = fixes().replace(WALL, WALL + "\nfix_modify r bodyforces early")
    lammps, ours = run_both(clump_deck(body, 400), tmp_path)
    error, step, column = compare_dumps(lammps, ours)
    assert error == 0.0, (error, step, column)
    want = [line.split(" (src")[0] for line in lammps.stdout.splitlines()
            if line.startswith("WARNING: Fix wall/gran")]
    assert len(want) == 1
    assert [line.split(" (")[0] for line in ours.screen.splitlines()
            if line.startswith("WARNING: Fix wall/gran")] == want


def test_pressure_with_the_constraint_virial(tmp_path):
    """compute pressure (kinetic part from temp/sphere) with the pair, wall and rigid-body
    constraint virials, scalar and tensor, every printed digit."""
    body = fixes().replace("thermo_style custom step atoms", "") + """compute ts all temp/sphere
compute p all pressure ts
thermo_style custom step c_p c_p[1] c_p[2] c_p[3] c_p[4] c_p[5] c_p[6]
thermo_modify format float %.15g
thermo 50
"""
    lammps, ours = run_both(clump_deck(body, 200), tmp_path)
    rows = thermo_tables(lammps.stdout)
    assert len(rows) == 5 and thermo_tables(ours.screen) == rows
    assert np.any(ours.system.find_fix("r").virial != 0.0)


def test_stress_atom_with_the_constraint_virial(tmp_path):
    """compute stress/atom (pair, wall and rigid-body virial per atom), summed."""
    body = fixes().replace("thermo_style custom step atoms", "") + """compute s all stress/atom NULL virial
compute sum all reduce sum c_s[1] c_s[2] c_s[3] c_s[4] c_s[5] c_s[6]
thermo_style custom step c_sum[1] c_sum[2] c_sum[3] c_sum[4] c_sum[5] c_sum[6]
thermo_modify format float %.15g
thermo 50
"""
    lammps, ours = run_both(clump_deck(body, 150), tmp_path)
    rows = thermo_tables(lammps.stdout)
    assert len(rows) == 4 and thermo_tables(ours.screen) == rows


def test_printed_lines(tmp_path):
    deck = clump_deck(fixes(), 0)
    lammps, ours = run_both(deck, tmp_path)
    wanted = [line for line in lammps.stdout.splitlines()
              if "rigid bodies with" in line or "max distance from body owner" in line
              or line.startswith("Fix rigid/small setup")]
    assert len(wanted) == 3
    got = [line for line in ours.screen.splitlines() if line in wanted]
    assert got == wanted
    assert any(line.startswith("  create bodies CPU = ") and line.endswith(" seconds")
               for line in ours.screen.splitlines())


def test_body_masses_reach_the_contacts(tmp_path):
    """The same scene with the clump spheres as plain nve/sphere grains gives other contact
    forces: the effective mass of a body atom is its body's mass (pair and wall)."""
    deck = clump_deck(fixes(), 0)
    ours = run_both(deck, tmp_path)[1]
    fix = ours.system.find_fix("r")
    masses = fix.body_mass_per_atom()
    atoms = ours.system.atoms
    for mol in (1, 2, 3):
        rows = atoms.molecule == mol
        assert np.all(masses[rows] == masses[rows][0])
        assert masses[rows][0] == pytest.approx(atoms.rmass[rows].sum(), rel=1e-15)
    assert masses[atoms.molecule == 0] == 0.0
    assert len(CLUMPS) == atoms.n


def vshape_deck(nsteps: int, cutoff: float = 3.5) -> str:
    """in.pour.2d.molecule's physics (2d Hertzian, walls, enforce2d, temp/sphere with
    dynamic/dof) on four V-shaped 5-sphere clumps made with create_atoms and set mol."""
    vshape = [(-2, 1), (-1, 0), (0, -1), (1, 0), (2, 1)]
    lines = ["dimension 2", "atom_style sphere", "atom_modify map array",
             "boundary f fm p", "newton off", f"comm_modify vel yes cutoff {cutoff}",
             "fix prop all property/atom mol ghost yes",
             "region reg block 0 30 0 20 -0.5 0.5 units box", "create_box 1 reg",
             "neighbor 0.2 bin", "neigh_modify delay 0"]
    centres = [(6.0, 4.0, 0.0), (12.0, 6.5, 0.6), (18.5, 3.0, -0.4), (24.0, 7.0, 2.0)]
    atom = 0
    for mol, (cx, cy, angle) in enumerate(centres, 1):
        c, s = np.cos(angle), np.sin(angle)
        for dx, dy in vshape:
            atom += 1
            x, y = cx + c * dx - s * dy, cy + s * dx + c * dy
            lines += [f"create_atoms 1 single {x:.15g} {y:.15g} 0 units box",
                      f"set atom {atom} mol {mol}"]
    lines += [
        "velocity all set 0.5 -1.0 0 units box",
        "pair_style gran/hertz/history 4000.0 NULL 100.0 NULL 0.5 0",
        "pair_coeff * *", "timestep 0.001",
        "fix 2 all gravity 1.0 spherical 0.0 -180.0",
        "fix xwalls all wall/gran hertz/history 4000.0 NULL 100.0 NULL 0 1 xplane 0 30",
        "fix ywalls all wall/gran hertz/history 4000.0 NULL 100.0 NULL 0 1 yplane 0 NULL",
        "fix 3 all rigid/small molecule",
        "fix 4 all enforce2d",
        "compute 1 all erotate/sphere", "compute Tsphere all temp/sphere",
        "thermo_style custom step atoms ke c_1 vol f_3",
        "thermo_modify lost ignore norm no temp Tsphere format float %.15g",
        "compute_modify Tsphere dynamic/dof yes", "thermo 250",
        f"dump d all custom 250 dump.atoms {DUMP_COLUMNS}",
        "dump_modify d format float %.17g",
        f"run {nsteps}"]
    return "\n".join(lines) + "\n"


def test_two_d_vshapes_with_enforce2d(tmp_path):
    lammps, ours = run_both(vshape_deck(1500), tmp_path)
    error, step, column = compare_dumps(lammps, ours)
    assert error == 0.0, (error, step, column)
    rows = thermo_tables(lammps.stdout)
    assert len(rows) == 7 and thermo_tables(ours.screen) == rows
    last = dump_frames(lammps.workdir / "dump.atoms")[1500]
    assert last[:, 2].min() < 1.0     # the clumps have landed on the floor


def test_body_extent_beyond_ghost_cutoff(tmp_path):
    deck = vshape_deck(10, cutoff=2.5)
    want = lammps_errors([deck], tmp_path / "lammps")[0]
    assert want.startswith("Rigid body extent 3.16")
    assert pylmp_error(deck, tmp_path / "pylmp") == want


INFILE = """# mol mass xcm ycm zcm ixx iyy izz ixy ixz iyz vx vy vz lx ly lz ix iy iz
2
2 4000.0 4.2 5.4 1.3 900.0 800.0 700.0 10.0 -20.0 5.0 -2.0 0.5 -1.0 100.0 -50.0 30.0 0 0 0
3   2600.0 6.6 5.2 1.25  300.0 1000.0 1000.0 0.0 0.0 0.0 -4.0 0.2 -0.5 0.0 0.0 0.0 0 0 0
"""


@pytest.mark.parametrize("rigid, files", [
    ("reinit no", {}), ("", {}), ("infile bodies.txt", {"bodies.txt": INFILE}),
], ids=["reinit-no", "reinit-yes", "infile"])
def test_second_run_reinit_and_infile(tmp_path, rigid, files):
    """Two runs: the bodies set up again from their atoms at the second (reinit yes), kept
    (reinit no), or read from a file once (infile: mass, centre of mass, inertia tensor,
    velocity, angular momentum and image flags of two of the three bodies)."""
    deck = clump_deck(fixes(rigid=rigid), 200, every=50)
    deck = deck.replace("run 200\n", "run 200\nrun 200\n")
    deck = deck.replace("run 200\nrun 200\n", "run 200\nrun 200\nwrite_restart end.restart\n")
    lammps, ours = run_both(deck, tmp_path, files)
    error, step, column = compare_dumps(lammps, ours)
    assert error == 0.0, (error, step, column)
    # with an infile LAMMPS writes the bodies beside the restart file, in the infile format
    rigid = lammps.workdir / "end.restart.rigid"
    assert rigid.exists() == bool(files)
    if files:
        assert (ours.workdir / "end.restart.rigid").read_text() == rigid.read_text()
    for text in ("Reading rigid body data", "WARNING: Gravity may not"):
        wanted = [line.split(" (src")[0] for line in lammps.stdout.splitlines()
                  if line.startswith(text)]
        assert [line.split(" (")[0] for line in ours.screen.splitlines()
                if line.startswith(text)] == wanted


def test_template_extent_and_gravity_warning(tmp_path):
    """With ``mol``, the template's extent counts in the printed maximum, fix gravity
    without the gravity keyword is warned about (in.rigid.gravity's template, no pour), and
    the temperature of no bodies is C++'s 0 * inf."""
    template = Path(__file__).parents[1] / "molecule" / "templates" / "molecule.data"
    deck = HEAD + f"""comm_modify cutoff 3
pair_style gran/hooke/history 4e5 NULL 1e2 NULL 0.5 0
pair_coeff * *
molecule mymol {template.name}
fix g all gravity 9.8 vector 0 0 -1
fix r all rigid/small molecule mol mymol
thermo_style custom step atoms f_r
run 2
"""
    lammps, ours = run_both(deck, tmp_path, {template.name: template.read_text()})
    rows = thermo_tables(lammps.stdout)    # no bodies yet: the fix's temperature is -nan
    assert rows[0]["f_r"] == "-nan" and thermo_tables(ours.screen) == rows

    def wanted(text, cut):
        return [line.split(cut)[0] for line in text.splitlines()
                if "rigid bodies with" in line or "max distance" in line
                or line.startswith("WARNING: Gravity")]

    assert len(wanted(lammps.stdout, " (src")) == 3
    assert wanted(ours.screen, " (") == wanted(lammps.stdout, " (src")


def test_deleted_clump_between_runs(tmp_path):
    """delete_atoms removes clump 3 (its owning atom with it) between two runs: its body is
    gone, the others go on as in LAMMPS."""
    deck = clump_deck(fixes(), 200, every=50)
    deck = deck.replace("run 200\n", "run 200\ndelete_atoms group fast compress no\nrun 200\n")
    lammps, ours = run_both(deck, tmp_path)
    frames_l = dump_frames(lammps.workdir / "dump.atoms")
    frames_p = dump_frames(ours.workdir / "dump.atoms")
    assert frames_l[400].shape[0] == 8
    error, step, column = compare_dumps(lammps, ours)
    assert error == 0.0, (error, step, column)
    assert ours.system.find_fix("r").bodies.n == 2
    assert frames_p.keys() == frames_l.keys()
