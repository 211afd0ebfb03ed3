"""fix rigid: constrain clumps of atoms to move as rigid bodies (src/RIGID/fix_rigid.cpp).

``fix ID group rigid bodystyle args keyword values ...``: bodystyle ``single`` (the whole group
is one body), ``molecule`` (one body per molecule ID), ``custom`` (one per value of an integer
property ``i_name`` or an atom-style variable ``v_name``), ``group N g1 ... gN``. Keywords:
``force M xflag yflag zflag`` and ``torque M ...`` (per body range M, on/off), ``langevin Tstart
Tstop Tperiod seed``, ``infile file``, ``reinit yes/no``, ``gravity fixID``; ``couple`` and
``dilate`` are read as LAMMPS reads them (they only act in the barostatted styles); ``temp``,
``iso``, ``aniso``, ``x``, ``y``, ``z``, ``tparam``, ``pchain`` belong to the thermostat and
barostat styles (rigid/nvt, rigid/npt, rigid/nph), which pylmp does not model.

Each body is integrated by velocity-Verlet on its center of mass and Richardson iteration of
its quaternion (this class); fix rigid/nve (pylmp/styles/fix/rigid_nve.py) swaps in the
symplectic NO_SQUISH step. Bodies are set up at the first run (every run with ``reinit yes``):
mass, center, principal moments and axes, each atom's displacement in the body frame, then the
center's velocity and the angular momentum from the atoms. After each step the atoms' x, v and
(spheres) omega follow their body. Outputs: the scalar is the bodies' temperature, the array
f_ID[i][j] has 15 columns per body (xcm, vcm, fcm, torque, image flags); the constraint virial
enters the pressure (fix_modify virial, on by default); the degrees of freedom the bodies
remove are subtracted from temperature computes. ``extract("body")`` and
``extract("masstotal")`` give each atom's body (-1: none) and the bodies' masses, which the
granular pair styles and walls use for the effective mass of contacts (as LAMMPS's do).
"""

from __future__ import annotations

import numpy as np

from ... import domain
from ...arguments import Words, missing
from ...engine import rigid_atoms, rigid_bodies
from ...engine.random_mars import RanMars
from ...engine.rigid_math import EPSILON, orient_frame, principal_axes
from ...errors import LammpsError
from ...numeric import inumeric, logical, numeric
from ...registry import style
from .rigid_common import (
    AtomColumn,
    RigidFix,
    check_principal_moments,
    write_body_file,
    zero_out_of_plane,
)

ATTRIBUTE_PERBODY = 20   # words per body line of an infile
LANGEVIN_STYLES = ("rigid", "rigid/nve")


def rigid_group_overlap(system, groupbit: int) -> bool:
    """Whether an atom of the group is in a body of a rigid fix (Modify::
    check_rigid_group_overlap): a rigid fix whose bodies are not set up yet ends the search,
    as LAMMPS's null extract("body") does."""
    mask = system.atoms.mask
    for fix in system.fixes:
        if not fix.style_name.startswith("rigid"):
            continue
        if hasattr(fix, "extract"):
            body = fix.extract("body")
        else:
            body = fix.atom2body if getattr(fix, "setupflag", False) else None
        if body is None:
            break
        n = min(len(body), len(mask))
        if np.any(((mask[:n] & groupbit) != 0) & (np.asarray(body[:n]) >= 0)):
            return True
    return False


