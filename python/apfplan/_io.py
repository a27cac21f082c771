"""File input and output at the edge: atomic writes (nothing a user wrote is
half-overwritten), and reads that check for a regular file of bounded size first."""

from __future__ import annotations

import os
import stat
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from .errors import ScenarioError

#: Largest input file read (a scenario, a .scen file, a results file): 512 MiB.
MAX_INPUT_BYTES = 512 * 2**20


@contextmanager
def atomic_path(target: str | os.PathLike[str]) -> Iterator[Path]:
    """Yield a temporary path beside ``target`` (same suffix); it replaces ``target`` only
    when the block succeeds, and is removed otherwise (on SIGINT and SIGTERM too, which the
    command line turns into exceptions). A ``target`` that is a symbolic link is written
    through: the link stays and its target is replaced, keeping its mode. Errors name
    ``target``, never the temporary file."""
    shown = str(target)
    target = Path(os.path.realpath(target))
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{target.stem}.", suffix=target.suffix, dir=target.parent)
    except OSError as e:
        raise OSError(e.errno, e.strerror, shown) from None
    os.close(fd)
    tmp_path = Path(tmp)
    try:
        try:
            yield tmp_path
        except OSError as e:  # name the user's file, not the temporary one
            raise OSError(e.errno, e.strerror, shown) from None
        # mkstemp makes the file private (0600): give it the mode a plain open() would, or
        # keep the mode of the file being replaced.
        try:
            mode = target.stat().st_mode & 0o7777
        except FileNotFoundError:
            umask = os.umask(0)
            os.umask(umask)
            mode = 0o666 & ~umask
        try:
            os.chmod(tmp_path, mode)
            os.replace(tmp_path, target)
        except OSError as e:
            raise OSError(e.errno, e.strerror, shown) from None
    finally:
        if tmp_path.exists():
            tmp_path.unlink()


def write_text(target: str | os.PathLike[str], text: str) -> None:
    with atomic_path(target) as tmp:
        tmp.write_text(text, encoding="utf-8")


def read_bytes(path: str | os.PathLike[str], limit: int | None = None) -> bytes:
    """The bytes of ``path``, which must be a regular file of at most ``limit`` bytes (default
    :data:`MAX_INPUT_BYTES`; a FIFO, a device or ``/dev/zero`` is refused before anything is
    read)."""
    p = str(path)
    if limit is None:
        limit = MAX_INPUT_BYTES
    try:
        fd = os.open(p, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
    except OSError as e:
        raise OSError(e.errno, e.strerror, p) from None
    with os.fdopen(fd, "rb") as f:
        st = os.fstat(f.fileno())
        if not stat.S_ISREG(st.st_mode):
            raise ScenarioError(f"{p}: not a regular file")
        if st.st_size > limit:
            raise ScenarioError(f"{p}: {st.st_size} bytes, larger than the {limit}-byte limit for an input file")
        data = f.read(limit + 1)
    if len(data) > limit:
        raise ScenarioError(f"{p}: larger than the {limit}-byte limit for an input file")
    return data


def decode(data: bytes, path: str | os.PathLike[str], first_line: int = 1) -> str:
    """UTF-8 text, or an error naming the file and the line of the first bad byte (``data``
    starting at line ``first_line`` of the file)."""
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as e:
        line = data.count(b"\n", 0, e.start) + first_line
        raise ScenarioError(f"{path}:{line}: cannot read: not UTF-8 text (byte {e.start} is 0x{data[e.start]:02x})") from None


def read_text(path: str | os.PathLike[str], limit: int | None = None) -> str:
    """:func:`read_bytes` decoded as UTF-8."""
    return decode(read_bytes(path, limit), path)
