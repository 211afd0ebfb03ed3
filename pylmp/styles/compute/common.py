"""What the compute styles share: LAMMPS's Compute defaults (extra/dof, dynamic/dof, the
step each result was last computed on), the per-atom mass they weigh velocities by and the
group mass of the center-of-mass computes."""

from __future__ import annotations

import numpy as np

from ...errors import LammpsError
from ...group_motion import group_mass
from ..base import Compute


class LammpsCompute(Compute):
    """Compute with the state LAMMPS's Compute constructor gives every compute. A style's
    ``settings`` reads the arguments after its name; the default is LAMMPS's for a style that
    takes none: any is an error (``illegal_command``, "Illegal compute <style> command"
    unless the style words it otherwise), then ``requires_sphere``'s atom style check."""

    illegal_command = ""
    requires_sphere = False
    scalar = 0.0

    def __init__(self, lmp, compute_id, group, args):
        # before the base constructor, which ends by reading the style's settings
        self.extra_dof = float(lmp.system.dimension)     # compute_modify extra/dof
        self.dynamic_user = False                        # compute_modify dynamic/dof
        self.invoked_scalar = -1
        self.invoked_vector = -1
        self.invoked_peratom = -1
        self.invoked_array = -1
        super().__init__(lmp, compute_id, group, args)

    def settings(self, args):
        if args:
            raise LammpsError(self.illegal_command or f"Illegal compute {self.style_name} command")
        if self.requires_sphere:
            self.require_sphere(f"Compute {self.style_name} requires atom style sphere")

    def init(self) -> None:
        """Modify::init: a new run computes everything afresh."""
        self.invoked_scalar = self.invoked_vector = self.invoked_peratom = -1
        self.invoked_array = -1

    def setup(self) -> None:
        """Modify::setup at each run's setup, before the fixes' setup."""

    def modify_param(self, words: list[str]) -> int:
        """A style's own compute_modify keyword: the number of words used, 0 if not one."""
        return 0


class GroupMassAtInit:
    """Mixin of the computes that divide by the group's mass (com, gyration, temp/com): LAMMPS
    takes it at each run's init, so atoms added during a run enter their sums but not the mass
    until the next run; ``refresh_mass`` takes it afresh where a call finds the group dynamic."""

    masstotal = 0.0

    def init(self) -> None:
        super().init()
        self.masstotal = group_mass(self.system, self.groupbit)

    def refresh_mass(self, dynamic: bool) -> None:
        if dynamic:
            self.masstotal = group_mass(self.system, self.groupbit)


def per_atom_mass(system) -> np.ndarray:
    """The mass of each atom: pylmp models atom_style sphere, whose mass is per atom (rmass)."""
    return system.atoms.rmass


def degrees_of_freedom_of_fixes(system, groupbit: int) -> float:
    """Compute::adjust_dof_fix: the degrees of freedom fixes remove from a group."""
    total = 0.0
    for fix in system.fixes:
        dof = getattr(fix, "dof", None)
        if callable(dof):
            total += dof(groupbit)
    return total
