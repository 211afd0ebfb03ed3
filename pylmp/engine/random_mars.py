"""LAMMPS's Marsaglia generator (RanMars, src/random_mars.cpp), bit for bit: the random() and
normal() functions of variable formulas draw from it as LAMMPS's Variable class does."""

from __future__ import annotations

import math

import numpy as np

from ..errors import LammpsError
from .jit import kernel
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

    def _state(self):
        import numpy as np

        u = np.array(self.u)
        state = np.array([self.i97, self.j97, self.c, self.cd, self.cm,
                          1.0 if self.save else 0.0, self.second], dtype=np.float64)
        return u, state

    def _restore(self, u, state) -> None:
        self.u = u.tolist()
        self.i97, self.j97, self.c = int(state[0]), int(state[1]), float(state[2])
        self.save, self.second = bool(state[5]), float(state[6])

    def uniform_many(self, n: int):
        """n successive uniform() draws, as an array (a numba loop over the state)."""
        u, state = self._state()
        out = _uniform_block(u, state, n)
        self._restore(u, state)
        return out

    def gaussian_many(self, n: int):
        """n successive gaussian() draws, as an array (a numba loop over the state)."""
        u, state = self._state()
        out = _gaussian_block(u, state, n)
        self._restore(u, state)
        return out


@kernel
def _uniform_step(u, state):
    i97, j97 = int(state[0]), int(state[1])
    uni = u[i97] - u[j97]
    if uni < 0.0:
        uni += 1.0
    u[i97] = uni
    i97 -= 1
    if i97 == 0:
        i97 = 97
    j97 -= 1
    if j97 == 0:
        j97 = 97
    c = state[2] - state[3]
    if c < 0.0:
        c += state[4]
    state[0], state[1], state[2] = i97, j97, c
    uni -= c
    if uni < 0.0:
        uni += 1.0
    return uni


@kernel
def _uniform_block(u, state, n):
    out = np.empty(n)
    for k in range(n):
        out[k] = _uniform_step(u, state)
    return out


@kernel
def _gaussian_block(u, state, n):
    out = np.empty(n)
    for k in range(n):
        if state[5] != 0.0:
            state[5] = 0.0
            out[k] = state[6]
            continue
        while True:
            v1 = 2.0 * _uniform_step(u, state) - 1.0
            v2 = 2.0 * _uniform_step(u, state) - 1.0
            rsq = v1 * v1 + v2 * v2
            if rsq < 1.0 and rsq != 0.0:
                break
        fac = math.sqrt(-2.0 * math.log(rsq) / rsq)
        state[6] = v1 * fac
        state[5] = 1.0
        out[k] = v2 * fac
    return out
