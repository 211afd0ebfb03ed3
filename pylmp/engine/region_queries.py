"""The compiled region queries: Region::surface and Region::match for many points at once, in
the row layout of pylmp.engine.region_kernels (see there)."""

from __future__ import annotations

import math

import numpy as np

from .jit import ieee_kernel
from .region_kernels import (
    AXIS,
    B_DX,
    B_DY,
    B_DZ,
    B_IWALL,
    B_R,
    B_RAD,
    B_VARFLAG,
    BIG_DSQ,
    BLOCK,
    BLOCK_CORNERS,
    BLOCK_HI,
    BLOCK_LO,
    CAP_DIM,
    CMAX,
    CONE,
    COS_FWD,
    COS_INV,
    CYLINDER,
    DIM1,
    DIM2,
    DISP,
    INTERIOR,
    MOVE,
    NB,
    OPEN,
    OPENFLAG,
    PARAMS,
    PLANE,
    POINT,
    PRIMITIVE,
    PRISM_CORNERS,
    PRISM_FACE,
    PRISM_TRIANGLES,
    ROTATE,
    RUNIT,
    SIN_FWD,
    SIN_INV,
    SPHERE,
    STYLE,
    UNION,
)


@ieee_kernel
def _add(buf, m, r, dx, dy, dz, rad, iwall, varflag):
    buf[m, B_R] = r
    buf[m, B_DX] = dx
    buf[m, B_DY] = dy
    buf[m, B_DZ] = dz
    buf[m, B_RAD] = rad
    buf[m, B_IWALL] = iwall
    buf[m, B_VARFLAG] = 1.0 if varflag else 0.0
    return m + 1


@ieee_kernel
def _add_along(buf, m, delta, comp, d, iwall):
    """A flat face's contact: its delta vector ``comp`` along axis d."""
    return _add(buf, m, delta, comp if d == 0 else 0.0, comp if d == 1 else 0.0,
                comp if d == 2 else 0.0, 0.0, iwall, False)


@ieee_kernel
def _on_segment(a0, a1, a2, b0, b1, b2, c0, c1, c2):
    """Region::point_on_line_segment (contacts.point_on_segment)."""
    ba0 = b0 - a0
    ba1 = b1 - a1
    ba2 = b2 - a2
    ca0 = c0 - a0
    ca1 = c1 - a1
    ca2 = c2 - a2
    t = (ca0 * ba0 + ca1 * ba1 + ca2 * ba2) / (ba0 * ba0 + ba1 * ba1 + ba2 * ba2)
    if t <= 0.0:
        return a0, a1, a2
    if t >= 1.0:
        return b0, b1, b2
    return a0 + t * ba0, a1 + t * ba1, a2 + t * ba2


@ieee_kernel
def _closest(p0, p1, p2, q0, q1, q2, n0, n1, n2, dsq):
    """contacts.closest: q replaces the nearest point (n, dsq) unless it is farther (NaN
    replaces)."""
    d0 = p0 - q0
    d1 = p1 - q1
    d2 = p2 - q2
    rsq = d0 * d0 + d1 * d1 + d2 * d2
    if not (rsq >= dsq):
        return q0, q1, q2, rsq
    return n0, n1, n2, dsq


@ieee_kernel
def _point_contact(p0, p1, p2, n0, n1, n2, cutoff, rad, varflag, buf, m):
    """contacts.point_contact: delta = p - nearest, kept when |delta| < cutoff."""
    dx = p0 - n0
    dy = p1 - n1
    dz = p2 - n2
    r = math.sqrt(dx * dx + dy * dy + dz * dz)
    if r < cutoff:
        return _add(buf, m, r, dx, dy, dz, rad, 0, varflag)
    return m


@ieee_kernel
def _vector(a, d1, d2, along, c1, c2):
    """Components (x, y, z) from an axial and two transverse parts."""
    v0 = along if a == 0 else (c1 if d1 == 0 else c2)
    v1 = along if a == 1 else (c1 if d1 == 1 else c2)
    v2 = along if a == 2 else (c1 if d1 == 2 else c2)
    return v0, v1, v2


@ieee_kernel
def _component(d, v0, v1, v2):
    if d == 0:
        return v0
    if d == 1:
        return v1
    return v2


# -- motion (Region::rotate, forward_transform, inverse_transform) ----------------------------
@ieee_kernel
def _rotate(F, k, sine, cosine, x0, x1, x2):
    p0 = F[k, POINT]
    p1 = F[k, POINT + 1]
    p2 = F[k, POINT + 2]
    u0 = F[k, RUNIT]
    u1 = F[k, RUNIT + 1]
    u2 = F[k, RUNIT + 2]
    d0 = x0 - p0
    d1 = x1 - p1
    d2 = x2 - p2
    dot = d0 * u0 + d1 * u1 + d2 * u2
    c0 = dot * u0
    c1 = dot * u1
    c2 = dot * u2
    a0 = d0 - c0
    a1 = d1 - c1
    a2 = d2 - c2
    b0 = u1 * a2 - u2 * a1
    b1 = u2 * a0 - u0 * a2
    b2 = u0 * a1 - u1 * a0
    return (p0 + c0 + (a0 * cosine + b0 * sine), p1 + c1 + (a1 * cosine + b1 * sine),
            p2 + c2 + (a2 * cosine + b2 * sine))


