"""fix rigid/small: constrain clusters of atoms to move as rigid bodies, one body per molecule
ID (src/RIGID/fix_rigid_small.cpp), integrated with LAMMPS's Richardson quaternion scheme.

``fix ID group rigid/small molecule [keyword values ...]``; keywords ``langevin Tstart Tstop
Tperiod seed``, ``infile file``, ``reinit yes/no``, ``mol template-ID`` (bodies fix pour or
deposit will insert, see ``set_molecule``), ``gravity fix-ID`` (gravity on each centre of mass,
for a ``fix gravity ... disable``). The thermostat/barostat keywords (temp, iso, aniso, x, y,
z, tparam, pchain) belong to the rigid/n?t/small styles: LAMMPS's errors for rigid/small;
couple and dilate are read and have no effect, as in LAMMPS. ``custom i_name|v_name`` makes
the bodies from an integer property/atom vector or an atom-style variable instead.

Each step follows LAMMPS: initial_integrate (half kick, drift, Richardson rotation, then every
body atom placed by set_xv), post_force (Langevin forces of the bodies), final_integrate (sum
of the atoms' forces and torques about the centres of mass, thermostat and gravity forces,
second half kick, set_v). Bodies are set up from their atoms at each run's setup
(setup_pre_neighbor: mass, centre of mass with image flags unwrapped, inertia tensor
diagonalised by MathEigen::jacobi3, body-frame displacements; then velocities and angular
momenta) unless ``reinit no`` or ``infile``. Spheres in a body (radius > 0) are LAMMPS's
extended particles: their own inertia and spin count and they take the body's omega.

The body masses reach the granular pair styles and walls through ``body_mass_per_atom``
(LAMMPS's extract("body") and extract("masstotal")); ``dof`` is what temperature computes
remove; the constraint forces' virial goes to compute pressure and, per atom, to compute
stress/atom (fix_modify virial); with ``infile`` or ``mol`` write_restart also writes the
bodies to ``file.rigid`` in the infile format. ``fix_modify bodyforces early|late`` as in
LAMMPS. Not modelled (refused): triclinic boxes, run_style pylmp/accurate.
"""

from __future__ import annotations

import math
import re
import time

import numpy as np

from ...domain import remap_coords
from ...engine import rigid_atoms, rigid_bodies, rigid_math
from ...engine.random_mars import RanMars
from ...errors import LammpsError
from ...formatting import fmt, fmt_general
from ...hooks import FINAL_INTEGRATE, INITIAL_INTEGRATE, POST_FORCE, PRE_NEIGHBOR
from ...numeric import inumeric, logical, numeric
from ...registry import style
from .rigid_common import (
    AtomColumn,
    RigidFix,
    check_principal_moments,
    write_body_file,
    zero_out_of_plane,
)

BIG = 1.0e20

# the keywords of the thermostatted/barostatted variants, with their value counts and the
# styles that take them (FixRigidSmall's constructor)
_NH_KEYWORDS = {
    "temp": (3, "^rigid/n.t/small"), "iso": (3, "^rigid/np./small"),
    "aniso": (3, "^rigid/np./small"), "x": (3, "^rigid/np./small"),
    "y": (3, "^rigid/np./small"), "z": (3, "^rigid/np./small"),
    "tparam": (3, "^rigid/n.t/small"), "pchain": (1, "^rigid/np./small"),
}


