"""fix rigid against LAMMPS (src/RIGID/fix_rigid.cpp): clumps of spheres under gravity, with the
granular pair style and a wall, per-atom x, v, omega, f and the bodies' f_ID values."""

from __future__ import annotations

import numpy as np
import pytest
from error_decks import lammps_errors, pylmp_error
from fix_rigid_harness import (
    CLUMPS,
    COLLIDING,
    Clump,
    Deck,
    run_both,
    worst_dump_error,
    worst_thermo_error,
)
from shared_harness import run_deck

pytestmark = pytest.mark.lammps

TOL = 1e-10


def rigid_lines(text: str) -> list[str]:
    """The printed lines about rigid bodies, warnings without the place they name."""
    return [line.rsplit(" (", 1)[0] if line.startswith("WARNING") else line
            for line in text.splitlines() if "rigid" in line]


def assert_same(both):
    """Dumps and thermo within TOL scaled; the lines about rigid bodies as LAMMPS's."""
    assert rigid_lines(both.pylmp_run.screen) == rigid_lines(both.lammps_text)
    err, step, col = worst_dump_error(both)
    assert err <= TOL, f"dump: scaled error {err:.3g} at step {step} in {col}"
    err, col = worst_thermo_error(both)
    assert err <= TOL, f"thermo: scaled error {err:.3g} in {col}"


def test_group_bodies_fall(tmp_path):
    assert_same(run_both(Deck().text(), tmp_path))


@pytest.mark.parametrize("style", ["rigid", "rigid/nve"])
def test_colliding_bodies(style, tmp_path):
    """Three clumps thrown at each other and onto the wall: body-body and body-wall
    contacts with the bodies' masses in the effective mass, 500 steps."""
    deck = Deck(fix=f"{style} group 3 c1 c2 c3", clumps=COLLIDING, box=(7.0, 7.0, 8.0),
                nsteps=500, every=25)
    both = run_both(deck.text(), tmp_path)
    fx = both.lammps_frames[-1].columns.index("fx")
    touching = sum(bool(abs(frame.data[:, fx]).max() > 0.0) for frame in both.lammps_frames)
    assert touching > len(both.lammps_frames) // 2   # gravity alone has no x force
    assert_same(both)


FREE = (Clump((9.5, 5.0, 5.0), [((0.0, 0.0, 0.0), 1.0, 1.0), ((0.8, 0.1, 0.0), 1.0, 1.0),
                                 ((0.3, 0.7, 0.4), 0.8, 2.0)], v=(2.0, -0.3, 0.2),
              spin=(3.0, -1.0, 2.0)),)


def free_deck(style: str, keywords: str = "", **kw) -> Deck:
    """One tumbling body crossing the periodic x boundary, no forces."""
    return Deck(fix=f"{style} single {keywords}", clumps=FREE, pair=False, wall=False, gravity=None,
                boundary="p p p", nsteps=500, every=100, **kw)


@pytest.mark.parametrize("style", ["rigid", "rigid/nve"])
def test_free_body(style, tmp_path):
    """Three runs: the bodies set up again (reinit yes) after crossing the boundary, with
    image flags."""
    deck = free_deck(style, run=["run 130", "run 200", "run 170"])
    deck.every = 10
    assert_same(run_both(deck.text(), tmp_path))