@ieee_kernel
def _inverse(flags, F, k, x0, x1, x2):
    if flags[k, MOVE]:
        x0 = x0 - F[k, DISP]
        x1 = x1 - F[k, DISP + 1]
        x2 = x2 - F[k, DISP + 2]
    if flags[k, ROTATE]:
        x0, x1, x2 = _rotate(F, k, F[k, SIN_INV], F[k, COS_INV], x0, x1, x2)
    return x0, x1, x2


@ieee_kernel
def _forward(flags, F, k, x0, x1, x2):
    if flags[k, ROTATE]:
        x0, x1, x2 = _rotate(F, k, F[k, SIN_FWD], F[k, COS_FWD], x0, x1, x2)
    if flags[k, MOVE]:
        x0 = x0 + F[k, DISP]
        x1 = x1 + F[k, DISP + 1]
        x2 = x2 + F[k, DISP + 2]
    return x0, x1, x2


# -- inside tests (the styles' contains) -------------------------------------------------------
@ieee_kernel
def _cone_radius_at(F, k, z):
    lo = F[k, PARAMS + 4]
    hi = F[k, PARAMS + 5]
    rlo = F[k, PARAMS + 2]
    rhi = F[k, PARAMS + 3]
    return rlo + (z - lo) * (rhi - rlo) / (hi - lo)


@ieee_kernel
def _axial(flags, F, k, x0, x1, x2):
    """Cylinder and cone: the axial coordinate, the offsets from the axis, their length."""
    z = _component(flags[k, AXIS], x0, x1, x2)
    del1 = _component(flags[k, DIM1], x0, x1, x2) - F[k, PARAMS]
    del2 = _component(flags[k, DIM2], x0, x1, x2) - F[k, PARAMS + 1]
    return z, del1, del2, math.sqrt(del1 * del1 + del2 * del2)


@ieee_kernel
def _axial_row(a, d1, d2, c1, c2, x0, x1, x2):
    """(axial coordinate, distance from the axis through (c1, c2)) of a point."""
    z = _component(a, x0, x1, x2)
    del1 = _component(d1, x0, x1, x2) - c1
    del2 = _component(d2, x0, x1, x2) - c2
    return z, math.sqrt(del1 * del1 + del2 * del2)


@ieee_kernel
def _contains_row(style, a, d1, d2, v0, v1, v2, v3, v4, v5, v6, v7, v8, x0, x1, x2):
    """The style's inside test, its shape values v0..v8 (PARAMS onwards) given as scalars:
    no array arguments, so the per-point tests cost no reference counting."""
    if style == BLOCK:
        return x0 >= v0 and x0 <= v3 and x1 >= v1 and x1 <= v4 and x2 >= v2 and x2 <= v5
    if style == SPHERE:
        dx = x0 - v0
        dy = x1 - v1
        dz = x2 - v2
        return math.sqrt(dx * dx + dy * dy + dz * dz) <= v3
    if style == CYLINDER or style == CONE:
        z, r = _axial_row(a, d1, d2, v0, v1, x0, x1, x2)
        if style == CYLINDER:
            return r <= v2 and z >= v3 and z <= v4
        return r <= v2 + (z - v4) * (v3 - v2) / (v5 - v4) and z >= v4 and z <= v5
    if style == PLANE:
        return (x0 - v0) * v3 + (x1 - v1) * v4 + (x2 - v2) * v5 >= 0.0
    # prism: lo (v0..v2), hinv (v3..v8)
    dx = x0 - v0
    dy = x1 - v1
    dz = x2 - v2
    a = v3 * dx + v4 * dy + v5 * dz
    b = v6 * dy + v7 * dz
    c = v8 * dz
    return a >= 0.0 and a <= 1.0 and b >= 0.0 and b <= 1.0 and c >= 0.0 and c <= 1.0


@ieee_kernel
def _near_row(style, a, d1, d2, v0, v1, v2, v3, v4, v5, v6, v7, v8, x0, x1, x2, cutoff):
    """False only where the primitive, on either side, has no contact with the point (the
    styles' own early-outs, or a lower bound on the distance with a margin): the costly
    nearest-point searches then run for the few points near a surface. Scalars only, as
    _contains_row."""
    if style == BLOCK:
        outside = False
        strictly_in = True
        deep = True
        for d in range(3):
            lo = _component(d, v0, v1, v2)
            hi = _component(d, v3, v4, v5)
            v = _component(d, x0, x1, x2)
            if v <= lo - cutoff or v >= hi + cutoff:
                outside = True
            if not (v > lo and v < hi):
                strictly_in = False
            if not (v - lo >= cutoff and hi - v >= cutoff):
                deep = False
        return not outside and not (strictly_in and deep)
    if style == CYLINDER or style == CONE:
        z, r = _axial_row(a, d1, d2, v0, v1, x0, x1, x2)
        if style == CYLINDER:
            radius = v2
            rmax = v2
            lo = v3
            hi = v4
        else:
            radius = v2 + (z - v4) * (v3 - v2) / (v5 - v4)
            rmax = v6
            lo = v4
            hi = v5
        if r >= rmax + cutoff or z <= lo - cutoff or z >= hi + cutoff:
            return False
        # a contact's distance is at least the distance to a cap's plane or, for the side,
        # to its line in the point's half-plane; the margin covers their rounding
        margin = cutoff * (1.0 + 1e-9) + 1e-9 * (rmax + abs(z) + abs(v0) + abs(v1))
        if abs(z - lo) < margin or abs(z - hi) < margin:
            return True
        gap = abs(radius - r)
        if style == CONE:
            gap *= v7
        return gap < margin
    return True