class Bodies:
    """The per-body arrays of one rigid fix, rows 0..n-1 in LAMMPS's body order (owning atoms'
    order at creation, inserted bodies appended)."""

    VECTORS = ("xcm", "vcm", "fcm", "torque", "angmom", "omega", "inertia", "ex", "ey", "ez")

    def __init__(self, n: int = 0):
        self.n = n
        self.mass = np.zeros(n)
        for name in self.VECTORS:
            setattr(self, name, np.zeros((n, 3)))
        self.quat = np.zeros((n, 4))
        self.conjqm = np.zeros((n, 4))
        self.image = np.zeros((n, 3), np.int32)

    def names(self):
        return ("mass", *self.VECTORS, "quat", "conjqm", "image")

    def append(self, count: int) -> int:
        """Room for ``count`` more bodies (zeroed); returns the first new row."""
        first = self.n
        for name in self.names():
            old = getattr(self, name)
            new = np.zeros((first + count,) + old.shape[1:], old.dtype)
            new[:first] = old
            setattr(self, name, new)
        self.n += count
        return first

    def remove(self, rows) -> np.ndarray:
        """Delete bodies as FixRigidSmall::copy_arrays does, the last body moving into each
        freed row; returns the old row -> new row map (-1: deleted)."""
        original = np.arange(self.n)    # the old row each row now holds
        for row in sorted(rows):
            slot = int(np.flatnonzero(original[: self.n] == row)[0])
            last = self.n - 1
            for name in self.names():
                arr = getattr(self, name)
                arr[slot] = arr[last]
            original[slot] = original[last]
            self.n -= 1
        for name in self.names():
            setattr(self, name, getattr(self, name)[: self.n].copy())
        remap = np.full(len(original), -1, np.int64)
        remap[original[: self.n]] = np.arange(self.n)
        return remap


