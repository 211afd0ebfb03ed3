"""pylmp.engine.jit holds numba's settings: no kernel brings its own decorator, and a kernel's
disk cache is stamped with the engine's sources (the law it calls lives in another file)."""

import re
from pathlib import Path

import pylmp
from pylmp.engine import contact, jit, walls

PACKAGE = Path(pylmp.__file__).resolve().parent


def test_no_kernel_has_a_decorator_of_its_own():
    own = re.compile(r"\bnjit\b|numba\.jit|@jit\b|from numba import")
    offenders = [str(path.relative_to(PACKAGE)) for path in PACKAGE.rglob("*.py")
                 if path.name != "jit.py" and own.search(path.read_text())]
    assert offenders == []


def test_kernels_are_stamped_with_the_law_they_call():
    for kernel in (contact.pair_forces, walls.wall_contacts):
        locator = kernel._cache._impl.locator
        assert isinstance(locator, jit._EngineStampedLocator)
        _, engine = locator.get_source_stamp()
        assert "law.py" in [name for name, _, _ in engine]


def test_kernels_load_from_the_cache_without_numba_s_full_refresh():
    for kernel in (contact.pair_forces, contact._contact_forces,
                   contact._contact_forces_serial, walls.wall_contacts):
        assert type(kernel._cache).__name__ == "_LightLoadCache"


def test_one_thread_runs_the_serial_variant_of_the_dense_kernel():
    assert contact._contact_forces.targetoptions.get("parallel")
    assert not contact._contact_forces_serial.targetoptions.get("parallel", False)
    before = jit.threads()
    try:
        assert jit.use_threads(1) == 1 and jit.threaded() is None
        if jit.pool_size() > 1:
            assert jit.use_threads(2) == 2 and jit.threaded() is True
    finally:
        jit.use_threads(before)


CALLEE_FIRST = '''
import numpy as np
from pylmp.engine.jit import kernel, has_wrapper

@kernel
def twice(x):
    return 2.0 * x

@kernel
def twice_all(a):
    out = np.empty_like(a)
    for i in range(a.size):
        out[i] = twice(a[i])
    return out

assert list(twice_all(np.arange(3.0))) == [0.0, 2.0, 4.0]
# compiled as twice_all's callee: no CPython wrapper, so not callable as it stands
assert not any(has_wrapper(cres) for cres in twice.overloads.values())
assert twice(1.5) == 3.0          # called from Python: compiled again, with the wrapper
assert all(has_wrapper(cres) for cres in twice.overloads.values())
'''


def test_a_callee_compiled_without_its_wrapper_is_callable_from_python(tmp_path):
    import os
    import subprocess
    import sys

    module = tmp_path / "callee_first.py"
    module.write_text(CALLEE_FIRST)
    for _ in range(2):   # an empty disk cache, then the cache the first run filled
        env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path / "cache"),
                   PYTHONPATH=str(PACKAGE.parent))
        proc = subprocess.run([sys.executable, str(module)], env=env, capture_output=True,
                              text=True)
        assert proc.returncode == 0, proc.stderr
