"""The techniques the harness draws: one module per `shaders/<name>/` folder.

Each module `techniques/<name>.py` defines `TECHNIQUE`, an instance of a
`technique.Technique` subclass whose `name` is the module's (and the shader folder's) name.
`REGISTRY` maps names to them, in name order; nothing else in the harness lists them.
"""
from __future__ import annotations

import importlib
import pkgutil

from ..technique import Technique


def _discover() -> dict[str, Technique]:
    out: dict[str, Technique] = {}
    for m in sorted(pkgutil.iter_modules(__path__), key=lambda m: m.name):
        if m.name.startswith("_"):
            continue
        mod = importlib.import_module(f"{__name__}.{m.name}")
        t = getattr(mod, "TECHNIQUE", None)
        if not isinstance(t, Technique) or t.name != m.name:
            raise ImportError(f"{mod.__file__}: must define TECHNIQUE, a Technique named {m.name!r}")
        out[m.name] = t
    return out


REGISTRY: dict[str, Technique] = _discover()


def drawable() -> list[str]:
    """Techniques a scene object may use (those that draw objects)."""
    return [n for n, t in REGISTRY.items() if type(t).draw is not Technique.draw]
