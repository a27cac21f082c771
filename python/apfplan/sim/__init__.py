"""apfplan in simulators. :mod:`apfplan.sim.irsim` drives an IR-SIM robot (``pip install
'apfplan[sim]'``); IR-SIM is imported only there, when that module is imported."""

from __future__ import annotations

from pathlib import Path

__all__ = ["WORLDS", "world_path"]

#: The bundled IR-SIM worlds (``python/apfplan/sim/worlds/``).
WORLDS = Path(__file__).parent / "worlds"


def world_path(name: str) -> Path:
    """A bundled world by name (``"crossing"``) or the path given when it is a file."""
    p = Path(name)
    if p.suffix in (".yaml", ".yml") and p.is_file():
        return p
    q = WORLDS / f"{name}.yaml"
    if q.is_file():
        return q
    known = ", ".join(sorted(w.stem for w in WORLDS.glob("*.yaml")))
    raise FileNotFoundError(f"{name}: no such IR-SIM world file or bundled world (bundled: {known})")
