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
the bits are the same at any thread count. ``serial_variant(k)`` is the same loop compiled
without parfors but with the arrays declared non-aliasing (numba's noalias flag, which
parfors set for their own loop bodies): as fast on one thread, the same bits, and compiled in
a seventh of the time. A kernel calling a dense kernel takes ``threaded()`` or
``threaded_for(natoms)`` (None on one thread, or below MIN_THREADED_ATOMS) and calls the
serial variant ``if threaded is None``: numba prunes the other branch at compile time, so
a one-thread run never compiles the parfor. The thread count is ``use_threads`` (default
1, or OMP_NUM_THREADS when set, as LAMMPS's default). The threading layer is OpenMP where
numba finds it (on one thread the calling thread runs the loop: ~2 us a call), else numba's
own workqueue (no runtime needed, but every call hands the loop to a worker thread: ~200 us
a call on a loaded machine). Either gives the same bits.

numba keys a cached kernel by its own source file only, not by the files of the kernels it
calls (pylmp.engine.law from contact.py, walls.py, accurate.py): pylmp's kernels are stamped
with every source file of pylmp/engine as well, so editing the law recompiles its callers.

A kernel found in the disk cache is loaded with numba's runtime initialised but without the
context refresh numba does before every load (it imports and installs all of numba's
implementation registries, which only compiling needs, and compiling refreshes for itself):
a quarter of a warm ``run 0``.

numba itself (about a quarter of a second to import) is imported when a module first takes
one of the decorators above from here, not before: the thread count can be set, and a deck
that stops before any kernel is needed (an error in its first lines, ``pylmp -h``) runs,
without it.

Every kernel is compiled on its first call, for the argument types of that call, so a run
compiles only the kernels its scene calls. Compile time is dominated by what a kernel pulls
in: array slice assignment (``a[:n] = b``) compiles numba's shape-mismatch message (string
formatting, about 4 s on a first run) and ``np.argsort(kind="mergesort")`` a sort (about 2
s); kernels copy with loops and count-sort instead.
"""

from __future__ import annotations

import gc
import os
import types as pytypes
from functools import lru_cache
from pathlib import Path

# an idle OpenMP thread sleeps rather than spins: spinning takes the core from the work on
# a shared machine (2 threads: 29 s instead of 6 s for a short in.pour on a loaded 2-core box)
os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")

_PACKAGE = Path(__file__).resolve().parent.parent
_ENGINE = Path(__file__).resolve().parent

# the names that need numba, made on first access (module __getattr__)
_NUMBA_NAMES = ("kernel", "ieee_kernel", "reduction_kernel", "dense_kernel", "serial_variant",
                "prange", "sqrt", "has_wrapper", "_EngineStampedLocator")
_numba = None
_threads = 1


def default_threads() -> int:
    """LAMMPS's default: OMP_NUM_THREADS when it is set to a count, else 1."""
    value = os.environ.get("OMP_NUM_THREADS", "").split(",")[0].strip()
    return int(value) if value.isdigit() and int(value) > 0 else 1


def pool_size() -> int:
    """The most threads the parallel kernels can run on: numba's pool (NUMBA_NUM_THREADS, by
    default the cores this process may use), read as numba reads it."""
    if _numba is not None:
        return _numba.config.NUMBA_NUM_THREADS
    value = os.environ.get("NUMBA_NUM_THREADS", "")
    if value.isdigit() and int(value) > 0:
        return int(value)
    return max(1, len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity")
               else os.cpu_count() or 1)


def use_threads(nthreads: int) -> int:
    """Run the parallel kernels on ``nthreads`` threads; returns the count in use. Before
    numba is loaded any count is taken (its pool is made that large, as LAMMPS takes any
    OpenMP count); after, at most pool_size()."""
    global _threads
    nthreads = max(1, int(nthreads))
    if _numba is None and nthreads > pool_size():
        os.environ["NUMBA_NUM_THREADS"] = str(nthreads)
    _threads = min(nthreads, pool_size())
    if _numba is not None:
        _numba.set_num_threads(_threads)
    return _threads


def threads() -> int:
    """The thread count the parallel kernels run on."""
    return _threads


