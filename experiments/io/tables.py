"""Raw data as a table file: CSV, or Parquet when the name ends in ``.parquet`` (pyarrow).

:func:`table_format` checks a file name before any work (the suffix, and pyarrow for
Parquet); :func:`write_columns` writes named columns of equal length atomically
(:func:`experiments.io.files.atomic_write`), in the order given.
"""

from __future__ import annotations

import csv
import importlib.util
from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np

from experiments.io.files import atomic_write

__all__ = ["TABLE_FORMATS", "table_format", "write_columns"]

TABLE_FORMATS = {".csv": "CSV", ".parquet": "Parquet, with pyarrow: the parquet extra"}
"""The table files written, by suffix."""


def table_format(path: str | Path) -> str:
    """The format of a table file from its suffix (``"csv"`` or ``"parquet"``).

    Parameters
    ----------
    path : str or Path
        The file name.

    Returns
    -------
    str

    Raises
    ------
    ValueError
        Another suffix, or ``.parquet`` without pyarrow installed.
    """
    suffix = Path(path).suffix.lower()
    if suffix not in TABLE_FORMATS:
        raise ValueError(f"{path}: the table's format comes from its suffix: "
                         + ", ".join(f"{k} ({v})" for k, v in TABLE_FORMATS.items()))
    if suffix == ".parquet" and importlib.util.find_spec("pyarrow") is None:
        raise ValueError(f"{path}: Parquet needs pyarrow (pip install "
                         "'dubins-defense[parquet]'); or write .csv")
    return suffix[1:]


def write_columns(path: str | Path, columns: Mapping[str, Sequence | np.ndarray]) -> Path:
    """Write the columns (name -> values, all of one length) as a table file.

    Parameters
    ----------
    path : str or Path
        ``.csv`` or ``.parquet`` (:func:`table_format`).
    columns : mapping of str to sequence
        The columns in order; numbers are written with full precision (``repr``).

    Returns
    -------
    Path
        ``path``.
    """
    fmt = table_format(path)
    names = list(columns)
    lengths = {len(v) for v in columns.values()}
    if len(lengths) > 1:
        raise ValueError(f"columns of different lengths {sorted(lengths)}")
    if fmt == "parquet":
        import pyarrow as pa  # optional dependency (the parquet extra), checked above
        import pyarrow.parquet as pq  # optional, as above

        table = pa.table({k: np.asarray(v) for k, v in columns.items()})
        return atomic_write(path, lambda tmp: pq.write_table(table, tmp))

    def write(tmp: Path) -> None:
        cols = [np.asarray(columns[k]).tolist() for k in names]
        with open(tmp, "w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(names)
            w.writerows(zip(*cols, strict=True))

    return atomic_write(path, write)
