"""fix wall/gran's kernels: the geometry of each wall style, kept apart from the contact law
as src/GRANULAR/fix_wall_gran.cpp keeps it apart from GranularModel.

``wall_geometry`` turns the atoms into wall contacts (FixWallGran::post_force's per-style
distances); ``wall_contacts`` applies the classic law (pylmp.engine.law, wall form) to any
list of contacts, so a region wall (fix wall/gran/region: one contact per region surface
within reach, its own history slot each) reuses it unchanged.
"""

from __future__ import annotations

import math

import numpy as np

from . import law
from .jit import ieee_kernel

XPLANE, YPLANE, ZPLANE, ZCYLINDER = 0, 1, 2, 3
NORMAL_HOOKE, NORMAL_HERTZ = 0, 1
TANGENTIAL_NOHISTORY, TANGENTIAL_CLASSIC = 0, 1


@ieee_kernel
def wall_geometry(x, radius, mask, groupbit, wallstyle, wlo, whi, cylradius, vwall_in,
                  cylinder_shear, vshear):
    """One contact per group atom: (atoms, dels, rwalls, vwalls) for wall_contacts. A plane
    pair's nearer side counts; a rotating cylinder (shear x or y on a zcylinder) adds each
    touching atom's tangential term to the wall velocity cumulatively, as LAMMPS does, so
    each contact records the velocity at its turn."""
    n = x.shape[0]
    atoms = np.empty(n, np.int64)
    dels = np.empty((n, 3))
    rwalls = np.empty(n)
    vwalls = np.empty((n, 3))
    vwall = vwall_in.copy()
    rwall = 0.0
    nc = 0
    for i in range(n):
        if not (mask[i] & groupbit):
            continue
        dx = 0.0
        dy = 0.0
        dz = 0.0
        if wallstyle == XPLANE:
            del1 = x[i, 0] - wlo
            del2 = whi - x[i, 0]
            dx = del1 if del1 < del2 else -del2
        elif wallstyle == YPLANE:
            del1 = x[i, 1] - wlo
            del2 = whi - x[i, 1]
            dy = del1 if del1 < del2 else -del2
        elif wallstyle == ZPLANE:
            del1 = x[i, 2] - wlo
            del2 = whi - x[i, 2]
            dz = del1 if del1 < del2 else -del2
        else:
            delxy = math.sqrt(x[i, 0] * x[i, 0] + x[i, 1] * x[i, 1])
            delr = cylradius - delxy
            if delr > radius[i]:
                dz = cylradius
                rwall = 0.0
            else:
                dx = -delr / delxy * x[i, 0]
                dy = -delr / delxy * x[i, 1]
                # concave inside the cylinder, convex outside
                rwall = -2.0 * cylradius if delxy < cylradius else 2.0 * cylradius
                if cylinder_shear:
                    vwall[0] += vshear * x[i, 1] / delxy
                    vwall[1] += -vshear * x[i, 0] / delxy
                    vwall[2] = 0.0
        atoms[nc] = i
        dels[nc, 0] = dx
        dels[nc, 1] = dy
        dels[nc, 2] = dz
        rwalls[nc] = rwall
        vwalls[nc, 0] = vwall[0]
        vwalls[nc, 1] = vwall[1]
        vwalls[nc, 2] = vwall[2]
        nc += 1
    return atoms[:nc], dels[:nc], rwalls[:nc], vwalls[:nc]


@ieee_kernel
def wall_contacts(model, atoms, dels, rwalls, vwalls, slots, history, v, omega, f, torque,
                  radius, mass, dt, history_update):
    """Add the wall force and torque of each contact c to its atom i = atoms[c]:
    dels[c] the vector from the wall's contact point to the atom's centre, rwalls[c] the
    wall's radius of curvature there (0 flat, < 0 concave, LAMMPS's rwall), vwalls[c] the
    wall's velocity at the contact point, slots[c] the contact's row of ``history`` (n, 3)
    (with a history model; zeroed when the contact is not touching). mass[i] is the wall
    contact's effective mass (rmass, or the atom's rigid body's mass). The distance is
    |dels[c]| (GranularModel's contact_type WALL)."""
    _apply_contacts(model, atoms, dels, np.empty(0), rwalls, vwalls, slots, history,
                    np.empty((0, 3)), v, omega, f, torque, radius, mass, dt, history_update,
                    np.empty((0, 8)))


@ieee_kernel
def recorded_wall_contacts(model, atoms, dels, rs, rwalls, vwalls, slots, history, x, v, omega,
                           f, torque, radius, mass, dt, history_update, peratom):
    """wall_contacts with the distances given and the contacts recorded. rs[c] is the
    contact's distance as a region gives it (fix wall/gran/region, GranularModel's contact_type
    WALLREGION), or rs empty: |dels[c]| (fix wall/gran). With ``peratom`` (n, 8) (the
    ``contacts`` keyword; (0, 8) for none) each touching contact writes its atom's row: 1, the
    contact's force (3), the contact point x - dels (3), the atom's radius (the last touching
    contact of an atom stands, as in LAMMPS)."""
    _apply_contacts(model, atoms, dels, rs, rwalls, vwalls, slots, history, x, v, omega, f,
                    torque, radius, mass, dt, history_update, peratom)


