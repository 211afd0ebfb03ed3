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
