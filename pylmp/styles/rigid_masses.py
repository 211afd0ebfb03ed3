"""The masses granular contacts use for atoms of rigid bodies (src/GRANULAR/pair_gran_*.cpp,
src/GRANULAR/fix_wall_gran.cpp): an atom in a body of a rigid fix (the first fix with
``rigid_flag``) counts with its body's mass, LAMMPS's ``mass_rigid`` from the fix's
extract("body") and extract("masstotal"). Without a rigid fix the atoms' own rmass is used
as it is, at no cost."""

from __future__ import annotations

import numpy as np


def find_rigid_fix(system):
    """The fix a granular style takes body masses from (init_style), or None."""
    return next((fix for fix in system.fixes if getattr(fix, "rigid_flag", False)), None)


def atom_masses(fix_rigid, rmass: np.ndarray) -> np.ndarray:
    """rmass with each body atom's entry replaced by its body's mass."""
    body_mass = fix_rigid.body_mass_per_atom()
    return np.where(body_mass > 0.0, body_mass, rmass)


def list_masses(fix_rigid, nlist, owners) -> np.ndarray:
    """The same for a neighbor list's rows (owned atoms, then ghosts), computed once per list
    as LAMMPS refreshes mass_rigid on reneighboring steps (neighbor->ago == 0)."""
    master = getattr(nlist, "master", nlist)
    cached = getattr(master, "rigid_contact_rmass", None)
    if cached is not None:
        return cached
    n = master.nlocal
    body_mass = fix_rigid.body_mass_per_atom()
    rows = np.concatenate([np.arange(n), owners(master.src, n)])
    masses = np.where(body_mass[rows] > 0.0, body_mass[rows], master.rmass)
    master.rigid_contact_rmass = masses
    return masses