@ieee_kernel
def _apply_contacts(model, atoms, dels, rs, rwalls, vwalls, slots, history, x, v, omega, f,
                    torque, radius, mass, dt, history_update, peratom):
    """The classic law on each contact; rs empty: the distance from dels (fix wall/gran)."""
    # GranularModel's tangential damping is a fraction xt of the normal one
    xt = model.gammat / model.gamman
    given_r = rs.shape[0] > 0
    store = peratom.shape[0] > 0
    for c in range(atoms.shape[0]):
        i = atoms[c]
        dx = dels[c, 0]
        dy = dels[c, 1]
        dz = dels[c, 2]
        # GranularModel::check_contact (contact_type WALL or WALLREGION)
        radi = radius[i]
        radj = rwalls[c]
        if given_r:
            rsq = rs[c] * rs[c]
        else:
            rsq = dx * dx + dy * dy + dz * dz
        radsum = radi
        if radj == 0.0:
            reff = radi
        else:
            reff = radi * radj / (radi + radj)
        if not (rsq < radsum * radsum):
            if model.history:
                history[slots[c], 0] = 0.0
                history[slots[c], 1] = 0.0
                history[slots[c], 2] = 0.0
            continue

        meff = mass[i]
        # GranularModel::calculate_forces: a region contact keeps the region's distance
        r = rs[c] if given_r else math.sqrt(rsq)
        rinv = 1.0 / r
        delta = radsum - r
        dR = delta * reff
        nx0 = rinv * dx
        nx1 = rinv * dy
        nx2 = rinv * dz
        vnnr, vtr, vrel = law.wall_relative_velocity(v, omega, i, radi, radj, nx0, nx1, nx2,
                                                     vwalls[c, 0], vwalls[c, 1], vwalls[c, 2])
        contact_radius = math.sqrt(dR) if model.hertz or model.history else 0.0
        fntot, damp_prefactor = law.wall_normal_force(model, delta, contact_radius, vnnr,
                                                      meff)
        fncrit = abs(fntot)
        damp_t = xt * damp_prefactor
        if model.history:
            slot = slots[c]
            (fs0, fs1, fs2), h = law.wall_spring_tangential(
                model, (history[slot, 0], history[slot, 1], history[slot, 2]), fncrit, damp_t,
                contact_radius, vtr, nx0, nx1, nx2, dt, history_update)
            history[slot, 0] = h[0]
            history[slot, 1] = h[1]
            history[slot, 2] = h[2]
        else:
            fs0, fs1, fs2 = law.wall_damping_tangential(model, fncrit, damp_t, vtr, vrel)

        # sum normal and tangential parts; torque = -radi (n x fs)
        fx = fntot * nx0 + fs0
        fy = fntot * nx1 + fs1
        fz = fntot * nx2 + fs2
        f[i, 0] += fx
        f[i, 1] += fy
        f[i, 2] += fz
        torque[i, 0] += radi * (-1.0 * (nx1 * fs2 - nx2 * fs1))
        torque[i, 1] += radi * (-1.0 * (nx2 * fs0 - nx0 * fs2))
        torque[i, 2] += radi * (-1.0 * (nx0 * fs1 - nx1 * fs0))
        if store:
            peratom[i, 0] = 1.0
            peratom[i, 1] = fx
            peratom[i, 2] = fy
            peratom[i, 3] = fz
            peratom[i, 4] = x[i, 0] - dx
            peratom[i, 5] = x[i, 1] - dy
            peratom[i, 6] = x[i, 2] - dz
            peratom[i, 7] = radi


@ieee_kernel
def region_wall_slots(rows, counts, iwalls, ncontact, walls, history, c2r, tmax):
    """FixWallGranRegion's history bookkeeping (post_force and update_contacts), atom by atom:
    rows[k] an atom the wall treats (in the group, matched by the region) with counts[k]
    contacts, whose faces are iwalls[...] in the region's order. Each atom keeps ncontact[i]
    slots, walls[i, s] the face slot s belongs to, history rows i*tmax + s. A slot whose face
    has no contact now is dropped (the last slot copied over it, all its history values), a
    new face gets a zeroed slot at the end. c2r is LAMMPS's one array for all atoms:
    c2r[slot] = contact, and the contact ic reads slot c2r[ic] (LAMMPS's indexing, kept as
    is). Returns each contact's history row."""
    slots = np.zeros(iwalls.shape[0], np.int64)
    start = 0
    for k in range(rows.shape[0]):
        i = rows[k]
        nc = counts[k]
        if nc == 0:
            ncontact[i] = 0
            continue
        base = i * tmax
        if nc == 1:
            c2r[0] = 0
            iwall = iwalls[start]
            if ncontact[i] == 0:
                ncontact[i] = 1
                walls[i, 0] = iwall
                for j in range(history.shape[1]):
                    history[base, j] = 0.0
            elif ncontact[i] > 1 or iwall != walls[i, 0]:
                _update_slots(i, start, nc, iwalls, ncontact, walls, history, c2r, base)
        else:
            _update_slots(i, start, nc, iwalls, ncontact, walls, history, c2r, base)
        for ic in range(nc):
            slots[start + ic] = base + c2r[ic]
        start += nc
    return slots


@ieee_kernel
def _update_slots(i, start, nc, iwalls, ncontact, walls, history, c2r, base):
    """FixWallGranRegion::update_contacts for atom i."""
    iold = 0
    while iold < ncontact[i]:
        found = False
        for m in range(nc):
            if iwalls[start + m] == walls[i, iold]:
                found = True
                break
        if not found:
            ilast = ncontact[i] - 1
            for j in range(history.shape[1]):
                history[base + iold, j] = history[base + ilast, j]
            walls[i, iold] = walls[i, ilast]
            ncontact[i] -= 1
        else:
            iold += 1
    nold = ncontact[i]
    for inew in range(nc):
        iwall = iwalls[start + inew]
        m = 0
        while m < nold and walls[i, m] != iwall:
            m += 1
        if m < nold:
            c2r[m] = inew
        else:
            iadd = ncontact[i]
            c2r[iadd] = inew
            for j in range(history.shape[1]):
                history[base + iadd, j] = 0.0
            walls[i, iadd] = iwall
            ncontact[i] += 1
