"""Writing restart files (src/write_restart.cpp WriteRestart::write, header, type_arrays,
force_fields; Group::write_restart; Modify::write_restart; AtomVec::pack_restart of
atom_style sphere: x, tag, type, mask, image, v, radius, rmass, omega, then the fixes' blocks).
"""

from __future__ import annotations

import numpy as np

from ..errors import LammpsError
from . import state
from .format import (
    BOUNDARY_CODES,
    ENDIAN,
    FORMAT_REVISION,
    MAGIC_STRING,
    Flag,
    RestartWriter,
    as_ubuf,
    pack_image,
    write_atomic,
)

LAMMPS_VERSION = "22 Jul 2025"
ATOM_VALUES = 16   # size, x(3), tag, type, mask, image, v(3), radius, rmass, omega(3)


def header(w: RestartWriter, system) -> None:
    box = system.box
    w.flag_string(Flag.VERSION, LAMMPS_VERSION)
    w.flag_int(Flag.SMALLINT, 4)
    w.flag_int(Flag.IMAGEINT, 4)
    w.flag_int(Flag.TAGINT, 4)
    w.flag_int(Flag.BIGINT, 8)
    w.flag_string(Flag.UNITS, system.units.style)
    w.flag_bigint(Flag.NTIMESTEP, system.ntimestep)
    w.flag_int(Flag.DIMENSION, system.dimension)
    w.flag_int(Flag.NPROCS, 1)
    w.flag_int_vec(Flag.PROCGRID, [1, 1, 1])
    w.flag_int(Flag.NEWTON_PAIR, int(system.newton_pair))
    w.flag_int(Flag.NEWTON_BOND, int(system.newton_bond))
    periodic = box.periodic
    for flag, d in ((Flag.XPERIODIC, 0), (Flag.YPERIODIC, 1), (Flag.ZPERIODIC, 2)):
        w.flag_int(flag, int(periodic[d]))
    w.flag_int_vec(Flag.BOUNDARY, [BOUNDARY_CODES[box.boundary[d][s]] for d in range(3)
                              for s in (0, 1)])
    # Domain's minxlo..minzhi: set only for 'm' sides (zero elsewhere)
    minbound = []
    for d in range(3):
        minbound.append(float(box.minlo[d]) if box.boundary[d][0] == "m" else 0.0)
        minbound.append(float(box.minhi[d]) if box.boundary[d][1] == "m" else 0.0)
    w.flag_double_vec(Flag.BOUNDMIN, minbound)
    if system.atom_hybrid:
        raise LammpsError("Restart files of atom style hybrid exist in LAMMPS but are not "
                          "modelled by pylmp")
    w.flag_string(Flag.ATOM_STYLE, system.atom_style)
    w.int(0)   # no atom_style arguments for sphere
    w.flag_bigint(Flag.NATOMS, system.atoms.n)
    w.flag_int(Flag.NTYPES, system.atoms.ntypes)
    for kind in range(4):   # bonds, angles, dihedrals, impropers: counts, types, per atom
        w.flag_bigint(18 + 3 * kind, 0)
        w.flag_int(19 + 3 * kind, 0)
        w.flag_int(20 + 3 * kind, 0)
    w.flag_int(Flag.TRICLINIC, int(box.triclinic))
    w.flag_double_vec(Flag.BOXLO, box.lo)
    w.flag_double_vec(Flag.BOXHI, box.hi)
    tilts = box.tilt if box.triclinic else (0.0, 0.0, 0.0)
    for flag, tilt in zip((Flag.XY, Flag.XZ, Flag.YZ), tilts):
        w.flag_double(flag, float(tilt))
    w.flag_int(Flag.TRICLINIC_GENERAL, 0)
    w.flag_double_vec(Flag.SPECIAL_LJ, [0.0, 0.0, 0.0])
    w.flag_double_vec(Flag.SPECIAL_COUL, [0.0, 0.0, 0.0])
    w.flag_double(Flag.TIMESTEP, system.dt)
    w.flag_int(Flag.ATOM_ID, 1)
    w.flag_int(Flag.ATOM_MAP_STYLE, 0)
    w.flag_int(Flag.ATOM_MAP_USER, 0)
    w.flag_int(Flag.ATOM_SORTFREQ, system.atoms.sortfreq)
    w.flag_double(Flag.ATOM_SORTBIN, system.atoms.sort_binsize)
    w.flag_int(Flag.COMM_MODE, 0)
    w.flag_double(Flag.COMM_CUTOFF, system.comm_cutoff or 0.0)
    w.flag_int(Flag.COMM_VEL, int(system.comm_vel))
    for flag in (Flag.EXTRA_BOND_PER_ATOM, Flag.EXTRA_ANGLE_PER_ATOM, Flag.EXTRA_DIHEDRAL_PER_ATOM,
                 Flag.EXTRA_IMPROPER_PER_ATOM):
        w.flag_int(flag, 0)
    w.flag_int(Flag.ATOM_MAXSPECIAL, 1)
    w.flag_int(Flag.NEWTON_EXTRA, 0)
    for flag in (Flag.NELLIPSOIDS, Flag.NLINES, Flag.NTRIS, Flag.NBODIES):
        w.flag_bigint(flag, 0)
    w.flag_bigint(Flag.ATIMESTEP, system.atimestep)
    w.flag_double(Flag.ATIME, system.atime)
    w.int(-1)


