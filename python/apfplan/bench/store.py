"""Results on disk: rows streamed to CSV (or Parquet when the sweep completes), a lock so
that two sweeps never share a file, and resume after an interruption."""

from __future__ import annotations

import csv
import io
import math
import os
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from .._io import decode, read_bytes
from ..scenario import ScenarioError
from .summary import is_true

COLUMNS = [
    "scenario", "family", "seed", "index", "planner", "status", "reached", "collision", "steps",
    "path_length", "optimal_length", "optimal_upper", "length_ratio", "min_clearance", "mean_clearance",
    "heading_change_per_length", "max_curvature", "smoothness", "escapes", "compute_time_s", "params",
    # Crowd metrics (APF runs in scenes with moving obstacles; empty otherwise).
    "min_separation", "intrusion_time", "intrusion_fraction", "time_to_goal", "path_irregularity",
]
#: Columns that differ between two runs of the same sweep (timings).
TIMING_COLUMNS = ("compute_time_s",)
#: The type of each column in a Parquet file (what pandas reads from the CSV).
BOOL_COLUMNS = ("reached", "collision")
INT_COLUMNS = ("seed", "index", "steps", "escapes")
FLOAT_COLUMNS = ("path_length", "optimal_length", "optimal_upper", "length_ratio", "min_clearance", "mean_clearance",
                 "heading_change_per_length", "max_curvature", "smoothness", "compute_time_s",
                 "min_separation", "intrusion_time", "intrusion_fraction", "time_to_goal", "path_irregularity")
_HEADER = ",".join(COLUMNS).encode()


def partial_path(target: Path) -> Path:
    """Where a Parquet sweep streams its rows until it completes."""
    return target.with_name(target.name + ".partial.csv")


class ResultsStore:
    """The output of one sweep, locked (``fcntl.flock``) from opening to closing.

    An existing file is an error unless ``resume``; when resuming, its header is checked, a
    row cut by an interruption is removed (that run is done again) and the complete rows are
    :attr:`existing`. A ``.parquet`` target streams to ``<target>.partial.csv`` and is written
    (atomically, typed columns) by :meth:`finish`."""

    def __init__(self, target: Path, resume: bool = False) -> None:
        self.target = target
        self.parquet = target.suffix.lower() == ".parquet"
        if self.parquet:
            try:
                import pyarrow  # noqa: F401
            except ImportError:
                raise ScenarioError(f"{target}: writing Parquet needs pyarrow (pip install pyarrow); use a .csv") from None
        self.csv_path = partial_path(target) if self.parquet else target
        existed = self.csv_path.exists() or (self.parquet and target.exists())
        if existed and not resume:
            raise ScenarioError(f"{target}: exists (or an interrupted sweep left {self.csv_path}); "
                                "use --resume to continue it or choose another file")
        if self.csv_path.exists() and not self.csv_path.is_file():
            raise ScenarioError(f"{self.csv_path}: not a regular file")
        try:
            target.parent.mkdir(parents=True, exist_ok=True)
            fd = os.open(self.csv_path, os.O_RDWR | os.O_CREAT, 0o666)
        except OSError as e:
            raise OSError(e.errno, e.strerror, str(self.csv_path)) from None
        self.f = os.fdopen(fd, "r+b")
        try:
            _lock(self.f, self.csv_path)
            self.existing = self._prepare()
        except BaseException:
            self.f.close()
            raise
        self.text = io.TextIOWrapper(self.f, encoding="utf-8", newline="", write_through=True)
        self.w = csv.DictWriter(self.text, fieldnames=COLUMNS)

    def _prepare(self) -> list[dict[str, Any]]:
        data = read_bytes(self.csv_path)
        if not data and self.parquet and self.target.exists():
            rows = _read_parquet(self.target)
            self.f.write(_csv_bytes(rows, header=True))
            self.f.flush()
            return rows
        if not data:  # new, or created by a sweep that died before its header
            self.f.write(_HEADER + b"\r\n")
            self.f.flush()
            return []
        rows, end = parse_results(data, self.csv_path)
        if end < len(data):  # the row an interruption cut: its run is done again
            self.f.truncate(end)
        self.f.seek(0, os.SEEK_END)
        if end == 0:  # the header itself was cut
            self.f.write(_HEADER + b"\r\n")
            self.f.flush()
        return rows

    def write(self, rows: Iterable[dict[str, Any]]) -> None:
        """Append rows and flush them to disk: an interruption loses at most the chunk in flight."""
        self.w.writerows(rows)
        self.text.flush()
        os.fsync(self.f.fileno())

    def finish(self) -> None:
        """The sweep completed: a Parquet target is written from the streamed rows."""
        if not self.parquet:
            return
        from .._io import atomic_path

        rows = parse_results(read_bytes(self.csv_path), self.csv_path)[0]
        with atomic_path(self.target) as tmp:
            write_parquet(rows, tmp)
        self.csv_path.unlink()

    def close(self) -> None:
        self.text.close() if hasattr(self, "text") else self.f.close()


