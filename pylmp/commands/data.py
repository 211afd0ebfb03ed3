"""read_data and write_data for atom_style sphere, in LAMMPS's data file format: what LAMMPS's
write_data writes pylmp reads, and what pylmp writes LAMMPS reads (numbers in shortest
round-trip form, so a file written and read back reproduces every double)."""

from __future__ import annotations

import math
import re
import time
from pathlib import Path

import numpy as np

from .. import domain
from ..arguments import Words, missing, options
from ..comm import warn_zero_comm_cutoff
from ..engine import tables
from ..errors import LammpsError
from ..formatting import fmt, fmt_general
from ..numeric import inumeric, numeric
from ..output.number_text import number_table_bytes
from ..registry import command
from ..restart.format import write_atomic
from .box import (
    PROCESSOR_GRID,
    box_message,
    check_2d_periodic_z,
    define_box,
    require_sphere,
)
from .create_atoms import remap

LAMMPS_VERSION = "22 Jul 2025"
EPSILON = 1.0e-6
FOUR_THIRDS_PI = 4.0 * math.pi / 3.0

SECTIONS = {
    "Atoms", "Velocities", "Ellipsoids", "Lines", "Triangles", "Bodies", "Bonds", "Angles",
    "Dihedrals", "Impropers", "Masses", "Pair Coeffs", "PairIJ Coeffs", "Bond Coeffs",
    "Angle Coeffs", "Dihedral Coeffs", "Improper Coeffs", "BondBond Coeffs",
    "BondAngle Coeffs", "MiddleBondTorsion Coeffs", "EndBondTorsion Coeffs",
    "AngleTorsion Coeffs", "AngleAngleTorsion Coeffs", "BondBond13 Coeffs",
    "AngleAngle Coeffs", "Atom Type Labels", "Bond Type Labels", "Angle Type Labels",
    "Dihedral Type Labels", "Improper Type Labels",
}
TOPOLOGY = ("bonds", "angles", "dihedrals", "impropers")
BONUS = ("ellipsoids", "lines", "triangles", "bodies")
FLOAT = r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?"
ATOM_COLUMNS = 7        # id type diameter density x y z
VELOCITY_COLUMNS = 7    # id vx vy vz omegax omegay omegaz
TABLE_CHUNK = 65536     # lines parsed at once by the vectorised reader


class _Reader:
    """Lines of a data file with LAMMPS's ReadData reading rules."""

    def __init__(self, path: str):
        try:
            self.lines = Path(path).read_text().splitlines()
        except OSError as err:
            raise LammpsError(f"Cannot open file {path}: {err.strerror}") from None
        self.i = 0

    def next(self) -> str | None:
        if self.i >= len(self.lines):
            return None
        self.i += 1
        return self.lines[self.i - 1]

    def take(self, n: int) -> list[str]:
        if self.i + n > len(self.lines):
            raise LammpsError("Unexpected end of data file")
        chunk = self.lines[self.i: self.i + n]
        self.i += n
        return chunk

    def keyword(self, line: str | None) -> tuple[str, str]:
        """ReadData::parse_keyword: from ``line`` on, the first non-blank, non-comment line is
        a section keyword with an optional ``# style``; the line after it is skipped."""
        while line is not None and (not line.strip() or line.strip().startswith("#")):
            line = self.next()
        if line is None:
            return "", ""
        self.next()
        text, _, hint = line.partition("#")
        return text.strip(), hint.strip()


_NOT_IN_SPHERE = {"bond": "bonds", "angle": "angles", "dihedral": "dihedrals",
                  "improper": "impropers"}


def _unknown_read_data_keyword(key: str) -> LammpsError:
    for kind, plural in _NOT_IN_SPHERE.items():
        if key in (f"extra/{kind}/types", f"extra/{kind}/per/atom"):
            return LammpsError(f"No {plural} allowed with atom style sphere")
    if key == "extra/special/per/atom":
        return LammpsError("No bonded interactions allowed with atom style sphere")
    return LammpsError(f"Unknown read_data keyword {key}")


MAXTAGINT = 2**31 - 1
ADD_MODES = ("append", "merge")


