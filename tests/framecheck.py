"""Test helpers: edit a canonical scene, render it on the reference runtime with intermediate
targets read back, and evaluate the paper's rules in NumPy over those buffers.

    path = scene_variant("water", tmp_path, lambda d: obj(d, "pond")["params"].update(amplitude=0.0))
    fr = render_reference(path, readback=["ids", "mask", "reflection.pond"])
    fr.images[0], fr.readbacks[0]["ids"], fr.plan, fr.script
"""
from __future__ import annotations

import json
import math
import sys
import tomllib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT / "harness"), str(ROOT / "toolchain")]
from toonflect_harness import planner, render, runtimes   # noqa: E402


# ------------------------------------------------------------------------- scene editing
def _value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        if isinstance(v, float) and not math.isfinite(v):
            return "nan" if math.isnan(v) else ("inf" if v > 0 else "-inf")
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, list):
        return "[" + ", ".join(_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{k} = {_value(x)}" for k, x in v.items()) + "}"
    raise TypeError(type(v))


def dump_scene(d: dict) -> str:
    """TOML text of a scene table (the shapes docs/scenes.md uses)."""
    out = [f"{k} = {_value(v)}" for k, v in d.items() if not isinstance(v, (dict, list)) or
           (isinstance(v, list) and not (v and isinstance(v[0], dict)))]
    for k, v in d.items():
        if isinstance(v, dict):
            if v and all(isinstance(x, dict) for x in v.values()):          # [ramps.name]
                for n, sub in v.items():
                    out.append(f"\n[{k}.{n}]")
                    out += [f"{a} = {_value(b)}" for a, b in sub.items()]
            else:
                out.append(f"\n[{k}]")
                for a, b in v.items():
                    if isinstance(b, list) and b and isinstance(b[0], dict):   # [[camera.keys]]
                        continue
                    out.append(f"{a} = {_value(b)}")
                for a, b in v.items():
                    if isinstance(b, list) and b and isinstance(b[0], dict):
                        for item in b:
                            out.append(f"\n[[{k}.{a}]]")
                            out += [f"{x} = {_value(y)}" for x, y in item.items()]
        elif isinstance(v, list) and v and isinstance(v[0], dict):            # [[objects]]
            for item in v:
                out.append(f"\n[[{k}]]")
                out += [f"{a} = {_value(b)}" for a, b in item.items()]
    return "\n".join(out) + "\n"


def scene_data(name: str) -> dict:
    return tomllib.loads((ROOT / "harness" / "scenes" / f"{name}.toml").read_text())


def obj(d: dict, name: str) -> dict:
    return next(o for o in d["objects"] if o["name"] == name)


def scene_variant(name: str, tmp_path: Path, edit=None, as_name: str | None = None) -> Path:
    """A copy of canonical scene `name` with `edit(data)` applied, written under tmp_path."""
    d = scene_data(name)
    if edit is not None:
        edit(d)
    if as_name:
        d["name"] = as_name
    p = Path(tmp_path) / f"{d['name']}.toml"
    p.write_text(dump_scene(d))
    return p


def cameras(d: dict, poses: list[tuple[list, list]]) -> None:
    """Replace the camera path by one key per frame."""
    d["frames"] = len(poses)
    d["camera"]["keys"] = [{"frame": i, "position": list(map(float, p)), "target": list(map(float, t))}
                           for i, (p, t) in enumerate(poses)]


# ------------------------------------------------------------------------- planar surfaces
def streak_offset(sc, mirror, frame: int) -> np.ndarray:
    """The paper's streak texture offset: the eye V minus the centre P of the mirror's
    bounding box in world space, along the mirror's tangents, divided by its size, weighted:
    ((V - P).u / width, (V - P).v / height) * weight. From the scene alone."""
    model = sc.model(mirror, frame)
    mesh = sc.mesh(mirror)
    eye = sc.camera_pose(frame).position
    p = (model @ np.array([*mesh.center, 1.0]))[:3]
    u = model[:3, :3] @ np.array([1.0, 0.0, 0.0])      # the plane mesh: u along x, v along z
    v = model[:3, :3] @ np.array([0.0, 0.0, 1.0])
    width, height = np.linalg.norm(u) * mesh.extent[0], np.linalg.norm(v) * mesh.extent[2]
    u, v = u / np.linalg.norm(u), v / np.linalg.norm(v)
    return np.array([(eye - p) @ u / width, (eye - p) @ v / height]) * mirror.params["streak_weight"]


