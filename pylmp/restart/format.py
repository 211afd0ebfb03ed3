"""LAMMPS's binary restart format, byte for byte (src/lmprestart.h, src/write_restart.cpp,
src/read_restart.cpp of the 22 Jul 2025 release).

A file is: the magic string, the endian flag, the format revision; then sections of
(int flag, value) records each closed by flag -1 (header, type arrays, force fields, file
layout), with the group names and the fix records between them; then PERPROC chunks of
per-atom doubles; and the magic string once more at the very end, so that a truncated file is
recognised. Everything is native little-endian: int 4 bytes, bigint 8, double 8.
"""

from __future__ import annotations

import enum
import os
import struct
from pathlib import Path

import numpy as np

from ..errors import LammpsError

MAGIC_STRING = b"LammpS RestartT\0"
ENDIAN = 0x0001
ENDIANSWAP = 0x1000
FORMAT_REVISION = 3

# section and header flags (the enum of lmprestart.h, in its order)
Flag = enum.IntEnum("Flag", """
VERSION SMALLINT TAGINT BIGINT UNITS NTIMESTEP DIMENSION NPROCS PROCGRID NEWTON_PAIR
NEWTON_BOND XPERIODIC YPERIODIC ZPERIODIC BOUNDARY ATOM_STYLE NATOMS NTYPES NBONDS NBONDTYPES
BOND_PER_ATOM NANGLES NANGLETYPES ANGLE_PER_ATOM NDIHEDRALS NDIHEDRALTYPES DIHEDRAL_PER_ATOM
NIMPROPERS NIMPROPERTYPES IMPROPER_PER_ATOM TRICLINIC BOXLO BOXHI XY XZ YZ SPECIAL_LJ
SPECIAL_COUL MASS PAIR BOND ANGLE DIHEDRAL IMPROPER MULTIPROC MPIIO PROCSPERFILE PERPROC
IMAGEINT BOUNDMIN TIMESTEP ATOM_ID ATOM_MAP_STYLE ATOM_MAP_USER ATOM_SORTFREQ ATOM_SORTBIN
COMM_MODE COMM_CUTOFF COMM_VEL NO_PAIR EXTRA_BOND_PER_ATOM EXTRA_ANGLE_PER_ATOM
EXTRA_DIHEDRAL_PER_ATOM EXTRA_IMPROPER_PER_ATOM EXTRA_SPECIAL_PER_ATOM ATOM_MAXSPECIAL
NELLIPSOIDS NLINES NTRIS NBODIES ATIME ATIMESTEP LABELMAP TRICLINIC_GENERAL ROTATE_G2R
NEWTON_EXTRA
""", start=0)
# NEWTON_EXTRA: the one-int record the 22 Jul 2025 release writes after ATOM_MAXSPECIAL (0 in
# every file it writes); read and written back as LAMMPS does

BOUNDARY_CODES = {"p": 0, "f": 1, "s": 2, "m": 3}
BOUNDARY_KINDS = {v: k for k, v in BOUNDARY_CODES.items()}

IMGMAX = 512
IMGBITS = 10
IMGMASK = (1 << IMGBITS) - 1


class RestartWriter:
    """Builds a restart file's bytes in memory (written to disk in one go, see write_atomic)."""

    def __init__(self):
        self.parts: list[bytes] = []

    def raw(self, data: bytes) -> None:
        self.parts.append(data)

    def int(self, value: int) -> None:
        self.parts.append(struct.pack("<i", value))

    def bigint(self, value: int) -> None:
        self.parts.append(struct.pack("<q", value))

    def double(self, value: float) -> None:
        self.parts.append(struct.pack("<d", value))

    def string(self, text: str) -> None:
        data = text.encode() + b"\0"
        self.int(len(data))
        self.parts.append(data)

    def flag_int(self, flag: int, value: int) -> None:
        self.int(flag)
        self.int(value)

    def flag_bigint(self, flag: int, value: int) -> None:
        self.int(flag)
        self.bigint(value)

    def flag_double(self, flag: int, value: float) -> None:
        self.int(flag)
        self.double(value)

    def flag_string(self, flag: int, text: str) -> None:
        self.int(flag)
        self.string(text)

    def flag_int_vec(self, flag: int, values) -> None:
        self.int(flag)
        self.int(len(values))
        self.parts.append(np.asarray(values, "<i4").tobytes())

    def flag_double_vec(self, flag: int, values) -> None:
        self.int(flag)
        self.int(len(values))
        self.parts.append(np.asarray(values, "<f8").tobytes())

    def bytes(self) -> bytes:
        return b"".join(self.parts)


