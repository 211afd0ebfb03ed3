"""Text tables of numbers at compiled speed, numba only: integers in decimal, doubles in
their shortest round-trip digits (Python's repr, which {fmt}'s ``{}`` in LAMMPS's
write_data prints alike, less repr's trailing ``.0``) and doubles as C's ``%g`` prints them
(the dumps' default).

``%g`` rounds the exact double to six significant digits. The shortest digits rounded to six
give the same, except where they are seven digits ending in 5 (a tie between the two
six-digit neighbours that only the exact value breaks): ``general_ties`` finds those, and
the caller formats them itself. (Any decimal between the double and its shortest digits would
itself read back as the double, so with eight or more shortest digits no rounding boundary
lies between them, and with seven the shortest is the nearest such decimal; with six or
fewer, the double is far nearer to them than to any rounding boundary: not so for the
subnormals, which the caller formats too.)

The shortest digits come from the Ryu algorithm (Ulf Adams, "Ryu: fast float-to-string
conversion", PLDI 2018): the interval of decimals that read back as the double is scaled by
a 125-bit power of five and the shortest decimal inside it, the nearest to the double, kept
(the double's own boundaries count when its mantissa is even, as round-half-even reading
gives). The tables are computed here with Python's integers, from their definition."""

from __future__ import annotations

import numpy as np

from .jit import kernel

POW5_INV_BITCOUNT = 125
POW5_BITCOUNT = 125
MANTISSA_BITS = 52
BIAS = 1023


def _tables():
    inv = np.zeros((342, 2), np.uint64)
    for i in range(342):
        power = 5 ** i
        value = (1 << (power.bit_length() - 1 + POW5_INV_BITCOUNT)) // power + 1
        inv[i] = (value & 0xFFFFFFFFFFFFFFFF, value >> 64)
    pos = np.zeros((326, 2), np.uint64)
    for i in range(326):
        power = 5 ** i
        shift = power.bit_length() - POW5_BITCOUNT
        value = power >> shift if shift >= 0 else power << -shift
        pos[i] = (value & 0xFFFFFFFFFFFFFFFF, value >> 64)
    return inv, pos


POW5_INV_SPLIT, POW5_SPLIT = _tables()
U32 = np.uint64(0xFFFFFFFF)
# the longest text of one value: "-2.2250738585072014e-308", "-9223372036854775808"
MAX_WIDTH = 24
GENERAL_DIGITS = 6   # %g's precision


@kernel
def _umul128(a, b):
    """(high, low) 64-bit halves of the 128-bit product of two uint64."""
    a_lo = a & U32
    a_hi = a >> np.uint64(32)
    b_lo = b & U32
    b_hi = b >> np.uint64(32)
    b00 = a_lo * b_lo
    b01 = a_lo * b_hi
    b10 = a_hi * b_lo
    b11 = a_hi * b_hi
    mid1 = b10 + (b00 >> np.uint64(32))
    mid2 = b01 + (mid1 & U32)
    high = b11 + (mid1 >> np.uint64(32)) + (mid2 >> np.uint64(32))
    low = (mid2 << np.uint64(32)) | (b00 & U32)
    return high, low


@kernel
def _mul_shift(m, mul_lo, mul_hi, j):
    """(m * mul) >> j for the 128-bit mul and j >= 64 (the result fits 64 bits)."""
    high0, _ = _umul128(m, mul_lo)
    high2, low2 = _umul128(m, mul_hi)
    low = low2 + high0
    high = high2 + np.uint64(1 if low < low2 else 0)
    s = j - 64
    if s == 0:
        return low
    if s < 64:
        return (high << np.uint64(64 - s)) | (low >> np.uint64(s))
    return high >> np.uint64(s - 64)


@kernel
def _pow5_factor(value):
    count = 0
    five = np.uint64(5)
    while value % five == np.uint64(0):
        value //= five
        count += 1
    return count


@kernel
def _log10_pow2(e):
    return (e * 78913) >> 18


@kernel
def _log10_pow5(e):
    return (e * 732923) >> 20


@kernel
def _pow5_bits(e):
    return ((e * 1217359) >> 19) + 1


