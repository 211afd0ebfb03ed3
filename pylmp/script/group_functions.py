"""Formula functions over atoms: group functions (count(g), mass(g), xcm(g,dim), ...) and
single-atom values (x[12], mass[3]), summed in atom order as LAMMPS's Group class sums them
(a sequential sum, so the printed digits agree)."""

from __future__ import annotations

import numpy as np

from .expression import FormulaError

_DIMS = {"x": 0, "y": 1, "z": 2}
_BOUNDS = {"xmin": (0, min), "xmax": (0, max), "ymin": (1, min), "ymax": (1, max),
           "zmin": (2, min), "zmax": (2, max)}


def _sequential_sum(values: np.ndarray) -> float:
    return float(np.add.accumulate(values)[-1]) if len(values) else 0.0


def _masses(system) -> np.ndarray:
    """Per-atom masses: atom_style sphere's rmass (pylmp has no per-type masses)."""
    if system.atom_style != "sphere":
        raise FormulaError("Not all per-type masses are set. Type 1 is missing.")
    return system.atoms.rmass


def _selection(system, words: list[str], nfixed: int) -> np.ndarray:
    """Mask of the atoms in group words[0] (and in region words[nfixed], if given)."""
    bit = system.groups.find(words[0])
    if bit < 0:
        raise FormulaError(f"Group {words[0]} in variable formula does not exist")
    atoms = system.atoms
    mask = (atoms.mask & (1 << bit)) != 0
    if len(words) > nfixed:
        region = system.regions.get(words[nfixed])
        if region is None:
            raise FormulaError(f"Region ID {words[nfixed]} in variable formula does not exist")
        mask &= np.asarray(region.inside(atoms.x), dtype=bool)
    return mask


def _unwrapped(system) -> np.ndarray:
    atoms = system.atoms
    return atoms.x + atoms.image * system.box.prd


def evaluate(system, name: str, words: list[str]) -> float:
    if name in ("count", "mass", "ke"):
        sel = _selection(system, words, 1)
        if name == "count":
            return float(np.count_nonzero(sel))
        m = _masses(system)[sel]
        if name == "mass":
            return _sequential_sum(m)
        v = system.atoms.v[sel]
        vsq = (v[:, 0] * v[:, 0] + v[:, 1] * v[:, 1] + v[:, 2] * v[:, 2]) * m
        return _sequential_sum(vsq) * (0.5 * system.units.mvv2e)
    sel = _selection(system, words, 2)
    if name == "bound":
        if words[1] not in _BOUNDS:
            raise FormulaError("Invalid group function in variable formula")
        dim, pick = _BOUNDS[words[1]]
        column = system.atoms.x[sel, dim]
        if not len(column):
            return -1.0e20 if pick is max else 1.0e20
        return float(column.max() if pick is max else column.min())
    if words[1] not in _DIMS:
        raise FormulaError("Invalid group function in variable formula")
    dim = _DIMS[words[1]]
    if name == "fcm":
        return _sequential_sum(system.atoms.f[sel, dim])
    m = _masses(system)[sel]
    total = _sequential_sum(m)
    source = _unwrapped(system) if name == "xcm" else system.atoms.v
    weighted = _sequential_sum(source[sel, dim] * m)
    return weighted / total if total > 0.0 else 0.0


_COLUMNS = {"x": ("x", 0), "y": ("x", 1), "z": ("x", 2), "vx": ("v", 0), "vy": ("v", 1),
            "vz": ("v", 2), "fx": ("f", 0), "fy": ("f", 1), "fz": ("f", 2), "id": ("id", None),
            "type": ("type", None), "radius": ("radius", None)}


def atom_value(system, word: str, atom_id: int) -> float:
    """x[ID], vx[ID], mass[ID], ... of the atom with that ID (0 if there is none)."""
    atoms = system.atoms
    if atom_id > atoms.max_id():
        raise FormulaError("Variable atom ID is too large")
    rows = np.flatnonzero(atoms.id == atom_id)
    if not len(rows):
        return 0.0
    row = rows[0]
    if word == "mass":
        return float(_masses(system)[row])
    if word in ("mol", "q"):
        values = atoms.optional("molecule" if word == "mol" else "q")
        if values is not None:
            return float(values[row])
    if word not in _COLUMNS:
        raise FormulaError(f"Variable uses atom property {word} that isn't allocated")
    column, dim = _COLUMNS[word]
    data = getattr(atoms, column)
    return float(data[row] if dim is None else data[row, dim])
