"""fix wall/gran/region: a region's surface as a frictional granular wall
(src/GRANULAR/fix_wall_gran_region.cpp, fix_wall_gran.cpp, granular_model.cpp;
doc/src/fix_wall_gran_region.rst).

    fix ID group wall/gran/region fstyle Kn Kt gamma_n gamma_t xmu dampflag [limit_damping] &
        region RID [contacts]

The classic models of fix wall/gran (hooke, hooke/history, hertz/history) against every face of
region RID within an atom's radius (Region::surface: side, open faces, union/intersect, moving
and rotating regions). Only atoms of the group that the region matches are treated. Each
contact uses the region's own distance and curvature (GranularModel's WALLREGION contact), the
wall velocity at the contact point when the region is dynamic (Region::velocity_contact), and,
with a history model, its own shear history: an atom keeps up to tmax slots, each tied to a
region face (iwall), matched to the faces touched now as LAMMPS's update_contacts does.
``contacts`` adds a per-atom array of 8 columns (1 if touching, the force of the atom's last
touching contact, its contact point, the atom's radius), cleared every step.
"""

from __future__ import annotations

import struct

import numpy as np

from ...engine import region_kernels, walls
from ...errors import LammpsError
from ...registry import style
from ...restart.format import as_ubuf, from_ubuf
from ..region.contacts import Contacts
from .wall_gran import CONTACT_COLS, REGION, FixWallGran

PREV_SIZE = 5      # Region::size_restart: the motion values a restart keeps
NO_PERATOM = np.zeros((0, CONTACT_COLS))   # the contacts array of a fix without ``contacts``


def region_tmax(region) -> int:
    """Region::tmax, the most contacts an atom may have with the region at once (the styles'
    constructors): an interior block or prism 3, cylinder or cone 2, else 1; union and
    intersect add their sub-regions' (each counts 1 on side out)."""
    name = region.style_name
    if name in ("union", "intersect"):
        return sum(region_tmax(sub) if region.interior else 1 for sub in region.regions)
    if name in ("block", "prism"):
        return 3 if region.interior else 1
    if name in ("cylinder", "cone"):
        return 2 if region.interior else 1
    return 1


def region_nregion(region) -> int:
    return len(region.regions) if hasattr(region, "regions") else 1


def reset_motion(region) -> None:
    """Region::reset_vel: the previous displacement, angle and shape values start over."""
    for sub in getattr(region, "regions", ()):
        reset_motion(sub)
    if not hasattr(region, "regions"):
        region.prev[:] = 0.0


def region_restart_bytes(region) -> bytes:
    """Region::write_restart: id, style, nregion, then the motion values (union/intersect:
    their sub-regions' records instead)."""
    out = b""
    for text in (region.id, region.style_name):
        raw = text.encode() + b"\0"
        out += struct.pack("i", len(raw)) + raw
    out += struct.pack("i", region_nregion(region))
    if hasattr(region, "regions"):
        return out + b"".join(region_restart_bytes(sub) for sub in region.regions)
    return out + np.asarray(region.prev, dtype=np.float64)[:PREV_SIZE].tobytes()


def region_restart_read(region, data: bytes, n: int) -> int:
    """Region::restart: the position after this region's record, or -1 when the record is not
    this region's (id, style or nregion differ); the motion values are taken when it is."""
    for text in (region.id, region.style_name):
        (size,) = struct.unpack_from("i", data, n)
        n += 4
        if size <= 0 or data[n:n + size].split(b"\0")[0] != text.encode():
            return -1
        n += size
    (nregion,) = struct.unpack_from("i", data, n)
    n += 4
    if nregion != region_nregion(region):
        return -1
    if hasattr(region, "regions"):
        for sub in region.regions:
            n = region_restart_read(sub, data, n)
            if n < 0:
                return -1
        return n
    region.prev[:PREV_SIZE] = np.frombuffer(data, np.float64, PREV_SIZE, n)
    return n + 8 * PREV_SIZE


