"""What the inserting fixes (pour, deposit) share: a template's random rotation with LAMMPS's
MathExtra (pylmp.math_eigen), Domain::minimum_image, the default sphere, the lookup of a
molecule template, and ``InsertionFix``: their place in the step, their scalar, their
molecule keywords and checks, their random generator."""

from __future__ import annotations

import math

import numpy as np

from ...arguments import Words
from ...domain import remap_coords
from ...engine.jit import kernel
from ...engine.random_park import RanPark
from ...errors import LammpsError
from ...formatting import fmt
from ...hooks import PRE_EXCHANGE
from ...math_eigen import axisangle_to_quat, matvec, norm3, quat_to_mat
from ..base import Fix

MY_2PI = 2.0 * math.pi
MY_PI = math.pi
# AtomVecSphere::create_atom_post: diameter 1, density 1
SPHERE_RADIUS = 0.5
SPHERE_MASS = 4.0 * MY_PI / 3.0 * 0.5 * 0.5 * 0.5
WARMUP_DRAWS = 30   # LAMMPS discards this many draws of a new generator before using it


@kernel
def minimum_image(d, prd, periodic):
    """Domain::minimum_image for one orthogonal component."""
    if periodic:
        half = 0.5 * prd
        while abs(d) > half:
            if d < 0.0:
                d += prd
            else:
                d -= prd
    return d


def c_div(a: int, b: int) -> int:
    """C integer division (truncates toward zero)."""
    q = abs(a) // abs(b)
    return q if (a >= 0) == (b >= 0) else -q


def find_template(system, name: str):
    """Atom::find_molecule: the template set of that ID (a list, one per molecule in the
    file), or None."""
    return getattr(system, "molecules", {}).get(name)


def check_template(system, out, mol) -> None:
    """Molecule::check_attributes for atom_style sphere: a warning for per-atom values the
    atoms cannot hold (charges without fix property/atom q), an error for bond, angle,
    dihedral or improper types (the style has none)."""
    if mol.qflag and system.atoms.optional("q") is None:
        out.warning("Molecule attributes do not match system attributes")
    if (mol.nbondtypes > 0 or mol.nangletypes > 0 or mol.ndihedraltypes > 0
            or mol.nimpropertypes > 0):
        raise LammpsError("Molecule topology type exceeds system topology type")


def template_radius(templates, ntype: int, itype: int) -> float:
    """The largest radius of the type-itype atoms the templates (types offset by ntype) will
    add, 0.5 for a template without diameters (fix pour's and fix deposit's
    extract("radius"))."""
    radius = 0.0
    for mol in templates:
        if itype > ntype + mol.ntypes:
            continue
        for m in range(mol.natoms):
            if mol.type[m] + ntype == itype:
                radius = max(radius, float(mol.radius[m]) if mol.radiusflag else 0.5)
    return radius


def cumulative(fractions: list[float]) -> list[float]:
    """The running sums of the molfrac fractions, left to right as LAMMPS adds them."""
    sums = [fractions[0]]
    for fraction in fractions[1:]:
        sums.append(sums[-1] + fraction)
    return sums