@command("read_data")
def read_data(lmp, args: list[str]) -> None:
    """read_data file [add append|merge|N] [offset toff boff aoff doff ioff] [shift Sx Sy Sz]
    [nocoeff] [extra/atom/types N] [group G] (src/read_data.cpp ReadData::command): with add,
    the atoms join the existing ones, the box becomes the union of the old box and the file's
    box + shift, atom IDs are offset (append: by the largest existing ID) and types by toff."""
    if not args:
        raise missing("read_data")
    system = lmp.system
    start = time.perf_counter()
    settings = {"coeffs": True, "group_bit": 0, "extra_types": 0, "add": None,
                "id_offset": 0, "toffset": None, "shift": None}
    fix_sections: dict[str, object] = {}   # section name -> the fix that reads it

    def read_fix(words: Words) -> None:
        words.need(3, "read_data fix")
        fix_id, _header_string, section = words.take(3)
        target = system.find_fix(fix_id)
        if target is None:
            raise LammpsError(f"Fix ID {fix_id} for read_data does not exist")
        if not hasattr(target, "read_data_section"):
            raise LammpsError(f"Read_data fix {fix_id} of style {target.style_name} exists "
                              "in LAMMPS but is not modelled by pylmp")
        fix_sections[section] = target

    def read_nocoeff(words: Words) -> None:
        settings["coeffs"] = False

    def read_group(words: Words) -> None:
        settings["group_bit"] = system.groups.create(words.word("read_data group"))

    def read_extra_types(words: Words) -> None:
        extra_types = words.int("read_data extra/atom/types")
        if extra_types < 0:
            raise LammpsError(f"Illegal read_data extra/atom/types value {extra_types}")
        settings["extra_types"] = extra_types

    def read_add(words: Words) -> None:
        mode = words.word("read_data add")
        if mode in ADD_MODES:
            settings["add"] = mode
            return
        offset = inumeric(mode)
        if offset > MAXTAGINT:
            raise LammpsError(f"Read data add IDoffset {offset} is too big")
        settings["add"] = "value"
        settings["id_offset"] = offset

    def read_offset(words: Words) -> None:
        words.need(5, "read_data offset")
        offsets = [words.int() for _ in range(5)]
        if min(offsets) < 0:
            raise LammpsError("Illegal read_data offset value(s)")
        settings["toffset"] = offsets[0]   # the other four offset topology this style lacks

    def read_shift(words: Words) -> None:
        words.need(3, "read_data shift")
        shift = [words.float() for _ in range(3)]
        if system.dimension == 2 and shift[2] != 0.0:
            raise LammpsError("Non-zero read_data shift z value for 2d simulation not allowed")
        settings["shift"] = shift

    options(Words(args, "read_data", pos=1),
            {"nocoeff": read_nocoeff, "group": read_group, "extra/atom/types": read_extra_types,
             "add": read_add, "offset": read_offset, "shift": read_shift, "fix": read_fix},
            _unknown_read_data_keyword)
    coeffs, group_bit, extra_types = (
        settings["coeffs"], settings["group_bit"], settings["extra_types"])
    add, shift = settings["add"], settings["shift"]
    check_2d_periodic_z(system)
    if system.box.defined and add is None:
        raise LammpsError(
            "Cannot use read_data without add keyword after simulation box is defined")
    if not system.box.defined and add is not None:
        raise LammpsError("Cannot use read_data add before simulation box is defined")
    if add is not None and system.box.triclinic:
        raise LammpsError("Read_data add to a triclinic box exists in LAMMPS but is not "
                          "modelled by pylmp")
    if settings["toffset"] is not None and add is None:
        raise LammpsError("Cannot use read_data offset without add keyword")
    if shift is not None and add is None:
        raise LammpsError("Cannot use read_data shift without add keyword")
    if add is not None and extra_types:
        raise LammpsError("Cannot use any read_data extra/*/types keyword with add keyword")
    reader = _Reader(args[0])
    require_sphere(system, "Read_data")
    atoms = system.atoms
    id_offset = atoms.max_id() if add == "append" and atoms.n else settings["id_offset"]
    toffset = settings["toffset"] or 0
    if add is None:
        system.ntimestep = 0
    lmp.out.message("Reading data file ...")
    header = _header(reader, _topology_allowed(system))
    lo, hi = header["lo"], header["hi"]
    if system.dimension == 2 and (lo[2] >= 0.0 or hi[2] <= 0.0):
        raise LammpsError("Read_data zlo/zhi for 2d simulation must straddle 0.0")
    if add is None:
        define_box(lmp, lo, hi, header["ntypes"] + extra_types, "  ", header.get("tilt"))
    else:
        if header.get("tilt") is not None:
            raise LammpsError("Read_data add of a triclinic data file exists in LAMMPS but is "
                              "not modelled by pylmp")
        _grow_box(lmp, lo, hi, shift or [0.0, 0.0, 0.0])
    lmp.out.message(PROCESSOR_GRID)

    natoms = header["natoms"]
    first = atoms.n
    atoms_read = False
    section, hint = header["keyword"]
    while section:
        if section == "Atoms":
            atoms_read = True
            lmp.out.message("  reading atoms ...")
            _atoms(lmp, reader.take(natoms), natoms, id_offset, toffset, shift)
        elif section == "Velocities":
            if not atoms_read:
                raise LammpsError("Must read Atoms before Velocities")
            lmp.out.message("  reading velocities ...")
            _velocities(lmp, reader.take(natoms), natoms, id_offset)
        elif section in fix_sections:
            # FixPropertyAtom::read_data_skip_lines: one line per atom of this file
            fix_sections[section].read_data_section(section, reader.take(natoms), id_offset)
        elif section == "Masses":
            if not system.atom_hybrid or len(system.atom_hybrid) < 2:
                raise LammpsError("Cannot set mass for atom style sphere")
            _masses(lmp, reader.take(header["ntypes"]), toffset)
        elif section in ("Pair Coeffs", "PairIJ Coeffs"):
            # as many lines as the file's own atom types (ReadData::ntypes)
            nfile = header["ntypes"]
            count = nfile if section == "Pair Coeffs" else nfile * (nfile + 1) // 2
            lines = reader.take(count)
            if coeffs:
                _pair_coeffs(lmp, section, lines, toffset)
        elif section in ("Ellipsoids", "Lines", "Triangles", "Bodies"):
            raise LammpsError(f"Invalid data file section: {section}")
        elif section in ("Bonds", "Angles", "Dihedrals", "Impropers") or section.endswith(
                "Coeffs"):
            raise LammpsError(f"Invalid data file section: {section}")
        elif section.endswith("Type Labels"):
            raise LammpsError(
                f"Data file section {section} exists in LAMMPS but is not modelled by pylmp")
        else:
            raise LammpsError(f"Unknown identifier in data file: {section}")
        section, hint = reader.keyword(reader.next())
    if natoms > 0 and not atoms_read:
        raise LammpsError("No valid atoms found in data file")
    if group_bit:
        atoms.mask[first:] |= group_bit
    if domain.shrink_wrapped(system):
        domain.reset_box(system)
    lmp.out.message(f"  read_data CPU = {time.perf_counter() - start:.3f} seconds")