SCENES = {
    # the bodies' x motion switched off, body 2 may not turn about z
    "force_torque_flags": Deck(fix="rigid group 3 c1 c2 c3 force 1*2 off on on "
                                   "torque 2 on on off force 3 on off on",
                               gravity="fix g all gravity 1.0 vector 1 0.5 -1", nsteps=250),
    # gravity on the centers of mass only (fix gravity disable)
    "gravity_keyword": Deck(fix="rigid group 3 c1 c2 c3 gravity g",
                            gravity="fix g all gravity 2.0 vector 0.3 0 -1 disable",
                            nsteps=250),
    "langevin": Deck(fix="rigid group 3 c1 c2 c3 langevin 0.5 1.5 0.7 4321", nsteps=250),
    "nve_langevin": Deck(fix="rigid/nve group 3 c1 c2 c3 langevin 1.0 1.0 2.0 87",
                         nsteps=250),
    "bodyforces_early": Deck(fix="rigid group 3 c1 c2 c3", after=[
        "fix_modify r bodyforces early"], nsteps=250),
    # the bodies' kinetic energies (compute ke/rigid, erotate/rigid)
    "body_energies": Deck(fix="rigid/nve group 3 c1 c2 c3", thermo=(
        "temp", "c_kr", "c_er", "v_kr"), nsteps=250, after=[
        "compute kr all ke/rigid r", "compute er c1 erotate/rigid r",
        "variable kr equal c_kr/2"]),
    # the constraint virial per atom (compute stress/atom), bodies in contact
    "stress_atom": Deck(fix="rigid group 3 c1 c2 c3", clumps=COLLIDING, box=(7.0, 7.0, 8.0),
                        nsteps=200, every=20, thermo=("temp", "press", "c_rs[1]", "c_rs[2]",
                                                      "c_rs[3]", "c_rs[4]", "c_rs[6]"),
                        after=["compute s all stress/atom NULL virial",
                               "compute rs all reduce sum c_s[1] c_s[2] c_s[3] c_s[4] c_s[5] "
                               "c_s[6]"]),
    # the constraint virial left out of the pressure
    "virial_no": Deck(fix="rigid/nve group 3 c1 c2 c3", after=["fix_modify r virial no"],
                      thermo=("temp", "press", "pxx", "pyz"), nsteps=100),
    "custom_variable": Deck(fix="rigid custom v_clump", before=[
        "variable clump atom 1+(id>=4)+(id>=8)"], nsteps=250),
    "custom_property": Deck(fix="rigid/nve custom i_clump", before=[
        "fix tags all property/atom i_clump", "set group c1 i_clump -4",
        "set group c2 i_clump 9", "set group c3 i_clump 2"], nsteps=250),
    # the box stretched under the bodies, their centers remapped with it
    "deform": Deck(fix="rigid group 3 c1 c2 c3", boundary="p p f", nsteps=200,
                   after=["fix d all deform 10 x erate 0.05 y trate -0.02 remap x"]),
    # velocity zero through the fix: the bodies' vcm, then their rotation
    "velocity_zero_rigid": Deck(fix="rigid/nve group 3 c1 c2 c3 reinit no", nsteps=100, run=[
        "run 100", "velocity all zero linear rigid r", "run 50",
        "velocity c2 zero angular rigid r", "run 50"]),
    # a second run with reinit no keeps the bodies; new velocities are not seen
    "reinit_no": Deck(fix="rigid group 3 c1 c2 c3 reinit no", nsteps=100, run=[
        "run 100", "velocity c1 set 0 0 0", "run 100"]),
    "reinit_yes": Deck(fix="rigid/nve group 3 c1 c2 c3 reinit yes", nsteps=100, run=[
        "run 100", "velocity c1 set 0.5 0 0", "set atom 1 omega 0 0 3", "run 100"]),
}


@pytest.mark.parametrize("name", list(SCENES))
def test_scene(name, tmp_path):
    assert_same(run_both(SCENES[name].text(), tmp_path))


POINTS = tuple(Clump(c.center, [(o, 0.0, d) for o, _, d in c.spheres], v=c.v) for c in CLUMPS)


def test_point_particle_bodies_temperature(tmp_path):
    """Bodies of point particles: compute temp's degrees of freedom without the ones the
    bodies remove (3N - 6 each), the pressure with the constraint virial."""
    deck = Deck(clumps=POINTS, pair=False, wall=False, thermo_temp=None,
                thermo=("temp", "ke", "press", "pxy", "f_r"), nsteps=200, every=20)
    assert_same(run_both(deck.text(), tmp_path))


def test_printed_lines(tmp_path):
    """The bodies line, the warning for a temperature group holding part of a body, the
    velocity command's for atoms in bodies once they are set up, as LAMMPS prints them."""
    deck = Deck(nsteps=10, every=10, pair=False, before=["group part id 1 2 5:12"],
                after=["compute tp part temp/sphere", "velocity c2 set 0 0 0",
                       "variable t equal c_tp"], thermo=("temp", "v_t"),
                run=["run 10", "velocity c3 set 0 0 0", "velocity c1 set 0 0 0", "run 10"])
    both = run_both(deck.text(), tmp_path)
    assert rigid_lines(both.pylmp_run.screen) == rigid_lines(both.lammps_text)
    notes = rigid_lines(both.lammps_text)
    assert any("portions of rigid bodies" in line for line in notes)
    assert sum("Changing velocities" in line for line in notes) == 2


