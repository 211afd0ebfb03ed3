"""fix rigid/nve/small: fix rigid/small's bodies integrated by the symplectic NO_SQUISH scheme
(src/RIGID/fix_rigid_nve_small.cpp, fix_rigid_nh_small.cpp with neither thermostat nor
barostat; Kamberaj et al., J Chem Phys 122, 224114 (2005); Miller et al., J Chem Phys 116,
8649 (2002)).

Arguments, bodies, force sums and outputs are fix rigid/small's
(pylmp/styles/fix/rigid_small.py); the bodies' orientation advances through the conjugate
quaternion momentum conjqm = 2 q (0, P^T L), set from the angular momentum at each run's
setup, by the free rotations about the principal axes 3, 2, 1, 2, 3
(pylmp.engine.rigid_bodies.nve_initial / nve_final, the same steps as fix rigid/nve's with
every force and torque component on).
"""

from __future__ import annotations

import numpy as np

from ...engine import rigid_bodies
from ...registry import style
from .rigid_small import FixRigidSmall


@style("fix", "rigid/nve/small")
class FixRigidNVESmall(FixRigidSmall):
    def setup(self) -> None:
        super().setup()
        b = self.bodies
        rigid_bodies.conjugate_momenta(b.angmom, b.quat, b.ex, b.ey, b.ez, b.conjqm)

    def integrate_bodies_initial(self) -> None:
        b = self.bodies
        ones = np.ones((b.n, 3))
        rigid_bodies.nve_initial(b.mass, b.xcm, b.vcm, b.fcm, b.angmom, b.omega, b.torque,
                                 b.quat, b.conjqm, b.ex, b.ey, b.ez, b.inertia, ones, ones,
                                 self.dtv, self.dtf, self.dtq)

    def integrate_bodies_final(self) -> None:
        b = self.bodies
        ones = np.ones((b.n, 3))
        rigid_bodies.nve_final(b.mass, b.vcm, b.fcm, b.angmom, b.omega, b.torque, b.quat,
                               b.conjqm, b.ex, b.ey, b.ez, b.inertia, ones, ones, self.dtf)
