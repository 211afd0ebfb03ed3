"""fix deposit: insert one atom or molecule every M steps (src/fix_deposit.cpp, 22 Jul 2025).

On one rank, as LAMMPS: the same RanPark draws in the same order (trial positions inside the
region, uniform or gaussian, the var test, global/local heights, the molecule's type and
orientation, the velocity), the same arithmetic for positions, rotations and velocities, the
same IDs, warnings and restart record, so a seed deposits the same particles as LAMMPS.
"""

from __future__ import annotations

import math
import struct

import numpy as np

from ...arguments import TerseWords, Words, missing, options
from ...engine.jit import kernel
from ...errors import LammpsError
from ...formatting import fmt
from ...registry import style
from .insertion import (
    SPHERE_MASS,
    SPHERE_RADIUS,
    InsertionFix,
    add_template_atoms,
    c_div,
    minimum_image,
    owned,
)

MOLFRAC_EPSILON = 1.0e6   # LAMMPS's tolerance of the molfrac sum (sic: any sum passes)
ATOM, MOLECULE = "atom", "molecule"
ILLEGAL = "Illegal fix deposit command"
RESTART_LAYOUT = "<ddqqq"


@kernel
def _too_near(coords, natom, x, nearsq, prd, periodic):
    """Any existing atom closer than sqrt(nearsq) to any of the candidate's atoms, distances
    by minimum image (FixDeposit::pre_exchange's near test)."""
    for m in range(natom):
        for i in range(x.shape[0]):
            delx = minimum_image(coords[m, 0] - x[i, 0], prd[0], periodic[0])
            dely = minimum_image(coords[m, 1] - x[i, 1], prd[1], periodic[1])
            delz = minimum_image(coords[m, 2] - x[i, 2], prd[2], periodic[2])
            if delx * delx + dely * dely + delz * delz < nearsq:
                return True
    return False


@kernel
def _highest(x, cx, cy, dim, start, local, deltasq, dimension, prd, periodic):
    """The highest atom (coordinate dim) of all, or of those laterally within sqrt(deltasq)
    of (cx, cy) by minimum image (the global and local keywords)."""
    top = start
    for i in range(x.shape[0]):
        if local:
            delx = minimum_image(cx - x[i, 0], prd[0], periodic[0])
            dely = minimum_image(cy - x[i, 1], prd[1], periodic[1])
            rsq = delx * delx if dimension == 2 else delx * delx + dely * dely
            if rsq > deltasq:
                continue
        if x[i, dim] > top:
            top = x[i, dim]
    return top


