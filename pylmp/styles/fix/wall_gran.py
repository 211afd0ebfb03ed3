"""fix wall/gran: a frictional wall for granular particles (src/GRANULAR/fix_wall_gran.cpp).

    fix ID group wall/gran fstyle Kn Kt gamma_n gamma_t xmu dampflag [limit_damping] &
        wallstyle args [wiggle dim amplitude period | shear dim vshear] [contacts]

fstyle hooke, hooke/history or hertz/history (LAMMPS's classic models, GranularModel::
define_classic_model); wallstyle xplane/yplane/zplane lo hi (NULL = no wall on that side) or
zcylinder radius (axis along z through x = y = 0); ``contacts`` adds a per-atom array of 8
columns (1 if touching, the contact's force, the contact point, the radius), cleared every
step. The history styles keep a per-atom shear displacement that grows and permutes with the
atoms, is zeroed when the atom leaves the wall, and is not advanced during run setup. The
wall's effective mass in a contact is the atom's.
"""

from __future__ import annotations

import math

import numpy as np

from ...arguments import Words, missing, options
from ...engine import granular_law, jit, law, walls
from ...errors import LammpsError
from ...hooks import POST_FORCE
from ...numeric import numeric
from ...registry import style
from .. import rigid_masses
from ..base import Fix
from ..pair import granular
from ..pair.gran_common import classic_coefficients

MY_PI = 3.14159265358979323846
CONTACT_COLS = 8      # the contacts keyword's per-atom array
BIG = 1.0e20
REGION = 4            # wallstyle of fix wall/gran/region (FixWallGran's REGION)
_WALLS = {"xplane": walls.XPLANE, "yplane": walls.YPLANE, "zplane": walls.ZPLANE,
          "zcylinder": walls.ZCYLINDER}
_AXES = {"x": 0, "y": 1, "z": 2}
# fstyle -> (normal model, tangential model)
_MODELS = {
    "hooke": (walls.NORMAL_HOOKE, walls.TANGENTIAL_NOHISTORY),
    "hooke/history": (walls.NORMAL_HOOKE, walls.TANGENTIAL_CLASSIC),
    "hertz/history": (walls.NORMAL_HERTZ, walls.TANGENTIAL_CLASSIC),
}


def _illegal() -> LammpsError:
    return LammpsError("Illegal fix wall/gran command")


def not_modelled(what: str, style_name: str = "wall/gran") -> LammpsError:
    return LammpsError(f"Fix {style_name} {what} exists in LAMMPS but is not modelled by pylmp")


