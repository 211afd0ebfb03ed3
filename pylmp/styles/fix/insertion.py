"""What the inserting fixes (pour, deposit) share: a template's random rotation with LAMMPS's
MathExtra (pylmp.math_eigen), Domain::minimum_image, the default sphere, and the
lookup of a molecule template."""

from __future__ import annotations

import math

import numpy as np

from ...domain import remap_coords
from ...engine.jit import kernel
from ...errors import LammpsError
from ...math_eigen import axisangle_to_quat, matvec, norm3, quat_to_mat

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