def test_free_body_conserves_momenta_and_energy(tmp_path):
    """No force, no torque: the angular momentum stays what the atoms gave it (exactly for
    rigid, to round-off for rigid/nve, which carries the quaternion momentum), the
    kinetic energy 1/2 M v^2 + 1/2 w.L to 1e-9 (rigid) and 1e-7 (rigid/nve) over 500
    steps."""
    for style in ("rigid", "rigid/nve"):
        # reinit no: the second run keeps the bodies' state rather than recomputing it
        deck = free_deck(style, "reinit no", run=["run 0", "run 500"]).text()
        run = run_deck(deck, tmp_path / style.replace("/", "_"))
        assert run.error is None, run.error
        fix = run.system.find_fix("r")
        atoms = run.atoms
        m = atoms.rmass
        r = atoms.x - fix.xcm[0]
        # L about the center from the atoms' motion and the spheres' spin, at the end
        spin = 0.4 * (m * atoms.radius ** 2)[:, None] * atoms.omega
        atoms_l = (np.cross(r, m[:, None] * atoms.v).sum(axis=0) + spin.sum(axis=0))
        first = free_deck(style, "reinit no", run=["run 0"]).text()
        start = run_deck(first, tmp_path / (style.replace("/", "_") + "0")).system.find_fix("r")
        if style == "rigid":
            np.testing.assert_array_equal(fix.angmom, start.angmom)
        else:   # rigid/nve carries the conjugate quaternion momentum, angmom follows from it
            np.testing.assert_allclose(fix.angmom, start.angmom, rtol=1e-12)
        np.testing.assert_allclose(atoms_l, start.angmom[0], rtol=1e-9, atol=1e-12)
        np.testing.assert_array_equal(fix.vcm, start.vcm)

        def energy(f):
            return (0.5 * f.masstotal[0] * (f.vcm[0] @ f.vcm[0])
                    + 0.5 * (f.omega[0] @ f.angmom[0]))

        # Richardson's error is below 1e-9 here; NO_SQUISH's oscillates, bounded, near 1e-8
        tolerance = 1e-9 if style == "rigid" else 1e-7
        assert abs(energy(fix) - energy(start)) <= tolerance * energy(start)


def test_body_under_gravity_follows_the_parabola(tmp_path):
    """Gravity alone: the center falls as x0 + v0 t + g t^2 / 2 and its velocity is
    v0 + g t (velocity Verlet is exact for a constant force, up to round-off)."""
    g = np.array([0.4, -0.2, -1.0]) * 2.0 / np.linalg.norm([0.4, -0.2, -1.0])
    deck = Deck(fix="rigid/nve single", clumps=FREE, pair=False, wall=False, boundary="p p p",
                gravity="fix g all gravity 2.0 vector 0.4 -0.2 -1.0", nsteps=400, every=400,
                box=(10.0, 10.0, 200.0), run=["run 0", "run 400"])
    run = run_deck(deck.text(), tmp_path)
    assert run.error is None, run.error
    fix = run.system.find_fix("r")
    first = Deck(**{**deck.__dict__, "run": ["run 0"]})
    start = run_deck(first.text(), tmp_path / "start").system.find_fix("r")
    t = 400 * 0.005
    unwrapped = fix.xcm[0] + fix.imagebody[0] * 10.0 * np.array([1.0, 1.0, 20.0])
    np.testing.assert_allclose(unwrapped, start.xcm[0] + start.vcm[0] * t + 0.5 * g * t * t,
                               rtol=1e-12)
    np.testing.assert_allclose(fix.vcm[0], start.vcm[0] + g * t, rtol=1e-12, atol=1e-12)


MOLECULES = ["fix prop all property/atom mol ghost yes", "set group c1 mol 7",
             "set group c2 mol 2", "set group c3 mol 11"]


