"""The core's catalogues, defined once in Rust (``apfplan::catalogue``) and read here: every
list of statuses, escape kinds, presets, generator families and limits in the package, its
CLI help and its plots comes from this module."""

from __future__ import annotations

import json
from typing import Any

from . import _core

#: The whole catalogue as the core gives it.
CATALOGUE: dict[str, Any] = json.loads(_core.catalogue())

#: Every status a plan can end with, and what each means.
STATUSES: tuple[str, ...] = tuple(e["name"] for e in CATALOGUE["statuses"])
STATUS_SUMMARIES: dict[str, str] = {e["name"]: e["summary"] for e in CATALOGUE["statuses"]}

#: The escape strategies, in the order the docs present them.
ESCAPE_KINDS: tuple[str, ...] = tuple(e["name"] for e in CATALOGUE["escape_kinds"])

#: The planner presets in catalogue order, and the one used when a scenario names none.
PRESETS: tuple[str, ...] = tuple(e["name"] for e in CATALOGUE["presets"])
PRESET_SUMMARIES: dict[str, str] = {e["name"]: e["summary"] for e in CATALOGUE["presets"]}
PURE_APF: frozenset[str] = frozenset(e["name"] for e in CATALOGUE["presets"] if e["pure_apf"])
DEFAULT_PRESET: str = CATALOGUE["default_preset"]

#: The generated scenario families.
FAMILIES: tuple[str, ...] = tuple(e["name"] for e in CATALOGUE["families"])

#: Numeric limits of scenarios and planner settings.
LIMITS: dict[str, Any] = CATALOGUE["limits"]