def _grow_box(lmp, lo, hi, shift) -> None:
    """read_data add: the box becomes the union of the existing box and the file's box moved
    by shift. LAMMPS warns about image flags whenever the box changes (its check of the
    flags never clears the flag it starts with)."""
    system = lmp.system
    box = system.box
    old_lo, old_hi = box.lo.copy(), box.hi.copy()
    new_lo = [min(float(box.lo[d]), lo[d] + shift[d]) for d in range(3)]
    new_hi = [max(float(box.hi[d]), hi[d] + shift[d]) for d in range(3)]
    if any(new_lo[d] != old_lo[d] or new_hi[d] != old_hi[d] for d in range(3)):
        lmp.out.warning("Non-zero image flags with growing box can produce bad coordinates")
    box.lo = np.array(new_lo)
    box.hi = np.array(new_hi)
    lmp.out.message(box_message("  ", system))
    domain.set_initial_box(system)


def _topology_allowed(system) -> bool:
    """A hybrid with a molecular sub-style takes bonds and the rest in LAMMPS."""
    return any(s in ("bond", "angle", "molecular", "full") for s in system.atom_hybrid or ())


def _header(reader: _Reader, topology_allowed: bool = False) -> dict:
    """ReadData::header: counts and box bounds up to the first section keyword."""
    if reader.next() is None:
        raise LammpsError("Unexpected end of data file")
    info = {"natoms": 0, "ntypes": 0, "lo": [-0.5, -0.5, -0.5], "hi": [0.5, 0.5, 0.5]}
    counts = {}
    line = None
    while True:
        raw = reader.next()
        if raw is None:
            line = None
            break
        text = raw.split("#", 1)[0]
        if not text.strip():
            continue
        words = text.split()
        padded = text + " "
        m_count = re.match(r"^\s*\d+\s+(atoms|atom\s+types|bonds|angles|dihedrals|impropers|"
                           r"ellipsoids|lines|triangles|bodies|bond\s+types|angle\s+types|"
                           r"dihedral\s+types|improper\s+types)\s", padded)
        m_box = re.match(rf"^\s*{FLOAT}\s+{FLOAT}\s+([xyz])lo\s+\1hi\s", padded)
        if m_count:
            key = " ".join(m_count.group(1).split())
            counts[key] = int(words[0])
        elif m_box:
            d = "xyz".index(m_box.group(1))
            info["lo"][d] = numeric(words[0])
            info["hi"][d] = numeric(words[1])
        elif re.match(rf"^\s*{FLOAT}\s+{FLOAT}\s+{FLOAT}\s+xy\s+xz\s+yz\s", padded):
            info["tilt"] = [numeric(w) for w in words[:3]]
        elif re.search(r"extra (bond|angle|dihedral|improper|special) per atom", text):
            pass   # reserves room for topology, which atom style sphere never stores
        else:
            line = raw
            break
    for kind in BONUS:
        if counts.get(kind):
            raise LammpsError(f"No {kind} allowed with this atom style")
    section = reader.keyword(line)
    if section[0] and section[0] not in SECTIONS:
        raise LammpsError(f"Unknown identifier in data file: {section[0]}")
    for kind in TOPOLOGY:
        if counts.get(kind) or counts.get(kind[:-1] + " types"):
            if topology_allowed:
                raise LammpsError(f"Data files with {kind} exist in LAMMPS but are not "
                                  "modelled by pylmp")
            raise LammpsError(f"No {kind} allowed with this atom style")
    info["natoms"] = counts.get("atoms", 0)
    info["ntypes"] = counts.get("atom types", 0)
    info["keyword"] = section
    return info


