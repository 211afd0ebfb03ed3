"""fix ID group wall/region regionID style args ... cutoff: each atom of the group interacts
with every face of the region's surface nearer than the cutoff (Region::surface, the contacts
of pylmp/styles/region/contacts.py), by a wall potential: lj93, lj126, lj1043, colloid
(finite-size grains, from their radii), harmonic (epsilon (rc - r)^2), morse (epsilon, alpha,
r0) (src/fix_wall_region.cpp). Every atom must be inside the region (or on its surface) and
off it (beyond its radius for colloid). The scalar is the wall energy, the vector the force on
the wall; ``fix_modify energy yes`` adds the energy to pe, ``virial yes`` the virial to the
pressure."""

from __future__ import annotations

import math

import numpy as np

from ...arguments import missing
from ...errors import LammpsError
from ...numeric import numeric
from ...registry import style
from .potential import PotentialFix

MY_2PI = 6.28318530717958647692
STYLES = ("lj93", "lj126", "lj1043", "colloid", "harmonic", "morse")


def _libm(function, values: np.ndarray, *args) -> np.ndarray:
    """``function`` of each contact's value through the C library, as LAMMPS calls it
    (numpy's vector exp and log may round differently); contacts are few (atoms near a
    face), so the loop is over them only."""
    return np.array([function(v, *args) for v in values.tolist()])


def _sequential_sum(values: np.ndarray) -> float:
    """values summed one after another, as LAMMPS's loop adds them."""
    return float(np.cumsum(values)[-1]) if len(values) else 0.0


