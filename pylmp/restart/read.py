"""Reading restart files (src/read_restart.cpp ReadRestart::command, header, type_arrays,
force_fields, file_layout, file_search; Group::read_restart; Modify::read_restart;
AtomVec::unpack_restart of atom_style sphere)."""

from __future__ import annotations

import os
import re
import time

import numpy as np

from .. import domain
from ..commands.box import PROCESSOR_GRID, box_message
from ..errors import LammpsError
from ..registry import lookup_style
from ..system import Units
from . import fixstate, state
from .format import (
    BOUNDARY_KINDS,
    FORMAT_REVISION,
    Flag,
    RestartReader,
    from_ubuf,
    unpack_image,
)
from .write import ATOM_VALUES, LAMMPS_VERSION

_INT_FLAGS = {Flag.SMALLINT: 4, Flag.IMAGEINT: 4, Flag.TAGINT: 4, Flag.BIGINT: 8}
_INT_NAMES = {Flag.SMALLINT: "Smallint", Flag.IMAGEINT: "Imageint", Flag.TAGINT: "Tagint",
              Flag.BIGINT: "Bigint"}
# header records read and dropped: per-atom topology and bonus counts, all zero for sphere
_BIGINT_SKIP = {18, 21, 24, 27, 66, 67, 68, 69}
_INT_SKIP = {19, 20, 22, 23, 25, 26, 28, 29, 60, 61, 62, 63, Flag.ATOM_MAXSPECIAL,
             Flag.NEWTON_EXTRA, Flag.ATOM_ID, Flag.ATOM_MAP_STYLE, Flag.ATOM_MAP_USER,
             Flag.COMM_MODE, Flag.EXTRA_SPECIAL_PER_ATOM, Flag.TRICLINIC_GENERAL}


def file_search(pattern_path: str) -> str:
    """ReadRestart::file_search: '*' becomes the largest step among the matching files."""
    dirname, filename = os.path.split(pattern_path)
    dirname = dirname or "."
    pattern = filename.replace("%", "base", 1)
    loc = pattern.find("*")
    if loc > 256:
        raise LammpsError(
            "Filename part before '*' is too long to find restart with largest step")
    regex = re.compile(re.escape(pattern[:loc]) + r"(\d+)" + re.escape(pattern[loc + 1:]))
    if not os.path.isdir(dirname):
        raise LammpsError(f"Cannot open directory {dirname} to search for restart file")
    maxnum = -1
    for candidate in os.listdir(dirname):
        match = regex.search(candidate)
        if match:
            maxnum = max(maxnum, int(match.group(1)))
    if maxnum < 0:
        raise LammpsError("Found no restart file matching pattern")
    found = filename.replace("*", str(maxnum), 1)
    return found if not os.path.split(pattern_path)[0] else os.path.join(dirname, found)