@kernel
def shortest(bits):
    """(digits, exponent) of a finite nonzero double's bits: the shortest decimal that
    reads back as the double, digits * 10**exponent."""
    mantissa = bits & np.uint64((1 << MANTISSA_BITS) - 1)
    biased = np.int64((bits >> np.uint64(MANTISSA_BITS)) & np.uint64(0x7FF))
    if biased == 0:
        e2 = 1 - BIAS - MANTISSA_BITS - 2
        m2 = mantissa
    else:
        e2 = biased - BIAS - MANTISSA_BITS - 2
        m2 = np.uint64(1 << MANTISSA_BITS) | mantissa
    accept_bounds = (m2 & np.uint64(1)) == np.uint64(0)
    mv = np.uint64(4) * m2
    mm_shift = np.uint64(1 if (mantissa != np.uint64(0) or biased <= 1) else 0)
    vm_trailing = False
    vr_trailing = False
    if e2 >= 0:
        q = _log10_pow2(e2) - (1 if e2 > 3 else 0)
        e10 = q
        shift = -e2 + q + POW5_INV_BITCOUNT + _pow5_bits(q) - 1
        lo = POW5_INV_SPLIT[q, 0]
        hi = POW5_INV_SPLIT[q, 1]
    else:
        q = _log10_pow5(-e2) - (1 if -e2 > 1 else 0)
        e10 = q + e2
        i = -e2 - q
        shift = q - (_pow5_bits(i) - POW5_BITCOUNT)
        lo = POW5_SPLIT[i, 0]
        hi = POW5_SPLIT[i, 1]
    vr = _mul_shift(mv, lo, hi, shift)
    vp = _mul_shift(mv + np.uint64(2), lo, hi, shift)
    vm = _mul_shift(mv - np.uint64(1) - mm_shift, lo, hi, shift)
    # whether the interval's ends or its middle are exact decimals at this scale
    if e2 >= 0:
        if q <= 21:
            if mv % np.uint64(5) == np.uint64(0):
                vr_trailing = _pow5_factor(mv) >= q
            elif accept_bounds:
                vm_trailing = _pow5_factor(mv - np.uint64(1) - mm_shift) >= q
            elif _pow5_factor(mv + np.uint64(2)) >= q:
                vp -= np.uint64(1)
    elif q <= 1:
        vr_trailing = True
        if accept_bounds:
            vm_trailing = mm_shift == np.uint64(1)
        else:
            vp -= np.uint64(1)
    elif q < 63:
        vr_trailing = (mv & ((np.uint64(1) << np.uint64(q)) - np.uint64(1))) == np.uint64(0)
    removed = 0
    last = np.uint64(0)
    ten = np.uint64(10)
    zero = np.uint64(0)
    if vm_trailing or vr_trailing:
        # drop digits while the interval holds a shorter decimal, then (an exact lower end)
        # while the lower end's digits are zeros; once vp // 10 == vm // 10 it stays so
        while True:
            if vp // ten > vm // ten:
                vm_trailing = vm_trailing and vm % ten == zero
            elif not (vm_trailing and vm % ten == zero):
                break
            vr_trailing = vr_trailing and last == zero
            last = vr % ten
            vr //= ten
            vp //= ten
            vm //= ten
            removed += 1
        if vr_trailing and last == np.uint64(5) and vr % np.uint64(2) == zero:
            last = np.uint64(4)   # exactly halfway: round to even
        up = (vr == vm and (not accept_bounds or not vm_trailing)) or last >= np.uint64(5)
    else:
        round_up = False
        while vp // ten > vm // ten:
            round_up = vr % ten >= np.uint64(5)
            vr //= ten
            vp //= ten
            vm //= ten
            removed += 1
        up = vr == vm or round_up
    return vr + np.uint64(1 if up else 0), e10 + removed


