"""compute ID group count/type mode: how many atoms of the group have each type (mode atom, a
global vector of ntypes counts) (src/compute_count_type.cpp). The 22 Jul 2025 build does not
normalize the counts in thermo (thermo_modify norm yes), so they are intensive here. The
bond, angle, dihedral and improper modes count topology the atom styles pylmp models do not
have, so LAMMPS's 'no ... defined' errors are what they give."""

from __future__ import annotations

import numpy as np

from ...errors import LammpsError
from ...registry import style
from .common import LammpsCompute

# mode -> LAMMPS's message when there are no types of it (angle's says bond, as LAMMPS's does)
NO_TYPES = {"bond": "Compute count/type bond command with no bonds defined",
            "angle": "Compute count/type bond command with no angles defined",
            "dihedral": "Compute count/type dihedral command with no dihedrals defined",
            "improper": "Compute count/type improper command with no impropers defined"}


@style("compute", "count/type")
class ComputeCountType(LammpsCompute):
    vector_flag = True

    def settings(self, args):
        if len(args) != 1:
            raise LammpsError("Incorrect number of args for compute count/type command")
        mode = args[0]
        if mode != "atom":
            if mode in NO_TYPES:
                raise LammpsError(NO_TYPES[mode])
            raise LammpsError(f"Invalid compute count/type keyword {mode}")
        self.size_vector = self.system.atoms.ntypes

    def compute_vector(self) -> np.ndarray:
        system = self.system
        self.invoked_vector = system.ntimestep
        atoms = system.atoms
        chosen = (atoms.mask[: atoms.n] & self.groupbit) != 0
        counts = np.bincount(atoms.type[: atoms.n][chosen] - 1, minlength=self.size_vector)
        self.vector = counts[: self.size_vector].astype(np.float64)
        return self.vector
