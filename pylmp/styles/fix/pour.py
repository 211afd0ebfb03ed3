"""fix pour: pour granular particles, or clumps from a molecule template, into a region under
gravity (src/GRANULAR/fix_pour.cpp).

The insertion schedule, the random draws and their order, the overlap tests and the atom IDs
follow LAMMPS (22 Jul 2025, one MPI rank), so a seed inserts the same grains at the same
places with the same velocities as LAMMPS does. A molecule (``mol``) is placed by its
geometric centre, turned by a random rotation (MathExtra's quaternion arithmetic), remapped into
a periodic box, and tested for overlap sphere by sphere; ``rigid`` hands each one to fix
rigid/small as a new body. The per-attempt overlap test is a numba kernel; the random numbers
come from RanPark, drawn in LAMMPS's order.
"""

from __future__ import annotations

import math

import numpy as np

from ...arguments import Words, options
from ...engine.jit import kernel
from ...errors import LammpsError
from ...formatting import fmt as _fmt
from ...numeric import inumeric
from ...registry import style
from .insertion import (
    InsertionFix,
    add_template_atoms,
    c_div,
    minimum_image,
    owned,
)

EPSILON = 0.001         # tolerance of the gravity direction check and the molfrac sum
POLY_SUM_SMALL = 1.0e-10  # tolerance of the diam poly fractions summing to 1
MY_PI = math.pi
INT_MIN = -(2 ** 31)

DIAM_ONE, DIAM_RANGE, DIAM_POLY = "one", "range", "poly"


def _c_int(value: float) -> int:
    """static_cast<int> of a double as x86 does it: truncation, INT_MIN when out of range."""
    if not math.isfinite(value) or not (INT_MIN <= value < 2 ** 31):
        return INT_MIN
    return int(value)


@kernel
def _overlaps(cx, cy, cz, crad, xnear, nnear, prd, periodic):
    """True if the candidate sphere touches any of the first nnear spheres of xnear (x, y, z,
    radius rows), distances by minimum image, as FixPour::pre_exchange tests them."""
    for i in range(nnear):
        delx = minimum_image(cx - xnear[i, 0], prd[0], periodic[0])
        dely = minimum_image(cy - xnear[i, 1], prd[1], periodic[1])
        delz = minimum_image(cz - xnear[i, 2], prd[2], periodic[2])
        rsq = delx * delx + dely * dely + delz * delz
        radsum = crad + xnear[i, 3]
        if rsq <= radsum * radsum:
            return True
    return False


@kernel
def _clump_overlaps(coords, xnear, nnear, prd, periodic):
    """True if any sphere of the candidate clump (x, y, z, radius rows) touches any of the
    first nnear spheres of xnear."""
    for m in range(coords.shape[0]):
        if _overlaps(coords[m, 0], coords[m, 1], coords[m, 2], coords[m, 3], xnear, nnear,
                     prd, periodic):
            return True
    return False


@kernel
def _outside(value, lo, hi, boxlo, boxhi, prd, periodic):
    """FixPour::outside: value lies outside [lo, hi], the interval wrapping around a periodic
    boundary when it crosses one."""
    outside_regular = value < lo or value > hi
    outside_pbc = True
    if periodic:
        if (lo < boxlo and hi > boxhi) or (hi - lo) > prd:
            outside_pbc = False
        elif lo < boxlo:
            outside_pbc = value > hi and value < lo + prd
        elif hi > boxhi:
            outside_pbc = value < lo and value > hi - prd
    return outside_pbc and outside_regular


