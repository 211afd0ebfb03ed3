"""compute ID group displace/atom [refresh v_name]: per atom of the group, dx dy dz and |d|
from its unwrapped position when the compute was defined; 0 for atoms outside the group
(src/compute_displace_atom.cpp).

LAMMPS keeps the original positions in a fix STORE/ATOM (ID ``<compute ID>_COMPUTE_STORE``)
the compute adds to the fix list; pylmp adds the same fix (OriginalPositions), so restart
files carry the positions where LAMMPS's do and a compute defined again with the same ID
after read_restart takes them back.

``refresh`` names an atom-style variable (checked as LAMMPS checks it); LAMMPS acts on it
only when a dump's ``dump_modify refresh c_ID`` resets the original positions of the atoms
where it is nonzero, and pylmp's dumps refuse dump_modify refresh, so here too the keyword
changes nothing.

An atom created later (fix pour, create_atoms, read_data add) takes its position at creation
as its origin (ComputeDisplaceAtom::set_arrays through Modify::create_attribute): pylmp's
fix sees such atoms at the pre_neighbor hook of the step that made them (fix pour inserts
in pre_exchange and forces a rebuild) and, between runs, when the compute is next invoked;
atoms did not move since they were made either way."""

from __future__ import annotations

import numpy as np

from ... import domain
from ...errors import LammpsError
from ...hooks import PRE_NEIGHBOR
from ...output import values
from ...registry import style
from ...restart import fixstate
from ..base import Fix
from .common import LammpsCompute


class OriginalPositions(Fix):
    """fix ID_COMPUTE_STORE group STORE/ATOM 3 0 0 1 of compute displace/atom: each atom's
    original unwrapped position in a per-atom column, kept in restart files; ``known`` marks
    the atoms given one. LAMMPS's fix joins no hook; pylmp's joins pre_neighbor to give atoms
    created during a run their origin on the step they appear."""

    style_name = "STORE/ATOM"
    hooks = (PRE_NEIGHBOR,)

    def __init__(self, lmp, fix_id, group):
        super().__init__(lmp, fix_id, group, ["3", "0", "0", "1"])
        atoms = self.system.atoms
        self.column = fix_id
        self.known_column = fix_id + ":known"
        atoms.add_extra(self.column, np.float64, 3)[:] = 0.0
        atoms.add_extra(self.known_column, np.bool_)[:] = True
        self.restored = False

    def arrays(self):
        atoms = self.system.atoms
        return (atoms.extra[self.column][: atoms.n],
                atoms.extra[self.known_column][: atoms.n])

    def originate_new_atoms(self) -> None:
        """ComputeDisplaceAtom::set_arrays for the atoms created since the last look: the
        origin is the position as made (not unwrapped: a new atom has no image count)."""
        original, known = self.arrays()
        if known.all():
            return
        new = ~known
        original[new] = self.system.atoms.x[new]
        known[new] = True

    def originate_group(self, values: np.ndarray, groupbit: int) -> None:
        """The origins when the compute is defined: ``values`` for the group's atoms, zero
        for the others."""
        original, _ = self.arrays()
        n = len(original)
        inside = (self.system.atoms.mask[:n] & groupbit) != 0
        original[:] = 0.0
        original[inside] = values[:n][inside]

    def setup_pre_neighbor(self) -> None:
        self.originate_new_atoms()

    def pre_neighbor(self) -> None:
        self.originate_new_atoms()

    def restart_peratom_values(self) -> np.ndarray:
        return self.arrays()[0].copy()

    def restart_peratom_restore(self, stored: np.ndarray) -> None:
        self.arrays()[0][:] = stored
        self.restored = True

    def unfix(self) -> None:
        self.system.atoms.extra.pop(self.column, None)
        self.system.atoms.extra.pop(self.known_column, None)

    @classmethod
    def add_for(cls, compute) -> OriginalPositions:
        """Modify::add_fix of the compute's store (restored from a restart file if it holds
        one under this ID)."""
        store = cls(compute.lmp, f"{compute.id}_COMPUTE_STORE", compute.group)
        compute.system.fixes.append(store)
        fixstate.fix_added(compute.lmp, store)
        return store

    def remove(self) -> None:
        """uncompute: the compute deletes its store."""
        if self in self.system.fixes:
            self.unfix()
            self.system.fixes.remove(self)


class StoredOrigins:
    """Mixin of the computes keeping per-atom origins in a fix STORE/ATOM they add
    (``self.store``: displace/atom, msd, vacf): uncompute deletes the fix (as their
    destructors do) and each run's init checks it is still there."""

    # LAMMPS's message for a store gone at init (compute vacf words it differently)
    missing_store = "Could not find compute {style} fix with ID {id}"

    def release(self) -> None:
        self.store.remove()

    def origins(self) -> np.ndarray:
        """The stored origins, the atoms created since the last look given theirs first."""
        self.store.originate_new_atoms()
        return self.store.arrays()[0]

    def init(self) -> None:
        super().init()
        if self.system.find_fix(self.store.id) is not self.store:
            raise LammpsError(self.missing_store.format(style=self.style_name,
                                                        id=self.store.id))


@style("compute", "displace/atom")
class ComputeDisplaceAtom(StoredOrigins, LammpsCompute):
    peratom_flag = True
    size_peratom_cols = 4

    def settings(self, args):
        self.refresh_var: str | None = None
        iarg = 0
        while iarg < len(args):
            if args[iarg] == "refresh":
                if iarg + 2 > len(args):
                    raise LammpsError("Illegal compute displace/atom command")
                self.refresh_var = args[iarg + 1]
                iarg += 2
            else:
                raise LammpsError("Illegal compute displace/atom command")
        if self.refresh_var is not None:
            if not values.variable_exists(self.lmp, self.refresh_var):
                raise LammpsError("Variable name for compute displace/atom does not exist")
            if not values.variable_is_atom_style(self.lmp, self.refresh_var):
                raise LammpsError("Compute displace/atom variable is not atom-style variable")
        # Modify::add_fix, then the positions unless the restart file gave them
        self.store = OriginalPositions.add_for(self)
        if not self.store.restored:
            self.store.originate_group(self._unwrapped(), self.groupbit)

    def _unwrapped(self) -> np.ndarray:
        """Domain::unmap: x + image * prd (x + h * image in a triclinic box)."""
        atoms = self.system.atoms
        if self.system.box.triclinic:
            return domain.unmap_triclinic(atoms.x, atoms.image, self.system.box)
        prd = self.system.box.prd
        return atoms.x + atoms.image.astype(np.float64) * prd

    def _store(self):
        return self.store.arrays()

    def init(self) -> None:
        super().init()
        if self.refresh_var is not None and not values.variable_exists(self.lmp,
                                                                        self.refresh_var):
            raise LammpsError("Variable name for compute displace/atom does not exist")

    def compute_peratom(self) -> np.ndarray:
        system = self.system
        self.invoked_peratom = system.ntimestep
        original, known = self._store()
        if not known.all():
            if system.run_state is not None:
                raise LammpsError(
                    f"Internal error: compute displace/atom {self.id} found atoms created "
                    "during a step that did not rebuild the neighbor lists")
            self.store.originate_new_atoms()   # made between runs: still where they were made
        atoms = system.atoms
        d = self._unwrapped() - original
        out = np.zeros((atoms.n, 4))
        inside = (atoms.mask & self.groupbit) != 0
        out[inside, :3] = d[inside]
        dd = d[inside]
        out[inside, 3] = np.sqrt(dd[:, 0] * dd[:, 0] + dd[:, 1] * dd[:, 1]
                                 + dd[:, 2] * dd[:, 2])
        return out
