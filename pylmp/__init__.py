"""pylmp: a LAMMPS-compatible input-script interpreter for granular simulation."""

__version__ = "0.1.0"
