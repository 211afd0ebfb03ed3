"""fix spring tether K x y z R0 | couple group2 K x y z R0: a spring on the group's center of
mass, to a fixed point (tether) or to the center of mass of a second group at offset x y z
(couple), with rest length R0; NULL drops a dimension (src/fix_spring.cpp, 22 Jul 2025). The
force is shared out over a group's atoms by mass. Scalar: the spring energy (thermo pe with
``fix_modify energy yes``); vector: the spring force on the group and its signed magnitude.
The groups' masses are taken at each run's init, as LAMMPS takes them."""

from __future__ import annotations

import math

import numpy as np

from ...arguments import missing
from ...engine.body_forces import mass_weighted_force
from ...errors import LammpsError
from ...group_motion import group_center_of_mass, group_mass
from ...numeric import numeric
from ...registry import style
from .potential import PotentialFix

SMALL = 1.0e-10


@style("fix", "spring")
class FixSpring(PotentialFix):
    dynamic_group_allow = True
    """Its vector: the spring's force on the group (x, y, z), then that force's magnitude,
    negative while the spring is compressed."""

    vector_flag = True
    size_vector = 4
    extvector = True

    def settings(self, args):
        if len(args) < 6:
            raise missing("fix spring")
        mode = args[0]
        self.group2 = None
        if mode == "tether":
            if len(args) != 6:
                raise LammpsError("Incorrect number of arguments for tether mode")
            values = args[1:]
        elif mode == "couple":
            if len(args) != 7:
                raise LammpsError("Incorrect number of arguments for couple mode")
            self.group2 = args[1]
            if self.system.groups.find(self.group2) < 0:
                raise LammpsError(
                    f"Could not find fix spring couple second group ID {self.group2}")
            if self.group2 == self.group:
                raise LammpsError("The two groups cannot be the same in fix spring couple")
            values = args[2:]
        else:
            raise LammpsError(f"Unknown fix spring keyword {mode}")
        self.k_spring = numeric(values[0])
        self.flags = np.array([w != "NULL" for w in values[1:4]])
        self.center = np.array([0.0 if w == "NULL" else numeric(w) for w in values[1:4]])
        self.r0 = numeric(values[4])
        if self.r0 < 0.0:
            raise LammpsError("R0 < 0 for fix spring command")
        self.ftotal = np.zeros(4)
        self.espring = 0.0

    def init(self) -> None:
        groups = self.system.groups
        if self.group2 is not None:
            if groups.find(self.group2) < 0:
                raise LammpsError(
                    f"Could not find fix spring couple second group ID {self.group2}")
            self.group2bit = groups.bit(self.group2)
            self.masstotal2 = group_mass(self.system, self.group2bit)
        self.masstotal = group_mass(self.system, self.groupbit)

    def setup(self) -> None:
        self.post_force()

    def post_force(self) -> None:
        system = self.system
        xcm = group_center_of_mass(system, self.groupbit, self.masstotal)
        if self.group2 is None:
            d = xcm - self.center
        else:
            xcm2 = group_center_of_mass(system, self.group2bit, self.masstotal2)
            d = xcm2 - xcm - self.center
        d = np.where(self.flags, d, 0.0)
        r = max(math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]), SMALL)
        dr = r - self.r0
        force = np.array([self.k_spring * d[k] * dr / r for k in range(3)])
        sign = -1.0 if self.group2 is None else 1.0
        self.ftotal[:3] = sign * force
        magnitude = math.sqrt(force[0] * force[0] + force[1] * force[1] + force[2] * force[2])
        self.ftotal[3] = -magnitude if dr < 0.0 else magnitude
        self.espring = 0.5 * self.k_spring * dr * dr
        a = system.atoms
        n = a.n
        mask = a.mask[:n]
        in1 = (mask & self.groupbit) != 0
        share1 = force / self.masstotal
        if self.group2 is None:   # tether: the group is pulled back
            mass_weighted_force(a.f[:n], a.rmass[:n], np.zeros(n, np.bool_), share1, in1,
                                share1)
            return
        mass_weighted_force(a.f[:n], a.rmass[:n], in1, share1, (mask & self.group2bit) != 0,
                            force / self.masstotal2)

    def compute_scalar(self) -> float:
        return self.espring

    def compute_vector(self, i: int) -> float:
        return float(self.ftotal[i])
