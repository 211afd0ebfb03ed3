"""compute ID group stress/atom temp-ID [ke] [pair] [bond] [angle] [dihedral] [improper]
[kspace] [fix] [virial]: each atom's symmetric stress tensor times its volume, xx yy zz xy xz yz
(src/compute_stress_atom.cpp, 22 Jul 2025), in pressure*volume units: -(m v v + W_i) nktv2p.

W_i is the pair's per-atom virial (half of each contact's r_ij F_ij to each of its atoms, tallied
by the pair kernel only on the steps this compute is due, pylmp.virial_steps), with the ghost
atoms' halves added to their owners under newton on, plus the per-atom virial of fixes that
have one and ``fix_modify virial yes`` (fix wall/gran has none in LAMMPS either). Without a
temperature compute (NULL) the kinetic term uses the full velocities. pylmp models no bonds or
kspace, so those keywords contribute nothing, as in LAMMPS without them."""

from __future__ import annotations

import numpy as np

from ...errors import LammpsError
from ...registry import style
from ...virial_steps import StepList
from .common import LammpsCompute, per_atom_mass
from .pressure import virial_terms

_TERMS = ("ke", "pair", "bond", "angle", "dihedral", "improper", "kspace", "fix", "virial")


@style("compute", "stress/atom")
class ComputeStressAtom(StepList, LammpsCompute):
    peratom_flag = True
    size_peratom_cols = 6
    pressatomflag = True

    def __init__(self, lmp, compute_id, group, args):
        StepList.__init__(self)
        LammpsCompute.__init__(self, lmp, compute_id, group, args)

    def settings(self, args):
        if not args:
            raise LammpsError("Illegal compute stress/atom command")
        self.id_temp = None if args[0] == "NULL" else args[0]
        if self.id_temp is not None:
            temperature = self.system.computes.get(self.id_temp)
            if temperature is None:
                raise LammpsError("Could not find compute stress/atom temperature compute "
                                  f"{self.id_temp}")
            if not temperature.tempflag:
                raise LammpsError(f"Compute stress/atom compute {self.id_temp} does not "
                                  "compute temperature")
        for word in args[1:]:
            if word not in _TERMS:
                raise LammpsError("Illegal compute stress/atom command")
        self.keflag, self.pairflag, self.fixflag = virial_terms(args[1:])
        self.temperature = None
        self.biased = False
        self.stress = np.zeros((0, 6))

    def init(self) -> None:
        super().init()
        temperature = None
        if self.id_temp is not None:
            temperature = self.system.computes.get(self.id_temp)
            if temperature is None:
                raise LammpsError("Could not find compute stress/atom temperature compute "
                                  f"{self.id_temp}")
        self.temperature = temperature
        self.biased = bool(temperature is not None and getattr(temperature, "tempbias", 0))

    def compute_peratom(self) -> np.ndarray:
        system = self.system
        step = system.ntimestep
        if self.invoked_flag and self.invoked_peratom == step:
            return self.stress   # once per output, as LAMMPS's callers check invoked_flag
        self.invoked_peratom = step
        self.invoked_flag = True
        if system.vflag_atom != step:
            raise LammpsError("Per-atom virial was not tallied on needed timestep")
        atoms = system.atoms
        nlocal = atoms.n
        pair = system.pair
        vatom = pair.vatom if (self.pairflag and pair is not None) else None
        nlist = self.lmp.neighbor.list if vatom is not None else None
        stress = np.zeros((nlocal if vatom is None else len(vatom), 6))
        if vatom is not None:
            stress += vatom
        if self.fixflag:
            for fix in system.fixes:
                fix_vatom = getattr(fix, "vatom", None)
                if (getattr(fix, "virial_peratom_flag", False)
                        and getattr(fix, "thermo_virial", False) and fix_vatom is not None):
                    stress[:nlocal] += fix_vatom[:nlocal]
        if nlist is not None and nlist.newton:
            # Comm::reverse_comm of the 6 columns, as the forces' (engine.neighbor_kernels.reverse)
            diagonal = np.ascontiguousarray(stress[:, :3])
            offdiagonal = np.ascontiguousarray(stress[:, 3:])
            nlist.reverse(diagonal, offdiagonal)
            stress[:, :3] = diagonal
            stress[:, 3:] = offdiagonal
        stress = stress[:nlocal]
        ingroup = (atoms.mask & self.groupbit) != 0
        stress[~ingroup] = 0.0
        if self.keflag:
            v = atoms.v
            if self.biased:
                # the temperature's bias, removed from and restored to each atom in place
                # (remove_bias / restore_bias: v - b + b, rounding included)
                temperature = self.temperature
                if temperature.invoked_scalar != step:
                    temperature.compute_scalar()
                bias = temperature.velocity_bias()
                v[ingroup] -= bias[ingroup]
            onemass = system.units.mvv2e * per_atom_mass(system)
            for k, (a, b) in enumerate(((0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2))):
                stress[ingroup, k] += (onemass * v[:, a] * v[:, b])[ingroup]
            if self.biased:
                v[ingroup] += bias[ingroup]
        stress[ingroup] *= -system.units.nktv2p
        self.stress = stress
        return stress
