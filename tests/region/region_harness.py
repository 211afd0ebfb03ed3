"""Helpers for the region tests: pylmp regions built in-process, and a LAMMPS-side probe of
Region::surface through fix wall/region (harmonic), whose per-atom force is
sum over contacts of 2 eps (rc - r) delta / r, so forces reveal every contact's r and delta."""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np
from setup_harness import lammps_runs

from pylmp.interpreter import Interpreter
from pylmp.output.log import Output

BOX = "units lj\natom_style sphere\nregion box block 0 10 0 10 0 10\ncreate_box 1 box\n"
EPS, CUTOFF = 1.0, 1.5


def pylmp_with(commands: str):
    """A pylmp interpreter after running ``commands``."""
    lmp = Interpreter(output=Output(screen=io.StringIO()))
    lmp.commands_string(commands)
    return lmp


def wall_region_forces(region, x: np.ndarray, eps: float = EPS, cutoff: float = CUTOFF):
    """The force fix wall/region harmonic puts on each point, from pylmp's contacts."""
    contacts = region.surface(x, cutoff)
    fwall = 2.0 * eps * (cutoff - contacts.r)
    f = np.zeros_like(x)
    np.add.at(f, contacts.atom, (fwall / contacts.r)[:, None] * contacts.delta)
    return f, contacts


WALL_REGION = f"fix w all wall/region R harmonic {EPS} 1.0 {CUTOFF}\n"


def lammps_wall_forces(cases: dict[str, tuple[str, np.ndarray, int]], root: Path,
                       fix: str = WALL_REGION, atoms_setup: str = ""):
    """Per case (setup commands defining region R, points, steps): LAMMPS's forces from
    ``fix`` (default: fix wall/region R harmonic) after ``run steps``, rows in point order (or
    LAMMPS's error message). ``atoms_setup`` runs after the atoms are created."""
    decks = {}
    for name, (setup, points, steps) in cases.items():
        atoms = "".join(f"create_atoms 1 single {float(p[0])!r} {float(p[1])!r} "
                        f"{float(p[2])!r} units box\n" for p in points)
        decks[name] = (BOX + setup + atoms + atoms_setup + fix
                       + f"dump d all custom {max(steps, 1)} {{dir}}/f.dump id fx fy fz\n"
                       "dump_modify d sort id format float %.17g\n"
                       f"run {steps}\n")
    results = lammps_runs(decks, root)
    out = {}
    for name, result in results.items():
        if result.error is not None:
            out[name] = result.error
            continue
        lines = (result.workdir / "f.dump").read_text().splitlines()
        last = max(i for i, ln in enumerate(lines) if ln.startswith("ITEM: ATOMS"))
        n = len(cases[name][1])
        rows = np.array([[float(w) for w in ln.split()] for ln in lines[last + 1:last + 1 + n]])
        out[name] = rows[:, 1:]
    return out
