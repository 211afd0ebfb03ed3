"""The per-atom inputs fix ave/atom and fix ave/chunk average (c_ID, c_ID[i], f_ID, f_ID[i],
v_name), checked with LAMMPS's messages (FixAveAtom::init, FixAveChunk::init), and the atom
attributes they and fix ave/histo read by name."""

from __future__ import annotations

import numpy as np

from ...errors import LammpsError
from ...output import values as variable_values
from ..peratom_source import check_peratom_columns

# attribute name -> (per-atom array, column)
ATOM_ATTRIBUTES = {"x": ("x", 0), "y": ("x", 1), "z": ("x", 2), "vx": ("v", 0),
                   "vy": ("v", 1), "vz": ("v", 2), "fx": ("f", 0), "fy": ("f", 1),
                   "fz": ("f", 2)}


def atom_attribute(atoms, name: str) -> np.ndarray:
    """The owned atoms' values of attribute ``name`` (x, y, z, vx, ..., fz)."""
    array, column = ATOM_ATTRIBUTES[name]
    return getattr(atoms, array)[: atoms.n, column]


def check_peratom_inputs(fix, style: str) -> None:
    """Each input of ``fix`` (its ``values``: kind, id, index) names a per-atom vector, an
    array column, or an atom-style variable that exists; ``style`` names the fix in messages
    (``ave/atom``)."""
    system = fix.system
    for v in fix.values:
        if v.kind in ("c", "f"):
            what = "compute" if v.kind == "c" else "fix"
            source = system.computes.get(v.id) if v.kind == "c" else system.find_fix(v.id)
            if source is None:
                raise LammpsError(f"{what.capitalize()} ID {v.id} for fix {style} does not "
                                  "exist")
            check_peratom_columns(source, f"Fix {style}", what, v.id, v.index)
            if v.kind == "f" and fix.nevery % getattr(source, "peratom_freq", 1):
                raise LammpsError(f"Fix {v.id} for fix {style} not computed at compatible "
                                  "time")
        elif v.kind == "v":
            if not variable_values.variable_exists(fix.lmp, v.id):
                raise LammpsError(f"Variable name {v.id} for fix {style} does not exist")
            if not variable_values.variable_is_atom_style(fix.lmp, v.id):
                raise LammpsError(f"Fix {style} variable {v.id} is not atom-style variable")


def sample_peratom_input(fix, value) -> np.ndarray:
    """This step's values of one c_/f_/v_ input of ``fix`` for its owned atoms."""
    system = fix.system
    if value.kind == "c":
        data = np.asarray(system.computes[value.id].compute_peratom(), dtype=np.float64)
    elif value.kind == "f":
        data = np.asarray(system.find_fix(value.id).compute_peratom(), dtype=np.float64)
    else:
        return fix.lmp.variables.compute_atom(value.id, fix.groupbit)
    return data[:, value.index - 1] if value.index else data
