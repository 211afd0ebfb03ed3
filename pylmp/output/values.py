"""How output code reads variables (the script front end's ``lmp.variables``): equal-style
values for thermo columns and output frequencies; atom- and vector-style variables where the
front end provides them."""

from __future__ import annotations

import numpy as np

from ..errors import LammpsError


def _style(lmp, name: str) -> str | None:
    var = lmp.variables.table.get(name)
    return None if var is None else var.style


def variable_exists(lmp, name: str) -> bool:
    return lmp.variables.exists(name)


def variable_is_equal_style(lmp, name: str) -> bool:
    return lmp.variables.is_equal_style(name)


def variable_is_atom_style(lmp, name: str) -> bool:
    return _style(lmp, name) in ("atom", "atomfile")


def variable_is_vector_style(lmp, name: str) -> bool:
    return _style(lmp, name) == "vector"


def equal_variable(lmp, name: str) -> float:
    return float(lmp.variables.evaluate(name))


def atom_variable(lmp, name: str, groupbit: int) -> np.ndarray:
    compute_atom = getattr(lmp.variables, "compute_atom", None)
    if compute_atom is None:
        raise LammpsError(f"Atom-style variable {name} cannot be evaluated by pylmp")
    return np.asarray(compute_atom(name, groupbit), dtype=np.float64)


def vector_variable(lmp, name: str) -> np.ndarray:
    compute_vector = getattr(lmp.variables, "compute_vector", None)
    if compute_vector is None:
        raise LammpsError(f"Vector-style variable {name} cannot be evaluated by pylmp")
    return np.asarray(compute_vector(name), dtype=np.float64)
