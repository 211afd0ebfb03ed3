"""What the fixes share that add an external force with a potential energy: fix addforce,
gravity, spring, spring/self (src/fix_addforce.cpp, src/fix_gravity.cpp, src/fix_spring.cpp,
src/fix_spring_self.cpp set the same flags in their constructors)."""

from __future__ import annotations

from ...hooks import POST_FORCE
from ..base import Fix


class PotentialFix(Fix):
    """A fix that adds a force each post_force and offers the potential energy of that force
    as its global scalar, extensive, which ``fix_modify energy yes`` adds to thermo pe
    (LAMMPS's energy_global_flag)."""

    hooks = (POST_FORCE,)
    scalar_flag = True
    extscalar = True
    energy_global_flag = True
    respa_level_support = True