@ieee_kernel
def _contains(flags, F, k, x0, x1, x2):
    return _contains_row(flags[k, STYLE], flags[k, AXIS], flags[k, DIM1], flags[k, DIM2],
                         F[k, PARAMS], F[k, PARAMS + 1], F[k, PARAMS + 2], F[k, PARAMS + 3],
                         F[k, PARAMS + 4], F[k, PARAMS + 5], F[k, PARAMS + 6], F[k, PARAMS + 7],
                         F[k, PARAMS + 8], x0, x1, x2)


@ieee_kernel
def _near(flags, F, k, x0, x1, x2, cutoff):
    if flags[k, MOVE] or flags[k, ROTATE]:
        x0, x1, x2 = _inverse(flags, F, k, x0, x1, x2)
    return _near_row(flags[k, STYLE], flags[k, AXIS], flags[k, DIM1], flags[k, DIM2], F[k, PARAMS],
                     F[k, PARAMS + 1], F[k, PARAMS + 2], F[k, PARAMS + 3], F[k, PARAMS + 4],
                     F[k, PARAMS + 5], F[k, PARAMS + 6], F[k, PARAMS + 7], F[k, PARAMS + 8],
                     x0, x1, x2, cutoff)


@ieee_kernel
def _match(flags, F, k, x0, x1, x2):
    """Region::match of primitive k (GeometricRegion.match_points)."""
    if flags[k, MOVE] or flags[k, ROTATE]:
        x0, x1, x2 = _inverse(flags, F, k, x0, x1, x2)
    if flags[k, OPENFLAG]:
        return True
    raw = _contains(flags, F, k, x0, x1, x2)
    return raw if flags[k, INTERIOR] else not raw


# -- block ---------------------------------------------------------------------------------------
@ieee_kernel
def _block_interior(flags, F, k, p0, p1, p2, cutoff, buf, m):
    if not _contains(flags, F, k, p0, p1, p2):
        return m
    for face in range(6):
        if flags[k, OPEN + face]:
            continue
        d = face // 2
        if face % 2 == 0:
            delta = _component(d, p0, p1, p2) - F[k, BLOCK_LO + d]
            comp = delta
        else:
            delta = F[k, BLOCK_HI + d] - _component(d, p0, p1, p2)
            comp = -delta
        if delta < cutoff:
            m = _add_along(buf, m, delta, comp, d, face)
    return m


@ieee_kernel
def _block_face_closest(F, k, face, p0, p1, p2):
    """RegBlock::find_closest_point on one face: (squared distance, point)."""
    base = BLOCK_CORNERS + 12 * face
    nd = face // 2
    sign = -1.0 if face % 2 == 0 else 1.0
    n0 = sign if nd == 0 else 0.0
    n1 = sign if nd == 1 else 0.0
    n2 = sign if nd == 2 else 0.0
    xr0 = p0 - F[k, base]
    xr1 = p1 - F[k, base + 1]
    xr2 = p2 - F[k, base + 2]
    dot = xr0 * n0 + xr1 * n1 + xr2 * n2
    j0 = xr0 - dot * n0
    j1 = xr1 - dot * n1
    j2 = xr2 - dot * n2
    a = 1 if nd == 0 else 0
    b = 1 if nd == 2 else 2
    ja = _component(a, j0, j1, j2)
    jb = _component(b, j0, j1, j2)
    size_a = F[k, BLOCK_HI + a] - F[k, BLOCK_LO + a]
    size_b = F[k, BLOCK_HI + b] - F[k, BLOCK_LO + b]
    q0 = j0 + F[k, base]
    q1 = j1 + F[k, base + 1]
    q2 = j2 + F[k, base + 2]
    if ja > 0 and ja < size_a and jb > 0 and jb < size_b:
        return dot * dot, q0, q1, q2
    dsq = BIG_DSQ
    for e in range(4):
        c = base + 3 * e
        n = base + 3 * ((e + 1) % 4)
        s0, s1, s2 = _on_segment(F[k, c], F[k, c + 1], F[k, c + 2], F[k, n], F[k, n + 1],
                                 F[k, n + 2], p0, p1, p2)
        e0 = s0 - p0
        e1 = s1 - p1
        e2 = s2 - p2
        d2 = e0 * e0 + e1 * e1 + e2 * e2
        if d2 < dsq:
            q0 = s0
            q1 = s1
            q2 = s2
            dsq = d2
    return dsq, q0, q1, q2