@style("fix", "wall/gran/region")
class FixWallGranRegion(FixWallGran):
    """fix wall/gran with the region wall style; see the module docstring."""

    def settings(self, args):
        super().settings(args)
        if self.wallstyle != REGION:
            # LAMMPS finds no region ID and fails tearing the half-built fix down
            raise LammpsError("Trying to delete non-existent Atom::grow() callback")
        region = self.system.regions.get(self.idregion)
        if region is None:
            raise LammpsError(f"Region {self.idregion} for fix wall/gran/region does not exist")
        self.region = region
        self.motion_reset = False
        self._all_rows = np.zeros(0, np.intp)
        self.column_tag = self.system.atoms.extra_name(f"wall/gran/region {self.id}")
        self._size_slots(region_tmax(region))

    def _allocate_history(self) -> None:
        """The per-contact slots are sized by the region (_size_slots)."""

    def _size_slots(self, tmax: int) -> None:
        """ncontact, walls and history_many per atom for tmax slots (kept across a region
        re-definition as far as they fit), and LAMMPS's c2r array."""
        self.tmax = tmax
        self.c2r = np.zeros(tmax, np.int64)
        if not self.use_history:
            return
        atoms = self.system.atoms
        tag = self.column_tag
        self.ncontact_name = tag + " ncontact"
        self.walls_name = tag + " walls"
        self.history_name = tag + " history"
        atoms.add_extra(self.ncontact_name, np.int64)
        old_walls = atoms.extra.pop(self.walls_name, None)
        old_history = atoms.extra.pop(self.history_name, None)
        atoms.add_extra(self.walls_name, np.int64, tmax)
        width = self.history_width
        atoms.add_extra(self.history_name, np.float64, width * tmax)
        if old_walls is not None:
            keep = min(tmax, old_walls.shape[1])
            atoms.extra[self.walls_name][:, :keep] = old_walls[:, :keep]
            atoms.extra[self.history_name][:, :width * keep] = old_history[:, :width * keep]
            ncontact = atoms.extra[self.ncontact_name]
            np.minimum(ncontact, tmax, out=ncontact)

    def init(self) -> None:
        super().init()
        region = self.system.regions.get(self.idregion)
        if region is None:
            raise LammpsError(f"Region {self.idregion} for fix wall/gran/region does not exist")
        # LAMMPS compares the region objects (C++ pointers: a region re-defined at the freed
        # one's address passes unnoticed there; here every re-definition is noticed)
        if region is not self.region:
            self.lmp.out.warning(f"Region properties for region {self.idregion} changed "
                                 "between runs, resetting its motion")
            self.region = region
            self._size_slots(region_tmax(region))
            reset_motion(region)
        if self.motion_reset:
            self.lmp.out.warning(f"Region properties for region {self.idregion} are "
                                 "inconsistent with restart file, resetting its motion")
            reset_motion(region)

    def _candidates(self, a, n: int) -> np.ndarray:
        """The rows of the group's atoms; group all is every row (cached per atom count: the
        step need not scan the masks)."""
        if self.groupbit != 1:
            return np.flatnonzero(a.mask[:n] & self.groupbit)
        if len(self._all_rows) != n:
            self._all_rows = np.arange(n, dtype=np.intp)
        return self._all_rows

    def _apply(self, history_update: bool) -> None:
        region = self.region
        a = self.system.atoms
        n = a.n
        dynamic = region.dynamic_check()
        if dynamic:
            region.prematch()
            region.set_velocity()
        if self.contacts:
            peratom = self.compute_peratom()
            peratom[:] = 0.0
        else:
            peratom = NO_PERATOM
        candidates = self._candidates(a, n)
        x = a.x
        program = region.kernel_program()
        if program is not None:
            # match and surface in one compiled pass (pylmp.engine.region_kernels)
            kind, interior, openflag, ints, floats, capacity = program
            rows, counts, point, r, delta, radius, iwall, varflag = \
                region_kernels.surface_contacts(kind, interior, openflag, ints, floats, x,
                                                a.radius, candidates, True, capacity)
            found = Contacts(point, r, delta, radius, iwall, varflag)
        else:
            rows = candidates[region.match_points(x[candidates])] if len(candidates) \
                else candidates
            found = region.surface(x[rows], a.radius[rows])
            counts = found.count(len(rows))
        if not len(rows):
            return
        if self.tmax < len(found) and counts.max() > self.tmax:
            raise LammpsError("Too many wallgran/region contacts for one particle")
        atoms = rows[found.atom]
        if dynamic:
            vwalls = region.velocity_contact(x[rows], found)
        else:
            vwalls = np.zeros((len(found), 3))
        width = self.history_width
        if self.use_history:
            history = a.extra[self.history_name][:n].reshape(n * self.tmax, width)
            slots = walls.region_wall_slots(rows, counts, found.iwall,
                                            a.extra[self.ncontact_name][:n],
                                            a.extra[self.walls_name][:n], history, self.c2r,
                                            self.tmax)
        else:
            history = np.zeros((0, width))
            slots = np.zeros(len(found), np.int64)
        if self.granular is not None:
            self.granular_contacts(atoms, found.delta, found.radius, vwalls, found.r, slots,
                                   history, history_update, peratom)
            return
        walls.recorded_wall_contacts(self.model, atoms, found.delta, found.r, found.radius,
                                     vwalls, slots, history, x, a.v, a.omega, a.f, a.torque,
                                     a.radius, self.contact_masses(), self.dt, history_update,
                                     peratom)

    # restart files: the region's motion (global) and each atom's contact slots (per atom),
    # in LAMMPS's layout: [size, ncontact, (iwall, the history values) per slot]
    def restart_global_state(self) -> bytes:
        return region_restart_bytes(self.region)

    def restart_global_restore(self, data: bytes) -> None:
        if region_restart_read(self.region, data, 0) < 0:
            self.motion_reset = True

    def restart_peratom_blocks(self):
        """(lengths, flat values, largest block) or None without a history model."""
        if not self.use_history:
            return None
        a = self.system.atoms
        n = a.n
        width = self.history_width
        count = a.extra[self.ncontact_name][:n]
        lengths = 2 + (1 + width) * count
        starts = np.concatenate([[0], np.cumsum(lengths)])[:-1]
        out = np.empty(int(lengths.sum()))
        out[starts] = lengths
        out[starts + 1] = as_ubuf(count)
        slot = np.arange(self.tmax)
        used = slot[None, :] < count[:, None]
        where = starts[:, None] + 2 + (1 + width) * slot[None, :]
        wall_ids = a.extra[self.walls_name][:n]
        history = a.extra[self.history_name][:n].reshape(n, self.tmax, width)
        out[where[used]] = as_ubuf(wall_ids[used])
        for q in range(width):
            out[where[used] + 1 + q] = history[:, :, q][used]
        return lengths, out, 2 + self.tmax * (1 + width)

    def restart_peratom_unpack(self, extra: np.ndarray, offsets: np.ndarray) -> None:
        """FixWallGranRegion::unpack_restart, every atom's block starting at offsets."""
        if not self.use_history:
            return
        a = self.system.atoms
        n = a.n
        rows = np.arange(n)
        count = from_ubuf(extra[rows, offsets + 1]).astype(np.int64)
        count = np.minimum(count, self.tmax)
        ncontact = a.extra[self.ncontact_name][:n]
        walls_ids = a.extra[self.walls_name][:n]
        width = self.history_width
        history = a.extra[self.history_name][:n].reshape(n, self.tmax, width)
        ncontact[:] = count
        for s in range(self.tmax):
            has = count > s
            at = offsets[has] + 2 + (1 + width) * s
            walls_ids[has, s] = from_ubuf(extra[rows[has], at]).astype(np.int64)
            for q in range(width):
                history[has, s, q] = extra[rows[has], at + 1 + q]

    def restart_peratom_values(self):
        return None

    def unfix(self) -> None:
        extra = self.system.atoms.extra
        for name in ("ncontact_name", "walls_name", "history_name", "peratom_name"):
            if hasattr(self, name):
                extra.pop(getattr(self, name), None)
