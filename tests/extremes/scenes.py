"""Small granular scenes at the edges of the parameter space, as data files and deck blocks.

Every block starts with ``clear``, so one deck (one process per engine) runs them all; each
writes its own dump, compared per atom with LAMMPS's."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np


@dataclass
class Pack:
    """Grains placed at random without overlapping more than ``overlap`` of the smaller
    radius (touching grains exert forces from the first step), with random velocities."""

    name: str
    n: int = 27
    diameters: tuple = (1.0,)
    density: float = 1.0
    box: tuple = (6.0, 6.0, 6.0)
    overlap: float = 0.02
    speed: float = 1.0
    spin: float = 0.0
    dimension: int = 3
    seed: int = 1
    frozen_layer: bool = False   # a row of grains on the floor, frozen by fix freeze

    def grains(self):
        rng = np.random.default_rng(self.seed)
        lx, ly, lz = self.box
        placed: list[tuple[np.ndarray, float]] = []
        if self.frozen_layer:
            d = max(self.diameters)
            for i in range(int(lx / d)):
                for j in range(int(ly / d)) if self.dimension == 3 else [0]:
                    z = 0.5 * d if self.dimension == 3 else 0.0
                    y = (j + 0.5) * d if self.dimension == 3 else 0.5 * d
                    placed.append((np.array([(i + 0.5) * d, y, z]), 0.5 * d))
        nfrozen = len(placed)
        tries = 0
        while len(placed) < self.n + nfrozen and tries < 200000:
            tries += 1
            r = 0.5 * rng.choice(self.diameters)
            lo = np.array([r, r, r + (max(self.diameters) if self.frozen_layer else 0.0)])
            hi = np.array([lx - r, ly - r, lz - r])
            x = lo + rng.random(3) * (hi - lo)
            if self.dimension == 2:
                x[2] = 0.0
            if all(np.linalg.norm(x - y) > (r + s) - self.overlap * min(r, s)
                   for y, s in placed):
                placed.append((x, r))
        if len(placed) < self.n + nfrozen:
            raise RuntimeError(f"{self.name}: could not place {self.n} grains")
        velocities = []
        for k in range(len(placed)):
            v = rng.normal(size=3)
            w = rng.normal(size=3) * self.spin
            if self.dimension == 2:
                v[2] = 0.0
                w[:2] = 0.0
            v *= self.speed / np.linalg.norm(v)
            if k < nfrozen:
                v[:] = 0.0
                w[:] = 0.0
            velocities.append((v, w))
        return placed, velocities, nfrozen

    def data(self) -> str:
        placed, velocities, _ = self.grains()
        lx, ly, lz = self.box
        zlo, zhi = (-0.5, 0.5) if self.dimension == 2 else (0.0, lz)
        lines = [f"pylmp extremes: {self.name}", "", f"{len(placed)} atoms", "1 atom types", "",
                 f"0 {lx} xlo xhi", f"0 {ly} ylo yhi", f"{zlo} {zhi} zlo zhi", "",
                 "Atoms # sphere", ""]
        for k, (x, r) in enumerate(placed):
            lines.append(f"{k + 1} 1 {2.0 * r:.17g} {self.density:.17g} "
                         f"{x[0]:.17g} {x[1]:.17g} {x[2]:.17g}")
        lines += ["", "Velocities", ""]
        for k, (v, w) in enumerate(velocities):
            lines.append(f"{k + 1} {v[0]:.17g} {v[1]:.17g} {v[2]:.17g} "
                         f"{w[0]:.17g} {w[1]:.17g} {w[2]:.17g}")
        return "\n".join(lines) + "\n"

    @property
    def nfrozen(self) -> int:
        return self.grains()[2]

    def smallest_meff(self) -> float:
        r = 0.5 * min(self.diameters)
        return 0.5 * 4.0 / 3.0 * math.pi * r ** 3 * self.density


@dataclass
class Block:
    """One scene of the deck: a pack, its contact model and what runs on it."""

    pack: Pack
    pair: str = "gran/hooke/history"
    kn: float = 2000.0
    gamman: float | None = None    # None: a damping ratio of 0.25 for the smallest pair
    xmu: float = 0.5
    units: str = "lj"
    skin: float | None = None
    steps_per_contact: float = 30.0
    nsteps: int = 150
    gravity: float = 0.0
    wall: bool = True
    more: list = field(default_factory=list)

    @property
    def hertz(self) -> bool:
        return "hertz" in self.pair

    def damping(self) -> float:
        if self.gamman is not None:
            return self.gamman
        return 2.0 * 0.25 * math.sqrt(self.kn / self.pack.smallest_meff())

    def dt(self) -> float:
        meff = self.pack.smallest_meff()
        stiffness = self.kn
        if self.hertz:   # the stiffness at a 2% overlap of the smallest grains
            r = 0.5 * min(self.pack.diameters)
            stiffness = 1.5 * self.kn * math.sqrt(0.5 * r * 0.02 * r)
        return math.pi * math.sqrt(meff / stiffness) / self.steps_per_contact

    def lines(self, data_name: str) -> list[str]:
        p = self.pack
        two_d = p.dimension == 2
        if two_d:
            boundary = "p f p"
        else:
            boundary = "p p f" if self.wall or p.frozen_layer else "p p p"
        gam = self.damping()
        model = f"{self.kn!r} NULL {gam!r} NULL {self.xmu!r} 1"
        out = ["clear", f"units {self.units}", f"dimension {p.dimension}",
               "atom_style sphere", f"boundary {boundary}", "comm_modify vel yes",
               f"read_data {data_name}", f"pair_style {self.pair} {model}", "pair_coeff * *"]
        if self.skin is not None:
            out.append(f"neighbor {self.skin!r} bin")
        out += [f"timestep {self.dt()!r}",
                "fix 1 all nve/sphere" + (" disc" if two_d else "")]
        if two_d:
            out.append("fix 2d all enforce2d")
        if self.gravity:
            direction = "0 -1 0" if two_d else "0 0 -1"
            out.append(f"fix g all gravity {self.gravity!r} vector {direction}")
        if self.wall:
            wall_style = self.pair.split("/", 1)[1]
            plane = "yplane" if two_d else "zplane"
            upper = p.box[1] if two_d else p.box[2]
            out.append(f"fix w all wall/gran {wall_style} {model} {plane} 0 {upper!r}")
        if p.frozen_layer:
            out += [f"group floor id 1:{p.nfrozen}", "fix f floor freeze"]
        out += self.more
        out += ["compute rot all erotate/sphere",
                "thermo_style custom step atoms ke c_rot",
                "thermo_modify format float %.15g",
                f"thermo {max(self.nsteps // 3, 1)}",
                f"dump d all custom {max(self.nsteps // 3, 1)} {p.name}.dump id x y z vx vy vz "
                "omegax omegay omegaz fx fy fz",
                "dump_modify d format float %.17g sort id",
                f"run {self.nsteps}", "undump d"]
        return out
