"""LAMMPS's random streams over many atoms at once (numba): RanPark sequences, per-atom
reseeding by coordinates (RanPark::reset(seed, coord), src/random_park.cpp) and the draws of
create_atoms random, bit for bit with pylmp.engine.random_park's scalar generator.

A generator's state travels as a small float64 array ``state`` = [seed, save, second] so a
stream can be continued across calls (and handed back to a RanPark object)."""

from __future__ import annotations

import math

import numpy as np

from .jit import kernel
from .random_park import AM, IA, IM, IQ, IR

MASK32 = 0xFFFFFFFF


@kernel
def _next(seed):
    """One Park-Miller step; ``seed`` is always in [1, IM), so // truncates as C's / does."""
    k = seed // IQ
    seed = IA * (seed - k * IQ) - IR * k
    if seed < 0:
        seed += IM
    return seed


@kernel
def _gaussian(seed, save, second):
    """RanPark::gaussian (Marsaglia's polar method) -> (value, seed, save, second)."""
    if save:
        return second, seed, False, 0.0
    while True:
        seed = _next(seed)
        v1 = 2.0 * (AM * seed) - 1.0
        seed = _next(seed)
        v2 = 2.0 * (AM * seed) - 1.0
        rsq = v1 * v1 + v2 * v2
        if rsq < 1.0 and rsq != 0.0:
            break
    fac = math.sqrt(-2.0 * math.log(rsq) / rsq)
    return v2 * fac, seed, True, v1 * fac


@kernel
def _add_byte(h, byte):
    if byte > 127:
        byte -= 256
    h = (h + byte) & MASK32
    h = (h + (h << 10)) & MASK32
    return h ^ (h >> 6)


@kernel
def _hashed_seed(seed, bits):
    """RanPark::reset(seed, coord)'s seed: the Jenkins one-at-a-time hash of the seed's four
    bytes and the coordinates' 24 (little-endian, each as a signed char), then 5 draws."""
    h = 0
    s = seed & MASK32
    for b in range(4):
        h = _add_byte(h, (s >> (8 * b)) & 0xFF)
    for d in range(3):
        word = bits[d]
        for b in range(8):
            h = _add_byte(h, np.int64((word >> np.uint64(8 * b)) & np.uint64(0xFF)))
    h = (h + (h << 3)) & MASK32
    h ^= h >> 11
    h = (h + (h << 15)) & MASK32
    out = h & 0x7FFFFFF
    if out == 0:
        out = 1
    for _ in range(5):
        out = _next(out)
    return out


@kernel
def geom_triples(seed, bits, gaussian):
    """Velocity's loop geom: per atom, reset(seed, x) then three uniform()-0.5 or three
    gaussian() draws. ``bits`` is the atoms' coordinates viewed as uint64, (n, 3)."""
    n = bits.shape[0]
    out = np.empty((n, 3))
    for i in range(n):
        s = _hashed_seed(seed, bits[i])
        if gaussian:
            save = False
            second = 0.0
            for d in range(3):
                out[i, d], s, save, second = _gaussian(s, save, second)
        else:
            for d in range(3):
                s = _next(s)
                out[i, d] = AM * s - 0.5
    return out


@kernel
def geom_uniforms(seed, bits):
    """Per atom: reset(seed, x) then one uniform() (set type/fraction)."""
    n = bits.shape[0]
    out = np.empty(n)
    for i in range(n):
        out[i] = AM * _next(_hashed_seed(seed, bits[i]))
    return out


@kernel
def stream_triples(state, n, gaussian, warmup):
    """``warmup`` uniform() draws, then ``n`` triples from one stream (uniform()-0.5 or
    gaussian()), continuing ``state`` and leaving it updated."""
    seed = np.int64(state[0])
    save = state[1] != 0.0
    second = state[2]
    for _ in range(warmup):
        seed = _next(seed)
    out = np.empty((n, 3))
    for i in range(n):
        for d in range(3):
            if gaussian:
                out[i, d], seed, save, second = _gaussian(seed, save, second)
            else:
                seed = _next(seed)
                out[i, d] = AM * seed - 0.5
    state[0] = seed
    state[1] = 1.0 if save else 0.0
    state[2] = second
    return out