@style("fix", "wall/region")
class FixWallRegion(PotentialFix):
    vector_flag = True
    size_vector = 3
    extvector = True
    virial_global_flag = virial_modelled = True

    def settings(self, args):
        if len(args) < 5:
            raise missing("fix wall/region")
        self.region_id = args[0]
        self.find_region(self.region_id)
        self.wall_style = args[1]
        if self.wall_style not in STYLES:
            raise LammpsError(f"Unknown fix wall/region style {self.wall_style}")
        values = args[2:]
        if self.wall_style == "morse":
            if len(values) != 4:
                raise LammpsError("Illegal fix wall/region morse command")
            self.epsilon, self.alpha, self.sigma, self.cutoff = (numeric(w) for w in values)
        else:
            if len(values) != 3:
                raise LammpsError("Illegal fix wall/region command")
            self.epsilon, self.sigma, self.cutoff = (numeric(w) for w in values)
        if self.cutoff <= 0.0:
            raise LammpsError("Fix wall/region cutoff <= 0.0")
        self.ewall = np.zeros(4)
        self.virial = np.zeros(6)
        self.thermo_virial = False

    def init(self) -> None:
        self.find_region(self.region_id)
        system = self.system
        if self.wall_style == "colloid":
            if system.atom_style != "sphere":
                raise LammpsError("Fix wall/region colloid requires atom style sphere")
            atoms = system.atoms
            chosen = (atoms.mask[: atoms.n] & self.groupbit) != 0
            if (atoms.radius[: atoms.n][chosen] == 0.0).any():
                raise LammpsError("Fix wall/region colloid requires extended particles")
        self._coefficients()

    def _coefficients(self) -> None:
        """FixWallRegion::init's coefficients and energy offset at the cutoff."""
        eps, sigma, rc = self.epsilon, self.sigma, self.cutoff
        style = self.wall_style
        self.offset = 0.0
        if style == "lj93":
            self.coeff = (6.0 / 5.0 * eps * math.pow(sigma, 9.0), 3.0 * eps * math.pow(sigma, 3.0),
                          2.0 / 15.0 * eps * math.pow(sigma, 9.0), eps * math.pow(sigma, 3.0))
        elif style == "lj126":
            self.coeff = (48.0 * eps * math.pow(sigma, 12.0), 24.0 * eps * math.pow(sigma, 6.0),
                          4.0 * eps * math.pow(sigma, 12.0), 4.0 * eps * math.pow(sigma, 6.0))
        elif style == "lj1043":
            c1 = MY_2PI * 2.0 / 5.0 * eps * math.pow(sigma, 10.0)
            c2 = MY_2PI * eps * math.pow(sigma, 4.0)
            c3 = MY_2PI * math.pow(2.0, 1 / 2.0) / 3 * eps * math.pow(sigma, 3.0)
            c4 = 0.61 / math.pow(2.0, 1 / 2.0) * sigma
            self.coeff = (c1, c2, c3, c4, c1 * 10.0, c2 * 4.0, c3 * 3.0)
        elif style == "morse":
            self.coeff = (2 * eps * self.alpha,)
        elif style == "colloid":
            self.coeff = (-4.0 / 315.0 * eps * math.pow(sigma, 6.0), -2.0 / 3.0 * eps,
                          eps * math.pow(sigma, 6.0) / 7560.0, eps / 6.0)
        else:
            self.coeff = ()
        rinv = 1.0 / rc
        r2inv = rinv * rinv
        r4inv = r2inv * r2inv
        c = self.coeff
        if style in ("lj93", "colloid"):
            self.offset = c[2] * r4inv * r4inv * rinv - c[3] * r2inv * rinv
        elif style == "lj126":
            r6inv = 1.0 / (rc * rc)
            r6inv = r6inv * r6inv * r6inv
            self.offset = r6inv * (c[2] * r6inv - c[3])
        elif style == "lj1043":
            self.offset = (c[0] * r4inv * r4inv * r2inv - c[1] * r4inv
                           - c[2] * math.pow(rc + c[3], -3.0))
        elif style == "morse":
            alpha_dr = -self.alpha * (rc - self.sigma)
            self.offset = eps * (math.exp(2.0 * alpha_dr) - 2.0 * math.exp(alpha_dr))

    def _eng(self, r, rad):
        """The energy of each contact (its fwall set alongside in self._fwall)."""
        style, c = self.wall_style, self.coeff
        off = self.offset
        if style == "harmonic":
            dr = self.cutoff - r
            self._fwall = 2.0 * self.epsilon * dr
            return self.epsilon * dr * dr
        if style == "morse":
            dexp = _libm(math.exp, -self.alpha * (r - self.sigma))
            self._fwall = c[0] * (dexp * dexp - dexp)
            return self.epsilon * (dexp * dexp - 2.0 * dexp) - off
        if style == "colloid":
            return self._colloid(r, rad)
        rinv = 1.0 / r
        r2inv = rinv * rinv
        if style == "lj126":
            r6inv = r2inv * r2inv * r2inv
            self._fwall = r6inv * (c[0] * r6inv - c[1]) * rinv
            return r6inv * (c[2] * r6inv - c[3]) - off
        r4inv = r2inv * r2inv
        r10inv = r4inv * r4inv * r2inv
        if style == "lj93":
            self._fwall = c[0] * r10inv - c[1] * r4inv
            return c[2] * r4inv * r4inv * rinv - c[3] * r2inv * rinv - off
        self._fwall = (c[4] * r10inv * rinv - c[5] * r4inv * rinv
                       - c[6] * _libm(math.pow, r + c[3], -4.0))
        return c[0] * r10inv - c[1] * r4inv - c[2] * _libm(math.pow, r + c[3], -3.0) - off

    def _colloid(self, r, rad):
        c1, c2, c3, c4 = self.coeff
        new_coeff2 = c2 * rad * rad * rad
        diam = 2.0 * rad
        rad2 = rad * rad
        rad4 = rad2 * rad2
        rad8 = rad4 * rad4
        delta2 = rad2 - r * r
        rinv = 1.0 / delta2
        r2inv = rinv * rinv
        r4inv = r2inv * r2inv
        r8inv = r4inv * r4inv
        self._fwall = (c1 * (rad8 * rad + 27.0 * rad4 * rad2 * rad * _libm(math.pow, r, 2.0)
                             + 63.0 * rad4 * rad * _libm(math.pow, r, 4.0)
                             + 21.0 * rad2 * rad * _libm(math.pow, r, 6.0)) * r8inv
                       - new_coeff2 * r2inv)
        r2 = 0.5 * diam - r
        rinv2 = 1.0 / r2
        r2inv2 = rinv2 * rinv2
        r4inv2 = r2inv2 * r2inv2
        r3 = r + 0.5 * diam
        rinv3 = 1.0 / r3
        r2inv3 = rinv3 * rinv3
        r4inv3 = r2inv3 * r2inv3
        return (c3 * ((-3.5 * diam + r) * r4inv2 * r2inv2 * rinv2
                      + (3.5 * diam + r) * r4inv3 * r2inv3 * rinv3)
                - c4 * ((-diam * r + r2 * r3 * (_libm(math.log, -r2) - _libm(math.log, r3)))
                        * (-rinv2) * rinv3)
                - self.offset)

    def setup(self) -> None:
        self.post_force()

    def post_force(self) -> None:
        region = self.find_region(self.region_id)
        region.prematch()   # before the energy is zeroed: a dynamic region reads its last
        atoms = self.system.atoms
        n = atoms.n
        self.ewall[:] = 0.0
        self.virial[:] = 0.0
        rows = np.flatnonzero((atoms.mask[:n] & self.groupbit) != 0)
        x = atoms.x[:n][rows]
        if len(rows) and not region.match_points(x).all():
            raise LammpsError("Particle outside surface of region used in fix wall/region")
        contacts = region.surface(x, self.cutoff)
        if not len(contacts):
            return
        owner = rows[contacts.atom]
        rad = atoms.radius[:n][owner]
        tooclose = rad if self.wall_style == "colloid" else 0.0
        if (contacts.r <= tooclose).any():
            raise LammpsError("Particle outside surface of region used in fix wall/region")
        rinv = 1.0 / contacts.r
        eng = self._eng(contacts.r, rad)
        force = self._fwall[:, None] * contacts.delta * rinv[:, None]
        np.add.at(atoms.f, owner, force)
        self.ewall[0] = _sequential_sum(eng)
        for d in range(3):
            self.ewall[d + 1] = -_sequential_sum(force[:, d])
        if self.thermo_virial:
            delta = contacts.delta
            pairs = ((0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2))
            for k, (a, b) in enumerate(pairs):
                self.virial[k] = _sequential_sum(force[:, a] * delta[:, b])

    def compute_scalar(self) -> float:
        return float(self.ewall[0])

    def compute_vector(self, i: int) -> float:
        return float(self.ewall[i + 1])