@style("fix", "rigid")
class FixRigid(RigidFix):
    array_flag = True
    size_array_cols = 15
    extarray = False
    restart_file = False   # infile: write_restart writes the bodies to FILE.rigid too
    message_name = "rigid"
    body1 = AtomColumn("body")

    def settings(self, args):
        self.thermo_virial = True
        system = self.system
        self.dimension = system.dimension
        words = Words(args, f"fix {self.style_name}")
        if not words:
            raise missing(f"fix {self.style_name}")
        self.body2mol = None
        self.mol2body = None
        self.maxmol = 0
        body = self._read_bodystyle(words)
        self.nbody = nbody = int(body.max()) + 1 if body.size and body.max() >= 0 else 0
        if self.rstyle == "group":
            self.nbody = nbody = self._ngroups
        if nbody == 0:
            raise LammpsError("No rigid bodies defined")

        self.masstotal = np.zeros(nbody)
        self.xcm = np.zeros((nbody, 3))
        self.vcm = np.zeros((nbody, 3))
        self.fcm = np.zeros((nbody, 3))
        self.inertia = np.zeros((nbody, 3))
        self.ex = np.zeros((nbody, 3))
        self.ey = np.zeros((nbody, 3))
        self.ez = np.zeros((nbody, 3))
        self.angmom = np.zeros((nbody, 3))
        self.omega = np.zeros((nbody, 3))
        self.torque = np.zeros((nbody, 3))
        self.quat = np.zeros((nbody, 4))
        self.imagebody = np.zeros((nbody, 3), dtype=np.int32)
        self.langextra = np.zeros((nbody, 6))
        self.fflag = np.ones((nbody, 3))
        self.tflag = np.ones((nbody, 3))
        if self.dimension == 2:
            self.fflag[:, 2] = 0.0
            self.tflag[:, 0] = self.tflag[:, 1] = 0.0
        self.size_array_rows = nbody
        self.virial = np.zeros(6)
        self.evflag = True     # the constraint virial is tallied at every step
        self.two_d = self.dimension == 2
        self.nlinear = 0
        self.extended = False

        self._keyword_defaults()
        self.tfactor = 0.0
        self._read_keywords(words)

        self.nrigid = np.bincount(body[body >= 0], minlength=nbody)
        if np.any(self.nrigid <= 1):
            raise LammpsError("One or zero atoms in rigid body")
        # per-atom state: each atom's body index plus one (0: in no body, so atoms added later
        # start outside every body), the image relative to its body's, the body-frame offset,
        # whether it is a finite-size atom of its body (LAMMPS's eflags SPHERE)
        self._add_columns({"body": (np.int32, 0), "xcmimage": (np.int32, 3),
                           "displace": (np.float64, 3), "sphere": (np.bool_, 0)})
        self.body1[:] = body + 1
        self.lmp.out.message(f"  {nbody} rigid bodies with {int(self.nrigid.sum())} atoms")

    @property
    def atom2body(self) -> np.ndarray:
        """Each atom's body index, -1 for atoms in no body (the kernels' form of body1)."""
        return np.subtract(self.body1, 1, dtype=np.int64)

    def extract(self, name: str):
        """FixRigid::extract: each atom's body index (-1: none) and the bodies' masses, once
        the bodies are set up (None before, as LAMMPS's null pointer)."""
        if name == "body":
            return self.atom2body if self.setupflag else None
        if name == "masstotal":
            return self.masstotal if self.setupflag else None
        if name == "t_target":
            return self.t_target
        return None

    def body_mass_per_atom(self) -> np.ndarray:
        """Each atom's body mass, 0 for atoms in no body: the mass_rigid the granular pair
        styles and walls take from extract("body") and extract("masstotal")."""
        body = self.atom2body
        return np.where(body >= 0, self.masstotal[np.maximum(body, 0)], 0.0)

    # -- arguments ------------------------------------------------------------------------------
    def _read_bodystyle(self, words: Words) -> np.ndarray:
        """Each atom's body index (-1: in no body) by the bodystyle."""
        system = self.system
        atoms = system.atoms
        ingroup = (atoms.mask & self.groupbit) != 0
        bodystyle = words.word()
        self.rstyle = bodystyle
        if bodystyle == "single":
            return np.where(ingroup, 0, -1)
        if bodystyle in ("molecule", "custom"):
            molecule = self._molecule_values(words, ingroup, bodystyle == "custom")
            self.rstyle = "molecule"
            return self._bodies_of_molecules(molecule, ingroup)
        if bodystyle == "group":
            words.need(1, f"fix {self.style_name} group")
            ngroups = inumeric(words.word())
            if ngroups <= 0:
                raise LammpsError(f"Illegal fix {self.style_name} number of groups {ngroups}")
            words.need(ngroups, f"fix {self.style_name} group")
            names = words.take(ngroups)
            bits = []
            for name in names:
                index = system.groups.find(name)
                if index < 0:
                    raise LammpsError(f"Could not find fix {self.style_name} group ID {name}")
                bits.append(1 << index)
            body = np.full(atoms.n, -1, dtype=np.int64)
            multiple = False
            for ibody, bit in enumerate(bits):
                member = ingroup & ((atoms.mask & bit) != 0)
                multiple |= bool(np.any(member & (body >= 0)))
                body[member] = ibody
            if multiple:
                raise LammpsError("One or more atoms belong to multiple rigid bodies")
            self._ngroups = ngroups
            return body
        raise LammpsError(f"Unknown fix {self.style_name} mode {bodystyle}")

    def _molecule_values(self, words: Words, ingroup: np.ndarray, custom: bool) -> np.ndarray:
        """The molecule ID of each atom (bodystyle molecule), or the custom property or
        atom-style variable shifted to start at 1 in the group (bodystyle custom)."""
        atoms = self.system.atoms
        if not custom:
            molecule = getattr(atoms, "molecule", None)
            if molecule is None:
                raise LammpsError(
                    f"Fix {self.style_name} molecule requires atom attribute molecule")
            return np.asarray(molecule, dtype=np.int64)
        words.need(1, f"fix {self.style_name} custom")
        name = words.word()
        if name.startswith("i_"):
            found = atoms.custom.get(name[2:])
            if found is None:
                raise LammpsError(f"Fix {self.style_name} custom requires previously defined "
                                  "property/atom")
            is_double, cols = found
            if is_double or cols:
                raise LammpsError(f"Fix {self.style_name} custom requires integer-valued "
                                  "property/atom vector")
            values = np.asarray(atoms.custom_column(name[2:]), dtype=np.int64)
            minval = int(values[ingroup].min()) if np.any(ingroup) else 2**31 - 1
            return np.where(ingroup, values - minval + 1, 0)
        if name.startswith("v_"):
            variables = self.lmp.variables
            if not variables.exists(name[2:]):
                raise LammpsError(f"Variable {name[2:]} for fix {self.style_name} custom does "
                                  "not exist")
            if not variables.is_atom_style(name[2:]):
                raise LammpsError(f"Fix {self.style_name} custom variable {name[2:]} is not "
                                  "atom-style variable")
            values = np.asarray(variables.compute_atom(name[2:], 1), dtype=np.float64)
            as_int = np.trunc(values).astype(np.int64)
            minval = int(as_int[ingroup].min()) if np.any(ingroup) else 2**31 - 1
            return np.where(ingroup, as_int - minval + 1, 0)
        raise LammpsError(f"Unsupported fix {self.style_name} custom property: {name}")

    def _bodies_of_molecules(self, molecule: np.ndarray, ingroup: np.ndarray) -> np.ndarray:
        """One body per molecule ID present in the group, numbered by increasing ID."""
        maxmol = int(molecule[ingroup].max()) if np.any(ingroup) else -1
        if maxmol + 1 > 2**31 - 1:
            raise LammpsError(f"Too many molecules for fix {self.style_name}")
        self.maxmol = maxmol
        counts = np.bincount(molecule[ingroup], minlength=maxmol + 1)
        mol2body = np.full(maxmol + 1, -1, dtype=np.int64)
        present = np.flatnonzero(counts)
        mol2body[present] = np.arange(len(present))
        self.mol2body = mol2body
        self.body2mol = present
        return np.where(ingroup, mol2body[np.where(ingroup, molecule, 0)], -1)

    def _read_keywords(self, words: Words) -> None:
        name = self.style_name
        illegal = LammpsError(f"Illegal fix {name} command")
        while words:
            key = words.word()
            if key in ("force", "torque"):
                if len(words) < 4:
                    if key == "force":
                        raise missing(f"fix {name} force")
                    raise illegal
                lo, hi = words.bounds(1, self.nbody)
                flags = []
                for _ in range(3):
                    word = words.word()
                    if word not in ("on", "off"):
                        raise illegal
                    flags.append(1.0 if word == "on" else 0.0)
                if key == "force" and self.dimension == 2 and flags[2] == 1.0:
                    raise LammpsError("Fix rigid z force cannot be on for 2d simulation")
                if key == "torque" and self.dimension == 2 and (flags[0] == 1.0
                                                                 or flags[1] == 1.0):
                    raise LammpsError("Fix rigid xy torque cannot be on for 2d simulation")
                target = self.fflag if key == "force" else self.tflag
                target[lo - 1:hi] = flags
            elif key == "langevin":
                if len(words) < 4:
                    raise illegal
                if name not in LANGEVIN_STYLES:
                    raise illegal
                self.langflag = True
                self.t_start = numeric(words.word())
                self.t_stop = numeric(words.word())
                self.t_period = numeric(words.word())
                seed = inumeric(words.word())
                if self.t_period <= 0.0:
                    raise LammpsError("Fix rigid langevin period must be > 0.0")
                if seed <= 0:
                    raise illegal
                self.random = RanMars(seed)
            elif key in ("temp", "iso", "aniso", "x", "y", "z"):
                if len(words) < 3:
                    raise illegal
                raise illegal   # only the thermostat and barostat styles take these
            elif key == "couple":
                words.need(1, f"fix {name} couple")
                coupling = words.word()
                if coupling not in ("xyz", "xy", "yz", "xz", "none"):
                    raise LammpsError(f"Unknown fix {name} couple option ")
            elif key == "dilate":
                words.need(1, f"fix {name} dilate")
                dilate = words.word()
                if dilate != "all" and self.system.groups.find(dilate) < 0:
                    raise LammpsError(f"Fix {name} dilate group ID {dilate} does not exist")
            elif key in ("tparam", "pchain"):
                count = 3 if key == "tparam" else 1
                words.need(count, f"fix {name} {key}")
                raise LammpsError(f"Illegal fix {name} command option {key}")
            elif key == "infile":
                words.need(1, f"fix {name} infile")
                self.infile = words.word()
                self.restart_file = True
                self.reinitflag = False
            elif key == "reinit":
                words.need(1, f"fix {name} reinit")
                self.reinitflag = logical(words.word())
            elif key == "gravity":
                words.need(1, f"fix {name} gravity")
                self.id_gravity = words.word()
            else:
                raise illegal

    # -- run setup ------------------------------------------------------------------------------
    def init(self) -> None:
        system = self.system
        self._refuse_unmodelled()
        self._check_fixes(overlap_warning=bool(self.infile))
        # the per-atom constraint virial, kept with the atoms, when compute stress/atom asks
        if any(getattr(c, "style_name", "") == "stress/atom" for c in system.computes.values()):
            if "vatom" not in self._columns:
                self._columns["vatom"] = system.atoms.extra_name(f"{self.id}:vatom")
                system.atoms.add_extra(self._columns["vatom"], np.float64, 6)
        if self.reinitflag or not self.setupflag:
            self.setup_bodies_static()
            if not self.infile:
                self.setup_bodies_dynamic()
            self.setupflag = True
        ndof = 0.0
        for b in range(self.nbody):
            ndof += self.fflag[b, 0] + self.fflag[b, 1] + self.fflag[b, 2]
            ndof += self.tflag[b, 0] + self.tflag[b, 1] + self.tflag[b, 2]
        ndof -= self.nlinear
        units = system.units
        self.tfactor = units.mvv2e / (ndof * units.boltz) if ndof > 0.0 else 0.0

    def _geometry(self):
        box = self.system.box
        return box.prd.astype(np.float64), box.periodic.astype(np.bool_)

    def setup_bodies_static(self) -> None:
        """Mass, center, principal moments and axes, quaternion, each atom's displacement in
        the body frame; the bodies' image flags reset (FixRigid::setup_bodies_static)."""
        atoms = self.system.atoms
        nbody = self.nbody
        body1 = self.body1
        inbody = body1 > 0
        self.sphere[:] = inbody & (atoms.radius > 0.0)
        self.extended = bool(np.any(self.sphere))
        xcmimage = self.xcmimage
        xcmimage[:] = np.where(inbody[:, None], atoms.image, 0)
        prd, periodic = self._geometry()
        if np.any((xcmimage != 0) & ~periodic):
            raise LammpsError("Fix rigid atom has non-zero image flag in a non-periodic "
                              "dimension")
        atom2body = self.atom2body
        rigid_atoms.mass_and_com(atoms.x, xcmimage, prd, atoms.rmass, atom2body,
                                 self.masstotal, self.xcm)
        self.vcm[:] = 0.0
        self.angmom[:] = 0.0
        self.imagebody[:] = 0
        from_file = np.zeros(nbody, dtype=np.bool_)
        if self.infile:
            self.setup_bodies_dynamic()
            records = self._read_infile(from_file)
            for b, record in records.items():
                self.masstotal[b] = record[0]
                self.xcm[b] = record[1:4]
                self.vcm[b] = record[10:13]
                self.angmom[b] = record[13:16]
                self.imagebody[b] = [int(w) for w in record[16:19]]
        self.pre_neighbor()
        tensors = np.empty((nbody, 6))
        rigid_atoms.space_inertia(atoms.x, xcmimage, prd, atoms.rmass, atoms.radius,
                                  self.sphere, atom2body, self.extended, self.xcm, tensors)
        if self.infile:
            for b, record in records.items():
                # file order ixx iyy izz ixy ixz iyz; the tensor's xx yy zz yz xz xy
                tensors[b, 0:3] = record[4:7]
                tensors[b, 5] = record[7]
                tensors[b, 4] = record[8]
                tensors[b, 3] = record[9]
        for b in range(nbody):
            self._principal_frame(b, tensors[b])
        rigid_atoms.body_displacements(atoms.x, xcmimage, prd, atom2body, self.xcm, self.ex,
                                       self.ey, self.ez, self.displace)
        rigid_atoms.body_frame_inertia(self.displace, atoms.rmass, atoms.radius, self.sphere,
                                       atom2body, self.extended, tensors)
        check_principal_moments(tensors, self.inertia, from_file)

    def _principal_frame(self, b: int, tensor: np.ndarray) -> None:
        """rigid_math.principal_frame's two steps, body by body; in 2d an axis not along z
        first swaps places with ez, so the quaternion stays a rotation about z."""
        inertia, ex, ey, ez = self.inertia[b], self.ex[b], self.ey[b], self.ez[b]
        if principal_axes(tensor, inertia, ex, ey, ez):
            raise LammpsError("Insufficient Jacobi rotations for rigid body")
        if self.dimension == 2 and (abs(ez[0]) > EPSILON or abs(ez[1]) > EPSILON):
            inertia[1], inertia[2] = inertia[2], inertia[1]
            swap = ey.copy()
            ey[:] = ez
            ez[:] = swap
        orient_frame(inertia, ex, ey, ez, self.quat[b])

    def setup_bodies_dynamic(self) -> None:
        """vcm and angmom of each body from its atoms (FixRigid::setup_bodies_dynamic)."""
        atoms = self.system.atoms
        prd, _ = self._geometry()
        rigid_atoms.momenta(atoms.x, atoms.v, atoms.omega, self.xcmimage, prd, atoms.rmass,
                            atoms.radius, self.sphere, self.atom2body, self.extended,
                            self.masstotal, self.xcm, self.vcm, self.angmom)

    def _read_infile(self, from_file: np.ndarray) -> dict[int, list[float]]:
        """The body lines of the infile (FixRigid::readfile): a count line, then per body
        ID mass xcm ycm zcm ixx iyy izz ixy ixz iyz vxcm vycm vzcm lx ly lz ix iy iz; the
        values after the ID by body index (the ID is the molecule ID for bodystyle molecule,
        else the body's number from 1)."""
        try:
            with open(self.infile) as stream:
                lines = stream.read().splitlines()
        except OSError as exc:
            raise LammpsError(f"Cannot open fix rigid infile {self.infile}: "
                              f"{exc.strerror}") from None
        pos = 0
        while True:
            if pos >= len(lines):
                raise LammpsError("Unexpected end of fix rigid infile")
            text = lines[pos].strip()
            pos += 1
            if text and not text.startswith("#"):
                break
        nlines = inumeric(text)
        self.lmp.out.message(f"Reading rigid body data for {nlines} bodies from file "
                             f"{self.infile}")
        if nlines < 0:
            raise LammpsError("Fix rigid infile has incorrect format")
        records: dict[int, list[float]] = {}
        body_lines = lines[pos:pos + nlines]
        if len(body_lines) < nlines:
            raise LammpsError("Unexpected end of fix rigid infile")
        if nlines and len(body_lines[0].split("#")[0].split()) != ATTRIBUTE_PERBODY:
            raise LammpsError("Incorrect rigid body format in fix rigid file")
        for line in body_lines:
            values = line.split("#")[0].split()
            try:
                ident = int(values[0])
            except (ValueError, IndexError):
                raise LammpsError(f"Invalid fix rigid infile: Not a valid integer number: "
                                  f"'{values[0] if values else ''}'") from None
            if self.rstyle == "molecule":
                if ident <= 0 or ident > self.maxmol:
                    raise LammpsError(f"Invalid fix rigid infile: invalid rigid molecule ID "
                                      f"{ident}")
                index = int(self.mol2body[ident])
            else:
                index = ident - 1
            if index < 0 or index >= self.nbody:
                raise LammpsError(f"Invalid fix rigid infile: invalid_rigid body ID "
                                  f"{index + 1}")
            from_file[index] = True
            records[index] = [numeric(w) for w in values[1:17]] + values[17:20]
        return records

    def write_restart_file(self, path: str) -> None:
        """path.rigid: the bodies in the infile format (FixRigid::write_restart_file), each
        named by its molecule ID for bodystyle molecule, else by its number from 1."""
        ids = self.body2mol if self.rstyle == "molecule" else np.arange(1, self.nbody + 1)
        write_body_file(path, self.system.ntimestep, self.nbody, ids, self.masstotal, self.xcm,
                        self.ex, self.ey, self.ez, self.inertia, self.vcm, self.angmom,
                        self.imagebody)

    def setup_pre_neighbor(self) -> None:
        self.pre_neighbor()

    def setup(self) -> None:
        """Initial fcm and torque (no Langevin term), omega from angmom, the
        atoms' velocities set from their bodies; the virial twice set_v's share
        (FixRigid::setup)."""
        self._sum_forces_and_torques()
        self._add_body_forces(self.masstotal, self.fcm, self.torque, None)
        if self.dimension == 2:
            self.enforce2d()
        self.langextra[:] = 0.0
        self.v_init()
        rigid_bodies.omegas(self.angmom, self.ex, self.ey, self.ez, self.inertia, self.omega)
        self.set_v()
        self.virial *= 2.0
        if self.vatom is not None:
            self.vatom[:] *= 2.0

    def _sum_forces_and_torques(self) -> None:
        atoms = self.system.atoms
        prd, _ = self._geometry()
        rigid_atoms.forces_and_torques(atoms.x, atoms.f, atoms.torque, self.xcmimage, prd,
                                       self.sphere, self.atom2body, self.extended, self.xcm,
                                       self.fcm, self.torque)

    # -- steps ----------------------------------------------------------------------------------
    def integrate_bodies_initial(self) -> None:
        rigid_bodies.verlet_initial(self.masstotal, self.xcm, self.vcm, self.fcm, self.angmom,
                                    self.omega, self.torque, self.quat, self.ex, self.ey,
                                    self.ez, self.inertia, self.fflag, self.tflag, self.dtv,
                                    self.dtf, self.dtq)

    def integrate_bodies_final(self) -> None:
        if self.dimension == 2:
            self.enforce2d()
        rigid_bodies.verlet_final(self.masstotal, self.vcm, self.fcm, self.angmom, self.omega,
                                  self.torque, self.ex, self.ey, self.ez, self.inertia,
                                  self.fflag, self.tflag, self.dtf)

    def pre_neighbor(self) -> None:
        """xcm back into the periodic box, the bodies' image flags counting the wraps, the
        atoms' xcmimage relative to them (FixRigid::pre_neighbor, image_shift)."""
        domain.remap_coords(self.xcm, self.imagebody, self.system.box)
        atoms = self.system.atoms
        rigid_atoms.image_shift(atoms.image, self.atom2body, self.imagebody, self.xcmimage)

    def compute_forces_and_torques(self) -> None:
        """The atoms' forces and torques summed on the bodies, the thermostat's (of the
        components the force and torque flags leave on) and gravity's added."""
        self._sum_forces_and_torques()
        flags = np.concatenate((self.fflag, self.tflag), axis=1)
        self._add_body_forces(self.masstotal, self.fcm, self.torque, flags * self.langextra)

    @property
    def vatom(self) -> np.ndarray | None:
        """Each atom's share of the constraint virial (None unless compute stress/atom)."""
        if "vatom" not in self._columns:
            return None
        atoms = self.system.atoms
        return atoms.extra[self._columns["vatom"]][: atoms.n]

    def _vatom_rows(self) -> np.ndarray:
        vatom = self.vatom
        return np.zeros((0, 6)) if vatom is None else vatom

    def v_init(self) -> None:
        """Fix::v_init: the step's virial, global and per atom, starts from zero."""
        self.virial[:] = 0.0
        if self.vatom is not None:
            self.vatom[:] = 0.0

    def deform(self, flag: int) -> None:
        """The bodies' centers to box fractions (0) or back (1) around a box change by fix
        deform remap x (FixRigid::deform)."""
        box = self.system.box
        if flag == 0:
            self.xcm[:] = domain.x2lamda(self.xcm, box.lo, box.prd)
        else:
            self.xcm[:] = domain.lamda2x(self.xcm, box.lo, box.prd)

    def enforce2d(self) -> None:
        """Zero the out-of-plane body values (FixRigid::enforce2d)."""
        zero_out_of_plane(self.xcm, self.vcm, self.fcm, self.torque, self.angmom, self.omega)

    def apply_langevin_thermostat(self) -> None:
        """Langevin force and torque on each body's 6 degrees of freedom, kept in langextra
        and added to fcm and torque when they are next summed (FixRigid::
        apply_langevin_thermostat)."""
        self.langextra[:] = self._langevin_forces(self.masstotal, self.vcm, self.omega,
                                                  self.ex, self.ey, self.ez, self.inertia)

    def _motion_arrays(self):
        return self.xcm, self.vcm, self.omega, self.ex, self.ey, self.ez

    def zero_momentum(self) -> None:
        """velocity ... zero linear rigid ID: every body's vcm zeroed, the atoms' velocities
        set from the bodies (FixRigid::zero_momentum; no virial)."""
        self.vcm[:] = 0.0
        self._set_v_without_virial()

    def zero_rotation(self) -> None:
        """velocity ... zero angular rigid ID: every body's angular momentum and omega
        zeroed, the atoms' velocities set from the bodies (FixRigid::zero_rotation)."""
        self.angmom[:] = 0.0
        self.omega[:] = 0.0
        self._set_v_without_virial()

    def _set_v_without_virial(self) -> None:
        saved = self.virial.copy()
        saved_atoms = None if self.vatom is None else self.vatom.copy()
        self.set_v()
        self.virial[:] = saved
        if saved_atoms is not None:
            self.vatom[:] = saved_atoms

    # -- outputs --------------------------------------------------------------------------------
    def dof(self, tgroupbit: int) -> int:
        """Degrees of freedom the bodies wholly in the temperature group remove: a 3d body
        of N point and M finite-size atoms keeps 6 of its 3N + 6M (5 if linear), a 2d body 3
        of 2N + 3M (FixRigid::dof)."""
        if not self.setupflag:
            self.lmp.out.warning("Cannot count rigid body degrees-of-freedom before bodies "
                                 "are fully initialized")
            return 0
        atoms = self.system.atoms
        body = self.body1.astype(np.int64) - 1
        counted = (body >= 0) & ((atoms.mask & tgroupbit) != 0)
        finite = counted & self.sphere
        point = counted & ~self.sphere
        mall = np.bincount(body[finite], minlength=self.nbody)
        nall = np.bincount(body[point], minlength=self.nbody)
        total = nall + mall
        if np.any((total > 0) & (total != self.nrigid)):
            self.lmp.out.warning("Computing temperature of portions of rigid bodies")
        n = 0
        self.nlinear = 0
        whole = total == self.nrigid
        for b in np.flatnonzero(whole):
            if self.dimension == 3:
                n += 3 * int(nall[b]) + 6 * int(mall[b]) - 6
                if np.any(self.inertia[b] == 0.0):
                    n += 1
                    self.nlinear += 1
            else:
                n += 2 * int(nall[b]) + 3 * int(mall[b]) - 3
        return n

    def compute_scalar(self) -> float:
        t = rigid_bodies.body_temperature_sum(self.masstotal, self.vcm, self.angmom, self.quat,
                                              self.inertia, self.fflag, self.tflag)
        return t * self.tfactor

    def compute_array(self, i: int, j: int) -> float:
        if j < 3:
            return float(self.xcm[i, j])
        if j < 6:
            return float(self.vcm[i, j - 3])
        if j < 9:
            return float(self.fcm[i, j - 6])
        if j < 12:
            return float(self.torque[i, j - 9])
        return float(self.imagebody[i, j - 12])
