"""The fixes' share of the thermo energy (src/modify.cpp Modify::energy_global), read by
compute pe; fix_modify energy (pylmp.commands.fix) sets which fixes contribute."""

from __future__ import annotations


def energy_global(system) -> float:
    """Modify::energy_global: the summed scalar of the fixes whose energy is in thermo pe
    (fix_modify energy yes), in input order."""
    energy = 0.0
    for f in system.fixes:
        if getattr(f, "thermo_energy", False) and getattr(f, "energy_global_flag", False):
            energy += f.compute_scalar()
    return energy
