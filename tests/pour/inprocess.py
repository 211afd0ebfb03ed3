"""fix pour in-process: the setup commands of a deck run through pylmp's command registry,
then the fix's own hooks driven step by step as Verlet would call them. A deck with no time
integration keeps every atom where it was inserted, so LAMMPS's dump of the same deck shows the
insertions exactly as fix pour made them."""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np
from shared_harness import first_error_line, run_deck

from pylmp.compare.diff import read_dump
from pylmp.compare.engines import run_lammps
from pylmp.errors import LammpsError
from pylmp.output.log import Output
from pylmp.registry import load_all, lookup_command
from pylmp.system import System

DUMP_COLUMNS = "id type x y z vx vy vz radius mass"
# commands the insertion does not depend on (no forces act in these decks)
SKIPPED = ("pair_style", "pair_coeff", "neighbor", "neigh_modify", "comm_modify", "newton",
           "thermo", "thermo_style", "thermo_modify", "compute", "compute_modify")


class Setup:
    """A stand-in interpreter: a System, an Output capturing text, the command registry."""

    def __init__(self):
        load_all()
        self.screen = io.StringIO()
        self.out = Output(screen=self.screen)
        self.system = System()

    def execute(self, line: str) -> None:
        words = line.split("#", 1)[0].split()
        if words and words[0] not in SKIPPED:
            lookup_command(words[0])(self, words[1:])

    def text(self) -> str:
        return self.screen.getvalue()


def pylmp_pour(setup_lines: list[str], nsteps: int, runs: tuple[int, ...] = ()) -> Setup:
    """Run the setup lines, then ``nsteps`` steps of fix pour's hooks (split into the run
    lengths ``runs`` if given, each run with its own init and setup_pre_exchange)."""
    lmp = Setup()
    for line in setup_lines:
        lmp.execute(line)
    pour = next(f for f in lmp.system.fixes if f.style_name == "pour")
    for length in runs or (nsteps,):
        pour.init()
        pour.setup_pre_exchange()
        for _ in range(length):
            lmp.system.ntimestep += 1
            pour.pre_exchange()
    return lmp


def lammps_pour(setup_lines: list[str], nsteps: int, workdir: Path, runs: tuple[int, ...] = ()):
    """LAMMPS's dump of the last step and its log."""
    deck = list(setup_lines) + [
        f"dump d all custom {nsteps} pour.dump {DUMP_COLUMNS}",
        "dump_modify d format float %.17g sort id",
    ] + [f"run {n}" for n in (runs or (nsteps,))]
    result = run_lammps("\n".join(deck) + "\n", workdir)
    if result.returncode != 0:
        raise AssertionError("LAMMPS failed:\n" + result.stdout[-3000:])
    frames = read_dump(workdir / "pour.dump")
    return frames[-1], result.log


def atom_table(system: System) -> np.ndarray:
    """The dump columns of pylmp's atoms, rows by id."""
    a = system.atoms
    table = np.column_stack([a.id, a.type, a.x, a.v, a.radius, a.rmass]).astype(float)
    return table[np.argsort(a.id, kind="stable")]


def lammps_error(setup_lines: list[str], workdir: Path) -> str:
    """LAMMPS's ERROR message for the deck followed by ``run 0``."""
    result = run_lammps("\n".join(list(setup_lines) + ["run 0"]) + "\n", workdir)
    message = first_error_line(result.stdout)
    if message is None:
        raise AssertionError("LAMMPS accepted the deck")
    return message


def pylmp_error(setup_lines: list[str]) -> str:
    """pylmp's error message for the same deck (the whole interpreter) and the run's init."""
    ran = run_deck(setup_lines)
    if ran.error is not None:
        return ran.error
    try:
        for fix in ran.system.fixes:
            fix.init()
    except LammpsError as err:
        return err.message
    raise AssertionError("pylmp accepted the deck")