def _table_values(lines: list[str], nwords: int, int_columns: tuple[int, ...]):
    """The section as (rows, len(int_columns)) int64 and (rows, rest) float64 arrays, when
    every line is ``nwords`` plain decimal numbers (no comment, no blank line, no
    nan/inf/hex, each integer column integral); else None and the caller reads it line by
    line with LAMMPS's checks and messages. Read in chunks to keep the text's copies
    small."""
    float_columns = [c for c in range(nwords) if c not in int_columns]
    ints = np.empty((len(lines), len(int_columns)), dtype=np.int64)
    floats = np.empty((len(lines), len(float_columns)))
    for start in range(0, len(lines), TABLE_CHUNK):
        text = "\n".join(lines[start: start + TABLE_CHUNK])
        if not tables.plain_numbers(text, nwords):
            return None
        words = text.split()
        count = len(words) // nwords
        try:
            for k, c in enumerate(int_columns):
                ints[start: start + count, k] = np.fromiter(
                    map(int, words[c::nwords]), dtype=np.int64, count=count)
            for k, c in enumerate(float_columns):
                floats[start: start + count, k] = np.fromiter(
                    map(float, words[c::nwords]), dtype=np.float64, count=count)
        except (ValueError, OverflowError):
            return None
    if not np.isfinite(floats).all():
        return None
    return ints, floats


def _masses(lmp, lines: list[str], toffset: int) -> None:
    """ReadData::mass for a hybrid with per-type masses: ``type mass`` lines."""
    from .atom_style import set_type_masses

    system = lmp.system
    lmp.out.message("  reading masses ...")
    for line in lines:
        words = line.split("#", 1)[0].split()
        if len(words) != 2:
            raise LammpsError(f"Invalid format in Masses section of data file: {line.strip()}")
        itype = inumeric(words[0]) + toffset
        mass_one = numeric(words[1])
        if itype < 1 or itype > system.atoms.ntypes:
            raise LammpsError(f"Invalid type {itype} in Masses section of data file: "
                              f"{line.strip()}")
        if mass_one <= 0.0:
            raise LammpsError(f"Invalid mass value {fmt(mass_one)} in Masses section of data "
                              f"file: {line.strip()}")
        set_type_masses(system, itype, itype, mass_one)