class InsertionFix(Fix):
    """What fix pour and fix deposit share (src/GRANULAR/fix_pour.cpp, src/fix_deposit.cpp):
    they insert in pre_exchange and force a neighbor rebuild then; the scalar is the number
    inserted; the mol, rigid and shake keywords and their checks; the random generator.
    ``templates`` is the molecule set (empty: single spheres), ``molfrac`` the cumulative
    odds of each of its molecules."""

    hooks = (PRE_EXCHANGE,)
    scalar_flag = True
    extscalar = False
    force_reneighbor = True
    time_depend = True

    def _read_mol(self, words: Words) -> None:
        templates = find_template(self.system, words.word(f"{self.style_name} mol"))
        if templates is None:
            raise LammpsError(f"Molecule template ID for fix {self.style_name} does not exist")
        self.templates = templates
        nmol = len(templates)
        # equal odds for each molecule of the template, the last cumulative value exactly 1
        self.molfrac = cumulative([1.0 / nmol] * nmol)
        self.molfrac[-1] = 1.0

    def read_molfrac(self, words: Words, tolerance: float, before_mol: str,
                     bad_sum: str) -> None:
        """molfrac f1 f2 ...: the odds of each molecule of the template (given after mol),
        kept cumulative, the last exactly 1; LAMMPS's messages ``before_mol`` without
        templates, ``bad_sum`` (formatted with ``{total}``) when the sum is off by more than
        ``tolerance``."""
        if not self.templates:
            raise LammpsError(before_mol)
        self.molfrac = cumulative(words.floats(len(self.templates),
                                               f"{self.style_name} molfrac"))
        total = self.molfrac[-1]
        if total < 1.0 - tolerance or total > 1.0 + tolerance:
            raise LammpsError(bad_sum.format(total=fmt(total)))
        self.molfrac[-1] = 1.0

    def _molecule_fix(self, key: str):
        """rigid or shake with its fix ID, looked up at init."""
        def read(words: Words) -> None:
            setattr(self, f"{key}_id", words.word(f"{self.style_name} {key}"))
        return read

    def check_templates(self) -> None:
        """Each molecule has coordinates and types that fit the system's; it is placed by
        its geometric centre."""
        system = self.system
        name = self.style_name
        for mol in self.templates:
            if not mol.xflag:
                raise LammpsError(f"Fix {name} molecule must have coordinates")
            if not mol.typeflag:
                raise LammpsError(f"Fix {name} molecule must have atom types")
            if self.ntype + mol.ntypes <= 0 or self.ntype + mol.ntypes > system.atoms.ntypes:
                raise LammpsError(f"Invalid atom type in fix {name} mol command")
            check_template(system, self.lmp.out, mol)
            mol.compute_center()

    def check_molecule_fixes(self) -> None:
        """rigid and shake need molecules, and exclude each other."""
        name = self.style_name
        if self.rigid_id is not None and not self.templates:
            raise LammpsError(f"Cannot use fix {name} rigid and not molecule")
        if self.shake_id is not None and not self.templates:
            raise LammpsError(f"Cannot use fix {name} shake and not molecule")
        if self.rigid_id is not None and self.shake_id is not None:
            raise LammpsError(f"Cannot use fix {name} rigid and shake")

    def find_molecule_fixes(self, rigid: tuple[str, str], shake: tuple[str, str]) -> None:
        """Run init: the rigid fix (``fixrigid``, which takes each inserted molecule as a new
        body) and the shake fix exist and use this fix's templates; ``rigid`` and ``shake``
        are LAMMPS's two messages for each (the fix is gone, other templates)."""
        self.fixrigid = None
        for key, fix_id, (gone, other) in (("rigid", self.rigid_id, rigid),
                                            ("shake", self.shake_id, shake)):
            if fix_id is None:
                continue
            fix = self.system.find_fix(fix_id)
            if fix is None:
                raise LammpsError(gone)
            if not same_templates(getattr(fix, "onemols", None), self.templates):
                raise LammpsError(other)
            if key == "rigid":
                self.fixrigid = fix
            else:
                raise LammpsError(f"Fix {self.style_name} shake exists in LAMMPS but is not "
                                  "modelled by pylmp (pylmp has no fix shake)")

    def find_maxid(self) -> None:
        """The largest atom ID and (inserting molecules) molecule ID in use."""
        atoms = self.system.atoms
        self.maxtag_all = atoms.max_id()
        ids = molecule_ids(atoms)
        if self.templates and ids is not None:
            self.maxmol_all = int(ids.max()) if atoms.n else 0

    def take_ids(self, natoms: int, mol=None) -> None:
        """The IDs one insertion used: natoms atom IDs, and the molecule IDs of template
        ``mol`` where the atoms carry molecule IDs."""
        self.maxtag_all += natoms
        if mol is not None and molecule_ids(self.system.atoms) is not None:
            self.maxmol_all += mol.nmolecules if mol.moleculeflag else 1

    def max_insert_radius(self, itype: int) -> float:
        """FixPour::extract("radius"), FixDeposit::extract("radius"): the largest radius of
        type-itype atoms to come (``radius_max`` for single atoms; 0.5 where a template
        gives no diameters)."""
        if not self.templates:
            return self.radius_max if itype == self.ntype else 0.0
        return template_radius(self.templates, self.ntype, itype)

    def place_molecule(self, center, axis=None):
        """The template molfrac picks, turned about ``axis`` (in 3d; None: a random axis) by a
        random angle around ``center``: (its index, coordinates, images, quaternion)."""
        draw = self.random.uniform
        rng = draw()
        imol = 0
        while rng > self.molfrac[imol]:
            imol += 1
        if self.system.dimension == 3:
            if axis is None:
                axis = [draw() - 0.5, draw() - 0.5, draw() - 0.5]
        else:
            axis = [0.0, 0.0, 1.0]
        theta = draw() * MY_2PI
        coords, images, quat = place_template(self.templates[imol], center, axis, theta,
                                              self.system.box)
        return imol, coords, images, quat

    def start_random(self) -> None:
        self.random = RanPark(self.seed)
        for _ in range(WARMUP_DRAWS):
            self.random.uniform()