def groups(w: RestartWriter, system) -> None:
    """Group::write_restart: the count, then each slot up to the last group (0: empty)."""
    names = system.groups.names
    count = sum(1 for name in names if name is not None)
    w.int(count)
    written = 0
    for name in names:
        if written == count:
            break
        if name is None:
            w.int(0)
        else:
            w.string(name)
            written += 1


def force_fields(w: RestartWriter, system) -> None:
    pair = system.pair
    if pair is not None:
        w.int(Flag.PAIR)
        w.string(pair.style_name)
        pair.write_restart(w)
    w.int(-1)


class FixRecord:
    """One fix's restart data: global state bytes (None: none) and per-atom blocks."""

    def __init__(self, fix_id: str, style: str, global_state: bytes | None = None,
                 lengths: np.ndarray | None = None, blocks: np.ndarray | None = None,
                 maxsize: int = 0):
        self.id, self.style = fix_id, style
        self.global_state = global_state
        self.lengths, self.blocks, self.maxsize = lengths, blocks, maxsize


def fix_records(lmp, borders: bool = False, keep: bool = False) -> list[FixRecord]:
    """The fixes with restart data, in LAMMPS's fix order: the pair's NEIGH_HISTORY fix stands
    where pair_style put its placeholder, before the deck's fixes in the usual deck order;
    then the deck's fixes."""
    system = lmp.system
    records = []
    pair = system.pair
    if pair is not None and getattr(pair, "history", False):
        partners, maxpartner = state.current_partners(lmp, pair, borders, keep)
        lengths, blocks = state.history_block(partners)
        records.append(FixRecord(state.history_fix_id(pair), state.HISTORY_STYLE, b"",
                                 lengths, blocks, (partners.width + 1) * maxpartner + 2))
    for fix in system.fixes:
        values = getattr(fix, "restart_peratom_values", None)
        global_state = getattr(fix, "restart_global_state", None)
        record = FixRecord(fix.id, fix.style_name)
        if global_state is not None:
            record.global_state = global_state()
        if values is not None:
            per_atom = values()
            if per_atom is not None:
                record.lengths, record.blocks = state.fixed_block(per_atom)
                record.maxsize = per_atom.shape[1] + 1
        # a fix whose blocks differ in length per atom gives them whole (fix wall/gran/region)
        blocks = getattr(fix, "restart_peratom_blocks", None)
        if blocks is not None and (given := blocks()) is not None:
            record.lengths, record.blocks, record.maxsize = given
        if record.global_state is not None or record.lengths is not None:
            records.append(record)
    return records


def modify_section(w: RestartWriter, records: list[FixRecord]) -> None:
    """Modify::write_restart: the global records (id, style, size, bytes), then the per-atom
    ones (id, style, largest block)."""
    global_records = [r for r in records if r.global_state is not None]
    w.int(len(global_records))
    for r in global_records:
        w.string(r.id)
        w.string(r.style)
        w.int(len(r.global_state))
        w.raw(r.global_state)
    peratom = [r for r in records if r.lengths is not None]
    w.int(len(peratom))
    for r in peratom:
        w.string(r.id)
        w.string(r.style)
        w.int(r.maxsize)


