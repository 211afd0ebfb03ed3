"""numba's settings for every pylmp kernel, in one place.

All kernels are compiled ahead of use and cached on disk (``cache=True``), with IEEE
arithmetic kept exactly as written (no fastmath: bit parity with LAMMPS depends on the order
of operations). Two error models:

* ``kernel``: division by zero raises ZeroDivisionError (numba's "python" model). The pair
  and bookkeeping kernels use it: pylmp.run turns the error into a diagnosis (pylmp.guards)
  where C++ would carry inf/NaN on.
* ``ieee_kernel``: division by zero gives inf/NaN like C++ (numba's "numpy" model), for the
  kernels whose LAMMPS counterparts rely on it (fix wall/gran's degenerate geometries, the
  integrators) and for their helpers.

``reduction_kernel`` alone may reassociate additions (several accumulators); it is for sums
whose value is only compared against NaN, never reported.

No kernel runs in parallel today; the threading layer is fixed to numba's own workqueue
(no TBB or OpenMP runtime needed) so that a parallel kernel, if one comes, behaves the same
on every machine.

numba keys a cached kernel by its own source file only, not by the files of the kernels it
calls (pylmp.engine.law from contact.py, walls.py, accurate.py): pylmp's kernels are stamped
with every source file of pylmp/engine as well, so editing the law recompiles its callers.
"""

from __future__ import annotations

import os
from pathlib import Path

import numba
from numba.core import caching

numba.config.THREADING_LAYER = "workqueue"

_PACKAGE = Path(__file__).resolve().parent.parent
_ENGINE = Path(__file__).resolve().parent


class _EngineStampedLocator(caching.InTreeCacheLocator):
    """numba's cache next to the source, stamped with pylmp/engine's sources too."""

    @classmethod
    def from_function(cls, py_func, py_file):
        if not Path(py_file).resolve().is_relative_to(_PACKAGE):
            return None
        return super().from_function(py_func, py_file)

    def get_source_stamp(self):
        engine = tuple((path.name, os.stat(path).st_mtime, os.stat(path).st_size)
                       for path in sorted(_ENGINE.glob("*.py")))
        return super().get_source_stamp(), engine


_locators = caching.CacheImpl._locator_classes
if _EngineStampedLocator not in _locators:
    _locators.insert(_locators.index(caching.InTreeCacheLocator), _EngineStampedLocator)

_COMMON = {"cache": True, "fastmath": False}

kernel = numba.njit(error_model="python", **_COMMON)
ieee_kernel = numba.njit(error_model="numpy", **_COMMON)
reduction_kernel = numba.njit(cache=True, fastmath={"reassoc"})
