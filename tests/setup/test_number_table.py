"""pylmp.engine.float_text against Python's own formatting: the shortest round-trip digits
of any finite double (repr less its trailing ".0", as LAMMPS's {fmt} prints write_data's
values), C's %g (Python's %g is correctly rounded as glibc's is) and integers, on random
bit patterns and the awkward doubles (subnormals, powers of two and their neighbours, the
ends of the positional ranges, %g's ties and carries)."""

import re

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from pylmp.output.number_text import number_table


def expected(value: float) -> str:
    return re.sub(r"\.0$", "", repr(value))


def awkward() -> np.ndarray:
    powers = 2.0 ** np.arange(-1074, 1024)
    rng = np.random.default_rng(2026)
    return np.concatenate([
        powers, np.nextafter(powers, 0.0), np.nextafter(powers, np.inf)[:-1],
        np.array([5e-324, 2.2250738585072014e-308, 1.7976931348623157e308, 0.1, 0.3, 1e16,
                  1e15, 9999999999999998.0, 1e-4, 1e-5, 0.00012, 1e22, 1e23, 2.5, -0.0, 0.0,
                  123456789012345680.0]),
        rng.integers(0, 0x7FF0000000000000, 20000, dtype=np.int64).view(np.float64),
        rng.random(20000) * 100.0 - 50.0,
        # %g: exact ties (seven digits ending in 5), carries, the 1e-4 / 1e6 switches
        np.array([1.234375, 0.5078125, 2.5e-5, 1234565.0, 999999.5, 999999.4, 9.999995,
                  9.9999951, 0.0001, 0.000099999, 1e6, 999999.0, 123456.5, 1e-5]),
        np.round(rng.random(20000) * 1e7) / 2.0 ** rng.integers(0, 24, 20000)])


def test_awkward_doubles_and_integers_read_as_python_writes_them():
    values = awkward()
    values = np.concatenate([values, -values])
    ids = np.arange(len(values), dtype=np.int64) - len(values) // 2
    text = number_table(["%d", "%r", "%.16g", "%g"], [ids, values, values, values])
    want = [f"{i} {expected(v)} {v:.16g} {'%g' % v}"
            for i, v in zip(ids.tolist(), values.tolist())]
    assert text.split("\n") == want


@settings(max_examples=300, deadline=None)
@given(st.lists(st.floats(allow_nan=False, allow_infinity=False), min_size=1, max_size=50),
       st.integers(-2**63, 2**63 - 1))
def test_any_double(values, integer):
    column = np.array(values)
    text = number_table(["%r", "%d", "%g"],
                        [column, np.full(len(values), integer, np.int64), column])
    assert text.split("\n") == [f"{expected(v)} {integer} {'%g' % v}" for v in values]
