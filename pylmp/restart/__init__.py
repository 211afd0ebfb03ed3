"""Restart files in LAMMPS's own binary format: format (records and sections), write, read,
state (per-atom fix data and shear history), fixstate (handing it to fixes), schedule (the
restart command during runs), commands (write_restart, read_restart, restart)."""
