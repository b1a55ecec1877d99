"""Result tables: trajectory CSV files, sweep chunks as CSV, and the assembled CSV or Parquet table.

Floats are written with 17 significant digits (``repr`` for sweep rows), so a table read back gives the
same numbers.
"""

from __future__ import annotations

import csv
import io

import numpy as np

from .._optional import import_optional

__all__ = ["TRAJECTORY_HEADER", "trajectory_csv", "system_csv", "rows_to_csv", "read_table", "parquet_bytes",
           "require_pyarrow"]

TRAJECTORY_HEADER = "t,omega,v1,phi,x,y"


def _columns_csv(header: str, table: np.ndarray) -> str:
    buffer = io.StringIO()
    np.savetxt(buffer, table, delimiter=",", header=header, comments="", fmt="%.17g")
    return buffer.getvalue()


def trajectory_csv(trajectory) -> str:
    """A planar trajectory as CSV with the header ``t,omega,v1,phi,x,y``."""
    table = np.column_stack([trajectory.t, trajectory.omega, trajectory.v1, trajectory.phi,
                             trajectory.x, trajectory.y])
    return _columns_csv(TRAJECTORY_HEADER, table)


def system_csv(trajectory, algebra: str) -> str:
    """Columns: t, the body velocity, the position, energy, and the constraint residuals."""
    if algebra == "se2":
        names = ["omega", "v1", "v2"]
        config = ["phi", "x", "y"]
        columns = [trajectory.xi, trajectory.orientation[:, None], trajectory.position]
    else:
        names = ["omega1", "omega2", "omega3", "v1", "v2", "v3"]
        config = [f"R{i}{j}" for i in range(1, 4) for j in range(1, 4)] + ["x", "y", "z"]
        columns = [trajectory.xi, trajectory.orientation.reshape(-1, 9), trajectory.position]
    residuals = [f"residual{i + 1}" for i in range(trajectory.constraint_residual.shape[1])]
    table = np.column_stack([trajectory.t, *columns, trajectory.energy, trajectory.constraint_residual])
    return _columns_csv(",".join(["t", *names, *config, "energy", *residuals]), table)


def _format(value) -> str:
    if isinstance(value, float):
        return repr(value)
    return str(value)


def rows_to_csv(rows: list[dict], header: bool) -> str:
    """Rows (dicts with the same keys, in order) as CSV text."""
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    if header:
        writer.writerow(rows[0].keys())
    for row in rows:
        writer.writerow(_format(v) for v in row.values())
    return buffer.getvalue()


def read_table(path) -> list[dict]:
    """Read a CSV result table back as a list of rows of strings (for tests and quick looks)."""
    with open(path, encoding="utf-8", newline="") as f:
        return list(csv.DictReader(f))


def _typed_column(cells: list[str], name: str) -> list:
    """A column of the CSV table with its type: ints, bools, names, or floats (NaN kept as NaN)."""
    if name == "case":
        return [int(c) for c in cells]
    if name == "error":
        return cells
    if name == "regime":
        return [None if c == "nan" else c for c in cells]
    if name == "has_invariant_measure":
        return [{"True": True, "False": False}.get(c) for c in cells]
    try:
        return [float(c) for c in cells]
    except ValueError:
        return cells


def require_pyarrow():
    """``(pyarrow, pyarrow.parquet)``, or :class:`OptionalDependencyError` with the install command."""
    purpose = "writing Parquet (or write CSV: --out results.csv)"
    return (import_optional("pyarrow", extra="parquet", purpose=purpose),
            import_optional("pyarrow.parquet", extra="parquet", purpose=purpose))


def parquet_bytes(rows: list[dict]) -> bytes:
    """Rows of strings (as read from CSV chunks) as a Parquet file, each column with its type."""
    pa, pq = require_pyarrow()
    table = pa.table({name: _typed_column([row[name] for row in rows], name) for name in rows[0]})
    sink = pa.BufferOutputStream()
    pq.write_table(table, sink)
    return sink.getvalue().to_pybytes()
