"""What the gran/* pair styles share (LAMMPS's PairGranHookeHistory base class): the pair_style
arguments, pair_coeff, the run-init checks and size-aware cutoffs, the shear history keyed by
atom IDs, and the step's force computation around the numba kernels of pylmp.engine.contact.
"""

from __future__ import annotations

import numpy as np

from ...engine import contact, jit, law
from ...engine import neighbor_kernels as neigh_engine
from ...errors import LammpsError
from ...numeric import inumeric, numeric
from .. import rigid_masses
from ..base import Pair


def classic_coefficients(words: list[str]) -> tuple[float, float, float, float, float, int]:
    """Kn Kt gamma_n gamma_t xmu dampflag as the gran pair styles and wall/gran read them:
    NULL Kt = 2/7 Kn, NULL gamma_t = gamma_n/2, dampflag 0 drops tangential damping."""
    kn = numeric(words[0])
    kt = kn * 2.0 / 7.0 if words[1] == "NULL" else numeric(words[1])
    gamman = numeric(words[2])
    gammat = 0.5 * gamman if words[3] == "NULL" else numeric(words[3])
    xmu = numeric(words[4])
    dampflag = inumeric(words[5])
    if dampflag == 0:
        gammat = 0.0
    return kn, kt, gamman, gammat, xmu, dampflag