@ieee_kernel
def _block_exterior(flags, F, k, p0, p1, p2, cutoff, buf, m):
    far = False
    strictly_in = True
    for d in range(3):
        lo = F[k, BLOCK_LO + d]
        hi = F[k, BLOCK_HI + d]
        v = _component(d, p0, p1, p2)
        if v <= lo - cutoff or v >= hi + cutoff:
            far = True
        if not (v > lo and v < hi):
            strictly_in = False
    if far or strictly_in:
        return m
    if not flags[k, OPENFLAG]:
        # np.clip
        n0 = p0 if p0 >= F[k, BLOCK_LO] else F[k, BLOCK_LO]
        n0 = n0 if n0 <= F[k, BLOCK_HI] else F[k, BLOCK_HI]
        n1 = p1 if p1 >= F[k, BLOCK_LO + 1] else F[k, BLOCK_LO + 1]
        n1 = n1 if n1 <= F[k, BLOCK_HI + 1] else F[k, BLOCK_HI + 1]
        n2 = p2 if p2 >= F[k, BLOCK_LO + 2] else F[k, BLOCK_LO + 2]
        n2 = n2 if n2 <= F[k, BLOCK_HI + 2] else F[k, BLOCK_HI + 2]
    else:
        n0 = 0.0
        n1 = 0.0
        n2 = 0.0
        mindist = BIG_DSQ
        for face in range(6):
            if flags[k, OPEN + face]:
                continue
            dsq, q0, q1, q2 = _block_face_closest(F, k, face, p0, p1, p2)
            if dsq < mindist:
                n0 = q0
                n1 = q1
                n2 = q2
                mindist = dsq
    return _point_contact(p0, p1, p2, n0, n1, n2, cutoff, 0.0, False, buf, m)


# -- sphere --------------------------------------------------------------------------------------
@ieee_kernel
def _sphere(F, k, p0, p1, p2, cutoff, interior, buf, m):
    dx = p0 - F[k, PARAMS]
    dy = p1 - F[k, PARAMS + 1]
    dz = p2 - F[k, PARAMS + 2]
    radius = F[k, PARAMS + 3]
    r = math.sqrt(dx * dx + dy * dy + dz * dz)
    if interior:
        delta = radius - r
        keep = not (r > radius or r == 0.0) and delta < cutoff
        rad = -radius
    else:
        delta = r - radius
        keep = not (r < radius) and delta < cutoff
        rad = radius
    if not keep:
        return m
    scale = 1.0 - radius / r
    return _add(buf, m, delta, dx * scale, dy * scale, dz * scale, rad, 0, True)


# -- cylinder ------------------------------------------------------------------------------------
@ieee_kernel
def _axes(flags, k):
    """A cylinder's or cone's axis and transverse dimensions."""
    return flags[k, AXIS], flags[k, DIM1], flags[k, DIM2]


@ieee_kernel
def _cylinder_interior(flags, F, k, p0, p1, p2, cutoff, buf, m):
    a, d1, d2 = _axes(flags, k)
    radius = F[k, PARAMS + 2]
    lo = F[k, PARAMS + 3]
    hi = F[k, PARAMS + 4]
    z, del1, del2, r = _axial(flags, F, k, p0, p1, p2)
    if r > radius or z < lo or z > hi:
        return m
    if not flags[k, OPEN + 2]:
        delta = radius - r
        if delta < cutoff and r > 0.0:
            scale = 1.0 - radius / r
            v0, v1, v2 = _vector(a, d1, d2, 0.0, del1 * scale, del2 * scale)
            m = _add(buf, m, delta, v0, v1, v2, -2.0 * radius, 2, True)
    for face in range(2):
        delta = z - lo if face == 0 else hi - z
        if not flags[k, OPEN + face] and delta < cutoff:
            v0, v1, v2 = _vector(a, d1, d2, delta if face == 0 else -delta, 0.0, 0.0)
            m = _add(buf, m, delta, v0, v1, v2, 0.0, face, False)
    return m


