"""LAMMPS's Marsaglia generator (RanMars, src/random_mars.cpp), bit for bit: the random() and
normal() functions of variable formulas draw from it as LAMMPS's Variable class does."""

from __future__ import annotations

from ..errors import LammpsError
from .random_park import PolarGaussian


class RanMars(PolarGaussian):
    def __init__(self, seed: int):
        if seed <= 0 or seed > 900000000:
            raise LammpsError("Invalid seed for Marsaglia random # generator")
        self.save = False
        self.second = 0.0
        ij = (seed - 1) // 30082
        kl = (seed - 1) - 30082 * ij
        i = (ij // 177) % 177 + 2
        j = ij % 177 + 2
        k = (kl // 169) % 178 + 1
        lval = kl % 169
        self.u = [0.0] * 98
        for ii in range(1, 98):
            s = 0.0
            t = 0.5
            for _ in range(24):
                m = ((i * j) % 179) * k % 179
                i, j, k = j, k, m
                lval = (53 * lval + 1) % 169
                if (lval * m) % 64 >= 32:
                    s = s + t
                t = 0.5 * t
            self.u[ii] = s
        self.c = 362436.0 / 16777216.0
        self.cd = 7654321.0 / 16777216.0
        self.cm = 16777213.0 / 16777216.0
        self.i97 = 97
        self.j97 = 33
        self.uniform()

    def uniform(self) -> float:
        u = self.u
        uni = u[self.i97] - u[self.j97]
        if uni < 0.0:
            uni += 1.0
        u[self.i97] = uni
        self.i97 -= 1
        if self.i97 == 0:
            self.i97 = 97
        self.j97 -= 1
        if self.j97 == 0:
            self.j97 = 97
        self.c -= self.cd
        if self.c < 0.0:
            self.c += self.cm
        uni -= self.c
        if uni < 0.0:
            uni += 1.0
        return uni
