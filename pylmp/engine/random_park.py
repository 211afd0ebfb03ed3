"""LAMMPS's Park-Miller minimal standard generator (RanPark), bit for bit, so the same seed
gives the same atoms and velocities as in LAMMPS. Called per inserted atom, never per pair,
so plain Python is fast enough."""

from __future__ import annotations

import math
import struct

from ..errors import LammpsError

IA = 16807
IM = 2147483647
AM = 1.0 / IM
IQ = 127773
IR = 2836


def _int32(value: int) -> int:
    value &= 0xFFFFFFFF
    return value - (1 << 32) if value & 0x80000000 else value


class PolarGaussian:
    """Gaussian deviates by Marsaglia's polar method from a subclass's uniform(), the second of
    each pair saved for the next call, as LAMMPS's RanPark and RanMars both do."""

    save = False
    second = 0.0

    def gaussian(self) -> float:
        if self.save:
            self.save = False
            return self.second
        while True:
            v1 = 2.0 * self.uniform() - 1.0
            v2 = 2.0 * self.uniform() - 1.0
            rsq = v1 * v1 + v2 * v2
            if rsq < 1.0 and rsq != 0.0:
                break
        fac = math.sqrt(-2.0 * math.log(rsq) / rsq)
        self.second = v1 * fac
        self.save = True
        return v2 * fac


class RanPark(PolarGaussian):
    def __init__(self, seed: int):
        if seed <= 0:
            raise LammpsError("Invalid seed for Park random # generator")
        self.seed = seed
        self.save = False
        self.second = 0.0

    def uniform(self) -> float:
        k = int(self.seed / IQ)  # C integer division truncates toward zero
        self.seed = IA * (self.seed - k * IQ) - IR * k
        if self.seed < 0:
            self.seed += IM
        return AM * self.seed

    def reset(self, seed: int, coord=None) -> None:
        """reset(seed): a new seed. reset(seed, coord): seed from a Jenkins one-at-a-time hash
        of the seed's and the three coordinates' bytes (as signed chars, as LAMMPS hashes
        them), then five warm-up draws."""
        if coord is None:
            if seed <= 0:
                raise LammpsError("Invalid seed for Park random # generator")
            self.seed = seed
            self.save = False
            return
        data = struct.pack("<i", _int32(seed)) + struct.pack("<3d", *coord)
        h = 0
        for byte in data:
            signed = byte - 256 if byte > 127 else byte
            h = (h + signed) & 0xFFFFFFFF
            h = (h + (h << 10)) & 0xFFFFFFFF
            h ^= h >> 6
        h = (h + (h << 3)) & 0xFFFFFFFF
        h ^= h >> 11
        h = (h + (h << 15)) & 0xFFFFFFFF
        self.seed = h & 0x7FFFFFF
        if self.seed == 0:
            self.seed = 1
        for _ in range(5):
            self.uniform()
        self.save = False
