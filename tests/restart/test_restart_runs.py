"""Restart files in both directions, against LAMMPS.

One deck pours grains onto a wall (so pair contacts and wall contacts carry shear history),
writing periodic restart files (``restart N mid.*``, then ``restart N a b`` toggling as well,
then ``restart 0``), a final ``write_restart`` and a multi-file ``write_restart split.%``, then tilts
gravity into chute flow and runs on. Every file pylmp writes is byte-identical to LAMMPS's; a
chute run continued from the final file prints the same thermo, digit for digit, whichever
engine wrote the file and whichever reads it; and it prints the same thermo as the deck's own
uninterrupted second run (LAMMPS does the same: a run continued from a file written between
runs repeats the next run exactly)."""

import pytest

from pylmp.compare.engines import run_lammps, run_pylmp

pytestmark = pytest.mark.lammps

SETTINGS = """neighbor	0.2 bin
neigh_modify	delay 0
timestep	0.001
"""

FIXES = """fix		1 all nve/sphere
fix		zlower all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 0 zplane 0.0 2000.0
compute		1 all erotate/sphere
thermo_style	custom step atoms ke c_1 vol
thermo		50
thermo_modify	lost ignore norm no format float %20.15g
compute_modify	thermo_temp dynamic/dof yes
"""

POUR = ("""atom_style	sphere
boundary	p p fm
newton		off
comm_modify	vel yes
region		reg block -5 5 -5 5 -0.5 12 units box
create_box	1 reg
""" + SETTINGS + """pair_style      gran/hooke/history 2000.0 NULL 50.0 NULL 0.5 0
pair_coeff	* *
fix		2 all gravity 1.0 spherical 0.0 -180.0
""" + FIXES + """region		slab block -4.5 4.5 -4.5 4.5 6.0 11.0 units box
fix		ins all pour 60 1 5189 vol 0.25 50 diam range 0.8 1.0 region slab
restart		1000 mid.*.restart
run		2000
restart		400 toggle.a toggle.b
run		1000
restart		0
write_restart	end.restart
write_restart	split.%.restart
unfix		ins
fix		2 all gravity 1.0 chute 26.0
run		300
""")

# newton pair is not restored from a file (newton bond is: the file's "off" stays unchanged)
CONTINUE = ("read_restart	{file}\nnewton		off\n" + SETTINGS + "fix		2 all gravity 1.0 chute 26.0\n"
            + FIXES + "run		300\n")

FILES = ["mid.1000.restart", "mid.2000.restart", "mid.3000.restart", "toggle.a", "toggle.b", "end.restart",
         "split.base.restart", "split.0.restart"]


def _ok(run):
    assert run.returncode == 0, run.stdout[-2000:]
    return run


@pytest.fixture(scope="module")
def pour(tmp_path_factory):
    root = tmp_path_factory.mktemp("restart_runs")
    return root, _ok(run_lammps(POUR, root / "lammps")), _ok(run_pylmp(POUR, root / "pylmp"))


def test_files_byte_identical(pour):
    root, _, _ = pour
    for name in FILES:
        ours = (root / "pylmp" / name).read_bytes()
        theirs = (root / "lammps" / name).read_bytes()
        assert ours == theirs, f"{name} differs from LAMMPS's"
    # the same files and no others: mid.* every 1000 steps through both runs (a second
    # restart command with two files adds the toggling pair, a at 2400, b at 2800), nothing
    # after 'restart 0'
    def written(engine):
        return sorted(p.name for p in (root / engine).iterdir()
                      if "restart" in p.name or p.name.startswith("toggle"))

    assert written("pylmp") == written("lammps") == sorted(FILES)


def test_history_is_in_the_file(pour):
    """The pour has touching pairs and wall contacts by its end: the file's shear history is
    not empty (else the continuation tests below would prove little)."""
    import io

    from pylmp.interpreter import Interpreter
    from pylmp.output.log import Output

    lmp = Interpreter(output=Output(screen=io.StringIO()))
    lmp.command(f"read_restart {pour[0] / 'lammps' / 'end.restart'}")
    records = {r[0]: r for r in lmp.system.restart_pending.peratom_records}
    assert records["NEIGH_HISTORY_HH0"][2] > 2      # some atom has touching partners
    extra = lmp.system.atoms.extra["restart:extra"][: lmp.system.atoms.n]
    # wall/gran's block follows the history block: its shear values are not all zero
    from pylmp.restart.state import unpack_fixed
    assert abs(unpack_fixed(extra, 1, 3)).max() > 0.0


@pytest.mark.parametrize("writer", ["lammps", "pylmp"])
def test_continuation_both_directions(pour, writer):
    root, lammps_run, pylmp_run = pour
    source = root / writer / "end.restart"
    deck = CONTINUE.format(file="end.restart")
    ref = _ok(run_lammps(deck, root / f"ref_{writer}", files=[source]))
    got = _ok(run_pylmp(deck, root / f"got_{writer}", files=[source]))
    assert got.thermo() == ref.thermo()
    # ... and both repeat the pour deck's own last run, step for step
    assert ref.thermo() == lammps_run.thermo()[-7:]
    assert got.thermo() == pylmp_run.thermo()[-7:]
    # the printed read_restart and fix-restore lines are LAMMPS's
    for text in ("  restoring pair style gran/hooke/history from restart",
                 ("Resetting peratom fix info from restart file:\n"
                  "  fix style: wall/gran, fix ID: zlower"),
                 ("Resetting peratom fix info from restart file:\n"
                  "  fix style: NEIGH_HISTORY, fix ID: NEIGH_HISTORY_HH0"),
                 "All restart file peratom fix info was re-assigned"):
        assert text in ref.stdout and text in got.stdout


def test_multifile_and_star(pour):
    """split.% (a base file and one per-proc file) reads back to the same state as end.restart,
    and mid.* picks the largest step, mid.3000."""
    import io
    import os

    from pylmp.interpreter import Interpreter
    from pylmp.output.log import Output

    def read(spec):
        lmp = Interpreter(output=Output(screen=io.StringIO()))
        cwd = os.getcwd()
        os.chdir(pour[0] / "lammps")
        try:
            lmp.command(f"read_restart {spec}")
        finally:
            os.chdir(cwd)
        return lmp.system

    whole, split, star = read("end.restart"), read("split.%.restart"), read("mid.*.restart")
    for name in ("id", "x", "v", "omega", "radius", "rmass", "image", "mask"):
        assert (getattr(split.atoms, name) == getattr(whole.atoms, name)).all(), name
    assert (split.atoms.extra["restart:extra"] == whole.atoms.extra["restart:extra"]).all()
    assert star.ntimestep == 3000 and split.ntimestep == 3000


def test_continuation_from_mid_run_file(pour):
    """mid.1000 was written inside a run (shear history alive, pour fix defined): both engines
    continue from it alike. (Neither repeats the uninterrupted run from there: the continued
    run has a setup, whose force pass does not advance the shear, and fix pour keeps no
    restart state; LAMMPS itself differs from its own uninterrupted run.)"""
    root = pour[0]
    source = root / "lammps" / "mid.1000.restart"
    deck = CONTINUE.format(file="mid.1000.restart").replace("run		300", "run		200")
    ref = _ok(run_lammps(deck, root / "mid_ref", files=[source]))
    got = _ok(run_pylmp(deck, root / "mid_got", files=[source]))
    assert got.thermo() == ref.thermo()
