"""Molecule templates (LAMMPS's Molecule class, src/molecule.cpp): the files the ``molecule``
command reads, and the properties fix pour, fix rigid/small and create_atoms take from them.

A ``molecule ID file1 [keywords] file2 [keywords] ...`` command makes a *set*: one
``MoleculeTemplate`` per file, kept in ``system.molecules[ID]`` as a list in file order (LAMMPS's
``atom->molecules[i .. i+nset-1]``). Per template (0-based atom index ``i``; arrays are numpy,
None where the file has no such section):

- ``natoms``, ``ntypes`` (largest type, toff applied), ``nmolecules`` (largest molecule ID, 1
  without a Molecules section), ``nfragments``, ``fragment_names``, ``fragment_mask``
  (nfragments x natoms bools);
- ``x`` (natoms, 3) float64 [xflag], ``type`` (natoms,) int32 [typeflag], ``molecule``
  (natoms,) int64 [moleculeflag], ``q`` [qflag], ``radius`` (half the diameter) [radiusflag],
  ``rmass`` [rmassflag], ``maxradius``; all lengths scaled by ``sizescale``, masses by its cube;
- the derived geometry, computed on request in LAMMPS's order and arithmetic, each method
  idempotent like LAMMPS's flags:
  ``compute_center()``: ``center``, ``dx`` (x - center), ``molradius``;
  ``compute_mass()``: ``masstotal`` (unless the header gave ``mass``);
  ``compute_com()``: ``com`` (unless the header gave it), ``dxcom``, ``comatom`` (1-based atom
  nearest the COM), ``maxextent``;
  ``compute_inertia()`` (after compute_com): ``itensor`` (xx yy zz yz xz xy, unless the header
  gave ``inertia``), principal ``inertia``, axes ``ex``/``ey``/``ez``, ``quat`` (w x y z),
  ``dxbody`` (dxcom in the body frame).

LAMMPS reads each file twice (sizes, then values), so its structural errors come before its
value errors; ``_read`` does the same passes.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np

from .errors import LammpsError, more_info
from .formatting import fmt
from .math_eigen import exyz_to_q, jacobi3, transpose_matvec
from .numeric import inumeric

EPSILON = 1.0e-7
BIG = 1.0e20
SINERTIA = 0.4          # moment of inertia prefactor of a sphere

_F = r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?"
_INT_WORD = re.compile(r"^[+-]?\d+$")
_FLOAT_WORD = re.compile(rf"^{_F}$")
_COUNTS = ("atoms", "bonds", "angles", "dihedrals", "impropers", "fragments")
_DATA_SECTIONS = ("Atoms", "Velocities", "Pair Coeffs", "Bond Coeffs", "Angle Coeffs",
                  "Dihedral Coeffs", "Improper Coeffs")
_TOPOLOGY = {"Bonds": ("bond", 4), "Angles": ("angle", 5), "Dihedrals": ("dihedral", 6),
             "Impropers": ("improper", 6)}
_NOT_MODELLED = ("Special Bond Counts", "Special Bonds", "Shake Flags", "Shake Atoms",
                 "Shake Bond Types", "Body Integers", "Body Doubles", "Dipoles")
_LETTERS = re.compile(r"^[A-Za-z ]+$")


class _TokenError(Exception):
    """LAMMPS's TokenizerException: its what() text."""


def _int(word: str) -> int:
    if not _INT_WORD.match(word):
        raise _TokenError(f"Not a valid integer number: '{word}'")
    return int(word)


def _double(word: str) -> float:
    if not _FLOAT_WORD.match(word):
        raise _TokenError(f"Not a valid floating-point number: '{word}'")
    return float(word)


def _uncommented(line: str) -> list[str]:
    """utils::trim_comment + ValueTokenizer: the words before a '#'."""
    return line.split("#", 1)[0].split()


def _is_type(word: str) -> int:
    """utils::is_type: 0 a number, 1 a type label, -1 neither."""
    if not word or word[0].isspace():
        return -1
    if _INT_WORD.match(word) and word[0] not in "+-":
        return 0
    if word[0].isdigit() or any(c.isspace() for c in word):
        return -1
    return 1