@ieee_kernel
def _cylinder_exterior(flags, F, k, p0, p1, p2, cutoff, buf, m):
    a, d1, d2 = _axes(flags, k)
    c1 = F[k, PARAMS]
    c2 = F[k, PARAMS + 1]
    R = F[k, PARAMS + 2]
    lo = F[k, PARAMS + 3]
    hi = F[k, PARAMS + 4]
    z, del1, del2, r = _axial(flags, F, k, p0, p1, p2)
    if r >= R + cutoff or z <= lo - cutoff or z >= hi + cutoff:
        return m
    if r < R and z > lo and z < hi:
        return m
    x1 = _component(d1, p0, p1, p2)
    x2 = _component(d2, p0, p1, p2)
    rim1 = c1 + del1 * R / r
    rim2 = c2 + del2 * R / r
    # the nearest point as (axial, transverse 1, transverse 2); NaN: no closed face, no contact
    na = np.nan
    n1 = np.nan
    n2 = np.nan
    zc = z if z >= lo else lo
    zc = zc if zc <= hi else hi
    if not flags[k, OPENFLAG]:
        n1 = rim1 if r > R else x1
        n2 = rim2 if r > R else x2
        na = zc
    else:
        dr = r - R
        dr2 = dr * dr
        best = BIG_DSQ
        inner = r < R
        if not flags[k, OPEN + 2]:
            dz = lo - z if z < lo else (z - hi if z > hi else 0.0)
            best = dr2 + dz * dz
            na = zc
            n1 = rim1
            n2 = rim2
        for face in range(2):
            if flags[k, OPEN + face]:
                continue
            cap = lo if face == 0 else hi
            dz = cap - z
            dsq = dz * dz if inner else dr2 + dz * dz
            better = dsq < best
            if flags[k, OPEN + 2]:
                # LAMMPS takes a cap's rim point from the (open) side: observed, no contact
                better = better and inner
            if better:
                na = cap
                n1 = x1 if inner else rim1
                n2 = x2 if inner else rim2
                best = dsq
    curved = r > R and not flags[k, OPENFLAG]
    q0, q1, q2 = _vector(a, d1, d2, na, n1, n2)
    return _point_contact(p0, p1, p2, q0, q1, q2, cutoff, 2.0 * R if curved else 0.0, curved,
                          buf, m)


# -- cone ----------------------------------------------------------------------------------------
@ieee_kernel
def _ring_point(flags, F, k, del1, del2, r, radius, z):
    """The point at ``radius`` from the axis in the half-plane of (del1, del2), axial z."""
    return _vector(flags[k, AXIS], flags[k, DIM1], flags[k, DIM2], z,
                   F[k, PARAMS] + del1 * radius / r, F[k, PARAMS + 1] + del2 * radius / r)


@ieee_kernel
def _cone_interior(flags, F, k, p0, p1, p2, cutoff, buf, m):
    lo = F[k, PARAMS + 4]
    hi = F[k, PARAMS + 5]
    z, del1, del2, r = _axial(flags, F, k, p0, p1, p2)
    if r > _cone_radius_at(F, k, z) or z < lo or z > hi:
        return m
    if not flags[k, OPEN + 2] and r > 0.0:
        l0, l1, l2 = _ring_point(flags, F, k, del1, del2, r, F[k, PARAMS + 2], lo)
        h0, h1, h2 = _ring_point(flags, F, k, del1, del2, r, F[k, PARAMS + 3], hi)
        s0, s1, s2 = _on_segment(l0, l1, l2, h0, h1, h2, p0, p1, p2)
        dx = p0 - s0
        dy = p1 - s1
        dz = p2 - s2
        delta = math.sqrt(dx * dx + dy * dy + dz * dz)
        if delta < cutoff:
            sa = _component(flags[k, AXIS], s0, s1, s2)
            m = _add(buf, m, delta, dx, dy, dz, -2.0 * _cone_radius_at(F, k, sa), 2, False)
    # LAMMPS's y-axis cone puts the end caps' delta in z (region_cone.cpp); kept for parity
    cap_dim = flags[k, CAP_DIM]
    for face in range(2):
        if flags[k, OPEN + face]:
            continue
        if face == 0:
            delta = z - lo
            comp = delta
        else:
            delta = hi - z
            comp = -1.0 * delta
        if delta < cutoff:
            m = _add_along(buf, m, delta, comp, cap_dim, face)
    return m


@ieee_kernel
def _cone_exterior(flags, F, k, p0, p1, p2, cutoff, buf, m):
    a, d1, d2 = _axes(flags, k)
    lo = F[k, PARAMS + 4]
    hi = F[k, PARAMS + 5]
    z, del1, del2, r = _axial(flags, F, k, p0, p1, p2)
    if r >= F[k, PARAMS + 6] + cutoff or z <= lo - cutoff or z >= hi + cutoff:
        return m
    if r < _cone_radius_at(F, k, z) and z > lo and z < hi:
        return m
    c10, c11, c12 = _ring_point(flags, F, k, del1, del2, r, F[k, PARAMS + 2], lo)
    c20, c21, c22 = _ring_point(flags, F, k, del1, del2, r, F[k, PARAMS + 3], hi)
    l0, l1, l2 = _vector(a, d1, d2, lo, F[k, PARAMS], F[k, PARAMS + 1])
    h0, h1, h2 = _vector(a, d1, d2, hi, F[k, PARAMS], F[k, PARAMS + 1])
    n0 = 0.0
    n1 = 0.0
    n2 = 0.0
    dsq = BIG_DSQ
    # LAMMPS's curvature: -2 R at the side's nearest point, 0 when an end cap is nearer
    crad = 0.0
    if not flags[k, OPEN + 2]:
        q0, q1, q2 = _on_segment(c10, c11, c12, c20, c21, c22, p0, p1, p2)
        n0, n1, n2, dsq = _closest(p0, p1, p2, q0, q1, q2, n0, n1, n2, dsq)
        crad = -2.0 * _cone_radius_at(F, k, _component(a, n0, n1, n2))
    if not flags[k, OPEN]:
        before = dsq
        q0, q1, q2 = _on_segment(c10, c11, c12, l0, l1, l2, p0, p1, p2)
        n0, n1, n2, dsq = _closest(p0, p1, p2, q0, q1, q2, n0, n1, n2, dsq)
        if dsq < before:
            crad = 0.0
    if not flags[k, OPEN + 1]:
        before = dsq
        q0, q1, q2 = _on_segment(c20, c21, c22, h0, h1, h2, p0, p1, p2)
        n0, n1, n2, dsq = _closest(p0, p1, p2, q0, q1, q2, n0, n1, n2, dsq)
        if dsq < before:
            crad = 0.0
    return _point_contact(p0, p1, p2, n0, n1, n2, cutoff, crad, False, buf, m)


