"""Tables of numbers as text at compiled speed (pylmp.engine.float_text), for write_data and
the dumps: one line per row, one C-like conversion per column, separated by spaces.

``%d`` integers, ``%r`` the shortest round-trip digits less a trailing ``.0`` (write_data's
{fmt} ``{}``), ``%g`` C's six significant digits (its rare exact ties formatted in Python),
and any other %-format applied in Python to each distinct value of its column (per-type
values such as diameters have few). Columns must be finite."""

from __future__ import annotations

import numpy as np

from ..engine import float_text

TABLE_ROWS = 65536   # rows per compiled pass (bounds the pass's text buffer)
INT, SHORTEST, TEXT, GENERAL = range(4)
COMPILED = {"%d": INT, "%r": SHORTEST, "%g": GENERAL}


def number_table(specs: list[str], columns: list[np.ndarray]) -> str:
    """The lines (no final newline) of the finite ``columns`` under ``specs``."""
    return number_table_bytes(specs, columns).decode("ascii")


def number_table_bytes(specs: list[str], columns: list[np.ndarray]) -> bytes:
    """number_table as ASCII bytes (what a file takes, without a decode and encode)."""
    kinds = np.array([COMPILED.get(s, TEXT) for s in specs], np.int64)
    slots = np.zeros(len(specs), np.int64)
    ints, floats, texts, pieces = [], [], [], []
    ntext = 0

    def add_texts(index: np.ndarray, strings: list[bytes]) -> int:
        nonlocal ntext
        texts.append(np.where(index < 0, -1, index + ntext))
        pieces.extend(strings)
        ntext += len(strings)
        return len(texts) - 1

    for c, (spec, column) in enumerate(zip(specs, columns)):
        if kinds[c] == INT:
            slots[c] = len(ints)
            ints.append(column)
        elif kinds[c] == SHORTEST:
            slots[c] = len(floats)
            floats.append(column)
        elif kinds[c] == GENERAL:
            column = np.asarray(column, np.float64)
            ties = np.flatnonzero(float_text.general_ties(
                np.ascontiguousarray(column).view(np.uint64)))
            index = np.full(len(column), -1, np.int64)
            index[ties] = np.arange(len(ties))
            strings = [(spec % v).encode() for v in column[ties].tolist()]
            slots[c] = len(floats) | (add_texts(index, strings) << 16)
            floats.append(column)
        else:
            # distinct bit patterns: -0.0 is not 0.0
            keys = column.view(np.uint64) if column.dtype == np.float64 else column
            keys, inverse = np.unique(keys, return_inverse=True)
            values = keys.view(np.float64) if column.dtype == np.float64 else keys
            slots[c] = add_texts(inverse.reshape(-1),
                                 [(spec % v).encode() for v in values.tolist()])
    n = len(columns[0])

    def matrix(cols, dtype):
        out = np.empty((n, max(len(cols), 1)), dtype)
        for k, col in enumerate(cols):
            out[:, k] = col
        return out if cols else out[:0]

    int_rows = matrix(ints, np.int64)
    float_rows = matrix(floats, np.float64).view(np.uint64)
    text_rows = matrix(texts, np.int64)
    text_first = np.zeros(len(pieces) + 1, np.int64)
    text_first[1:] = np.cumsum([len(b) for b in pieces])
    text_bytes = (np.frombuffer(b"".join(pieces), np.uint8) if pieces
                  else np.zeros(0, np.uint8))
    chunks = []
    for start in range(0, n, TABLE_ROWS):
        stop = min(start + TABLE_ROWS, n)
        chunks.append(float_text.table(int_rows[start:stop], float_rows[start:stop],
                                       text_rows[start:stop], text_bytes, text_first, kinds,
                                       slots).tobytes())
    return b"".join(chunks)[:-1]
