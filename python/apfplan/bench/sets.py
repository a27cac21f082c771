"""Scenario sets of a sweep: files, directories, bundled names and generated families, each
item with its optimum; the planner names."""

from __future__ import annotations

import json
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path

from .. import _core
from ..catalogue import FAMILIES, PRESETS
from ..scenario import Scenario, ScenarioError, bundled_names, load

OMPL_PLANNERS = ("rrtconnect", "rrtstar")
GRID_PLANNERS = ("astar", "astar-smooth")
#: Most scenarios of one generated family.
MAX_COUNT = 10**6
#: Most threads or Dask workers a sweep may ask for.
MAX_JOBS = 256


def apf_planners() -> list[str]:
    return list(PRESETS)


def all_planners() -> list[str]:
    return apf_planners() + list(GRID_PLANNERS) + list(OMPL_PLANNERS)


def ompl_available() -> bool:
    try:
        import ompl  # noqa: F401
    except ImportError:
        return False
    return True


@dataclass(frozen=True)
class Item:
    """One scenario of a sweep, with its optimum (computed once)."""

    id: str
    family: str
    scenario: Scenario
    seed: int | None = None
    index: int | None = None
    optimal_length: float | None = None
    optimal_upper: float | None = None
    params: str = "{}"


def make_item(id: str, family: str, sc: Scenario, *, seed: int | None = None, index: int | None = None) -> Item:
    """An item with the optimum of the scenario (from its `benchmark:` section, else computed
    by the visibility graph; none for scenes with moving obstacles)."""
    b = sc.to_dict().get("benchmark") or {}
    lo, hi = b.get("optimal_length"), b.get("optimal_upper")
    if lo is None and not sc.moving:
        a, z = _core.shortest_path(sc._core, False), _core.shortest_path(sc._core, True)
        lo, hi = (a[0] if a else None), (z[0] if z else None)
    return Item(id, family, sc, seed, index, lo, hi, json.dumps(b.get("params") or {}, sort_keys=True))


def families() -> list[str]:
    return list(FAMILIES)


def _check_count(count: int, seed: int) -> None:
    if count <= 0:
        raise ScenarioError(f"--count must be >= 1, got {count}")
    if count > MAX_COUNT:
        raise ScenarioError(f"--count must be at most {MAX_COUNT}, got {count}")
    if seed < 0 or seed >= 2**64:
        raise ScenarioError(f"--seed must be a whole number from 0 to 2^64 - 1, got {seed}")


#: Scenarios generated at a time by :func:`iter_generate`.
_CHUNK = 256


def generate(family: str, count: int, seed: int) -> list[Scenario]:
    """``count`` scenarios of ``family`` from ``seed`` (deterministic, solvable, with optimum)."""
    return list(iter_generate(family, count, seed))


def iter_generate(family: str, count: int, seed: int) -> Iterator[Scenario]:
    """The scenarios of :func:`generate`, one at a time (each converted when it is asked for)."""
    _check_count(count, seed)
    # In chunks: a long series is made in bounded memory, each scenario as it is asked for.
    for start in range(0, int(count), _CHUNK):
        for core in _core.generate(family, int(seed), min(_CHUNK, int(count) - start), start):
            yield Scenario._from_core(core)


def resolve_sets(sets: Sequence[str], *, count: int = 200, seed: int = 0) -> list[Item]:
    """The scenarios of every SET, in order."""
    items: list[Item] = []
    fams = families()
    bundled = bundled_names(maps=False)
    for s in sets:
        p = Path(s)
        if p.is_dir():
            files = sorted(q for q in p.iterdir() if q.suffix.lower() in (".yaml", ".yml", ".json"))
            if not files:
                raise ScenarioError(f"{s}: no .yaml/.json scenario files in this directory")
            items.extend(_file_item(q) for q in files)
        elif p.exists() and not p.is_file():
            raise ScenarioError(f"{s}: not a regular file")
        elif p.is_file():
            items.append(_file_item(p))
        elif s in fams:
            for sc in iter_generate(s, count, seed):
                b = sc.to_dict()["benchmark"]
                items.append(make_item(sc.name, s, sc, seed=b["seed"], index=b["index"]))
        elif s == "bundled":
            items.extend(make_item(n, "bundled", load(n)) for n in bundled)
        elif s.startswith("bundled:") or s in bundled_names():
            n = s.split(":", 1)[-1]
            items.append(make_item(n, "bundled", load(n)))
        else:
            import difflib

            names = fams + ["bundled"] + bundled_names()
            close = difflib.get_close_matches(s, names, n=1)
            hint = f" (did you mean `{close[0]}`?)" if close else f"; families: {', '.join(fams)}"
            raise ScenarioError(f"{s}: not a scenario file, directory, bundled scenario or family{hint}")
    return items


def _file_item(p: Path) -> Item:
    """A scenario file as an item: a generated scene keeps its family; a user's file is its own
    set (its name, else its file name without the suffix), so the summary reports it apart."""
    sc = load(p)
    b = sc.to_dict().get("benchmark") or {}
    return make_item(str(p), b.get("family", sc.name or p.stem), sc, seed=b.get("seed"), index=b.get("index"))


def check_planners(names: Sequence[str]) -> list[str]:
    known = all_planners()
    out = []
    for n in names:
        if n == "all":
            out.extend(known)
        elif n == "apf":
            out.extend(apf_planners())
        elif n in known:
            out.append(n)
        else:
            import difflib

            close = difflib.get_close_matches(n, known, n=1)
            hint = f" (did you mean `{close[0]}`?)" if close else f"; planners: {', '.join(known)}"
            raise ScenarioError(f"unknown planner `{n}`{hint}")
    return list(dict.fromkeys(out))
