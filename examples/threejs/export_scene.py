"""Write examples/threejs/planar-mirror.json from harness/scenes/planar-mirror.toml.

    .venv/bin/python examples/threejs/export_scene.py            # rewrite the file
    .venv/bin/python examples/threejs/export_scene.py --check    # exit 1 if it is out of date

The three.js example builds its scene from this file: what a three.js team would have in its
own assets (meshes, a camera path, a light, the ramps and streak texture), the scene's outline
colour, and each object's technique and params (defaults filled in by the harness's planner).
Meshes are the harness's (harness/toonflect_harness/meshes.py), so the example draws the same
triangles as the reference render. Binaries are base64, little-endian: a mesh's `vertices` are float32
position xyz, normal xyz, uv (8 floats a vertex), its `indices` uint32; textures rgba8, rows
top first. Nothing here is a matrix: the page makes those with three.js.
"""
from __future__ import annotations

import base64
import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path[:0] = [str(ROOT / "harness")]
from toonflect_harness import planner, textures  # noqa: E402
from toonflect_harness.scene import load_scene  # noqa: E402

SCENE = ROOT / "harness" / "scenes" / "planar-mirror.toml"
OUT = Path(__file__).resolve().parent / "planar-mirror.json"


def _b64(a) -> str:
    return base64.b64encode(a.tobytes()).decode("ascii")


def _floats(v) -> list[float]:
    return [float(x) for x in v]


def export(scene_path: Path = SCENE) -> str:
    scene = load_scene(scene_path)
    params = planner.check_params(scene)
    if any(o.animated for o in scene.objects):
        raise SystemExit(f"{scene_path}: animated objects are not exported (only the camera moves)")
    meshes, objects = [], []
    for o in scene.objects:
        m = scene.mesh(o)
        key = next((i for i, (mm, _) in enumerate(meshes) if mm is m), None)
        if key is None:
            key = len(meshes)
            meshes.append((m, {"vertices": _b64(m.vertices.astype("<f4")), "indices": _b64(m.indices.astype("<u4"))}))
        t = o.transform
        objects.append({"name": o.name, "id": o.index + 1, "mesh": key, "technique": o.technique,
                        "translate": _floats(t.translate), "rotate_deg": _floats(t.rotate_deg),
                        "scale": _floats(t.scale), "params": params[o.name]})
    light = scene.lights[0]
    doc = {
        "scene": scene.name,
        "source": str(scene_path.relative_to(ROOT)),
        "generated_by": "examples/threejs/export_scene.py",
        "size": list(scene.size),
        "frames": scene.frames,
        "background": _floats(scene.background),
        "outline_color": _floats(scene.outline_color),
        "camera": {"fov_y_deg": scene.camera.fov_y_deg, "near": scene.camera.near, "far": scene.camera.far,
                   "poses": [{k: _floats(getattr(scene.camera_pose(f), k)) for k in ("position", "target", "up")}
                             for f in range(scene.frames)]},
        "light": {"to_light": _floats(light.to_light), "color": _floats(light.color)},
        "ramps": {n: {"width": r.width, "height": 1, "rgba8": _b64(r.rgba8())} for n, r in scene.ramps.items()},
        "textures": {n: (lambda px: {"width": px.shape[1], "height": px.shape[0], "rgba8": _b64(px)})(textures.load(t))
                     for n, t in scene.textures.items()},
        "meshes": [d for _, d in meshes],
        "objects": objects,
    }
    # one line per top-level key, per mesh and per object: small diffs, still one JSON value
    def value(v):
        if isinstance(v, list) and v and isinstance(v[0], dict):
            return "[\n  " + ",\n  ".join(json.dumps(x) for x in v) + "\n ]"
        return json.dumps(v)
    return "{\n" + ",\n".join(f" {json.dumps(k)}: {value(v)}" for k, v in doc.items()) + "\n}\n"


def main(argv: list[str]) -> int:
    text = export()
    if argv[1:] == ["--check"]:
        if not OUT.exists() or OUT.read_text() != text:
            print(f"{OUT.relative_to(ROOT)} is out of date: run .venv/bin/python {Path(__file__).relative_to(ROOT)}",
                  file=sys.stderr)
            return 1
        return 0
    if argv[1:]:
        print(f"usage: {argv[0]} [--check]", file=sys.stderr)
        return 2
    OUT.write_text(text)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