def header(lmp, r: RestartReader, revision: int) -> tuple[int, int]:
    """Header records up to -1; returns the number of per-proc chunks and of atoms."""
    system = lmp.system
    box = system.box
    periodic = [-1, -1, -1]
    nprocs_file = 1
    natoms = 0
    lo, hi = np.full(3, -0.5), np.full(3, 0.5)
    flag = r.int()
    while flag >= 0:
        if flag == Flag.VERSION:
            version = r.string()
            lmp.out.message(f"  restart file = {version}, LAMMPS = {LAMMPS_VERSION}")
            if revision > FORMAT_REVISION:
                raise LammpsError("Restart file format revision incompatible with current "
                                  "LAMMPS version")
            if revision < FORMAT_REVISION:
                lmp.out.warning("Old restart file format revision. Switching to "
                                "compatibility mode.")
        elif flag in _INT_FLAGS:
            if r.int() != _INT_FLAGS[flag]:
                raise LammpsError(f"{_INT_NAMES[flag]} setting in lmptype.h is not compatible")
        elif flag == Flag.UNITS:
            style = r.string()
            if style != system.units.style:
                system.units = Units.of(style)   # Update::set_units: its dt and skin
                system.dt = system.units.dt
                system.neighbor.skin = None
        elif flag == Flag.NTIMESTEP:
            system.ntimestep = r.bigint()
        elif flag == Flag.DIMENSION:
            system.dimension = r.int()
            if system.dimension == 2 and periodic[2] == 0:
                raise LammpsError("Cannot run 2d simulation with non-periodic Z dimension")
        elif flag == Flag.NPROCS:
            nprocs_file = r.int()
            if nprocs_file != 1:
                lmp.out.warning(
                    f"Restart file used different # of processors: {nprocs_file} vs. 1")
        elif flag == Flag.PROCGRID:
            r.int_vec(r.int())
        elif flag == Flag.NEWTON_PAIR:
            newton_file = r.int()
            if not system.newton_pair and newton_file != int(system.newton_pair):
                lmp.out.warning("Restart file used different newton pair setting, using "
                                "input script value")
        elif flag == Flag.NEWTON_BOND:
            newton_file = r.int()
            if not system.newton_bond and newton_file != int(system.newton_bond):
                lmp.out.warning("Restart file used different newton bond setting, using "
                                "restart file value")
            system.newton_bond = bool(newton_file)
        elif flag in (Flag.XPERIODIC, Flag.YPERIODIC, Flag.ZPERIODIC):
            periodic[flag - Flag.XPERIODIC] = r.int()
        elif flag == Flag.BOUNDARY:
            codes = r.int_vec(r.int())
            kinds = [[BOUNDARY_KINDS.get(int(codes[2 * d + s]), "f") for s in (0, 1)]
                     for d in range(3)]
            if box.boundary != [["p", "p"]] * 3 and kinds != box.boundary:
                lmp.out.warning("Restart file used different boundary settings, using "
                                "restart file values")
            box.boundary = kinds
            if min(periodic) < 0:
                raise LammpsError("Illegal or unset periodicity in restart")
        elif flag == Flag.BOUNDMIN:
            minbound = r.double_vec(r.int())
            box.minlo = minbound[0::2].copy()
            box.minhi = minbound[1::2].copy()
        elif flag == Flag.ATOM_STYLE:
            style = r.string()
            for _ in range(r.int()):
                r.string()
            if style != "sphere":
                raise LammpsError(f"Atom style {style} in restart file exists in LAMMPS but "
                                  "is not modelled by pylmp")
            system.atom_style = "sphere"
            lmp.out.message(f"  restoring atom style {style} from restart")
        elif flag == Flag.NATOMS:
            natoms = r.bigint()
        elif flag == Flag.NTYPES:
            system.atoms.ntypes = r.int()
        elif flag in _BIGINT_SKIP:
            if r.bigint() != 0:
                raise LammpsError("Restart file with bonds, angles, dihedrals, impropers or "
                                  "bonus particles exists in LAMMPS but is not modelled by "
                                  "pylmp")
        elif flag in _INT_SKIP:
            r.int()
        elif flag == Flag.TRICLINIC:
            box.triclinic = bool(r.int())
        elif flag == Flag.BOXLO:
            lo = r.double_vec(r.int())
        elif flag == Flag.BOXHI:
            hi = r.double_vec(r.int())
        elif flag in (Flag.XY, Flag.XZ, Flag.YZ):
            box.tilt[(Flag.XY, Flag.XZ, Flag.YZ).index(flag)] = r.double()
        elif flag in (Flag.SPECIAL_LJ, Flag.SPECIAL_COUL):
            r.double_vec(r.int())
        elif flag == Flag.TIMESTEP:
            system.dt = r.double()
        elif flag == Flag.ATOM_SORTFREQ:
            system.atoms.sortfreq = r.int()
        elif flag == Flag.ATOM_SORTBIN:
            system.atoms.sort_binsize = r.double()
        elif flag == Flag.COMM_CUTOFF:
            system.comm_cutoff = r.double()
        elif flag == Flag.COMM_VEL:
            system.comm_vel = bool(r.int())
        elif flag == Flag.ATIMESTEP:
            system.atimestep = r.bigint()
        elif flag == Flag.ATIME:
            system.atime = r.double()
        else:
            raise LammpsError("Invalid flag in header section of restart file")
        flag = r.int()
    minlo, minhi = box.minlo.copy(), box.minhi.copy()
    box.set_bounds(lo, hi)
    box.minlo, box.minhi = minlo, minhi
    return nprocs_file, natoms


def groups(system, r: RestartReader) -> None:
    """Group::read_restart: slots in order until the file's count of groups is filled."""
    count = r.int()
    names: list[str | None] = [None] * system.groups.MAX
    filled = 0
    for i in range(system.groups.MAX):
        if filled == count:
            break
        n = r.int()
        if n:
            names[i] = r.chars(n).split(b"\0", 1)[0].decode()
            filled += 1
    system.groups.names = names