class GranularPair(Pair):
    """pair_style gran/... Kn Kt gamma_n gamma_t xmu dampflag [limit_damping]"""

    history = False          # shear history kept per contact (fix NEIGH_HISTORY)
    hertz = False            # Hertzian contacts: Kn, Kt in pressure units
    virial_fdotr = False     # with newton on the virial is sum f.r (no_virial_fdotr_compute=0)
    single_extra = 10        # values single() offers compute pair/local (p1..p10)
    instances = 0            # PairGranHookeHistory::instance_total: names NEIGH_HISTORY_HH<n>
    history_width = 3        # values kept per contact

    def __init__(self, lmp, args: list[str]):
        super().__init__(lmp, args)
        self.instance = GranularPair.instances
        GranularPair.instances += 1
        # the fixes ahead of this style's history fix (LAMMPS places a dummy fix when the
        # pair style is defined and the history fix takes its place)
        self.fixes_before = list(self.system.fixes)
        self.name_given = self.style_name   # as typed, e.g. with a /omp suffix
        self.cutsq = np.zeros((1, 1))
        self.freeze_bit = 0
        self.fix_rigid = None
        self.dt = self.system.dt
        self.settings(args)
        self._virial = np.zeros(6)   # xx yy zz xy xz yz of the last compute (``virial``)
        # the arguments of the virial sum of the last compute, until something reads it
        self._virial_due = None
        # per-atom virial of the last compute on a step that tallied it (Pair::vatom; rows
        # as the list's, ghosts included), else None
        self.vatom: np.ndarray | None = None
        # shear history: values per entry of the list it was computed on
        self.history_list = None
        self.shear = np.zeros((0, self.history_width))
        self.touch = np.zeros(0, np.bool_)
        self.contact_work = contact.ContactWork()
        self._model = None
        self._model_key = None
        # partners read from a restart file (pylmp.restart), waiting for the first list
        self.restart_partners = None

    # -- pair_style ---------------------------------------------------------------------------
    def settings(self, args: list[str]) -> None:
        """PairGranHookeHistory::settings (NULL Kt = 2/7 Kn, NULL gamma_t = gamma_n/2,
        dampflag 0 drops tangential damping). PairGranHertzHistory::settings validates before
        reading limit_damping and converts Kn, Kt from pressure units (divides by nktv2p)."""
        if len(args) not in (6, 7):
            raise LammpsError("Illegal pair_style command")
        kn, kt, gamman, gammat, xmu, dampflag = classic_coefficients(args)
        self.kn, self.kt, self.gamman, self.gammat = kn, kt, gamman, gammat
        self.xmu, self.dampflag = xmu, dampflag
        if self.hertz:
            self._validate()
            self.limit_damping = self._limit_damping(args)
            nktv2p = self.system.units.nktv2p
            self.kn /= nktv2p
            self.kt /= nktv2p
        else:
            self.limit_damping = self._limit_damping(args)
            self._validate()

    @staticmethod
    def _limit_damping(args: list[str]) -> bool:
        if len(args) == 7:
            if args[6] != "limit_damping":
                raise LammpsError("Illegal pair_style command")
            return True
        return False

    def _validate(self) -> None:
        if (self.kn < 0.0 or self.kt < 0.0 or self.gamman < 0.0 or self.gammat < 0.0
                or self.xmu < 0.0 or self.xmu > 10000.0 or self.dampflag < 0
                or self.dampflag > 1):
            raise LammpsError("Illegal pair_style command")

    # -- restart files (PairGranHookeHistory::write_restart / read_restart) ------------------
    def write_restart(self, writer) -> None:
        """Settings (limit_damping is not stored), then setflag for each I <= J."""
        for value in (self.kn, self.kt, self.gamman, self.gammat, self.xmu):
            writer.double(value)
        writer.int(self.dampflag)
        ntypes = self.system.atoms.ntypes
        for i in range(1, ntypes + 1):
            for j in range(i, ntypes + 1):
                writer.int(int(self.setflag is not None and self.setflag[i, j]))

    @classmethod
    def read_restart(cls, lmp, reader) -> GranularPair:
        pair = cls(lmp, ["0", "0", "0", "0", "0", "0"])
        pair.kn, pair.kt, pair.gamman, pair.gammat, pair.xmu = (reader.double()
                                                                 for _ in range(5))
        pair.dampflag = reader.int()
        pair.limit_damping = False
        ntypes = pair.system.atoms.ntypes
        pair.setflag = np.zeros((ntypes + 1, ntypes + 1), np.bool_)
        for i in range(1, ntypes + 1):
            for j in range(i, ntypes + 1):
                pair.setflag[i, j] = reader.int() != 0
        return pair

    # -- pair_coeff ---------------------------------------------------------------------------
    def coeff(self, args: list[str]) -> None:
        """No coefficients: pair_coeff I J only marks the type pairs as set."""
        if len(args) > 2:
            raise LammpsError("Incorrect args for pair coefficients")
        (ilo, ihi), (jlo, jhi) = self.coeff_types(args)
        count = 0
        for i in range(ilo, ihi + 1):
            for j in range(max(jlo, i), jhi + 1):
                self.setflag[i, j] = True
                count += 1
        if count == 0:
            raise LammpsError("Incorrect args for pair coefficients")

    # -- run init -----------------------------------------------------------------------------
    def init(self) -> None:
        """Pair::init + init_style + init_one: coefficients set, atoms carry what contacts
        need, frozen group, and per type pair the cutoff = sum of the largest radii of
        moving/frozen grains (including grains fix pour or deposit will insert)."""
        ntypes = self.system.atoms.ntypes
        if self.history:
            from ...restart import fixstate  # the history fix's restart data, if any
            fixstate.pair_init(self.lmp, self)
        if self.setflag is None or self.setflag.shape[0] != ntypes + 1:
            raise LammpsError("All pair coeffs are not set. Status:\n"
                              "Pair style not yet initialized\n")
        if not all(self.setflag[i, i] for i in range(1, ntypes + 1)):
            status = "".join(
                f"{i:6d} {j:6d}: is {'' if self.setflag[i, j] else 'not '}set\n"
                for i in range(1, ntypes + 1) for j in range(i, ntypes + 1))
            raise LammpsError("All pair coeffs are not set. Status:\n" + status)
        self.init_style()
        # Pair::init's report; granular styles have no coefficients to mix
        self.lmp.out.message(f"Generated 0 of {ntypes * (ntypes - 1) // 2} mixed pair_coeff "
                             "terms from geometric mixing rule")
        self.check_history_order()

    def check_history_order(self) -> None:
        """FixNeighHistory::init: no fix that migrates atoms in pre_exchange (fix balance,
        fix deform) may come ahead of the history fix, whose pre_exchange packs the history
        the migration carries (checked here, after the pair's own init)."""
        if not self.history:
            return
        before = {id(f) for f in self.fixes_before}
        for fix in self.system.fixes:
            if id(fix) in before and fix.pre_exchange_migrate:
                raise LammpsError("Pair styles using neighbor history must be defined before "
                                  f"fix {fix.id} {fix.style_name} which migrates atoms in "
                                  "pre_exchange")

    def reset_dt(self) -> None:
        self.dt = self.system.dt

    def init_style(self) -> None:
        """init_style + init_one (also a hybrid sub-style's part of its init)."""
        system = self.system
        ntypes = system.atoms.ntypes
        if system.atom_style != "sphere":
            raise LammpsError("Pair gran/h* requires atom attributes radius, rmass, omega")
        if not system.comm_vel:
            raise LammpsError("Pair gran/h* requires ghost atoms store velocity")
        self.dt = system.dt
        freeze = next((f for f in system.fixes if f.style_name.startswith("freeze")), None)
        self.freeze_bit = freeze.groupbit if freeze is not None else 0
        self.fix_rigid = rigid_masses.find_rigid_fix(system)

        # every fix pour, then every fix deposit: a later one's non-zero radius wins
        inserters = ([f for f in system.fixes if f.style_name.startswith("pour")]
                     + [f for f in system.fixes if f.style_name.startswith("deposit")])
        dynamic = np.zeros(ntypes + 1)
        frozen = np.zeros(ntypes + 1)
        for itype in range(1, ntypes + 1):
            for inserter in inserters:
                maxrad = inserter.max_insert_radius(itype)
                if maxrad > 0.0:
                    dynamic[itype] = maxrad
        atoms = system.atoms
        is_frozen = (atoms.mask & self.freeze_bit) != 0
        np.maximum.at(frozen, atoms.type[is_frozen], atoms.radius[is_frozen])
        np.maximum.at(dynamic, atoms.type[~is_frozen], atoms.radius[~is_frozen])

        self.cutsq = np.zeros((ntypes + 1, ntypes + 1))
        for i in range(1, ntypes + 1):
            for j in range(i, ntypes + 1):
                cut = dynamic[i] + dynamic[j]
                cut = max(cut, frozen[i] + dynamic[j])
                cut = max(cut, dynamic[i] + frozen[j])
                self.cutsq[i, j] = self.cutsq[j, i] = cut * cut

    def cutoff(self) -> float:
        return float(np.sqrt(self.cutsq.max()))

    # -- forces -------------------------------------------------------------------------------
    def compute(self, nlist, setup: bool = False) -> None:
        """Forces and torques of all contacts in the list, added to the atoms' (ghost
        contributions reach their owners with newton on, as reverse_comm). With newton off
        no ghost row receives a force: the kernel adds into the atoms' own arrays."""
        atoms = self.system.atoms
        nlist.forward(atoms)
        if nlist.newton:
            fall, tall = self.contact_work.ghosted_forces(atoms.f, atoms.torque, nlist.nghost)
        else:
            fall, tall = atoms.f, atoms.torque
        if self.history:
            self.sync_history(nlist)
        self._virial_due = None
        self._virial[:] = 0.0
        # Integrate::init: the virial is f.r with newton on, else summed pair by pair
        fdotr = self.virial_fdotr and nlist.newton
        system = self.system
        self.vatom = (np.zeros((nlist.nlocal + nlist.nghost, 6))
                      if system.vflag_atom == system.ntimestep else None)
        self.kernel(nlist, fall, tall, not setup, not fdotr)
        if fdotr:
            contact.virial_fdotr(nlist.xall, fall, self._virial)
        if nlist.newton:
            nlist.reverse(fall, tall)
            n = nlist.nlocal
            atoms.f[:] = fall[:n]
            atoms.torque[:] = tall[:n]

    def kernel(self, nlist, fall, tall, shearupdate: bool, tally: bool) -> None:
        """The style's force kernel; ``tally``: sum the pair virial into self.virial, and
        the per-atom virial into self.vatom if there is one. Without a per-atom virial the
        sum waits until ``virial`` is read (LAMMPS tallies it on the steps a compute needs
        it; it is the same sum over the same contacts)."""
        threaded = jit.threaded_for(nlist.nlocal)
        work = self.contact_work.arrays(nlist, threaded)
        now = tally and self.vatom is not None
        n = contact.pair_forces(self.contact_model, nlist.xall, nlist.vall, nlist.omegaall,
                                nlist.radius, self.contact_masses(nlist), nlist.mask,
                                nlist.nlocal, nlist.first, nlist.jlist, self.shear, self.touch,
                                fall, tall,
                                self.dt, self.freeze_bit, nlist.newton, shearupdate,
                                self._virial, now, self.vatom, *work, threaded, threaded)
        if tally and not now:
            irow, _, _, results, index = work[:5]
            self._virial_due = (results, irow, nlist.jlist, index, n, nlist.nlocal,
                                nlist.newton)

    @property
    def virial(self) -> np.ndarray:
        """Pair::virial of the last compute (xx yy zz xy xz yz), summed on first reading."""
        due = self._virial_due
        if due is not None:
            self._virial_due = None
            contact.tally_pass(*due, self._virial, True, None)
        return self._virial

    def contact_masses(self, nlist):
        """The list's masses for the effective mass: a rigid body's atoms count with their
        body's mass (mass_rigid)."""
        if self.fix_rigid is None:
            return nlist.rmass
        return rigid_masses.list_masses(self.fix_rigid, nlist, neigh_engine.owners)

    def carries(self, nlist) -> np.ndarray:
        """Per list entry: whether a rebuild carries the pair's history over (the pairs
        touching at the build, the list's history mask)."""
        return nlist.touching

    def sync_history(self, nlist) -> None:
        """Move the shear history onto a newly built list (FixNeighHistory pre_exchange +
        post_neighbor): kept for pairs touching before and at the build, keyed by atom IDs."""
        if self.history_list is nlist:
            return
        shear = np.zeros((nlist.npairs, self.history_width))
        touch = np.zeros(nlist.npairs, np.bool_)
        old = self.history_list
        pending = self.restart_partners
        # partners a restart file or the write_restart command left take precedence over
        # the old list (the run's setup does not call pre_exchange)
        if pending is not None and nlist.nlocal:
            partners = pending.for_tags(nlist.tag[: nlist.nlocal])
            neigh_engine.history_import(nlist.first, nlist.jlist, self.carries(nlist), nlist.tag,
                                        nlist.nlocal, partners.pfirst, partners.ptag,
                                        partners.pvalue, shear, touch)
            self.restart_partners = None
        elif old is not None and len(old.tag) and nlist.nlocal:
            row_of_tag = np.full(max(int(old.tag.max()), int(nlist.tag.max())) + 1, -1,
                                 np.int64)
            row_of_tag[nlist.tag[: nlist.nlocal]] = np.arange(nlist.nlocal)
            partners = neigh_engine.history_partners(old.first, old.jlist, self.touch,
                                                     self.shear, old.tag, old.nlocal,
                                                     old.newton, row_of_tag, nlist.nlocal)
            neigh_engine.history_import(nlist.first, nlist.jlist, self.carries(nlist), nlist.tag,
                                        nlist.nlocal, *partners, shear, touch)
        self.history_list = nlist
        self.shear = shear
        self.touch = touch

    @property
    def model(self) -> law.ContactModel:
        """The style's classic model as the contact law takes it."""
        return law.ContactModel.classic(self.hertz, self.history, self.kn, self.kt,
                                        self.gamman, self.gammat, self.xmu, self.limit_damping)

    @property
    def contact_model(self) -> law.ContactModel:
        """``model``, made once for the coefficients it was made from (the step's kernel
        call need not build it)."""
        key = (self.kn, self.kt, self.gamman, self.gammat, self.xmu, self.limit_damping)
        if self._model_key != key:
            self._model = self.model
            self._model_key = key
        return self._model

    # -- compute pair/local ---------------------------------------------------------------------
    def single(self, nlist, pi, pj, rsq):
        """single() for each pair (pi[m], pj[m]) of nlist's rows: (fforce, svector)."""
        shears = self.pair_shears(nlist, pi, pj) if self.history else np.zeros((0, 3))
        fforce = np.zeros(len(pi))
        svector = np.zeros((len(pi), self.single_extra))
        contact.pair_single(self.model, nlist.xall, nlist.vall, nlist.omegaall, nlist.radius,
                            self.contact_masses(nlist), nlist.mask, pi, pj, rsq, shears,
                            fforce, svector, self.freeze_bit)
        return fforce, svector

    def pair_shears(self, nlist, pi, pj) -> np.ndarray:
        """The current shear of each pair, found in the pair's own list (zero if absent)."""
        shears = np.zeros((len(pi), 3))
        if self.history_list is nlist and len(pi):
            entry = neigh_engine.find_entries(nlist.first, nlist.jlist, pi, pj)
            found = entry >= 0
            shears[found] = self.shear[entry[found]]
        return shears
