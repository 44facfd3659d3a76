"""Building a FrameScript (docs/framescript.md) from the manifest: the helpers every pass uses.

Contract
- `Manifest(pack_dir)` reads `targets/manifest.json`; `stage()` and `program()` look entries
  up and say what to rebuild when one is missing.
- `pack(stage_entry, set, binding, values)` packs a uniform block from the manifest's member
  offsets (so a wrong manifest renders wrong). Every value must be finite: a NaN or Inf never
  reaches a uniform blob.
- `EmitContext` holds the script being built and its blobs: shader modules, pipelines (named
  by technique, variant, program, handedness and attachment formats), textures created on
  first use, uniform buffers rewritten per frame (a buffer's initial contents are those of its
  first frame), and the per-camera frame block of include/frame_pars.glsl.
It knows no technique: callers pass technique and variant names through.
"""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from . import xform
from .technique import PlanError

FMT = {"vec2<f32>": "float32x2", "vec3<f32>": "float32x3", "vec4<f32>": "float32x4"}
VERTEX_ATTRS = {0: 0, 1: 12, 2: 24}      # location -> byte offset in the 32-byte vertex
ALPHA_BLEND = {"color": {"op": "add", "src": "src-alpha", "dst": "one-minus-src-alpha"},
               "alpha": {"op": "add", "src": "zero", "dst": "one"}}
MAX_BLEND = {"color": {"op": "max", "src": "one", "dst": "one"}, "alpha": {"op": "max", "src": "one", "dst": "one"}}


class Manifest:
    def __init__(self, pack_dir: Path):
        self.dir = Path(pack_dir)
        path = self.dir / "manifest.json"
        try:
            self.doc = json.loads(path.read_text())
        except FileNotFoundError:
            raise PlanError(f"{path}: no pack manifest; run `toonflect build`") from None

    def stage(self, tech: str, variant: str, stage: str) -> dict:
        try:
            return self.doc["techniques"][tech]["variants"][variant]["stages"][stage]
        except KeyError:
            raise PlanError(f"{self.dir}/manifest.json: no {tech}/{variant}/{stage} in the pack; "
                            f"run `toonflect build` (a --features or --scene build leaves variants out)") from None

    def program(self, tech: str, program: str) -> dict:
        return self.doc["techniques"][tech]["programs"][program]

    def block_stage(self, type_name: str) -> dict:
        """The first stage entry (in manifest order) that declares uniform block `type_name`."""
        for t in self.doc.get("techniques", {}).values():
            for v in t["variants"].values():
                for st in v["stages"].values():
                    if any(r.get("type_name") == type_name for r in st["resources"]):
                        return st
        raise PlanError(f"{self.dir}/manifest.json: no stage declares uniform block {type_name}")


def pack(stage_entry: dict, set_: int, binding: int, values: dict) -> bytes:
    res = next((r for r in stage_entry["resources"] if (r["set"], r["binding"]) == (set_, binding)), None)
    if res is None:
        raise PlanError(f"{stage_entry['source']}: no uniform block at set {set_}, binding {binding}")
    buf = bytearray(res["size"])
    names = {m["name"] for m in res["members"]}
    for k in values:
        if k not in names:
            raise PlanError(f"{stage_entry['source']}: block {res.get('type_name', res['name'])} has no member {k!r}")
    for m in res["members"]:
        if m["name"] not in values:
            continue
        v = values[m["name"]]
        t = m["type"]
        if t.endswith("<f32>") or t == "f32":
            arr = np.asarray(v, dtype=np.float64)
            if not np.all(np.isfinite(arr)):
                raise PlanError(f"{stage_entry['source']}: block {res.get('type_name', res['name'])}.{m['name']}: "
                                f"non-finite value {arr.tolist()!r}")
        if t == "mat4x4<f32>":
            data = xform.mat4_bytes(v)
        elif t.endswith("<f32>") or t == "f32":
            data = np.asarray(v, dtype="<f4").tobytes()
        elif t.endswith("<u32>") or t == "u32":
            data = np.asarray(v, dtype="<u4").tobytes()
        elif t.endswith("<i32>") or t == "i32":
            data = np.asarray(v, dtype="<i4").tobytes()
        else:
            raise PlanError(f"{stage_entry['source']}: cannot pack member {m['name']} of type {t}")
        if len(data) != m["size"]:
            raise PlanError(f"{stage_entry['source']}: member {m['name']}: {len(data)} bytes for a {m['size']}-byte {t}")
        buf[m["offset"]:m["offset"] + len(data)] = data
    return bytes(buf)