@style("fix", "rigid/small")
class FixRigidSmall(RigidFix):
    enforce2d_flag = True
    two_d = False   # the atoms follow their bodies in 3d (2d: enforce2d zeroes the bodies')
    bodytag = AtomColumn()
    bodyown = AtomColumn()

    def settings(self, args):
        name = self.style_name
        system = self.system
        self.thermo_virial = True
        self.virial = np.zeros(6)
        if len(args) < 1:
            raise LammpsError(f"Illegal fix {name} command: missing argument(s)")
        self.lmp.out.message(f"Fix {name} setup ...")
        atoms = system.atoms
        self.body_ids = self._body_ids(args)
        if not getattr(system, "atom_map", True):
            raise LammpsError(f"Fix {name} requires an atom map, see atom_modify")

        self._keyword_defaults()
        self.onemols = None
        self.nh_settings: dict[str, list[str]] = {}
        self._options(args[2 if args[0] == "custom" else 1:])

        if self.onemols is not None:
            for template in self.onemols:
                if not getattr(template, "xflag", True):
                    raise LammpsError(f"Fix {name} molecule must have coordinates")
                if not getattr(template, "typeflag", True):
                    raise LammpsError(f"Fix {name} molecule must have atom types")
                for step in ("compute_center", "compute_mass", "compute_com",
                             "compute_inertia"):
                    getattr(template, step, lambda: None)()

        # per-atom state, kept with the atoms: the owning atom's ID (0: in no body), the
        # body row + 1 of an owning atom, the image relative to the body, the body-frame
        # offset, whether the atom is an extended (finite-size) particle of its body
        self._add_columns({"bodytag": (np.int64, 0), "bodyown": (np.int64, 0),
                           "xcmimage": (np.int32, 3), "displace": (np.float64, 3),
                           "sphere": (np.bool_, 0)})

        start = time.perf_counter()
        self.maxextent = self.create_bodies()
        self.lmp.out.message(f"  create bodies CPU = {time.perf_counter() - start:.3f} seconds")
        bodytag = self.bodytag
        owners = np.flatnonzero(bodytag == atoms.id)
        self.bodies = Bodies(len(owners))
        self.bodyown[:] = 0
        self.bodyown[owners] = np.arange(1, len(owners) + 1)
        self.nbody = len(owners)
        self.atom2body = np.full(atoms.n, -1, np.int64)
        self.extended = False
        self.nlinear = 0
        self.langextra = np.zeros((0, 6))
        self.random = RanMars(self.seed) if self.langflag else None
        natoms = int(np.count_nonzero(bodytag > 0))
        self.lmp.out.message(f"  {self.nbody} rigid bodies with {natoms} atoms\n"
                             f"  {fmt_general(self.maxextent, 8)} = max distance from body "
                             "owner to body atom")
        if not self.langflag:
            self.hooks = (INITIAL_INTEGRATE, PRE_NEIGHBOR, FINAL_INTEGRATE)

    # -- arguments --------------------------------------------------------------------------
    def _body_ids(self, args: list[str]) -> np.ndarray:
        """Each atom's body ID: its molecule ID (bodystyle molecule), or for ``custom`` an
        integer property/atom vector i_name or atom-style variable v_name, shifted so the
        group's smallest value is 1 (atoms outside the group 0)."""
        name = self.style_name
        atoms = self.system.atoms
        if args[0] == "molecule":
            if atoms.molecule is None:
                raise LammpsError(f"Fix {name} requires atom attribute molecule")
            return atoms.molecule.copy()
        if args[0] != "custom":
            raise LammpsError(f"Unknown fix {name} keyword {args[0]}")
        if len(args) < 2:
            raise LammpsError("Illegal fix rigid/small command")
        source = args[1]
        if source.startswith("i_"):
            spec = atoms.custom.get(source[2:])
            if spec is None:
                raise LammpsError(f"Fix {name} custom requires previously defined "
                                  "property/atom")
            if spec[0] or spec[1]:
                raise LammpsError(f"Fix {name} custom requires integer-valued property/atom "
                                  "vector")
            values = atoms.custom_column(source[2:]).astype(np.int64)
        elif source.startswith("v_"):
            variables = self.lmp.variables
            var = source[2:]
            if not variables.exists(var):
                raise LammpsError(f"Variable {var} for fix {name} custom does not exist")
            if not variables.is_atom_style(var):
                raise LammpsError(f"Fix {name} custom variable {var} is not atom-style "
                                  "variable")
            values = np.trunc(variables.compute_atom(var, 1)).astype(np.int64)
        else:
            raise LammpsError(f"Unsupported fix {name} custom property")
        ingroup = (atoms.mask & self.groupbit) != 0
        ids = np.zeros(atoms.n, np.int64)
        if ingroup.any():
            ids[ingroup] = values[ingroup] - values[ingroup].min() + 1
        if source.startswith("v_") and not ingroup.all():
            # LAMMPS 22 Jul 2025 zeroes the first atom's ID, not the outsider's, for an atom
            # outside the group (bodyID[0] = 0)
            ids[0] = 0
        return ids

    def _options(self, words: list[str]) -> None:
        name = self.style_name
        i = 0
        while i < len(words):
            key = words[i]
            if key == "langevin":
                if i + 5 > len(words):
                    raise LammpsError(f"Illegal fix {name} command")
                if name not in ("rigid/small", "rigid/nve/small", "rigid/nph/small"):
                    raise LammpsError(f"Illegal fix {name} command")
                self.langflag = True
                self.t_start = numeric(words[i + 1])
                self.t_stop = numeric(words[i + 2])
                self.t_period = numeric(words[i + 3])
                self.seed = inumeric(words[i + 4])
                if self.t_period <= 0.0:
                    raise LammpsError(f"Fix {name} langevin period must be > 0.0")
                if self.seed <= 0:
                    raise LammpsError(f"Illegal fix {name} command")
                i += 5
            elif key == "infile":
                if i + 2 > len(words):
                    raise LammpsError(f"Illegal fix {name} infile command")
                self.infile = words[i + 1]
                self.reinitflag = False
                i += 2
            elif key == "reinit":
                if i + 2 > len(words):
                    raise LammpsError(f"Illegal fix {name} reinit command")
                self.reinitflag = logical(words[i + 1])
                i += 2
            elif key == "mol":
                if i + 2 > len(words):
                    raise LammpsError(f"Illegal fix {name} mol command")
                templates = getattr(self.system, "molecules", {})
                template = templates.get(words[i + 1])
                if template is None:
                    raise LammpsError(f"Molecule template ID {words[i + 1]} for fix {name} "
                                      "does not exist")
                # a template file may hold several molecules (Molecule::nset)
                self.onemols = list(template) if isinstance(template, (list, tuple)) \
                    else [template]
                i += 2
            elif key in _NH_KEYWORDS:
                count, pattern = _NH_KEYWORDS[key]
                if i + 1 + count > len(words):
                    # LAMMPS's own spelling for a short aniso
                    spelled = "ansio" if key == "aniso" else key
                    raise LammpsError(f"Illegal fix {name} {spelled} command")
                if not re.match(pattern, name):
                    suffix = " command" if key != "temp" else ""
                    raise LammpsError(f"Illegal fix {name} {key}{suffix}")
                # a thermostatted/barostatted variant's settings, for its own use
                self.nh_settings[key] = words[i + 1:i + 1 + count]
                i += 1 + count
            elif key == "couple":
                if i + 2 > len(words):
                    raise LammpsError(f"Illegal fix {name} couple command")
                if words[i + 1] not in ("xyz", "xy", "yz", "xz", "none"):
                    raise LammpsError(f"Illegal fix {name} couple command")
                i += 2   # taken, and without effect, by rigid/small
            elif key == "dilate":
                if i + 2 > len(words):
                    raise LammpsError(f"Illegal fix {name} dilate command")
                if words[i + 1] != "all" and self.system.groups.find(words[i + 1]) < 0:
                    raise LammpsError(f"Fix {name} dilate group ID {words[i + 1]} does not "
                                      "exist")
                i += 2
            elif key == "gravity":
                if i + 2 > len(words):
                    raise LammpsError(f"Illegal fix {name} gravity command")
                self.id_gravity = words[i + 1]
                i += 2
            else:
                raise LammpsError(f"Unknown fix {name} keyword {key}")

    def modify_param(self, words: list[str]) -> int:
        """fix_modify bodyforces: the post_force hook only where it has work."""
        used = super().modify_param(words)
        if used:
            hooks = [INITIAL_INTEGRATE, PRE_NEIGHBOR]
            if self.earlyflag or self.langflag:
                hooks.append(POST_FORCE)
            self.hooks = (*hooks, FINAL_INTEGRATE)
        return used

    # -- bodies from molecule IDs -------------------------------------------------------------
    def create_bodies(self) -> float:
        """FixRigidSmall::create_bodies: each molecule ID of the group's atoms is a body, owned
        by its atom nearest the centre of its unwrapped bounding box (ties: the smaller ID);
        returns the largest owner-to-atom distance (with the templates' extents)."""
        system = self.system
        atoms = system.atoms
        bodytag = self.bodytag
        bodytag[:] = 0
        ingroup = np.flatnonzero(atoms.mask & self.groupbit)
        rsqfar = 0.0
        if len(ingroup):
            molecule = self.body_ids[ingroup]
            unwrap = atoms.x[ingroup] + atoms.image[ingroup] * system.box.prd
            ids = atoms.id[ingroup]
            keys, body = np.unique(molecule, return_inverse=True)
            nb = len(keys)
            lo = np.full((nb, 3), BIG)
            hi = np.full((nb, 3), -BIG)
            np.minimum.at(lo, body, unwrap)
            np.maximum.at(hi, body, unwrap)
            if np.any(np.all(lo == hi, axis=1)):
                raise LammpsError("One or more rigid bodies are a single particle")
            ctr = 0.5 * (lo + hi)
            d = unwrap - ctr[body]
            rsq = d[:, 0] * d[:, 0] + d[:, 1] * d[:, 1] + d[:, 2] * d[:, 2]
            order = np.lexsort((ids, rsq, body))   # per body: nearest first, then smaller ID
            first = order[np.r_[True, body[order][1:] != body[order][:-1]]]
            close = np.empty(nb, np.int64)
            close[body[first]] = first
            bodytag[ingroup] = ids[close[body]]
            d = unwrap - unwrap[close[body]]
            rsq = d[:, 0] * d[:, 0] + d[:, 1] * d[:, 1] + d[:, 2] * d[:, 2]
            rsqfar = float(rsq.max())
        maxextent = math.sqrt(rsqfar)
        for template in self.onemols or ():
            maxextent = max(maxextent, template.maxextent)
        return maxextent

    # -- run setup ----------------------------------------------------------------------------
    def init(self) -> None:
        system = self.system
        self._check_fixes(overlap_warning=bool(self.infile or self.onemols))
        self._refuse_unmodelled()
        styles = {getattr(c, "style_name", "") for c in system.computes.values()}
        self.evflag = "pressure" in styles or "stress/atom" in styles
        self.peratom_virial = "stress/atom" in styles
        self.vatom = None

    def setup_pre_neighbor(self) -> None:
        """Bodies set up from their atoms at the first run, and at each later one unless
        ``reinit no`` (or an infile)."""
        if self.reinitflag or not self.setupflag:
            self.setup_bodies_static()
        else:
            self.pre_neighbor()
        if (self.reinitflag or not self.setupflag) and not self.infile:
            self.setup_bodies_dynamic()
        self.setupflag = True

    def setup_bodies_static(self) -> None:
        system = self.system
        atoms = system.atoms
        b = self.bodies
        prd = system.box.prd
        bodytag = self.bodytag
        sphere = self.sphere
        extended = bool(np.any((bodytag != 0) & (atoms.radius > 0.0)))
        if self.onemols is not None:
            flags = {bool(getattr(m, "radiusflag", False)) for m in self.onemols}
            if len(flags) > 1:
                raise LammpsError("Inconsistent use of finite-size particles by molecule "
                                  "template molecules")
            extended = extended or flags.pop()
        self.extended = extended
        sphere[:] = extended & (bodytag != 0) & (atoms.radius > 0.0)
        self.xcmimage[:] = atoms.image
        self.reset_atom2body()
        rigid_atoms.mass_and_com(atoms.x, self.xcmimage, prd, atoms.rmass, self.atom2body,
                                 b.mass, b.xcm)
        b.vcm[:] = 0.0
        b.angmom[:] = 0.0
        b.image[:] = 0
        inbody = np.zeros(b.n, bool)
        file_tensor = None
        if self.infile:
            self.setup_bodies_dynamic()
            file_tensor = self.read_infile(inbody)
        self.pre_neighbor()
        itensor = np.zeros((b.n, 6))
        rigid_atoms.space_inertia(atoms.x, self.xcmimage, prd, atoms.rmass, atoms.radius,
                                  sphere, self.atom2body, extended, b.xcm, itensor)
        if file_tensor is not None:
            itensor[inbody] = file_tensor[inbody]
        if rigid_bodies.principal_frames(itensor, b.inertia, b.ex, b.ey, b.ez, b.quat):
            raise LammpsError("Insufficient jacobi rotations for rigid body")
        rigid_atoms.body_displacements(atoms.x, self.xcmimage, prd, self.atom2body, b.xcm,
                                       b.ex, b.ey, b.ez, self.displace)
        rigid_atoms.body_frame_inertia(self.displace, atoms.rmass, atoms.radius, sphere,
                                       self.atom2body, extended, itensor)
        check_principal_moments(itensor, b.inertia, inbody)

    def setup_bodies_dynamic(self) -> None:
        atoms = self.system.atoms
        b = self.bodies
        rigid_atoms.momenta(atoms.x, atoms.v, atoms.omega, self.xcmimage, self.system.box.prd,
                            atoms.rmass, atoms.radius, self.sphere, self.atom2body,
                            self.extended, b.mass, b.xcm, b.vcm, b.angmom)

    def setup(self) -> None:
        system = self.system
        cutghost = max(self.lmp.neighbor.cutneighmax, system.comm_cutoff or 0.0)
        if self.maxextent > cutghost:
            raise LammpsError(f"Rigid body extent {fmt(self.maxextent)} > ghost "
                              "atom cutoff - use comm_modify cutoff")
        b = self.bodies
        self._sum_forces_and_torques()
        self._add_body_forces(b.mass, b.fcm, b.torque, None)
        self.v_init()
        rigid_bodies.omegas(b.angmom, b.ex, b.ey, b.ez, b.inertia, b.omega)
        self.set_v()
        self.virial *= 2.0
        if self.vatom is not None:
            self.vatom *= 2.0

    def v_init(self) -> None:
        """Fix::v_init: the virial zeroed where it is tallied (each step, for the computes
        that may ask), the per-atom one as long as the atoms."""
        self.virial[:] = 0.0
        if self.peratom_virial:
            self.vatom = np.zeros((self.system.atoms.n, 6))

    def _vatom_rows(self) -> np.ndarray:
        if self.vatom is None:
            return np.zeros((0, 6))
        n = self.system.atoms.n
        if len(self.vatom) < n:    # atoms inserted since the step began
            self.vatom = np.concatenate([self.vatom, np.zeros((n - len(self.vatom), 6))])
        return self.vatom

    # -- steps ----------------------------------------------------------------------------------
    def integrate_bodies_initial(self) -> None:
        b = self.bodies
        ones = np.ones((b.n, 3))
        rigid_bodies.verlet_initial(b.mass, b.xcm, b.vcm, b.fcm, b.angmom, b.omega, b.torque,
                                    b.quat, b.ex, b.ey, b.ez, b.inertia, ones, ones, self.dtv,
                                    self.dtf, self.dtq)

    def integrate_bodies_final(self) -> None:
        b = self.bodies
        ones = np.ones((b.n, 3))
        rigid_bodies.verlet_final(b.mass, b.vcm, b.fcm, b.angmom, b.omega, b.torque, b.ex,
                                  b.ey, b.ez, b.inertia, ones, ones, self.dtf)

    def _sum_forces_and_torques(self) -> None:
        """The atoms' forces and torques summed on the bodies; in 2d the out-of-plane parts
        zeroed before the thermostat's and gravity's forces are added."""
        system = self.system
        atoms = system.atoms
        b = self.bodies
        rigid_atoms.forces_and_torques(atoms.x, atoms.f, atoms.torque, self.xcmimage,
                                       system.box.prd, self.sphere, self.atom2body,
                                       self.extended, b.xcm, b.fcm, b.torque)
        if system.dimension == 2:
            self.enforce2d()

    def compute_forces_and_torques(self) -> None:
        b = self.bodies
        self._sum_forces_and_torques()
        self._add_body_forces(b.mass, b.fcm, b.torque,
                              self.langextra if self.langflag else None)

    def _motion_arrays(self):
        b = self.bodies
        return b.xcm, b.vcm, b.omega, b.ex, b.ey, b.ez

    def apply_langevin_thermostat(self) -> None:
        """Random and drag forces on each body's centre of mass and torques about its principal
        axes (in the body frame); in 2d none out of the plane."""
        b = self.bodies
        extra = self._langevin_forces(b.mass, b.vcm, b.omega, b.ex, b.ey, b.ez, b.inertia)
        if self.system.dimension == 2:
            extra[:, 2:5] = 0.0
        self.langextra = extra

    def enforce2d(self) -> None:
        """Called by fix enforce2d (and for 2d forces here): zero the body values a 2d model
        has no room for."""
        b = self.bodies
        zero_out_of_plane(b.xcm, b.vcm, b.fcm, b.torque, b.angmom, b.omega)
        if self.langflag and len(self.langextra):
            self.langextra[:, 2:5] = 0.0

    # -- neighbor steps -------------------------------------------------------------------------
    def pre_neighbor(self) -> None:
        """Each centre of mass back into the periodic box (its body image flags counting the
        crossings), atom2body again, the atoms' images relative to their bodies'."""
        b = self.bodies
        remap_coords(b.xcm, b.image, self.system.box)
        self.reset_atom2body()
        self.image_shift()

    def reset_atom2body(self) -> None:
        atoms = self.system.atoms
        bodytag = self.bodytag
        bodyown = self.bodyown
        self._drop_orphaned_bodies()
        self.atom2body = np.full(atoms.n, -1, np.int64)
        members = np.flatnonzero(bodytag)
        if not len(members):
            return
        ids = atoms.id
        row_of_id = np.full(max(int(ids.max()), int(bodytag.max())) + 1, -1, np.int64)
        row_of_id[ids] = np.arange(atoms.n)
        owner = row_of_id[bodytag[members]]
        missing = owner < 0
        if missing.any():
            i = members[np.flatnonzero(missing)[0]]
            raise LammpsError(f"Rigid body atoms {ids[i]} {bodytag[i]} missing on proc 0 at "
                              f"step {self.system.ntimestep}")
        self.atom2body[members] = bodyown[owner] - 1

    def _refresh_atom2body(self) -> None:
        """atom2body again if atoms were added or deleted since the last neighbor step (a
        command between runs asking for degrees of freedom or masses)."""
        if len(self.atom2body) != self.system.atoms.n:
            self.reset_atom2body()

    def _drop_orphaned_bodies(self) -> None:
        """Bodies whose owning atom was deleted go, as copy_arrays deletes them."""
        b = self.bodies
        owned = self.bodyown
        present = np.zeros(b.n, bool)
        present[owned[owned > 0] - 1] = True
        if present.all():
            return
        remap = b.remove(np.flatnonzero(~present))
        rows = owned > 0
        owned[rows] = remap[owned[rows] - 1] + 1
        # the thermostat's forces are drawn again at this step's post_force
        self.langextra = np.zeros((b.n, 6))

    def image_shift(self) -> None:
        rigid_atoms.image_shift(self.system.atoms.image, self.atom2body, self.bodies.image,
                                self.xcmimage)

    # -- what others ask of the bodies ------------------------------------------------------------
    def body_mass_per_atom(self) -> np.ndarray:
        """Each atom's body mass, 0 for atoms in no body (the pair styles' and walls'
        mass_rigid from extract("body") and extract("masstotal"))."""
        self._refresh_atom2body()
        out = np.zeros(self.system.atoms.n)
        members = self.atom2body >= 0
        out[members] = self.bodies.mass[self.atom2body[members]]
        return out

    def dof(self, groupbit: int) -> int:
        """Degrees of freedom the bodies remove from a temperature group (FixRigidSmall::dof):
        a body wholly in the group keeps 6 (5 if linear; 3 in 2d)."""
        if not self.setupflag:
            self.lmp.out.warning("Cannot count rigid body degrees-of-freedom before bodies "
                                 "are fully initialized")
            return 0
        self._refresh_atom2body()
        atoms = self.system.atoms
        b = self.bodies
        members = np.flatnonzero(self.atom2body >= 0)
        body = self.atom2body[members]
        ingroup = (atoms.mask[members] & groupbit) != 0
        finite = self.extended & self.sphere[members]
        points = np.bincount(body[ingroup & ~finite], minlength=b.n)
        spheres = np.bincount(body[ingroup & finite], minlength=b.n)
        total = np.bincount(body, minlength=b.n)
        counted = points + spheres
        if np.any((counted > 0) & (counted != total)):
            self.lmp.out.warning("Computing temperature of portions of rigid bodies")
        whole = counted == total
        self.nlinear = 0
        if self.system.dimension == 3:
            n = int(np.sum(3 * points[whole] + 6 * spheres[whole] - 6))
            linear = whole & np.any(b.inertia == 0.0, axis=1)
            self.nlinear = int(np.count_nonzero(linear))
            n += self.nlinear
        else:
            n = int(np.sum(2 * points[whole] + 3 * spheres[whole] - 3))
        return n

    def compute_scalar(self) -> float:
        """The bodies' temperature from their translational and rotational energy."""
        b = self.bodies
        ones = np.ones((b.n, 3))
        t = rigid_bodies.body_temperature_sum(b.mass, b.vcm, b.angmom, b.quat, b.inertia, ones,
                                              ones)
        units = self.system.units
        with np.errstate(divide="ignore", invalid="ignore"):
            # no bodies yet (a pour to come): C++'s 0 * inf, a NaN
            tfactor = np.float64(units.mvv2e) / np.float64((6.0 * self.nbody - self.nlinear)
                                                           * units.boltz)
            return float(np.float64(t) * tfactor)

    # -- bodies inserted by fix pour / deposit ----------------------------------------------------
    def set_molecule(self, nlocalprev: int, tagprev: int, imol: int, xgeom, vcm,
                     quat) -> None:
        """FixRigidSmall::set_molecule: the atoms fix pour (or deposit) just added, rows
        nlocalprev..n-1 with IDs tagprev+1.., make one new body of template ``imol`` (of the
        ``mol`` keyword's template), its geometric centre at ``xgeom`` rotated by ``quat``
        from the template, moving at ``vcm``. The template supplies (as LAMMPS's Molecule):
        comatom (1-based index of the atom nearest the COM, the owner), dxbody (per-atom
        body-frame offsets), masstotal, com, center, inertia, quat, radiusflag."""
        self.nbody += 1
        atoms = self.system.atoms
        if nlocalprev == atoms.n:
            return
        template = self.onemols[imol]
        rows = np.arange(nlocalprev, atoms.n)
        index = atoms.id[rows] - tagprev - 1
        self.bodytag[rows] = tagprev + template.comatom
        self.displace[rows] = np.asarray(template.dxbody, dtype=np.float64)[index]
        if self.extended:
            self.sphere[rows] = bool(template.radiusflag)
        owner = rows[atoms.id[rows] - tagprev == template.comatom]
        b = self.bodies
        quat = np.asarray(quat, dtype=np.float64)
        rot = np.empty((3, 3))
        rigid_math.quat_to_mat(quat, rot)
        ctr2com = np.asarray(template.com, float) - np.asarray(template.center, float)
        rotated = np.array([rot[k, 0] * ctr2com[0] + rot[k, 1] * ctr2com[1]
                            + rot[k, 2] * ctr2com[2] for k in range(3)])
        for row in owner:
            ib = b.append(1)
            self.bodyown[row] = ib + 1
            b.mass[ib] = template.masstotal
            b.xcm[ib] = rotated + np.asarray(xgeom, float)
            b.vcm[ib] = vcm
            b.inertia[ib] = template.inertia
            rigid_math.quatquat(quat, np.asarray(template.quat, float), b.quat[ib])
            rigid_math.q_to_exyz(b.quat[ib], b.ex[ib], b.ey[ib], b.ez[ib])
            b.angmom[ib] = 0.0
            b.omega[ib] = 0.0
            b.conjqm[ib] = 0.0
            b.image[ib] = 0

    # -- restart -------------------------------------------------------------------------------
    @property
    def restart_file(self) -> bool:
        """LAMMPS writes a body file beside each restart file when the bodies came from an
        infile or a template (Fix::restart_file)."""
        return bool(self.infile or self.onemols)

    def write_restart_file(self, path: str) -> None:
        """FixRigidSmall::write_restart_file: ``path.rigid`` in the infile format, the space-
        frame inertia tensor rebuilt from the principal moments and axes."""
        if not self.setupflag:
            return
        b = self.bodies
        atoms = self.system.atoms
        molecule = atoms.molecule
        mol_of_body = np.zeros(b.n, np.int64)
        owners = np.flatnonzero(self.bodyown)
        mol_of_body[self.bodyown[owners] - 1] = molecule[owners]
        write_body_file(path, self.system.ntimestep, self.nbody, mol_of_body, b.mass, b.xcm,
                        b.ex, b.ey, b.ez, b.inertia, b.vcm, b.angmom, b.image)

    # -- infile ---------------------------------------------------------------------------------
    def read_infile(self, inbody: np.ndarray) -> np.ndarray:
        """FixRigidSmall::readfile: lines ``mol-ID mass xcm ycm zcm ixx iyy izz ixy ixz iyz
        vxcm vycm vzcm lx ly lz ixcm iycm izcm`` overwrite the bodies they name; returns the
        file's inertia tensors (Voigt order) by body row."""
        name = self.style_name
        b = self.bodies
        atoms = self.system.atoms
        molecule = atoms.extra["molecule"][: atoms.n]
        row_of_mol = {int(molecule[i]): int(self.bodyown[i]) - 1
                      for i in np.flatnonzero(self.bodyown)}
        maxmol = int(molecule[(atoms.mask & self.groupbit) != 0].max(initial=-1))
        tensor = np.zeros((b.n, 6))
        try:
            with open(self.infile) as handle:
                lines = [line.split("#", 1)[0].strip() for line in handle]
        except OSError as err:
            raise LammpsError(f"Cannot open fix {name} file {self.infile}: "
                              f"{err.strerror}") from None
        lines = [line for line in lines if line]
        if not lines:
            raise LammpsError(f"Unexpected end of fix {name} file")
        nlines = inumeric(lines[0].split()[0])
        self.lmp.out.message(f"Reading rigid body data for {nlines} bodies from file "
                             f"{self.infile}")
        body_lines = lines[1:]
        if len(body_lines) < nlines:
            raise LammpsError(f"Unexpected end of fix {name} file")
        for line in body_lines[:nlines]:
            values = line.split()
            if len(values) != 20:
                raise LammpsError(f"Incorrect rigid body format in fix {name} file")
            mol = inumeric(values[0])
            if mol <= 0 or mol > maxmol:
                raise LammpsError(f"Invalid rigid body molecule ID {mol} in fix {name} file")
            row = row_of_mol.get(mol)
            if row is None:
                continue
            inbody[row] = True
            num = [numeric(v) for v in values[1:17]]
            b.mass[row] = num[0]
            b.xcm[row] = num[1:4]
            tensor[row] = (num[4], num[5], num[6], num[9], num[8], num[7])
            b.vcm[row] = num[10:13]
            b.angmom[row] = num[13:16]
            b.image[row] = [inumeric(v) for v in values[17:20]]
        return tensor