def type_arrays(r: RestartReader) -> None:
    flag = r.int()
    while flag >= 0:
        if flag == Flag.MASS:
            raise LammpsError("Cannot set per-type atom mass for atom style sphere")
        if flag == Flag.LABELMAP:
            raise LammpsError("Type labels in restart file exist in LAMMPS but are not "
                              "modelled by pylmp")
        raise LammpsError("Invalid flag in type arrays section of restart file")


def force_fields(lmp, r: RestartReader) -> None:
    system = lmp.system
    flag = r.int()
    while flag >= 0:
        if flag == Flag.PAIR:
            style = r.string()
            cls = lookup_style("pair", style)
            reader = getattr(cls, "read_restart", None)
            if reader is None:
                raise LammpsError(f"Pair style {style} in restart file exists in LAMMPS but "
                                  "is not modelled by pylmp")
            system.pair = reader(lmp, r)
            system.pair.name_given = style
            lmp.out.message(f"  restoring pair style {style} from restart")
        elif flag == Flag.NO_PAIR:
            style = r.string()
            lmp.out.message(f"  pair style {style} stores no restart info")
            system.pair = None
        elif flag in (41, 42, 43, 44):
            raise LammpsError("Bond, angle, dihedral or improper styles in restart file exist "
                              "in LAMMPS but are not modelled by pylmp")
        else:
            raise LammpsError("Invalid flag in force field section of restart file")
        flag = r.int()


def modify_section(system, r: RestartReader) -> int:
    """Modify::read_restart: the fixes' records; returns the largest per-atom extra size."""
    info = fixstate.PendingFixInfo()

    def name() -> str:
        n = r.int()
        if n < 1 or n > 65536:
            raise LammpsError("Invalid fix info size in restart file")
        return r.chars(n).split(b"\0", 1)[0].decode()

    count = r.int()
    if count < 0 or count > 4096:
        raise LammpsError("Invalid number of fix entries in restart file")
    for _ in range(count):
        fix_id, style = name(), name()
        n = r.int()
        if n < 0 or n > (1 << 30):
            raise LammpsError("Invalid fix data size in restart file")
        info.global_records.append([fix_id, style, r.chars(n), False])
    count = r.int()
    if count < 0 or count > 4096:
        raise LammpsError("Invalid number of fix entries in restart file")
    maxsize = 0
    for _ in range(count):
        fix_id, style = name(), name()
        n = r.int()
        if n < 0:
            raise LammpsError("Invalid per-atom data size in restart file")
        maxsize += n
        info.peratom_records.append([fix_id, style, n, False])
    system.restart_pending = info if (info.global_records or info.peratom_records) else None
    return maxsize


def file_layout(r: RestartReader, multiproc: bool) -> int:
    multiproc_file = 0
    flag = r.int()
    while flag >= 0:
        if flag == Flag.MULTIPROC:
            multiproc_file = r.int()
            if not multiproc and multiproc_file:
                raise LammpsError("Restart file is not a multi-proc file")
            if multiproc and not multiproc_file:
                raise LammpsError("Restart file is a multi-proc file")
        elif flag == Flag.MPIIO and r.int():
            raise LammpsError("MPI-IO files are no longer supported by LAMMPS")
        flag = r.int()
    return multiproc_file


