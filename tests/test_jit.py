"""pylmp.engine.jit holds numba's settings: no kernel brings its own decorator, and a kernel's
disk cache is stamped with the engine's sources (the law it calls lives in another file)."""

import re
from pathlib import Path

import numpy as np
import pytest

import pylmp
from pylmp.api import lammps
from pylmp.engine import contact, jit, walls

PACKAGE = Path(pylmp.__file__).resolve().parent
REPO = Path(__file__).resolve().parents[1]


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


def _small_pour() -> str:
    """inputs/in.pour in a small box: 150 grains poured onto the wall, then the chute."""
    text = (REPO / "inputs" / "in.pour").read_text()
    for big, small in (("-10 10 -10 10 -0.5 16", "-3 3 -3 3 -0.5 6"),
                       ("-9.0 9.0 -9.0 9.0 10.0 15.0", "-2.5 2.5 -2.5 2.5 0.5 5.5"),
                       ("pour 3000 1 300719 vol 0.13 50", "pour 150 1 300719 vol 0.4 10")):
        assert big in text
        text = text.replace(big, small)
    return text


def _final_state(nthreads, monkeypatch):
    monkeypatch.setattr(jit, "MIN_THREADED_ATOMS", 0)   # every pass threaded
    before = jit.threads()
    jit.use_threads(nthreads)
    try:
        instance = lammps(cmdargs=["-log", "none", "-screen", "none", "-var", "steps", "1500"])
        instance.commands_string(_small_pour())
        atoms = instance.lmp.system.atoms
        state = [getattr(atoms, name).copy() for name in ("x", "v", "omega", "f", "torque")]
        instance.close()
    finally:
        jit.use_threads(before)
    return state


def test_atom_passes_and_pair_sums_are_the_same_bits_on_two_threads(monkeypatch):
    """nve/sphere, the fused gravity and wall sweep, the pair compaction and the row sums in
    parallel give the serial passes' bits (grains poured onto the wall, touching)."""
    if jit.pool_size() < 2:
        pytest.skip("one core")
    serial = _final_state(1, monkeypatch)
    threaded = _final_state(2, monkeypatch)
    assert len(serial[0]) > 20 and np.any(serial[3] != 0.0)
    for a, b in zip(serial, threaded):
        assert np.array_equal(a, b)
