"""fix enforce2d: keep a 2d simulation in the xy plane (src/fix_enforce2d.cpp): zero the z
components of velocity and force and the x, y components of spin and torque, at setup and
after the forces of every step; then the fixes with a 2d constraint of their own (rigid
bodies) apply it."""

from __future__ import annotations

from ...engine.body_forces import enforce2d
from ...errors import LammpsError
from ...hooks import POST_FORCE
from ...registry import style
from ..base import Fix


@style("fix", "enforce2d")
class FixEnforce2D(Fix):
    hooks = (POST_FORCE,)

    def settings(self, args):
        if args:
            raise LammpsError("Illegal fix enforce2d command")

    def init(self) -> None:
        if self.system.dimension == 3:
            raise LammpsError("Cannot use fix enforce2d with 3d simulation")
        # the fixes with their own 2d constraint (rigid bodies), defined before this one
        self.flist = []
        mine = False
        for fix in self.system.fixes:
            if fix is self:
                mine = True
            elif getattr(fix, "enforce2d_flag", False):
                if mine:
                    raise LammpsError(f"Fix enforce2d must be defined after fix "
                                      f"{fix.style_name}")
                self.flist.append(fix)

    def setup(self) -> None:
        self.post_force()

    def post_force(self) -> None:
        a = self.system.atoms
        enforce2d(a.v, a.f, a.omega, a.torque, a.mask, self.groupbit)
        for fix in self.flist:
            fix.enforce2d()
