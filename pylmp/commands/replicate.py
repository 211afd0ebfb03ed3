"""replicate nx ny nz [bbox | bond/periodic]: tile the system nx x ny x nz times
(src/replicate.cpp, 22 Jul 2025).

Each atom is unwrapped by its image flags, shifted by whole old box lengths, and remapped into
the new box (Domain::remap), which gives its new image flags. Replicas are appended in LAMMPS's
order (ix outermost, iz innermost; within a replica the atoms in their current order), and a
copy in replica (ix, iy, iz) gets the id ``id + (iz*ny*nx + iy*nx + ix) * maxid``. On one rank
``bbox`` gives the same atoms and adds LAMMPS's bounding-box lines; ``bond/periodic`` also
starts from zero image flags (LAMMPS's bond-following algorithm ignores them).
"""

from __future__ import annotations

import time

import numpy as np

from .. import domain
from ..arguments import Words
from ..errors import LammpsError
from ..registry import command
from .box import PROCESSOR_GRID, box_message

# the sub-domain of a periodic dimension reaches this fraction of the box past each side, so
# round-off never leaves a replicated atom unowned (replicate.cpp's EPSILON)
EPSILON = 1.0e-6
# doubles per atom in AtomVecSphere::pack_restart: the size word, x, tag/type/mask/image, v,
# radius, rmass, omega (the bounding-box memory line counts them)
RESTART_DOUBLES_SPHERE = 16


@command("replicate")
def replicate(lmp, args: list[str]) -> None:
    system = lmp.system
    system.require_box("Replicate")
    if len(args) < 3 or len(args) > 4:
        raise LammpsError("Illegal replicate command")
    if system.box.triclinic:
        raise LammpsError("Replicate of a triclinic box exists in LAMMPS but is not modelled "
                          "by pylmp")
    words = Words(args, "replicate")
    nx, ny, nz = words.int(), words.int(), words.int()
    if nx <= 0 or ny <= 0 or nz <= 0:
        raise LammpsError(
            f"Illegal replication grid {nx}x{ny}x{nz}. All replications must be > 0")
    nrep = nx * ny * nz
    lmp.out.message(f"Replication is creating a {nx}x{ny}x{nz} = {nrep} times larger system...")
    keyword = words.word() if words else None
    if keyword not in (None, "bbox", "bond/periodic"):
        raise LammpsError("Illegal replicate command")
    if system.dimension == 2 and nz != 1:
        raise LammpsError("Cannot replicate 2d simulation in z dimension")
    periodic = system.box.periodic
    if any(n > 1 and not periodic[d] for d, n in enumerate((nx, ny, nz))):
        lmp.out.warning("Replicating in a non-periodic dimension")
    if _stores_per_atom(system):
        raise LammpsError("Cannot replicate with fixes that store per-atom quantities")

    start = time.perf_counter()
    atoms = system.atoms
    n = atoms.n
    box = system.box
    old_prd = box.prd.copy()
    maxtag = atoms.max_id()
    if keyword == "bond/periodic":
        # bonds are followed by nearest images, not image flags: the flags start from zero
        atoms.image[:] = 0
    unwrapped = atoms.x + atoms.image * old_prd   # Domain::unmap
    image_lo = np.minimum(atoms.image.min(axis=0), 0) if n else np.zeros(3, dtype=int)
    image_hi = np.maximum(atoms.image.max(axis=0), 0) if n else np.zeros(3, dtype=int)

    box.hi = box.lo + np.array([nx, ny, nz]) * old_prd
    lmp.out.message(box_message("  ", system))
    domain.set_initial_box(system)
    lmp.out.message(PROCESSOR_GRID)

    # replica r = (ix*ny + iy)*nz + iz in LAMMPS's loop order
    ix, iy, iz = (a.ravel() for a in np.meshgrid(np.arange(nx), np.arange(ny), np.arange(nz),
                                                 indexing="ij"))
    cells = np.stack([ix, iy, iz], axis=1)
    x = (unwrapped[None, :, :] + cells[:, None, :] * old_prd).reshape(-1, 3)
    image = np.zeros((nrep * n, 3), dtype=np.int32)
    domain.remap_coords(x, image, box)
    sublo, subhi = box.lo.copy(), box.hi.copy()
    margin = EPSILON * box.prd
    sublo[periodic] -= margin[periodic]
    subhi[periodic] += margin[periodic]
    owned = np.all((x >= sublo) & (x < subhi), axis=1)

    rows = np.tile(np.arange(n), nrep)[owned]
    offsets = np.repeat((iz * ny * nx + iy * nx + ix) * maxtag, n)[owned]
    atoms.select(rows)
    atoms.x[:] = x[owned]
    atoms.image[:] = image[owned]
    atoms.id[:] += offsets

    if keyword is not None:
        lmp.out.message(f"  bounding box image = ({' '.join(str(int(v)) for v in image_lo)}) "
                        f"to ({' '.join(str(int(v)) for v in image_hi)})")
        megabytes = n * RESTART_DOUBLES_SPHERE * 8 / 1024 / 1024
        lmp.out.message(f"  bounding box extra memory = {megabytes:.2f} MB")
        lmp.out.message(f"  average # of replicas added to proc = {float(nrep):.2f} out of "
                        f"{nrep} ({100.0:.2f}%)")
    lmp.out.message(f"  {atoms.n} atoms")
    if atoms.n != nrep * n:
        raise LammpsError("Replicate did not assign all atoms correctly")
    lmp.out.message(f"  replicate CPU = {time.perf_counter() - start:.3f} seconds")


def _stores_per_atom(system) -> bool:
    """A fix keeps per-atom values replicate cannot copy (LAMMPS's atom->nextra_grow): a fix
    that says so, or the pair style's shear history (fix NEIGH_HISTORY, made at a run's
    init)."""
    pair = system.pair
    if pair is not None and pair.history and pair.history_list is not None:
        return True
    return any(fix.stores_per_atom for fix in system.fixes)

