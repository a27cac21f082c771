"""apfplan's errors: structured, one line each.

The Rust core raises these with their parts set (``file``, ``line``, ``path``, ``message``);
Python code adds the file a text came from with :meth:`ApfplanError.located`. ``str(e)`` is the
one line a user sees: ``file:line: path: message``.
"""

from __future__ import annotations

from typing import TypeVar

_E = TypeVar("_E", bound="ApfplanError")


class ApfplanError(ValueError):
    """Base of apfplan's errors (a ``ValueError``)."""

    def __init__(self, message: str, *, file: str | None = None, line: int | None = None, path: str | None = None) -> None:
        self.message = message
        self.file = file
        self.line = line
        self.path = path or None
        super().__init__(self._format())

    def _format(self) -> str:
        where = ""
        if self.file is not None and self.line is not None:
            where = f"{self.file}:{self.line}: "
        elif self.file is not None:
            where = f"{self.file}: "
        elif self.line is not None:
            where = f"line {self.line}: "
        field = f"{self.path}: " if self.path else ""
        return f"{where}{field}{self.message}"

    def located(self: _E, file: str | None) -> _E:
        """The same error in ``file`` (kept when it already names a file)."""
        if file is None or self.file is not None:
            return self
        return type(self)(self.message, file=file, line=self.line, path=self.path)

    def without_line(self: _E) -> _E:
        """The same error without its line unless it names a file (a text built in code, or
        values from the command line, have no line a user could look up)."""
        return type(self)(self.message, file=self.file, line=self.line if self.file else None, path=self.path)

    def renamed(self: _E, old: str, new: str) -> _E:
        """The same error with field path ``old`` shown as ``new`` (e.g. ``robot.start`` as
        ``--start``); an error about another field is kept."""
        if self.path is None or not (self.path == old or self.path.startswith(old + ".") or self.path.startswith(old + "[")):
            return self
        return type(self)(self.message, file=self.file, line=self.line, path=new + self.path[len(old):])


class ScenarioError(ApfplanError):
    """A bad scenario, planner name, override or input file."""


class MapError(ScenarioError):
    """A bad map file (ROS map YAML or image, MovingAI map or ``.scen``)."""
