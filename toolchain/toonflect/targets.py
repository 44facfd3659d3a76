"""Target definitions: `targets/<name>.toml` (schema: docs/schemas/target.schema.json).

The five targets are fixed by what the native compiler can produce; the files say how each
is produced and validated and which conventions an integrator must know.
"""
from __future__ import annotations

import functools
from dataclasses import dataclass

from .errors import UsageError
from .paths import TARGETS
from .schema import load_toml

ORDER = ["spirv", "wgsl", "hlsl", "glsl300es", "glsl310es"]


@dataclass(frozen=True)
class Target:
    name: str
    extension: str
    summary: str
    validated_by: tuple[str, ...]
    optional_validators: tuple[str, ...]
    conventions: dict


@functools.cache
def load_all() -> dict[str, Target]:
    out = {}
    for name in ORDER:
        data = load_toml(TARGETS / f"{name}.toml", "target")
        t = data["target"]
        out[name] = Target(name, t["extension"], t["summary"], tuple(t["validated_by"]),
                           tuple(t.get("optional_validators", [])), dict(data["conventions"]))
    return out


def parse_targets(spec: str | None, known: dict[str, Target]) -> list[str]:
    """`--targets LIST`: None (not given) is every target; an empty list is a usage error."""
    if spec is None:
        return list(known)
    names = [s.strip() for s in spec.split(",") if s.strip()]
    if not names:
        raise UsageError(f"--targets: empty list {spec!r} (give one or more of: {', '.join(known)}; "
                         f"leave the option out for all)")
    for n in names:
        if n not in known:
            raise UsageError(f"--targets: unknown target '{n}' (known: {', '.join(known)})")
    return [n for n in known if n in names]


def output_name(stage_file: str, target: Target) -> str:
    """toon.frag -> toon.frag.spv / toon.frag.wgsl / toon.frag.hlsl / toon.frag.glsl"""
    return f"{stage_file}.{target.extension}"