# -- plane ---------------------------------------------------------------------------------------
@ieee_kernel
def _plane(F, k, p0, p1, p2, cutoff, interior, buf, m):
    n0 = F[k, PARAMS + 3]
    n1 = F[k, PARAMS + 4]
    n2 = F[k, PARAMS + 5]
    dot = ((p0 - F[k, PARAMS]) * n0 + (p1 - F[k, PARAMS + 1]) * n1
           + (p2 - F[k, PARAMS + 2]) * n2)
    if not interior:
        # the numpy form: dot negated, delta -dot * n (the same sign as the plane's side)
        dot = -dot
        if dot < cutoff and dot >= 0.0:
            return _add(buf, m, dot, -dot * n0, -dot * n1, -dot * n2, 0.0, 0, False)
        return m
    if dot < cutoff and dot >= 0.0:
        return _add(buf, m, dot, dot * n0, dot * n1, dot * n2, 0.0, 0, False)
    return m


# -- prism ---------------------------------------------------------------------------------------
@ieee_kernel
def _prism_face_dot(F, k, i, p0, p1, p2):
    """Signed distance of p to face plane i, positive inside."""
    corner = PRISM_CORNERS + (21 if i % 2 else 0)      # chi = corner 7, clo = corner 0
    f = PRISM_FACE + 3 * i
    return ((p0 - F[k, corner]) * F[k, f] + (p1 - F[k, corner + 1]) * F[k, f + 1]
            + (p2 - F[k, corner + 2]) * F[k, f + 2])


@ieee_kernel
def _prism_interior(flags, F, k, p0, p1, p2, cutoff, buf, m):
    for i in range(6):
        if _prism_face_dot(F, k, i, p0, p1, p2) < 0.0:
            return m
    for i in range(6):
        if flags[k, OPEN + i]:
            continue
        dot = _prism_face_dot(F, k, i, p0, p1, p2)
        if dot < cutoff:
            f = PRISM_FACE + 3 * i
            m = _add(buf, m, dot, dot * F[k, f], dot * F[k, f + 1], dot * F[k, f + 2], 0.0, i,
                     False)
    return m


@ieee_kernel
def _inside_tri(F, k, x0, x1, x2, t0, t1, t2, norm):
    ok = True
    for e in range(3):
        pv = PRISM_CORNERS + 3 * (t0 if e == 0 else (t1 if e == 1 else t2))
        qv = PRISM_CORNERS + 3 * (t1 if e == 0 else (t2 if e == 1 else t0))
        e0 = F[k, qv] - F[k, pv]
        e1 = F[k, qv + 1] - F[k, pv + 1]
        e2 = F[k, qv + 2] - F[k, pv + 2]
        v0 = x0 - F[k, pv]
        v1 = x1 - F[k, pv + 1]
        v2 = x2 - F[k, pv + 2]
        cr0 = e1 * v2 - e2 * v1
        cr1 = e2 * v0 - e0 * v2
        cr2 = e0 * v1 - e1 * v0
        if cr0 * F[k, norm] + cr1 * F[k, norm + 1] + cr2 * F[k, norm + 2] < 0.0:
            ok = False
    return ok


@ieee_kernel
def _prism_exterior(flags, F, k, p0, p1, p2, cutoff, buf, m):
    far = False
    strictly_in = True
    for i in range(6):
        dot = _prism_face_dot(F, k, i, p0, p1, p2)
        if dot <= -cutoff:
            far = True
        if not (dot > 0.0):
            strictly_in = False
    if far or strictly_in:
        return m
    n0 = 0.0
    n1 = 0.0
    n2 = 0.0
    dsq = BIG_DSQ
    for itri in range(12):
        iface = itri // 2
        if flags[k, OPEN + iface]:
            continue
        t0 = PRISM_TRIANGLES[itri, 0]
        t1 = PRISM_TRIANGLES[itri, 1]
        t2 = PRISM_TRIANGLES[itri, 2]
        norm = PRISM_FACE + 3 * iface
        ci = PRISM_CORNERS + 3 * t0
        dot = ((p0 - F[k, ci]) * F[k, norm] + (p1 - F[k, ci + 1]) * F[k, norm + 1]
               + (p2 - F[k, ci + 2]) * F[k, norm + 2])
        x0 = p0 - dot * F[k, norm]
        x1 = p1 - dot * F[k, norm + 1]
        x2 = p2 - dot * F[k, norm + 2]
        if _inside_tri(F, k, x0, x1, x2, t0, t1, t2, norm):
            n0, n1, n2, dsq = _closest(p0, p1, p2, x0, x1, x2, n0, n1, n2, dsq)
        else:
            for e in range(3):
                u = PRISM_CORNERS + 3 * (t1 if e == 1 else t0)
                v = PRISM_CORNERS + 3 * (t1 if e == 0 else t2)
                q0, q1, q2 = _on_segment(F[k, u], F[k, u + 1], F[k, u + 2], F[k, v],
                                         F[k, v + 1], F[k, v + 2], x0, x1, x2)
                n0, n1, n2, dsq = _closest(p0, p1, p2, q0, q1, q2, n0, n1, n2, dsq)
    return _point_contact(p0, p1, p2, n0, n1, n2, cutoff, 0.0, False, buf, m)