@kernel
def _near_mask(x, radius, radius_max, dimension, cylinder, xlo, xhi, ylo, yhi, xc, yc, rc,
               lo_current, hi_current, boxlo, boxhi, prd, periodic):
    """FixPour::overlap for every atom: could atom i touch a grain inserted this step?"""
    n = x.shape[0]
    near = np.zeros(n, dtype=np.bool_)
    for i in range(n):
        delta = radius[i] + radius_max
        if dimension == 3:
            if not cylinder:
                if _outside(x[i, 0], xlo - delta, xhi + delta, boxlo[0], boxhi[0], prd[0],
                            periodic[0]):
                    continue
                if _outside(x[i, 1], ylo - delta, yhi + delta, boxlo[1], boxhi[1], prd[1],
                            periodic[1]):
                    continue
                if _outside(x[i, 2], lo_current - delta, hi_current + delta, boxlo[2],
                            boxhi[2], prd[2], periodic[2]):
                    continue
            else:
                delx = minimum_image(x[i, 0] - xc, prd[0], periodic[0])
                dely = minimum_image(x[i, 1] - yc, prd[1], periodic[1])
                rsq = delx * delx + dely * dely
                r = rc + delta
                if rsq > r * r:
                    continue
                if _outside(x[i, 2], lo_current - delta, hi_current + delta, boxlo[2],
                            boxhi[2], prd[2], periodic[2]):
                    continue
        else:
            if _outside(x[i, 0], xlo - delta, xhi + delta, boxlo[0], boxhi[0], prd[0],
                        periodic[0]):
                continue
            if _outside(x[i, 1], lo_current - delta, hi_current + delta, boxlo[1], boxhi[1],
                        prd[1], periodic[1]):
                continue
        near[i] = True
    return near


