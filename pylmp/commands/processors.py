"""processors Px Py Pz keyword args: the MPI rank grid (src/comm.cpp Comm::set_processors).

pylmp runs as one rank, which LAMMPS's grid for one rank is: ``*`` (or 0) and 1 are accepted,
any other count is refused as LAMMPS refuses it on one rank. The ``grid onelevel``, ``map``
settings change nothing on one rank and are validated as LAMMPS does. The settings that act
when the box is created (``grid twolevel``, ``numa`` and ``custom``, which print or read rank
layouts, and ``file``, which writes one) are not modelled."""

from __future__ import annotations

from ..errors import LammpsError, more_info
from ..numeric import inumeric
from ..registry import command

MAPS = ("cart", "cart/reorder", "xyz", "xzy", "yxz", "yzx", "zxy", "zyx")


def _count(word: str) -> int:
    return 0 if word == "*" else inumeric(word)


def _not_modelled(what: str) -> LammpsError:
    return LammpsError(f"Processors {what} exists in LAMMPS but is not modelled by pylmp")


@command("processors")
def processors(lmp, args: list[str]) -> None:
    if lmp.system.box.defined:
        raise LammpsError("Processors command after simulation box is defined" + more_info(34))
    if len(args) < 3:
        raise LammpsError("Illegal processors command")
    grid = [_count(w) for w in args[:3]]
    if min(grid) < 0:
        raise LammpsError("Illegal processors command")
    product = grid[0] * grid[1] * grid[2]
    if product and product != 1:
        raise LammpsError("Specified processors != physical processors")
    gridflag, mapflag, deferred = "onelevel", "cart", []
    i = 3
    while i < len(args):
        key = args[i]
        if key == "grid":
            if i + 2 > len(args):
                raise LammpsError("Illegal processors command")
            gridflag = args[i + 1]
            if gridflag == "twolevel":
                if i + 6 > len(args):
                    raise LammpsError("Illegal processors command")
                ncores = inumeric(args[i + 2])
                cores = [_count(w) for w in args[i + 3:i + 6]]
                if ncores <= 0 or min(cores) < 0:
                    raise LammpsError("Illegal processors command")
                if ncores > 1:
                    # LAMMPS finds out when the box is made; one rank is no multiple of more
                    raise LammpsError(
                        "Processors twogrid requires proc count be a multiple of core count")
                deferred.append("grid twolevel")
                i += 4
            elif gridflag == "custom":
                if i + 3 > len(args):
                    raise LammpsError("Illegal processors command")
                deferred.append("grid custom")
                i += 1
            elif gridflag == "numa":
                deferred.append("grid numa")
            elif gridflag != "onelevel":
                raise LammpsError("Illegal processors command")
            i += 2
        elif key == "map":
            if i + 2 > len(args):
                raise LammpsError("Illegal processors command")
            if args[i + 1] not in MAPS:
                raise LammpsError("Illegal processors command")
            mapflag = "xyz" if args[i + 1] not in ("cart", "cart/reorder") else "cart"
            i += 2
        elif key == "part":
            if i + 4 > len(args):
                raise LammpsError("Illegal processors command")
            raise LammpsError("Cannot use processors part command without using partitions")
        elif key == "file":
            if i + 2 > len(args):
                raise LammpsError("Illegal processors command")
            deferred.append("file")
            i += 2
        else:
            raise LammpsError("Illegal processors command")
    if gridflag == "numa" and mapflag != "cart":
        raise LammpsError("Processors grid numa and map style are incompatible")
    if deferred:
        raise _not_modelled(deferred[0])
    if any(g > 1 for g in grid):
        # LAMMPS finds out when the box is made; on one rank no such grid exists
        raise LammpsError("Could not create 3d grid of processors")
