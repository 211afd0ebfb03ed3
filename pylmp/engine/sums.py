"""Ordered reductions over atoms for computes and thermo, numba only.

LAMMPS sums atom by atom in storage order; numpy's pairwise ``sum`` would round differently,
so every reduction here is an explicit loop in that order with LAMMPS's operand order."""

from __future__ import annotations

import numpy as np

from .jit import kernel

# reduction modes of compute reduce (and the thermo helpers that reuse them)
SUM, SUMSQ, SUMABS, MINN, MAXX, AVE, AVESQ, AVEABS = range(8)
BIG = 1.0e20


@kernel
def count_group(mask, groupbit):
    n = 0
    for i in range(mask.shape[0]):
        if mask[i] & groupbit:
            n += 1
    return n


@kernel
def group_mass(mass, mask, groupbit):
    one = 0.0
    for i in range(mask.shape[0]):
        if mask[i] & groupbit:
            one += mass[i]
    return one


@kernel
def mv2_sum(v, mass, mask, groupbit):
    """sum (vx*vx + vy*vy + vz*vz) * m, as compute temp/ke add it."""
    t = 0.0
    for i in range(mask.shape[0]):
        if mask[i] & groupbit:
            t += (v[i, 0] * v[i, 0] + v[i, 1] * v[i, 1] + v[i, 2] * v[i, 2]) * mass[i]
    return t


@kernel
def mv2_tensor(v, mass, mask, groupbit):
    """The six m*vi*vj sums of compute temp's vector (xx yy zz xy xz yz)."""
    t = np.zeros(6)
    for i in range(mask.shape[0]):
        if mask[i] & groupbit:
            m = mass[i]
            t[0] += m * v[i, 0] * v[i, 0]
            t[1] += m * v[i, 1] * v[i, 1]
            t[2] += m * v[i, 2] * v[i, 2]
            t[3] += m * v[i, 0] * v[i, 1]
            t[4] += m * v[i, 0] * v[i, 2]
            t[5] += m * v[i, 1] * v[i, 2]
    return t


@kernel
def erotate_sum(omega, radius, rmass, mask, groupbit):
    """sum |omega|^2 * r * r * m, as compute erotate/sphere adds it."""
    e = 0.0
    for i in range(mask.shape[0]):
        if mask[i] & groupbit:
            e += ((omega[i, 0] * omega[i, 0] + omega[i, 1] * omega[i, 1]
                   + omega[i, 2] * omega[i, 2]) * radius[i] * radius[i] * rmass[i])
    return e


@kernel
def combine(values, mask, groupbit, mode):
    """compute reduce's scan over one per-atom column: (value, index of the min/max winner).
    mask None-like (empty) means every entry counts (values that are not per-atom)."""
    one = 0.0
    if mode == MINN:
        one = BIG
    elif mode == MAXX:
        one = -BIG
    index = -1
    use_mask = mask.shape[0] > 0
    for i in range(values.shape[0]):
        if use_mask and not (mask[i] & groupbit):
            continue
        two = values[i]
        if mode == SUM or mode == AVE:
            one += two
        elif mode == SUMSQ or mode == AVESQ:
            one += two * two
        elif mode == SUMABS or mode == AVEABS:
            one += abs(two)
        elif mode == MINN:
            if two < one:
                one = two
                index = i
        elif mode == MAXX:
            if two > one:
                one = two
                index = i
    return one, index


@kernel
def force_max_norm(f, mask):
    """fmax (largest |f component|) and the squared force norm sum, for thermo fmax/fnorm."""
    fmax = 0.0
    dot = 0.0
    for i in range(mask.shape[0]):
        for d in range(3):
            a = abs(f[i, d])
            if a > fmax:
                fmax = a
        dot += f[i, 0] * f[i, 0] + f[i, 1] * f[i, 1] + f[i, 2] * f[i, 2]
    return fmax, dot


@kernel
def group_xcm(x, image, prd, mass, mask, groupbit, masstotal):
    """Group::xcm of an orthogonal box: the mass-weighted mean unwrapped position, summed in
    atom order; zero when ``masstotal`` is not positive."""
    cm = np.zeros(3)
    for i in range(mask.shape[0]):
        if mask[i] & groupbit:
            for k in range(3):
                cm[k] += (x[i, k] + image[i, k] * prd[k]) * mass[i]
    if masstotal > 0.0:
        for k in range(3):
            cm[k] /= masstotal
    return cm


@kernel
def msd_sums(x, image, prd, mask, groupbit, cm, original, naverage):
    """ComputeMSD::compute_vector's sums over the group of an orthogonal box: dx^2, dy^2,
    dz^2 and |d|^2 from each atom's reference position (unwrapped, relative to ``cm``);
    ``naverage`` > 0 first moves the reference to the running mean of that many samples."""
    out = np.zeros(4)
    navfac = 1.0 / (naverage + 1) if naverage > 0 else 0.0
    d = np.empty(3)
    for i in range(mask.shape[0]):
        if mask[i] & groupbit:
            for k in range(3):
                xk = x[i, k] + image[i, k] * prd[k] - cm[k]
                if naverage > 0:
                    original[i, k] = (original[i, k] * naverage + xk) * navfac
                d[k] = xk - original[i, k]
            out[0] += d[0] * d[0]
            out[1] += d[1] * d[1]
            out[2] += d[2] * d[2]
            out[3] += d[0] * d[0] + d[1] * d[1] + d[2] * d[2]
    return out


@kernel
def gyration_sums(x, image, prd, mass, mask, groupbit, cm):
    """Group::gyration's sum of m |d|^2 and compute gyration's six m d_a d_b sums (xx yy zz
    xy xz yz), with d the unwrapped position less ``cm``, in atom order."""
    out = np.zeros(7)
    d = np.empty(3)
    for i in range(mask.shape[0]):
        if mask[i] & groupbit:
            m = mass[i]
            for k in range(3):
                d[k] = (x[i, k] + image[i, k] * prd[k]) - cm[k]
            out[0] += (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) * m
            out[1] += d[0] * d[0] * m
            out[2] += d[1] * d[1] * m
            out[3] += d[2] * d[2] * m
            out[4] += d[0] * d[1] * m
            out[5] += d[0] * d[2] * m
            out[6] += d[1] * d[2] * m
    return out


@kernel
def partial_mv2(v, mass, mask, groupbit, flags):
    """compute temp/partial's sums over the group: the scalar's sum of
    (fx vx^2 + fy vy^2 + fz vz^2) m and the six flagged tensor sums, in atom order."""
    out = np.zeros(7)
    fx, fy, fz = flags[0], flags[1], flags[2]
    for i in range(mask.shape[0]):
        if mask[i] & groupbit:
            m = mass[i]
            out[0] += (fx * v[i, 0] * v[i, 0] + fy * v[i, 1] * v[i, 1]
                       + fz * v[i, 2] * v[i, 2]) * m
            out[1] += m * fx * v[i, 0] * v[i, 0]
            out[2] += m * fy * v[i, 1] * v[i, 1]
            out[3] += m * fz * v[i, 2] * v[i, 2]
            out[4] += m * fx * fy * v[i, 0] * v[i, 1]
            out[5] += m * fx * fz * v[i, 0] * v[i, 2]
            out[6] += m * fy * fz * v[i, 1] * v[i, 2]
    return out
