"""compute ID group rigid/local rigidID attr ...: one row per body of a fix rigid/small (or
rigid/nve/small) whose owning atom is in the group, in the owning atoms' order
(src/RIGID/compute_rigid_local.cpp). Attributes: id and mol (the owning atom's ID and molecule
ID), mass, x y z (center of mass in the box), xu yu zu (unwrapped by the body's image flags),
vx vy vz, fx fy fz, ix iy iz, tqx tqy tqz, omegax omegay omegaz, angmomx angmomy angmomz,
quatw quati quatj quatk, inertiax inertiay inertiaz (principal moments). One attribute gives a
local vector, several a local array."""

from __future__ import annotations

import numpy as np

from ...errors import LammpsError
from ...registry import style
from .common import LammpsCompute

# attribute -> (body array, column), or the owning atom's property
_BODY_VALUES = {
    "mass": ("mass", None),
    "x": ("xcm", 0), "y": ("xcm", 1), "z": ("xcm", 2),
    "vx": ("vcm", 0), "vy": ("vcm", 1), "vz": ("vcm", 2),
    "fx": ("fcm", 0), "fy": ("fcm", 1), "fz": ("fcm", 2),
    "ix": ("image", 0), "iy": ("image", 1), "iz": ("image", 2),
    "tqx": ("torque", 0), "tqy": ("torque", 1), "tqz": ("torque", 2),
    "omegax": ("omega", 0), "omegay": ("omega", 1), "omegaz": ("omega", 2),
    "angmomx": ("angmom", 0), "angmomy": ("angmom", 1), "angmomz": ("angmom", 2),
    "quatw": ("quat", 0), "quati": ("quat", 1), "quatj": ("quat", 2), "quatk": ("quat", 3),
    "inertiax": ("inertia", 0), "inertiay": ("inertia", 1), "inertiaz": ("inertia", 2),
}
_UNWRAPPED = {"xu": 0, "yu": 1, "zu": 2}
_OWNER = ("id", "mol")


@style("compute", "rigid/local")
class ComputeRigidLocal(LammpsCompute):
    local_flag = True

    def __init__(self, lmp, compute_id, group, args):
        super().__init__(lmp, compute_id, group, args)
        if len(args) < 2:
            raise LammpsError("Illegal compute rigid/local command")
        self.idrigid = args[0]
        for word in args[1:]:
            if word not in _BODY_VALUES and word not in _UNWRAPPED and word not in _OWNER:
                raise LammpsError("Invalid keyword in compute rigid/local command")
        self.values = list(args[1:])
        self.size_local_cols = 0 if len(self.values) == 1 else len(self.values)
        self.size_local_rows = 0
        self.fixrigid = None
        self.invoked_local = -1

    def init(self) -> None:
        super().init()
        fix = self.system.find_fix(self.idrigid)
        if fix is None:
            raise LammpsError(f"FixRigidSmall ID {self.idrigid} for compute rigid/local does "
                              "not exist")
        if not (fix.style_name.startswith("rigid/") and "/small" in fix.style_name):
            raise LammpsError(f"Fix ID {self.idrigid} for compute rigid/local does not point "
                              "to fix rigid/small")
        self.fixrigid = fix
        self.size_local_rows = len(self._owners())

    def _owners(self) -> np.ndarray:
        """The owning atoms in the group, in atom order, and (as bodyown - 1) their bodies."""
        atoms = self.system.atoms
        bodyown = self.fixrigid.bodyown
        return np.flatnonzero(((atoms.mask & self.groupbit) != 0) & (bodyown > 0))

    def compute_local(self) -> np.ndarray:
        system = self.system
        self.invoked_local = system.ntimestep
        atoms = system.atoms
        owners = self._owners()
        self.size_local_rows = len(owners)
        rows = self.fixrigid.bodyown[owners] - 1
        bodies = self.fixrigid.bodies
        prd = system.box.prd
        columns = []
        for word in self.values:
            if word == "id":
                column = atoms.id[owners]
            elif word == "mol":
                column = atoms.molecule[owners]
            elif word in _UNWRAPPED:
                k = _UNWRAPPED[word]
                column = bodies.xcm[rows, k] + bodies.image[rows, k] * prd[k]
            else:
                name, k = _BODY_VALUES[word]
                array = getattr(bodies, name)
                column = array[rows] if k is None else array[rows, k]
            columns.append(np.asarray(column, dtype=np.float64))
        if self.size_local_cols == 0:
            return columns[0]
        return np.stack(columns, axis=1) if len(owners) else np.zeros((0, len(columns)))
