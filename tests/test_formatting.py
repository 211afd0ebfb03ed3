"""pylmp.formatting against the C library it stands in for: every printf conversion LAMMPS uses,
over a table of values (nan and -nan, infinities, signed zeros, the extremes of the double range,
rounding ties, %g's switch between fixed and exponent forms), compared with glibc's snprintf
called through ctypes; the {fmt} forms against the text {fmt} is documented to print, and then
against LAMMPS itself (its messages and the text of nan/inf in thermo, print and variables)."""

from __future__ import annotations

import ctypes
import ctypes.util
import math
import re
import struct

import numpy as np
import pytest

from pylmp.errors import LammpsError
from pylmp.formatting import (
    c_format,
    equal_text,
    fmt,
    fmt8,
    fmt_general,
    immediate_text,
    line_format,
    printf,
    printf_one,
    single_value_format,
    variable_format_text,
)

_LIBC = ctypes.CDLL(ctypes.util.find_library("c"))
_LIBC.snprintf.restype = ctypes.c_int


def snprintf(fmt: str, *values) -> str:
    """glibc's snprintf: doubles as double, Python ints as long long (formats say ``ll``)."""
    args = [ctypes.c_double(v) if isinstance(v, float) else ctypes.c_longlong(v) for v in values]
    size = 1 << 14
    buf = ctypes.create_string_buffer(size)
    n = _LIBC.snprintf(buf, size, fmt.encode(), *args)
    assert 0 <= n < size
    return buf.value.decode()


NAN = math.nan
MINUS_NAN = -math.nan            # sign bit set: the NaN an invalid x86 operation gives
assert struct.pack("<d", MINUS_NAN)[-1] & 0x80 and not struct.pack("<d", NAN)[-1] & 0x80

DOUBLES = [
    NAN, MINUS_NAN, math.inf, -math.inf, 0.0, -0.0, 1.0, -1.0,
    1e300, -1e300, 1.7976931348623157e308, 1e-300, 2.2250738585072014e-308, 5e-324, -5e-324,
    0.5, 1.5, 2.5, -2.5, 0.125, 0.375, 1.0 / 3.0, -2.0 / 3.0, 0.1, 0.30000000000000004,
    9.9999995, 99999.95, 999999.4, 123456789.123456789, 1e15, 1e16, 1e17, 1e21, 1e22,
    1e-4, 1e-5, 0.00012345, 100000.0, 1e6, 123456.5, 1234567.0, 6.02214076e23,
]

FLOAT_FORMATS = [
    "%f", "%F", "%e", "%E", "%g", "%G", "%lf", "%lg",
    "%.0f", "%#.0f", "%.0e", "%#.0e", "%.0g", "%.1g", "%.3g", "%#.3g", "%.6g", "%.8g",
    "%.15g", "%.16g", "%.17g", "%.20g", "%.40g", "%.300f", "%.60e",
    "%10.3f", "%-10.3f", "%010.3f", "%-010.3f", "%+f", "% f", "%+ f", "%+010.2E", "% 010.4G",
    "%14.4f", "%-14.8g", "% -14.8g", "%12.8g", "%+.3e", "%-+8.2g", "%#14.4e",
    "%5000.3g", "%.f", "%.e",
    # text around the conversion, as thermo and dump formats have it
    "Step = %14.4f ", "[%g%%]", "%.5f %%",
]


@pytest.mark.parametrize("fmt_text", FLOAT_FORMATS)
def test_floating_conversions_print_as_glibc(fmt_text):
    for value in DOUBLES:
        assert printf(fmt_text, value) == snprintf(fmt_text, value), (fmt_text, value)


def test_alternate_g_keeps_the_point_and_zeros_as_glibc():
    # %#g: trailing zeros and the point stay (no value here rounds up to a new power of ten,
    # where glibc 2.x prints "1.e+06" for 999999.5 and Python "1.00000e+06")
    for value in (0.0, 1.0, 0.5, 123.0, 1e-5, 1e20, 2.0 / 3.0, NAN, MINUS_NAN, -math.inf):
        for fmt_text in ("%#g", "%#.3g", "%#.0g", "%#12.1G"):
            assert printf(fmt_text, value) == snprintf(fmt_text, value), (fmt_text, value)


def test_nonfinite_forms_are_glibcs():
    """The rule written out: the sign bit decides '-', else + or space; upper case for E F G;
    space padding even with the 0 flag; left-justified with '-'."""
    assert printf("%g", MINUS_NAN) == "-nan"
    assert printf("%g", NAN) == "nan"
    assert printf("%G", MINUS_NAN) == "-NAN"
    assert printf("%+F", math.inf) == "+INF"
    assert printf("% e", NAN) == " nan"
    assert printf("%010.3f", -math.inf) == "      -inf"
    assert printf("%-8.2g|", MINUS_NAN) == "-nan    |"
    assert equal_text(MINUS_NAN) == "-nan"
    assert equal_text(math.inf) == "inf"