# -- Region::surface of one primitive ------------------------------------------------------------
@ieee_kernel
def _side(flags, F, k, p0, p1, p2, cutoff, interior, buf, m):
    style = flags[k, STYLE]
    if style == SPHERE:
        return _sphere(F, k, p0, p1, p2, cutoff, interior, buf, m)
    if style == PLANE:
        return _plane(F, k, p0, p1, p2, cutoff, interior, buf, m)
    if style == BLOCK:
        if interior:
            return _block_interior(flags, F, k, p0, p1, p2, cutoff, buf, m)
        return _block_exterior(flags, F, k, p0, p1, p2, cutoff, buf, m)
    if style == CYLINDER:
        if interior:
            return _cylinder_interior(flags, F, k, p0, p1, p2, cutoff, buf, m)
        return _cylinder_exterior(flags, F, k, p0, p1, p2, cutoff, buf, m)
    if style == CONE:
        if interior:
            return _cone_interior(flags, F, k, p0, p1, p2, cutoff, buf, m)
        return _cone_exterior(flags, F, k, p0, p1, p2, cutoff, buf, m)
    if interior:
        return _prism_interior(flags, F, k, p0, p1, p2, cutoff, buf, m)
    return _prism_exterior(flags, F, k, p0, p1, p2, cutoff, buf, m)


@ieee_kernel
def _surface(flags, F, k, x0, x1, x2, cutoff, interior, buf, m):
    """GeometricRegion.surface of primitive k: its motion, open faces and side."""
    if flags[k, MOVE] or flags[k, ROTATE]:
        p0, p1, p2 = _inverse(flags, F, k, x0, x1, x2)
    else:
        p0 = x0
        p1 = x1
        p2 = x2
    first = m
    if not flags[k, OPENFLAG]:
        m = _side(flags, F, k, p0, p1, p2, cutoff, interior, buf, m)
    else:
        m = _side(flags, F, k, p0, p1, p2, cutoff, True, buf, m)
        m = _side(flags, F, k, p0, p1, p2, cutoff, False, buf, m)
    if flags[k, ROTATE]:
        for c in range(first, m):
            q0, q1, q2 = _forward(flags, F, k, p0 - buf[c, B_DX], p1 - buf[c, B_DY],
                                  p2 - buf[c, B_DZ])
            buf[c, B_DX] = x0 - q0
            buf[c, B_DY] = x1 - q1
            buf[c, B_DZ] = x2 - q2
    return m


@ieee_kernel
def _combined(kind, flags, F, x0, x1, x2, cutoff, flip, buf, m):
    """union/intersect surface_interior (flip False) or surface_exterior (flip True): each
    sub-region's contacts, kept by where the contact point lies in the others."""
    offset = 0
    for i in range(flags.shape[0]):
        if not _near(flags, F, i, x0, x1, x2, cutoff):
            offset += flags[i, CMAX]
            continue
        side = (not flags[i, INTERIOR]) if flip else (flags[i, INTERIOR] != 0)
        start = m
        end = _surface(flags, F, i, x0, x1, x2, cutoff, side, buf, m)
        for c in range(start, end):
            xs0 = x0 - buf[c, B_DX]
            xs1 = x1 - buf[c, B_DY]
            xs2 = x2 - buf[c, B_DZ]
            keep = True
            for j in range(flags.shape[0]):
                if j == i:
                    continue
                inside = _match(flags, F, j, xs0, xs1, xs2)
                if kind == UNION and not flip:
                    if inside and not flags[j, OPENFLAG]:
                        keep = False
                elif not inside:
                    keep = False
                if not keep:
                    break
            if keep:
                for col in range(NB):
                    buf[m, col] = buf[c, col]
                buf[m, B_IWALL] += offset
                m += 1
        offset += flags[i, CMAX]
    return m


@ieee_kernel
def _top_surface(kind, interior, openflag, flags, F, x0, x1, x2, cutoff, buf):
    if kind == PRIMITIVE:
        if not _near(flags, F, 0, x0, x1, x2, cutoff):
            return 0
        return _surface(flags, F, 0, x0, x1, x2, cutoff, interior, buf, 0)
    if not openflag:
        return _combined(kind, flags, F, x0, x1, x2, cutoff, not interior, buf, 0)
    m = _combined(kind, flags, F, x0, x1, x2, cutoff, False, buf, 0)
    return _combined(kind, flags, F, x0, x1, x2, cutoff, True, buf, m)


