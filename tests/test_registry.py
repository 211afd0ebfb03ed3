"""The registry imports a command's or style's module on first use by name: its text index of
the @command/@style decorators names every registered name (so no module is reachable only
through load_all), and a deck imports the modules of the styles it uses, not the others."""

import subprocess
import sys
from pathlib import Path

from pylmp import registry

REPO = Path(__file__).resolve().parents[1]


def test_the_index_names_exactly_what_the_modules_register():
    registry.load_all()
    registered = {("command", name) for name in registry.COMMANDS}
    registered |= {(kind, name) for kind, table in registry.STYLES.items() for name in table}
    assert set(registry._build_index()) == registered


def test_the_index_reads_literal_and_constant_names():
    source = 'NAME = "pylmp/accurate"\n'
    assert registry._literal(' "gran/hooke"', source) == "gran/hooke"
    assert registry._literal(" 'xyz'", source) == "xyz"
    assert registry._literal(" NAME", source) == "pylmp/accurate"
    assert registry._literal(" OTHER", source) is None
    assert registry._literal(' "a" + b', source) is None


DECK = """
comm_modify vel yes
region box block 0 4 0 4 0 4
create_box 1 box
create_atoms 1 single 1 1 1
pair_style gran/hooke 2000.0 NULL 50.0 NULL 0.5 0
pair_coeff * *
fix 1 all nve/sphere
run 0
"""

PROBE = f"""
import sys
from pylmp.api import lammps
L = lammps(cmdargs=["-log", "none", "-screen", "none"])
L.commands_string('''atom_style sphere{DECK}''')
print(" ".join(sorted(m for m in sys.modules if m.startswith("pylmp."))))
"""


def test_a_deck_imports_only_the_styles_it_uses():
    probe = subprocess.run([sys.executable, "-c", PROBE], cwd=REPO, capture_output=True,
                           text=True)
    assert probe.returncode == 0, probe.stderr[-3000:]
    modules = set(probe.stdout.split())
    assert {"pylmp.styles.pair.gran_hooke", "pylmp.styles.fix.nve_sphere",
            "pylmp.styles.region.block", "pylmp.commands.create_atoms"} <= modules
    assert not modules & {"pylmp.styles.dump.image", "pylmp.styles.fix.pour",
                          "pylmp.styles.pair.hybrid", "pylmp.styles.compute.chunk_atom",
                          "pylmp.commands.replicate", "pylmp.styles.run_style.accurate"}


def test_help_still_lists_every_style():
    shown = subprocess.run([sys.executable, "-m", "pylmp", "-h"], cwd=REPO,
                           capture_output=True, text=True)
    assert shown.returncode == 0, shown.stderr[-3000:]
    registry.load_all()
    listed = set(shown.stdout.split())
    for table in (registry.COMMANDS, *registry.STYLES.values()):
        assert set(table) <= listed


NO_KERNEL = """
import sys
from pylmp.api import lammps
L = lammps(cmdargs=["-log", "none", "-screen", "none", "-pk", "omp", "1"])
L.commands_string("atom_style sphere\\nvariable a equal 2*3\\nprint $a")
print("numba" in sys.modules)
"""


def test_numba_is_imported_only_when_a_kernel_is_needed():
    probe = subprocess.run([sys.executable, "-c", NO_KERNEL], cwd=REPO, capture_output=True,
                           text=True)
    assert probe.returncode == 0, probe.stderr[-3000:]
    assert probe.stdout.split() == ["False"]