def _atoms(lmp, lines: list[str], natoms: int, id_offset: int = 0, toffset: int = 0,
           shift=None) -> None:
    """Atom::data_atoms + AtomVecSphere::data_atom_post: id type diameter density x y z
    [ix iy iz]; coordinates moved by read_data's shift, then wrapped into periodic dimensions
    with their image flags; IDs and types offset as read_data add and offset ask. A hybrid
    style's lines (id type x y z, then its sub-styles' values) are read as sphere lines plus
    the molecule IDs and charges they carry."""
    if lmp.system.atom_hybrid:
        _hybrid_atoms(lmp, lines, natoms, id_offset, toffset, shift)
        return
    if natoms and _atoms_table(lmp, lines, natoms, id_offset, toffset, shift):
        return
    system = lmp.system
    box = system.box
    location = "Atoms section of data file"
    if natoms == 0:
        lmp.out.message("  0 atoms")
        return
    first = lines[0].split()
    nwords = next((k for k, w in enumerate(first) if w.startswith("#")), len(first))
    if nwords not in (ATOM_COLUMNS, ATOM_COLUMNS + 3):
        raise LammpsError(f"Incorrect format in {location}: {lines[0].strip()}")
    imageflag = nwords == ATOM_COLUMNS + 3
    periodic = [box.boundary[d][0] == "p" for d in range(3)]
    sublo = [float(v) for v in box.lo]
    subhi = [float(v) for v in box.hi]
    for d in range(3):
        if periodic[d]:
            eps = float(box.hi[d] - box.lo[d]) * EPSILON
            sublo[d] -= eps
            subhi[d] += eps
    eps_tri = [EPSILON if periodic[d] else 0.0 for d in range(3)]
    reset_image = [False, False, False]
    rows = []
    for number, line in enumerate(lines, start=1):
        values = line.split()
        if not values or values[0].startswith("#"):
            continue
        if len(values) < nwords or (len(values) > nwords and not values[nwords].startswith("#")):
            raise LammpsError(f"Incorrect format in {location}: {line.strip()}")
        image = [0, 0, 0]
        if imageflag:
            image = [inumeric(w) for w in values[nwords - 3: nwords]]
            if system.dimension == 2 and image[2] != 0:
                raise LammpsError("Z-direction image flag must be 0 for 2d-systems")
            for d in range(3):
                if not periodic[d] and image[d] != 0:
                    reset_image[d] = True
                    image[d] = 0
        x = [numeric(w) for w in values[4:7]]
        if shift is not None:
            x = [x[d] + shift[d] for d in range(3)]
        if box.triclinic:
            xrow, irow = np.array([x]), np.array([image], np.int32)
            domain.remap_coords(xrow, irow, box)
            x, image = list(xrow[0]), [int(v) for v in irow[0]]
            lamda = domain.x2lamda_box(xrow, box)[0]
            if not all(-eps_tri[d] <= lamda[d] < 1.0 + eps_tri[d] for d in range(3)):
                continue
        else:
            x, image = remap(box, x, image)
            if not all(sublo[d] <= x[d] < subhi[d] for d in range(3)):
                continue
        atom_id = inumeric(values[0])
        if atom_id <= 0:
            raise LammpsError(f"Invalid atom ID {atom_id} in line {number} of {location}")
        atom_id += id_offset
        itype = inumeric(values[1]) + toffset
        if itype < 1 or itype > system.atoms.ntypes:
            raise LammpsError(f"Invalid atom type {itype} in {location}: {line.strip()}")
        radius = 0.5 * numeric(values[2])
        rmass = numeric(values[3])
        if radius > 0.0:
            rmass *= FOUR_THIRDS_PI * radius * radius * radius
        if rmass <= 0.0:
            raise LammpsError("Invalid density in Atoms section of data file")
        rows.append((atom_id, itype, radius, rmass, x, image))
    for d, axis in enumerate("xyz"):
        if reset_image[d]:
            lmp.out.warning(f"Non-zero imageflag(s) in {axis} direction for non-periodic "
                            "boundary reset to zero")
    atoms = system.atoms
    n_before = atoms.n
    if rows:
        new = atoms.add(len(rows))
        atoms.id[new] = [r[0] for r in rows]
        atoms.type[new] = [r[1] for r in rows]
        atoms.radius[new] = [r[2] for r in rows]
        atoms.rmass[new] = [r[3] for r in rows]
        atoms.x[new] = [r[4] for r in rows]
        atoms.image[new] = [r[5] for r in rows]
        atoms.mask[new] = 1
    lmp.out.message(f"  {atoms.n - n_before} atoms")
    if atoms.n - n_before != natoms:
        raise LammpsError("Did not assign all atoms correctly")
    # Atom::tag_check: IDs repeat when the largest is below the count (read_data add merge
    # may repeat IDs without reaching that)
    if atoms.max_id() < atoms.n:
        raise LammpsError("Duplicate atom IDs exist")


