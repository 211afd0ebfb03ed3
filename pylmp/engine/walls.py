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
from .jit import dense_kernel, ieee_kernel, prange, serial_variant

XPLANE, YPLANE, ZPLANE, ZCYLINDER = 0, 1, 2, 3
NORMAL_HOOKE, NORMAL_HERTZ = 0, 1
TANGENTIAL_NOHISTORY, TANGENTIAL_CLASSIC = 0, 1


@ieee_kernel
def wall_geometry(x, radius, mask, groupbit, wallstyle, wlo, whi, cylradius, vwall_in,
                  cylinder_shear, vshear):
    """One contact per group atom: (atoms, dels, rwalls, vwalls) for wall_contacts (the
    contacts keyword records them; wall_forces applies the law without listing them)."""
    n = x.shape[0]
    atoms = np.empty(n, np.int64)
    dels = np.empty((n, 3))
    rwalls = np.empty(n)
    vwalls = np.empty((n, 3))
    vw0 = vwall_in[0]
    vw1 = vwall_in[1]
    vw2 = vwall_in[2]
    nc = 0
    for i in range(n):
        if not (mask[i] & groupbit):
            continue
        dx, dy, dz, rwall, vw0, vw1, vw2 = _atom_geometry(
            x[i, 0], x[i, 1], x[i, 2], radius[i], wallstyle, wlo, whi, cylradius,
            cylinder_shear, vshear, vw0, vw1, vw2)
        atoms[nc] = i
        dels[nc, 0] = dx
        dels[nc, 1] = dy
        dels[nc, 2] = dz
        rwalls[nc] = rwall
        vwalls[nc, 0] = vw0
        vwalls[nc, 1] = vw1
        vwalls[nc, 2] = vw2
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
    given_r = rs.shape[0] > 0
    store = peratom.shape[0] > 0
    for c in range(atoms.shape[0]):
        i = atoms[c]
        slot = slots[c]
        dx = dels[c, 0]
        dy = dels[c, 1]
        dz = dels[c, 2]
        # GranularModel::check_contact (contact_type WALL or WALLREGION): radsum = radi
        rsq = rs[c] * rs[c] if given_r else dx * dx + dy * dy + dz * dz
        if not rsq < radius[i] * radius[i]:
            _clear_history(model, history, slot)
            continue
        h0, h1, h2 = _history_row(model, history, slot)
        fx, fy, fz, t0, t1, t2, h0, h1, h2 = _contact(
            model, radius[i], mass[i], v[i, 0], v[i, 1], v[i, 2], omega[i, 0], omega[i, 1],
            omega[i, 2], dx, dy, dz, rs[c] if given_r else math.sqrt(rsq), rwalls[c],
            vwalls[c, 0], vwalls[c, 1], vwalls[c, 2], h0, h1, h2, dt, history_update)
        _set_history(model, history, slot, h0, h1, h2)
        _add_to_atom(f, torque, i, fx, fy, fz, t0, t1, t2)
        if store:
            peratom[i, 0] = 1.0
            peratom[i, 1] = fx
            peratom[i, 2] = fy
            peratom[i, 3] = fz
            for d in range(3):
                peratom[i, 4 + d] = x[i, d] - dels[c, d]
            peratom[i, 7] = radius[i]


# The helpers that take arrays have no branches (LLVM inlines them and numba drops their
# reference counting); those with branches take scalars. A helper with arrays and branches
# that LLVM does not inline costs a call and an atomic reference count update per array each
# time (ten times fix wall/gran's cost, measured).
@ieee_kernel
def _history_row(model, history, slot):
    """The contact's history (zero without a history model)."""
    use = model.history
    return (history[slot, 0] if use else 0.0, history[slot, 1] if use else 0.0,
            history[slot, 2] if use else 0.0)


@ieee_kernel
def _set_history(model, history, slot, h0, h1, h2):
    if model.history:
        history[slot, 0] = h0
        history[slot, 1] = h1
        history[slot, 2] = h2


