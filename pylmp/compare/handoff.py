"""``pylmp --engine lammps [--np N] ...``: hand the same command line to real LAMMPS (the lmp of
the lammps PyPI package), under MPI when N > 1, with the same screen, log and exit status."""

from __future__ import annotations

import shutil
import subprocess

from .engines import lmp_executable


def lammps_argv(lmp_args: list[str], nprocs: int = 1) -> list[str]:
    argv = [lmp_executable(), *lmp_args]
    if nprocs > 1:
        mpirun = shutil.which("mpirun") or shutil.which("mpiexec")
        if mpirun is None:
            raise RuntimeError("no mpirun: pip install 'lammps[mpi]' brings MPICH's")
        argv = [mpirun, "-np", str(nprocs), *argv]
    return argv


def run_in_lammps(lmp_args: list[str], nprocs: int = 1) -> int:
    """Run LAMMPS in the foreground, inheriting stdin/stdout/stderr; its exit status."""
    try:
        argv = lammps_argv(lmp_args, nprocs)
    except RuntimeError as err:
        print(f"ERROR: {err}")
        return 1
    return subprocess.call(argv)