def same_templates(a, b) -> bool:
    """Two fixes use the same molecule template ID (LAMMPS compares the pointers to the
    first molecule of the set)."""
    return bool(a) and bool(b) and len(a) == len(b) and all(x is y for x, y in zip(a, b))


def place_template(mol, center, axis, theta: float, box):
    """A template's atoms turned by theta about axis (normalised here) around its geometric
    centre put at center, then remapped into a periodic box: (coords (n, 3), images (n, 3),
    the rotation's quaternion)."""
    quat = axisangle_to_quat(norm3(axis), theta)
    rotmat = quat_to_mat(quat)
    coords = np.empty((mol.natoms, 3))
    for i in range(mol.natoms):
        p = matvec(rotmat, mol.dx[i])
        coords[i] = (p[0] + center[0], p[1] + center[1], p[2] + center[2])
    images = np.zeros((mol.natoms, 3), dtype=np.int32)
    remap_coords(coords, images, box)
    return coords, images, quat


def owned(box, dimension: int, point) -> bool:
    """The sub-box test of one rank owning the whole box, and the space above a non-periodic
    top where inserted atoms may start."""
    lo, hi = box.lo, box.hi
    if all(lo[d] <= point[d] < hi[d] for d in range(3)):
        return True
    if dimension == 3:
        return point[2] >= hi[2] and lo[0] <= point[0] < hi[0] and lo[1] <= point[1] < hi[1]
    return point[1] >= hi[1] and lo[0] <= point[0] < hi[0]


def molecule_ids(atoms):
    """The atoms' molecule IDs (fix property/atom mol), or None where they have none."""
    return getattr(atoms, "molecule", None)


def add_template_atoms(system, mol, which, coords, images, velocity, ntype: int, groupbit: int,
                       maxtag: int, maxmol: int) -> slice:
    """Append atoms ``which`` of a placed template as AtomVecSphere::create_atom and
    Atom::add_molecule_atom make them: type offset by ntype, ID maxtag + index + 1, molecule
    maxmol + the template's molecule (or + 1), groups all + the fix group, the template's
    radius (default 0.5) and mass (default density 1)."""
    atoms = system.atoms
    index = np.asarray(which, dtype=np.int64)
    rows = atoms.add(len(index))
    atoms.x[rows] = coords[index]
    atoms.v[rows] = velocity
    atoms.image[rows] = images[index]
    atoms.id[rows] = maxtag + index + 1
    atoms.mask[rows] = 1 | groupbit
    atoms.type[rows] = ntype + np.asarray(mol.type)[index]
    radius = np.asarray(mol.radius)[index] if mol.radiusflag else np.full(len(index),
                                                                         SPHERE_RADIUS)
    atoms.radius[rows] = radius
    if mol.rmassflag:
        atoms.rmass[rows] = np.asarray(mol.rmass)[index]
    else:
        atoms.rmass[rows] = 4.0 * MY_PI / 3.0 * radius * radius * radius
    ids = molecule_ids(atoms)
    if ids is not None:
        if mol.moleculeflag:
            ids[rows] = maxmol + np.asarray(mol.molecule)[index]
        else:
            ids[rows] = maxmol + 1
    return rows
