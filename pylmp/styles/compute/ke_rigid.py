"""compute ID group ke/rigid fixID and compute ID group erotate/rigid fixID: the translational
(sum of 1/2 M vcm^2) and rotational (sum of 1/2 I wbody^2) kinetic energy of the bodies of a
rigid fix, whatever the group (src/RIGID/compute_ke_rigid.cpp, compute_erotate_rigid.cpp,
FixRigid::extract_ke / extract_erotational and FixRigidSmall's)."""

from __future__ import annotations

from ...engine import rigid_bodies
from ...errors import LammpsError
from ...registry import style
from .common import LammpsCompute


class _BodyEnergy(LammpsCompute):
    scalar_flag = True
    extscalar = True
    kind = "?"

    def __init__(self, lmp, compute_id, group, args):
        super().__init__(lmp, compute_id, group, args)
        if len(args) != 1:
            raise LammpsError(f"Illegal compute {self.kind}/rigid command")
        self.rfix = args[0]
        self.scalar = 0.0

    def init(self) -> None:
        super().init()
        fix = self.system.find_fix(self.rfix)
        if fix is None:
            raise LammpsError(f"Fix ID for compute {self.kind}/rigid does not exist")
        if not fix.style_name.startswith("rigid"):
            raise LammpsError(f"Compute {self.kind}/rigid with non-rigid fix-ID")

    def _bodies(self):
        """(mass, vcm, angmom, quat, inertia) of the fix's bodies (rigid or rigid/small)."""
        fix = self.system.find_fix(self.rfix)
        bodies = getattr(fix, "bodies", None)
        if bodies is not None:
            return bodies.mass, bodies.vcm, bodies.angmom, bodies.quat, bodies.inertia
        return fix.masstotal, fix.vcm, fix.angmom, fix.quat, fix.inertia

    def compute_scalar(self) -> float:
        self.invoked_scalar = self.system.ntimestep
        mass, vcm, angmom, quat, inertia = self._bodies()
        if self.kind == "ke":
            energy = rigid_bodies.translational_energy(mass, vcm)
        else:
            energy = rigid_bodies.rotational_energy(angmom, quat, inertia)
        self.scalar = energy * self.system.units.mvv2e
        return self.scalar


@style("compute", "ke/rigid")
class ComputeKERigid(_BodyEnergy):
    kind = "ke"


@style("compute", "erotate/rigid")
class ComputeERotateRigid(_BodyEnergy):
    kind = "erotate"
