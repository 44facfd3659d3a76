"""Finding scenes: a canonical scene by name (harness/scenes/<name>.toml) or a file path."""
from __future__ import annotations

from pathlib import Path

from .scene import Scene, SceneError, load_scene

SCENES_DIR = Path(__file__).resolve().parents[1] / "scenes"


def canonical() -> list[str]:
    return sorted(p.stem for p in SCENES_DIR.glob("*.toml"))


def resolve_scene(spec: str) -> Scene:
    p = Path(spec)
    if p.suffix == ".toml" or p.exists():
        return load_scene(p)
    cand = SCENES_DIR / f"{spec}.toml"
    if not cand.exists():
        raise SceneError(f"--scene {spec}: no such scene file, and not a canonical scene (canonical: {', '.join(canonical())})")
    return load_scene(cand)