@kernel
def _digits(value, scratch):
    """value's decimal digits into scratch (most significant first); returns their count."""
    n = 0
    ten = np.uint64(10)
    while True:
        scratch[n] = np.uint8(48 + np.int64(value % ten))
        value //= ten
        n += 1
        if value == np.uint64(0):
            break
    for a in range(n // 2):
        t = scratch[a]
        scratch[a] = scratch[n - 1 - a]
        scratch[n - 1 - a] = t
    return n


@kernel
def write_int(out, pos, value, scratch):
    """value in decimal at out[pos:]; returns the position after it."""
    if value < 0:
        out[pos] = 45
        pos += 1
        magnitude = np.uint64(-(value + 1)) + np.uint64(1)
    else:
        magnitude = np.uint64(value)
    n = _digits(magnitude, scratch)
    for a in range(n):
        out[pos + a] = scratch[a]
    return pos + n


@kernel
def _write_digits(out, pos, scratch, n, point, limit):
    """The n digits in scratch with value 0.d1d2...dn * 10**point: positional while
    -4 < point <= limit (no trailing point), else d1.d2...e+XX; returns the end."""
    if point <= -4 or point > limit:
        out[pos] = scratch[0]
        pos += 1
        if n > 1:
            out[pos] = 46
            pos += 1
            for a in range(1, n):
                out[pos] = scratch[a]
                pos += 1
        out[pos] = 101
        e = point - 1
        out[pos + 1] = 45 if e < 0 else 43
        pos += 2
        e = -e if e < 0 else e
        if e < 10:
            out[pos] = 48
            pos += 1
        return write_int(out, pos, e, scratch[n:])
    if point <= 0:
        out[pos] = 48
        out[pos + 1] = 46
        pos += 2
        for _ in range(-point):
            out[pos] = 48
            pos += 1
        for a in range(n):
            out[pos] = scratch[a]
            pos += 1
        return pos
    for a in range(n):
        if a == point:
            out[pos] = 46
            pos += 1
        out[pos] = scratch[a]
        pos += 1
    for _ in range(point - n):
        out[pos] = 48
        pos += 1
    return pos


@kernel
def _signed_zero(out, pos, bits):
    """The sign of a double; (position after it, whether the double is zero: written)."""
    if bits >> np.uint64(63):
        out[pos] = 45
        pos += 1
    if bits & np.uint64(0x7FFFFFFFFFFFFFFF) == np.uint64(0):
        out[pos] = 48
        return pos + 1, True
    return pos, False


@kernel
def write_shortest(out, pos, bits, scratch):
    """A finite double (its bits) as Python's repr writes it, less a trailing ``.0``
    (integral values in positional form); returns the position after it."""
    pos, zero = _signed_zero(out, pos, bits)
    if zero:
        return pos
    digits, exponent = shortest(bits)
    n = _digits(digits, scratch)
    return _write_digits(out, pos, scratch, n, n + exponent, 16)


@kernel
def write_general(out, pos, bits, scratch):
    """A finite double (its bits) as C's %g (six significant digits, trailing zeros
    dropped), unless general_ties flags it; returns the position after it."""
    pos, zero = _signed_zero(out, pos, bits)
    if zero:
        return pos
    digits, exponent = shortest(bits)
    n = _digits(digits, scratch)
    point = n + exponent
    if n > GENERAL_DIGITS:
        up = scratch[GENERAL_DIGITS] >= 53   # '5' (with more digits after it: above half)
        n = GENERAL_DIGITS
        if up:
            a = n - 1
            while a >= 0 and scratch[a] == 57:
                scratch[a] = 48
                a -= 1
            if a < 0:   # 999999.5 -> 1000000: one more digit before the point
                scratch[0] = 49
                point += 1
            else:
                scratch[a] += 1
    while n > 1 and scratch[n - 1] == 48:
        n -= 1
    return _write_digits(out, pos, scratch, n, point, GENERAL_DIGITS)


@kernel
def general_ties(bits):
    """The entries whose shortest digits are seven ending in 5 (see the module's note), and
    the subnormals (too few bits for the shortest digits to be %g's)."""
    out = np.zeros(bits.shape[0], np.bool_)
    for k in range(bits.shape[0]):
        b = bits[k]
        if b & np.uint64(0x7FF0000000000000) == np.uint64(0):
            out[k] = b & np.uint64(0x7FFFFFFFFFFFFFFF) != np.uint64(0)
            continue
        digits, _ = shortest(b)
        out[k] = (digits >= np.uint64(1000000) and digits < np.uint64(10000000)
                  and digits % np.uint64(10) == np.uint64(5))
    return out


@kernel
def table(ints, floats, texts, text_bytes, text_first, kinds, slots):
    """One line per row: column c is ints[row, slots[c]] (kind 0), the shortest form of the
    double whose bits are floats[row, slots[c]] (kind 1, uint64), the pre-formatted text
    number texts[row, slots[c]] (kind 2: text_bytes[text_first[t]:text_first[t + 1]]), or
    %g of floats[row, slots[c] & 0xFFFF] unless texts[row, slots[c] >> 16] names a text
    (kind 3), separated by spaces. Returns the text as bytes (uint8)."""
    nrows = max(ints.shape[0], floats.shape[0], texts.shape[0])
    width = 0
    for c in range(kinds.shape[0]):
        if kinds[c] >= 2:
            longest = MAX_WIDTH if kinds[c] == 3 else 0
            for t in range(text_first.shape[0] - 1):
                longest = max(longest, text_first[t + 1] - text_first[t])
            width += longest + 1
        else:
            width += MAX_WIDTH + 1
    out = np.empty(nrows * width, np.uint8)
    scratch = np.empty(64, np.uint8)
    pos = 0
    for row in range(nrows):
        for c in range(kinds.shape[0]):
            if c:
                out[pos] = 32
                pos += 1
            kind = kinds[c]
            if kind == 0:
                pos = write_int(out, pos, ints[row, slots[c]], scratch)
            elif kind == 1:
                pos = write_shortest(out, pos, floats[row, slots[c]], scratch)
            elif kind == 3 and texts[row, slots[c] >> 16] < 0:
                pos = write_general(out, pos, floats[row, slots[c] & 0xFFFF], scratch)
            else:
                t = texts[row, slots[c] >> 16 if kind == 3 else slots[c]]
                for b in range(text_first[t], text_first[t + 1]):
                    out[pos] = text_bytes[b]
                    pos += 1
        out[pos] = 10
        pos += 1
    return out[:pos]
