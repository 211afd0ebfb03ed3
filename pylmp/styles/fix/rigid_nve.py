"""fix rigid/nve: fix rigid's bodies integrated by the symplectic NO_SQUISH scheme
(src/RIGID/fix_rigid_nve.cpp, fix_rigid_nh.cpp with neither thermostat nor barostat;
Kamberaj et al., J Chem Phys 122, 224114 (2005); Miller et al., J Chem Phys 116, 8649 (2002)).

The arguments, body setup, force sums and outputs are fix rigid's (pylmp/styles/fix/rigid.py);
the orientation is advanced through the conjugate quaternion momentum conjqm = 2 q (0, P^T L),
set from the angular momentum at each run's setup, by the free-rotation sequence about the
principal axes 3, 2, 1, 2, 3 (pylmp.engine.rigid_bodies.nve_initial / nve_final).
"""

from __future__ import annotations

import numpy as np

from ...engine import rigid_bodies
from ...registry import style
from .rigid import FixRigid


@style("fix", "rigid/nve")
class FixRigidNVE(FixRigid):
    def settings(self, args):
        super().settings(args)
        self.conjqm = np.zeros((self.nbody, 4))

    def setup(self) -> None:
        super().setup()
        rigid_bodies.conjugate_momenta(self.angmom, self.quat, self.ex, self.ey, self.ez,
                                       self.conjqm)

    def integrate_bodies_initial(self) -> None:
        rigid_bodies.nve_initial(self.masstotal, self.xcm, self.vcm, self.fcm, self.angmom,
                                 self.omega, self.torque, self.quat, self.conjqm, self.ex,
                                 self.ey, self.ez, self.inertia, self.fflag, self.tflag,
                                 self.dtv, self.dtf, self.dtq)

    def integrate_bodies_final(self) -> None:
        rigid_bodies.nve_final(self.masstotal, self.vcm, self.fcm, self.angmom, self.omega,
                               self.torque, self.quat, self.conjqm, self.ex, self.ey, self.ez,
                               self.inertia, self.fflag, self.tflag, self.dtf)