def atom_values(system, records: list[FixRecord]) -> np.ndarray:
    """Every atom's restart row (AtomVec::pack_restart) concatenated."""
    atoms = system.atoms
    n = atoms.n
    own = np.empty((n, ATOM_VALUES))
    peratom = [r for r in records if r.lengths is not None]
    sizes = np.full(n, ATOM_VALUES, np.int64)
    for r in peratom:
        sizes += r.lengths
    own[:, 0] = sizes
    own[:, 1:4] = atoms.x
    own[:, 4] = as_ubuf(atoms.id)
    own[:, 5] = as_ubuf(atoms.type)
    own[:, 6] = as_ubuf(atoms.mask.astype(np.int64))
    own[:, 7] = as_ubuf(pack_image(atoms.image))
    own[:, 8:11] = atoms.v
    own[:, 11] = atoms.radius
    own[:, 12] = atoms.rmass
    own[:, 13:16] = atoms.omega
    out = np.empty(int(sizes.sum()))
    starts = np.concatenate([[0], np.cumsum(sizes)])[:-1].astype(np.int64)
    out[(starts[:, None] + np.arange(ATOM_VALUES)).ravel()] = own.ravel()
    offset = starts + ATOM_VALUES
    for r in peratom:
        owner = np.repeat(np.arange(n), r.lengths)
        block_starts = np.concatenate([[0], np.cumsum(r.lengths)])[:-1].astype(np.int64)
        local = np.arange(len(r.blocks)) - block_starts[owner]
        out[offset[owner] + local] = r.blocks
        offset = offset + r.lengths
    return out


def restart_bytes(lmp, multiproc: int = 0, borders: bool = False,
                  keep: bool = False) -> tuple[bytes, bytes]:
    """The file's bytes: (single file or base file, per-proc file or b'')."""
    system = lmp.system
    w = RestartWriter()
    w.raw(MAGIC_STRING)
    w.int(ENDIAN)
    w.int(FORMAT_REVISION)
    header(w, system)
    groups(w, system)
    w.int(-1)   # type arrays: atom_style sphere has per-atom masses only
    force_fields(w, system)
    records = fix_records(lmp, borders, keep)
    modify_section(w, records)
    w.flag_int(Flag.MULTIPROC, multiproc)
    w.int(-1)
    values = atom_values(system, records)
    chunk = RestartWriter()
    if multiproc:
        chunk.flag_int(Flag.PROCSPERFILE, 1)
    chunk.flag_int(Flag.PERPROC, len(values))
    chunk.raw(values.astype("<f8").tobytes())
    chunk.raw(MAGIC_STRING)
    if multiproc:
        w.raw(MAGIC_STRING)
        return w.bytes(), chunk.bytes()
    return w.bytes() + chunk.bytes(), b""


def write(lmp, path: str, borders: bool = False, keep: bool = False) -> None:
    """WriteRestart::write to ``path`` (with '%': the base file and one per-proc file);
    ``borders``: the write_restart command remade the ghosts first (not with noinit, nor for
    the restart files a run writes); ``keep``: the write_restart command, whose partner lists
    are the ones the next run starts from."""
    system = lmp.system
    thermo = lmp.schedule.thermo
    if system.natoms_lost and getattr(thermo, "lostflag", "error") == "error":
        raise LammpsError("Atom count is inconsistent, cannot write restart file")
    multiproc = 1 if "%" in path else 0
    main, perproc = restart_bytes(lmp, multiproc, borders, keep)
    if multiproc:
        write_atomic(path.replace("%", "base", 1), main, "restart file")
        write_atomic(path.replace("%", "0", 1), perproc, "restart file")
    else:
        write_atomic(path, main, "restart file")
    # fixes that keep their own restart file beside it (fix rigid infile: path.rigid)
    for fix in system.fixes:
        if getattr(fix, "restart_file", False):
            fix.write_restart_file(path)