def threaded() -> bool | None:
    """The argument that picks a dense kernel's variant: None (serial) on one thread."""
    return None if _threads == 1 else True


# The fewest atoms a pass (integration, a wall sweep, the pair's passes) splits among
# threads: below it the serial pass is shorter than waking the other threads. Measured on the
# idle 2-core machine (benchmarks/scaling.py, every pair pass threaded from any size): 2
# threads took 1.8x one thread's loop time at 3000 grains and 1.4x at 32000, and 0.87x at
# 1,000,000.
MIN_THREADED_ATOMS = 100000


def threaded_for(natoms: int) -> bool | None:
    """threaded() for a pass over ``natoms`` atoms: None (serial) below MIN_THREADED_ATOMS."""
    return None if _threads == 1 or natoms < MIN_THREADED_ATOMS else True


@lru_cache(maxsize=None)
def _engine_stamp() -> tuple:
    """(name, mtime, size) of every source file of pylmp/engine, read once per process."""
    return tuple((path.name, os.stat(path).st_mtime, os.stat(path).st_size)
                 for path in sorted(_ENGINE.glob("*.py")))


def _load_numba() -> None:
    """Import numba and make the decorators, the cache locator and the sqrt intrinsic."""
    global _numba
    import numba
    from llvmlite import ir as llvm_ir
    from numba.core import caching, cgutils, types
    from numba.extending import intrinsic

    numba.config.THREADING_LAYER_PRIORITY = ["omp", "workqueue", "tbb"]
    numba.config.THREADING_LAYER = "default"

    class _EngineStampedLocator(caching.InTreeCacheLocator):
        """numba's cache next to the source, stamped with pylmp/engine's sources too."""

        @classmethod
        def from_function(cls, py_func, py_file):
            if not Path(py_file).resolve().is_relative_to(_PACKAGE):
                return None
            return super().from_function(py_func, py_file)

        def get_source_stamp(self):
            return super().get_source_stamp(), _engine_stamp()

    from numba.core.runtime import rtsys

    class _LightLoadCache(caching.FunctionCache):
        """numba's disk cache of a kernel, made when the kernel is first compiled, and loaded
        without the full context refresh numba does first.

        Made lazily: making one (FunctionCache.__init__) finds its directory, checks that it
        is writable by creating a temporary file, and stamps the sources, work that a kernel
        the run never calls need not do (a third of a warm ``run 0``, for the ~150 kernels
        pylmp has). The refresh imports and installs every implementation registry numba has
        (about a fifth of a second), which only compiling needs (compile_extra refreshes for
        itself); loading needs only numba's runtime initialised."""

        _MADE_BY_INIT = ("_name", "_impl", "_cache_path", "_cache_file", "_enabled")

        def __init__(self, py_func):
            self._py_func = py_func

        def __getattr__(self, name):
            if name not in self._MADE_BY_INIT:
                raise AttributeError(name)
            super().__init__(self._py_func)
            return getattr(self, name)

        # the next load or save is of a kernel compiled as a callee (see _Kernel): its entry
        # has a key of its own, and a callee may also load the kernel's full entry
        as_callee = False

        def _index_key(self, sig, codegen):
            key = super()._index_key(sig, codegen)
            return key + ("callee",) if self.as_callee else key

        def load_overload(self, sig, target_context):
            rtsys.initialize(target_context)
            with self._guard_against_spurious_io_errors():
                data = self._load_overload(sig, target_context)
                if data is None and self.as_callee:
                    self.as_callee = False
                    try:
                        data = self._load_overload(sig, target_context)
                    finally:
                        self.as_callee = True
                return data

    locators = caching.CacheImpl._locator_classes
    if not any(c.__name__ == "_EngineStampedLocator" for c in locators):
        locators.insert(locators.index(caching.InTreeCacheLocator), _EngineStampedLocator)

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

    from numba.core.compiler import Compiler

    class _NoAliasCompiler(Compiler):
        """numba's compiler with every array argument declared non-aliasing."""

        def __init__(self, typingctx, targetctx, library, args, return_type, flags, locals):
            flags = flags.copy()
            flags.noalias = True
            super().__init__(typingctx, targetctx, library, args, return_type, flags, locals)

    # no C-function wrapper: no kernel is passed as a first-class function value
    common = {"fastmath": False, "no_cfunc_wrapper": True}

    from numba.core import sigutils
    from numba.core.registry import CPUDispatcher

    def has_wrapper(cres) -> bool:
        """Whether a compiled kernel can be called from Python (has numba's CPython wrapper)."""
        return cres.library.get_pointer_to_function(cres.fndesc.llvm_cpython_wrapper_name) != 0

    class _Kernel(CPUDispatcher):
        """numba's dispatcher, compiling a kernel that is first needed as another kernel's
        callee (while that one is typed) without the CPython wrapper: only the caller, which
        inlines it, needs its code, and the wrapper (unboxing every argument, boxing the
        result) is about 40% of a small kernel's compile. A callee later called from Python
        is compiled again, with the wrapper. Each kernel's disk cache is a _LightLoadCache."""

        compiling = 0   # kernels being compiled now (class-wide)

        def __init__(self, py_func, locals, targetoptions, **kwargs):
            super().__init__(py_func, locals=locals, targetoptions=targetoptions, **kwargs)
            self._as_callee = False
            self._compiler._customize_flags = self._customize_flags
            self._cache = _LightLoadCache(py_func)

        def _customize_flags(self, flags):
            flags.no_cpython_wrapper = self._as_callee
            return flags

        def compile(self, sig):
            args = tuple(sigutils.normalize_signature(sig)[0])
            callee = _Kernel.compiling > 0
            existing = self.overloads.get(args)
            if existing is not None and not callee and not has_wrapper(existing):
                del self.overloads[args]
            self._as_callee = self._cache.as_callee = callee
            # no garbage collection while a kernel compiles: numba's compiler makes objects
            # fast enough to set off a dozen full collections over the whole heap per first
            # in.pour run (a tenth of its compile time); its garbage goes with the next
            # young collection after
            paused = not callee and gc.isenabled()
            if paused:
                gc.disable()
            _Kernel.compiling += 1
            try:
                return super().compile(sig)
            finally:
                _Kernel.compiling -= 1
                if paused:
                    gc.enable()

        def add_overload(self, cres):
            if has_wrapper(cres):
                super().add_overload(cres)
            else:   # known to numba's typing, not callable from Python
                self.overloads[tuple(cres.signature.args)] = cres

    def decorator(pipeline_class=None, **options):
        """numba.njit(**options), made a _Kernel."""
        targetoptions = dict(options, nopython=True, boundscheck=None)
        extra = {} if pipeline_class is None else {"pipeline_class": pipeline_class}

        def decorate(fn):
            return _Kernel(fn, locals={}, targetoptions=targetoptions, **extra)

        return decorate

    def serial_variant(dense):
        """The serial, non-aliasing twin of dense kernel ``dense`` (a copy of its function
        under its own name, so the two have their own disk caches)."""
        fn = dense.py_func
        twin = pytypes.FunctionType(fn.__code__, fn.__globals__, fn.__name__ + "_serial",
                                    fn.__defaults__, fn.__closure__)
        twin.__qualname__ = fn.__qualname__ + "_serial"
        twin.__module__ = fn.__module__
        twin.__doc__ = fn.__doc__
        return decorator(error_model="numpy", pipeline_class=_NoAliasCompiler, **common)(twin)

    globals().update(
        kernel=decorator(error_model="python", **common),
        ieee_kernel=decorator(error_model="numpy", **common),
        reduction_kernel=decorator(fastmath={"reassoc"}, no_cfunc_wrapper=True),
        dense_kernel=decorator(parallel=True, error_model="numpy", **common),
        serial_variant=serial_variant,
        prange=numba.prange,
        sqrt=sqrt,
        has_wrapper=has_wrapper,
        _EngineStampedLocator=_EngineStampedLocator)
    _numba = numba
    numba.set_num_threads(min(_threads, numba.config.NUMBA_NUM_THREADS))


def __getattr__(name: str):
    if name in _NUMBA_NAMES:
        _load_numba()
        return globals()[name]
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


use_threads(default_threads())