@kernel
def uniform_points(state, n, lo, hi):
    """``n`` candidate points lo + uniform() * (hi - lo), x then y then z each (create_atoms
    random's order), continuing ``state``."""
    seed = np.int64(state[0])
    out = np.empty((n, 3))
    for i in range(n):
        for d in range(3):
            seed = _next(seed)
            out[i, d] = lo[d] + AM * seed * (hi[d] - lo[d])
    state[0] = seed
    return out


@kernel
def _tri_distsq(candidates, c, placed, j, periodic, h):
    """Domain::minimum_image for a triclinic box (z, then y, then x; h[0:6] as Domain::h)."""
    dx = candidates[c, 0] - placed[j, 0]
    dy = candidates[c, 1] - placed[j, 1]
    dz = candidates[c, 2] - placed[j, 2]
    if periodic[2] and abs(dz) > 0.5 * h[2]:
        if dz < 0.0:
            dz += h[2]
            dy += h[3]
            dx += h[4]
        else:
            dz -= h[2]
            dy -= h[3]
            dx -= h[4]
    if periodic[1] and abs(dy) > 0.5 * h[1]:
        if dy < 0.0:
            dy += h[1]
            dx += h[5]
        else:
            dy -= h[1]
            dx -= h[5]
    if periodic[0] and abs(dx) > 0.5 * h[0]:
        if dx < 0.0:
            dx += h[0]
        else:
            dx -= h[0]
    return dx * dx + dy * dy + dz * dz


@kernel
def place_random(candidates, matched, progress, placed, nplaced, sublo, subhi, periodic, prd,
                 odistsq, maxtry, nrandom, tri, h):
    """create_atoms random's acceptance walk over one chunk of candidate points.

    progress = [atoms done, attempts at the current atom, atoms inserted]; ``placed`` holds
    the existing atoms' coordinates, then those kept so far, ``nplaced`` rows
    in all. A candidate is accepted if the region matched it and (odistsq >= 0) no placed atom
    is nearer than the overlap distance (minimum image); an accepted point is kept only if it
    lies inside the box. Returns the new nplaced; stops when the chunk or the atoms run out.
    tri: a triclinic box (h as Domain's): the minimum image adds the tilts; its candidates
    outside the box were not matched (a retry, as CreateAtoms::add_random does)."""
    done, attempt, ninsert = progress[0], progress[1], progress[2]
    for c in range(candidates.shape[0]):
        if done >= nrandom:
            break
        attempt += 1
        ok = matched[c]
        if ok and odistsq >= 0.0 and tri:
            for j in range(nplaced):
                if _tri_distsq(candidates, c, placed, j, periodic, h) < odistsq:
                    ok = False
                    break
        elif ok and odistsq >= 0.0:
            for j in range(nplaced):
                dsq = 0.0
                for d in range(3):
                    delta = candidates[c, d] - placed[j, d]
                    if periodic[d] and abs(delta) > 0.5 * prd[d]:
                        if delta < 0.0:
                            delta += prd[d]
                        else:
                            delta -= prd[d]
                    dsq += delta * delta
                if dsq < odistsq:
                    ok = False
                    break
        if ok:
            ninsert += 1
            inside = True
            if not tri:   # a triclinic candidate was matched inside the box already
                for d in range(3):
                    if not (sublo[d] <= candidates[c, d] < subhi[d]):
                        inside = False
            if inside:
                for d in range(3):
                    placed[nplaced, d] = candidates[c, d]
                nplaced += 1
        if ok or attempt == maxtry:
            done += 1
            attempt = 0
    progress[0], progress[1], progress[2] = done, attempt, ninsert
    return nplaced
