"""Run many decks in real LAMMPS in one process: ``python lammps_batch.py manifest.json``.

The manifest lists ``[name, workdir, deck]`` entries. Each deck runs in a fresh LAMMPS instance
(the liblammps of the same ``lammps`` package as the ``lmp`` executable) from its workdir, with
its screen output in ``workdir/screen.txt``; the first line of a LAMMPS error goes to
``workdir/error.txt``. An instance per deck costs milliseconds, a new ``lmp`` process a few
hundred, which is what makes hundreds of differential error checks affordable."""

from __future__ import annotations

import ctypes
import json
import os
import sys
from importlib import metadata


def load_mpi() -> None:
    """Make libmpi visible before liblammps loads, as the ``lmp`` launcher does."""
    for path in metadata.files("mpich") or ():
        if str(path).endswith("libmpi.so.12"):
            ctypes.CDLL(str(path.locate()), mode=ctypes.RTLD_GLOBAL)
            return


def main(manifest: str) -> None:
    load_mpi()
    from lammps import lammps

    with open(manifest) as fh:
        entries = json.load(fh)
    for _name, workdir, deck in entries:
        os.chdir(workdir)
        lmp = lammps(cmdargs=["-screen", "screen.txt", "-log", "none", "-nocite"])
        try:
            lmp.commands_string(deck)
        except Exception as err:   # LAMMPS errors arrive as exceptions
            with open("error.txt", "w") as fh:
                fh.write(str(err).splitlines()[0])
        finally:
            lmp.close()
        with open("done", "w"):
            pass


if __name__ == "__main__":
    main(sys.argv[1])