INTEGERS = [0, 1, -1, 7, 42, -42, 255, 2**31 - 1, -(2**31), 2**40, -(2**40), 2**63 - 1]
INT_FORMATS = ["%lld", "%lli", "%5lld", "%-5lld|", "%05lld", "%+lld", "% lld", "%+05lld",
               "%.3lld", "%05.3lld", "%-8.4lld|", "%.0lld", "%+.0lld", "% 5.0lld", "%.lld",
               "%10lld ", "%14lld", "%-+6lld|"]
UNSIGNED_FORMATS = ["%llu", "%llx", "%llX", "%llo", "%08llx", "%.0llx", "%#llx", "%#10llX"]


@pytest.mark.parametrize("fmt_text", INT_FORMATS)
def test_signed_integer_conversions_print_as_glibc(fmt_text):
    for value in INTEGERS:
        assert printf(fmt_text, value) == snprintf(fmt_text, value), (fmt_text, value)


@pytest.mark.parametrize("fmt_text", UNSIGNED_FORMATS)
def test_unsigned_conversions_of_non_negative_values_print_as_glibc(fmt_text):
    for value in (v for v in INTEGERS if v >= 0):
        if "#" in fmt_text and value == 0:
            continue   # glibc: "0"; the '#' forms are refused below for that reason
        assert printf(fmt_text.replace("#", ""), value) == snprintf(
            fmt_text.replace("#", ""), value), (fmt_text, value)


def test_plain_int_conversions_as_thermo_uses_them():
    for value in (0, 5, -5, 123456789, 2**31 - 1):
        for fmt_text in ("%d", "%10d ", "%14d", "%i", "%8d"):
            buf = ctypes.create_string_buffer(256)
            _LIBC.snprintf(buf, 256, fmt_text.encode(), ctypes.c_int(value))
            assert printf(fmt_text, value) == buf.value.decode()


def test_several_conversions_and_extra_values():
    text = "%d %d %g %g %g"
    values = (3, 1, MINUS_NAN, 0.5, math.inf)
    assert printf(text, *values) == snprintf("%lld %lld %g %g %g", *values)
    assert printf("%d %g", 1, 2.5, 99) == "1 2.5"   # C ignores values beyond the conversions
    with pytest.raises(LammpsError):
        printf("%d %g", 1)


@pytest.mark.parametrize("bad", ["%*d", "%.*f", "%a", "%n", "%p", "%#o", "%#x", "%q", "50%"])
def test_conversions_c_would_print_otherwise_are_refused(bad):
    with pytest.raises(LammpsError, match="Unsupported conversion"):
        c_format(bad)


def test_single_value_formats():
    assert printf_one("% -14.8g ", 1.5) == " 1.5           "
    assert printf_one("no conversion ", 1.5) == "no conversion "
    with pytest.raises(LammpsError, match="more than one conversion"):
        single_value_format("%g %g")


def test_dump_lines_in_bulk_and_with_nonfinite_values():
    formats = ["%d", "%d", "%g", "%20.12e", "%g"]
    ids = np.array([1, 2, 3], dtype=np.int64)
    types = np.array([1, 1, 2], dtype=np.int32)
    x = np.array([0.5, MINUS_NAN, 1e-300])
    y = np.array([1.0 / 3.0, 2.0, math.inf])
    z = np.array([-0.0, NAN, 1e300])
    columns = [ids, types, x, y, z]
    want = "".join(snprintf("%lld %lld %g %20.12e %g\n", int(ids[i]), int(types[i]),
                            float(x[i]), float(y[i]), float(z[i])) for i in range(3))
    assert line_format(formats).rows(columns) == want
    finite = [c[:1] for c in columns]
    assert line_format(formats).rows(finite) == want.splitlines(keepends=True)[0]
    # a column format without a conversion prints its text and uses up its value
    assert line_format(["%d", "x", "%g"]).rows([ids[:1], x[:1], y[:1]]) == \
        "1 x 0.333333\n"
    # one user line format for the whole line (dump_modify format line): extra columns ignored
    assert c_format("%d:%.3f\n").rows([ids, y, x]) == "1:0.333\n2:2.000\n3:inf\n"


def test_integer_precision_zero_in_bulk():
    zero_one = np.array([0, 1, 0])
    assert line_format(["%.0d", "%3.0d|"]).rows([zero_one, zero_one]) == \
        "".join(snprintf("%.0lld %3.0lld|\n", int(v), int(v)) for v in zero_one)