def unpack_atoms(lmp, buf: np.ndarray, nextra: int, remap: bool) -> None:
    """AtomVec::unpack_restart for each row of the chunk inside the box (after remapping
    into periodic dimensions with the image flags)."""
    system = lmp.system
    box = system.box
    starts = []
    m = 0
    n = len(buf)
    while m < n:
        starts.append(m)
        size = int(buf[m])
        if size <= 0:
            raise LammpsError("Invalid per-atom data size in restart file")
        m += size
    if m > n:
        raise LammpsError("Invalid per-atom data size in restart file")
    starts = np.array(starts, np.int64)
    rows = buf[starts[:, None] + np.arange(ATOM_VALUES)] if len(starts) else \
        np.zeros((0, ATOM_VALUES))
    x = rows[:, 1:4].copy()
    image = unpack_image(from_ubuf(rows[:, 7]))
    if box.triclinic:
        # ReadRestart: remapped in lamda coordinates, kept if inside the box there
        if remap:
            domain.remap_coords(x, image, box)
        lamda = domain.x2lamda_box(x, box)
        inside = np.all((lamda >= 0.0) & (lamda < 1.0), axis=1)
    elif remap:
        for d in range(3):
            if box.boundary[d][0] != "p":
                continue
            lo, hi = float(box.lo[d]), float(box.hi[d])
            prd = hi - lo
            # Domain::remap: one period at a time, as often as needed
            while (below := x[:, d] < lo).any():
                x[below, d] += prd
                image[below, d] -= 1
            while (above := x[:, d] >= hi).any():
                x[above, d] -= prd
                image[above, d] += 1
            x[:, d] = np.maximum(x[:, d], lo)
    if not box.triclinic:
        inside = np.all((x >= box.lo) & (x < box.hi), axis=1)
    atoms = system.atoms
    keep = np.flatnonzero(inside)
    new = atoms.add(len(keep))
    atoms.x[new] = x[keep]
    atoms.id[new] = from_ubuf(rows[keep, 4])
    atoms.type[new] = from_ubuf(rows[keep, 5])
    atoms.mask[new] = from_ubuf(rows[keep, 6])
    atoms.image[new] = image[keep]
    atoms.v[new] = rows[keep, 8:11]
    atoms.radius[new] = rows[keep, 11]
    atoms.rmass[new] = rows[keep, 12]
    atoms.omega[new] = rows[keep, 13:16]
    if nextra:
        extra = atoms.add_extra(state.EXTRA_COLUMN, np.float64, nextra)
        sizes = buf[starts[keep]].astype(np.int64) - ATOM_VALUES
        for k, i in enumerate(keep):
            s = int(sizes[k])
            if s > nextra:
                raise LammpsError("Invalid per-atom data size in restart file")
            begin = int(starts[i]) + ATOM_VALUES
            extra[new.start + k, :s] = buf[begin: begin + s]


def read_chunks(r: RestartReader, count: int, lmp, nextra: int, remap: bool,
                procs_per_file: bool) -> None:
    if procs_per_file:
        if r.int() != Flag.PROCSPERFILE:
            raise LammpsError("Invalid flag in peratom section of restart file")
        count = r.int()
    for _ in range(count):
        if r.int() != Flag.PERPROC:
            raise LammpsError("Invalid flag in peratom section of restart file")
        n = r.int()
        unpack_atoms(lmp, r.double_vec(n), nextra, remap)


def read_restart(lmp, args: list[str]) -> None:
    system = lmp.system
    if len(args) not in (1, 2):
        raise LammpsError("Illegal read_restart command")
    if system.box.defined:
        raise LammpsError("Cannot read_restart after simulation box is defined")
    start = time.perf_counter()
    remap = True
    if len(args) == 2:
        if args[1] == "noremap":
            remap = False
        elif args[1] != "remap":
            raise LammpsError("Illegal read_restart command")
    path = file_search(args[0]) if "*" in args[0] else args[0]
    multiproc = "%" in args[0]
    if ".mpiio" in args[0]:
        raise LammpsError("MPI-IO files are no longer supported by LAMMPS")
    lmp.out.message("Reading restart file ...")
    r = RestartReader(path.replace("%", "base", 1) if multiproc else path)
    revision = r.preamble()
    nprocs_file, natoms = header(lmp, r, revision)
    system.box.defined = True
    lmp.out.message(box_message("  ", system))
    domain.set_initial_box(system, expand=False)
    lmp.out.message(PROCESSOR_GRID)
    groups(system, r)
    type_arrays(r)
    force_fields(lmp, r)
    nextra = modify_section(system, r)
    multiproc_file = file_layout(r, multiproc)
    if not multiproc:
        read_chunks(r, nprocs_file, lmp, nextra, remap, procs_per_file=False)
    else:
        for k in range(multiproc_file):
            part = RestartReader(path.replace("%", str(k), 1))
            read_chunks(part, 0, lmp, nextra, remap, procs_per_file=True)
    lmp.out.message(f"  {system.atoms.n} atoms")
    if system.atoms.n != natoms:
        raise LammpsError("Did not assign all restart atoms correctly")
    ids = system.atoms.id
    if len(ids) and ids.min() <= 0:
        raise LammpsError("One or more Atom IDs are negative")
    if len(np.unique(ids)) != len(ids):
        raise LammpsError("One or more atom IDs are duplicated")
    system.atoms.next_id_hint = system.atoms.max_id() + 1
    lmp.out.message(f"  read_restart CPU = {time.perf_counter() - start:.3f} seconds")
