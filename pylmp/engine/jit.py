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

The on-disk cache is keyed by the source file of the kernel itself, not of the functions it
calls: after editing pylmp/engine/law.py alone, clear the __pycache__ *.nbi/*.nbc files of
the modules that call it (or touch them) before trusting a run.
"""

from __future__ import annotations

import numba

numba.config.THREADING_LAYER = "workqueue"

_COMMON = {"cache": True, "fastmath": False}

kernel = numba.njit(error_model="python", **_COMMON)
ieee_kernel = numba.njit(error_model="numpy", **_COMMON)
reduction_kernel = numba.njit(cache=True, fastmath={"reassoc"})