class MoleculeTemplate:
    """One template file of a molecule set; see the module docstring for its fields."""

    def __init__(self, system, mol_id: str, path: str, toffset: int = 0,
                 offsets: tuple[int, int, int, int] = (0, 0, 0, 0), sizescale: float = 1.0):
        self.system = system
        self.id = mol_id
        self.file = path
        self.toffset = toffset
        self.boffset, self.aoffset, self.doffset, self.ioffset = offsets
        self.sizescale = sizescale
        self.nset = 0           # the set's size on its first template, 0 on the others
        self.warnings: list[str] = []
        self._initialize()
        self._read(path)

    # -- reading -----------------------------------------------------------------------------

    def _initialize(self) -> None:
        self.title = ""
        self.natoms = 0
        self.nbonds = self.nangles = self.ndihedrals = self.nimpropers = 0
        self.nbondtypes = self.nangletypes = self.ndihedraltypes = self.nimpropertypes = 0
        self.ntypes = 0
        self.nmolecules = 1
        self.nfragments = 0
        self.fragment_names: list[str] = []
        self.fragment_mask = None
        self.x = self.type = self.molecule = self.q = self.radius = self.rmass = None
        self.xflag = self.typeflag = self.moleculeflag = self.fragmentflag = False
        self.qflag = self.radiusflag = self.rmassflag = False
        self.bondflag = False
        self.bodyflag = False
        self.maxradius = 0.0
        self.massflag = self.comflag = self.inertiaflag = False
        self.masstotal = 0.0
        self.com = [0.0, 0.0, 0.0]
        self.itensor = [0.0] * 6
        self.centerflag = False
        self.center = [0.0, 0.0, 0.0]
        self.dx = None
        self.molradius = 0.0
        self.dxcom = None
        self.comatom = 0
        self.maxextent = 0.0
        self.inertia = [0.0, 0.0, 0.0]
        self.ex = self.ey = self.ez = None
        self.quat = None
        self.dxbody = None

    def _read(self, path: str) -> None:
        if path.endswith(".json"):
            raise LammpsError("Molecule files in JSON format exist in LAMMPS but are not "
                              "modelled by pylmp")
        try:
            text = Path(path).read_text()
        except OSError as err:
            raise LammpsError(f"Cannot open molecule file {path}: {err.strerror}") from None
        self.lines = text.splitlines(keepends=True)
        for flag in (0, 1):
            self.pos = 0
            self._read_pass(flag)
        del self.lines

    def _readline(self) -> str:
        if self.pos >= len(self.lines):
            raise LammpsError("Unexpected end of molecule file")
        self.pos += 1
        return self.lines[self.pos - 1]

    def _fgets(self) -> str | None:
        if self.pos >= len(self.lines):
            return None
        self.pos += 1
        return self.lines[self.pos - 1]

    def _next_keyword(self) -> str:
        """Molecule::parse_keyword(1, ...): the next non-blank line, which must have a line
        after it, as the section keyword; '' at the end of the file."""
        line = self._fgets()
        while line is not None and not line.strip():
            line = self._fgets()
        if line is None or self._fgets() is None:
            return ""
        return line.split("#", 1)[0].strip()

    def _read_pass(self, flag: int) -> None:
        system = self.system
        first = self._fgets()
        if first is None:
            raise LammpsError("Unexpected end of molecule file")
        units = re.search(r"units = (\w+)", first)
        if flag == 0:
            self.title = first.strip()
            if units and units.group(1) != system.units.style:
                system_warning(self, "Inconsistent units in data file: current = "
                               f"{system.units.style}, data file = {units.group(1)}")
        has_atoms = False
        scale = self.sizescale
        while True:
            line = self._readline()
            text = line.split("#", 1)[0].strip()
            if not text:
                continue
            words = text.split()
            count = re.match(rf"^\d+\s+({'|'.join(_COUNTS)})$", text)
            if count:
                setattr(self, "n" + count.group(1), int(words[0]))
                has_atoms |= count.group(1) == "atoms"
            elif re.match(rf"^{_F}\s+mass$", text):
                self.massflag = True
                self.masstotal = float(words[0]) * (scale * scale * scale)
            elif re.match(rf"^{_F}\s+{_F}\s+{_F}\s+com$", text):
                self.comflag = True
                self.com = [float(w) * scale for w in words[:3]]
                if system.dimension == 2 and self.com[2] != 0.0:
                    raise LammpsError(
                        "Molecule file z center-of-mass must be 0.0 for 2d systems")
            elif re.match(rf"^{_F}(?:\s+{_F}){{5}}\s+inertia$", text):
                self.inertiaflag = True
                scale5 = scale ** 5
                self.itensor = [float(w) * scale5 for w in words[:6]]
            elif re.match(r"^\d+\s+\d+\s+body$", text):
                raise LammpsError("Molecule file requires atom style body")
            elif re.match(r"^\d+\s+\S+\s+types$", text) or \
                    re.match(rf"^{_F}\s+{_F}\s+[xyz]lo\s+[xyz]hi$", text):
                raise LammpsError(
                    f"Found data file header keyword '{text}' in molecule file")
            elif re.match(rf"^{_F}\s+\S+", text):
                raise LammpsError(
                    f"Unknown keyword or incorrectly formatted header line: {line}")
            else:
                break
        if not has_atoms:
            raise LammpsError('Required "atoms" header keyword not found in molecule file')
        if self.natoms < 1:
            raise LammpsError("No atoms or invalid atom count in molecule file")
        keyword = line.split("#", 1)[0].strip()
        self._readline()
        while keyword:
            self._section(keyword, flag)
            keyword = self._next_keyword()
        if flag == 0:
            if self.nfragments > 0 and not self.fragmentflag:
                raise LammpsError("Molecule file has no Fragments section")
        if self.bondflag and not system.box.defined:
            raise LammpsError(
                "Cannot auto-generate special bonds before simulation box is defined")

    def _skip(self, n: int, section: str) -> None:
        for _ in range(n):
            line = self._readline()
            if _LETTERS.match(line.split("#", 1)[0].strip()):
                raise LammpsError("Unexpected line in molecule file while skipping "
                                  f"{section} section:\n{line}")

    def _section(self, keyword: str, flag: int) -> None:
        per_atom = {"Coords": ("xflag", self._coords), "Types": ("typeflag", self._types),
                    "Molecules": ("moleculeflag", self._molecules),
                    "Charges": ("qflag", self._charges),
                    "Diameters": ("radiusflag", self._diameters),
                    "Masses": ("rmassflag", self._masses)}
        if keyword in per_atom:
            name, read = per_atom[keyword]
            setattr(self, name, True)
            if flag:
                read()
            else:
                self._skip(self.natoms, keyword)
        elif keyword == "Fragments":
            if self.nfragments == 0:
                raise LammpsError(
                    "Found Fragments section but no nfragments setting in header")
            self.fragmentflag = True
            if flag:
                self._fragments()
            else:
                self._skip(self.nfragments, keyword)
        elif keyword in _TOPOLOGY:
            self._topology(keyword)
        elif keyword in _NOT_MODELLED:
            raise LammpsError(f"Molecule file section {keyword} exists in LAMMPS but is not "
                              "modelled by pylmp")
        elif keyword in _DATA_SECTIONS:
            raise LammpsError(f"Found data file section '{keyword}' in molecule file\n")
        elif _LETTERS.match(keyword):
            raise LammpsError(f"Unknown section '{keyword}' in molecule file\n")
        else:
            raise LammpsError("Unexpected line in molecule file while looking for the next "
                              f"section:\n{self.lines[self.pos - 2]}")

    def _per_atom_lines(self, section: str, nwords: int, parse) -> None:
        """The lines of a per-atom section (Molecule::coords, charges, ...): ``nwords`` words,
        a 1-based atom index first; ``parse(i, words)`` stores the rest."""
        where = f"{section} section of molecule file"
        seen = np.zeros(self.natoms, dtype=bool)
        line = ""
        try:
            for _ in range(self.natoms):
                line = self._readline()
                words = _uncommented(line)
                if len(words) != nwords:
                    raise LammpsError(f"Invalid line in {where}: {line}")
                iatom = _int(words[0]) - 1
                if iatom < 0 or iatom >= self.natoms:
                    if section == "Coords":
                        raise LammpsError(f"Invalid atom index {iatom} in {where}")
                    raise LammpsError(f"Invalid atom index in {where}")
                seen[iatom] = True
                parse(iatom, words)
        except _TokenError as err:
            raise LammpsError(f"Invalid line in {where}: {err}\n{line}") from None
        missing = np.flatnonzero(~seen)
        if len(missing):
            raise LammpsError(f"Atom {missing[0] + 1} missing in {where}")

    def _coords(self) -> None:
        self.x = np.zeros((self.natoms, 3))
        scale = self.sizescale

        def parse(i, words):
            self.x[i] = [_double(w) for w in words[1:4]]
            self.x[i] *= scale
        self._per_atom_lines("Coords", 4, parse)
        if self.system.dimension == 2:
            for i in range(self.natoms):
                if self.x[i, 2] != 0.0:
                    raise LammpsError(f"Z coord in molecule file for atom {i + 1} must be 0.0 "
                                      "for 2d-simulation")

    def _types(self) -> None:
        where = "Types section of molecule file"
        self.type = np.zeros(self.natoms, dtype=np.int32)
        seen = np.zeros(self.natoms, dtype=bool)
        for _ in range(self.natoms):
            line = self._readline()
            words = _uncommented(line)
            if len(words) != 2:
                raise LammpsError(f"Invalid format in {where}: {line.strip()}")
            iatom = inumeric(words[0])
            if iatom < 1 or iatom > self.natoms:
                raise LammpsError(f"Invalid atom index {iatom} in {where}: {line.strip()}")
            iatom -= 1
            seen[iatom] = True
            kind = _is_type(words[1])
            if kind == 0:
                self.type[iatom] = inumeric(words[1]) + self.toffset
            elif kind == 1:
                # type labels need a labelmap, which pylmp does not model
                raise LammpsError(f"Invalid atom type {words[1]} in {where}: {line.strip()}")
            else:
                raise LammpsError(f"Invalid format in {where}: {line.strip()}")
        system = self.system
        for i in range(self.natoms):
            if not seen[i]:
                raise LammpsError(f"Atom {i + 1} missing in {where}")
            t = int(self.type[i])
            if t <= 0 or (system.box.defined and t > system.atoms.ntypes):
                raise LammpsError(f"Invalid atom type {t} for atom {i + 1} in molecule file")
            self.ntypes = max(self.ntypes, t)

    def _molecules(self) -> None:
        self.molecule = np.zeros(self.natoms, dtype=np.int64)

        def parse(i, words):
            self.molecule[i] = _int(words[1])
        self._per_atom_lines("Molecules", 2, parse)
        for i in range(self.natoms):
            if self.molecule[i] < 0:
                raise LammpsError(f"Invalid molecule ID {self.molecule[i]} for atom {i + 1} in "
                                  "molecule file")
        self.nmolecules = max(self.nmolecules, int(self.molecule.max()))

    def _fragments(self) -> None:
        self.fragment_names = []
        self.fragment_mask = np.zeros((self.nfragments, self.natoms), dtype=bool)
        where = "Fragments section of molecule file"
        line = ""
        try:
            for k in range(self.nfragments):
                line = self._readline()
                words = _uncommented(line)
                if len(words) > self.natoms + 1:
                    raise LammpsError(f"Too many atoms per fragment in {where}")
                if not words:
                    raise _TokenError("No more tokens")
                name = words[0]
                self.fragment_names.append(name)
                for word in words[1:]:
                    iatom = _int(word) - 1
                    if iatom < 0 or iatom >= self.natoms:
                        raise LammpsError(f"Invalid atom ID {iatom + 1} for fragment {name} "
                                          f"in {where}")
                    self.fragment_mask[k, iatom] = True
        except _TokenError as err:
            raise LammpsError(f"Invalid atom ID in {where}: {err}\n{line}") from None

    def _charges(self) -> None:
        self.q = np.zeros(self.natoms)

        def parse(i, words):
            self.q[i] = _double(words[1])
        self._per_atom_lines("Charges", 2, parse)

    def _diameters(self) -> None:
        self.radius = np.zeros(self.natoms)
        scale = self.sizescale
        self.maxradius = 0.0

        def parse(i, words):
            self.radius[i] = _double(words[1]) * scale * 0.5
            self.maxradius = max(self.maxradius, float(self.radius[i]))
        self._per_atom_lines("Diameters", 2, parse)
        for i in range(self.natoms):
            if self.radius[i] < 0.0:
                raise LammpsError(f"Invalid atom diameter {fmt(self.radius[i] * 2.0 / scale)} "
                                  f"for atom {i + 1} in molecule file")

    def _masses(self) -> None:
        self.rmass = np.zeros(self.natoms)
        scale = self.sizescale

        def parse(i, words):
            self.rmass[i] = _double(words[1]) * (scale * scale * scale)
        self._per_atom_lines("Masses", 2, parse)
        for i in range(self.natoms):
            if self.rmass[i] <= 0.0:
                raise LammpsError(f"Invalid atom mass {fmt(self.rmass[i] / scale / scale / scale)}"
                                  f" for atom {i + 1} in molecule file")

    def _topology(self, keyword: str) -> None:
        """Molecule::bonds/angles/...: read (in both passes) with their checks; atom style
        sphere has no bond types, so once the box exists every entry's type is invalid, and
        before it LAMMPS refuses to generate the special lists these need."""
        kind, nwords = _TOPOLOGY[keyword]
        count = getattr(self, f"n{keyword.lower()}")
        if count == 0:
            raise LammpsError(f"Found {keyword} section but no n{keyword.lower()} setting in "
                              "header")
        self.bondflag = True
        where = f"{keyword} section of molecule file"
        offset = getattr(self, f"{kind[0]}offset")
        for _ in range(count):
            line = self._readline()
            words = _uncommented(line)
            if len(words) != nwords:
                raise LammpsError(f"Invalid format in {where}: {line.strip()}")
            kind_of = _is_type(words[1])
            if kind_of == 1:
                raise LammpsError(f"Invalid {kind} type {words[1]} in {where}: {line.strip()}")
            if kind_of != 0:
                raise LammpsError(f"Invalid format in {where}: {line.strip()}")
            itype = inumeric(words[1]) + offset
            members = [inumeric(w) for w in words[2:]]
            if any(m <= 0 or m > self.natoms for m in members) or \
                    len(set(members)) != len(members):
                raise LammpsError(f"Invalid atom ID in {where}: {line.strip()}")
            if itype <= 0 or self.system.box.defined:
                raise LammpsError(f"Invalid {kind} type in {where}: {line.strip()}")

    # -- derived properties (Molecule::compute_*) -------------------------------------------

    def _mass_of(self, i: int) -> float:
        if self.rmassflag:
            return float(self.rmass[i])
        # LAMMPS takes the per-type mass, which atom style sphere does not have
        raise LammpsError(f"Molecule template {self.id} has no Masses section: a per-type mass "
                          "exists in LAMMPS but is not modelled by pylmp for atom style sphere")

    def compute_center(self) -> None:
        """Molecule::compute_center: geometric center, dx, molradius (with radii)."""
        if self.centerflag:
            return
        self.centerflag = True
        x = self.x.tolist()
        c = [0.0, 0.0, 0.0]
        for xi in x:
            c[0] += xi[0]
            c[1] += xi[1]
            c[2] += xi[2]
        c = [c[0] / self.natoms, c[1] / self.natoms, c[2] / self.natoms]
        self.center = c
        dx = [[xi[0] - c[0], xi[1] - c[1], xi[2] - c[2]] for xi in x]
        self.dx = np.array(dx)
        self.molradius = 0.0
        for i, d in enumerate(dx):
            rad = math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2])
            if self.radiusflag:
                rad += float(self.radius[i])
            self.molradius = max(self.molradius, rad)

    def compute_mass(self) -> None:
        if self.massflag:
            return
        self.massflag = True
        total = 0.0
        for i in range(self.natoms):
            total += self._mass_of(i)
        self.masstotal = total

    def compute_com(self) -> None:
        """Molecule::compute_com: COM (unless given), dxcom, comatom, maxextent."""
        x = self.x.tolist()
        if not self.comflag:
            self.comflag = True
            com = [0.0, 0.0, 0.0]
            for i, xi in enumerate(x):
                m = self._mass_of(i)
                com[0] += xi[0] * m
                com[1] += xi[1] * m
                com[2] += xi[2] * m
            if self.masstotal > 0.0:
                com = [com[0] / self.masstotal, com[1] / self.masstotal,
                       com[2] / self.masstotal]
            self.com = com
        c = self.com
        dxcom = [[xi[0] - c[0], xi[1] - c[1], xi[2] - c[2]] for xi in x]
        self.dxcom = np.array(dxcom)
        rsqmin = BIG
        comatom = 0
        for i, d in enumerate(dxcom):
            rsq = d[0] * d[0] + d[1] * d[1] + d[2] * d[2]
            if rsq < rsqmin:
                comatom = i
                rsqmin = rsq
        rsqmax = 0.0
        xc = x[comatom]
        for xi in x:
            dx, dy, dz = xc[0] - xi[0], xc[1] - xi[1], xc[2] - xi[2]
            rsqmax = max(rsqmax, dx * dx + dy * dy + dz * dz)
        self.comatom = comatom + 1
        self.maxextent = math.sqrt(rsqmax)

    def compute_inertia(self) -> None:
        """Molecule::compute_inertia: the tensor (unless given; spheres add 0.4 m r^2), its
        principal moments and axes by jacobi3, a right-handed frame, quat and dxbody."""
        dxcom = self.dxcom.tolist()
        if not self.inertiaflag:
            self.inertiaflag = True
            t = [0.0] * 6
            for i, (dx, dy, dz) in enumerate(dxcom):
                m = self._mass_of(i)
                t[0] += m * (dy * dy + dz * dz)
                t[1] += m * (dx * dx + dz * dz)
                t[2] += m * (dx * dx + dy * dy)
                t[3] -= m * dy * dz
                t[4] -= m * dx * dz
                t[5] -= m * dx * dy
            if self.radiusflag and not self.bodyflag:
                for i in range(self.natoms):
                    m = self._mass_of(i)
                    r = float(self.radius[i])
                    t[0] += SINERTIA * m * r * r
                    t[1] += SINERTIA * m * r * r
                    t[2] += SINERTIA * m * r * r
            self.itensor = t
        t = self.itensor
        tensor = [[t[0], t[5], t[4]], [t[5], t[1], t[3]], [t[4], t[3], t[2]]]
        inertia, evectors, failed = jacobi3(tensor)
        if failed:
            raise LammpsError("Insufficient Jacobi rotations for rigid molecule")
        ex = [evectors[k][0] for k in range(3)]
        ey = [evectors[k][1] for k in range(3)]
        ez = [evectors[k][2] for k in range(3)]
        top = max(max(inertia[0], inertia[1]), inertia[2])
        inertia = [0.0 if v < EPSILON * top else v for v in inertia]
        cross = [ex[1] * ey[2] - ex[2] * ey[1], ex[2] * ey[0] - ex[0] * ey[2],
                 ex[0] * ey[1] - ex[1] * ey[0]]
        if cross[0] * ez[0] + cross[1] * ez[1] + cross[2] * ez[2] < 0.0:
            ez = [-ez[0], -ez[1], -ez[2]]
        self.inertia = inertia
        self.ex, self.ey, self.ez = ex, ey, ez
        self.quat = exyz_to_q(ex, ey, ez)
        self.dxbody = np.array([transpose_matvec(ex, ey, ez, d) for d in dxcom])

    def check_attributes(self, lmp) -> None:
        """Molecule::check_attributes: warn about per-atom values the atoms cannot hold (atom
        style sphere has radius and rmass; charges need fix property/atom q)."""
        if self.qflag and not self.system.atoms.has("q"):
            lmp.out.warning("Molecule attributes do not match system attributes"
                            + more_info(26))

    # -- what LAMMPS prints --------------------------------------------------------------------

    def stats(self) -> str:
        """Molecule::stats."""
        return (f"Read molecule template {self.id}:\n{self.title}\n"
                f"  {self.nmolecules} molecules\n"
                f"  {self.nfragments} fragments\n"
                f"  {int(self.bodyflag)} bodies\n"
                f"  {self.natoms} atoms with max type {self.ntypes}\n"
                f"  {self.nbonds} bonds with max type {self.nbondtypes}\n"
                f"  {self.nangles} angles with max type {self.nangletypes}\n"
                f"  {self.ndihedrals} dihedrals with max type {self.ndihedraltypes}\n"
                f"  {self.nimpropers} impropers with max type {self.nimpropertypes}")


def system_warning(template: MoleculeTemplate, text: str) -> None:
    template.warnings.append(text)


def find_molecule(system, mol_id: str) -> list[MoleculeTemplate] | None:
    """The set of templates named ``mol_id`` (Atom::find_molecule), None if there is none."""
    return getattr(system, "molecules", {}).get(mol_id)