class RestartReader:
    """Reads a restart file's records with read_restart.cpp's conventions: an int or bigint
    past the end reads as -1, a double as 0.0; strings and vectors past the end are errors."""

    def __init__(self, path: str):
        self.path = path
        try:
            self.data = Path(path).read_bytes()
        except OSError as exc:
            raise LammpsError(f"Cannot open restart file {path}: {exc.strerror}") from None
        self.pos = 0

    def _take(self, n: int) -> bytes | None:
        if self.pos + n > len(self.data):
            self.pos = len(self.data)
            return None
        chunk = self.data[self.pos: self.pos + n]
        self.pos += n
        return chunk

    def _need(self, n: int) -> bytes:
        chunk = self._take(n)
        if chunk is None:
            raise LammpsError(f"Unexpected end of file while reading file '{self.path}'")
        return chunk

    def int(self) -> int:
        chunk = self._take(4)
        return -1 if chunk is None else struct.unpack("<i", chunk)[0]

    def bigint(self) -> int:
        chunk = self._take(8)
        return -1 if chunk is None else struct.unpack("<q", chunk)[0]

    def double(self) -> float:
        chunk = self._take(8)
        return 0.0 if chunk is None else struct.unpack("<d", chunk)[0]

    def string(self) -> str:
        n = self.int()
        if n < 0:
            raise LammpsError("Illegal size string or corrupt restart")
        return self._need(n).split(b"\0", 1)[0].decode(errors="replace")

    def int_vec(self, n: int) -> np.ndarray:
        if n < 0:
            raise LammpsError("Illegal size integer vector read requested")
        return np.frombuffer(self._need(4 * n), "<i4").copy()

    def double_vec(self, n: int) -> np.ndarray:
        if n < 0:
            raise LammpsError("Illegal size double vector read requested")
        return np.frombuffer(self._need(8 * n), "<f8").copy()

    def chars(self, n: int) -> bytes:
        return self._need(n)

    # -- the file's frame ---------------------------------------------------------------------
    def preamble(self) -> int:
        """ReadRestart::magic_string, endian, format_revision, check_eof_magic: the revision."""
        head = self._take(len(MAGIC_STRING))
        if head is None or head != MAGIC_STRING:
            raise LammpsError("Invalid LAMMPS restart file")
        endian = self.int()
        if endian != ENDIAN:
            if endian == ENDIANSWAP:
                raise LammpsError("Restart file byte ordering is swapped")
            raise LammpsError("Restart file byte ordering is not recognized")
        revision = self.int()
        if revision >= 1 and not self.data.endswith(MAGIC_STRING):
            raise LammpsError("Incomplete or corrupted LAMMPS restart file")
        return revision


def pack_image(image: np.ndarray) -> np.ndarray:
    """imageint (32 bits): ix+IMGMAX | (iy+IMGMAX) << 10 | (iz+IMGMAX) << 20."""
    image = image.astype(np.int64)
    return (((image[:, 0] + IMGMAX) & IMGMASK) | (((image[:, 1] + IMGMAX) & IMGMASK) << IMGBITS)
            | (((image[:, 2] + IMGMAX) & IMGMASK) << (2 * IMGBITS)))


def unpack_image(packed: np.ndarray) -> np.ndarray:
    packed = packed.astype(np.int64)
    return np.stack([(packed & IMGMASK) - IMGMAX, ((packed >> IMGBITS) & IMGMASK) - IMGMAX,
                     ((packed >> (2 * IMGBITS)) & IMGMASK) - IMGMAX], axis=1).astype(np.int32)


def as_ubuf(values: np.ndarray) -> np.ndarray:
    """Integers stored in a double slot bit for bit (LAMMPS's ubuf)."""
    return np.asarray(values, np.int64).view(np.float64)


def from_ubuf(values: np.ndarray) -> np.ndarray:
    return np.ascontiguousarray(values, np.float64).view(np.int64)


# A hook tests use to interrupt a write between its first and its last byte.
_write_hook = None


def write_atomic(path: str, data: bytes, what: str) -> None:
    """Write ``data`` to a temporary file beside ``path``, flush it to disk, and rename it over
    ``path``: a crash or kill mid-write leaves any old file whole (beyond LAMMPS, which
    truncates the old file first)."""
    target = Path(path)
    tmp = target.with_name(f".{target.name}.tmp{os.getpid()}")
    try:
        fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o666)
    except OSError as exc:
        raise LammpsError(f"Cannot open {what} {path}: {exc.strerror}") from None
    try:
        with os.fdopen(fd, "wb") as fp:
            half = len(data) // 2
            fp.write(data[:half])
            if _write_hook is not None:
                fp.flush()
                _write_hook(tmp)
            fp.write(data[half:])
            fp.flush()
            os.fsync(fp.fileno())
        os.replace(tmp, target)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