def plane_hit(sc, mirror, frame: int) -> tuple[np.ndarray, np.ndarray]:
    """(H x W x 2, H x W): a plane object's surface coordinates where each pixel centre's view
    ray meets its plane (the plane mesh: u = x / width + 0.5, v = z / depth + 0.5), and the
    depth-buffer value (clip z / w) of that point. From the scene alone."""
    w, h = sc.size
    model = sc.model(mirror, frame)
    mesh = sc.mesh(mirror)
    inv = np.linalg.inv(sc.projection(frame) @ sc.view(frame))
    ys, xs = np.mgrid[0:h, 0:w]
    ndc = np.stack([(xs + 0.5) / w * 2 - 1, (ys + 0.5) / h * 2 - 1], axis=-1)   # Vulkan: y down

    def unproject(z):
        c = np.concatenate([ndc, np.full((h, w, 1), z), np.ones((h, w, 1))], axis=-1) @ inv.T
        return c[..., :3] / c[..., 3:]

    origin = unproject(0.0)
    ray = unproject(1.0) - origin
    centre = (model @ np.array([*mesh.center, 1.0]))[:3]
    normal = model[:3, :3] @ np.array([0.0, 1.0, 0.0])
    t = ((centre - origin) @ normal) / (ray @ normal)
    hit = origin + t[..., None] * ray
    hom = np.concatenate([hit, np.ones((h, w, 1))], axis=-1)
    local = hom @ np.linalg.inv(model).T
    clip = hom @ (sc.projection(frame) @ sc.view(frame)).T
    uv = np.stack([(local[..., 0] - mesh.bounds_min[0]) / mesh.extent[0],
                   (local[..., 2] - mesh.bounds_min[2]) / mesh.extent[2]], axis=-1)
    return uv, clip[..., 2] / clip[..., 3]


EDGE_TOLERANCE = 0.01      # texels: a mismatch is allowed only this close to a streak edge


class Streaks:
    """A binary streak texture (H x W x 4 uint8, white = streak) sampled as the shaders do:
    nearest, repeat, row 0 at v = 0."""

    def __init__(self, rgba: np.ndarray):
        self.tex = rgba[..., 0] == 255
        self.size = np.array([self.tex.shape[1], self.tex.shape[0]])

    def at(self, st: np.ndarray) -> np.ndarray:
        i = np.floor(st * self.size).astype(int) % self.size
        return self.tex[i[..., 1], i[..., 0]]

    def far_from_edge(self, st: np.ndarray, value: np.ndarray) -> np.ndarray:
        """Where every sample within EDGE_TOLERANCE texels of st agrees with `value`."""
        d = EDGE_TOLERANCE / self.size
        return np.all([self.at(st + np.array([a, b]) * d) == value for a in (-1, 0, 1) for b in (-1, 0, 1)], axis=0)


def mirror_uv(sc, mirror, frame: int) -> np.ndarray:
    """H x W x 2: the surface coordinates of plane_hit."""
    return plane_hit(sc, mirror, frame)[0]


# ------------------------------------------------------------------------- rendering
@dataclass
class Frames:
    plan: planner.Plan
    script: dict
    blobs: dict
    images: list[np.ndarray]
    readbacks: list[dict]

    @property
    def scene(self):
        return self.plan.scene

    def object_index(self, name: str) -> int:
        return self.scene.object(name).index

    def ids(self, f: int) -> np.ndarray:
        """The "ids" G-buffer's object ids: object index + 1, 0 = background."""
        return self.readbacks[f]["ids"][..., 0]

    def outline(self, f: int) -> np.ndarray:
        """Pixels the outline mask covers (alpha > 0)."""
        return self.readbacks[f]["mask"][..., 3] > 0


def render_reference(scene, tmp_path: Path, readback=(), skip: bool = True) -> Frames:
    """Render on vulkan-spirv with validation (render.render_scene); `readback` textures come
    back per frame."""
    ref = runtimes.REFERENCE
    run = render.render_scene(str(scene), [ref], Path(tmp_path), skip=skip, validation=True,
                              readback=list(readback), log=lambda m: None)
    assert not run.errors, run.errors
    assert run.validation[ref] == [], run.validation[ref][:3]
    images, readbacks = run.images[ref], run.readbacks[ref]
    assert len(images) == len(readbacks) == run.plan.scene.frames
    for rb in readbacks:
        assert sorted(rb) == sorted(readback)
    return Frames(run.plan, run.emitted.script, run.emitted.blobs, images, readbacks)


def uniform_floats_finite(fr: Frames) -> bool:
    """Every uniform blob of the script, read as float32, holds no NaN or Inf."""
    names = {n for n, b in fr.script["buffers"].items() if b["usage"] == "uniform"}
    rels = {fr.script["buffers"][n]["data"] for n in names if fr.script["buffers"][n]["data"]}
    rels |= {rel for f in fr.script["frames"] for n, rel in f["buffers"].items() if n in names}
    return all(np.all(np.isfinite(np.frombuffer(fr.blobs[r], dtype="<f4"))) for r in rels)


def pixel_rays(view_proj: np.ndarray, size: tuple[int, int]) -> tuple[np.ndarray, np.ndarray]:
    """(origin, unit direction) per pixel centre, H x W x 3, for a Vulkan clip-space camera."""
    w, h = size
    x = (np.arange(w) + 0.5) / w * 2 - 1
    y = (np.arange(h) + 0.5) / h * 2 - 1
    X, Y = np.meshgrid(x, y)
    inv = np.linalg.inv(view_proj)
    def unproject(z):
        p = np.stack([X, Y, np.full_like(X, z), np.ones_like(X)], -1) @ inv.T
        return p[..., :3] / p[..., 3:4]
    a, b = unproject(0.0), unproject(1.0)
    d = b - a
    return a, d / np.linalg.norm(d, axis=-1, keepdims=True)