@style("fix", "wall/gran")
class FixWallGran(Fix):
    hooks = (POST_FORCE,)

    def settings(self, args):
        if not args:
            raise missing("fix wall/gran")
        if self.system.atom_style != "sphere":
            raise LammpsError("Fix wall/gran requires atom attribute omega")
        self.granular = None
        if args[0] == "granular":
            self.granular, i = granular.read_wall_model(args)
            self.tangential_model = None
        else:
            i = self._classic_model(args)
            self.limit_damping = i < len(args) and args[i] == "limit_damping"
            if self.limit_damping:
                i += 1
        i = self._wall(args, i)
        self._options(args, i)
        self._check_geometry()
        self.omega_wiggle = 2.0 * MY_PI / self.period if self.wiggle else 0.0
        self.time_origin = self.system.ntimestep
        self.use_history = self.tangential_model == walls.TANGENTIAL_CLASSIC
        self.history_width = 3
        self.touch_index = -1
        if self.granular is not None:
            self.history_index, self.history_width, self.touch_index = \
                self.granular.wall_layout()
            self.use_history = self.history_width > 0
        self._allocate_history()
        if self.contacts:
            # per atom: touching, the contact's force, the contact point, the radius
            self.peratom_flag = True
            self.size_peratom_cols = CONTACT_COLS
            self.peratom_freq = 1
            self.peratom_name = self.system.atoms.extra_name(
                f"{self.style_name} {self.id} contacts")
            self.system.atoms.add_extra(self.peratom_name, np.float64, CONTACT_COLS)
        self.stores_per_atom = self.use_history or self.contacts

    def _allocate_history(self) -> None:
        """One shear history per atom (FixWallGran's history_one)."""
        if self.use_history:
            self.history_name = self.system.atoms.extra_name(f"{self.style_name} {self.id} history")
            self.system.atoms.add_extra(self.history_name, np.float64, self.history_width)
        else:
            self.no_history = np.zeros((0, 3))

    # restart files: the history styles keep each atom's shear (FixWallGran::pack_restart)
    def restart_peratom_values(self):
        if not self.use_history:
            return None
        return self.system.atoms.extra[self.history_name][: self.system.atoms.n]

    def restart_peratom_restore(self, values) -> None:
        if self.use_history and values.shape[1] == self.history_width:
            self.system.atoms.extra[self.history_name][: self.system.atoms.n] = values

    def _classic_model(self, args) -> int:
        """GranularModel::define_classic_model: the 7 words from fstyle to dampflag."""
        if len(args) <= 6:
            raise LammpsError("Insufficient arguments provided for classic gran model command")
        kn, kt, gamman, gammat, xmu, dampflag = classic_coefficients(args[1:7])
        if (kn < 0.0 or kt < 0.0 or gamman < 0.0 or gammat < 0.0 or xmu < 0.0
                or xmu > 10000.0 or dampflag < 0 or dampflag > 1):
            raise LammpsError("Illegal classic gran model command")
        models = _MODELS.get(args[0])
        if models is None:
            raise LammpsError("Invalid classic gran model")
        self.normal_model, self.tangential_model = models
        if self.normal_model == walls.NORMAL_HERTZ:
            # Kn, Kt are pressures for hertz: convert to force/distance^2
            nktv2p = self.system.units.nktv2p
            kn /= nktv2p
            kt /= nktv2p
        self.kn, self.damp, self.kt, self.mu = kn, gamman, kt, xmu
        # the tangential damping is a fraction of the normal one
        with np.errstate(divide="ignore", invalid="ignore"):
            self.xt = float(np.float64(gammat) / np.float64(gamman))
        return 7

    def _wall(self, args, i) -> int:
        if i >= len(args):
            raise _illegal()
        self.lo = self.hi = 0.0
        self.cylradius = 0.0
        word = args[i]
        if word in ("xplane", "yplane", "zplane"):
            if len(args) < i + 3:
                raise _illegal()
            self.wallstyle = _WALLS[word]
            self.lo = -BIG if args[i + 1] == "NULL" else numeric(args[i + 1])
            self.hi = BIG if args[i + 2] == "NULL" else numeric(args[i + 2])
            return i + 3
        if word == "zcylinder":
            if len(args) < i + 2:
                raise _illegal()
            self.wallstyle = walls.ZCYLINDER
            self.cylradius = numeric(args[i + 1])
            return i + 2
        if word == "region":
            if len(args) < i + 2:
                raise _illegal()
            if self.style_name != "wall/gran/region":
                raise LammpsError("Region option only compatible with fix wall/gran/region")
            self.wallstyle = REGION
            self.idregion = args[i + 1]
            return i + 2
        self.wallstyle = None
        return i

    def _options(self, args, i) -> None:
        self.wiggle = self.wshear = False
        self.axis = 0
        self.amplitude = self.period = self.vshear = 0.0
        wall_temperature = False

        def values(words: Words, n: int) -> list[str]:
            if len(words) < n:
                raise _illegal()
            return words.take(n)

        def read_wiggle(words: Words) -> None:
            axis, amplitude, period = values(words, 3)
            self.axis = self._axis(axis)
            self.amplitude = numeric(amplitude)
            self.period = numeric(period)
            self.wiggle = True

        def read_shear(words: Words) -> None:
            axis, vshear = values(words, 2)
            self.axis = self._axis(axis)
            self.vshear = numeric(vshear)
            self.wshear = True

        self.contacts = False

        def read_contacts(words: Words) -> None:
            self.contacts = True

        def read_temperature(words: Words) -> None:
            nonlocal wall_temperature
            (value,) = values(words, 1)
            if not value.startswith("v_"):
                numeric(value)
            wall_temperature = True

        options(Words(args, "fix wall/gran", pos=i),
                {"wiggle": read_wiggle, "shear": read_shear, "contacts": read_contacts,
                 "temperature": read_temperature}, lambda word: _illegal())
        # the classic models have no heat model, so a wall temperature is always an error
        if wall_temperature:
            raise LammpsError("Must define wall temperature with heat model")

    @staticmethod
    def _axis(word: str) -> int:
        if word not in _AXES:
            raise _illegal()
        return _AXES[word]

    def _check_geometry(self) -> None:
        if self.wallstyle is None:
            raise LammpsError("No wall style defined")
        periodic = self.system.box.periodic
        if ((self.wallstyle in (walls.XPLANE, walls.YPLANE, walls.ZPLANE)
             and periodic[self.wallstyle])
                or (self.wallstyle == walls.ZCYLINDER and (periodic[0] or periodic[1]))):
            raise LammpsError("Cannot use wall in periodic dimension")
        if self.wiggle and self.wshear:
            raise LammpsError("Cannot wiggle and shear fix wall/gran")
        if self.wiggle and self.wallstyle == walls.ZCYLINDER and self.axis != 2:
            raise LammpsError("Invalid wiggle direction for fix wall/gran")
        if self.wshear and self.wallstyle == self.axis:
            raise LammpsError("Invalid shear direction for fix wall/gran")
        if (self.wiggle or self.wshear) and self.wallstyle == REGION:
            raise LammpsError("Cannot wiggle or shear with fix wall/gran/region")

    def reset_dt(self) -> None:
        self.dt = self.system.dt

    def init(self) -> None:
        self.dt = self.system.dt
        self.fix_rigid = rigid_masses.find_rigid_fix(self.system)
        if self.granular is not None:
            codes, params = self.granular.tables(self.history_index)
            self.granular_tables = (codes[None, :], params[None, :])
            return
        # the classic model as the contact law takes it: gamma_t as read (the law forms
        # GranularModel's ratio xt = gamma_t / gamma_n itself)
        gammat = classic_coefficients(self.args[1:7])[3]
        self.model = law.ContactModel.classic(
            self.normal_model == walls.NORMAL_HERTZ, self.use_history, self.kn, self.kt,
            self.damp, gammat, self.mu, self.limit_damping)

    def contact_masses(self):
        """Each atom's mass for the wall contact: its rigid body's if it is in one."""
        a = self.system.atoms
        if self.fix_rigid is None:
            return a.rmass
        return rigid_masses.atom_masses(self.fix_rigid, a.rmass)

    def setup(self) -> None:
        self._apply(history_update=False)

    def post_force(self) -> None:
        self._apply(history_update=True)

    def wall_motion(self):
        """(lo, hi, wall velocity) at this step: a wiggling wall moves, a sheared one slides."""
        if not (self.wiggle or self.wshear):
            return self.lo, self.hi, self._still
        wlo, whi = self.lo, self.hi
        vwall = np.zeros(3)
        if self.wiggle:
            arg = self.omega_wiggle * (self.system.ntimestep - self.time_origin) * self.dt
            if self.wallstyle == self.axis:
                wlo = self.lo + self.amplitude - self.amplitude * math.cos(arg)
                whi = self.hi + self.amplitude - self.amplitude * math.cos(arg)
            vwall[self.axis] = self.amplitude * self.omega_wiggle * math.sin(arg)
        else:
            vwall[self.axis] = self.vshear
        return wlo, whi, vwall

    _still = np.zeros(3)   # a wall that neither wiggles nor shears (read only)

    def _apply(self, history_update: bool) -> None:
        if self.sweeps:
            self.sweep(history_update, 0, self._still)
            return
        wlo, whi, vwall = self.wall_motion()
        cylinder_shear = self.wshear and self.wallstyle == walls.ZCYLINDER and self.axis != 2
        a = self.system.atoms
        history = (a.extra[self.history_name][: a.n] if self.use_history
                   else self.no_history)
        atoms, dels, rwalls, vwalls = walls.wall_geometry(
            a.x, a.radius, a.mask, self.groupbit, self.wallstyle, wlo, whi, self.cylradius,
            vwall, cylinder_shear, self.vshear)
        if self.granular is not None:
            peratom = self.compute_peratom() if self.contacts else np.zeros((0, CONTACT_COLS))
            peratom[:] = 0.0
            # an atom's history row is its own
            self.granular_contacts(atoms, dels, rwalls, vwalls, np.empty(0), atoms, history,
                                   history_update, peratom)
            return
        if not self.contacts:
            walls.wall_contacts(self.model, atoms, dels, rwalls, vwalls, atoms, history, a.v,
                                a.omega, a.f, a.torque, a.radius, self.contact_masses(),
                                self.dt, history_update)
            return
        peratom = self.compute_peratom()
        peratom[:] = 0.0
        walls.recorded_wall_contacts(self.model, atoms, dels, np.empty(0), rwalls, vwalls,
                                     atoms, history, a.x, a.v, a.omega, a.f, a.torque,
                                     a.radius, self.contact_masses(), self.dt, history_update,
                                     peratom)

    @property
    def sweeps(self) -> bool:
        """Whether the wall's forces take one pass over the atoms (``sweep``): a plane wall
        pair of a classic model without the contacts keyword."""
        return (self.wallstyle in (walls.XPLANE, walls.YPLANE, walls.ZPLANE)
                and not self.contacts and self.granular is None)

    def sweep(self, history_update: bool, gravity_bit: int, gravity: np.ndarray) -> float:
        """A plane wall's forces in one pass over the atoms (walls.plane_wall_forces, in
        parallel with threads), a fix gravity's (group bit, acceleration) joining it;
        returns gravity's energy."""
        wlo, whi, vwall = self.wall_motion()
        a = self.system.atoms
        history = (a.extra[self.history_name][: a.n] if self.use_history
                   else self.no_history)
        rmass = a.rmass
        mass = rmass if self.fix_rigid is None else self.contact_masses()
        kernel = (walls.plane_wall_forces_serial if jit.threaded_for(a.n) is None
                  else walls.plane_wall_forces)
        return kernel(self.model, a.x, a.v, a.omega, a.f, a.torque, a.radius, mass, a.mask,
                      self.groupbit, self.wallstyle, wlo, whi, vwall, history, self.dt,
                      history_update, rmass, gravity_bit, gravity)

    def granular_contacts(self, atoms, dels, rwalls, vwalls, rs, slots, history,
                          history_update, peratom) -> None:
        """The granular model on the contacts (pylmp.engine.granular_law.wall_forces);
        without history each contact gets a scratch row."""
        a = self.system.atoms
        if not self.use_history:
            history = np.zeros((len(atoms), 1))
            slots = np.arange(len(atoms))
        codes, params = self.granular_tables
        granular_law.wall_forces(codes, params, atoms, dels, rs, rwalls, vwalls, slots,
                                 history, self.touch_index, a.x, a.v, a.omega, a.f, a.torque,
                                 a.radius, self.contact_masses(), self.dt, history_update,
                                 peratom)

    def compute_peratom(self) -> np.ndarray:
        a = self.system.atoms
        return a.extra[self.peratom_name][: a.n]

    def unfix(self) -> None:
        if self.use_history:
            self.system.atoms.extra.pop(self.history_name, None)
        if self.contacts:
            self.system.atoms.extra.pop(self.peratom_name, None)
