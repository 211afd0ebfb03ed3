"""The per-atom loop of the flat-wall fixes and each style's law of force and energy
(src/fix_wall_lj93.cpp, fix_wall_lj126.cpp, fix_wall_lj1043.cpp, fix_wall_harmonic.cpp,
fix_wall_morse.cpp, COLLOID/fix_wall_colloid.cpp, 22 Jul 2025). A law gives, for an atom at
distance delta from the wall, the magnitude of the force along the outward normal and the
energy (with the part LAMMPS subtracts separately, the colloid's per-radius offset); the loop
runs over atoms in index order and accumulates into the energy/force array and the virial
as LAMMPS's loops (and their precompute of the offset at the cutoff) do."""

from __future__ import annotations

import math

from ...engine.jit import ieee_kernel

LJ93, LJ126, LJ1043, COLLOID, HARMONIC, MORSE = range(6)


@ieee_kernel
def inverse_powers(delta):
    """1/delta and its 2nd, 4th and 10th powers, multiplied as LAMMPS's 9-3 and 10-4-3
    loops (and their precompute of the offset at the cutoff) do."""
    rinv = 1.0 / delta
    r2inv = rinv * rinv
    r4inv = r2inv * r2inv
    return rinv, r2inv, r4inv, r4inv * r4inv * r2inv


@ieee_kernel
def _lj93(delta, c):
    rinv, r2inv, r4inv, r10inv = inverse_powers(delta)
    return (c[0] * r10inv - c[1] * r4inv,
            c[2] * r4inv * r4inv * rinv - c[3] * r2inv * rinv - c[4], 0.0)


@ieee_kernel
def _lj126(delta, c):
    rinv = 1.0 / delta
    r2inv = rinv * rinv
    r6inv = r2inv * r2inv * r2inv
    return r6inv * (c[0] * r6inv - c[1]) * rinv, r6inv * (c[2] * r6inv - c[3]) - c[4], 0.0


@ieee_kernel
def _inverse_power(x, n):
    """MathSpecial::powint(x, -n) for n > 0: 1 / x^n, x^n by repeated squaring."""
    result = 1.0
    power = x
    while n:
        if n & 1:
            result *= power
        n >>= 1
        power *= power
    return 1.0 / result


@ieee_kernel
def _lj1043(delta, c):
    rinv, _, r4inv, r10inv = inverse_powers(delta)
    return (c[4] * r10inv * rinv - c[5] * r4inv * rinv - c[6] * _inverse_power(delta + c[3], 4),
            c[0] * r10inv - c[1] * r4inv - c[2] * _inverse_power(delta + c[3], 3) - c[7], 0.0)


@ieee_kernel
def _colloid_energy(c3, c4, diam, rad, delta):
    r2 = rad - delta
    rinv2 = 1.0 / r2
    r2inv2 = rinv2 * rinv2
    r4inv2 = r2inv2 * r2inv2
    r3 = delta + rad
    rinv3 = 1.0 / r3
    r2inv3 = rinv3 * rinv3
    r4inv3 = r2inv3 * r2inv3
    return (c3 * ((-3.5 * diam + delta) * r4inv2 * r2inv2 * rinv2
                  + (3.5 * diam + delta) * r4inv3 * r2inv3 * rinv3)
            - c4 * ((diam * delta - r2 * r3 * (math.log(-r2) - math.log(r3)))
                    * (-rinv2) * rinv3))


@ieee_kernel
def _colloid(delta, rad, cutoff, c):
    new_coeff2 = c[1] * rad * rad * rad
    diam = 2.0 * rad
    rad2 = rad * rad
    rad4 = rad2 * rad2
    rad8 = rad4 * rad4
    delta2 = rad2 - delta * delta
    rinv = 1.0 / delta2
    r2inv = rinv * rinv
    r4inv = r2inv * r2inv
    r8inv = r4inv * r4inv
    fmag = (c[0] * (rad8 * rad + 27.0 * rad4 * rad2 * rad * math.pow(delta, 2.0)
                    + 63.0 * rad4 * rad * math.pow(delta, 4.0)
                    + 21.0 * rad2 * rad * math.pow(delta, 6.0)) * r8inv
            - new_coeff2 * r2inv)
    return (fmag, _colloid_energy(c[2], c[3], diam, rad, delta),
            _colloid_energy(c[2], c[3], diam, rad, cutoff))


@ieee_kernel
def _harmonic(delta, cutoff, c):
    dr = cutoff - delta
    return 2.0 * c[0] * dr, c[0] * dr * dr, 0.0


@ieee_kernel
def _morse(delta, c):
    dexp = math.exp(-c[1] * (delta - c[2]))
    return c[3] * (dexp * dexp - dexp), c[0] * (dexp * dexp - 2.0 * dexp) - c[4], 0.0


@ieee_kernel
def flat_wall(law, x, f, radius, mask, groupbit, dim, side, coord, cutoff, c, ewall, m,
              virial, vatom, tally):
    """One wall (index m) on the group: returns whether an atom was on or behind it (touching
    it for colloid). lj1043 skips such atoms without complaint and includes the cutoff
    distance itself, as LAMMPS's loop does."""
    onflag = False
    for i in range(x.shape[0]):
        if mask[i] & groupbit:
            delta = x[i, dim] - coord if side < 0 else coord - x[i, dim]
            if law == LJ1043:
                if delta <= 0.0 or delta > cutoff:
                    continue
            else:
                if delta >= cutoff:
                    continue
                if (radius[i] if law == COLLOID else 0.0) >= delta:
                    onflag = True
                    continue
            if law == LJ93:
                fmag, energy, eoffset = _lj93(delta, c)
            elif law == LJ126:
                fmag, energy, eoffset = _lj126(delta, c)
            elif law == LJ1043:
                fmag, energy, eoffset = _lj1043(delta, c)
            elif law == COLLOID:
                fmag, energy, eoffset = _colloid(delta, radius[i], cutoff, c)
            elif law == HARMONIC:
                fmag, energy, eoffset = _harmonic(delta, cutoff, c)
            else:
                fmag, energy, eoffset = _morse(delta, c)
            fwall = side * fmag
            f[i, dim] -= fwall
            ewall[0] += energy
            if law == COLLOID:
                ewall[0] -= eoffset
            ewall[m + 1] += fwall
            if tally:
                vn = -fwall * delta if side < 0 else fwall * delta
                virial[dim] += vn
                vatom[i, dim] += vn
    return onflag