@pytest.mark.parametrize("style", ["rigid", "rigid/nve"])
def test_molecule_bodies(style, tmp_path):
    """bodystyle molecule: one body per molecule ID (7, 2, 11: bodies in ID order), no
    contacts within a molecule (neigh_modify exclude molecule/intra)."""
    deck = Deck(fix=f"{style} molecule", clumps=COLLIDING, box=(7.0, 7.0, 8.0), nsteps=300,
                every=30, before=MOLECULES, exclude="exclude molecule/intra all")
    assert_same(run_both(deck.text(), tmp_path))


# mass, center, inertia tensor (xx yy zz xy xz yz), vcm, angular momentum, image flags of two
# of the three bodies; the third is computed from its atoms
INFILE = """# two bodies
2
{first} 3.5 2.4 3.2 1.3  0.9 1.1 1.4 0.05 -0.02 0.01  0.5 0.1 -0.4  0.2 0.0 -0.3  0 0 0
{second} 7.0 3.2 3.0 3.6  2.0 2.5 1.5 0.0 0.1 0.0  0.0 0.1 -1.0  0.0 0.5 0.0  0 0 0
"""


@pytest.mark.parametrize("bodystyle, ids", [("group 3 c1 c2 c3", (1, 3)),
                                             ("molecule", (7, 11))])
def test_infile(bodystyle, ids, tmp_path):
    """infile: the listed bodies take mass, center, inertia, velocity and angular momentum
    from the file (IDs are body numbers, or molecule IDs for bodystyle molecule)."""
    deck = Deck(fix=f"rigid {bodystyle} infile bodies.txt", clumps=COLLIDING,
                box=(7.0, 7.0, 8.0), nsteps=200, every=20, before=MOLECULES)
    files = {"bodies.txt": INFILE.format(first=ids[0], second=ids[1])}
    both = run_both(deck.text(), tmp_path, files)
    assert_same(both)
    assert "Reading rigid body data for 2 bodies from file bodies.txt" in both.pylmp_run.screen


TWO_D = """units lj
atom_style sphere
atom_modify map array
dimension 2
boundary p f p
region box block 0 10 0 10 -0.5 0.5
create_box 1 box
comm_modify vel yes
create_atoms 1 single 2 2 0 units box
create_atoms 1 single 2.8 2.1 0 units box
create_atoms 1 single 2.4 2.7 0 units box
create_atoms 1 single 5 1.5 0 units box
create_atoms 1 single 5.9 1.5 0 units box
create_atoms 1 single 5.45 2.2 0 units box
create_atoms 1 single 5.45 0.9 0 units box
set atom 1*3 diameter 1.0
set atom 4*7 diameter 1.1
set atom 5 density 2.0
group c1 id 1:3
group c2 id 4:7
velocity c1 set 0.8 -0.5 0
velocity c2 set -0.6 -0.2 0
set atom 1 omega 0 0 2
pair_style gran/hooke/history 2000.0 NULL 50.0 NULL 0.5 1
pair_coeff * *
neigh_modify exclude group c1 c1 exclude group c2 c2
fix g all gravity 1.0 vector 0 -1 0
fix r all STYLE group 2 c1 c2
fix w all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 1 yplane 0.0 NULL
fix e all enforce2d
compute ts all temp/sphere
thermo_style custom step c_ts ke press f_r[1][1] f_r[1][2] f_r[2][4] f_r[2][12]
thermo_modify temp ts format float %.17g
thermo 50
dump d all custom 20 clumps.dump id x y z vx vy vz omegax omegay omegaz fx fy fz
dump_modify d format float %.17g sort id
run 400
"""


@pytest.mark.parametrize("style", ["rigid", "rigid/nve"])
def test_2d_bodies(style, tmp_path):
    """2d: bodies keep to the plane (no z force, only z torque), with fix enforce2d, contacts
    with each other and with a wall."""
    assert_same(run_both(TWO_D.replace("STYLE", style), tmp_path))


def test_2d_errors(tmp_path):
    fixes = ["rigid group 2 c1 c2 force 1 on on on", "rigid group 2 c1 c2 torque * on off on",
             "rigid/nve group 2 c1 c2 torque 2 off on off"]
    decks = [TWO_D.replace("STYLE group 2 c1 c2", fix) for fix in fixes]
    expected = lammps_errors(decks, tmp_path / "lammps")
    assert None not in expected
    got = [pylmp_error(deck, tmp_path / "pylmp" / str(k)) for k, deck in enumerate(decks)]
    assert got == expected