@ieee_kernel
def _near_points(kind, interior, openflag, flags, F, x, cutoff, rows, check_match):
    """The first pass of surface_contacts: the rows the region matches (all rows without
    check_match) and whether each can have a contact. Region::match (_match, combined as
    union/intersect do) and the near test (_near) of each primitive are written out here,
    with scalar arguments only: a call with array arguments costs more than the tests, and
    most points are far from every surface."""
    nrows = rows.shape[0]
    matched = np.empty(nrows, np.int64)
    near_rows = np.empty(nrows, np.int64)
    nprim = flags.shape[0]
    nmatched = 0
    nnear = 0
    for q in range(nrows):
        i = rows[q]
        x0 = x[i, 0]
        x1 = x[i, 1]
        x2 = x[i, 2]
        near = False
        inside_all = True
        inside_any = False
        for k in range(nprim):
            y0 = x0
            y1 = x1
            y2 = x2
            if flags[k, MOVE] or flags[k, ROTATE]:
                y0, y1, y2 = _inverse(flags, F, k, x0, x1, x2)
            style = flags[k, STYLE]
            a = flags[k, AXIS]
            d1 = flags[k, DIM1]
            d2 = flags[k, DIM2]
            v0 = F[k, PARAMS]
            v1 = F[k, PARAMS + 1]
            v2 = F[k, PARAMS + 2]
            v3 = F[k, PARAMS + 3]
            v4 = F[k, PARAMS + 4]
            v5 = F[k, PARAMS + 5]
            v6 = F[k, PARAMS + 6]
            v7 = F[k, PARAMS + 7]
            v8 = F[k, PARAMS + 8]
            if check_match:
                if flags[k, OPENFLAG]:
                    inside = True
                else:
                    inside = _contains_row(style, a, d1, d2, v0, v1, v2, v3, v4, v5, v6, v7,
                                           v8, y0, y1, y2)
                    if not flags[k, INTERIOR]:
                        inside = not inside
                inside_all = inside_all and inside
                inside_any = inside_any or inside
            if not near:
                near = _near_row(style, a, d1, d2, v0, v1, v2, v3, v4, v5, v6, v7, v8, y0, y1,
                                 y2, cutoff[i])
        if check_match:
            if kind == PRIMITIVE:
                matched_now = inside_any
            elif openflag:
                matched_now = True
            else:
                raw = inside_any if kind == UNION else inside_all
                matched_now = raw if interior else not raw
            if not matched_now:
                continue
        if near:
            near_rows[nnear] = nmatched
            nnear += 1
        matched[nmatched] = i
        nmatched += 1
    return matched[:nmatched], near_rows[:nnear]


@ieee_kernel
def surface_contacts(kind, interior, openflag, flags, F, x, cutoff, rows, check_match, capacity):
    """Region::surface for the points x[rows[q]] with cutoff[rows[q]]; with check_match, only
    the points the region matches (fix wall/gran/region's test). Returns (matched, counts,
    point, r, delta, radius, iwall, varflag): the rows matched (all rows without check_match)
    and their contact counts; per contact, its index into ``matched`` and LAMMPS's values.
    capacity is the most contacts one point can have."""
    matched, near_rows = _near_points(kind, interior, openflag, flags, F, x, cutoff, rows,
                                      check_match)
    counts = np.zeros(matched.shape[0], np.int64)
    size = near_rows.shape[0] + 16
    point = np.empty(size, np.int64)
    r = np.empty(size)
    delta = np.empty((size, 3))
    radius = np.empty(size)
    iwall = np.empty(size, np.int64)
    varflag = np.empty(size, np.bool_)
    buf = np.empty((capacity, NB))
    total = 0
    for q in range(near_rows.shape[0]):
        j = near_rows[q]
        i = matched[j]
        nc = _top_surface(kind, interior, openflag, flags, F, x[i, 0], x[i, 1], x[i, 2], cutoff[i],
                          buf)
        if total + nc > size:
            size = 2 * (total + nc)
            point = _grown(point, size, total)
            r = _grown(r, size, total)
            delta = _grown(delta, size, total)
            radius = _grown(radius, size, total)
            iwall = _grown(iwall, size, total)
            varflag = _grown(varflag, size, total)
        for c in range(nc):
            point[total] = j
            r[total] = buf[c, B_R]
            delta[total, 0] = buf[c, B_DX]
            delta[total, 1] = buf[c, B_DY]
            delta[total, 2] = buf[c, B_DZ]
            radius[total] = buf[c, B_RAD]
            iwall[total] = np.int64(buf[c, B_IWALL])
            varflag[total] = buf[c, B_VARFLAG] != 0.0
            total += 1
        counts[j] = nc
    return (matched, counts, point[:total], r[:total], delta[:total], radius[:total],
            iwall[:total], varflag[:total])


@ieee_kernel
def _grown(a, size, used):
    """``a`` in a buffer of ``size`` rows, its first ``used`` rows copied."""
    out = np.empty((size,) + a.shape[1:], a.dtype)
    out[:used] = a[:used]
    return out