@style("fix", "deposit")
class FixDeposit(InsertionFix):
    """fix ID group deposit N type M seed keyword values ..."""

    radius_max = SPHERE_RADIUS   # of a single atom (AtomVecSphere::create_atom)

    def settings(self, args):
        system = self.system
        words = TerseWords(args, ILLEGAL)
        words.need(4)
        self.ninsert, self.ntype, self.nfreq, self.seed = (words.int() for _ in range(4))
        if self.seed <= 0:
            raise LammpsError(ILLEGAL)
        self._options(words)

        if self.mode == ATOM and (self.ntype <= 0 or self.ntype > system.atoms.ntypes):
            raise LammpsError("Invalid atom type in fix deposit command")
        region = self.region
        if region is None:
            raise LammpsError("Must specify a region in fix deposit")
        if not region.bboxflag:
            raise LammpsError("Fix deposit region does not support a bounding box")
        if region.dynamic_check():
            raise LammpsError("Fix deposit region cannot be dynamic")
        lo, hi = region.extent()
        self.xlo, self.ylo, self.zlo = (float(v) for v in lo)
        self.xhi, self.yhi, self.zhi = (float(v) for v in hi)
        box = system.box
        if (self.xlo < box.lo[0] or self.xhi > box.hi[0] or self.ylo < box.lo[1]
                or self.yhi > box.hi[1] or self.zlo < box.lo[2] or self.zhi > box.hi[2]):
            raise LammpsError("Deposition region extends outside simulation box")

        self.check_templates()
        self.check_molecule_fixes()
        self._scale()

        self.maxtag_all = 0
        self.maxmol_all = 0
        if self.idnext:
            self.find_maxid()
        self.start_random()
        self.next_reneighbor = system.ntimestep + 1
        self.nfirst = self.next_reneighbor - self.nfreq
        self.ninserted = 0
        self.warnflag = True
        self.fixrigid = None

    # -- the command line ---------------------------------------------------------------------
    def _options(self, words: Words) -> None:
        """FixDeposit::options: a missing value is ILLEGAL, except after var and set."""
        self.region_id = None
        self.region = None
        self.var_name = None
        self.set_names = {"x": None, "y": None, "z": None}
        self.mode = ATOM
        self.templates = []
        self.molfrac: list[float] = []
        self.rigid_id = self.shake_id = None
        self.idnext = False
        self.globalflag = self.localflag = False
        self.lo = self.hi = self.deltasq = 0.0
        self.nearsq = 0.0
        self.maxattempt = 10
        self.rateflag = False
        self.rate = 0.0
        self.vxlo = self.vxhi = self.vylo = self.vyhi = self.vzlo = self.vzhi = 0.0
        self.gaussian = False
        self.sigma = 1.0
        self.xmid = self.ymid = self.zmid = 0.0
        self.scaleflag = True
        self.targetflag = False
        self.tx = self.ty = self.tz = 0.0
        self.orientflag = False
        self.rx = self.ry = self.rz = 0.0
        options(words,
                {"region": self._read_region, "var": self._read_var, "set": self._read_set,
                 "mol": self._read_mol, "molfrac": self._read_molfrac,
                 "rigid": self._molecule_fix("rigid"), "shake": self._molecule_fix("shake"),
                 "id": self._read_id, "global": self._read_global, "local": self._read_local,
                 "near": self._read_near, "attempt": self._read_attempt,
                 "rate": self._read_rate, "vx": self._velocity_range("vx"),
                 "vy": self._velocity_range("vy"), "vz": self._velocity_range("vz"),
                 "orient": self._read_orient, "units": self._read_units,
                 "gaussian": self._read_gaussian, "target": self._read_target},
                ILLEGAL)
        self._check_variables()

    def _read_region(self, words: Words) -> None:
        name = words.word()
        region = self.system.regions.get(name)
        if region is None:
            raise LammpsError(f"Region ID {name} for fix deposit does not exist")
        self.region, self.region_id = region, name

    def _read_var(self, words: Words) -> None:
        if not words:
            raise missing("fix deposit var")
        self.var_name = words.word()

    def _read_set(self, words: Words) -> None:
        if len(words) < 2:
            raise missing("fix deposit set")
        dim, name = words.take(2)
        if dim not in self.set_names:
            # LAMMPS names the variable, not the dimension, in this message
            raise LammpsError(f"Unknown fix deposit set option {name}")
        self.set_names[dim] = name

    def _read_mol(self, words: Words) -> None:
        super()._read_mol(words)
        self.mode = MOLECULE

    def _read_molfrac(self, words: Words) -> None:
        self.read_molfrac(words, MOLFRAC_EPSILON, ILLEGAL, ILLEGAL)

    def _read_id(self, words: Words) -> None:
        self.idnext = words.choice(("max", "next"), ILLEGAL) == "next"

    def _read_global(self, words: Words) -> None:
        self.globalflag, self.localflag = True, False
        self.lo, self.hi = words.floats(2)

    def _read_local(self, words: Words) -> None:
        self.localflag, self.globalflag = True, False
        self.lo, self.hi, delta = words.floats(3)
        self.deltasq = delta * delta

    def _read_near(self, words: Words) -> None:
        near = words.float()
        self.nearsq = near * near

    def _read_attempt(self, words: Words) -> None:
        self.maxattempt = words.int()

    def _read_rate(self, words: Words) -> None:
        self.rateflag = True
        self.rate = words.float()

    def _velocity_range(self, key: str):
        """vx, vy or vz lo hi: the range of that velocity component."""
        def read(words: Words) -> None:
            lo, hi = words.floats(2)
            setattr(self, f"{key}lo", lo)
            setattr(self, f"{key}hi", hi)
        return read

    def _read_orient(self, words: Words) -> None:
        self.orientflag = True
        self.rx, self.ry, self.rz = words.floats(3)
        if self.system.dimension == 2 and (self.rx != 0.0 or self.ry != 0.0):
            raise LammpsError("Illegal fix deposit orient settings")
        if self.rx == 0.0 and self.ry == 0.0 and self.rz == 0.0:
            raise LammpsError("Illegal fix deposit orient settings")

    def _read_units(self, words: Words) -> None:
        self.scaleflag = words.choice(("box", "lattice"), ILLEGAL) == "lattice"

    def _read_gaussian(self, words: Words) -> None:
        self.xmid, self.ymid, self.zmid, self.sigma = words.floats(4)
        self.gaussian = True

    def _read_target(self, words: Words) -> None:
        self.tx, self.ty, self.tz = words.floats(3)
        self.targetflag = True

    def _check_variables(self) -> None:
        named = [n for n in self.set_names.values() if n is not None]
        if (self.var_name is None) != (not named):
            raise LammpsError("Incomplete use of variables in fix deposit command")
        if self.var_name is None:
            return
        table = self.lmp.variables.table
        if self.var_name not in table:
            raise LammpsError(f"Variable {self.var_name} for fix deposit does not exist")
        if not self.lmp.variables.is_equal_style(self.var_name):
            raise LammpsError("Variable for fix deposit is invalid style")
        name = self.set_names["x"]
        if name is not None:
            if name not in table:
                raise LammpsError(f"Variable {name} for fix deposit does not exist")
            if table[name].style != "internal":
                raise LammpsError(f"Variable {name} for fix deposit is invalid style")
        # LAMMPS looks the y and z variables up without checking that they exist; one that
        # does not is never set (as there)
        for dim in "yz":
            name = self.set_names[dim]
            if name in table and table[name].style != "internal":
                raise LammpsError(f"Variable {name} for fix deposit is invalid style")

    def _scale(self) -> None:
        """Distances and velocities in lattice spacings unless ``units box``."""
        lattice = self.system.lattice
        if self.scaleflag and lattice is not None:
            xscale, yscale, zscale = lattice.xlattice, lattice.ylattice, lattice.zlattice
        else:
            xscale = yscale = zscale = 1.0
        vertical = yscale if self.system.dimension == 2 else zscale
        self.lo *= vertical
        self.hi *= vertical
        self.rate *= vertical
        self.deltasq *= xscale * xscale
        self.nearsq *= xscale * xscale
        self.vxlo *= xscale
        self.vxhi *= xscale
        self.vylo *= yscale
        self.vyhi *= yscale
        self.vzlo *= zscale
        self.vzhi *= zscale
        self.xmid *= xscale
        self.ymid *= yscale
        self.zmid *= zscale
        self.sigma *= xscale
        self.tx *= xscale
        self.ty *= yscale
        self.tz *= zscale

    # -- run setup ----------------------------------------------------------------------------
    def init(self) -> None:
        system = self.system
        self.warnflag = True
        region = system.regions.get(self.region_id)
        if region is None:
            raise LammpsError(f"Region ID {self.region_id} for fix deposit does not exist")
        self.region = region
        self.find_molecule_fixes(
            rigid=(f"Fix deposit rigid fix ID {self.rigid_id} does not exist",
                   "Fix deposit and rigid fix are not using the same molecule template ID"),
            shake=(f"Fix deposit shake fix ID {self.shake_id} does not exist",
                   "Fix deposit and fix shake are not using the same molecule template ID"))
        # inserted atoms closer than the sum of radii would overlap: LAMMPS warns
        maxradall = float(system.atoms.radius.max(initial=0.0))
        if self.mode == MOLECULE:
            maxradinsert = 0.0
            for mol in self.templates:
                maxradinsert = max(maxradinsert, mol.maxradius if mol.radiusflag else 0.5)
        else:
            maxradinsert = 0.5
        separation = max(2.0 * maxradinsert, maxradall + maxradinsert)
        if math.sqrt(self.nearsq) < separation:
            self.lmp.out.warning(
                f"Fix deposit near setting < possible overlap separation {fmt(separation)}")

    def setup_pre_exchange(self) -> None:
        if self.ninserted < self.ninsert:
            steps = self.system.ntimestep - self.nfirst
            self.next_reneighbor = self.nfirst + c_div(steps, self.nfreq) * self.nfreq + self.nfreq
        else:
            self.next_reneighbor = 0

    def compute_scalar(self) -> float:
        return float(self.ninserted)

    # -- restart (FixDeposit::write_restart / restart) ----------------------------------------
    def restart_global_state(self) -> bytes:
        return struct.pack(RESTART_LAYOUT, float(self.random.seed), float(self.ninserted),
                           self.nfirst, self.next_reneighbor, self.system.ntimestep)

    def restart_global_restore(self, data: bytes) -> None:
        seed, ninserted, nfirst, next_reneighbor, ntimestep = struct.unpack_from(
            RESTART_LAYOUT, data)
        self.seed = int(seed)
        self.ninserted = int(ninserted)
        self.nfirst = nfirst
        self.next_reneighbor = next_reneighbor
        if ntimestep != self.system.ntimestep:
            raise LammpsError("Must not reset timestep when restarting this fix")
        self.random.reset(self.seed)

    # -- insertion ----------------------------------------------------------------------------
    def _trial_point(self) -> tuple[float, float, float]:
        """A point in the region: uniform in its bounding box, or gaussian about the centre,
        drawn again until the region holds it."""
        region = self.region
        draw = self.random.uniform
        gauss = self.random.gaussian
        while True:
            if self.gaussian:
                x = self.xmid + gauss() * self.sigma
                y = self.ymid + gauss() * self.sigma
                z = self.zmid + gauss() * self.sigma
            else:
                x = self.xlo + draw() * (self.xhi - self.xlo)
                y = self.ylo + draw() * (self.yhi - self.ylo)
                z = self.zlo + draw() * (self.zhi - self.zlo)
            if region.match(x, y, z):
                return x, y, z

    def _variable_accepts(self, coord) -> bool:
        table = self.lmp.variables.table
        for dim, value in zip("xyz", coord):
            variable = table.get(self.set_names[dim])
            if variable is not None:
                variable.value = value
        return self.lmp.variables.evaluate(self.var_name) != 0.0

    def pre_exchange(self) -> None:
        system = self.system
        if self.next_reneighbor != system.ntimestep:
            return
        atoms = system.atoms
        box = system.box
        dimension = system.dimension
        draw = self.random.uniform
        offset = 0.0
        if self.rateflag:
            offset = float(system.ntimestep - self.nfirst) * system.dt * self.rate
        if not self.idnext:
            self.find_maxid()
        prd = box.hi - box.lo
        periodic = np.array(box.periodic, dtype=np.bool_)
        vertical = 1 if dimension == 2 else 2

        success = False
        attempt = 0
        while attempt < self.maxattempt:
            attempt += 1
            coord = list(self._trial_point())
            if self.var_name is not None and not self._variable_accepts(coord):
                continue
            coord[vertical] += offset
            if self.globalflag or self.localflag:
                top = _highest(atoms.x, coord[0], coord[1], vertical, float(box.lo[vertical]),
                               self.localflag, self.deltasq, dimension, prd, periodic)
                coord[vertical] = top + self.lo + draw() * (self.hi - self.lo)

            if self.mode == ATOM:
                imol = -1
                coords = np.array([coord])
                images = np.zeros((1, 3), dtype=np.int32)
                quat = None
            else:
                imol, coords, images, quat = self.place_molecule(
                    coord, [self.rx, self.ry, self.rz] if self.orientflag else None)
            if _too_near(coords, len(coords), atoms.x, self.nearsq, prd, periodic):
                continue

            vnew = [self.vxlo + draw() * (self.vxhi - self.vxlo),
                    self.vylo + draw() * (self.vyhi - self.vylo),
                    self.vzlo + draw() * (self.vzhi - self.vzlo)]
            if self.targetflag:
                vel = math.sqrt(vnew[0] * vnew[0] + vnew[1] * vnew[1] + vnew[2] * vnew[2])
                delx = self.tx - coord[0]
                dely = self.ty - coord[1]
                delz = self.tz - coord[2]
                rsq = delx * delx + dely * dely + delz * delz
                if rsq > 0.0:
                    rinv = math.sqrt(1.0 / rsq)
                    vnew = [delx * rinv * vel, dely * rinv * vel, delz * rinv * vel]
            nlocalprev = atoms.n
            self._create(coords, images, vnew, imol)
            if self.fixrigid is not None:
                # FixRigidSmall::set_molecule: coord is the geometric centre, not the COM
                self.fixrigid.set_molecule(nlocalprev, self.maxtag_all, imol, coord, vnew, quat)
            success = True
            break

        if self.warnflag and not success:
            self.lmp.out.warning("One or more particle depositions were unsuccessful")
            self.warnflag = False
        if success:
            self.take_ids(len(coords), self.templates[imol] if self.mode == MOLECULE else None)
            self.ninserted += 1
        if self.ninserted < self.ninsert:
            self.next_reneighbor += self.nfreq
        else:
            self.next_reneighbor = 0

    def _create(self, coords, images, vnew, imol) -> None:
        """The atoms this rank owns, as AtomVecSphere::create_atom makes them (radius 0.5,
        density 1) unless the template gives them; IDs after the largest; groups all + the
        fix group."""
        system = self.system
        which = [m for m in range(len(coords)) if owned(system.box, system.dimension,
                                                        coords[m])]
        if not which:
            return
        if self.mode == MOLECULE:
            add_template_atoms(system, self.templates[imol], which, coords, images, vnew,
                               self.ntype, self.groupbit, self.maxtag_all, self.maxmol_all)
            return
        atoms = system.atoms
        rows = atoms.add(1)
        atoms.x[rows] = coords[0]
        atoms.v[rows] = vnew
        atoms.id[rows] = self.maxtag_all + 1
        atoms.mask[rows] = 1 | self.groupbit
        atoms.type[rows] = self.ntype
        atoms.radius[rows] = SPHERE_RADIUS
        atoms.rmass[rows] = SPHERE_MASS
