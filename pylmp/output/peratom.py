"""Per-atom attributes by the names dump custom and compute property/atom use, computed with
LAMMPS's arithmetic (src/dump_custom.cpp and src/compute_property_atom.cpp pack functions)."""

from __future__ import annotations

import re

import numpy as np

# image flags are stored as offsets from IMGMAX in LAMMPS; the unwrapped scaled coordinate
# adds the stored field and subtracts IMGMAX, which rounds differently from adding ix
IMGMAX = 512

INT = "int"
FLOAT = "float"


def _x(d):
    return lambda system: system.atoms.x[:, d].copy()


def _scaled_triclinic(system, d):
    """DumpCustom::pack_xs/ys/zs_triclinic: row d of h_inv times x - boxlo."""
    box = system.box
    h_inv = box.h_inv
    x = system.atoms.x
    lo = box.lo
    if d == 0:
        return (h_inv[0] * (x[:, 0] - lo[0]) + h_inv[5] * (x[:, 1] - lo[1])
                + h_inv[4] * (x[:, 2] - lo[2]))
    if d == 1:
        return h_inv[1] * (x[:, 1] - lo[1]) + h_inv[3] * (x[:, 2] - lo[2])
    return h_inv[2] * (x[:, 2] - lo[2])


def _scaled(d):
    def value(system):
        box = system.box
        if box.triclinic:
            return _scaled_triclinic(system, d)
        inv = 1.0 / (box.hi[d] - box.lo[d])
        return (system.atoms.x[:, d] - box.lo[d]) * inv
    return value


def _unwrapped(d):
    def value(system):
        box = system.box
        image = system.atoms.image.astype(np.float64)
        if box.triclinic:
            # DumpCustom::pack_xu/yu/zu_triclinic: x + h * image
            h = box.h
            x = system.atoms.x[:, d]
            if d == 0:
                return x + h[0] * image[:, 0] + h[5] * image[:, 1] + h[4] * image[:, 2]
            if d == 1:
                return x + h[1] * image[:, 1] + h[3] * image[:, 2]
            return x + h[2] * image[:, 2]
        prd = box.hi[d] - box.lo[d]
        return system.atoms.x[:, d] + image[:, d] * prd
    return value


def _scaled_unwrapped(d):
    def value(system):
        box = system.box
        field = (system.atoms.image[:, d] + IMGMAX).astype(np.float64)
        if box.triclinic:
            return (_scaled_triclinic(system, d) + field) - IMGMAX
        inv = 1.0 / (box.hi[d] - box.lo[d])
        return ((system.atoms.x[:, d] - box.lo[d]) * inv + field) - IMGMAX
    return value


def _image(d):
    return lambda system: system.atoms.image[:, d].astype(np.int64)


def _column(name, d=None):
    if d is None:
        return lambda system: getattr(system.atoms, name).copy()
    return lambda system: getattr(system.atoms, name)[:, d].copy()


# name -> (kind, fn(system) -> per-atom array)
ATTRIBUTES = {
    "id": (INT, lambda s: s.atoms.id.astype(np.int64)),
    "type": (INT, lambda s: s.atoms.type.astype(np.int64)),
    "proc": (INT, lambda s: np.zeros(s.atoms.n, dtype=np.int64)),
    "procp1": (INT, lambda s: np.ones(s.atoms.n, dtype=np.int64)),
    "mass": (FLOAT, _column("rmass")),
    "x": (FLOAT, _x(0)), "y": (FLOAT, _x(1)), "z": (FLOAT, _x(2)),
    "xs": (FLOAT, _scaled(0)), "ys": (FLOAT, _scaled(1)), "zs": (FLOAT, _scaled(2)),
    "xu": (FLOAT, _unwrapped(0)), "yu": (FLOAT, _unwrapped(1)), "zu": (FLOAT, _unwrapped(2)),
    "xsu": (FLOAT, _scaled_unwrapped(0)), "ysu": (FLOAT, _scaled_unwrapped(1)),
    "zsu": (FLOAT, _scaled_unwrapped(2)),
    "ix": (INT, _image(0)), "iy": (INT, _image(1)), "iz": (INT, _image(2)),
    "vx": (FLOAT, _column("v", 0)), "vy": (FLOAT, _column("v", 1)),
    "vz": (FLOAT, _column("v", 2)),
    "fx": (FLOAT, _column("f", 0)), "fy": (FLOAT, _column("f", 1)),
    "fz": (FLOAT, _column("f", 2)),
    "radius": (FLOAT, _column("radius")),
    "diameter": (FLOAT, lambda s: 2.0 * s.atoms.radius),
    "omegax": (FLOAT, _column("omega", 0)), "omegay": (FLOAT, _column("omega", 1)),
    "omegaz": (FLOAT, _column("omega", 2)),
    "tqx": (FLOAT, _column("torque", 0)), "tqy": (FLOAT, _column("torque", 1)),
    "tqz": (FLOAT, _column("torque", 2)),
}

# attributes LAMMPS has for other atom styles: named so the error says they do not exist here
OTHER_STYLE_ATTRIBUTES = frozenset("""
mol q mux muy muz mu spx spy spz sp fmx fmy fmz angmomx angmomy angmomz shapex shapey shapez
quatw quati quatj quatk end1x end1y end1z end2x end2y end2z corner1x corner1y corner1z
corner2x corner2y corner2z corner3x corner3y corner3z nbonds buckling heatflow temperature
rho dpdTheta edpd/temp edpd/cv cc vfrac s0 espin eradius ervel erforce ervelforce
""".split())


# attributes that exist once fix property/atom adds their column: name -> Atoms column
OPTIONAL_ATTRIBUTES = {"mol": "molecule", "q": "q", "temperature": "temperature",
                       "heatflow": "heatflow"}
_CUSTOM = re.compile(r"^([id])(2?)_([^\[\]]+)(?:\[(\d+)\])?$")


def lookup(system, name: str, optional=tuple(OPTIONAL_ATTRIBUTES)):
    """(kind, fn(system) -> per-atom array) of a named attribute, including those of the
    ``optional`` ones the atoms have now (dump custom knows mol and q only); None if it is
    neither."""
    known = ATTRIBUTES.get(name)
    if known is not None:
        return known
    column = OPTIONAL_ATTRIBUTES.get(name) if name in optional else None
    if column is not None and system.atoms.has(column):
        return (INT if name == "mol" else FLOAT,
                lambda s: s.atoms.optional(column).copy())
    return None


def custom_reference(word: str):
    """A custom property reference: (integer, array_prefix, name, index) for i_name,
    d_name, i2_name[k], d2_name[k] (index 0 without brackets), else None."""
    m = _CUSTOM.match(word)
    if m is None:
        return None
    return m.group(1) == "i", m.group(2) == "2", m.group(3), int(m.group(4) or 0)


def custom_attribute(name: str, index: int, integer: bool):
    """(kind, fn) of custom vector ``name`` (index 0) or column ``index`` of an array."""
    def value(system):
        data = system.atoms.custom_column(name)
        return (data[:, index - 1] if index else data).copy()
    return (INT if integer else FLOAT), value


def attribute(system, name: str) -> np.ndarray:
    return lookup(system, name)[1](system)