@pytest.mark.parametrize("bodystyle, ids", [("group 3 c1 c2 c3", (1, 3)),
                                             ("molecule", (7, 11))])
def test_restart_writes_the_bodies(bodystyle, ids, tmp_path):
    """With infile, write_restart writes FILE.rigid: the bodies in the infile format, their
    inertia tensor from the principal moments and axes (byte-identical to LAMMPS's); an
    infile of 0 bodies is read as none."""
    deck = Deck(fix=f"rigid {bodystyle} infile bodies.txt", clumps=COLLIDING,
                box=(7.0, 7.0, 8.0), nsteps=100, every=50, before=MOLECULES,
                run=["run 100", "write_restart state.restart", "unfix r", "fix r all rigid/nve "
                     f"{bodystyle} infile empty.txt", "run 50",
                     "write_restart later.restart"])
    files = {"bodies.txt": INFILE.format(first=ids[0], second=ids[1]),
             "empty.txt": "# no bodies\n0\n"}
    both = run_both(deck.text(), tmp_path, files)
    assert_same(both)
    for name in ("state.restart.rigid", "later.restart.rigid"):
        text = (tmp_path / "lammps" / name).read_text()
        assert (tmp_path / "pylmp" / name).read_text() == text


BLOCK = """units lj
atom_style sphere
atom_modify map array sort 100 1.0
boundary p p f
comm_modify vel yes
lattice sc 1.0 origin 0.5 0.5 0.5
region box block 0 6 0 6 0 12
create_box 1 box
region bedreg block 0 6 0 6 0 3
region blockreg block 1.1 4.1 1.1 4.1 5 8
create_atoms 1 region bedreg
create_atoms 1 region blockreg
set group all diameter 0.95
group block region blockreg
group bed region bedreg
set group block density 3.0
velocity bed create 0.3 4928 loop geom
velocity block set 0.1 0.0 -1.0
set group block omega 0 0.5 0
pair_style gran/hooke/history 2000.0 NULL 50.0 NULL 0.5 1
pair_coeff * *
neigh_modify exclude group block block
fix g all gravity 1.0 vector 0 0 -1
fix n bed nve/sphere
fix r block STYLE single
fix w all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 1 zplane 0.0 NULL
compute ts all temp/sphere
thermo_style custom step c_ts ke press f_r[1][3] f_r[1][6] f_r[1][9] f_r[1][10]
thermo_modify temp ts norm no format float %.17g
thermo 50
dump d all custom 50 clumps.dump id x y z vx vy vz omegax omegay omegaz fx fy fz
dump_modify d format float %.17g sort id
run 400
"""


@pytest.mark.parametrize("style", ["rigid", "rigid/nve"])
def test_block_falls_into_a_bed(style, tmp_path):
    """A 3x3x3 block of spheres as one body dropped onto a bed of free grains (fix
    nve/sphere): contacts between the body and grains moving on their own; the atoms sorted
    every 100 steps, body and free atoms mixed."""
    both = run_both(BLOCK.replace("STYLE", style), tmp_path)
    assert float(both.lammps_thermo[-1]["f_r[1][3]"]) < 4.0   # it came to rest in the bed
    assert_same(both)


POUR_ONTO_BLOCK = (BLOCK.replace("run 400", "run 600")
                   .replace("fix n bed nve/sphere", "\n".join([
                       "region pourreg block 0.5 5.5 0.5 5.5 9 11.5 units box",
                       "group new empty",
                       "fix p new pour 40 1 4767 region pourreg diam one 0.9 vel -0.1 0.1 "
                       "-0.1 0.1 -0.5",
                       "fix n2 new nve/sphere", "fix n bed nve/sphere"]))
                   .replace("compute ts all temp/sphere",
                            "compute ts all temp/sphere\ncompute_modify ts dynamic/dof yes")
                   .replace("dump d all custom 50", "dump d all custom 100"))


def test_grains_poured_onto_a_falling_block(tmp_path):
    """fix pour adds free grains while a body falls: the new atoms belong to no body."""
    both = run_both(POUR_ONTO_BLOCK.replace("STYLE", "rigid"), tmp_path)
    assert len(both.lammps_frames[-1].data) == 135 + 40
    assert_same(both)