@style("fix", "pour")
class FixPour(InsertionFix):
    """fix ID group pour N type seed keyword values ..."""

    def settings(self, args):
        system = self.system
        if len(args) < 3:
            raise LammpsError("Illegal fix pour command")
        self.require_sphere("Fix pour requires atom attributes radius, rmass")
        if system.box.triclinic:
            raise LammpsError("Fix pour in a triclinic box exists in LAMMPS but is not "
                              "modelled by pylmp")
        self.ninsert = inumeric(args[0])
        self.ntype = inumeric(args[1])
        self.seed = inumeric(args[2])
        if self.seed <= 0:
            raise LammpsError("Illegal fix pour command")
        self._options(args[3:])

        if not self.templates and (self.ntype <= 0 or self.ntype > system.atoms.ntypes):
            raise LammpsError("Invalid atom type in fix pour command")
        self._insertion_volume()
        self.check_templates()
        self.check_molecule_fixes()
        self.natom_max = max((mol.natoms for mol in self.templates), default=1)
        self.molradius_max = max((mol.molradius for mol in self.templates), default=0.0)
        self.fixrigid = None

        self.start_random()
        self.next_reneighbor = system.ntimestep + 1
        self.ninserted = 0
        self.first_init = True
        self.maxtag_all = 0
        self.maxmol_all = 0

    # -- the command line ---------------------------------------------------------------------
    def _options(self, args: list[str]) -> None:
        self.region = None
        self.idnext = False
        self.dstyle = DIAM_ONE
        self.radius_one = self.radius_max = 0.5
        self.radius_lo = self.radius_hi = 0.5
        self.radius_poly: list[float] = []
        self.frac_poly: list[float] = []
        self.density_lo = self.density_hi = 1.0
        self.volfrac = 0.25
        self.maxattempt = 50
        self.rate = 0.0
        self.vxlo = self.vxhi = self.vylo = self.vyhi = self.vy = self.vz = 0.0
        self.templates = []
        self.molfrac: list[float] = []
        self.rigid_id = self.shake_id = None
        options(Words(args, "fix pour"),
                {"region": self._read_region, "mol": self._read_mol,
                 "molfrac": self._read_molfrac,
                 "rigid": self._molecule_fix("rigid"), "shake": self._molecule_fix("shake"),
                 "id": self._read_id, "ignore": self._read_ignore, "diam": self._read_diam,
                 "dens": self._read_dens, "vol": self._read_vol, "rate": self._read_rate,
                 "vel": self._read_vel},
                "Illegal fix pour command argument: {word}")

    def _read_region(self, words: Words) -> None:
        name = words.word("pour region")
        region = self.system.regions.get(name)
        if region is None:
            raise LammpsError(f"Fix pour region {name} does not exist")
        self.region = region

    def _read_molfrac(self, words: Words) -> None:
        self.read_molfrac(words, EPSILON,
                          "Illegal fix pour command, must specify mol keyword before molfrac",
                          "Illegal fix pour command molfrac: {total}")

    def _read_id(self, words: Words) -> None:
        self.idnext = words.choice(("max", "next"), "Illegal fix pour command id argument: {word}",
                                   "pour id") == "next"

    def _read_ignore(self, words: Words) -> None:
        """Only line and triangle particles are ignored; atom_style sphere has none."""

    def _read_dens(self, words: Words) -> None:
        self.density_lo, self.density_hi = words.floats(2, "pour dens")
        if self.density_lo > self.density_hi:
            raise LammpsError(
                f"Illegal fix pour densities: {_fmt(self.density_lo)} exceeds "
                f"{_fmt(self.density_hi)}")

    def _read_vol(self, words: Words) -> None:
        words.need(2, "pour vol")
        self.volfrac = words.float()
        self.maxattempt = words.int()

    def _read_rate(self, words: Words) -> None:
        self.rate = words.float("pour rate")

    def _read_vel(self, words: Words) -> None:
        if self.system.dimension == 3:
            self.vxlo, self.vxhi, self.vylo, self.vyhi, self.vz = words.floats(5, "pour vel")
        else:
            self.vxlo, self.vxhi, self.vy = words.floats(3, "pour vel")
            self.vz = 0.0

    def _read_diam(self, words: Words) -> None:
        kind = words.word("pour diam")
        if kind == "one":
            self.dstyle = DIAM_ONE
            self.radius_one = 0.5 * words.float("pour diam one")
            self.radius_max = self.radius_one
        elif kind == "range":
            self.dstyle = DIAM_RANGE
            diameters = words.floats(2, "pour diam range")
            self.radius_lo, self.radius_hi = 0.5 * diameters[0], 0.5 * diameters[1]
            if self.radius_lo > self.radius_hi:
                raise LammpsError(
                    f"Illegal fix pour radii: {_fmt(self.radius_lo)} exceeds "
                    f"{_fmt(self.radius_hi)}")
            self.radius_max = self.radius_hi
        elif kind == "poly":
            npoly = words.int("pour diam poly")
            if npoly <= 0:
                raise LammpsError(f"Illegal fix pour poly number: {npoly}")
            words.need(2 * npoly, "pour diam poly")
            self.dstyle = DIAM_POLY
            self.radius_poly, self.frac_poly = [], []
            self.radius_max = 0.0
            for _ in range(npoly):
                radius = 0.5 * words.float()
                frac = words.float()
                if radius <= 0.0:
                    raise LammpsError(f"Illegal fix pour poly radius: {_fmt(radius)}")
                if frac < 0.0:
                    raise LammpsError(f"Illegal fix pour poly fraction: {_fmt(frac)}")
                self.radius_poly.append(radius)
                self.frac_poly.append(frac)
                self.radius_max = max(self.radius_max, radius)
            total = 0.0
            for frac in self.frac_poly:
                total += frac
            if abs(total - 1.0) > POLY_SUM_SMALL:
                raise LammpsError("Fix pour polydisperse fractions do not sum to 1.0")
        else:
            raise LammpsError("Illegal fix pour command")

    def _insertion_volume(self) -> None:
        """The block or z-cylinder to insert into; it must lie inside the box."""
        region = self.region
        if region is None:
            raise LammpsError("Must specify a region in fix pour")
        if not getattr(region, "bboxflag", region.interior):
            raise LammpsError(f"Fix pour region {region.id} does not support a bounding box")
        if getattr(region, "dynamic", False):
            raise LammpsError(f"Fix pour region {region.id} cannot be dynamic")
        box = self.system.box
        boxlo, boxhi = box.lo, box.hi
        if region.style_name == "block":
            self.cylinder = False
            self.xlo, self.xhi = region.xlo, region.xhi
            self.ylo, self.yhi = region.ylo, region.yhi
            self.zlo, self.zhi = region.zlo, region.zhi
            self.xc = self.yc = self.rc = 0.0
            if (self.xlo < boxlo[0] or self.xhi > boxhi[0] or self.ylo < boxlo[1]
                    or self.yhi > boxhi[1] or self.zlo < boxlo[2] or self.zhi > boxhi[2]):
                raise LammpsError("Insertion region extends outside simulation box")
        elif region.style_name == "cylinder":
            self.cylinder = True
            if region.axis != "z":
                raise LammpsError("Must use a z-axis cylinder region with fix pour")
            self.xc, self.yc, self.rc = region.c1, region.c2, region.radius
            self.zlo, self.zhi = region.lo, region.hi
            self.xlo = self.xhi = self.ylo = self.yhi = 0.0
            if (self.xc - self.rc < boxlo[0] or self.xc + self.rc > boxhi[0]
                    or self.yc - self.rc < boxlo[1] or self.yc + self.rc > boxhi[1]
                    or self.zlo < boxlo[2] or self.zhi > boxhi[2]):
                raise LammpsError("Insertion region extends outside simulation box")
        else:
            raise LammpsError("Must use a block or cylinder region with fix pour")
        if self.cylinder and self.system.dimension == 2:
            raise LammpsError("Must use a block region with fix pour for 2d simulations")

    # -- run setup ----------------------------------------------------------------------------
    def _gravity(self):
        found = [f for f in self.system.fixes if f.style_name.startswith("gravity")]
        if len(found) != 1:
            raise LammpsError("There must be exactly one fix gravity defined for fix pour")
        if found[0].varflag:
            raise LammpsError("Fix gravity for fix pour must be constant")
        return found[0]

    def init(self) -> None:
        system = self.system
        if self.first_init:
            self.first_init = False
            self._schedule()
        gravity = self._gravity()
        if system.dimension == 3:
            if (abs(gravity.xgrav) > EPSILON or abs(gravity.ygrav) > EPSILON
                    or abs(gravity.zgrav + 1.0) > EPSILON):
                raise LammpsError("Gravity must point in -z to use with fix pour in 3d")
        elif (abs(gravity.xgrav) > EPSILON or abs(gravity.ygrav + 1.0) > EPSILON
              or abs(gravity.zgrav) > EPSILON):
            raise LammpsError("Gravity must point in -y to use with fix pour in 2d")
        if -gravity.magnitude != self.grav:
            raise LammpsError("Gravity changed since fix pour was created")
        self.find_molecule_fixes(
            rigid=(f"Fix pour rigid fix {self.rigid_id} does not exist",
                   "Fix pour and fix rigid/small not using same molecule template ID"),
            shake=(f"Fix pour shake fix {self.shake_id} does not exist",
                   "Fix pour and fix shake not using same molecule template ID"))

    def _schedule(self) -> None:
        """First init: the insertion period (the fall time through the region), the number per
        insertion (volume fraction of the region), and LAMMPS's message about both."""
        system = self.system
        # ftm2v is 1 in the lj, si and cgs unit styles
        self.grav = -self._gravity().magnitude
        grav = self.grav
        if self.idnext:
            self.find_maxid()
        # the time to fall from the region top to its (moving) bottom
        if system.dimension == 3:
            v_relative = self.vz - self.rate
            delta = self.zhi - self.zlo
        else:
            v_relative = self.vy - self.rate
            delta = self.yhi - self.ylo
        t = (-v_relative - math.sqrt(v_relative * v_relative - 2.0 * grav * delta)) / grav
        self.nfreq = _c_int(t / system.dt + 0.5)
        self.nfirst = system.ntimestep + 1

        if system.dimension == 3:
            if not self.cylinder:
                dy = self.yhi - self.ylo
                if dy < 1.0:
                    dy = 1.0
                volume = (self.xhi - self.xlo) * dy * (self.zhi - self.zlo)
            else:
                volume = MY_PI * self.rc * self.rc * (self.zhi - self.zlo)
            if self.templates:
                r = self.molradius_max
                volume_one = 4.0 / 3.0 * MY_PI * r * r * r
            elif self.dstyle == DIAM_POLY:
                volume_one = 0.0
                for r, frac in zip(self.radius_poly, self.frac_poly):
                    volume_one += (4.0 / 3.0 * MY_PI * r * r * r) * frac
            else:
                r = self.radius_max
                volume_one = 4.0 / 3.0 * MY_PI * r * r * r
        else:
            volume = (self.xhi - self.xlo) * (self.yhi - self.ylo)
            if self.templates:
                r = self.molradius_max
                volume_one = MY_PI * r * r
            elif self.dstyle == DIAM_POLY:
                volume_one = 0.0
                for r, frac in zip(self.radius_poly, self.frac_poly):
                    volume_one += (MY_PI * r * r) * frac
            else:
                r = self.radius_max
                volume_one = MY_PI * r * r
        self.nper = _c_int(self.volfrac * volume / volume_one)
        if self.nper == 0:
            raise LammpsError("Fix pour insertion count per timestep is 0")
        nfinal = system.ntimestep + 1 + c_div(self.ninsert - 1, self.nper) * self.nfreq
        self.lmp.out.message(f"Particle insertion: {self.nper} every {self.nfreq} steps, "
                             f"{self.ninsert} by step {nfinal}")

    def setup_pre_exchange(self) -> None:
        """Each run inserts on its first step while grains remain to be poured."""
        if self.ninserted < self.ninsert:
            self.next_reneighbor = self.system.ntimestep + 1
        else:
            self.next_reneighbor = -1

    def reset_dt(self) -> None:
        # the schedule is in steps: once a run has fixed it, dt may not change
        if not self.system.first_run:
            raise LammpsError("Cannot change timestep with fix pour")

    def compute_scalar(self) -> float:
        return float(self.ninserted)

    # -- insertion ----------------------------------------------------------------------------
    def pre_exchange(self) -> None:
        system = self.system
        if self.next_reneighbor != system.ntimestep:
            return
        self.insert()
        if self.ninserted < self.ninsert:
            self.next_reneighbor += self.nfreq
        else:
            self.next_reneighbor = -1

    def _radius_sample(self) -> float:
        if self.dstyle == DIAM_ONE:
            return self.radius_one
        if self.dstyle == DIAM_RANGE:
            return self.radius_lo + self.random.uniform() * (self.radius_hi - self.radius_lo)
        value = self.random.uniform()
        i = 0
        total = 0.0
        while total < value:
            total += self.frac_poly[i]
            i += 1
        return self.radius_poly[i - 1]

    def _xyz_random(self, h: float) -> tuple[float, float, float]:
        uniform = self.random.uniform
        if self.system.dimension == 3:
            if not self.cylinder:
                x = self.xlo + uniform() * (self.xhi - self.xlo)
                y = self.ylo + uniform() * (self.yhi - self.ylo)
                return x, y, h
            while True:
                r1 = uniform() - 0.5
                r2 = uniform() - 0.5
                if r1 * r1 + r2 * r2 < 0.25:
                    break
            return self.xc + 2.0 * r1 * self.rc, self.yc + 2.0 * r2 * self.rc, h
        x = self.xlo + uniform() * (self.xhi - self.xlo)
        return x, h, 0.0

    def insert(self) -> None:
        """FixPour::pre_exchange on one rank: up to nper grains (or clumps), each at a random
        height drawn to spread insertion uniformly in time, retried at that height until it
        (each of its spheres) overlaps neither an existing nearby atom nor one inserted before
        it."""
        system = self.system
        atoms = system.atoms
        box = system.box
        dimension = system.dimension
        dt = system.dt
        uniform = self.random.uniform
        if not self.idnext:
            self.find_maxid()

        nnew = self.nper
        if self.ninserted + nnew > self.ninsert:
            nnew = self.ninsert - self.ninserted
        shift = float(system.ntimestep - self.nfirst) * dt * self.rate
        if dimension == 3:
            lo_current = self.zlo + shift
            hi_current = self.zhi + shift
        else:
            lo_current = self.ylo + shift
            hi_current = self.yhi + shift

        boxlo = box.lo.copy()
        boxhi = box.hi.copy()
        prd = boxhi - boxlo
        periodic = np.array(box.periodic, dtype=np.bool_)
        reach = self.molradius_max if self.templates else self.radius_max
        near = _near_mask(atoms.x, atoms.radius, reach, dimension, self.cylinder,
                          self.xlo, self.xhi, self.ylo, self.yhi, self.xc, self.yc, self.rc,
                          lo_current, hi_current, boxlo, boxhi, prd, periodic)
        nprevious = int(near.sum())
        xnear = np.empty((nprevious + max(nnew, 0) * self.natom_max, 4))
        xnear[:nprevious, :3] = atoms.x[near]
        xnear[:nprevious, 3] = atoms.radius[near]
        nnear = nprevious

        created = []    # (x, y, z, radius, vx, vy, vz, density, tag) of atoms this rank owns
        nsuccess = 0
        attempt = 0
        maxiter = nnew * self.maxattempt
        natom = 1
        while nsuccess < nnew:
            rn = uniform()
            h = hi_current - rn * rn * (hi_current - lo_current)
            if not self.templates:
                radtmp = self._radius_sample()
            success = False
            while attempt < maxiter:
                attempt += 1
                cx, cy, cz = self._xyz_random(h)
                if not self.templates:
                    if not _overlaps(cx, cy, cz, radtmp, xnear, nnear, prd, periodic):
                        success = True
                        break
                    continue
                imol, spheres, images, quat = self._place_molecule((cx, cy, cz))
                natom = len(spheres)
                if not _clump_overlaps(spheres, xnear, nnear, prd, periodic):
                    success = True
                    break
            if not success:
                break
            nsuccess += 1
            if self.templates:
                xnear[nnear:nnear + natom] = spheres
            else:
                xnear[nnear] = (cx, cy, cz, radtmp)
            nnear += natom
            # the velocity a grain would have after falling from the region top to here
            if dimension == 3:
                vx = self.vxlo + uniform() * (self.vxhi - self.vxlo)
                vy = self.vylo + uniform() * (self.vyhi - self.vylo)
                vz = -math.sqrt(self.vz * self.vz + 2.0 * self.grav * (cz - hi_current))
            else:
                vx = self.vxlo + uniform() * (self.vxhi - self.vxlo)
                vy = -math.sqrt(self.vy * self.vy + 2.0 * self.grav * (cy - hi_current))
                vz = 0.0
            if self.templates:
                self._add_molecule(imol, spheres, images, (vx, vy, vz), (cx, cy, cz), quat)
                continue
            denstmp = self.density_lo + uniform() * (self.density_hi - self.density_lo)
            if owned(box, dimension, (cx, cy, cz)):
                created.append((cx, cy, cz, radtmp, vx, vy, vz, denstmp, self.maxtag_all + 1))
            self.maxtag_all += 1

        ninserted_atoms = nnear - nprevious
        # LAMMPS counts molecules by the size of the last one tried
        ninserted_mols = ninserted_atoms // natom
        self.ninserted += ninserted_mols
        if ninserted_mols < nnew:
            self.lmp.out.warning("Fewer insertions than requested")
        if created:
            self._create(created)

    def _place_molecule(self, center):
        """The template molfrac picks, turned by a random rotation around its centre put at
        center: (index, spheres (n, 4) of x, y, z, radius, images, quaternion)."""
        imol, coords, images, quat = self.place_molecule(center)
        mol = self.templates[imol]
        spheres = np.empty((mol.natoms, 4))
        spheres[:, :3] = coords
        spheres[:, 3] = np.asarray(mol.radius) if mol.radiusflag else 0.5
        return imol, spheres, images, quat

    def _add_molecule(self, imol, spheres, images, velocity, center, quat) -> None:
        """The clump's atoms this rank owns, then the new body for fix rigid/small (placed by
        its geometric centre, not its centre of mass)."""
        system = self.system
        mol = self.templates[imol]
        which = [m for m in range(mol.natoms) if owned(system.box, system.dimension,
                                                       spheres[m])]
        first = system.atoms.n
        if which:
            add_template_atoms(system, mol, which, spheres[:, :3], images, velocity,
                               self.ntype, self.groupbit, self.maxtag_all, self.maxmol_all)
        if self.fixrigid is not None:
            self.fixrigid.set_molecule(first, self.maxtag_all, imol, center, velocity, quat)
        self.take_ids(mol.natoms, mol)

    def _create(self, created: list) -> None:
        """Append the new atoms: type, groups all + fix group, zero image, LAMMPS's mass."""
        atoms = self.system.atoms
        rows = atoms.add(len(created))
        data = np.array(created)
        atoms.column("x")[rows] = data[:, 0:3]
        atoms.column("radius")[rows] = data[:, 3]
        atoms.column("v")[rows] = data[:, 4:7]
        radius = data[:, 3]
        atoms.column("rmass")[rows] = 4.0 * MY_PI / 3.0 * radius * radius * radius * data[:, 7]
        atoms.column("id")[rows] = data[:, 8].astype(np.int64)
        atoms.column("type")[rows] = self.ntype
        atoms.column("mask")[rows] = 1 | self.groupbit