def _lock(f: Any, path: Path) -> None:
    try:
        import fcntl
    except ImportError:  # pragma: no cover - not POSIX
        return
    try:
        fcntl.flock(f.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        raise ScenarioError(f"{path}: another sweep is writing this file; wait for it or choose another output") from None


def _csv_bytes(rows: Iterable[dict[str, Any]], header: bool) -> bytes:
    buf = io.StringIO(newline="")
    w = csv.DictWriter(buf, fieldnames=COLUMNS)
    if header:
        w.writeheader()
    w.writerows(rows)
    return buf.getvalue().encode("utf-8")


def parse_results(data: bytes, path: str | os.PathLike[str]) -> tuple[list[dict[str, Any]], int]:
    """The complete rows of a results CSV and the byte offset where they end: a last row
    without its line end was cut by an interruption and is left out (a cut header counts as
    no header). A wrong header, a NUL byte, bytes that are not UTF-8 or a row with the wrong
    number of fields are errors naming the line."""
    rows: list[dict[str, Any]] = []
    pos = good = 0
    line = 1
    n = len(data)
    while pos < n:
        # One record: up to a line end outside quotes.
        start, start_line = pos, line
        quoted = False
        complete = False
        while pos < n:
            c = data[pos]
            pos += 1
            if c == 0:
                raise ScenarioError(f"{path}:{line}: a NUL byte: the file is damaged, not an apfplan results file")
            if c == 0x22:
                quoted = not quoted
            elif c == 0x0A:
                line += 1
                if not quoted:
                    complete = True
                    break
        if not complete:
            if start == 0 and not _HEADER.startswith(data.rstrip(b"\r")):
                raise ScenarioError(f"{path}:1: not an apfplan results file (the header differs)")
            break
        text = decode(data[start:pos], path, start_line)
        fields = next(csv.reader(io.StringIO(text, newline="")), [])
        if start == 0:
            if fields != COLUMNS:
                raise ScenarioError(f"{path}:1: not an apfplan results file (the header differs)")
        elif len(fields) != len(COLUMNS):
            raise ScenarioError(f"{path}:{start_line}: a row of {len(fields)} fields, expected {len(COLUMNS)}")
        else:
            rows.append(dict(zip(COLUMNS, fields)))
        good = pos
    return rows, good


def _typed(column: str, value: Any) -> Any:
    """A CSV value as its Parquet type (an empty field is null)."""
    if value is None or value == "":
        return None
    if column in BOOL_COLUMNS:
        return is_true(value)
    if column in INT_COLUMNS:
        # Exact for every seed up to 2^64 - 1 (a float round trip is not); "12.0" too.
        return value if isinstance(value, int) else int(value) if str(value).lstrip("-").isdigit() else int(float(value))
    if column in FLOAT_COLUMNS:
        x = float(value)
        return x if math.isfinite(x) else None
    return str(value)


def write_parquet(rows: list[dict[str, Any]], path: str | os.PathLike[str]) -> None:
    """Rows as a Parquet file with typed columns: bool, int64 (uint64 for a seed beyond
    2^63), float64, strings; empty values are nulls."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    fields = []
    columns = {}
    for c in COLUMNS:
        values = [_typed(c, r.get(c)) for r in rows]
        if c in BOOL_COLUMNS:
            t = pa.bool_()
        elif c in INT_COLUMNS:
            t = pa.uint64() if any(v is not None and v >= 2**63 for v in values) else pa.int64()
        elif c in FLOAT_COLUMNS:
            t = pa.float64()
        else:
            t = pa.string()
        fields.append(pa.field(c, t))
        columns[c] = pa.array(values, type=t)
    pq.write_table(pa.Table.from_pydict(columns, schema=pa.schema(fields)), str(path))


def _text(v: Any) -> str:
    """A Parquet value as the CSV writes it."""
    if v is None:
        return ""
    if isinstance(v, float) and not math.isfinite(v):
        return ""
    return str(v)


def read_rows(path: str | os.PathLike[str]) -> list[dict[str, Any]]:
    """Rows of a results file (CSV or Parquet, or the partial CSV of an unfinished Parquet
    sweep), values as the CSV writes them (strings). A row cut by an interruption is left
    out; anything else that is not a results file is an error naming the file."""
    path = Path(path)
    if path.suffix.lower() == ".parquet":
        partial = partial_path(path)
        if partial.exists():
            return read_rows(partial)
        return _read_parquet(path)
    return parse_results(read_bytes(path), path)[0]


def _read_parquet(path: Path) -> list[dict[str, Any]]:
    import pyarrow as pa
    import pyarrow.parquet as pq

    data = read_bytes(path)
    try:
        table = pq.read_table(pa.py_buffer(data))
    except (pa.ArrowException, OSError, ValueError) as e:
        raise ScenarioError(f"{path}: not a Parquet file ({e})") from None
    if set(table.column_names) != set(COLUMNS):
        raise ScenarioError(f"{path}: not an apfplan results file (columns differ)")
    return [{k: _text(r.get(k)) for k in COLUMNS} for r in table.to_pylist()]