def _hybrid_atoms(lmp, lines, natoms, id_offset, toffset, shift) -> None:
    from .atom_style import hybrid_columns

    system = lmp.system
    columns = hybrid_columns(system)
    names = [name for name, _ in columns]
    nvalues = 5 + len(columns)
    sphere_lines = []
    extras = []
    for line in lines:
        words = line.split("#", 1)[0].split()
        if not words:
            continue
        if len(words) not in (nvalues, nvalues + 3):
            raise LammpsError(f"Incorrect format in Atoms section of data file: {line.strip()}")
        values = dict(zip(names, words[5:nvalues]))
        sphere_lines.append(" ".join(words[:2] + [values["diameter"], values["density"]]
                                     + words[2:5] + words[nvalues:]))
        extras.append((inumeric(words[0]) + id_offset, values))
    atoms = system.atoms
    first = atoms.n
    _atoms(_SphereView(lmp), sphere_lines, natoms, id_offset, toffset, shift)
    row_of = {int(t): first + i for i, t in enumerate(atoms.id[first:])}
    for atom_id, values in extras:
        row = row_of.get(atom_id)
        if row is None:
            continue
        if "molecule" in values:
            atoms.molecule[row] = inumeric(values["molecule"])
        if "q" in values:
            atoms.optional("q")[row] = numeric(values["q"])


class _SphereView:
    """The interpreter as _atoms sees it for a hybrid's lines rewritten in sphere order."""

    def __init__(self, lmp):
        self._lmp = lmp
        self.system = _SystemView(lmp.system)
        self.out = lmp.out


class _SystemView:
    def __init__(self, system):
        self._system = system

    def __getattr__(self, name):
        return None if name == "atom_hybrid" else getattr(self._system, name)


def _atoms_table(lmp, lines: list[str], natoms: int, id_offset: int = 0, toffset: int = 0,
                 shift=None) -> bool:
    """_atoms for a plain table, vectorised; False (nothing done) when the table is not plain
    or holds anything the line-by-line reader reports (it then reports it)."""
    system = lmp.system
    box = system.box
    atoms = system.atoms
    nwords = len(lines[0].split())
    if nwords not in (ATOM_COLUMNS, ATOM_COLUMNS + 3):
        return False
    imageflag = nwords == ATOM_COLUMNS + 3
    table = _table_values(lines, nwords, (0, 1, 7, 8, 9) if imageflag else (0, 1))
    if table is None:
        return False
    ints, floats = table
    image = ints[:, 2:5].astype(np.int32) if imageflag else np.zeros((len(lines), 3), np.int32)
    periodic = [box.boundary[d][0] == "p" for d in range(3)]
    if system.dimension == 2 and (image[:, 2] != 0).any():
        return False
    reset_image = [not periodic[d] and bool((image[:, d] != 0).any()) for d in range(3)]
    for d in range(3):
        if reset_image[d]:
            image[:, d] = 0
    x = floats[:, 2:5].copy()
    if shift is not None:
        x += np.asarray(shift)
    domain.remap_coords(x, image, box)
    keep = np.ones(len(lines), dtype=bool)
    # a triclinic box tests lamda coordinates with EPSILON itself as the margin
    coord = domain.x2lamda_box(x, box) if box.triclinic else x
    for d in range(3):
        lo, hi = (0.0, 1.0) if box.triclinic else (float(box.lo[d]), float(box.hi[d]))
        if periodic[d]:
            eps = EPSILON if box.triclinic else (hi - lo) * EPSILON
            lo, hi = lo - eps, hi + eps
        keep &= (coord[:, d] >= lo) & (coord[:, d] < hi)
    ids, types = ints[keep, 0], ints[keep, 1] + toffset
    radius = 0.5 * floats[keep, 0]
    density = floats[keep, 1]
    rmass = np.where(radius > 0.0, density * (FOUR_THIRDS_PI * radius * radius * radius),
                     density)
    if (ids <= 0).any() or (types < 1).any() or (types > atoms.ntypes).any() or \
            (rmass <= 0.0).any():
        return False
    for d, axis in enumerate("xyz"):
        if reset_image[d]:
            lmp.out.warning(f"Non-zero imageflag(s) in {axis} direction for non-periodic "
                            "boundary reset to zero")
    new = atoms.add(len(ids))
    atoms.id[new] = ids + id_offset
    atoms.type[new] = types
    atoms.radius[new] = radius
    atoms.rmass[new] = rmass
    atoms.x[new] = x[keep]
    atoms.image[new] = image[keep]
    atoms.mask[new] = 1
    lmp.out.message(f"  {len(ids)} atoms")
    if len(ids) != natoms:
        raise LammpsError("Did not assign all atoms correctly")
    if atoms.max_id() < atoms.n:   # Atom::tag_check, as _atoms
        raise LammpsError("Duplicate atom IDs exist")
    return True