@ieee_kernel
def _clear_history(model, history, slot):
    """A contact apart forgets its history."""
    _set_history(model, history, slot, 0.0, 0.0, 0.0)


@ieee_kernel
def _add_to_atom(f, torque, i, fx, fy, fz, t0, t1, t2):
    f[i, 0] += fx
    f[i, 1] += fy
    f[i, 2] += fz
    torque[i, 0] += t0
    torque[i, 1] += t1
    torque[i, 2] += t2


@ieee_kernel
def _contact(model, radi, meff, v0, v1, v2, w0, w1, w2, dx, dy, dz, r, radj, vw0, vw1, vw2, h0,
             h1, h2, dt, history_update):
    """A touching wall contact of an atom of radius radi, contact mass meff, velocity v and
    angular velocity w: del (dx, dy, dz) from the wall's contact point to the centre at
    distance r (|del|, or a region's own), the wall's radius of curvature radj and velocity
    vw, the contact's history h. Returns (the force, the torque, the new history)."""
    radsum = radi
    if radj == 0.0:
        reff = radi
    else:
        reff = radi * radj / (radi + radj)
    # GranularModel::calculate_forces: a region contact keeps the region's distance
    rinv = 1.0 / r
    delta = radsum - r
    dR = delta * reff
    nx0 = rinv * dx
    nx1 = rinv * dy
    nx2 = rinv * dz
    vnnr, vtr, vrel = law.wall_relative_velocity_of(v0, v1, v2, w0, w1, w2, radi, radj, nx0,
                                                    nx1, nx2, vw0, vw1, vw2)
    contact_radius = math.sqrt(dR) if model.hertz or model.history else 0.0
    fntot, damp_prefactor = law.wall_normal_force(model, delta, contact_radius, vnnr, meff)
    fncrit = abs(fntot)
    # GranularModel's tangential damping is a fraction xt of the normal one
    damp_t = (model.gammat / model.gamman) * damp_prefactor
    if model.history:
        (fs0, fs1, fs2), (h0, h1, h2) = law.wall_spring_tangential(
            model, (h0, h1, h2), fncrit, damp_t, contact_radius, vtr, nx0, nx1, nx2, dt,
            history_update)
    else:
        fs0, fs1, fs2 = law.wall_damping_tangential(model, fncrit, damp_t, vtr, vrel)

    # sum normal and tangential parts; torque = -radi (n x fs)
    return (fntot * nx0 + fs0, fntot * nx1 + fs1, fntot * nx2 + fs2,
            radi * (-1.0 * (nx1 * fs2 - nx2 * fs1)), radi * (-1.0 * (nx2 * fs0 - nx0 * fs2)),
            radi * (-1.0 * (nx0 * fs1 - nx1 * fs0)), h0, h1, h2)


@ieee_kernel
def _plane_distance(xd, wlo, whi):
    """The signed distance from a plane pair to a centre at xd: the nearer side counts."""
    del1 = xd - wlo
    del2 = whi - xd
    return del1 if del1 < del2 else -del2


