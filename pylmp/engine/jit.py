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

``dense_kernel`` is for loops over dense per-contact arrays whose iterations are
independent (each writes only its own entries): compiled with parallel=True, whose parfors
mark the arrays non-aliasing so LLVM vectorises the arithmetic (packed sqrt and division are
IEEE-exact, no reassociation), with C++'s inf/NaN. Since no iteration reads another's result,
the bits are the same at any thread count. The thread count is ``use_threads`` (default 1).
The threading layer is OpenMP where numba finds it (on one thread the calling thread runs the
loop: ~2 us a call), else numba's own workqueue (no runtime needed, but every call hands the
loop to a worker thread: ~200 us a call on a loaded machine). Either gives the same bits.

numba keys a cached kernel by its own source file only, not by the files of the kernels it
calls (pylmp.engine.law from contact.py, walls.py, accurate.py): pylmp's kernels are stamped
with every source file of pylmp/engine as well, so editing the law recompiles its callers.
"""

from __future__ import annotations

import os
from pathlib import Path

import numba
from llvmlite import ir as llvm_ir
from numba.core import caching, cgutils, types
from numba.extending import intrinsic

# an idle OpenMP thread sleeps rather than spins: spinning takes the core from the work on
# a shared machine (2 threads: 29 s instead of 6 s for a short in.pour on a loaded 2-core box)
os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")
numba.config.THREADING_LAYER_PRIORITY = ["omp", "workqueue", "tbb"]
numba.config.THREADING_LAYER = "default"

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
dense_kernel = numba.njit(parallel=True, error_model="numpy", **_COMMON)
prange = numba.prange


def use_threads(nthreads: int) -> int:
    """Run the parallel kernels on ``nthreads`` threads (at most numba's pool size); returns
    the count in use."""
    nthreads = max(1, min(int(nthreads), numba.config.NUMBA_NUM_THREADS))
    numba.set_num_threads(nthreads)
    return nthreads


@intrinsic
def sqrt(typingctx, x):
    """math.sqrt as LLVM's sqrt intrinsic: the same correctly rounded IEEE square root, but
    without math.sqrt's libm call (which may set errno, so LLVM cannot vectorise a loop
    calling it unless it proves the argument non-negative)."""
    if not isinstance(x, types.Float):
        return None
    sig = types.float64(types.float64)

    def codegen(context, builder, signature, args):
        double = llvm_ir.DoubleType()
        fn = cgutils.get_or_insert_function(builder.module,
                                            llvm_ir.FunctionType(double, [double]),
                                            "llvm.sqrt.f64")
        return builder.call(fn, [context.cast(builder, args[0], signature.args[0],
                                              types.float64)])

    return sig, codegen


def threads() -> int:
    """The thread count the parallel kernels run on."""
    return numba.get_num_threads()


use_threads(1)