def _velocities(lmp, lines: list[str], natoms: int, id_offset: int = 0) -> None:
    if natoms and _velocities_table(lmp, lines, natoms, id_offset):
        return
    atoms = lmp.system.atoms
    # Atom::map_set: an ID that repeats maps to its first row
    where = {int(t): i for i, t in reversed(list(enumerate(atoms.id)))}
    max_id = atoms.max_id()
    for line in lines:
        values = line.split("#", 1)[0].split()
        if not values:
            continue
        if len(values) != VELOCITY_COLUMNS:
            raise LammpsError(
                f"Incorrect format in Velocities section of data file: {line.strip()}")
        atom_id = inumeric(values[0]) + id_offset
        if atom_id <= 0 or atom_id > max_id:
            raise LammpsError(
                f"Invalid atom ID {atom_id} in Velocities section of data file: {line}")
        row = where.get(atom_id)
        if row is not None:
            atoms.v[row] = [numeric(w) for w in values[1:4]]
            atoms.omega[row] = [numeric(w) for w in values[4:7]]
    lmp.out.message(f"  {natoms} velocities")


def _velocities_table(lmp, lines: list[str], natoms: int, id_offset: int = 0) -> bool:
    """_velocities for a plain table, vectorised; False when the line-by-line reader must
    read (and report on) it."""
    atoms = lmp.system.atoms
    table = _table_values(lines, VELOCITY_COLUMNS, (0,))
    if table is None:
        return False
    ints, floats = table
    ids = ints[:, 0] + id_offset
    max_id = atoms.max_id()
    if (ids <= 0).any() or (ids > max_id).any():
        return False
    row_of = np.full(max_id + 1, -1, dtype=np.int64)
    # Atom::map_set: an ID that repeats maps to its first row (the last write wins)
    row_of[atoms.id[::-1]] = np.arange(atoms.n)[::-1]
    rows = row_of[ids]
    known = rows >= 0
    atoms.v[rows[known]] = floats[known, 0:3]
    atoms.omega[rows[known]] = floats[known, 3:6]
    lmp.out.message(f"  {natoms} velocities")
    return True


def _pair_coeffs(lmp, section: str, lines: list[str], toffset: int = 0) -> None:
    """Each line's coefficients go to the pair style's coeff, as a pair_coeff command (type
    numbers moved by read_data's type offset)."""
    pair = lmp.system.pair
    if pair is None:
        raise LammpsError(f"Must define pair_style before {section}")
    for line in lines:
        words = line.split("#", 1)[0].split()
        if not words:
            continue
        ntype_words = 1 if section == "Pair Coeffs" else 2
        if toffset:
            words[:ntype_words] = [str(inumeric(w) + toffset) for w in words[:ntype_words]]
        if section == "Pair Coeffs":
            pair.coeff([words[0], words[0]] + words[1:])
        else:
            pair.coeff(words)


@command("write_data")
def write_data(lmp, args: list[str]) -> None:
    system = lmp.system
    system.require_box("Write_data")
    if not args:
        raise missing("write_data")
    noinit = False
    fixes = True
    for key in args[1:]:
        if key == "nofix":
            fixes = False
            continue
        if key in ("nocoeff", "nolabelmap"):
            continue   # sphere data files carry no coefficients or labels
        if key == "noinit":
            noinit = True
            continue
        if key in ("pair", "types", "triclinic/general"):
            raise LammpsError(
                f"Write_data keyword {key} exists in LAMMPS but is not modelled by pylmp")
        raise LammpsError(f"Unknown write_data keyword: {key}")
    path = args[0].replace("*", str(system.ntimestep))
    if not noinit:
        lmp.out.message("System init for write_data ...")
        prepare_for_output(lmp)
    write_atomic(path, data_file_bytes(system, fixes), "data file")


def prepare_for_output(lmp, what: str = "data") -> None:
    """What write_data does before writing: lmp->init(), then wrap atoms into periodic
    dimensions, shrink-wrap, and drop atoms outside non-periodic bounds (Comm::exchange)."""
    from ..verlet import init

    system = lmp.system
    init(lmp)
    with domain.lamda_frame(system):
        domain.pbc(system)
        domain.reset_box(system)
        warn_zero_comm_cutoff(lmp)
        natoms = system.atoms.n
        domain.exchange(system)
    if system.atoms.n != natoms:
        raise LammpsError(f"Atom count is inconsistent, cannot write {what} file")


