"""How output code reads variables (the script front end's lmp.variables)."""

from __future__ import annotations

import numpy as np

from ..errors import LammpsError


def _variables(lmp):
    store = getattr(lmp, "variables", None)
    if store is None:
        raise LammpsError("Variables are not available in this pylmp build")
    return store


def variable_exists(lmp, name: str) -> bool:
    return _variables(lmp).find(name) is not None


def variable_style(lmp, name: str) -> str | None:
    var = _variables(lmp).find(name)
    return None if var is None else var.style


def variable_is_equal_style(lmp, name: str) -> bool:
    return _variables(lmp).is_equal_style(name)


def variable_is_atom_style(lmp, name: str) -> bool:
    return _variables(lmp).is_atom_style(name)


def variable_is_vector_style(lmp, name: str) -> bool:
    return _variables(lmp).is_vector_style(name)


def equal_variable(lmp, name: str) -> float:
    return float(_variables(lmp).compute_equal(name))


def atom_variable(lmp, name: str, groupbit: int) -> np.ndarray:
    return np.asarray(_variables(lmp).compute_atom(name, groupbit), dtype=np.float64)


def vector_variable(lmp, name: str) -> np.ndarray:
    return np.asarray(_variables(lmp).compute_vector(name), dtype=np.float64)