@ieee_kernel
def _atom_geometry(x0, x1, x2, radi, wallstyle, wlo, whi, cylradius, cylinder_shear, vshear,
                   vw0, vw1, vw2):
    """FixWallGran::post_force's distances for a centre at x: (del from the wall's contact
    point to the centre, the wall's radius of curvature there, the wall's velocity). A
    rotating cylinder (shear x or y on a zcylinder) adds each touching atom's tangential term
    to the wall velocity cumulatively, as LAMMPS does, so the caller carries vw from atom to
    atom and each contact sees the velocity at its turn."""
    if wallstyle == XPLANE:
        return _plane_distance(x0, wlo, whi), 0.0, 0.0, 0.0, vw0, vw1, vw2
    if wallstyle == YPLANE:
        return 0.0, _plane_distance(x1, wlo, whi), 0.0, 0.0, vw0, vw1, vw2
    if wallstyle == ZPLANE:
        return 0.0, 0.0, _plane_distance(x2, wlo, whi), 0.0, vw0, vw1, vw2
    delxy = math.sqrt(x0 * x0 + x1 * x1)
    delr = cylradius - delxy
    if delr > radi:
        return 0.0, 0.0, cylradius, 0.0, vw0, vw1, vw2
    dx = -delr / delxy * x0
    dy = -delr / delxy * x1
    # concave inside the cylinder, convex outside
    rwall = -2.0 * cylradius if delxy < cylradius else 2.0 * cylradius
    if cylinder_shear:
        vw0 += vshear * x1 / delxy
        vw1 += -vshear * x0 / delxy
        vw2 = 0.0
    return dx, dy, 0.0, rwall, vw0, vw1, vw2


@dense_kernel
def plane_wall_forces(model, x, v, omega, f, torque, radius, mass, mask, groupbit, wallstyle,
                      wlo, whi, vwall, history, dt, history_update, rmass, gravity_bit,
                      gravity):
    """fix wall/gran's post_force for a plane wall pair in one sweep over the atoms,
    geometry and law together (wall_geometry then wall_contacts, atom by atom: the same
    bits), an atom's history row its own, ``mass`` the contacts' masses. Each atom writes only
    its own rows: in parallel, the same bits at any thread count. With ``gravity_bit``
    non-zero a fix gravity just before the wall in the post_force list joins the sweep: its
    force rmass ``gravity`` on the atoms of its group, added before the wall's (each atom's
    sum in LAMMPS's fix order). Returns gravity's energy -sum m g.x in atom order (0
    without)."""
    vw0 = vwall[0]
    vw1 = vwall[1]
    vw2 = vwall[2]
    for i in prange(x.shape[0]):
        if mask[i] & gravity_bit:
            _gravity_atom(i, x, f, rmass, gravity)
        if mask[i] & groupbit:
            d = _plane_distance(x[i, wallstyle], wlo, whi)
            # |del| of del = (d, 0, 0) or its permutations: sqrt(d * d) exactly
            rsq = d * d
            if not rsq < radius[i] * radius[i]:
                _clear_history(model, history, i)
            else:
                h0, h1, h2 = _history_row(model, history, i)
                fx, fy, fz, t0, t1, t2, h0, h1, h2 = _contact(
                    model, radius[i], mass[i], v[i, 0], v[i, 1], v[i, 2], omega[i, 0],
                    omega[i, 1], omega[i, 2], d if wallstyle == XPLANE else 0.0,
                    d if wallstyle == YPLANE else 0.0, d if wallstyle == ZPLANE else 0.0,
                    math.sqrt(rsq), 0.0, vw0, vw1, vw2, h0, h1, h2, dt, history_update)
                _set_history(model, history, i, h0, h1, h2)
                _add_to_atom(f, torque, i, fx, fy, fz, t0, t1, t2)
    egrav = 0.0
    if gravity_bit:
        for i in range(x.shape[0]):
            if mask[i] & gravity_bit:
                egrav -= _gravity_term(i, x, rmass, gravity)
    return egrav


plane_wall_forces_serial = serial_variant(plane_wall_forces)


@ieee_kernel
def _gravity_term(i, x, rmass, gravity):
    """m g.x of atom i, as src/fix_gravity.cpp's post_force sums it."""
    return rmass[i] * (gravity[0] * x[i, 0] + gravity[1] * x[i, 1] + gravity[2] * x[i, 2])


@ieee_kernel
def _gravity_atom(i, x, f, rmass, gravity):
    """fix gravity on atom i: f += m g."""
    massone = rmass[i]
    f[i, 0] += massone * gravity[0]
    f[i, 1] += massone * gravity[1]
    f[i, 2] += massone * gravity[2]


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
