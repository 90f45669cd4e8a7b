"""Columnar run logs and atomic output files.

Columns live in preallocated numpy arrays that double when full, so a tick costs a
few array stores, not a dict per row. Every output file is written under a temporary
name and renamed into place; ``summary.json`` is written last, so a folder without
it (or whose summary says ``"status": "incomplete"``) never looks like a finished run.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import pyarrow as pa

from sumo_apf.errors import InputError

# Arrow's own allocator keeps freed buffers for reuse: a batch worker writing parquet
# for hundreds of runs grew ~4 MB per run with it, ~1 MB with the system allocator.
pa.set_memory_pool(pa.system_memory_pool())

_INITIAL_CAPACITY = 4096
_PENDING_ROWS = 1024  # rows held as tuples before they are written into the columns


class ColumnLog:
    """Named columns of equal length; ``dtype`` object for strings.

    ``append_row`` (the per-tick path) keeps a row as a tuple and writes a batch of them
    into the columns at once: one slice store per column and batch instead of one store
    per value and row.
    """

    def __init__(self, columns: dict[str, Any]) -> None:
        self._dtypes = dict(columns)
        self._data = {name: np.empty(_INITIAL_CAPACITY, dtype=dt) for name, dt in columns.items()}
        self._n = 0
        self._pending: list[tuple] = []

    def __len__(self) -> int:
        return self._n + len(self._pending)

    def check_order(self, names: tuple[str, ...]) -> None:
        """Refuse a row layout that is not this log's columns, in order."""
        if tuple(names) != tuple(self._data):
            raise ValueError(f"row columns {names} differ from the log's {tuple(self._data)}")

    def append_row(self, values: tuple) -> None:
        """One row as a tuple in the columns' order (see ``check_order``)."""
        pending = self._pending
        pending.append(values)
        if len(pending) >= _PENDING_ROWS:
            self._flush()

    def _flush(self) -> None:
        rows = self._pending
        if not rows:
            return
        n = len(rows)
        self._reserve_columns(n)
        i = self._n
        for arr, values in zip(self._data.values(), zip(*rows, strict=True), strict=True):
            arr[i : i + n] = values
        self._n += n
        rows.clear()

    def _reserve(self, extra: int) -> None:
        self._flush()  # rows keep their order
        self._reserve_columns(extra)

    def _reserve_columns(self, extra: int) -> None:
        capacity = len(next(iter(self._data.values())))
        if self._n + extra <= capacity:
            return
        new_cap = max(2 * capacity, self._n + extra)
        for name, arr in self._data.items():
            grown = np.empty(new_cap, dtype=arr.dtype)
            grown[: self._n] = arr[: self._n]
            self._data[name] = grown

    def append(self, **row: Any) -> None:
        """One row; every column must be given."""
        self._reserve(1)
        i = self._n
        for name, arr in self._data.items():
            arr[i] = row[name]
        self._n += 1

    def extend(self, **columns: Any) -> None:
        """Several rows at once; each value an array (or a scalar broadcast to the rows)."""
        n = 0  # the longest array's length; arrays read directly (np.size / np.ndim's
        for v in columns.values():  # wrappers cost more than the stores on a tick's rows)
            if isinstance(v, np.ndarray):
                if v.ndim > 0:
                    n = max(n, v.size)
            elif np.ndim(v) > 0:
                n = max(n, np.size(v))
        if n == 0:
            return
        self._reserve(n)
        for name, arr in self._data.items():
            arr[self._n : self._n + n] = columns[name]
        self._n += n

    def column(self, name: str) -> np.ndarray:
        self._flush()
        return self._data[name][: self._n]

    def frame(self) -> pd.DataFrame:
        self._flush()
        cols = {}
        for name, arr in self._data.items():
            values = arr[: self._n]
            cols[name] = pd.Categorical(values) if arr.dtype == object else values
        return pd.DataFrame(cols)


def prepare_out_dir(out_dir: Path) -> None:
    """Create the run folder and drop a stale summary so the folder never looks complete."""
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
        probe = out_dir / ".write-test"
        probe.write_text("")
        probe.unlink()
        (out_dir / "summary.json").unlink(missing_ok=True)
    except OSError as exc:
        raise InputError(f"{out_dir}: output folder cannot be written ({exc.strerror})") from exc




def _atomic(path: Path, write) -> None:
    tmp = path.with_name(f".{path.name}.tmp")
    write(tmp)
    os.replace(tmp, path)


def write_parquet(path: Path, frame: pd.DataFrame) -> None:
    _atomic(path, lambda p: frame.to_parquet(p, index=False))


def write_json(path: Path, data: dict) -> None:
    def dump(p: Path) -> None:
        with open(p, "w") as fh:
            json.dump(data, fh, indent=2, sort_keys=False, default=_json_default)
            fh.write("\n")

    _atomic(path, dump)


def _json_default(obj: Any) -> Any:
    if isinstance(obj, np.generic):
        return obj.item()
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    if isinstance(obj, Path):
        return str(obj)
    raise TypeError(f"cannot serialise {type(obj).__name__}")


def _shared_type(t: pa.DataType) -> pa.DataType:
    """A column type every vehicle's frame can be cast to: one dictionary index width;
    a column with no value yet (all None: null type) holds strings in later frames."""
    if pa.types.is_dictionary(t):
        return pa.dictionary(pa.int32(), pa.string())
    if pa.types.is_null(t) or pa.types.is_large_string(t):
        return pa.string()
    return t


class ParquetAppender:
    """Frames appended as row groups of one Parquet file, renamed into place on close.

    A run's logs reach the disk vehicle by vehicle as each is released, so a long run
    with many vehicles keeps only the vehicles it is driving in memory. String columns
    (pandas categoricals) are stored dictionary-encoded with one index width, so the
    frames of every vehicle share the first frame's schema.
    """

    def __init__(self, path: Path, empty: pd.DataFrame) -> None:
        self.path = Path(path)
        self._tmp = self.path.with_name(f".{self.path.name}.tmp")
        self._empty = empty
        self._writer = None
        self._schema: pa.Schema | None = None

    def append(self, frame: pd.DataFrame) -> None:
        if not len(frame):
            return
        table = pa.Table.from_pandas(frame, preserve_index=False)
        if self._writer is None:
            import pyarrow.parquet as pq

            self._schema = pa.schema([f.with_type(_shared_type(f.type)) for f in table.schema],
                                     metadata=table.schema.metadata)  # fmt: skip
            self._writer = pq.ParquetWriter(self._tmp, self._schema)
        self._writer.write_table(table.cast(self._schema))

    def close(self) -> None:
        """The file in place: every frame appended, or the empty frame's columns."""
        if self._writer is None:
            write_parquet(self.path, self._empty)
            return
        self._writer.close()
        self._writer = None
        os.replace(self._tmp, self.path)
