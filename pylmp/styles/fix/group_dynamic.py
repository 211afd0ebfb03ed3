"""fix GROUP_ID parent GROUP keyword value ...: the internal fix behind ``group ID dynamic``
(src/fix_group.cpp). At setup and every ``every`` steps after the integrator moves the atoms
(post_integrate) it sets the dynamic group's bit on exactly the atoms of the parent group that
are inside the region, give the atom-style variable a non-zero value and hold a non-zero
custom per-atom property, clearing it on all the others."""

from __future__ import annotations

from ... import virial_steps
from ...errors import LammpsError
from ...hooks import POST_INTEGRATE
from ...numeric import inumeric
from ...registry import style
from ...system import mask_bit
from ..base import Fix

PREFIX = "GROUP_"   # the internal fix of dynamic group ID is GROUP_ID (src/group.cpp)


@style("fix", "GROUP")
class FixGroup(Fix):
    hooks = (POST_INTEGRATE,)
    dynamic_group_allow = True

    def settings(self, args):
        self.dgroup = self.id[len(PREFIX):]
        self.region_id = self.variable = self.property = None
        self.nevery = 1
        i = 0
        while i < len(args):
            key = args[i]
            if key not in ("region", "var", "property", "every"):
                raise LammpsError(f"Unknown keyword {key} in dynamic group command")
            if i + 2 > len(args):
                raise LammpsError(f"Illegal group dynamic {key} command: missing argument(s)")
            value = args[i + 1]
            if key == "region":
                if value not in self.system.regions:
                    raise LammpsError(
                        f"Region {value} for dynamic group {self.dgroup} does not exist")
                self.region_id = value
            elif key == "var":
                if not self.lmp.variables.exists(value):
                    raise LammpsError(
                        f"Variable '{value}' for dynamic group {self.dgroup} does not exist")
                self.variable = value
            elif key == "property":
                if self.system.atoms.custom.get(value, (False, 1))[1] != 0:
                    raise LammpsError(f"Custom per-atom vector {value} for dynamic group "
                                      f"{self.dgroup} does not exist")
                self.property = value
            else:
                self.nevery = inumeric(value)
                if self.nevery <= 0:
                    raise LammpsError(
                        f"Illegal every value {value} for dynamic group {self.dgroup}")
            i += 2

    def init(self) -> None:
        groups = self.system.groups
        if self.group in groups.dynamic:
            raise LammpsError(f"Dynamic group parent group {self.group} cannot be dynamic")
        if self.region_id is not None and self.region_id not in self.system.regions:
            raise LammpsError(
                f"Region {self.region_id} for dynamic group {self.dgroup} does not exist")
        variables = self.lmp.variables
        if self.variable is not None:
            if not variables.exists(self.variable):
                raise LammpsError(f"Variable '{self.variable}' for dynamic group "
                                  f"{self.dgroup} does not exist")
            if not variables.is_atom_style(self.variable):
                # LAMMPS's message leaves its placeholder unfilled
                raise LammpsError("Variable '{}' for dynamic group is of incompatible style")
        if self.property is not None and \
                self.system.atoms.custom.get(self.property, (False, 1))[1] != 0:
            raise LammpsError(f"Custom per-atom property vector {self.property} for dynamic "
                              f"group {self.dgroup} does not exist")
        self.gbit = mask_bit(groups.bit(self.dgroup))
        self.pbit = mask_bit(self.groupbit)

    def setup(self) -> None:
        self.set_group()

    def post_integrate(self) -> None:
        if self.system.ntimestep % self.nevery == 0:
            self.set_group()

    def set_group(self) -> None:
        """The dynamic group's bit: set on the selected atoms, cleared on the others."""
        system, atoms = self.system, self.system.atoms
        mask = atoms.mask[: atoms.n]
        inside = (mask & self.pbit) != 0
        if self.variable is not None:
            virial_steps.clearstep_compute(system)
            values = self.lmp.variables.compute_atom(self.variable, self.pbit)
            virial_steps.addstep_compute(system, system.ntimestep + self.nevery)
            inside &= values != 0.0
        if self.property is not None:
            inside &= atoms.custom_column(self.property) != 0
        if self.region_id is not None:
            region = system.regions[self.region_id]
            inside &= region.inside(atoms.x[: atoms.n])
        mask[inside] |= self.gbit
        mask[~inside] &= ~self.gbit