def test_variable_text():
    """$x of an equal-style variable (%.15g), $(expr) (%.20g, 255 characters at most), $(expr:fmt)
    and format-style variables, whose bad formats LAMMPS reports one way."""
    for value in DOUBLES:
        assert equal_text(value) == snprintf("%.15g", value)
        assert immediate_text(value, None) == snprintf("%.20g", value)
        assert immediate_text(value, "%10.3f") == snprintf("%10.3f", value)[:255]
        assert variable_format_text("%010.4e", value) == snprintf("%010.4e", value)
    assert len(immediate_text(1e300, "%.300f")) == 255
    for bad in ("%d %d", "%a", "%.3f%"):
        with pytest.raises(LammpsError, match="^Incorrect conversion in format string$"):
            variable_format_text(bad, 1.0)


# {fmt}'s "{}": the shortest text that reads back to the double, fixed notation for decimal
# exponents -4..15 and exponent notation (at least two exponent digits) outside; no ".0"
FMT_DEFAULT = [
    (0.0, "0"), (-0.0, "-0"), (1.0, "1"), (-2.0, "-2"), (0.1, "0.1"), (2.5, "2.5"),
    (0.30000000000000004, "0.30000000000000004"), (1.0 / 3.0, "0.3333333333333333"),
    (1e-4, "0.0001"), (1e-5, "1e-05"), (1.5e-7, "1.5e-07"), (123456789.0, "123456789"),
    (1e15, "1000000000000000"), (1e16, "1e+16"), (1.5e16, "1.5e+16"), (1e22, "1e+22"),
    (1e300, "1e+300"), (5e-324, "5e-324"), (1.7976931348623157e308, "1.7976931348623157e+308"),
    (NAN, "nan"), (MINUS_NAN, "-nan"), (math.inf, "inf"), (-math.inf, "-inf"),
]


@pytest.mark.parametrize(("value", "text"), FMT_DEFAULT)
def test_fmt_default(value, text):
    assert fmt(value) == text
    assert fmt(np.float64(value)) == text


def test_fmt_general_is_printf_g_with_fmt_nonfinite():
    for value in DOUBLES:
        if math.isfinite(value):
            assert fmt8(value) == snprintf("%.8g", value)
            assert fmt_general(value, 16) == snprintf("%.16g", value)
    assert fmt8(MINUS_NAN) == "-nan" and fmt8(NAN) == "nan" and fmt8(-math.inf) == "-inf"


# -- against LAMMPS itself -------------------------------------------------------------------

_NONFINITE_DECK = """atom_style sphere
units lj
region b block -1e-05 1.23456789123 -0.333333333333 0.5 0 1
create_box 1 b
variable big equal 1e308*10
variable nb equal -1e308*10
variable n equal 1e308*10-1e308*10
variable pn equal -(1e308*10-1e308*10)
thermo_style custom step v_big v_nb v_n v_pn
run 0
thermo_modify format float %010.3f
timestep 0.30000000000000004
run 0
thermo_modify format float "%+-12.3E|" format int "%+.0d"
timestep 1e-5
run 0
thermo_style multi
timestep 1e16
run 0
print "A $(1e308*10-1e308*10) B $(-(1e308*10-1e308*10)) C ${n} D ${pn} E ${big} F ${nb}"
print "G $(1e308*10-1e308*10:%10.3f) H $(1e308*10:%010.3f) I $(-1e308*10:% 10.3G)"
variable fm format n %010.4f
variable fp format pn %10.4e
variable fb format nb %.3E
print "J ${fm}|${fp}|${fb}"
"""

_KEPT = re.compile(r"^(?!.*CPU)\s*(Step|\d|\+|[A-J] |Created|  Time step|-+ Step|TotEng|PotEng|E_)")


def _printed(text: str) -> list[str]:
    return [line for line in text.splitlines() if _KEPT.match(line)]


@pytest.mark.lammps
def test_nonfinite_text_and_fmt_numbers_agree_with_lammps(lammps, pylmp):
    """thermo (default, user float/int formats, multi), print of $x and $(expr[:fmt]), format
    variables: nan/-nan/inf/-inf as LAMMPS prints them; the box extents ({:.8}) and the time
    step of the run banner ({}) as LAMMPS prints them."""
    ref, ours = lammps(_NONFINITE_DECK), pylmp(_NONFINITE_DECK)
    assert ref.returncode == 0, ref.stdout[-2000:]
    assert ours.returncode == 0, ours.stdout[-2000:]
    want = _printed(ref.stdout)
    assert any("-nan" in line for line in want) and any("Time step" in line for line in want)
    assert _printed(ours.stdout) == want