def data_file_bytes(system, fixes: bool = True) -> bytes:
    """The data file write_data writes (ASCII); ``fixes``: with the sections of fixes that
    write one (fix property/atom, unless its writedata is no), after Velocities as LAMMPS
    orders them. The atom tables come as bytes, the other lines as text."""
    atoms = system.atoms
    box = system.box
    out = [f"LAMMPS data file via write_data, version {LAMMPS_VERSION}, "
           f"timestep = {system.ntimestep}, units = {system.units.style}",
           "", f"{atoms.n} atoms", f"{atoms.ntypes} atom types", ""]
    for d, axis in enumerate("xyz"):
        out.append(f"{fmt(box.lo[d])} {fmt(box.hi[d])} {axis}lo {axis}hi")
    if box.triclinic:
        out.append(f"{fmt(box.tilt[0])} {fmt(box.tilt[1])} {fmt(box.tilt[2])} xy xz yz")
    hybrid = system.atom_hybrid
    if hybrid and len(hybrid) > 1:
        # per-type masses, 0 where never set (LAMMPS writes them so, and cannot read them back)
        masses = system.mass_by_type
        out += ["", "Masses", ""] + [
            f"{t} {fmt_general(masses[t], 16) if masses is not None and len(masses) > t else 0}"
            for t in range(1, atoms.ntypes + 1)]
    if atoms.n:
        radius, rmass = atoms.radius, atoms.rmass
        with np.errstate(divide="ignore", invalid="ignore"):
            density = np.where(radius != 0.0,
                               rmass / (FOUR_THIRDS_PI * radius * radius * radius), rmass)
        # AtomVec::write_data: per-atom scalars as {:.16}, vectors as {}
        if hybrid:
            out += ["", "Atoms # hybrid", "", _hybrid_table(system, density)]
        else:
            out += ["", "Atoms # sphere", "",
                    _table("%d %d %.16g %.16g %r %r %r %d %d %d",
                           [atoms.id, atoms.type, 2.0 * radius, density, atoms.x[:, 0],
                            atoms.x[:, 1], atoms.x[:, 2], atoms.image[:, 0],
                            atoms.image[:, 1], atoms.image[:, 2]])]
        out += ["", "Velocities", "",
                _table("%d %r %r %r %r %r %r",
                       [atoms.id, atoms.v[:, 0], atoms.v[:, 1], atoms.v[:, 2],
                        atoms.omega[:, 0], atoms.omega[:, 1], atoms.omega[:, 2]])]
    if fixes:
        for fix in system.fixes:
            if getattr(fix, "write_data", False) and hasattr(fix, "data_section_text"):
                out += ["", fix.data_section_keyword(), ""]
                if atoms.n:
                    out.append(fix.data_section_text())
    return b"\n".join(part if isinstance(part, bytes) else part.encode()
                      for part in out) + b"\n"


def _hybrid_table(system, density) -> str | bytes:
    """AtomVecHybrid::write_data: id type x y z, then each sub-style's values in order."""
    from .atom_style import hybrid_columns

    atoms = system.atoms
    specs = ["%d", "%d", "%r", "%r", "%r"]
    columns = [atoms.id, atoms.type, atoms.x[:, 0], atoms.x[:, 1], atoms.x[:, 2]]
    values = {"diameter": 2.0 * atoms.radius, "density": density,
              "molecule": atoms.molecule, "q": atoms.optional("q")}
    for name, kind in hybrid_columns(system):
        specs.append("%d" if kind == "int" else "%.16g")
        columns.append(values[name])
    specs += ["%d", "%d", "%d"]
    columns += [atoms.image[:, 0], atoms.image[:, 1], atoms.image[:, 2]]
    return _table(" ".join(specs), columns)


def _table(spec: str, columns: list[np.ndarray]) -> str | bytes:
    """One line per atom: %r is repr, the shortest round-trip digits, and {fmt}'s {} drops
    repr's trailing ``.0`` (%.16g never leaves one, integers have no point). Non-finite
    values take the per-value formatters (their sign of NaN)."""
    if all(np.isfinite(c).all() for c in columns if c.dtype.kind == "f"):
        return number_table_bytes(spec.split(), columns)
    convert = [fmt if word == "%r" else (lambda v: fmt_general(v, 16)) if word == "%.16g"
               else str for word in spec.split()]
    return "\n".join(" ".join(f(v) for f, v in zip(convert, row))
                     for row in zip(*[c.tolist() for c in columns]))
