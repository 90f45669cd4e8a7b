"""The columnar log: rows appended as tuples (the per-tick path) give the same columns
as rows appended by name, in order, across batches and growth."""

import numpy as np
import pytest

from sumo_apf import recorder
from sumo_apf.recorder import ColumnLog

COLUMNS = {"t": float, "lane": np.int64, "mode": object, "ok": bool}


def _rows(n: int) -> list[tuple]:
    return [(0.02 * i, i % 3, ("keep", "change")[i % 2], i % 5 == 0) for i in range(n)]


def test_append_row_gives_the_columns_append_gives(monkeypatch):
    monkeypatch.setattr(recorder, "_PENDING_ROWS", 7)  # several batches
    monkeypatch.setattr(recorder, "_INITIAL_CAPACITY", 5)  # and growth
    by_name, by_row = ColumnLog(COLUMNS), ColumnLog(COLUMNS)
    rows = _rows(40)
    for i, row in enumerate(rows):
        by_name.append(**dict(zip(COLUMNS, row, strict=True)))
        by_row.append_row(row)
        if i == 20:  # a read in between flushes what is pending
            assert len(by_row) == 21
            np.testing.assert_array_equal(by_row.column("t"), by_name.column("t"))
    assert len(by_row) == len(by_name) == 40
    for name in COLUMNS:
        np.testing.assert_array_equal(by_row.column(name), by_name.column(name))
        assert by_row.column(name).dtype == by_name.column(name).dtype
    assert by_row.frame().equals(by_name.frame())


def test_row_order_is_checked():
    log = ColumnLog(COLUMNS)
    log.check_order(tuple(COLUMNS))
    with pytest.raises(ValueError):
        log.check_order(("t", "mode", "lane", "ok"))