class EmitContext:
    def __init__(self, scene, manifest: Manifest, light):
        self.scene, self.manifest = scene, manifest
        w, h = scene.size
        self.blobs: dict[str, bytes] = {}
        self.script = {"version": 1, "width": w, "height": h, "textures": {}, "samplers": {
            "nearest_clamp": {"filter": "nearest", "address": "clamp"},
            "nearest_repeat": {"filter": "nearest", "address": "repeat"}},
            "buffers": {}, "shader_modules": {}, "pipelines": {}, "frames": []}
        self.frame: dict | None = None
        self.fi = 0
        self.light = light
        self._mesh_names: dict[int, str] = {}
        self._frame_stage = manifest.block_stage("FrameUniforms")

    # -- data
    def blob(self, name: str, data: bytes) -> str:
        rel = f"blobs/{name}.bin"
        self.blobs[rel] = data
        return rel

    def static_texture(self, name: str, make) -> str:
        """A sampled texture with fixed contents; `make()` gives H x W x 4 uint8, called once."""
        T = self.script["textures"]
        if name not in T:
            img = make()
            T[name] = {"width": img.shape[1], "height": img.shape[0], "format": "rgba8unorm",
                       "data": self.blob(name, np.ascontiguousarray(img).tobytes()), "sampled": True,
                       "render_target": False}
        return name

    def target_texture(self, name: str, fmt: str, size: tuple[int, int], sampled: bool = True) -> str:
        """A render target, created on first use; a later use with `sampled` makes it sampled."""
        T = self.script["textures"]
        if name not in T:
            T[name] = {"width": size[0], "height": size[1], "format": fmt, "data": None,
                       "sampled": sampled, "render_target": True}
        elif sampled:
            T[name]["sampled"] = True
        return name

    def frame_buffer(self, name: str, data: bytes) -> str:
        """A uniform buffer whose contents for this frame are `data`."""
        B = self.script["buffers"]
        if name not in B:
            B[name] = {"usage": "uniform", "size": len(data), "data": None}
        prev = self.frame["buffers"].get(name)
        if prev is not None and self.blobs[prev] != data:
            raise PlanError(f"frame {self.fi}: uniform buffer {name!r} given two different contents in one frame")
        self.frame["buffers"][name] = self.blob(f"f{self.fi}.{name}", data)
        return name

    def static_buffer(self, name: str, usage: str, data: bytes) -> str:
        B = self.script["buffers"]
        if name not in B:
            B[name] = {"usage": usage, "size": len(data), "data": self.blob(name, data)}
        return name

    def camera_block(self, view) -> str:
        """Buffer `frame.<camera>`: the FrameUniforms block (include/frame_pars.glsl) of a view."""
        st = self._frame_stage
        to_light = self.light.to_light if self.light else np.array([0.0, 1.0, 0.0])
        color = self.light.color if self.light else (1.0, 1.0, 1.0)
        w, h = view.size
        data = pack(st, 0, 0, {"view_proj": view.view_proj, "view": view.view, "camera_pos": [*view.eye, 1.0],
                               "light_dir": [*to_light, 0.0], "light_color": [*color, 0.0],
                               "viewport": [w, h, 1.0 / w, 1.0 / h]})
        return self.frame_buffer(f"frame.{view.camera}", data)

    def mesh_draw(self, obj, pipeline: str, bindings: list[dict]) -> dict:
        vb, ib, count = self.mesh_buffers(obj)
        return {"pipeline": pipeline, "vertex_buffer": vb, "index_buffer": ib, "count": count, "bindings": bindings}

    def mesh_buffers(self, obj) -> tuple[str, str, int]:
        """(vertex buffer, index buffer, index count); objects with equal mesh tables share them."""
        mesh = self.scene.mesh(obj)
        names = self._mesh_names
        if id(mesh) not in names:
            n = f"mesh{len(names)}"
            names[id(mesh)] = n
            self.static_buffer(f"{n}.vertices", "vertex", mesh.vertex_bytes())
            self.static_buffer(f"{n}.indices", "index", mesh.index_bytes())
        n = names[id(mesh)]
        return f"{n}.vertices", f"{n}.indices", mesh.index_count

    # -- shaders and pipelines
    def module(self, tech: str, variant: str, stage: str) -> str:
        key = f"{tech}/{variant}/{stage}"
        mods = self.script["shader_modules"]
        if key not in mods:
            e = self.manifest.stage(tech, variant, stage)
            mod = {"stage": e["stage"]}
            for t, te in e["targets"].items():
                if te["status"] != "ok":
                    continue
                m = {"path": str((self.manifest.dir / te["path"]).resolve()), "entry": te["entry_point"]}
                if t.startswith("glsl"):
                    m["uniform_blocks"] = te["uniform_blocks"]
                    m["samplers"] = [{"name": s["name"], "texture": s["texture"], "sampler": s["sampler"]} for s in te["samplers"]]
                mod[t] = m
            mods[key] = mod
        return key

    def pipeline(self, tech: str, variant: str, program: str, targets: list[dict], mirrored: bool,
                 blend: dict | None = None, depth: bool = True, depth_write: bool = True,
                 two_sided: bool = False) -> str:
        """A pipeline of `program`; `depth` False: no depth attachment; `depth_write` False: the
        depth test stays on (less) and nothing is written (what draws over the opaque scene);
        `two_sided`: no face culling (else back faces of meshes are culled)."""
        prog = self.manifest.program(tech, program)
        name = (f"{tech}.{variant}.{program}{'.mirrored' if mirrored else ''}{'.two-sided' if two_sided else ''}"
                f".{'+'.join(t['format'] for t in targets)}")
        P = self.script["pipelines"]
        if name in P:
            return name
        vkey = self.module(tech, variant, prog["vertex"])
        fkey = self.module(tech, variant, prog["fragment"])
        inputs = self.manifest.stage(tech, variant, prog["vertex"])["inputs"]
        layout = None
        if inputs:
            layout = {"stride": 32, "attributes": [{"location": i["location"], "format": FMT[i["type"]],
                                                     "offset": VERTEX_ATTRS[i["location"]]} for i in inputs]}
        P[name] = {
            "vertex": vkey, "fragment": fkey, "vertex_layout": layout, "topology": "triangle-list",
            "cull": "back" if layout and not two_sided else "none", "front_face": "cw" if mirrored else "ccw",
            "depth": {"format": "depth32float", "test": "less", "write": depth_write} if depth else None,
            "color": [dict(t, blend=(blend if i == 0 else None), write_mask="rgba") for i, t in enumerate(targets)],
        }
        return name

    def fullscreen(self, pipeline: str, bindings: list[dict]) -> dict:
        return {"pipeline": pipeline, "vertex_buffer": None, "index_buffer": None, "count": 3, "bindings": bindings}


def write(emitted, out_dir: Path) -> Path:
    """Write frame.json and its blobs under out_dir (created); returns out_dir."""
    out_dir = Path(out_dir)
    (out_dir / "blobs").mkdir(parents=True, exist_ok=True)
    for rel, data in emitted.blobs.items():
        (out_dir / rel).write_bytes(data)
    (out_dir / "frame.json").write_text(json.dumps(emitted.script, indent=1) + "\n")
    return out_dir
